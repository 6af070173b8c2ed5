//! `host-sim power`: rotor torque (power) coefficient in axial descent, (M8):
//! C_Q = κ C_T (η + ν) sqrt(C_T/2) + σ C_d0 (1 + 4.65 μ²)/8 (μ = 0 here), against η at constant
//! C_T for each model; for the Castles & Gray rotor, over the table's torque data.
//!
//! The table prints ΔC_Q, a torque-coefficient increment whose reference is defined in the
//! report's text, which we do not have (SOURCES.md). Its hover values are near the model's total
//! C_Q at C_T = 0.004 (2.4–2.9e-4 against 2.9e-4) but not at 0.002 (0.6–0.9e-4 against 1.4e-4),
//! so the reference is unknown and only the trend is compared: every curve and every run is
//! shifted to zero at its own hover value.

use crate::model_spec::ModelSpec;
use crate::plot::{line_plot, palette, Series, Style};
use crate::presets;
use crate::science::castles_gray;
use clap::Args as ClapArgs;
use serde::Serialize;
use std::path::PathBuf;
use vrs_monitor::inflow::InflowModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};

/// Induced-power factor κ of (M8) (a typical value; an assumption).
pub const KAPPA: f32 = 1.15;
/// Profile-drag coefficient C_d0 (MODEL.md §8; also assumed for the NACA 0015 model rotor).
pub const CD0: f32 = 0.01;

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Rotor: castles-gray (with the torque data), dauphin, a rotor TOML file, or a JSBSim FGRotor or aircraft file (.xml).
    #[arg(long, default_value = "castles-gray")]
    pub rotor: String,
    /// Models, comma-separated, or `all`.
    #[arg(long, value_delimiter = ',', default_value = "mt,augmented,rvm-paper,rvm-calibrated,johnson2005")]
    pub models: Vec<String>,
    /// Thrust coefficient (default: the rotor preset's nominal; 0.0001 to 0.05).
    #[arg(long, value_parser = crate::flags::in_range(1e-4f32, 0.05))]
    pub ct: Option<f32>,
    /// Output folder for power.csv, power.svg (and power_trend.svg with the data).
    #[arg(long, default_value = "out/power")]
    pub out: PathBuf,
    /// Machine-readable output (JSON on stdout).
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
pub struct ModelOut {
    pub name: String,
    pub cq_hover: f64,
    /// Largest C_Q / C_Q(hover) over −1.5 ≤ η ≤ 0 (the paper: flat or rising into descent).
    pub max_ratio_to_hover: f64,
    pub eta_at_max_ratio: f64,
}

#[derive(Serialize)]
pub struct Out {
    pub rotor: String,
    pub ct: f32,
    pub kappa: f64,
    pub cd0: f64,
    pub models: Vec<ModelOut>,
    /// Torque points compared by trend (runs at this C_T with a hover row).
    pub data_points: usize,
    pub data_reference: String,
    pub files: Vec<String>,
}

pub fn run(a: &Args) -> Result<(), String> {
    let rotor = presets::rotor(&a.rotor)?;
    let ct = a.ct.unwrap_or_else(|| rotor.ct());
    if !(vrs_monitor::support::limits::CT_MIN..=vrs_monitor::support::limits::CT_MAX).contains(&ct) {
        return Err(format!(
            "--ct = {ct} is outside the accepted range [{}, {}]",
            vrs_monitor::support::limits::CT_MIN,
            vrs_monitor::support::limits::CT_MAX
        ));
    }
    let models = ModelSpec::parse_list(&a.models)?;
    std::fs::create_dir_all(&a.out).map_err(|e| format!("cannot create {}: {e}", a.out.display()))?;
    let etas: Vec<f64> = (0..=290).map(|i| 0.5 - 0.01 * i as f64).collect();
    let mut table: Vec<Vec<f64>> = Vec::new();
    let mut outs = Vec::new();
    let (mut abs_series, mut trend_series) = (Vec::new(), Vec::new());
    for (k, (name, spec)) in models.iter().enumerate() {
        let m = spec.build(2, rotor.rotor.blades)?;
        let mut prev = f32::NAN;
        let col: Vec<f64> = etas
            .iter()
            .map(|&eta| {
                let c = RootChoice::Near(prev);
                let s = m.solve(FlightPoint { eta: eta as f32, mu_bar: 0.0, ct }, c);
                prev = s.nu;
                f64::from(rotor.rotor.torque_coefficient(ct, s.eta_plus_nu, 0.0, KAPPA, CD0))
            })
            .collect();
        let hover = col[etas.iter().position(|e| e.abs() < 1e-9).unwrap_or(0)];
        let (ratio, at) = etas
            .iter()
            .zip(&col)
            .filter(|(e, _)| **e <= 1e-9 && **e >= -1.5)
            .map(|(e, c)| (c / hover, *e))
            .fold((f64::NEG_INFINITY, 0.0), |a, b| if b.0 > a.0 { b } else { a });
        outs.push(ModelOut { name: name.clone(), cq_hover: hover, max_ratio_to_hover: ratio, eta_at_max_ratio: at });
        abs_series.push(Series {
            label: name.clone(),
            points: etas.iter().copied().zip(col.iter().copied()).collect(),
            color: palette(k),
            style: Style::Line,
        });
        trend_series.push(Series {
            label: name.clone(),
            points: etas.iter().zip(&col).map(|(e, c)| (*e, c - hover)).collect(),
            color: palette(k),
            style: Style::Line,
        });
        table.push(col);
    }
    let csv_path = a.out.join("power.csv");
    let mut w = csv::Writer::from_path(&csv_path).map_err(|e| e.to_string())?;
    let mut header = vec!["eta".to_string()];
    header.extend(models.iter().map(|(n, _)| format!("cq_{n}")));
    w.write_record(&header).map_err(|e| e.to_string())?;
    for (i, eta) in etas.iter().enumerate() {
        let mut row = vec![format!("{eta:.2}")];
        row.extend(table.iter().map(|c| format!("{:.6e}", c[i])));
        w.write_record(&row).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())?;
    let mut files = vec![csv_path.display().to_string()];
    let svg = a.out.join("power.svg");
    line_plot(
        &svg,
        &format!("Torque coefficient in axial descent, (M8), C_T = {ct}, κ = {KAPPA}, C_d0 = {CD0}"),
        "η = V_z / V_h (climb positive)",
        "C_Q",
        &abs_series,
    )?;
    files.push(svg.display().to_string());
    let mut data_points = 0;
    if rotor.name == "castles-gray" {
        let (_, points, _) = castles_gray::load(None, &[])?;
        let same: Vec<&castles_gray::Point> =
            points.iter().filter(|p| (p.ct - f64::from(ct)).abs() < 1e-6 && p.delta_cq.is_some()).collect();
        let mut pts = Vec::new();
        for run in same.iter().map(|p| p.run).collect::<std::collections::BTreeSet<_>>() {
            let rows: Vec<&&castles_gray::Point> = same.iter().filter(|p| p.run == run).collect();
            if let Some(h) = rows.iter().find(|p| p.lambda2 == 0.0).and_then(|p| p.delta_cq) {
                pts.extend(rows.iter().filter_map(|p| p.delta_cq.map(|d| (-p.lambda2, d - h))));
            }
        }
        data_points = pts.len();
        trend_series.insert(
            0,
            Series {
                label: "Castles & Gray ΔC_Q − its hover value".into(),
                points: pts,
                color: plotters::style::RGBColor(0, 0, 0),
                style: Style::Points,
            },
        );
        let svg = a.out.join("power_trend.svg");
        line_plot(
            &svg,
            &format!("Torque trend from hover, C_T = {ct} (data reference unknown: each shifted to 0 at hover)"),
            "η = V_z / V_h (climb positive)",
            "C_Q − C_Q(hover)",
            &trend_series,
        )?;
        files.push(svg.display().to_string());
    }
    let out = Out {
        rotor: rotor.name.clone(),
        ct,
        kappa: f64::from(KAPPA),
        cd0: f64::from(CD0),
        models: outs,
        data_points,
        data_reference: "unknown (defined in the report's text, not available): trend only, each run shifted to zero at its hover row".into(),
        files,
    };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
        return Ok(());
    }
    println!("power (M8): rotor {}, C_T = {}, κ = {KAPPA}, C_d0 = {CD0}", out.rotor, out.ct);
    println!("  {:<16} {:>12} {:>22} {:>8}", "model", "C_Q hover", "max C_Q/C_Q(hover)", "at η");
    for m in &out.models {
        println!("  {:<16} {:>12.4e} {:>22.3} {:>8.2}", m.name, m.cq_hover, m.max_ratio_to_hover, m.eta_at_max_ratio);
    }
    if out.data_points > 0 {
        println!("  {} Castles & Gray torque points compared by trend (reference of ΔC_Q unknown)", out.data_points);
    }
    println!("wrote {}", out.files.join(", "));
    Ok(())
}
