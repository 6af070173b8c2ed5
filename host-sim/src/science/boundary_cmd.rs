//! `host-sim boundary`: the heave-stability (VRS) boundary of a rotor for each ring count, as
//! a table, JSON and an SVG in V_x/V_h – V_z/V_h axes, with Johnson's 2005 zero-damping region.

use crate::plot::{palette, region_plot, Region};
use crate::presets;
use crate::science::emit_tables;
use clap::Args as ClapArgs;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;
use vrs_monitor::inflow::johnson2005;
use vrs_monitor::monitor::MonitorConfig;
use vrs_monitor::stability::boundary::{RegionTable, BOUNDARY_NODES};

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Rotor: dauphin, castles-gray, or a rotor TOML file.
    #[arg(long, default_value = "dauphin")]
    pub rotor: String,
    /// Model constants: paper, calibrated, or a preset TOML file.
    #[arg(long, default_value = "calibrated")]
    pub preset: String,
    /// Ring counts, comma-separated (each 0 to 4).
    #[arg(long, value_delimiter = ',', default_values_t = [2u8, 3], value_parser = clap::value_parser!(u8).range(0..=4))]
    pub rings: Vec<u8>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
    /// Write boundary.json and boundary.svg into this folder (with --emit: the file to write,
    /// `-` for standard output).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the monitor's boundary tables across the C_T range (N = 2 and 3, the preset's
    /// constants) as a constant for firmware, in this language, to --out.
    #[arg(long, value_enum)]
    pub emit: Option<emit_tables::Language>,
    /// C_T range of the emitted tables, LO,HI (within 0.0005 to 0.05; default: the C_T range
    /// of the operating envelope, see --mass-kg ...).
    #[arg(long, value_parser = crate::flags::pair_in_range(vrs_monitor::support::limits::CT_MIN, vrs_monitor::support::limits::CT_MAX, false),
          conflicts_with_all = ["mass_kg", "density_kg_m3", "load_factor", "rotor_speed_fraction"])]
    pub ct_range: Option<(f32, f32)>,
    /// Operating envelope of the emitted tables: mass range, kg, LO,HI (0.1 to 1e5; default:
    /// the Dauphin's 2000,5500 scaled to the rotor preset's nominal mass).
    #[arg(long, value_parser = crate::flags::pair_in_range(0.1, 1.0e5, true))]
    pub mass_kg: Option<(f32, f32)>,
    /// Envelope: air density range, kg/m³, LO,HI (0.3 to 1.5; default 0.7,1.4).
    #[arg(long, value_parser = crate::flags::pair_in_range(0.3, 1.5, true))]
    pub density_kg_m3: Option<(f32, f32)>,
    /// Envelope: load factor range, LO,HI (0.2 to 4; default 0.8,1.5).
    #[arg(long, value_parser = crate::flags::pair_in_range(0.2, 4.0, true))]
    pub load_factor: Option<(f32, f32)>,
    /// Envelope: rotor speed range as a fraction of the nominal, LO,HI (0.3 to 2; default
    /// 0.95,1.05).
    #[arg(long, value_parser = crate::flags::pair_in_range(0.3, 2.0, true))]
    pub rotor_speed_fraction: Option<(f32, f32)>,
    /// Name of the emitted constant (a C and Rust identifier).
    #[arg(long, default_value = "VRS_BOUNDARY_TABLES", value_parser = crate::flags::identifier)]
    pub name: String,
}

#[derive(Serialize, Clone)]
pub struct PointOut {
    pub mu_bar: f32,
    pub eta_entry: f32,
    pub eta_exit: f32,
}

#[derive(Serialize, Clone)]
pub struct BoundaryOut {
    pub rings: u8,
    pub points: Vec<PointOut>,
    /// μ̄ where the region closes; null when empty or still open at μ̄ = 3.
    pub closes_at_mu_bar: Option<f32>,
    pub empty: bool,
    /// Wall time of the boundary search on this machine, ms (host f32 code).
    pub compute_ms: f64,
}

#[derive(Serialize)]
pub struct Out {
    pub rotor: String,
    pub preset: String,
    pub ct: f32,
    pub v_h_m_s: f32,
    pub boundaries: Vec<BoundaryOut>,
    /// Set when the Warning (N = 2) or Caution (N = 3) region is empty at this C_T: a monitor
    /// with this preset cannot raise that level here.
    pub monitor_cannot_warn: Option<String>,
    pub johnson_2005: Vec<PointOut>,
}

/// Computes the boundaries of `rings` for a rotor and model preset.
pub fn compute(rotor: &str, preset: &str, rings: &[u8]) -> Result<Out, String> {
    let r = presets::rotor(rotor)?;
    let p = presets::model(preset)?;
    let mut boundaries = Vec::new();
    for &n in rings {
        let m = p.model(n, r.rotor.blades)?;
        let t0 = Instant::now();
        let t = RegionTable::compute(&m, r.sigma_a(), r.ct());
        let compute_ms = t0.elapsed().as_secs_f64() * 1e3;
        boundaries.push(table_out(n, &t, compute_ms));
    }
    let johnson_2005 = (0..=19)
        .filter_map(|i| {
            let mu = 0.05 * i as f32;
            johnson2005::zero_damping_points(mu).map(|(n, x)| PointOut { mu_bar: mu, eta_entry: n, eta_exit: x })
        })
        .chain(std::iter::once(PointOut { mu_bar: johnson2005::V_XM, eta_entry: -0.975, eta_exit: -0.975 }))
        .collect();
    let empty = |n: u8| boundaries.iter().find(|b| b.rings == n).map(|b| b.empty);
    let here = format!("at C_T {:.5}", r.ct());
    let monitor_cannot_warn = match (empty(2), empty(3)) {
        (Some(true), Some(true)) => Some(format!("the Warning (N = 2) and Caution (N = 3) regions are empty {here}")),
        (Some(true), _) => Some(format!("the Warning (N = 2) region is empty {here}")),
        (_, Some(true)) => Some(format!("the Caution (N = 3) region is empty {here}")),
        _ => None,
    }
    .map(|why| format!("preset {}: {why}", p.name));
    Ok(Out {
        rotor: r.name.clone(),
        preset: p.name.clone(),
        ct: r.ct(),
        v_h_m_s: r.v_h_m_s(),
        boundaries,
        monitor_cannot_warn,
        johnson_2005,
    })
}

fn table_out(rings: u8, t: &RegionTable, compute_ms: f64) -> BoundaryOut {
    let points = if t.empty {
        Vec::new()
    } else {
        (0..BOUNDARY_NODES)
            .map(|i| PointOut { mu_bar: t.node_mu_bar(i), eta_entry: t.node(i).0, eta_exit: t.node(i).1 })
            .collect()
    };
    BoundaryOut {
        rings,
        points,
        closes_at_mu_bar: (!t.empty && t.closes).then_some(t.mu_bar_max),
        empty: t.empty,
        compute_ms,
    }
}

/// The boundary regions as plot outlines (entry from μ̄ = 0 out, exit back).
/// A region's closed outline: the entries in μ̄ order, then the exits back.
pub fn outline(pts: &[PointOut]) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = pts.iter().map(|p| (f64::from(p.mu_bar), f64::from(p.eta_entry))).collect();
    v.extend(pts.iter().rev().map(|p| (f64::from(p.mu_bar), f64::from(p.eta_exit))));
    v
}

pub fn regions(out: &Out) -> Vec<Region> {
    let mut r: Vec<Region> = out
        .boundaries
        .iter()
        .enumerate()
        .filter(|(_, b)| !b.empty)
        .map(|(k, b)| Region {
            label: format!("RVM, {} rings ({})", b.rings, out.preset),
            outline: outline(&b.points),
            color: palette(k + 2),
            dashed: false,
        })
        .collect();
    r.push(Region {
        label: "Johnson 2005 zero damping".into(),
        outline: outline(&out.johnson_2005),
        color: plotters::style::RGBColor(0, 0, 0),
        dashed: true,
    });
    r
}

/// The C_T range of the emitted tables, and how it was chosen (for the output).
fn emit_range(a: &Args, r: &presets::RotorPreset) -> (f32, f32, String) {
    if let Some((lo, hi)) = a.ct_range {
        return (lo, hi, "given".into());
    }
    let d = r.operating();
    let envelope = vrs_monitor::OperatingRange {
        mass_kg: a.mass_kg.unwrap_or(d.mass_kg),
        density_kg_m3: a.density_kg_m3.unwrap_or(d.density_kg_m3),
        load_factor: a.load_factor.unwrap_or(d.load_factor),
        rotor_speed_fraction: a.rotor_speed_fraction.unwrap_or(d.rotor_speed_fraction),
    };
    let (lo, hi) =
        MonitorConfig { operating: envelope, ..r.monitor_config(vrs_monitor::RvmConstants::CALIBRATED) }.ct_range();
    let e = envelope;
    let why = format!(
        "from the envelope: mass {}..{} kg, density {}..{} kg/m3, load factor {}..{}, rotor speed {}..{} x {} rad/s",
        e.mass_kg.0,
        e.mass_kg.1,
        e.density_kg_m3.0,
        e.density_kg_m3.1,
        e.load_factor.0,
        e.load_factor.1,
        e.rotor_speed_fraction.0,
        e.rotor_speed_fraction.1,
        r.rotor.rotor_speed_rad_s
    );
    (lo, hi, why)
}

/// The command line that writes exactly this file again (every flag that shapes it).
fn emit_command(a: &Args, lang: emit_tables::Language, out: &std::path::Path) -> String {
    let mut c = format!(
        "host-sim boundary --rotor {} --preset {} --emit {}",
        a.rotor,
        a.preset,
        format!("{lang:?}").to_lowercase()
    );
    let pair = |(lo, hi): (f32, f32)| format!("{lo:?},{hi:?}");
    for (flag, v) in [
        ("--ct-range", a.ct_range),
        ("--mass-kg", a.mass_kg),
        ("--density-kg-m3", a.density_kg_m3),
        ("--load-factor", a.load_factor),
        ("--rotor-speed-fraction", a.rotor_speed_fraction),
    ] {
        if let Some(v) = v {
            c.push_str(&format!(" {flag} {}", pair(v)));
        }
    }
    c.push_str(&format!(" --name {} --out {}", a.name, out.display()));
    c
}

/// `--emit`: the tables across C_T, written to `--out`.
fn emit(a: &Args, lang: emit_tables::Language) -> Result<(), String> {
    let path = a.out.as_ref().ok_or("--emit needs --out FILE")?;
    let Emitted { text, tables: t, ct_range: (lo, hi), how } = emitted(a, lang, path)?;
    if path.as_os_str() == "-" {
        print!("{text}");
        eprintln!("C_T range {lo} .. {hi} ({how}); CRC-32 {:#010x}", t.stored_crc32());
        return Ok(());
    }
    let mut f = crate::science::replay::OutputFile::create(path, std::path::Path::new(""))?;
    std::io::Write::write_all(&mut f, text.as_bytes()).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    f.persist()?;
    println!("C_T range {lo} .. {hi} ({how})");
    println!("wrote {} (CRC-32 {:#010x})", path.display(), t.stored_crc32());
    Ok(())
}

/// An emitted tables file and what it holds.
pub struct Emitted {
    /// The file's text.
    pub text: String,
    /// The tables in it.
    pub tables: vrs_monitor::BoundaryTables,
    /// Its C_T range.
    pub ct_range: (f32, f32),
    /// How the range was chosen.
    pub how: String,
}

/// The file `--emit LANG --out PATH` writes for `a` (its header names that command).
pub fn emitted(a: &Args, lang: emit_tables::Language, path: &std::path::Path) -> Result<Emitted, String> {
    let r = presets::rotor(&a.rotor)?;
    let p = presets::model(&a.preset)?;
    let (lo, hi, how) = emit_range(a, &r);
    let (min, max) = (vrs_monitor::support::limits::CT_MIN, vrs_monitor::support::limits::CT_MAX);
    if !(lo >= min && hi <= max && lo < hi) {
        return Err(format!("C_T range {lo}..{hi} ({how}): the tables need {min} <= LO < HI <= {max}"));
    }
    let range = (lo, hi);
    let t = emit_tables::compute(&r.rotor, p.constants, range)?;
    let provenance = [
        ("command", emit_command(a, lang, path)),
        ("rotor", r.name.clone()),
        ("preset", p.name.clone()),
        ("C_T range", format!("{lo:?} .. {hi:?} ({how}; {} nodes, uniform in sqrt(C_T))", vrs_monitor::CT_NODES)),
        ("generator", format!("host-sim {}", env!("CARGO_PKG_VERSION"))),
    ];
    let text = emit_tables::emit(lang, &a.name, &t, &provenance);
    Ok(Emitted { text, tables: t, ct_range: range, how })
}

pub fn run(a: &Args) -> Result<(), String> {
    if let Some(lang) = a.emit {
        return emit(a, lang);
    }
    let out = compute(&a.rotor, &a.preset, &a.rings)?;
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        crate::written::json_file(&dir.join("boundary.json"), &out)?;
        let title = format!("VRS boundary (Z_w > 0), rotor {}, preset {}, C_T = {:.4}", out.rotor, out.preset, out.ct);
        region_plot(&dir.join("boundary.svg"), &title, "V_x / V_h", "V_z / V_h (climb positive)", &regions(&out))?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
        return Ok(());
    }
    println!(
        "VRS boundary: rotor {}, preset {}, C_T = {:.5}, V_h = {:.2} m/s",
        out.rotor, out.preset, out.ct, out.v_h_m_s
    );
    if let Some(why) = &out.monitor_cannot_warn {
        println!("  NOTE: a monitor cannot warn here: {why}");
    }
    for b in &out.boundaries {
        if b.empty {
            println!("  N = {}: no heave instability anywhere (empty boundary)", b.rings);
            continue;
        }
        let closes = b
            .closes_at_mu_bar
            .map_or("does not close by mu_bar = 3".to_string(), |m| format!("closes at mu_bar = {m:.3}"));
        println!("  N = {}: {closes} (search {:.1} ms)", b.rings, b.compute_ms);
        println!("    {:>8} {:>10} {:>10}", "mu_bar", "eta_entry", "eta_exit");
        for p in &b.points {
            println!("    {:>8.3} {:>10.3} {:>10.3}", p.mu_bar, p.eta_entry, p.eta_exit);
        }
    }
    if let Some(dir) = &a.out {
        println!("wrote {} and {}", dir.join("boundary.json").display(), dir.join("boundary.svg").display());
    }
    Ok(())
}
