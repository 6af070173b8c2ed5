//! `host-sim closure-study`: why the reduced model's VRS regions close where they do in μ̄
//! (issue #12, item 1). Each candidate mechanism is a variant of (M3) evaluated here in f64
//! with the crate's k_ring table (the same data as the crate), at the calibrated constants on
//! the Dauphin rotor; no variant is recalibrated, so a row shows what that mechanism alone does
//! to today's model. The variants are hypotheses under study, not the model: the crate keeps
//! (M3) as MODEL.md states it.
//!
//! Rows: today's model; two diagnostics that switch off one μ̄ dependence each (the rings' aft
//! sweep, the (P13) baseline's μ̄); ring strength tied to the blade's bound circulation or to
//! the axial inflow; ring centres at the mean age of their vorticity. The coupled heave–inflow
//! criterion and the seven-state inflow are stated in the text (README "Why the boundary
//! closes where it does").

use crate::castles_gray;
use clap::Args as ClapArgs;
use serde::Serialize;
use vrs_monitor::params::RvmConstants;
use vrs_monitor::rings::k_ring;
use vrs_tables_gen::reference::p13;

#[derive(ClapArgs)]
pub struct Args {
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// How strong a ring is, Γ / (R V_h) = k_Γ · G.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Strength {
    /// (P8): G = ν, the total induced velocity.
    InducedVelocity,
    /// G = ν · ν0(η, 0) / ν0(η, μ̄): the induced velocity without the in-plane flow's dilution
    /// of the baseline (identical to (P8) at μ̄ = 0).
    AxialInflow,
    /// Γ / (R V_h) = 2 s: the tip vortex of `spacing_factor` blade passages at the bound
    /// circulation of uniform loading, Γ_b = 2T / (ρ N_b Ω R²), i.e. Γ_b / (R V_h) = 4π
    /// sqrt(C_T / 2) / N_b (no free constant; fixed by thrust, so constant in μ̄).
    BoundCirculation,
}

/// One variant of the reduced model.
#[derive(Clone, Copy, Debug)]
struct Variant {
    name: &'static str,
    strength: Strength,
    /// Aft sweep x_m = μ̄ s (m − age_offset); None: no sweep (diagnostic).
    age_offset: Option<f64>,
    /// (P13) evaluated at the real μ̄ (false: at μ̄ = 0, diagnostic).
    baseline_mu: bool,
}

const VARIANTS: [Variant; 7] = [
    Variant {
        name: "today: (P8) strength, free-stream sweep",
        strength: Strength::InducedVelocity,
        age_offset: Some(0.0),
        baseline_mu: true,
    },
    Variant {
        name: "diagnostic: no aft sweep (x_m = 0)",
        strength: Strength::InducedVelocity,
        age_offset: None,
        baseline_mu: true,
    },
    Variant {
        name: "diagnostic: (P13) baseline at mu_bar = 0",
        strength: Strength::InducedVelocity,
        age_offset: Some(0.0),
        baseline_mu: false,
    },
    Variant {
        name: "strength = bound circulation (2 s)",
        strength: Strength::BoundCirculation,
        age_offset: Some(0.0),
        baseline_mu: true,
    },
    Variant {
        name: "strength tied to the axial inflow",
        strength: Strength::AxialInflow,
        age_offset: Some(0.0),
        baseline_mu: true,
    },
    Variant {
        name: "ring centre at mean vorticity age (m - 1/2)",
        strength: Strength::InducedVelocity,
        age_offset: Some(0.5),
        baseline_mu: true,
    },
    Variant {
        name: "axial-inflow strength + mean age",
        strength: Strength::AxialInflow,
        age_offset: Some(0.5),
        baseline_mu: true,
    },
];

/// The Dauphin at 3500 kg, sea level (MODEL.md §8).
const DAUPHIN_CT: f64 = 0.006_754;
/// μ̄ step of the closure scan.
const MU_STEP: f64 = 0.05;
/// Largest μ̄ scanned: a region still open there is reported as open.
const MU_MAX: f64 = 2.0;

/// The model: constants, ring count, blades, C_T, variant.
struct Model {
    c: RvmConstants,
    rings: usize,
    blades: f64,
    ct: f64,
    v: Variant,
}

impl Model {
    fn spacing(&self) -> f64 {
        (self.ct / 2.0).sqrt() * std::f64::consts::TAU / self.blades * f64::from(self.c.spacing_factor)
    }

    /// F(ν) of the variant's (M3): ν − ν0 − k_Γ G Σ k_ring.
    fn residual(&self, nu: f64, eta: f64, mu: f64) -> f64 {
        let (c, s) = (-f64::from(self.c.nu_peak) / f64::from(self.c.eta_peak), self.spacing());
        let sum: f64 = (1..=self.rings)
            .map(|m| {
                let x = self.v.age_offset.map_or(0.0, |a| mu * s * (m as f64 - a));
                let z = (nu + c * eta) * s * m as f64;
                f64::from(k_ring(x as f32, z as f32, self.c.core_radius).value)
            })
            .sum();
        let nu0 = p13(eta, if self.v.baseline_mu { mu } else { 0.0 });
        let (kg, g) = match self.v.strength {
            Strength::InducedVelocity => (f64::from(self.c.k_gamma), nu),
            Strength::AxialInflow => (f64::from(self.c.k_gamma), nu * p13(eta, 0.0) / nu0),
            Strength::BoundCirculation => (1.0, 2.0 * s),
        };
        nu - nu0 - kg * g * sum
    }

    /// Every root in (0.05, 6], by a 300-interval scan and bisection to 1e-12.
    fn roots(&self, eta: f64, mu: f64) -> Vec<f64> {
        let f = |nu: f64| self.residual(nu, eta, mu);
        vrs_tables_gen::reference::scan_roots(f, 0.05, 6.0, 300)
    }

    /// The root nearest `prev` (the largest, hover side, when `prev` is NaN): searched first in
    /// prev ± 15 % (a 24-interval scan, enough for continuation along a scan), then on the
    /// whole bracket.
    fn near(&self, eta: f64, mu: f64, prev: f64) -> f64 {
        let nearest = |r: Vec<f64>| r.into_iter().min_by(|a, b| (a - prev).abs().total_cmp(&(b - prev).abs()));
        if prev.is_finite() {
            let f = |nu: f64| self.residual(nu, eta, mu);
            if let Some(r) = nearest(vrs_tables_gen::reference::scan_roots(f, 0.85 * prev, 1.15 * prev, 24)) {
                return r;
            }
        }
        let r = self.roots(eta, mu);
        if prev.is_nan() {
            return r.last().copied().unwrap_or(f64::NAN);
        }
        nearest(r).unwrap_or(f64::NAN)
    }

    /// Along a descent at μ̄ (η from 0.5 to −3 by 0.025, the root continued): the first
    /// unstable interval (entry, exit) of 1 + ν_η (central difference, 1e-4) and the minimum.
    fn scan(&self, mu: f64) -> (Option<(f64, f64)>, f64) {
        let (h, d) = (0.025, 1e-4);
        let (mut prev, mut g_prev) = (f64::NAN, 1.0);
        let (mut entry, mut exit, mut g_min) = (None, None, f64::INFINITY);
        for i in 0..=140 {
            let eta = 0.5 - h * i as f64;
            let nu = self.near(eta, mu, prev);
            let g = 1.0 + (self.near(eta + d, mu, nu) - self.near(eta - d, mu, nu)) / (2.0 * d);
            g_min = g_min.min(g);
            // Crossings located by linear interpolation between the scan points.
            let cross = eta + h * g / (g - g_prev);
            if entry.is_none() && g < 0.0 && g_prev >= 0.0 {
                entry = Some(cross);
            } else if entry.is_some() && exit.is_none() && g >= 0.0 && g_prev < 0.0 {
                exit = Some(cross);
            }
            (g_prev, prev) = (g, nu);
        }
        (entry.map(|e| (e, exit.unwrap_or(-3.0))), g_min)
    }

    /// The first μ̄ of the scan with no unstable point after one with.
    fn closes_at(&self) -> Closure {
        let mut seen = false;
        for j in 0..=(MU_MAX / MU_STEP).round() as usize {
            let mu = MU_STEP * j as f64;
            let has = self.scan(mu).1 < 0.0;
            if seen && !has {
                return Closure::By(mu);
            }
            seen |= has;
        }
        if seen {
            Closure::Open
        } else {
            Closure::NoRegion
        }
    }
}

/// Where a region closes in μ̄.
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "snake_case")]
enum Closure {
    /// At the first μ̄ step with no unstable point.
    By(f64),
    /// Still open at [`MU_MAX`].
    Open,
    /// No unstable point at any μ̄.
    NoRegion,
}

#[derive(Serialize)]
struct Row {
    mechanism: &'static str,
    /// μ̄ of the first scan step (0.05) without a region, N = 2 and N = 3.
    closes_by: [Closure; 2],
    /// (entry, exit) at μ̄ = 0, N = 2 and N = 3.
    axial: [Option<(f64, f64)>; 2],
    /// Castles & Gray RMS of ν − λ1 (N = 2, 3 blades, each run's C_T): all points, λ2 < 1.
    castles_gray_rms: (f64, f64),
}

fn castles_gray_rms(v: Variant, c: RvmConstants, points: &[castles_gray::Point]) -> (f64, f64) {
    let (mut all, mut low) = (Vec::new(), Vec::new());
    for p in points {
        let Some(l1) = p.lambda1_thrust else { continue };
        let m = Model { c, rings: 2, blades: 3.0, ct: p.ct, v };
        let e = m.near(-p.lambda2, 0.0, f64::NAN) - l1;
        all.push(e);
        if p.lambda2 < 1.0 {
            low.push(e);
        }
    }
    let rms = |v: &[f64]| (v.iter().map(|e| e * e).sum::<f64>() / v.len().max(1) as f64).sqrt();
    (rms(&all), rms(&low))
}

pub fn run(a: &Args) -> Result<(), String> {
    let c = RvmConstants::CALIBRATED;
    let (_, points, _) = castles_gray::load(None)?;
    let rows: Vec<Row> = VARIANTS
        .iter()
        .map(|&v| {
            let model = |rings| Model { c, rings, blades: 4.0, ct: DAUPHIN_CT, v };
            let (m2, m3) = (model(2), model(3));
            Row {
                mechanism: v.name,
                closes_by: [m2.closes_at(), m3.closes_at()],
                axial: [m2.scan(0.0).0, m3.scan(0.0).0],
                castles_gray_rms: castles_gray_rms(v, c, &points),
            }
        })
        .collect();
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows).map_err(|e| e.to_string())?);
        return Ok(());
    }
    let closes = |c: Closure| match c {
        Closure::By(m) => format!("{m:.2}"),
        Closure::Open => format!("open at {MU_MAX}"),
        Closure::NoRegion => "no region".to_string(),
    };
    let axial = |x: Option<(f64, f64)>| x.map_or("none".to_string(), |(e, x)| format!("{e:.3} … {x:.3}"));
    println!("closure study: Dauphin, C_T {DAUPHIN_CT}, calibrated constants, mu_bar step {MU_STEP}");
    println!(
        "| mechanism | closes by (N = 2 / N = 3) | axial N = 2 | axial N = 3 | C&G RMS (all / lambda2 < 1) |\n|---|---|---|---|---|"
    );
    for r in &rows {
        println!(
            "| {} | {} / {} | {} | {} | {:.3} / {:.3} |",
            r.mechanism,
            closes(r.closes_by[0]),
            closes(r.closes_by[1]),
            axial(r.axial[0]),
            axial(r.axial[1]),
            r.castles_gray_rms.0,
            r.castles_gray_rms.1
        );
    }
    Ok(())
}
