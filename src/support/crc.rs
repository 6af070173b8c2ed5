//! CRC-32 (IEEE 802.3, the zlib / PNG checksum: reflected polynomial 0xEDB88320, initial and
//! final XOR 0xFFFFFFFF; check value of "123456789" 0xCBF43926) by nibbles: a 16-entry table,
//! 64 bytes of flash, about two table lookups per byte. Checks ground-generated tables at
//! configuration, and again one word per update while the monitor runs.

const fn nibble_table() -> [u32; 16] {
    let mut t = [0u32; 16];
    let mut i = 0;
    while i < 16 {
        let mut c = i as u32;
        let mut k = 0;
        while k < 4 {
            c = if c & 1 != 0 { 0xEDB8_8320 ^ (c >> 1) } else { c >> 1 };
            k += 1;
        }
        t[i] = c;
        i += 1;
    }
    t
}

const TABLE: [u32; 16] = nibble_table();

/// A running CRC-32.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Crc32(u32);

impl Default for Crc32 {
    fn default() -> Crc32 {
        Crc32::new()
    }
}

impl Crc32 {
    /// An empty digest.
    pub const fn new() -> Crc32 {
        Crc32(0xFFFF_FFFF)
    }

    /// Adds bytes.
    pub fn update(&mut self, bytes: &[u8]) {
        for &b in bytes {
            let mut c = self.0 ^ u32::from(b);
            // `& 15` keeps the index in range: no bounds check can fail.
            c = TABLE[(c & 15) as usize] ^ (c >> 4);
            c = TABLE[(c & 15) as usize] ^ (c >> 4);
            self.0 = c;
        }
    }

    /// Adds one word as its four little-endian bytes (the same digest as `update` of
    /// `w.to_le_bytes()`: the reflected CRC takes the low byte first). Out of line: one copy
    /// for the start-up check and the per-update re-verification.
    #[inline(never)]
    pub fn update_word(&mut self, w: u32) {
        let mut c = self.0 ^ w;
        for _ in 0..8 {
            c = TABLE[(c & 15) as usize] ^ (c >> 4);
        }
        self.0 = c;
    }

    /// The checksum of everything added.
    pub const fn finish(self) -> u32 {
        self.0 ^ 0xFFFF_FFFF
    }
}
