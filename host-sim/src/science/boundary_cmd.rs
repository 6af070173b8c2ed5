//! `host-sim boundary`: the heave-stability (VRS) boundary of a rotor for each ring count, as
//! a table, JSON and an SVG in V_x/V_h – V_z/V_h axes, with Johnson's 2005 zero-damping region.

use crate::plot::{palette, region_plot, Region};
use crate::presets;
use clap::Args as ClapArgs;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;
use vrs_ground::tables::{self as ground_tables, Language, Request, Span};
use vrs_monitor::inflow::johnson2005;
use vrs_monitor::stability::boundary::{RegionTable, BOUNDARY_NODES};

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Rotor: dauphin, castles-gray, a rotor TOML file, or a JSBSim FGRotor or aircraft file (.xml).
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
    pub emit: Option<Emit>,
    /// C_T range of the emitted tables, LO,HI (within 0.0001 to 0.05, the model's range;
    /// default: the C_T range of the operating envelope, see --mass-kg ...).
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

/// The language of `--emit`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Emit {
    /// A `pub static` of `vrs_monitor::BoundaryTables`.
    Rust,
    /// A `const VrsBoundaryTables` for the C ABI, linkable from C and C++.
    C,
}

impl Emit {
    /// The ground library's language.
    pub fn language(self) -> Language {
        match self {
            Emit::Rust => Language::Rust,
            Emit::C => Language::C,
        }
    }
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

/// The span the flags give: `--ct-range`, or the envelope (each pair the rotor's default where
/// not given).
fn span(a: &Args, r: &vrs_ground::presets::RotorPreset) -> Span {
    match a.ct_range {
        Some((lo, hi)) => Span::CtRange(lo, hi),
        None => Span::Envelope(ground_tables::envelope(
            r,
            a.mass_kg,
            a.density_kg_m3,
            a.load_factor,
            a.rotor_speed_fraction,
        )),
    }
}

/// `--emit`: the tables across C_T, written to `--out`.
fn emit(a: &Args, lang: Language) -> Result<(), String> {
    let path = a.out.as_ref().ok_or("--emit needs --out FILE")?;
    let rotor = presets::rotor(&a.rotor)?;
    let request = Request::new(&a.rotor, &a.preset, Some(span(a, &rotor)))?;
    eprintln!("boundary: computing the tables (two boundary searches at each of {} C_T nodes)", vrs_monitor::CT_NODES);
    let e = request.emit(lang, &a.name, &path.display().to_string())?;
    let (lo, hi) = e.ct_range;
    if path.as_os_str() == "-" {
        print!("{}", e.text);
        eprintln!("C_T range {lo} .. {hi} ({}); CRC-32 {:#010x}", e.how, e.tables.stored_crc32());
        return Ok(());
    }
    let mut f = crate::science::replay::OutputFile::create(path, std::path::Path::new(""))?;
    std::io::Write::write_all(&mut f, e.text.as_bytes())
        .map_err(|err| format!("cannot write {}: {err}", path.display()))?;
    f.persist()?;
    println!("C_T range {lo} .. {hi} ({})", e.how);
    println!("wrote {} (CRC-32 {:#010x})", path.display(), e.tables.stored_crc32());
    Ok(())
}

pub fn run(a: &Args) -> Result<(), String> {
    if let Some(lang) = a.emit {
        return emit(a, lang.language());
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
