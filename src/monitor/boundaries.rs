//! The boundary tables the monitor classifies against (MODEL.md §4): the Warning (N = 2) and
//! Caution (N = 3) regions at [`CT_NODES`] thrust coefficients, generated on the ground
//! ([`BoundaryTables::compute`], `host-sim boundary --emit rust|c`) and compiled into firmware
//! as a constant. The monitor interpolates them at each sample's C_T, so the verdict follows
//! weight, altitude and load factor. Beside them the tables carry a second, independent
//! criterion: Johnson 2005's zero-damping region (MODEL.md §7, its published constants; one
//! table, the same at every C_T), which the monitor reports beside its verdict
//! ([`crate::Outputs::johnson_2005_inside`]).
//!
//! ## Layout
//! The tables are a plain array of [`TABLE_WORDS`] 32-bit words (any bit pattern is a value of
//! the type, so memory handed over by C can be looked at without undefined behaviour), checked
//! word by word ([`BoundaryTables::check`]) before any field is decoded. Words, in order
//! (f32 fields as their IEEE-754 bits; the CRC covers the little-endian bytes of every word
//! before it):
//!
//! | words | contents |
//! |---|---|
//! | 0–3 | magic [`TABLES_MAGIC`] (`"VRSB"`), layout version [`TABLES_LAYOUT_VERSION`], [`CT_NODES`], [`BOUNDARY_NODES`] |
//! | 4–9 | the rotor: radius_m, blades (integer), solidity, lift_slope_per_rad, twist_rad, rotor_speed_rad_s |
//! | 10–17 | the RVM constants: k_gamma, nu_peak, eta_peak, core_radius, spacing_factor, axial_strength, in_plane_age_offset, in_plane_transport |
//! | 18–33 | C_T at the nodes, ascending |
//! | 34– | the Warning tables at each C_T node, then the Caution tables; each [`REGION_WORDS`] words: μ̄ at the last μ̄ node, flags (bit 0: the region closes there; bit 1: no region), then per μ̄ node one word: η_entry in its low 16 bits, η_exit in its high 16 bits, each a two's-complement integer in units of [`crate::stability::boundary::ETA_UNIT`] |
//! | next [`REGION_WORDS`] | Johnson 2005's zero-damping region, one table of the same form |
//! | last | CRC-32 (IEEE) |
//!
//! η to 1/8192 (a quantisation of at most 6.1e-5, far inside the tables' error budget)
//! halves the flash of f32 storage, which buys twice the C_T nodes.

use crate::inflow::johnson2005::{zero_damping_points, V_XM, V_ZN, V_ZX};
use crate::inflow::params::{Field as ParamField, ParamError, RvmConfig, RvmConstants};
use crate::inflow::rvm::RingVortexModel;
use crate::monitor::outputs::Criteria;
use crate::rotor::{Rotor, RotorField};
use crate::stability::boundary::{Eta, RegionTable, ETA_BOTTOM, ETA_TOP, ETA_UNIT, MU_BAR_SCAN_MAX, NODE_FRACTIONS};
use crate::support::crc::Crc32;
use crate::support::limits::{CT_MAX, CT_MIN};

use crate::stability::boundary::BOUNDARY_NODES;

/// Stages of [`BoundaryTables::blend_stage`].
pub(crate) const BLEND_STAGES: u8 = 5;

/// C_T nodes of the tables, uniform in sqrt(C_T) (the ring spacing's variable, (M1)) between
/// the range's ends.
pub const CT_NODES: usize = 16;

/// Words of one region table: μ̄ of the last node, flags, and (η_entry, η_exit) at each of the
/// [`BOUNDARY_NODES`] μ̄ nodes, two 16-bit integers in a word.
pub const REGION_WORDS: usize = 2 + BOUNDARY_NODES;

const HEADER_WORDS: usize = 4;
const ROTOR_WORDS: usize = 6;
const CONSTANTS_WORDS: usize = 8;

/// Words of the tables (the C ABI's `VRS_TABLE_WORDS`).
pub const TABLE_WORDS: usize =
    HEADER_WORDS + ROTOR_WORDS + CONSTANTS_WORDS + CT_NODES + 2 * CT_NODES * REGION_WORDS + REGION_WORDS + 1;

/// First word of the tables: `"VRSB"` as little-endian bytes.
pub const TABLES_MAGIC: u32 = u32::from_le_bytes(*b"VRSB");

/// Second word: the version of the layout described in the module docs.
pub const TABLES_LAYOUT_VERSION: u32 = 3;

const ROTOR_AT: usize = HEADER_WORDS;
const CONSTANTS_AT: usize = ROTOR_AT + ROTOR_WORDS;
const CT_AT: usize = CONSTANTS_AT + CONSTANTS_WORDS;
const REGIONS_AT: usize = CT_AT + CT_NODES;
const JOHNSON_AT: usize = REGIONS_AT + 2 * CT_NODES * REGION_WORDS;
const CRC_AT: usize = TABLE_WORDS - 1;

const FLAG_CLOSES: u32 = 1;
const FLAG_EMPTY: u32 = 2;

/// The Warning and Caution tables at [`CT_NODES`] thrust coefficients for one rotor and one
/// set of RVM constants, with a CRC-32 (layout: the module docs). Build them on the ground with
/// [`BoundaryTables::compute`]; firmware compiles in the file `host-sim boundary --emit rust`
/// writes (a `static` made with [`BoundaryTables::from_words`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct BoundaryTables {
    header: [u32; HEADER_WORDS],
    rotor: [u32; ROTOR_WORDS],
    constants: [u32; CONSTANTS_WORDS],
    ct: [u32; CT_NODES],
    /// Warning (index 0) and Caution (1) tables at each C_T node.
    regions: [[[u32; REGION_WORDS]; CT_NODES]; 2],
    /// Johnson 2005's zero-damping region.
    johnson_2005: [u32; REGION_WORDS],
    crc32: u32,
}

const _: () = assert!(core::mem::size_of::<BoundaryTables>() == 4 * TABLE_WORDS, "the tables have padding");

/// The state of the tables' re-verification while the monitor runs
/// ([`BoundaryTables::reverify_step`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub(crate) struct Reverification {
    crc: Crc32,
    /// The next word.
    next: u16,
    /// A pass has failed.
    failed: bool,
}

impl Reverification {
    /// A pass from word 0, nothing failed.
    pub(crate) const NEW: Reverification = Reverification { crc: Crc32::new(), next: 0, failed: false };
}

/// Why boundary tables were refused.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum TablesError {
    /// The first word is not [`TABLES_MAGIC`]: not boundary tables at all.
    Magic {
        /// The first word found.
        found: u32,
    },
    /// Tables of another layout version (or of other node counts).
    Layout {
        /// The version found.
        version: u32,
        /// C_T nodes found.
        ct_nodes: u32,
        /// μ̄ nodes found.
        mu_nodes: u32,
    },
    /// The stored CRC-32 is not that of the contents (corrupted or edited tables).
    Crc {
        /// Stored.
        stored: u32,
        /// Computed from the contents.
        computed: u32,
    },
    /// A word holds a value outside its field's range (the CRC matched: the tables were
    /// written wrongly, not corrupted).
    Malformed {
        /// Index of the first offending word (layout: the module docs).
        word: u16,
    },
    /// The tables are for another rotor: the first field that differs, its value in the
    /// tables and in the configuration (compared bit for bit: one ulp is another rotor; take the
    /// rotor from the tables with [`BoundaryTables::rotor`]).
    RotorMismatch {
        /// The field.
        field: RotorField,
        /// Its value in the tables.
        tables: f32,
        /// Its value in the configuration.
        config: f32,
    },
    /// The tables are for other model constants: the first constant that differs, as for
    /// [`TablesError::RotorMismatch`] ([`BoundaryTables::constants`] gives the tables').
    ModelMismatch {
        /// The constant.
        field: ParamField,
        /// Its value in the tables.
        tables: f32,
        /// Its value in the configuration.
        config: f32,
    },
    /// The tables' C_T span [`lo`, `hi`] does not cover the configuration's C_T range
    /// [`need_lo`, `need_hi`].
    CtRange {
        /// Tables' lowest C_T.
        lo: f32,
        /// Tables' highest C_T.
        hi: f32,
        /// Configuration's lowest C_T.
        need_lo: f32,
        /// Configuration's highest C_T.
        need_hi: f32,
    },
}

impl core::fmt::Display for TablesError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            TablesError::Magic { found } => {
                write!(f, "boundary tables: first word {found:#010x}, not the magic {TABLES_MAGIC:#010x}")
            }
            TablesError::Layout { version, ct_nodes, mu_nodes } => write!(
                f,
                "boundary tables: layout version {version} with {ct_nodes} C_T and {mu_nodes} mu_bar nodes; \
                 this monitor reads version {TABLES_LAYOUT_VERSION} with {CT_NODES} and {BOUNDARY_NODES} (regenerate them)"
            ),
            TablesError::Crc { stored, computed } => {
                write!(f, "boundary tables: CRC-32 {stored:#010x} stored, {computed:#010x} computed (corrupted)")
            }
            TablesError::Malformed { word } => {
                write!(f, "boundary tables: word {word} is outside its field's range")
            }
            TablesError::RotorMismatch { field, tables, config } => write!(
                f,
                "boundary tables: generated for another rotor: {} is {tables:?} in the tables, {config:?} in the \
                 configuration (compared bit for bit)",
                field.name()
            ),
            TablesError::ModelMismatch { field, tables, config } => write!(
                f,
                "boundary tables: generated for other model constants: {} is {tables:?} in the tables, {config:?} in \
                 the configuration (compared bit for bit)",
                field.name()
            ),
            TablesError::CtRange { lo, hi, need_lo, need_hi } => write!(
                f,
                "boundary tables: C_T span [{lo}, {hi}] does not cover the configuration's [{need_lo}, {need_hi}]"
            ),
        }
    }
}

impl core::error::Error for TablesError {}

fn bits(v: f32) -> u32 {
    v.to_bits()
}

fn float(w: u32) -> f32 {
    f32::from_bits(w)
}

/// The η codes in the half `SHIFT` (0: η_entry, 16: η_exit) of two C_T nodes' node words
/// blended into `into` in integers: the fraction `fq` in units of 2^-15, each result rounded to
/// the nearest code. (References rather than indices: every index is then provably in range.)
#[inline(always)]
fn blend_codes<const SHIFT: u32>(
    (p, q): (&[u32; REGION_WORDS], &[u32; REGION_WORDS]),
    fq: i32,
    into: &mut [Eta; BOUNDARY_NODES],
) {
    for (n, out) in into.iter_mut().enumerate() {
        let (a, b) = (i32::from((p[2 + n] >> SHIFT) as u16 as i16), i32::from((q[2 + n] >> SHIFT) as u16 as i16));
        *out = Eta::from_bits((a + (((b - a) * fq + 16384) >> 15)) as i16);
    }
}

/// The codes (η_entry, η_exit) of a node word.
fn node_codes(w: u32) -> (Eta, Eta) {
    (Eta::from_bits(w as u16 as i16), Eta::from_bits((w >> 16) as u16 as i16))
}

/// The rotor's words (layout: the module docs).
fn rotor_words(r: &Rotor) -> [u32; ROTOR_WORDS] {
    [
        bits(r.radius_m),
        u32::from(r.blades),
        bits(r.solidity),
        bits(r.lift_slope_per_rad),
        bits(r.twist_rad),
        bits(r.rotor_speed_rad_s),
    ]
}

/// The constants' words (layout: the module docs).
fn constants_words(c: &RvmConstants) -> [u32; CONSTANTS_WORDS] {
    [
        bits(c.k_gamma),
        bits(c.nu_peak),
        bits(c.eta_peak),
        bits(c.core_radius),
        bits(c.spacing_factor),
        bits(c.axial_strength),
        bits(c.in_plane_age_offset),
        bits(c.in_plane_transport),
    ]
}

/// Johnson 2005's zero-damping region (MODEL.md §7; [`zero_damping_points`], its published
/// constants) as a region table: nodes at the [`BOUNDARY_NODES`] fractions of its μ̄ range
/// [0, V_xM], closing at V_xM where N' = X'. The same at every C_T (the points are in η and μ̄,
/// already normalised by the sample's V_h).
pub fn johnson_2005_region() -> RegionTable {
    let mid = 0.5 * (V_ZN + V_ZX);
    let nodes = core::array::from_fn(|i| {
        let mu = V_XM * NODE_FRACTIONS[i];
        // The last node is the closing point (N' = X' there; the closed form has no region at V_xM).
        zero_damping_points(mu).filter(|_| i < BOUNDARY_NODES - 1).unwrap_or((mid, mid))
    });
    RegionTable::from_nodes(V_XM, true, &nodes)
}

/// The words of one region table (an empty one: all zero but its flags).
fn region_words(t: &RegionTable) -> [u32; REGION_WORDS] {
    let mut w = [0u32; REGION_WORDS];
    w[1] = if t.closes { FLAG_CLOSES } else { 0 } | if t.empty { FLAG_EMPTY } else { 0 };
    if t.empty {
        return w;
    }
    w[0] = bits(t.mu_bar_max);
    for n in 0..BOUNDARY_NODES {
        w[2 + n] = u32::from(t.entry[n].to_bits() as u16) | (u32::from(t.exit[n].to_bits() as u16) << 16);
    }
    w
}

/// A region table decoded from its words (checked words: see [`BoundaryTables::check`]).
fn region_table(w: &[u32; REGION_WORDS]) -> RegionTable {
    let mut t = RegionTable {
        mu_bar_max: float(w[0]),
        closes: w[1] & FLAG_CLOSES != 0,
        empty: w[1] & FLAG_EMPTY != 0,
        ..RegionTable::EMPTY
    };
    for n in 0..BOUNDARY_NODES {
        (t.entry[n], t.exit[n]) = node_codes(w[2 + n]);
    }
    t
}

/// The word, counted from the constants' first, of the constant a [`ParamError`] names.
fn constant_word(e: &ParamError) -> usize {
    match e {
        ParamError::OutOfRange { field, .. } => match field {
            ParamField::NuPeak => 1,
            ParamField::EtaPeak => 2,
            ParamField::CoreRadius => 3,
            ParamField::SpacingFactor => 4,
            ParamField::AxialStrength => 5,
            ParamField::InPlaneAgeOffset => 6,
            ParamField::InPlaneTransport => 7,
            // The ring count and the blades are not constants' words (the blades are checked
            // as the rotor's word 5 first; the rings are 2 and 3, fixed).
            ParamField::KGamma
            | ParamField::Rings
            | ParamField::Blades
            | ParamField::Kappa
            | ParamField::IncrementScale => 0,
        },
        // The loop gain N k_Γ k_ring(0, δ): k_Γ's word.
        ParamError::LoopGainTooLarge { .. } => 0,
    }
}

/// The first word of `words` (at index `at` of the tables) that fails `ok`, as an error (a
/// function pointer, not a generic: one copy in a firmware image).
fn each(at: usize, words: &[u32], ok: fn(u32) -> bool) -> Result<(), TablesError> {
    match words.iter().position(|w| !ok(*w)) {
        Some(i) => Err(TablesError::Malformed { word: (at + i) as u16 }),
        None => Ok(()),
    }
}

/// The format checks of one region table at word `at`: flags 0–3 with no other bit, an empty
/// region all zeros, else μ̄ finite inside the search's range and each node's η inside it,
/// entry above exit.
fn check_region(at: usize, w: &[u32; REGION_WORDS]) -> Result<(), TablesError> {
    if w[1] & !(FLAG_CLOSES | FLAG_EMPTY) != 0 {
        return Err(TablesError::Malformed { word: (at + 1) as u16 });
    }
    if w[1] & FLAG_EMPTY != 0 {
        // No region: μ̄ and η all zero, as the search writes an empty table.
        each(at, &w[..1], |v| v == 0)?;
        return each(at + 2, &w[2..], |v| v == 0);
    }
    each(at, &w[..1], |v| float(v) > 0.0 && float(v) <= MU_BAR_SCAN_MAX)?;
    // Each node's η inside the search's range, entry above exit: on the codes, the same test
    // (a code's η is exact, and the range's ends are codes), a few instructions a word.
    for (i, &v) in w[2..].iter().enumerate() {
        let (e, x) = node_codes(v);
        let (e, x) = (e.to_bits(), x.to_bits());
        if !((CODE_BOTTOM..=CODE_TOP).contains(&e) && (CODE_BOTTOM..=CODE_TOP).contains(&x) && e >= x) {
            return Err(TablesError::Malformed { word: (at + 2 + i) as u16 });
        }
    }
    Ok(())
}

/// The codes of [`ETA_BOTTOM`] and [`ETA_TOP`] (exact: both are multiples of the code's unit).
const CODE_BOTTOM: i16 = -24576;
const CODE_TOP: i16 = 4096;
const _: () = assert!(CODE_BOTTOM as f32 * ETA_UNIT == ETA_BOTTOM && CODE_TOP as f32 * ETA_UNIT == ETA_TOP);

impl BoundaryTables {
    /// Computes the tables for `rotor` and `constants` at [`CT_NODES`] C_T uniform in
    /// sqrt(C_T) over [`ct_lo`, `ct_hi`], with their CRC. Ground or host use: two boundary
    /// searches per node (about 0.2 s on a desktop, some 2 × 10^9 instructions on a
    /// Cortex-M4F); firmware compiles in the tables this writes instead (`host-sim boundary
    /// --emit rust|c`).
    pub fn compute(rotor: &Rotor, constants: RvmConstants, (ct_lo, ct_hi): (f32, f32)) -> Result<Self, ParamError> {
        let model = |rings| RingVortexModel::new(RvmConfig { constants, rings, blades: rotor.blades });
        let (m2, m3) = (model(2)?, model(3)?);
        let sigma_a = rotor.disk().sigma_a;
        let r = rotor;
        let c = &constants;
        let mut t = BoundaryTables {
            header: [TABLES_MAGIC, TABLES_LAYOUT_VERSION, CT_NODES as u32, BOUNDARY_NODES as u32],
            rotor: rotor_words(r),
            constants: constants_words(c),
            ct: [0; CT_NODES],
            regions: [[[0; REGION_WORDS]; CT_NODES]; 2],
            johnson_2005: region_words(&johnson_2005_region()),
            crc32: 0,
        };
        let (s_lo, s_hi) = (crate::support::math::sqrt(ct_lo), crate::support::math::sqrt(ct_hi));
        for k in 0..CT_NODES {
            let s = s_lo + (s_hi - s_lo) * k as f32 / (CT_NODES - 1) as f32;
            let ct = if k == 0 {
                ct_lo
            } else if k == CT_NODES - 1 {
                ct_hi
            } else {
                s * s
            };
            let warning = RegionTable::compute(&m2, sigma_a, ct);
            let mut caution = RegionTable::compute(&m3, sigma_a, ct);
            caution.enclose(&warning);
            t.ct[k] = bits(ct);
            t.regions[0][k] = region_words(&warning);
            t.regions[1][k] = region_words(&caution);
        }
        t.crc32 = t.checksum();
        Ok(t)
    }

    /// The tables from their [`TABLE_WORDS`] words (what `host-sim boundary --emit rust`
    /// writes). Nothing is checked here: [`crate::Monitor::new`] checks them.
    pub const fn from_words(words: [u32; TABLE_WORDS]) -> BoundaryTables {
        let mut t = BoundaryTables {
            header: [0; HEADER_WORDS],
            rotor: [0; ROTOR_WORDS],
            constants: [0; CONSTANTS_WORDS],
            ct: [0; CT_NODES],
            regions: [[[0; REGION_WORDS]; CT_NODES]; 2],
            johnson_2005: [0; REGION_WORDS],
            crc32: words[CRC_AT],
        };
        let mut i = 0;
        while i < CRC_AT {
            let w = words[i];
            if i < ROTOR_AT {
                t.header[i] = w;
            } else if i < CONSTANTS_AT {
                t.rotor[i - ROTOR_AT] = w;
            } else if i < CT_AT {
                t.constants[i - CONSTANTS_AT] = w;
            } else if i < REGIONS_AT {
                t.ct[i - CT_AT] = w;
            } else if i >= JOHNSON_AT {
                t.johnson_2005[i - JOHNSON_AT] = w;
            } else {
                let r = i - REGIONS_AT;
                let (table, rest) = (r / (CT_NODES * REGION_WORDS), r % (CT_NODES * REGION_WORDS));
                t.regions[table][rest / REGION_WORDS][rest % REGION_WORDS] = w;
            }
            i += 1;
        }
        t
    }

    /// Every word in layout order (the module docs).
    fn each_word(&self) -> impl Iterator<Item = &u32> {
        self.sections().into_iter().flatten().chain(core::iter::once(&self.crc32))
    }

    /// Every word in layout order (the module docs): what `host-sim boundary --emit` writes
    /// and [`BoundaryTables::from_words`] reads.
    pub fn words(&self) -> [u32; TABLE_WORDS] {
        let mut out = [0u32; TABLE_WORDS];
        for (o, w) in out.iter_mut().zip(self.each_word()) {
            *o = *w;
        }
        out
    }

    /// The words before the CRC, as the layout's sections in order.
    fn sections(&self) -> [&[u32]; 6] {
        [
            &self.header,
            &self.rotor,
            &self.constants,
            &self.ct,
            self.regions.as_flattened().as_flattened(),
            &self.johnson_2005,
        ]
    }

    /// Word `i` of the layout (the CRC for `i` ≥ the words before it). Fixed cost: at most
    /// six sections passed.
    fn word(&self, i: usize) -> u32 {
        let mut i = i;
        for s in self.sections() {
            match s.get(i) {
                Some(w) => return *w,
                None => i -= s.len(),
            }
        }
        self.crc32
    }

    /// One step of the tables' re-verification while the monitor runs: the next word into the
    /// running CRC-32, or, after the last word before the CRC, the comparison with the stored
    /// CRC-32 (then a new pass). A pass takes [`TABLE_WORDS`] steps; a corruption is found at
    /// the end of the first pass that reads the corrupted word, at most 2 × [`TABLE_WORDS`] − 1
    /// steps after it happened. Returns true once a pass has failed (latched). Fixed cost.
    #[inline(never)]
    pub(crate) fn reverify_step(&self, v: &mut Reverification) -> bool {
        let i = usize::from(v.next);
        if i < CRC_AT {
            v.crc.update_word(self.word(i));
            v.next += 1;
        } else {
            v.failed |= v.crc.finish() != self.crc32;
            *v = Reverification { failed: v.failed, ..Reverification::NEW };
        }
        v.failed
    }

    /// CRC-32 (IEEE) of the little-endian bytes of every word but the last.
    pub fn checksum(&self) -> u32 {
        let mut crc = Crc32::new();
        for s in self.sections() {
            for w in s {
                crc.update_word(*w);
            }
        }
        crc.finish()
    }

    /// The CRC-32 stored in the last word.
    pub fn stored_crc32(&self) -> u32 {
        self.crc32
    }

    /// The rotor the tables were generated for (checked tables only).
    pub fn rotor(&self) -> Rotor {
        let r = &self.rotor;
        Rotor {
            radius_m: float(r[0]),
            blades: r[1].min(u32::from(u8::MAX)) as u8,
            solidity: float(r[2]),
            lift_slope_per_rad: float(r[3]),
            twist_rad: float(r[4]),
            rotor_speed_rad_s: float(r[5]),
        }
    }

    /// The RVM constants the tables were generated for (checked tables only).
    pub fn constants(&self) -> RvmConstants {
        let c = &self.constants;
        RvmConstants {
            k_gamma: float(c[0]),
            nu_peak: float(c[1]),
            eta_peak: float(c[2]),
            core_radius: float(c[3]),
            spacing_factor: float(c[4]),
            axial_strength: float(c[5]),
            in_plane_age_offset: float(c[6]),
            in_plane_transport: float(c[7]),
        }
    }

    /// C_T at the nodes (checked tables only).
    pub fn ct_nodes(&self) -> [f32; CT_NODES] {
        self.ct.map(float)
    }

    /// Checks the words, in this order: the magic, the layout (version and node counts), the
    /// CRC-32, every field's range (rotor and constants as [`Rotor::validate`] and the RVM
    /// accept them, C_T finite, ascending, inside the model's range, each region's flags 0 or 1
    /// with no other bit, its μ̄ and η finite and inside the boundary search's ranges, entry
    /// above exit at every node, an empty region all zeros); then that they are for `rotor`
    /// and `constants` and cover C_T ∈ [`ct_lo`, `ct_hi`]. Only checked tables are decoded.
    #[inline(never)]
    pub fn check(
        &self,
        rotor: &Rotor,
        constants: &RvmConstants,
        (ct_lo, ct_hi): (f32, f32),
    ) -> Result<(), TablesError> {
        self.check_words()?;
        // Compared word for word (bit for bit): the first field that differs is named.
        let cw = rotor_words(rotor);
        if let Some(i) = (0..ROTOR_WORDS).find(|&i| self.rotor.get(i) != cw.get(i)) {
            // Word 1 (the blades) is an integer, the others f32 bits.
            let value = |w: u32| if i == 1 { w as f32 } else { float(w) };
            return Err(TablesError::RotorMismatch {
                field: Rotor::RANGES.get(i).map_or(RotorField::RadiusM, |r| r.0),
                tables: self.rotor.get(i).map_or(f32::NAN, |&w| value(w)),
                config: cw.get(i).map_or(f32::NAN, |&w| value(w)),
            });
        }
        let (tw, cw) = (self.constants, constants_words(constants));
        if let Some(i) = (0..CONSTANTS_WORDS).find(|&i| tw.get(i) != cw.get(i)) {
            const FIELDS: [ParamField; CONSTANTS_WORDS] = [
                ParamField::KGamma,
                ParamField::NuPeak,
                ParamField::EtaPeak,
                ParamField::CoreRadius,
                ParamField::SpacingFactor,
                ParamField::AxialStrength,
                ParamField::InPlaneAgeOffset,
                ParamField::InPlaneTransport,
            ];
            let at = |w: &[u32; CONSTANTS_WORDS]| w.get(i).map_or(f32::NAN, |&b| float(b));
            return Err(TablesError::ModelMismatch {
                field: FIELDS.get(i).copied().unwrap_or(ParamField::KGamma),
                tables: at(&tw),
                config: at(&cw),
            });
        }
        let (lo, hi) = (float(self.ct[0]), float(self.ct[CT_NODES - 1]));
        if lo > ct_lo || hi < ct_hi {
            return Err(TablesError::CtRange { lo, hi, need_lo: ct_lo, need_hi: ct_hi });
        }
        Ok(())
    }

    /// The format checks of [`BoundaryTables::check`], everything but the identity and the span:
    /// magic, layout, CRC-32, every field's range. Tables that pass them may be decoded
    /// ([`BoundaryTables::rotor`], [`BoundaryTables::constants`], [`BoundaryTables::ct_nodes`]).
    pub fn validate(&self) -> Result<(), TablesError> {
        self.check_words()
    }

    #[inline(never)]
    fn check_words(&self) -> Result<(), TablesError> {
        let [magic, version, ct_nodes, mu_nodes] = self.header;
        if magic != TABLES_MAGIC {
            return Err(TablesError::Magic { found: magic });
        }
        if version != TABLES_LAYOUT_VERSION || ct_nodes != CT_NODES as u32 || mu_nodes != BOUNDARY_NODES as u32 {
            return Err(TablesError::Layout { version, ct_nodes, mu_nodes });
        }
        let computed = self.checksum();
        if computed != self.crc32 {
            return Err(TablesError::Crc { stored: self.crc32, computed });
        }
        // The rotor and the constants as the configuration accepts them (word of the field).
        let bad = |i: usize| TablesError::Malformed { word: i as u16 };
        self.rotor().validate().map_err(|e| bad(ROTOR_AT + e.field as usize))?;
        if self.rotor[1] > u32::from(u8::MAX) {
            return Err(bad(ROTOR_AT + 1));
        }
        let constants = self.constants();
        for rings in [2, 3] {
            RvmConfig { constants, rings, blades: self.rotor().blades }
                .validate()
                .map_err(|e| bad(CONSTANTS_AT + constant_word(&e)))?;
        }
        each(CT_AT, &self.ct, |w| (CT_MIN..=CT_MAX).contains(&float(w)))?;
        for k in 1..CT_NODES {
            if float(self.ct[k - 1]) >= float(self.ct[k]) {
                return Err(bad(CT_AT + k));
            }
        }
        for (k, w) in self.regions.iter().flatten().enumerate() {
            check_region(REGIONS_AT + k * REGION_WORDS, w)?;
        }
        check_region(JOHNSON_AT, &self.johnson_2005)?;
        Ok(())
    }

    /// Whether (μ̄, η) lies inside Johnson 2005's zero-damping region as the tables carry it
    /// (checked tables only). Fixed cost: one interval lookup, read from the words. Out of
    /// line: the update stays one body the inliner sizes as before.
    #[inline(never)]
    pub(crate) fn inside_johnson_2005(&self, mu_bar: f32, eta: f32) -> bool {
        let w = &self.johnson_2005;
        let scalars = (float(w[0]), w[1] & FLAG_CLOSES != 0, w[1] & FLAG_EMPTY != 0);
        // k ≤ BOUNDARY_NODES − 1 (the lookup's node interval): inside the words.
        RegionTable::contains_stored(scalars, |k| node_codes(w[(2 + k).min(REGION_WORDS - 1)]), mu_bar, eta)
    }

    /// Johnson 2005's zero-damping region as the tables carry it (checked tables only).
    #[cfg(feature = "model-api")]
    pub fn johnson_2005(&self) -> RegionTable {
        region_table(&self.johnson_2005)
    }

    /// Whether `ct` lies outside the tables' span.
    pub(crate) fn outside(&self, ct: f32) -> bool {
        !(ct >= float(self.ct[0]) && ct <= float(self.ct[CT_NODES - 1]))
    }

    /// The node interval around `ct` (the last node ≤ `ct`; 0 below the span, NaN → 0) and the
    /// fraction across it, clamped to [0, 1].
    pub(crate) fn interval(&self, ct: f32) -> (usize, f32) {
        // Binary search over the ascending nodes 0 ..= N − 2: four fixed steps for 16 nodes.
        let mut i = 0;
        let mut step = CT_NODES.next_power_of_two() / 2;
        while step > 0 {
            let j = i + step;
            if j < CT_NODES - 1 && self.ct.get(j).is_some_and(|&w| float(w) <= ct) {
                i = j;
            }
            step /= 2;
        }
        let a = float(self.ct[i]);
        let b = float(self.ct[(i + 1).min(CT_NODES - 1)]);
        let f = crate::support::limits::clamp((ct - a) / (b - a), 0.0, 1.0);
        (i, if f.is_nan() { 0.0 } else { f })
    }

    /// One of the [`BLEND_STAGES`] stages of [`BoundaryTables::at`] at the node interval `i`
    /// and fraction `f` of a C_T ([`BoundaryTables::interval`]), written into `current`:
    /// stage 0 the ranges and flags, 1 the Warning η_entry nodes, 2 its η_exit, 3 and 4 the
    /// Caution's. The monitor runs one stage per sample, the interval found at stage 0 (with
    /// the scalars, the lightest), so the boundary follows C_T with a lag of up to two cycles
    /// and each sample does about the same work. Fixed cost.
    #[inline(never)]
    pub(crate) fn blend_stage(&self, (i, f): (usize, f32), stage: u8, current: &mut Criteria<RegionTable>) {
        let j = (i + 1).min(CT_NODES - 1);
        let i = i.min(CT_NODES - 1);
        let nearer = |p: f32, q: f32| if f < 0.5 { p } else { q };
        let empty = |w: &[u32; REGION_WORDS]| w[1] & FLAG_EMPTY != 0;
        // The fraction in units of 2^-15 (a region empty at either node: the nearer node's).
        type Node = [u32; REGION_WORDS];
        let fq =
            |(p, q): (&Node, &Node)| if empty(p) | empty(q) { nearer(0.0, 32768.0) } else { f * 32768.0 + 0.5 } as i32;
        let scalars = |(p, q): (&Node, &Node), into: &mut RegionTable| {
            let (pm, qm) = (float(p[0]), float(q[0]));
            if empty(p) | empty(q) {
                let flags = if f < 0.5 { p[1] } else { q[1] };
                into.mu_bar_max = nearer(pm, qm);
                (into.closes, into.empty) = (flags & FLAG_CLOSES != 0, flags & FLAG_EMPTY != 0);
            } else {
                into.mu_bar_max = pm + (qm - pm) * f;
                (into.closes, into.empty) = (p[1] & q[1] & FLAG_CLOSES != 0, false);
            }
        };
        let [w, c] = &self.regions;
        let (warning, caution) = ((&w[i], &w[j]), (&c[i], &c[j]));
        if stage == 0 {
            scalars(warning, &mut current.warning);
            scalars(caution, &mut current.caution);
            return;
        }
        // Stages 1 and 3 share one copy of the η_entry loop, 2 and 4 one of the η_exit loop.
        let (pair, table) = if stage <= 2 { (warning, &mut current.warning) } else { (caution, &mut current.caution) };
        if stage % 2 == 1 {
            blend_codes::<0>(pair, fq(pair), &mut table.entry);
        } else {
            blend_codes::<16>(pair, fq(pair), &mut table.exit);
        }
    }

    /// The Warning and Caution tables at `ct`, interpolated linearly in C_T between the two
    /// nodes around it, node by node (each table's nodes sit at the same fractions of its μ̄
    /// range, so the blend moves the closing point too); clamped to the end nodes outside the
    /// span. A region empty at either node is taken from the nearer node.
    pub(crate) fn blended(&self, ct: f32) -> Criteria<RegionTable> {
        let mut t = Criteria { warning: RegionTable::EMPTY, caution: RegionTable::EMPTY };
        let at = self.interval(ct);
        for stage in 0..BLEND_STAGES {
            self.blend_stage(at, stage, &mut t);
        }
        t
    }

    /// The Warning and Caution tables the monitor uses at `ct` (interpolated between the C_T
    /// nodes) and whether `ct` lies outside the tables' span (then the nearer end's).
    #[cfg(feature = "model-api")]
    pub fn at(&self, ct: f32) -> (Criteria<RegionTable>, bool) {
        (self.blended(ct), self.outside(ct))
    }

    /// The Warning and Caution tables at C_T node `k` (the last node for a larger `k`).
    #[cfg(feature = "model-api")]
    pub fn node(&self, k: usize) -> Criteria<RegionTable> {
        Criteria { warning: self.node_table(0, k), caution: self.node_table(1, k) }
    }

    /// Table `t` (0 Warning, 1 Caution) at C_T node `k` (the last node for a larger `k`).
    pub(crate) fn node_table(&self, t: usize, k: usize) -> RegionTable {
        region_table(&self.regions[t.min(1)][k.min(CT_NODES - 1)])
    }
}
