//! `host-sim dauphin`: the Dauphin SA 365N study — inflow curves at the flight-test speeds,
//! the N = 2 / N = 3 boundaries beside Johnson's zero-damping region, the six constant-V_x
//! test descents replayed through the monitor, the check of the published observation "no VRS
//! beyond V_x/V_h = 1", and, with `--points`, scoring of the user's own digitised flight-test
//! points. The flight-test points of the paper's Fig. 9 are not published as numbers; none
//! are shipped or invented here — supply them with `--points` (see docs/validation.md).

use crate::lines::quote;
use crate::plot::{line_plot, palette, region_plot_with_markers, Markers, Region, Series, Style};
use crate::presets;
use crate::science::boundary_cmd;
use crate::science::profile::{self, Kind};
use crate::table::{self, BadRow, Column, Item, Reason, Schema, Table};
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
    /// (`observed` ∈ vrs, no_vrs, entry, exit; V_z positive up, so descents are negative;
    /// `-`: standard input). Exit status 3 when rows are rejected.
    #[arg(long)]
    pub points: Option<PathBuf>,
    /// Columns of the points file to skip, comma-separated (any other unknown column is an
    /// error).
    #[arg(long, value_delimiter = ',')]
    pub ignore_columns: Vec<String>,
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
    /// When the monitor's second criterion first holds (inside Johnson 2005's zero-damping
    /// region), s, and V_z then.
    pub first_johnson_2005_s: Option<f64>,
    pub first_johnson_2005_vz_m_s: Option<f32>,
}

#[derive(Serialize, Clone, Debug, Default, PartialEq, Eq)]
pub struct Score {
    pub hits: usize,
    pub misses: usize,
    pub false_alarms: usize,
    pub correct_rejections: usize,
}

/// A point against one region.
#[derive(Serialize, Clone, Copy, Debug, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    Hit,
    Miss,
    FalseAlarm,
    CorrectRejection,
}

/// One scored point.
#[derive(Serialize, Clone, Debug)]
pub struct PointResult {
    /// Physical line in the file.
    pub line: u64,
    pub vx_over_vh: f32,
    pub vz_over_vh: f32,
    pub observed: String,
    /// The level the monitor's tables give it.
    pub level: String,
    /// Against the Warning (N = 2) region.
    pub warning: Outcome,
    /// Against Caution or Warning (the N = 3 region).
    pub caution: Outcome,
    /// Against Johnson 2005's zero-damping region (published constants, no fitting): the
    /// second opinion.
    pub johnson_2005: Outcome,
}

/// Where the monitor's Caution-or-worse region and Johnson 2005's zero-damping region agree.
#[derive(Serialize, Clone, Debug, Default, PartialEq, Eq)]
pub struct Agreement {
    /// Inside both.
    pub both: usize,
    /// Inside the monitor's region only.
    pub monitor_only: usize,
    /// Inside Johnson's region only.
    pub johnson_only: usize,
    /// Inside neither.
    pub neither: usize,
}

#[derive(Serialize, Debug)]
pub struct PointsOut {
    pub file: String,
    pub n_points: usize,
    /// Scored against the Warning (N = 2) region.
    pub warning: Score,
    /// Scored against Caution or Warning (the N = 3 region).
    pub caution: Score,
    /// Scored against Johnson 2005's zero-damping region, beside the monitor's.
    pub johnson_2005: Score,
    /// The points by which of the two regions (Caution or worse, Johnson's) they lie in.
    pub agreement: Agreement,
    pub rejected: Vec<BadRow>,
    pub rejected_by_reason: std::collections::BTreeMap<&'static str, u64>,
    /// What looks wrong with the points as typed (e.g. descents typed positive).
    pub hints: Vec<String>,
    pub points: Vec<PointResult>,
}

/// The points file's columns.
pub const POINTS_SCHEMA: Schema = Schema {
    what: "flight-test points",
    columns: &[
        Column { name: "vx_over_vh", aliases: &[], required: true },
        Column { name: "vz_over_vh", aliases: &[], required: true },
        Column { name: "observed", aliases: &[], required: true },
    ],
};

#[derive(Serialize, Debug)]
pub struct Out {
    pub rotor: String,
    pub preset: String,
    pub v_h_m_s: f32,
    pub ct: f32,
    pub warning_closes_at_mu_bar: Option<f32>,
    pub caution_closes_at_mu_bar: Option<f32>,
    /// Set when a region is empty: that level can never be raised, and the observation
    /// below is not tested for it.
    pub monitor_cannot_warn: Option<String>,
    /// "No VRS beyond V_x/V_h = 1": no Warning region at μ̄ ≥ 1 and no Warning in the
    /// descents above V_x/V_h = 1 (null: no Warning region at all, nothing to test).
    pub no_vrs_beyond_1_warning: Option<bool>,
    /// The same for Caution (the N = 3 advance warning).
    pub no_vrs_beyond_1_caution: Option<bool>,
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
        first_johnson_2005_s: None,
        first_johnson_2005_vz_m_s: None,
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
        if o.johnson_2005_inside && d.first_johnson_2005_s.is_none() {
            d.first_johnson_2005_s = Some(t);
            d.first_johnson_2005_vz_m_s = Some(vz as f32);
        }
    }
    d
}

/// Scores the points read from `input` against the monitor's tables. Positives: `vrs`,
/// `entry`, `exit` (entry and exit points lie on the observed boundary, inside VRS);
/// negatives: `no_vrs`. Every row is scored or rejected with its line.
pub fn score(
    monitor: &Monitor<'static>,
    input: impl std::io::BufRead,
    file: &str,
    ignore: &[String],
) -> Result<PointsOut, String> {
    let mut warning = Score::default();
    let mut caution = Score::default();
    let mut johnson = Score::default();
    let mut agreement = Agreement::default();
    let mut rejected = Vec::new();
    let mut points = Vec::new();
    let mut table = Table::new(input, &POINTS_SCHEMA, ignore).map_err(|e| format!("{file}: {e}"))?;
    let h = &table.header;
    let (cx, cz, co) = (h.get(0).unwrap_or(0), h.get(1).unwrap_or(0), h.get(2).unwrap_or(0));
    loop {
        let item = table.next_item().map_err(|e| format!("cannot read {file}: {e}"))?;
        let (line, rec) = match item {
            None => break,
            Some(Item::Bad(b)) => {
                rejected.push(b);
                continue;
            }
            Some(Item::Row(n, rec)) => (n, rec),
        };
        let get = |i: usize| rec.get(i).map(str::trim).unwrap_or("");
        let num = |i: usize, n: &str| -> Result<f32, (Reason, String)> {
            let s = get(i);
            match s.parse::<f32>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err((Reason::NotFinite, format!("{n} = `{}` is not finite", quote(s)))),
                Err(_) if s.is_empty() => Err((Reason::EmptyField, format!("{n} is empty"))),
                Err(_) => Err((Reason::NotANumber, format!("{n} = `{}` is not a number", quote(s)))),
            }
        };
        let parsed = num(cx, "vx_over_vh").and_then(|x| num(cz, "vz_over_vh").map(|z| (x, z))).and_then(|(x, z)| {
            if !(0.0..=5.0).contains(&x.abs()) || !(-5.0..=2.0).contains(&z) {
                return Err((Reason::OutOfRange, format!("({x}, {z}) outside |vx_over_vh| ≤ 5, −5 ≤ vz_over_vh ≤ 2")));
            }
            match get(co) {
                "vrs" | "entry" | "exit" => Ok((x, z, true)),
                "no_vrs" => Ok((x, z, false)),
                o => Err((Reason::BadValue, format!("observed = `{}` (accepted: vrs, no_vrs, entry, exit)", quote(o)))),
            }
        });
        let (x, z, positive) = match parsed {
            Ok(v) => v,
            Err((kind, reason)) => {
                let b = BadRow::new(line, kind, reason);
                rejected.push(b);
                continue;
            }
        };
        let level = monitor.classify(x, z);
        let outcome = |inside: bool| match (positive, inside) {
            (true, true) => Outcome::Hit,
            (true, false) => Outcome::Miss,
            (false, true) => Outcome::FalseAlarm,
            (false, false) => Outcome::CorrectRejection,
        };
        let in_johnson = vrs_monitor::inflow::johnson2005::zero_damping_points(x.abs())
            .is_some_and(|(entry, exit)| z <= entry && z >= exit);
        let in_monitor = level != AlertLevel::Clear;
        let (w, c, j) = (outcome(level == AlertLevel::Warning), outcome(in_monitor), outcome(in_johnson));
        match (in_monitor, in_johnson) {
            (true, true) => agreement.both += 1,
            (true, false) => agreement.monitor_only += 1,
            (false, true) => agreement.johnson_only += 1,
            (false, false) => agreement.neither += 1,
        }
        for (s, o) in [(&mut warning, w), (&mut caution, c), (&mut johnson, j)] {
            match o {
                Outcome::Hit => s.hits += 1,
                Outcome::Miss => s.misses += 1,
                Outcome::FalseAlarm => s.false_alarms += 1,
                Outcome::CorrectRejection => s.correct_rejections += 1,
            }
        }
        let observed = get(co).to_string();
        points.push(PointResult {
            line,
            vx_over_vh: x,
            vz_over_vh: z,
            observed,
            level: level.name().into(),
            warning: w,
            caution: c,
            johnson_2005: j,
        });
    }
    if points.is_empty() {
        let first = rejected.iter().take(3).map(|b| format!("line {}: {}", b.line, b.reason)).collect::<Vec<_>>();
        return Err(format!(
            "{file}: no usable row ({} rejected{}{})",
            rejected.len(),
            if first.is_empty() { "" } else { "; " },
            first.join("; ")
        ));
    }
    Ok(PointsOut {
        file: file.to_string(),
        n_points: points.len(),
        warning,
        caution,
        johnson_2005: johnson,
        agreement,
        rejected_by_reason: rejected.iter().fold(std::collections::BTreeMap::new(), |mut m, b| {
            *m.entry(b.kind.name()).or_default() += 1;
            m
        }),
        rejected,
        hints: sign_hints(&points),
        points,
    })
}

/// A hint when points observed in VRS lie in climb (V_z/V_h > 0): V_z is positive up, and
/// VRS is a descent condition, so such points were most likely typed with descent positive.
fn sign_hints(points: &[PointResult]) -> Vec<String> {
    let climbing: Vec<&PointResult> = points.iter().filter(|p| p.observed != "no_vrs" && p.vz_over_vh > 0.0).collect();
    match climbing.first() {
        None => Vec::new(),
        Some(first) => vec![format!(
            "points observed in VRS in climb (vz_over_vh > 0): {}, e.g. line {}: vz_over_vh = {}; V_z is \
             positive up, so a descent is negative: were the descent rates typed positive?",
            climbing.len(),
            first.line,
            first.vz_over_vh
        )],
    }
}

/// The scored points as figure markers, one series per outcome against the Caution region
/// (Caution or worse) — hits and misses of observed VRS, false alarms and correct rejections
/// of observed no-VRS.
fn point_markers(p: &PointsOut) -> Vec<Markers> {
    use plotters::style::RGBColor;
    [
        (Outcome::Hit, "your points: VRS, inside Caution (hit)", RGBColor(0, 130, 0)),
        (Outcome::Miss, "your points: VRS, outside Caution (miss)", RGBColor(160, 0, 160)),
        (Outcome::FalseAlarm, "your points: no VRS, inside Caution (false alarm)", RGBColor(0, 0, 200)),
        (Outcome::CorrectRejection, "your points: no VRS, outside Caution", RGBColor(120, 120, 120)),
    ]
    .into_iter()
    .filter_map(|(o, label, color)| {
        let pts: Vec<(f64, f64)> = p
            .points
            .iter()
            .filter(|q| q.caution == o)
            .map(|q| (f64::from(q.vx_over_vh), f64::from(q.vz_over_vh)))
            .collect();
        (!pts.is_empty()).then(|| Markers { label: label.into(), points: pts, color })
    })
    .collect()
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
        Some(p) => Some(score(&monitor, table::open(p)?, &table::display(p), &a.ignore_columns)?),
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
    let mut markers = vec![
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
    if let Some(p) = &points {
        markers.extend(point_markers(p));
    }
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
        monitor_cannot_warn: crate::monitors::cannot_warn(&monitor, &rotor.monitor_config(preset.constants))
            .map(|why| format!("preset {}: {why}", preset.name)),
        no_vrs_beyond_1_warning: (!w.empty)
            .then(|| !region_beyond_1(w) && fast.iter().all(|d| d.first_warning_s.is_none())),
        no_vrs_beyond_1_caution: (!c.empty)
            .then(|| !region_beyond_1(c) && fast.iter().all(|d| d.first_caution_s.is_none())),
        descents,
        points,
        files,
    };
    let json_path = a.out.join("dauphin.json");
    crate::written::json_file(&json_path, &out)?;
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
    let a = Args {
        points: None,
        ignore_columns: Vec::new(),
        preset: "calibrated".into(),
        out: out.to_path_buf(),
        json: false,
    };
    compute(&a).map(|_| ())
}

/// Runs the command; returns the exit code (3: rows of the points file were rejected).
pub fn run(a: &Args) -> Result<u8, String> {
    let out = compute(a)?;
    let code = if out.points.as_ref().is_some_and(|p| !p.rejected.is_empty()) { 3 } else { 0 };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
        return Ok(code);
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
    println!(
        "  {:>8} {:>8}  {:<24} {:<24} {:<24}",
        "Vx/Vh", "Vx m/s", "first Caution (t, Vz)", "first Warning (t, Vz)", "in Johnson 2005 (t, Vz)"
    );
    for d in &out.descents {
        println!(
            "  {:>8.2} {:>8.2}  {:<24} {:<24} {:<24}",
            d.vx_over_vh,
            d.vx_m_s,
            t(d.first_caution_s, d.first_caution_vz_m_s),
            t(d.first_warning_s, d.first_warning_vz_m_s),
            t(d.first_johnson_2005_s, d.first_johnson_2005_vz_m_s)
        );
    }
    if let Some(why) = &out.monitor_cannot_warn {
        println!("NOTE: this monitor cannot warn: {why}");
    }
    let verdict = |b: Option<bool>| match b {
        Some(true) => "holds",
        Some(false) => "VIOLATED",
        None => "not tested (no region)",
    };
    println!(
        "Published observation \"no VRS beyond V_x/V_h = 1\": Warning {}, Caution {}",
        verdict(out.no_vrs_beyond_1_warning),
        verdict(out.no_vrs_beyond_1_caution)
    );
    match &out.points {
        Some(p) => {
            for r in &p.rejected {
                eprintln!("{}:{}: rejected: {}", p.file, r.line, r.reason);
            }
            if !p.rejected.is_empty() {
                let by: Vec<String> = p.rejected_by_reason.iter().map(|(k, n)| format!("{n} {k}")).collect();
                eprintln!("{}: {} rejected rows by reason: {}", p.file, p.rejected.len(), by.join(", "));
            }
            for h in &p.hints {
                println!("HINT: {h}");
            }
            println!("Flight-test points from {} ({} scored, {} rejected):", p.file, p.n_points, p.rejected.len());
            for (name, s) in [
                ("Warning (N = 2)", &p.warning),
                ("Caution or worse (N = 3)", &p.caution),
                ("Johnson 2005 zero damping", &p.johnson_2005),
            ] {
                println!(
                    "  {name:<26} hits {:>3}, misses {:>3}, false alarms {:>3}, correct rejections {:>3}",
                    s.hits, s.misses, s.false_alarms, s.correct_rejections
                );
            }
            let a = &p.agreement;
            println!(
                "  monitor (Caution or worse) and Johnson 2005: both {}, monitor only {}, Johnson only {}, neither {}",
                a.both, a.monitor_only, a.johnson_only, a.neither
            );
        }
        None => println!("No flight-test points given (--points FILE.csv with vx_over_vh, vz_over_vh, observed); the paper's Fig. 9 points are not published as numbers."),
    }
    println!("wrote {}", out.files.join(", "));
    Ok(code)
}
