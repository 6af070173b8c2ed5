//! `host-sim boundary --emit rust|c --out FILE`: the monitor's boundary tables across the
//! configuration's C_T range ([`vrs_monitor::monitor::BoundaryTables`]), generated on the
//! ground and written as a constant for firmware to compile in, with a provenance header
//! (rotor, preset, C_T range, generator version, CRC-32). The CRC-32 is computed here with the
//! `crc` crate over the crate's byte serialisation (`BoundaryTables::for_each_byte`) and checked
//! against the crate's own ([`vrs_monitor::monitor::BoundaryTables::checksum`]) before writing,
//! so the two implementations vouch for each other.

use clap::ValueEnum;
use std::fmt::Write as _;
use vrs_monitor::inflow::params::RvmConstants;
use vrs_monitor::monitor::BoundaryTables;
use vrs_monitor::rotor::Rotor;
use vrs_monitor::stability::boundary::RegionTable;

/// The language of the emitted constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Language {
    /// A `pub static` of `vrs_monitor::monitor::BoundaryTables`.
    Rust,
    /// A `const vrs_boundary_tables_t` initialiser for the C ABI (`ffi/include/vrs_monitor.h`).
    C,
}

/// CRC-32 (IEEE) of the tables' bytes with the `crc` crate.
pub fn crc32(t: &BoundaryTables) -> u32 {
    let crc = crc::Crc::<u32>::new(&crc::CRC_32_ISO_HDLC);
    let mut d = crc.digest();
    t.for_each_byte(|b| d.update(b));
    d.finalize()
}

/// Computes the tables for `rotor` and `constants` over `ct_range`, checks both CRCs agree.
pub fn compute(rotor: &Rotor, constants: RvmConstants, ct_range: (f32, f32)) -> Result<BoundaryTables, String> {
    let t = BoundaryTables::compute(rotor, constants, ct_range).map_err(|e| e.to_string())?;
    let ours = crc32(&t);
    if ours != t.crc32 {
        return Err(format!("CRC-32 disagree: crc crate {ours:#010x}, vrs-monitor {:#010x}", t.crc32));
    }
    Ok(t)
}

/// An f32 literal that reads back to the same bits (Rust's shortest round-trip form).
fn f(v: f32) -> String {
    let s = format!("{v:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// A literal in `lang`: C floats carry the `f` suffix.
fn lit(v: f32, lang: Language) -> String {
    match lang {
        Language::Rust => f(v),
        Language::C => format!("{}f", f(v)),
    }
}

fn list(v: &[f32], lang: Language) -> String {
    v.iter().map(|x| lit(*x, lang)).collect::<Vec<_>>().join(", ")
}

/// A struct literal from (field, value) pairs: named fields in Rust (`Type { a: 1.0, .. }`),
/// positional in C (`{ 1.0f, .. }`).
fn record(lang: Language, ty: &str, fields: &[(&str, String)]) -> String {
    match lang {
        Language::Rust => {
            let body: Vec<String> = fields.iter().map(|(n, v)| format!("{n}: {v}")).collect();
            format!("{ty} {{ {} }}", body.join(", "))
        }
        Language::C => {
            let body: Vec<&str> = fields.iter().map(|(_, v)| v.as_str()).collect();
            format!("{{ {} }}", body.join(", "))
        }
    }
}

fn array(lang: Language, items: &str) -> String {
    match lang {
        Language::Rust => format!("[{items}]"),
        Language::C => format!("{{ {items} }}"),
    }
}

/// The file: provenance header, then the constant `name`.
pub fn emit(lang: Language, name: &str, t: &BoundaryTables, provenance: &[(&str, String)]) -> String {
    let mut s = String::from("// Boundary tables generated on the ground by host-sim (do not edit).\n");
    for (k, v) in provenance {
        writeln!(s, "// {k}: {v}").ok();
    }
    writeln!(s, "// CRC-32 (IEEE) of the contents: {:#010x}", t.crc32).ok();
    let (r, k) = (&t.rotor, &t.constants);
    let rotor = record(
        lang,
        "Rotor",
        &[
            ("radius_m", lit(r.radius_m, lang)),
            ("blades", r.blades.to_string()),
            ("solidity", lit(r.solidity, lang)),
            ("lift_slope_per_rad", lit(r.lift_slope_per_rad, lang)),
            ("twist_rad", lit(r.twist_rad, lang)),
            ("rotor_speed_rad_s", lit(r.rotor_speed_rad_s, lang)),
        ],
    );
    let constants = record(
        lang,
        "RvmConstants",
        &[
            ("k_gamma", lit(k.k_gamma, lang)),
            ("nu_peak", lit(k.nu_peak, lang)),
            ("eta_peak", lit(k.eta_peak, lang)),
            ("core_radius", lit(k.core_radius, lang)),
            ("spacing_factor", lit(k.spacing_factor, lang)),
            ("axial_strength", lit(k.axial_strength, lang)),
            ("in_plane_age_offset", lit(k.in_plane_age_offset, lang)),
        ],
    );
    let table = |x: &RegionTable| {
        record(
            lang,
            "RegionTable",
            &[
                ("mu_bar_max", lit(x.mu_bar_max, lang)),
                ("closes", x.closes.to_string()),
                ("empty", x.empty.to_string()),
                ("eta_entry", array(lang, &list(&x.eta_entry, lang))),
                ("eta_exit", array(lang, &list(&x.eta_exit, lang))),
            ],
        )
    };
    let tables = |v: &[RegionTable]| {
        let rows: Vec<String> = v.iter().map(|x| format!("        {},\n", table(x))).collect();
        match lang {
            Language::Rust => format!("[\n{}    ]", rows.concat()),
            Language::C => format!("{{\n{}    }}", rows.concat()),
        }
    };
    let crc = match lang {
        Language::Rust => format!("{:#010x}", t.crc32),
        Language::C => format!("{:#010x}u", t.crc32),
    };
    let body = record(
        lang,
        "BoundaryTables",
        &[
            ("rotor", rotor),
            ("constants", constants),
            ("ct", array(lang, &list(&t.ct, lang))),
            ("warning", tables(&t.warning)),
            ("caution", tables(&t.caution)),
            ("crc32", crc),
        ],
    );
    match lang {
        Language::Rust => writeln!(
            s,
            "\nuse vrs_monitor::inflow::params::RvmConstants;\nuse vrs_monitor::monitor::BoundaryTables;\n\
             use vrs_monitor::rotor::Rotor;\nuse vrs_monitor::stability::boundary::RegionTable;\n\n\
             /// The boundary tables (see the header).\n#[rustfmt::skip]\npub static {name}: BoundaryTables = {body};"
        ),
        Language::C => writeln!(s, "\n#include \"vrs_monitor.h\"\n\nconst VrsBoundaryTables {name} = {body};"),
    }
    .ok();
    s
}
