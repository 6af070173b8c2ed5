//! The monitor's fixed-cost path: the tracking solvers (`momentum::track`,
//! `RingVortexModel::track`) against the f64 reference (`vrs_tables_gen::reference`), and the
//! exact exit speed of a boundary table against a brute-force march.

use vrs_monitor::inflow::momentum::{self, MassFlow};
use vrs_monitor::inflow::params::{RvmConfig, RvmConstants};
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::inflow::{FlightPoint, InflowSolution};
use vrs_monitor::stability::boundary::RegionTable;
use vrs_monitor::Status;
use vrs_tables_gen::reference::{self, ReferenceConfig};

mod reference_model;

const CT: f32 = 0.0066; // the Dauphin at 3500 kg, sea level

fn model(constants: RvmConstants, rings: u8) -> RingVortexModel {
    RingVortexModel::new(RvmConfig { constants, rings, blades: 4 }).expect("valid")
}

/// The f64 reference with the same constants (4 blades).
fn reference(c: RvmConstants, rings: u8) -> ReferenceConfig {
    reference_model::reference(c, usize::from(rings), 4)
}

/// Budget of a settled tracked ν against the reference, absolute: the tables' share measured
/// by `tests/rvm_reference.rs` (at most 2.4e-4, N = 3) plus the tracker's stop, a step of
/// 1e-4 · ν with ν ≤ 3 (the error after it is far smaller: Newton squares it).
const NU_BUDGET: f64 = 5.4e-4;

/// `steps` tracked updates at one point from a cold start; returns the last solution and the
/// number of updates until TRACKING cleared (None: never).
fn settle(m: &RingVortexModel, p: FlightPoint, steps: usize) -> (InflowSolution, Option<usize>) {
    let (mut nu0, mut axial, mut nu) = (f32::NAN, f32::NAN, f32::NAN);
    let mut settled = None;
    let mut s = None;
    for k in 1..=steps {
        let (base, ax, offset) = m.track_baseline(&p.check().expect("finite point"), nu0, axial);
        (nu0, axial) = (base.nu, ax.nu);
        let t = m.track(&p.check().expect("finite point"), nu, &base, &offset);
        nu = t.nu;
        if settled.is_none() && !t.status.contains(Status::TRACKING) {
            settled = Some(k);
        }
        s = Some(t);
    }
    (s.expect("steps > 0"), settled)
}

/// From a cold start every grid point settles within 12 updates, and the settled ν agrees
/// with the f64 reference's root (where that root is unique) within [`NU_BUDGET`]; on a coarser
/// sub-grid ν_η and ν_μ agree with central differences (±1e-3) of the reference's root to 2e-3
/// relative to 1 + |ν_η| + |ν_μ| (the reference's own difference error is ~1e-6, the tables'
/// slope error 2.6e-4 by `tests/rvm_reference.rs`, the slopes are taken one step before the
/// final iterate).
#[test]
fn tracking_settles_on_the_reference_solution() {
    let mut worst = (0.0f64, 0.0f64, 0usize);
    for constants in [RvmConstants::PAPER, RvmConstants::CALIBRATED] {
        for rings in [2u8, 3] {
            let (m, r) = (model(constants, rings), reference(constants, rings));
            for i in 0..=24 {
                for j in 0..=12 {
                    let (eta, mu_bar) = (0.5 - 0.25 * i as f32, 0.25 * j as f32);
                    let (e, u, ct) = (f64::from(eta), f64::from(mu_bar), f64::from(CT));
                    let want = r.solve(e, u, ct);
                    if want.roots.len() != 1 {
                        continue; // the branch a cold start lands on is not defined there
                    }
                    let p = FlightPoint { eta, mu_bar, ct: CT };
                    let (t, settled) = settle(&m, p, 40);
                    let n = settled.unwrap_or(usize::MAX);
                    assert!(n <= 12, "eta {eta} mu {mu_bar} N {rings}: settled after {n}");
                    let e_nu = (f64::from(t.nu) - want.nu).abs();
                    assert!(e_nu <= NU_BUDGET, "eta {eta} mu {mu_bar} N {rings}: nu {} vs {}", t.nu, want.nu);
                    worst.0 = worst.0.max(e_nu);
                    worst.2 = worst.2.max(n);
                    if i % 3 != 0 || j % 3 != 0 {
                        continue;
                    }
                    let h = 1e-3;
                    let roots = [
                        r.solve(e + h, u, ct),
                        r.solve(e - h, u, ct),
                        r.solve(e, u + h, ct),
                        r.solve(e, (u - h).abs(), ct),
                    ];
                    if roots.iter().any(|s| s.roots.len() != 1) || j == 0 {
                        continue; // μ̄ = 0: ν is even in μ̄, the one-sided difference is not a slope
                    }
                    let nu_eta = (roots[0].nu - roots[1].nu) / (2.0 * h);
                    let nu_mu = (roots[2].nu - roots[3].nu) / (2.0 * h);
                    let scale = 1.0 + nu_eta.abs() + nu_mu.abs();
                    let e_d = ((f64::from(t.nu_eta) - nu_eta).abs() + (f64::from(t.nu_mu) - nu_mu).abs()) / scale;
                    assert!(
                        e_d <= 2e-3,
                        "eta {eta} mu {mu_bar} N {rings}: slopes {} {} vs {nu_eta} {nu_mu}",
                        t.nu_eta,
                        t.nu_mu
                    );
                    worst.1 = worst.1.max(e_d);
                }
            }
        }
    }
    println!(
        "worst against the f64 reference: nu {:.2e}, slopes {:.2e}; settling {} updates",
        worst.0, worst.1, worst.2
    );
}

/// Along a steady descent from hover to η = −3 at 50 Hz (0.3 m/s² at the Dauphin's V_h,
/// Δη = 6e-4 per update) and μ̄ = 0.3, every fifth tracked ν lies within [`NU_BUDGET`] of one
/// of the f64 reference's roots (the tracker follows a branch; where there are several roots
/// the reference lists them all) — except at the fold where the branch the rotor is on ends
/// (N = 3, calibrated, near η = −1.66): there Newton slows down near the vanishing root and the
/// tracker needs a few updates to reach the remaining one. Every such update must carry
/// `TRACKING`, and at most 3 of the sampled updates (15 updates, 0.3 s at 50 Hz) may be off.
#[test]
fn tracking_follows_a_descent() {
    for rings in [2u8, 3] {
        let (m, r) = (model(RvmConstants::CALIBRATED, rings), reference(RvmConstants::CALIBRATED, rings));
        let (mut nu0, mut axial, mut nu) = (f32::NAN, f32::NAN, f32::NAN);
        let (mut worst, mut off) = (0.0f64, 0usize);
        for k in 0..=5000 {
            let p = FlightPoint { eta: -6e-4 * k as f32, mu_bar: 0.3, ct: CT };
            let (base, ax, offset) = m.track_baseline(&p.check().expect("finite point"), nu0, axial);
            (nu0, axial) = (base.nu, ax.nu);
            let t = m.track(&p.check().expect("finite point"), nu, &base, &offset);
            nu = t.nu;
            if k < 12 || k % 5 != 0 {
                continue; // cold start; sampled every fifth update
            }
            let want = r.solve(f64::from(p.eta), f64::from(p.mu_bar), f64::from(CT));
            let e = want.roots.iter().map(|x| (f64::from(t.nu) - x).abs()).fold(f64::INFINITY, f64::min);
            if e > NU_BUDGET {
                assert!(t.status.contains(Status::TRACKING), "k {k}: {e} without TRACKING");
                off += 1;
            } else {
                worst = worst.max(e);
            }
        }
        println!("N = {rings}: worst difference to the nearest reference root {worst:.2e} off the fold; {off} sampled updates off");
        assert!(off <= 3, "N = {rings}: {off} sampled updates off");
    }
}

/// The tracked (P13) root agrees with the f64 reference root once settled (to 2e-6 relative:
/// a few f32 ulps), within 10 calls from a cold start, over η −6..2, μ̄ 0..4.
#[test]
fn momentum_tracking_matches_the_reference() {
    for i in 0..=80 {
        for j in 0..=40 {
            let (eta, mu) = (2.0 - 0.1 * i as f32, 0.1 * j as f32);
            let want = reference::p13(f64::from(eta), f64::from(mu));
            let mut nu = f32::NAN;
            let mut n = None;
            for k in 1..=10 {
                let t = momentum::track(MassFlow::Augmented, eta, mu, nu);
                nu = t.nu;
                if n.is_none() && !t.status.contains(Status::TRACKING) {
                    n = Some(k);
                }
            }
            assert!(n.is_some(), "eta {eta} mu {mu}: not settled in 10 calls");
            assert!(((f64::from(nu) - want) / want).abs() <= 2e-6, "eta {eta} mu {mu}: {nu} vs {want}");
        }
    }
}

/// `position` gives the exit speed exactly: against a brute-force march in μ̄ (step 1e-4) on
/// the calibrated N = 2 and N = 3 tables, the first μ̄ outside agrees to the march's step.
#[test]
fn exit_speed_matches_a_brute_force_march() {
    let sigma_a = 0.083 * 5.73;
    for rings in [2u8, 3] {
        let table = RegionTable::compute(&model(RvmConstants::CALIBRATED, rings), sigma_a, CT);
        assert!(!table.empty);
        let mut checked = 0;
        for i in 0..=40 {
            for j in 0..=20 {
                let (mu, eta) = (0.02 * j as f32, -0.3 - 0.04 * i as f32);
                let p = table.position(mu, eta);
                assert_eq!(p.inside, table.contains(mu, eta));
                if !p.inside {
                    assert_eq!(p.mu_bar_to_leave, Some(mu));
                    continue;
                }
                let mut m = mu;
                while table.contains(m, eta) && m < 10.0 {
                    m += 1e-4;
                }
                let leave = p.mu_bar_to_leave.expect("the region closes");
                assert!((leave - m).abs() <= 2e-4, "mu {mu} eta {eta}: {leave} vs {m}");
                checked += 1;
            }
        }
        assert!(checked > 50, "only {checked} points inside");
    }
}
