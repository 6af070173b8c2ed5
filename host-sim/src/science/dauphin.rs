//! `host-sim dauphin`: the Dauphin SA 365N study — inflow curves at the flight-test speeds,
//! the N = 2 / N = 3 boundaries beside Johnson's zero-damping region, the six constant-V_x
//! test descents replayed through the monitor, the check of the published observation "no VRS
//! beyond V_x/V_h = 1", and, with `--points`, scoring of the user's own digitised flight-test
//! points. The flight-test points of the paper's Fig. 9 are not published as numbers; none
//! are shipped or invented here — supply them with `--points` (see docs/validation.md).

use crate::lines::{quote, split_fields, Line, PhysicalLines};
use crate::plot::{line_plot, palette, region_plot_with_markers, Markers, Region, Series, Style};
use crate::presets;
use crate::science::boundary_cmd;
use crate::science::profile::{self, Kind};
use clap::Args as ClapArgs;
use serde::Serialize;
use std::path::{Path, PathBuf};
use vrs_monitor::inflow::models::{ConfiguredModel, Model};
use vrs_monitor::inflow::InflowModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_monitor::monitor::{AlertLevel, Inputs, Monitor, Thrust};

/// V_x/V_h of the Dauphin induced-velocity tests (paper, Fig. 8).
pub const TEST_SPEEDS: [f64; 6] = [0.0, 0.23, 0.69, 0.92, 1.16, 1.85];
/// Descent-rate ramp of the synthetic test descents, m/s² (after a 5 s hold).
pub const RAMP_M_S2: f64 = 0.3;
/// Sample rate of the synthetic descents, Hz.
pub const RATE_HZ: f64 = 20.0;

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Digitised flight-test points: CSV with `vx_over_vh, vz_over_vh, observed`
    /// (`observed` ∈ vrs, no_vrs, entry, exit).
    #[arg(long)]
    pub points: Option<PathBuf>,
    /// Model constants: paper, calibrated, or a preset TOML file.
    #[arg(long, default_value = "calibrated")]
    pub preset: String,
    /// Output folder for the SVGs and dauphin.json.
    #[arg(long, default_value = "out/dauphin")]
    pub out: PathBuf,
    /// Print the JSON instead of the summary.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize, Clone, Debug)]
pub struct DescentOut {
    pub vx_over_vh: f64,
    pub vx_m_s: f64,
    pub first_caution_s: Option<f64>,
    pub first_caution_vz_m_s: Option<f32>,
    pub first_warning_s: Option<f64>,
    pub first_warning_vz_m_s: Option<f32>,
}

#[derive(Serialize, Clone, Debug, Default, PartialEq, Eq)]
pub struct Score {
    pub hits: usize,
    pub misses: usize,
    pub false_alarms: usize,
    pub correct_rejections: usize,
}

#[derive(Serialize, Debug)]
pub struct PointsOut {
    pub file: String,
    pub n_points: usize,
    /// Scored against the Warning (N = 2) region.
    pub warning: Score,
    /// Scored against Caution or Warning (the N = 3 region).
    pub caution: Score,
    pub rejected: Vec<String>,
    /// Each point with the level the monitor's tables give it.
    pub classified: Vec<(f32, f32, String, String)>,
}

#[derive(Serialize, Debug)]
pub struct Out {
    pub rotor: String,
    pub preset: String,
    pub v_h_m_s: f32,
    pub ct: f32,
    pub warning_closes_at_mu_bar: Option<f32>,
    pub caution_closes_at_mu_bar: Option<f32>,
    /// "No VRS beyond V_x/V_h = 1": no Warning region at μ̄ ≥ 1 and no Warning in the
    /// descents above V_x/V_h = 1.
    pub no_vrs_beyond_1_warning: bool,
    /// The same for Caution (the N = 3 advance warning).
    pub no_vrs_beyond_1_caution: bool,
    pub descents: Vec<DescentOut>,
    pub points: Option<PointsOut>,
    pub files: Vec<String>,
}

/// Replays one constant-V_x descent through a clone of `monitor`.
fn descent(monitor: &Monitor<'static>, rotor: &presets::RotorPreset, vx_over_vh: f64) -> DescentOut {
    let mut m = monitor.clone();
    let v_h = f64::from(rotor.v_h_m_s());
    let kind = Kind::ConstantVx { vx_over_vh, hold_s: 5.0, ramp_m_s2: RAMP_M_S2, max_descent_m_s: 25.0 };
    let mut d = DescentOut {
        vx_over_vh,
        vx_m_s: vx_over_vh * v_h,
        first_caution_s: None,
        first_caution_vz_m_s: None,
        first_warning_s: None,
        first_warning_vz_m_s: None,
    };
    let mut prev = None;
    for (t, vx, vz) in profile::samples(&kind, v_h, RATE_HZ) {
        let dt = prev.map_or(0.0, |p| t - p);
        prev = Some(t);
        let inputs = Inputs {
            vx_m_s: vx as f32,
            vz_m_s: vz as f32,
            thrust: Thrust::Weight { mass_kg: rotor.mass_kg, load_factor: 1.0 },
            density_kg_m3: rotor.density_kg_m3,
            rotor_speed_rad_s: rotor.rotor.rotor_speed_rad_s,
        };
        let o = m.update(dt as f32, &inputs);
        if matches!(o.level, AlertLevel::Caution | AlertLevel::Warning) && d.first_caution_s.is_none() {
            d.first_caution_s = Some(t);
            d.first_caution_vz_m_s = Some(vz as f32);
        }
        if o.level == AlertLevel::Warning && d.first_warning_s.is_none() {
            d.first_warning_s = Some(t);
            d.first_warning_vz_m_s = Some(vz as f32);
        }
    }
    d
}

/// Scores points against the monitor's tables. Positives: `vrs`, `entry`, `exit` (entry and
/// exit points lie on the observed boundary, inside VRS); negatives: `no_vrs`.
pub fn score(monitor: &Monitor<'static>, text: &str, file: &str) -> Result<PointsOut, String> {
    let mut warning = Score::default();
    let mut caution = Score::default();
    let mut rejected = Vec::new();
    let mut classified = Vec::new();
    let mut lines = PhysicalLines::new(text.as_bytes());
    let header = match lines.next_line() {
        Ok(Some(Line::Text(_, h))) => h.split(',').map(|c| c.trim().to_string()).collect::<Vec<_>>(),
        _ => return Err(format!("{file}: line 1: no header line")),
    };
    let col = |n: &str| header.iter().position(|h| h == n);
    let (cx, cz, co) = (col("vx_over_vh"), col("vz_over_vh"), col("observed"));
    if cx.is_none() || cz.is_none() || co.is_none() {
        return Err(format!(
            "{file}: line 1: header must have vx_over_vh, vz_over_vh, observed (got `{}`)",
            quote(&header.join(","))
        ));
    }
    let mut rec = csv::StringRecord::new();
    while let Ok(Some(l)) = lines.next_line() {
        let line = match l {
            Line::Text(_, t) if t.trim().is_empty() => continue,
            Line::Text(n, t) => {
                split_fields(t, &mut rec);
                n
            }
            Line::Bad(n, why) => {
                rejected.push(format!("line {n}: {why}"));
                continue;
            }
        };
        let get = |c: Option<usize>| c.and_then(|i| rec.get(i)).map(str::trim).unwrap_or("");
        let num = |c: Option<usize>, n: &str| -> Result<f32, String> {
            let s = get(c);
            s.parse::<f32>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("line {line}: {n} = `{}` is not a number", quote(s)))
        };
        let parsed = num(cx, "vx_over_vh").and_then(|x| num(cz, "vz_over_vh").map(|z| (x, z))).and_then(|(x, z)| {
            if !(0.0..=5.0).contains(&x.abs()) || !(-5.0..=2.0).contains(&z) {
                return Err(format!("line {line}: ({x}, {z}) outside |vx_over_vh| ≤ 5, −5 ≤ vz_over_vh ≤ 2"));
            }
            match get(co) {
                "vrs" | "entry" | "exit" => Ok((x, z, true)),
                "no_vrs" => Ok((x, z, false)),
                o => Err(format!("line {line}: observed = `{}` (accepted: vrs, no_vrs, entry, exit)", quote(o))),
            }
        });
        let (x, z, positive) = match parsed {
            Ok(v) => v,
            Err(e) => {
                rejected.push(e);
                continue;
            }
        };
        let level = monitor.classify(x, z);
        for (s, inside) in [(&mut warning, level == AlertLevel::Warning), (&mut caution, level != AlertLevel::Clear)] {
            match (positive, inside) {
                (true, true) => s.hits += 1,
                (true, false) => s.misses += 1,
                (false, true) => s.false_alarms += 1,
                (false, false) => s.correct_rejections += 1,
            }
        }
        classified.push((x, z, get(co).to_string(), level.name().to_string()));
    }
    if classified.is_empty() {
        let first = rejected.iter().take(3).cloned().collect::<Vec<_>>().join("; ");
        return Err(format!(
            "{file}: no usable row ({} rejected{}{first})",
            rejected.len(),
            if first.is_empty() { "" } else { "; " }
        ));
    }
    Ok(PointsOut { file: file.to_string(), n_points: classified.len(), warning, caution, rejected, classified })
}

fn inflow_plot(path: &Path, rvm: &ConfiguredModel, ct: f32, preset: &str) -> Result<(), String> {
    let mt = Model::MomentumTheory;
    let mut series = Vec::new();
    for (k, &mu) in TEST_SPEEDS.iter().enumerate() {
        for (m, style, label) in
            [(rvm, Style::Line, format!("RVM N = 2, V_x/V_h = {mu}")), (&mt, Style::Dashed, String::new())]
        {
            let mut prev = f32::NAN;
            let pts = (0..=350)
                .map(|i| {
                    let eta = 0.5 - 0.01 * i as f32;
                    let c = RootChoice::Near(prev);
                    let s = m.solve(FlightPoint { eta, mu_bar: mu as f32, ct }, c);
                    prev = s.nu;
                    (f64::from(eta), f64::from(s.nu))
                })
                .collect();
            let label = if label.is_empty() && k == 0 { "momentum theory (P1), dashed".to_string() } else { label };
            series.push(Series { label, points: pts, color: palette(k), style });
        }
    }
    series.retain(|s| !s.label.is_empty() || s.style == Style::Dashed);
    line_plot(
        path,
        &format!("Dauphin: induced velocity at the flight-test speeds ({preset})"),
        "η = V_z / V_h (climb positive)",
        "ν = V_i / V_h",
        &series,
    )
}

pub fn compute(a: &Args) -> Result<Out, String> {
    let rotor = presets::rotor("dauphin")?;
    let preset = presets::model(&a.preset)?;
    let spec = match a.preset.as_str() {
        "calibrated" => "rvm-calibrated".to_string(),
        "paper" => "rvm-paper".to_string(),
        path => format!("rvm:{path}"),
    };
    let monitor = crate::monitors::for_name(&rotor, &spec)?;
    // The points first: a file that cannot be scored stops the command before anything is
    // written.
    let points = match &a.points {
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            Some(score(&monitor, &text, &p.display().to_string())?)
        }
        None => None,
    };
    std::fs::create_dir_all(&a.out).map_err(|e| format!("cannot create {}: {e}", a.out.display()))?;
    let mut files = Vec::new();
    let inflow_svg = a.out.join("dauphin_inflow.svg");
    inflow_plot(&inflow_svg, &Model::Rvm(preset.model(2, rotor.rotor.blades)?), rotor.ct(), &preset.name)?;
    files.push(inflow_svg.display().to_string());
    let descents: Vec<DescentOut> = TEST_SPEEDS.iter().map(|&mu| descent(&monitor, &rotor, mu)).collect();
    let v_h = f64::from(rotor.v_h_m_s());
    let b = boundary_cmd::compute("dauphin", &a.preset, &[2, 3])?;
    let markers = vec![
        Markers {
            label: "first Caution in the test descents".into(),
            points: descents
                .iter()
                .filter_map(|d| d.first_caution_vz_m_s.map(|vz| (d.vx_over_vh, f64::from(vz) / v_h)))
                .collect(),
            color: plotters::style::RGBColor(230, 150, 0),
        },
        Markers {
            label: "first Warning in the test descents".into(),
            points: descents
                .iter()
                .filter_map(|d| d.first_warning_vz_m_s.map(|vz| (d.vx_over_vh, f64::from(vz) / v_h)))
                .collect(),
            color: plotters::style::RGBColor(200, 0, 0),
        },
    ];
    // The boundary of the model without (M9) and (M10), dashed, beside the calibrated one and
    // Johnson's.
    let before = boundary_cmd::compute("dauphin", "calibrated-p8-m1", &[2, 3])?;
    let mut regions = boundary_cmd::regions(&b);
    regions.extend(before.boundaries.iter().filter(|t| !t.empty).map(|t| Region {
        label: format!("RVM, {} rings, without (M9), (M10)", t.rings),
        outline: boundary_cmd::outline(&t.points),
        color: palette(usize::from(t.rings)),
        dashed: true,
    }));
    let boundary_svg = a.out.join("dauphin_boundary.svg");
    region_plot_with_markers(
        &boundary_svg,
        &format!("Dauphin VRS boundary ({}), test descents at V_x/V_h = 0 … 1.85", preset.name),
        "V_x / V_h",
        "V_z / V_h (climb positive)",
        &regions,
        &markers,
    )?;
    files.push(boundary_svg.display().to_string());
    let (w, c) = (&monitor.boundaries().warning, &monitor.boundaries().caution);
    let closes = |t: &vrs_monitor::stability::boundary::RegionTable| (!t.empty && t.closes).then_some(t.mu_bar_max);
    let fast: Vec<&DescentOut> = descents.iter().filter(|d| d.vx_over_vh > 1.0).collect();
    let region_beyond_1 =
        |t: &vrs_monitor::stability::boundary::RegionTable| !t.empty && (!t.closes || t.mu_bar_max > 1.0);
    let out = Out {
        rotor: rotor.name.clone(),
        preset: preset.name.clone(),
        v_h_m_s: rotor.v_h_m_s(),
        ct: rotor.ct(),
        warning_closes_at_mu_bar: closes(w),
        caution_closes_at_mu_bar: closes(c),
        no_vrs_beyond_1_warning: !region_beyond_1(w) && fast.iter().all(|d| d.first_warning_s.is_none()),
        no_vrs_beyond_1_caution: !region_beyond_1(c) && fast.iter().all(|d| d.first_caution_s.is_none()),
        descents,
        points,
        files,
    };
    let json_path = a.out.join("dauphin.json");
    std::fs::write(&json_path, serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?)
        .map_err(|e| e.to_string())?;
    Ok(Out {
        files: {
            let mut f = out.files.clone();
            f.push(json_path.display().to_string());
            f
        },
        ..out
    })
}

fn t(v: Option<f64>, vz: Option<f32>) -> String {
    match (v, vz) {
        (Some(t), Some(z)) => format!("{t:6.2} s at {z:6.2} m/s"),
        _ => "never".into(),
    }
}

/// The Dauphin figures into `out` without printing (for `report`).
pub fn run_quiet(out: &Path) -> Result<(), String> {
    compute(&Args { points: None, preset: "calibrated".into(), out: out.to_path_buf(), json: false }).map(|_| ())
}

pub fn run(a: &Args) -> Result<(), String> {
    let out = compute(a)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
        return Ok(());
    }
    println!(
        "Dauphin SA 365N, 3500 kg, sea level (rotor speed 36.65 rad/s assumed): V_h = {:.2} m/s, C_T = {:.5}, preset {}",
        out.v_h_m_s, out.ct, out.preset
    );
    println!(
        "Warning (N = 2) region closes at V_x/V_h = {}, Caution (N = 3) at {}",
        out.warning_closes_at_mu_bar.map_or("—".into(), |v| format!("{v:.2}")),
        out.caution_closes_at_mu_bar.map_or("—".into(), |v| format!("{v:.2}"))
    );
    println!("Constant-V_x test descents (5 s hold, then +{RAMP_M_S2} m/s² of descent rate):");
    println!("  {:>8} {:>8}  {:<24} {:<24}", "Vx/Vh", "Vx m/s", "first Caution (t, Vz)", "first Warning (t, Vz)");
    for d in &out.descents {
        println!(
            "  {:>8.2} {:>8.2}  {:<24} {:<24}",
            d.vx_over_vh,
            d.vx_m_s,
            t(d.first_caution_s, d.first_caution_vz_m_s),
            t(d.first_warning_s, d.first_warning_vz_m_s)
        );
    }
    let verdict = |b: bool| if b { "holds" } else { "VIOLATED" };
    println!(
        "Published observation \"no VRS beyond V_x/V_h = 1\": Warning {}, Caution {}",
        verdict(out.no_vrs_beyond_1_warning),
        verdict(out.no_vrs_beyond_1_caution)
    );
    match &out.points {
        Some(p) => {
            for r in &p.rejected {
                eprintln!("{}: rejected {r}", p.file);
            }
            println!("Flight-test points from {} ({} scored, {} rejected):", p.file, p.n_points, p.rejected.len());
            for (name, s) in [("Warning (N = 2)", &p.warning), ("Caution or worse (N = 3)", &p.caution)] {
                println!(
                    "  {name:<26} hits {:>3}, misses {:>3}, false alarms {:>3}, correct rejections {:>3}",
                    s.hits, s.misses, s.false_alarms, s.correct_rejections
                );
            }
        }
        None => println!("No flight-test points given (--points FILE.csv with vx_over_vh, vz_over_vh, observed); the paper's Fig. 9 points are not published as numbers."),
    }
    println!("wrote {}", out.files.join(", "));
    Ok(())
}
