//! `host-sim sensitivity twist|taper|rotor-speed|radius`: the blade-element rotor with rings and
//! the augmented three-state inflow (`vrs_monitor::bemt`, the paper's full model) trimmed to one
//! C_T along η = 0 … −2.4, for rotor variants of the Castles & Gray model rotor. For each
//! variant: the mean ν(η) curve, its peak (ν_peak, η_peak, refined by a parabola through the
//! three highest grid points), and the ideal-autorotation rate (the η where the trimmed C_Q
//! crosses zero, linear between grid points), each also relative to the first variant.
//!
//! Reference values quoted beside ours (the paper's text; the test values are Castles & Gray's,
//! NACA TN 2474, as reported there): −12° twist — test: peak ν +24 % at a 17 % higher descent
//! rate; the paper's RVM: +5 % at +7 %. 3:1 taper — test: ideal-autorotation rate about +3 %;
//! the paper's RVM: +3.55 %. Rotor speed and radius — no significant effect in test and RVM.

use crate::plot::{line_plot, palette, Series, Style};
use crate::presets;
use crate::science::validate::castles_gray_blade;
use clap::{Args as ClapArgs, ValueEnum};
use serde::Serialize;
use std::path::PathBuf;
use vrs_monitor::bemt::{Blade, Inflow};

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Study {
    /// Linear twist 0, −5, −10, −12, −15, −20, −22.5°.
    Twist,
    /// Constant chord against 3:1 taper (same thrust-weighted solidity).
    Taper,
    /// 1200 rpm (the tests' lower speed) against 1600, 900 and 2000 rpm.
    RotorSpeed,
    /// The 6-ft rotor against the 4-ft rotor of the tests and a 9-ft one.
    Radius,
}

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// The study.
    #[arg(value_enum)]
    pub study: Study,
    /// Model constants: paper, calibrated, or a TOML file.
    #[arg(long, default_value = "paper")]
    pub preset: String,
    /// Thrust coefficient of the trim (0.0001 to 0.05).
    #[arg(long, default_value_t = 0.004, value_parser = crate::flags::in_range(1e-4f32, 0.05))]
    pub ct: f32,
    /// Number of rings (0–4).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(0..=4))]
    pub rings: u8,
    /// Baseline inflow of the blade-element rotor: three-state (the paper's) or uniform.
    #[arg(long, default_value = "three-state", value_parser = ["three-state", "uniform"])]
    pub inflow: String,
    /// Output folder for sensitivity_<study>.csv / .svg.
    #[arg(long, default_value = "out/sensitivity")]
    pub out: PathBuf,
    /// Machine-readable output (JSON on stdout).
    #[arg(long)]
    pub json: bool,
}

/// Step of the η grid and its end (hover to η = −2.4, the data's range).
const ETA_STEP: f64 = 0.05;
const ETA_END: f64 = -2.4;

#[derive(Serialize, Clone)]
pub struct VariantOut {
    pub name: String,
    pub twist_deg: f64,
    pub taper_ratio: f64,
    pub rpm: f64,
    pub radius_m: f64,
    pub nu_peak: f64,
    pub eta_peak: f64,
    /// η of zero trimmed C_Q (ideal autorotation); None when C_Q stays positive to η = −2.4.
    pub eta_autorotation: Option<f64>,
    /// Relative to the first variant: ν_peak / ν_peak,0 − 1, η_peak / η_peak,0 − 1 (descent rate
    /// at the peak), η_ar / η_ar,0 − 1.
    pub peak_change: f64,
    pub peak_eta_change: f64,
    pub autorotation_change: Option<f64>,
    /// Largest |ν − ν_0| over the curve.
    pub max_abs_nu_difference: f64,
    /// Largest three-state fixed-point step count of any trim (bound `bemt::STATE_ITERATIONS`).
    pub most_state_steps: u16,
    pub unconverged_points: usize,
    pub curve: Vec<(f64, f64, f64)>,
}

#[derive(Serialize)]
pub struct Out {
    pub study: String,
    pub preset: String,
    pub ct: f32,
    pub rings: u8,
    pub inflow: String,
    pub variants: Vec<VariantOut>,
    /// The published values quoted for comparison (see the module docs).
    pub reference: String,
}

fn variants(study: Study, inflow: Inflow) -> Vec<(String, Blade)> {
    let base = castles_gray_blade(inflow);
    let with = |f: &dyn Fn(&mut Blade)| {
        let mut b = base;
        f(&mut b);
        b
    };
    match study {
        Study::Twist => [0.0f32, -5.0, -10.0, -12.0, -15.0, -20.0, -22.5]
            .iter()
            .map(|&t| (format!("twist {t}°"), with(&|b: &mut Blade| b.rotor.twist_rad = t.to_radians())))
            .collect(),
        Study::Taper => {
            [1.0f32, 3.0].iter().map(|&t| (format!("taper {t}:1"), with(&|b: &mut Blade| b.taper_ratio = t))).collect()
        }
        Study::RotorSpeed => [1200.0f32, 1600.0, 900.0, 2000.0]
            .iter()
            .map(|&n| {
                (
                    format!("{n} rpm"),
                    with(&|b: &mut Blade| b.rotor.rotor_speed_rad_s = n * std::f32::consts::TAU / 60.0),
                )
            })
            .collect(),
        Study::Radius => [0.9144f32, 0.6096, 1.3716]
            .iter()
            .map(|&r| (format!("R {r} m"), with(&|b: &mut Blade| b.rotor.radius_m = r)))
            .collect(),
    }
}

/// The curve of one blade: (η, ν, C_Q) on the grid, most state steps, unconverged count.
fn curve(
    blade: &Blade,
    model: &vrs_monitor::inflow::rvm::RingVortexModel,
    ct: f32,
) -> (Vec<(f64, f64, f64)>, u16, usize) {
    let lh = (ct / 2.0).sqrt();
    let n = (-ETA_END / ETA_STEP).round() as usize;
    let (mut most, mut bad) = (0u16, 0usize);
    let pts = (0..=n)
        .map(|i| {
            let eta = -(i as f64) * ETA_STEP;
            let s = blade.trim(Some(model), ct, eta as f32 * lh);
            most = most.max(s.state_iterations);
            if s.status.contains(vrs_monitor::Status::NOT_CONVERGED) {
                bad += 1;
            }
            (eta, f64::from(s.nu), f64::from(s.cq))
        })
        .collect();
    (pts, most, bad)
}

/// Peak of ν over the grid, refined by the parabola through the highest point and its
/// neighbours.
fn peak(c: &[(f64, f64, f64)]) -> (f64, f64) {
    let (k, _) = c.iter().enumerate().fold((0, f64::NEG_INFINITY), |a, (i, p)| if p.1 > a.1 { (i, p.1) } else { a });
    if k == 0 || k + 1 >= c.len() {
        return (c[k].1, c[k].0);
    }
    let (y0, y1, y2) = (c[k - 1].1, c[k].1, c[k + 1].1);
    let den = y0 - 2.0 * y1 + y2;
    if den >= 0.0 {
        return (y1, c[k].0);
    }
    let d = 0.5 * (y0 - y2) / den; // offset in grid steps, towards larger index
    (y1 - 0.25 * (y0 - y2) * d, c[k].0 - d * ETA_STEP)
}

/// First η (going down from hover) where C_Q changes from positive to ≤ 0.
fn autorotation(c: &[(f64, f64, f64)]) -> Option<f64> {
    c.windows(2)
        .find(|w| w[0].2 > 0.0 && w[1].2 <= 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].2 / (w[0].2 - w[1].2))
}

pub fn compute(a: &Args) -> Result<Out, String> {
    if !(a.ct > 1e-4 && a.ct <= 0.02) {
        return Err(format!("--ct {} is outside the accepted range (0.0001, 0.02]", a.ct));
    }
    let inflow = if a.inflow == "uniform" { Inflow::Uniform } else { Inflow::ThreeState };
    let model = presets::model(&a.preset)?.model(a.rings, 3)?;
    let mut out: Vec<VariantOut> = Vec::new();
    for (name, blade) in variants(a.study, inflow) {
        let (c, most, bad) = curve(&blade, &model, a.ct);
        let (nu_peak, eta_peak) = peak(&c);
        let ar = autorotation(&c);
        let first = out.first();
        let rel = |v: f64, v0: f64| v / v0 - 1.0;
        let (pc, ec, ac, dmax) = match first {
            None => (0.0, 0.0, ar.map(|_| 0.0), 0.0),
            Some(f) => (
                rel(nu_peak, f.nu_peak),
                rel(eta_peak, f.eta_peak),
                ar.zip(f.eta_autorotation).map(|(x, x0)| rel(x, x0)),
                c.iter().zip(&f.curve).fold(0.0f64, |m, (p, q)| m.max((p.1 - q.1).abs())),
            ),
        };
        out.push(VariantOut {
            name,
            twist_deg: f64::from(blade.rotor.twist_rad).to_degrees(),
            taper_ratio: f64::from(blade.taper_ratio),
            rpm: f64::from(blade.rotor.rotor_speed_rad_s) * 60.0 / std::f64::consts::TAU,
            radius_m: f64::from(blade.rotor.radius_m),
            nu_peak,
            eta_peak,
            eta_autorotation: ar,
            peak_change: pc,
            peak_eta_change: ec,
            autorotation_change: ac,
            max_abs_nu_difference: dmax,
            most_state_steps: most,
            unconverged_points: bad,
            curve: c,
        });
    }
    Ok(Out {
        study: clap::ValueEnum::to_possible_value(&a.study).map_or_else(String::new, |v| v.get_name().to_string()),
        preset: a.preset.clone(),
        ct: a.ct,
        rings: a.rings,
        inflow: a.inflow.clone(),
        variants: out,
        reference: "Castles & Gray (test, as reported by Chen & Prasad): -12 deg twist raises peak nu 24 % at a 17 % \
                    higher descent rate, 3:1 taper raises the ideal-autorotation rate about 3 %, rotor speed and \
                    radius have no significant effect; the paper's RVM: +5 % at +7 % (twist), +3.55 % (taper)"
            .into(),
    })
}

pub fn run(a: &Args) -> Result<(), String> {
    let out = compute(a)?;
    std::fs::create_dir_all(&a.out).map_err(|e| format!("cannot create {}: {e}", a.out.display()))?;
    let stem = format!("sensitivity_{}", out.study.replace(' ', "_"));
    let mut csv = String::from("variant,eta,nu,cq\n");
    for v in &out.variants {
        for (e, n, q) in &v.curve {
            csv += &format!("{},{e:.4},{n:.6},{q:.6e}\n", v.name);
        }
    }
    let csv_path = a.out.join(format!("{stem}.csv"));
    std::fs::write(&csv_path, csv).map_err(|e| format!("cannot write {}: {e}", csv_path.display()))?;
    let series: Vec<Series> = out
        .variants
        .iter()
        .enumerate()
        .map(|(i, v)| Series {
            label: v.name.clone(),
            points: v.curve.iter().map(|p| (p.0, p.1)).collect(),
            color: palette(i),
            style: if i == 0 { Style::Line } else { Style::Dashed },
        })
        .collect();
    line_plot(
        &a.out.join(format!("{stem}.svg")),
        &format!("Sensitivity ({}): blade-element RVM, {} inflow, C_T {}", out.study, out.inflow, out.ct),
        "η = V_z / V_h",
        "ν = V_i / V_h (mean)",
        &series,
    )?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
        return Ok(());
    }
    println!(
        "sensitivity {}: blade-element rotor, {} inflow, {} rings, preset {}, C_T {} (Castles & Gray rotor)",
        out.study, out.inflow, out.rings, out.preset, out.ct
    );
    println!(
        "  {:<14} {:>8} {:>8} {:>9} {:>9} {:>10} {:>10} {:>10}",
        "variant", "ν_peak", "η_peak", "Δν_peak", "Δη_peak", "η_autorot", "Δη_autorot", "max|Δν|"
    );
    for v in &out.variants {
        let ar = v.eta_autorotation.map_or("none".into(), |x| format!("{x:.3}"));
        let dar = v.autorotation_change.map_or("-".into(), |x| format!("{:+.2}%", 100.0 * x));
        println!(
            "  {:<14} {:>8.4} {:>8.3} {:>+8.2}% {:>+8.2}% {:>10} {:>10} {:>10.2e}",
            v.name,
            v.nu_peak,
            v.eta_peak,
            100.0 * v.peak_change,
            100.0 * v.peak_eta_change,
            ar,
            dar,
            v.max_abs_nu_difference
        );
    }
    let bad: usize = out.variants.iter().map(|v| v.unconverged_points).sum();
    println!("  unconverged trims: {bad}; reference: {}", out.reference);
    println!("  wrote {} and {stem}.svg", csv_path.display());
    Ok(())
}
