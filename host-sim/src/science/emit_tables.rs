//! `host-sim boundary --emit rust|c --out FILE`: the monitor's boundary tables across the
//! configuration's C_T range ([`vrs_monitor::BoundaryTables`]), generated on the ground and
//! written as a constant for firmware to compile in, with a provenance header (rotor, preset,
//! C_T range, generator version, CRC-32) and each group of words annotated with the values it
//! holds. The CRC-32 is computed here with the `crc` crate over the words' little-endian bytes
//! and checked against the crate's own ([`vrs_monitor::BoundaryTables::checksum`]) before
//! writing, so the two implementations vouch for each other.

use clap::ValueEnum;
use std::fmt::Write as _;
use vrs_monitor::monitor::boundaries::REGION_WORDS;
use vrs_monitor::stability::boundary::ETA_UNIT;
use vrs_monitor::{BoundaryTables, Rotor, RvmConstants, BOUNDARY_NODES, CT_NODES, TABLE_WORDS};

/// The language of the emitted constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Language {
    /// A `pub static` of `vrs_monitor::BoundaryTables`.
    Rust,
    /// A `const VrsBoundaryTables` initialiser for the C ABI (`ffi/include/vrs_monitor.h`).
    C,
}

/// CRC-32 (IEEE) of every word but the last, as little-endian bytes, with the `crc` crate.
pub fn crc32(t: &BoundaryTables) -> u32 {
    let crc = crc::Crc::<u32>::new(&crc::CRC_32_ISO_HDLC);
    let mut d = crc.digest();
    for w in &t.words()[..TABLE_WORDS - 1] {
        d.update(&w.to_le_bytes());
    }
    d.finalize()
}

/// Computes the tables for `rotor` and `constants` over `ct_range`, checks both CRCs agree.
pub fn compute(rotor: &Rotor, constants: RvmConstants, ct_range: (f32, f32)) -> Result<BoundaryTables, String> {
    let t = BoundaryTables::compute(rotor, constants, ct_range).map_err(|e| e.to_string())?;
    let ours = crc32(&t);
    if ours != t.stored_crc32() {
        return Err(format!("CRC-32 disagree: crc crate {ours:#010x}, vrs-monitor {:#010x}", t.stored_crc32()));
    }
    Ok(t)
}

/// An f32 as Rust's shortest round-trip form.
fn f(v: f32) -> String {
    format!("{v:?}")
}

fn floats(v: &[u32]) -> String {
    v.iter().map(|w| f(f32::from_bits(*w))).collect::<Vec<_>>().join(", ")
}

/// The η of one half of the node words (low: entry, high: exit), to the stored resolution.
fn etas(v: &[u32], high: bool) -> String {
    v.iter()
        .map(|w| {
            let code = if high { (w >> 16) as u16 } else { *w as u16 };
            format!("{:.5}", f32::from(code as i16) * ETA_UNIT)
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The file: provenance header, then the constant `name`, one commented group of words per
/// field group of the layout.
pub fn emit(lang: Language, name: &str, t: &BoundaryTables, provenance: &[(&str, String)]) -> String {
    let mut s = String::from("// Boundary tables generated on the ground by host-sim (do not edit).\n");
    for (k, v) in provenance {
        writeln!(s, "// {k}: {v}").ok();
    }
    writeln!(s, "// CRC-32 (IEEE) of the contents: {:#010x}", t.stored_crc32()).ok();
    let w = t.words();
    let region = REGION_WORDS;
    let (rotor_at, constants_at, ct_at) = (4, 10, 18);
    let regions_at = ct_at + CT_NODES;
    // (comment, words) groups in layout order.
    let mut groups: Vec<(String, &[u32])> = vec![
        (
            format!("header: magic \"VRSB\", layout version {}, {} C_T nodes, {} mu_bar nodes", w[1], w[2], w[3]),
            &w[..4],
        ),
        (
            format!(
                "rotor: radius_m {}, blades {}, solidity {}, lift_slope_per_rad {}, twist_rad {}, rotor_speed_rad_s {}",
                f(f32::from_bits(w[rotor_at])),
                w[rotor_at + 1],
                f(f32::from_bits(w[rotor_at + 2])),
                f(f32::from_bits(w[rotor_at + 3])),
                f(f32::from_bits(w[rotor_at + 4])),
                f(f32::from_bits(w[rotor_at + 5]))
            ),
            &w[rotor_at..constants_at],
        ),
        (
            format!(
                "constants: k_gamma, nu_peak, eta_peak, core_radius, spacing_factor, axial_strength, \
                 in_plane_age_offset, in_plane_transport = {}",
                floats(&w[constants_at..ct_at])
            ),
            &w[constants_at..ct_at],
        ),
        (format!("C_T at the nodes: {}", floats(&w[ct_at..regions_at])), &w[ct_at..regions_at]),
    ];
    let ct = t.ct_nodes();
    for (table, label) in ["Warning (N = 2)", "Caution (N = 3)"].iter().enumerate() {
        for (k, c) in ct.iter().enumerate().take(CT_NODES) {
            let at = regions_at + (table * CT_NODES + k) * region;
            let r = &w[at..at + region];
            let flags = match r[1] {
                0 => "open at its end".to_string(),
                1 => "closes".to_string(),
                2 | 3 => "no region".to_string(),
                other => format!("flags {other}"),
            };
            groups.push((
                format!(
                    "{label} at C_T {}: mu_bar_max {}, {flags}; (entry, exit) per mu_bar node, eta_entry {}; eta_exit {}",
                    f(*c),
                    f(f32::from_bits(r[0])),
                    etas(&r[2..2 + BOUNDARY_NODES], false),
                    etas(&r[2..2 + BOUNDARY_NODES], true)
                ),
                r,
            ));
        }
    }
    let johnson_at = regions_at + 2 * CT_NODES * region;
    let r = &w[johnson_at..johnson_at + region];
    groups.push((
        format!(
            "Johnson 2005 zero-damping region (published constants, every C_T): mu_bar_max {}; eta_entry {}; eta_exit {}",
            f(f32::from_bits(r[0])),
            etas(&r[2..2 + BOUNDARY_NODES], false),
            etas(&r[2..2 + BOUNDARY_NODES], true)
        ),
        r,
    ));
    groups.push(("CRC-32".to_string(), &w[TABLE_WORDS - 1..]));
    let mut body = String::new();
    for (comment, words) in &groups {
        match lang {
            Language::Rust => writeln!(body, "    // {comment}"),
            Language::C => writeln!(body, "    /* {comment} */"),
        }
        .ok();
        for row in words.chunks(8) {
            let items: Vec<String> = row
                .iter()
                .map(|v| match lang {
                    Language::Rust => format!("{v:#010x},"),
                    Language::C => format!("{v:#010x}u,"),
                })
                .collect();
            writeln!(body, "    {}", items.join(" ")).ok();
        }
    }
    match lang {
        Language::Rust => writeln!(
            s,
            "\nuse vrs_monitor::BoundaryTables;\n\n\
             /// The boundary tables (see the header; the layout: `vrs_monitor::BoundaryTables`).\n\
             #[rustfmt::skip]\npub static {name}: BoundaryTables = BoundaryTables::from_words([\n{body}]);"
        ),
        Language::C => writeln!(
            s,
            "\n#include \"vrs_monitor.h\"\n\n/* The boundary tables (see the header; the layout: vrs_monitor.h). */\n\
             const VrsBoundaryTables {name} = {{ {{\n{body}}} }};"
        ),
    }
    .ok();
    s
}
