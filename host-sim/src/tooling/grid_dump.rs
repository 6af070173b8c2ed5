//! `host-sim grid-dump`: the numbers a build's arithmetic choices can move — ν for N = 2 and 3
//! on the validation grid (η −4..2 step 0.1 × μ̄ 0..3 step 0.25; calibrated constants, N_b = 4,
//! C_T = 0.0068), the Dauphin monitor's boundary tables, and the descent margins along the
//! canned profile — as JSON; with `--compare FILE`, the largest differences against another
//! dump (e.g. one written by a `--features fast-math` build).

use clap::Args as ClapArgs;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use vrs_canned as canned;
use vrs_monitor::inflow::params::{RvmConfig, RvmConstants};
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_monitor::MonitorConfig;

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Compare with this earlier dump instead of printing the JSON.
    #[arg(long)]
    pub compare: Option<PathBuf>,
}

#[derive(Serialize, Deserialize)]
pub struct Dump {
    pub fast_math: bool,
    pub nu_2: Vec<f32>,
    pub nu_3: Vec<f32>,
    /// η_entry and η_exit at the nodes of the Warning then the Caution table.
    pub boundary_eta: Vec<f32>,
    /// μ̄ where the Warning and the Caution regions close.
    pub boundary_closes: Vec<f32>,
    /// Caution then Warning descent margins (m/s) along the canned profile (null: none).
    pub margins_m_s: Vec<Option<f32>>,
}

pub fn dump() -> Result<Dump, String> {
    let model = |rings| {
        RingVortexModel::new(RvmConfig { constants: RvmConstants::CALIBRATED, rings, blades: 4 })
            .map_err(|e| e.to_string())
    };
    let (m2, m3) = (model(2)?, model(3)?);
    let (mut nu_2, mut nu_3) = (Vec::new(), Vec::new());
    for i in 0..=60 {
        for j in 0..=12 {
            let p = FlightPoint { eta: -4.0 + 0.1 * i as f32, mu_bar: 0.25 * j as f32, ct: 0.0068 };
            nu_2.push(m2.solve(p, RootChoice::HoverSide).nu);
            nu_3.push(m3.solve(p, RootChoice::HoverSide).nu);
        }
    }
    let mut mon = crate::monitors::rvm(MonitorConfig::DAUPHIN)?;
    let (w, c) = (mon.boundaries().warning, mon.boundaries().caution);
    let edges = |t: &vrs_monitor::stability::boundary::RegionTable| {
        t.nodes().map(|n| n.0).into_iter().chain(t.nodes().map(|n| n.1)).collect::<Vec<f32>>()
    };
    let boundary_eta = [edges(&w), edges(&c)].concat();
    let mut margins_m_s = Vec::new();
    for i in 0..canned::LEN {
        let (_, dt, inputs) = canned::sample(i);
        let o = mon.update(dt, &inputs);
        margins_m_s.push(o.criteria.caution.descent_margin_m_s);
        margins_m_s.push(o.criteria.warning.descent_margin_m_s);
    }
    Ok(Dump {
        fast_math: cfg!(feature = "fast-math"),
        nu_2,
        nu_3,
        boundary_eta,
        boundary_closes: vec![w.mu_bar_max, c.mu_bar_max],
        margins_m_s,
    })
}

fn max_diff(a: &[f32], b: &[f32]) -> f32 {
    a.iter().zip(b).filter(|(x, y)| x.is_finite() && y.is_finite()).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max)
}

pub fn run(a: &Args) -> Result<(), String> {
    let d = dump()?;
    match &a.compare {
        None => println!("{}", serde_json::to_string(&d).map_err(|e| e.to_string())?),
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            let o: Dump = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", p.display()))?;
            println!(
                "largest differences, this build (fast_math = {}) vs {} (fast_math = {}):",
                d.fast_math,
                p.display(),
                o.fast_math
            );
            println!(
                "  nu, N = 2: {:.2e}; N = 3: {:.2e} ({} grid points)",
                max_diff(&d.nu_2, &o.nu_2),
                max_diff(&d.nu_3, &o.nu_3),
                d.nu_2.len()
            );
            println!(
                "  boundary eta: {:.2e}; closing mu_bar: {:.2e}",
                max_diff(&d.boundary_eta, &o.boundary_eta),
                max_diff(&d.boundary_closes, &o.boundary_closes)
            );
            let (a, b): (Vec<f32>, Vec<f32>) =
                d.margins_m_s.iter().zip(&o.margins_m_s).filter_map(|(x, y)| Some(((*x)?, (*y)?))).unzip();
            let same_presence = d.margins_m_s.iter().zip(&o.margins_m_s).all(|(x, y)| x.is_some() == y.is_some());
            println!(
                "  descent margins along the canned profile: {:.2e} m/s (same margins present: {same_presence})",
                max_diff(&a, &b)
            );
        }
    }
    Ok(())
}
