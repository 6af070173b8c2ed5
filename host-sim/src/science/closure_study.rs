//! `host-sim closure-study`: why the reduced model's VRS regions close where they do in μ̄, on
//! the Dauphin rotor. Three tables:
//! 1. **Mechanisms, each recalibrated**: the crate's model with or without (M9) (ring strength
//!    tied to the axial-flight inflow, p fitted) and (M10) (in-plane sweep at the ring's mean
//!    age), and (M11) (the rings carried aft at k_x V_x, k_x from Wolkovitch's wake transport
//!    velocity as Johnson 2005 uses it: 0.65, and the ends of its fits 0.60 and 0.74), every
//!    variant fitted by `host-sim calibrate`'s own problem (Castles & Gray plus
//!    Johnson's zero-damping region, same starts and iterations), so a row shows what the
//!    mechanism can reach, not what it does to someone else's constants.
//! 2. **Diagnostics at the adopted constants**, f64 variants of (M3) with the crate's k_ring
//!    table: the adopted model itself (a check against table 1), without the aft sweep, with
//!    the (P13) baseline frozen at μ̄ = 0, and with the ring strength fixed at the blade's
//!    bound circulation (no free constant).
//! 3. **The first-harmonic route**: how much of the rings' effect on the mean thrust of a
//!    trimmed rotor can come through their azimuthal variation ([`first_harmonic_rows`]).
//!
//! The coupled heave–inflow criterion is shown equal to the quasi-steady one by
//! `tests/stability.rs`; the seven-state inflow itself is not built (docs/model-and-calibration.md "Why the boundary
//! closes where it does").

use crate::presets;
use crate::science::calibrate::{self, Mechanism, Problem};
use crate::science::castles_gray;
use clap::Args as ClapArgs;
use serde::Serialize;
use std::fmt::Write as _;
use vrs_monitor::inflow::params::{RvmConfig, RvmConstants};
use vrs_monitor::inflow::rings::k_ring;
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_tables_gen::reference::p13;

#[derive(ClapArgs)]
pub struct Args {
    /// Nelder–Mead iterations per start of each recalibration (1–10000; `calibrate`'s default).
    #[arg(long, default_value_t = 250, value_parser = clap::value_parser!(u64).range(1..=10_000))]
    pub iterations: u64,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
    /// Also write the tables as Markdown to this file, with the command that writes it again
    /// (host-sim/figures/CLOSURE.md, which the docs quote).
    #[arg(long)]
    pub figures: Option<std::path::PathBuf>,
}

/// How strong a ring is, Γ / (R V_h).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Strength {
    /// (P8) with (M9): k_Γ (ν + p (ν0(η, 0) − ν0(η, μ̄))), the model's own.
    Model,
    /// Γ / (R V_h) = 2 s: the tip vortex of `spacing_factor` blade passages at the bound
    /// circulation of uniform loading, Γ_b = 2T / (ρ N_b Ω R²), i.e. Γ_b / (R V_h) = 4π
    /// sqrt(C_T / 2) / N_b (no free constant; fixed by thrust, so constant in μ̄ and η).
    BoundCirculation,
}

/// One diagnostic variant of the reduced model.
#[derive(Clone, Copy, Debug)]
struct Variant {
    name: &'static str,
    strength: Strength,
    /// Aft sweep as (M10) with the constants' a; false: no sweep, x_m = 0.
    sweep: bool,
    /// (P13) evaluated at the real μ̄ (false: at μ̄ = 0).
    baseline_mu: bool,
}

const VARIANTS: [Variant; 4] = [
    Variant {
        name: "adopted model (check against table 1)",
        strength: Strength::Model,
        sweep: true,
        baseline_mu: true,
    },
    Variant { name: "no aft sweep (x_m = 0)", strength: Strength::Model, sweep: false, baseline_mu: true },
    Variant { name: "(P13) baseline at mu_bar = 0", strength: Strength::Model, sweep: true, baseline_mu: false },
    Variant {
        name: "strength = bound circulation (2 s)",
        strength: Strength::BoundCirculation,
        sweep: true,
        baseline_mu: true,
    },
];

/// k_x of (M11) from Wolkovitch's wake transport velocity as Johnson (NASA TP-2005-213477)
/// uses it: k = 0.65, fits 0.60–0.74.
const WOLKOVITCH_K: [f32; 3] = [0.65, 0.60, 0.74];

/// The adopted model with the rings carried aft at k_x V_x (M11).
const fn with_transport(k: f32) -> Mechanism {
    Mechanism { in_plane_transport: k, ..Mechanism::ADOPTED }
}

/// The recalibrated mechanisms of table 1.
const MECHANISMS: [(&str, Mechanism); 7] = [
    (
        "(P8) strength, (M1) sweep: the model without (M9), (M10)",
        Mechanism { fit_axial_strength: false, in_plane_age_offset: 0.0, in_plane_transport: 1.0 },
    ),
    (
        "(M9) axial-flight strength, p fitted",
        Mechanism { fit_axial_strength: true, in_plane_age_offset: 0.0, in_plane_transport: 1.0 },
    ),
    (
        "(M10) sweep at the mean age, a = 1/2",
        Mechanism { fit_axial_strength: false, in_plane_age_offset: 0.5, in_plane_transport: 1.0 },
    ),
    ("(M9) + (M10): adopted", Mechanism::ADOPTED),
    ("(M9) + (M10) + (M11) wake transport, k_x = 0.65 (Wolkovitch)", with_transport(WOLKOVITCH_K[0])),
    ("(M9) + (M10) + (M11), k_x = 0.60 (low end of the fits)", with_transport(WOLKOVITCH_K[1])),
    ("(M9) + (M10) + (M11), k_x = 0.74 (high end of the fits)", with_transport(WOLKOVITCH_K[2])),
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

    /// F(ν) of the variant's (M3): ν − ν0 − (Γ / (R V_h)) Σ k_ring.
    fn residual(&self, nu: f64, eta: f64, mu: f64) -> f64 {
        let (c, s) = (-f64::from(self.c.nu_peak) / f64::from(self.c.eta_peak), self.spacing());
        let age = f64::from(self.c.in_plane_age_offset);
        let sum: f64 = (1..=self.rings)
            .map(|m| {
                let transport = f64::from(self.c.in_plane_transport);
                let x = if self.v.sweep { transport * mu * s * (m as f64 - age) } else { 0.0 };
                let z = (nu + c * eta) * s * m as f64;
                f64::from(k_ring(x as f32, z as f32, self.c.core_radius).value)
            })
            .sum();
        let nu0 = p13(eta, if self.v.baseline_mu { mu } else { 0.0 });
        let gamma = match self.v.strength {
            Strength::Model => {
                let delta = f64::from(self.c.axial_strength) * (p13(eta, 0.0) - nu0);
                f64::from(self.c.k_gamma) * (nu + delta)
            }
            Strength::BoundCirculation => 2.0 * s,
        };
        nu - nu0 - gamma * sum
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

/// A row of table 1: a mechanism, recalibrated.
#[derive(Serialize)]
struct FittedRow {
    mechanism: &'static str,
    constants: RvmConstants,
    /// μ̄ where the region closes (the boundary search's bisection), N = 2 and N = 3; None:
    /// no region, or still open at μ̄ = 3.
    closes_at: [Option<f32>; 2],
    /// (entry, exit) at μ̄ = 0, N = 2 and N = 3.
    axial: [Option<(f32, f32)>; 2],
    /// N = 2 lies inside N = 3 at every calibration sample.
    nested: bool,
    /// Castles & Gray RMS of ν − λ1 (N = 2, 3 blades, each run's C_T; λ2 ≤ 2.4): all, λ2 < 1.
    castles_gray_rms: (f64, f64),
}

/// A row of table 2: a diagnostic variant at the adopted constants.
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

/// A row of table 3: how much the rings' azimuthal variation can reach the mean thrust.
#[derive(Serialize)]
struct HarmonicRow {
    mu_bar: f64,
    rings: u8,
    /// η of the row (the middle of the region at this μ̄, or the region's closing point).
    eta: f64,
    /// Advance ratio μ = μ̄ sqrt(C_T / 2).
    mu: f64,
    /// ∫ r w_2c dr / ∫ r w_0 dr: the rings' cos 2ψ harmonic against their azimuth mean at the
    /// blade stations (r from the root cut-out 0.15 to the tip).
    w2c_over_w0: f64,
    /// μ² · that ratio: the share of the rings' effect on the mean thrust that reaches it
    /// through the azimuthal variation (the θ1s trim), see the module docs of table 3.
    thrust_share: f64,
}

#[derive(Serialize)]
struct Out {
    recalibrated: Vec<FittedRow>,
    diagnostics: Vec<Row>,
    first_harmonic: Vec<HarmonicRow>,
}

/// Table 3 (docs/model-and-calibration.md "Why the boundary closes where it does"): for a trimmed rotor (zero
/// first-harmonic flapping) with linear aerodynamics and U_T = r + μ sin ψ, the azimuth-mean
/// thrust sees the inflow only through its azimuth mean λ0(r) and the longitudinal cyclic θ1s;
/// the rings (symmetric about the x–z plane) and the skewed-wake gradient λ1c r cos ψ have no
/// sin ψ part, and the cos ψ parts are trimmed by θ1c, which the mean thrust does not see. What
/// remains is the rings' cos 2ψ harmonic λ2c(r) in the θ1s trim (μ sin ψ · λ2c cos 2ψ has a
/// sin ψ part), which changes the thrust by −(σa/2) μ² ∫ r λ2c dr against the rings' own
/// −(σa/2) ∫ r λ_ring,0 dr: the fraction μ² ∫ r w2c / ∫ r w0 computed here.
fn first_harmonic_rows(c: RvmConstants) -> Result<Vec<HarmonicRow>, String> {
    use vrs_monitor::tables::generated::RING_FIELD;
    const STATIONS: usize = 40;
    const AZIMUTHS: usize = 72;
    let mut rows = Vec::new();
    for rings in [2u8, 3] {
        let m = RingVortexModel::new(RvmConfig { constants: c, rings, blades: 4 }).map_err(|e| e.to_string())?;
        let table = vrs_monitor::stability::boundary::RegionTable::compute(
            &m,
            presets::rotor("dauphin")?.sigma_a(),
            DAUPHIN_CT as f32,
        );
        for mu_bar in [0.3f64, 0.5, 0.7, 0.9] {
            let Some((entry, exit)) = table.interval(mu_bar as f32) else { continue };
            let eta = 0.5 * f64::from(entry + exit);
            let s = m.solve(
                FlightPoint { eta: eta as f32, mu_bar: mu_bar as f32, ct: DAUPHIN_CT as f32 },
                RootChoice::HoverSide,
            );
            let (mut w0, mut w2) = (0.0f64, 0.0f64);
            for j in 0..STATIONS {
                let r = 0.15 + 0.85 * (j as f64 + 0.5) / STATIONS as f64;
                for k in 0..AZIMUTHS {
                    let psi = std::f64::consts::TAU * (k as f64 + 0.5) / AZIMUTHS as f64;
                    let mut w = 0.0f64;
                    for ring in s.rings.iter().take(usize::from(rings)) {
                        let (x, z) = (f64::from(ring.x), f64::from(ring.z));
                        let rho = ((r * psi.cos() - x).powi(2) + (r * psi.sin()).powi(2)).sqrt();
                        let zeta = (z * z + f64::from(c.core_radius).powi(2)).sqrt();
                        w += f64::from(RING_FIELD.lookup_value(rho as f32, zeta as f32).value);
                    }
                    w0 += r * w;
                    w2 += r * w * 2.0 * (2.0 * psi).cos();
                }
            }
            let mu = mu_bar * (DAUPHIN_CT / 2.0).sqrt();
            let ratio = w2 / w0;
            rows.push(HarmonicRow { mu_bar, rings, eta, mu, w2c_over_w0: ratio, thrust_share: mu * mu * ratio });
        }
    }
    Ok(rows)
}

/// RMS of all errors and of those at λ2 < 1, from (λ2, error) pairs.
fn rms_pair(e: &[(f64, f64)]) -> (f64, f64) {
    let rms = |v: Vec<f64>| (v.iter().map(|e| e * e).sum::<f64>() / v.len().max(1) as f64).sqrt();
    (rms(e.iter().map(|x| x.1).collect()), rms(e.iter().filter(|x| x.0 < 1.0).map(|x| x.1).collect()))
}

/// Castles & Gray points compared (λ1 from thrust, λ2 ≤ 2.4, as `validate` does).
fn compared(points: &[castles_gray::Point]) -> Vec<&castles_gray::Point> {
    points.iter().filter(|p| p.lambda1_thrust.is_some() && p.lambda2 <= 2.4).collect()
}

fn castles_gray_rms(v: Variant, c: RvmConstants, points: &[castles_gray::Point]) -> (f64, f64) {
    let e: Vec<(f64, f64)> = compared(points)
        .into_iter()
        .map(|p| {
            let m = Model { c, rings: 2, blades: 3.0, ct: p.ct, v };
            (p.lambda2, m.near(-p.lambda2, 0.0, f64::NAN) - p.lambda1_thrust.unwrap_or(f64::NAN))
        })
        .collect();
    rms_pair(&e)
}

/// The crate's model with `c` against Castles & Gray (as `validate castles-gray`).
fn crate_castles_gray_rms(c: RvmConstants, points: &[castles_gray::Point]) -> Result<(f64, f64), String> {
    let m = RingVortexModel::new(RvmConfig { constants: c, rings: 2, blades: 3 }).map_err(|e| e.to_string())?;
    let e: Vec<(f64, f64)> = compared(points)
        .into_iter()
        .map(|p| {
            let s =
                m.solve(FlightPoint { eta: -p.lambda2 as f32, mu_bar: 0.0, ct: p.ct as f32 }, RootChoice::HoverSide);
            (p.lambda2, f64::from(s.nu) - p.lambda1_thrust.unwrap_or(f64::NAN))
        })
        .collect();
    Ok(rms_pair(&e))
}

fn fitted_row(
    name: &'static str,
    mechanism: Mechanism,
    points: &[castles_gray::Point],
    iterations: u64,
) -> Result<FittedRow, String> {
    let rotor = presets::rotor("dauphin")?;
    let make = || Problem { mechanism, ..Problem::new(points, rotor.clone(), 1.0) };
    let (best, _, _) = calibrate::fit_best(make, iterations)?;
    let c = mechanism.constants(&best);
    let r = make().residuals(c)?;
    Ok(FittedRow {
        mechanism: name,
        constants: c,
        closes_at: [r.n2_closes_at, r.n3_closes_at],
        axial: [r.n2_at_0, r.n3_at_0],
        nested: r.nested,
        castles_gray_rms: crate_castles_gray_rms(c, points)?,
    })
}

pub fn run(a: &Args) -> Result<(), String> {
    let (_, points, _) = castles_gray::load(None, &[])?;
    let recalibrated: Vec<FittedRow> =
        MECHANISMS.iter().map(|&(name, m)| fitted_row(name, m, &points, a.iterations)).collect::<Result<_, _>>()?;
    let c = RvmConstants::CALIBRATED;
    let diagnostics: Vec<Row> = VARIANTS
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
    let first_harmonic = first_harmonic_rows(c)?;
    if a.json {
        let out = Out { recalibrated, diagnostics, first_harmonic };
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
        return Ok(());
    }
    let mut t = String::new();
    let axial32 = |x: Option<(f32, f32)>| x.map_or("none".to_string(), |(e, x)| format!("{e:.3} … {x:.3}"));
    let closes32 = |c: Option<f32>| c.map_or("never".to_string(), |m| format!("{m:.3}"));
    writeln!(t, "closure study, table 1: each mechanism recalibrated (calibrate's targets, {} iterations per start); Dauphin, C_T {DAUPHIN_CT}\n", a.iterations).ok();
    writeln!(t, "| mechanism | p (M9) | δ/R | closes at (N = 2 / N = 3) | axial N = 2 | axial N = 3 | nested | C&G RMS (all / lambda2 < 1) |\n|---|---|---|---|---|---|---|---|"
    ).ok();
    for r in &recalibrated {
        writeln!(
            t,
            "| {} | {:.3} | {:.4} | {} / {} | {} | {} | {} | {:.3} / {:.3} |",
            r.mechanism,
            r.constants.axial_strength,
            r.constants.core_radius,
            closes32(r.closes_at[0]),
            closes32(r.closes_at[1]),
            axial32(r.axial[0]),
            axial32(r.axial[1]),
            if r.nested { "yes" } else { "no" },
            r.castles_gray_rms.0,
            r.castles_gray_rms.1
        )
        .ok();
    }
    let closes = |c: Closure| match c {
        Closure::By(m) => format!("{m:.2}"),
        Closure::Open => format!("open at {MU_MAX}"),
        Closure::NoRegion => "no region".to_string(),
    };
    let axial = |x: Option<(f64, f64)>| x.map_or("none".to_string(), |(e, x)| format!("{e:.3} … {x:.3}"));
    t.push('\n');
    writeln!(
        t,
        "closure study, table 2: diagnostics at the calibrated constants (f64, not refitted), mu_bar step {MU_STEP}\n"
    )
    .ok();
    writeln!(t, "| variant | closes by (N = 2 / N = 3) | axial N = 2 | axial N = 3 | C&G RMS (all / lambda2 < 1) |\n|---|---|---|---|---|"
    ).ok();
    for r in &diagnostics {
        writeln!(
            t,
            "| {} | {} / {} | {} | {} | {:.3} / {:.3} |",
            r.mechanism,
            closes(r.closes_by[0]),
            closes(r.closes_by[1]),
            axial(r.axial[0]),
            axial(r.axial[1]),
            r.castles_gray_rms.0,
            r.castles_gray_rms.1
        )
        .ok();
    }
    t.push('\n');
    writeln!(t, "closure study, table 3: the rings' azimuthal variation and the mean thrust (trimmed rotor, calibrated constants, middle of each region)\n"
    ).ok();
    writeln!(t, "| mu_bar | N | eta | mu | int r w2c / int r w0 | share of the rings' thrust effect (mu^2 x ratio) |\n|---|---|---|---|---|---|").ok();
    for r in &first_harmonic {
        writeln!(
            t,
            "| {} | {} | {:.3} | {:.4} | {:.3} | {:.1e} |",
            r.mu_bar, r.rings, r.eta, r.mu, r.w2c_over_w0, r.thrust_share
        )
        .ok();
    }
    print!("{t}");
    if let Some(path) = &a.figures {
        let header = format!(
            "# Why the boundary closes where it does\n\n\
             Generated by `host-sim closure-study --iterations {} --figures {}` (do not edit; about 8 min in a \
             release build, so CI does not rerun it: rerun it after a change of the model and commit the file). \
             docs/model-and-calibration.md reads these tables.\n\n",
            a.iterations,
            path.display()
        );
        std::fs::write(path, header + &t).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
