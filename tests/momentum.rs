//! Momentum theory and (P13) in f32 against closed forms and the f64 reference.

use vrs_monitor::inflow::momentum::{self, MassFlow, MAX_ITERATIONS};
use vrs_monitor::Status;
use vrs_tables_gen::reference;

mod report;

/// MODEL.md §2: ideal autorotation (η + ν = 0) of (P13) at μ̄ = 0 is at η = −sqrt(2.72).
#[test]
fn p13_ideal_autorotation() {
    let eta = -(2.72_f64.sqrt()); // −1.64924
    assert!((eta + 1.6492).abs() < 1e-4);
    let s = momentum::solve(MassFlow::Augmented, -1.6492, 0.0);
    assert!(s.status.is_ok());
    assert!((s.nu - 1.6492).abs() <= 1e-3, "eta + nu = {}", -1.6492 + s.nu);
    assert!((-1.6492 + s.nu).abs() <= 1e-3);
}

/// MODEL.md §2: ν0(−1.5, 0) = 1.7024 (plain momentum theory: 2.0, the P3 closed form).
#[test]
fn p13_at_eta_minus_1_5() {
    let s = momentum::solve(MassFlow::Augmented, -1.5, 0.0);
    assert!((s.nu - 1.7024).abs() <= 1e-3, "nu0 = {}", s.nu);
    let p = momentum::solve(MassFlow::Plain, -1.5, 0.0);
    assert!((p.nu - 2.0).abs() <= 1e-5, "P1 helicopter branch = {}", p.nu);
}

/// Relative error of the crate's square root: 0 for libm (counted in the ulps below), 2e-6
/// with the `fast-math` feature (tests/math.rs).
const SQRT_REL: f64 = if cfg!(feature = "fast-math") { 2e-6 } else { 0.0 };

/// (P3)–(P5) against their f64 closed forms; the three roots satisfy (P2) ν²(ν+η)² = 1.
#[test]
fn closed_form_branches() {
    for i in 0..=400 {
        let eta = -10.0 + 0.03 * i as f64;
        let hel = (-eta + (eta * eta + 4.0).sqrt()) / 2.0;
        let got = momentum::helicopter_branch(eta as f32) as f64;
        // f32 evaluation: a few ulps of the magnitude.
        let r = (eta * eta + 4.0).sqrt();
        assert!((got - hel).abs() <= 4e-7 * hel.max(1.0) + SQRT_REL * r, "P3 at {eta}");
        if eta <= -2.0 {
            let d = (eta * eta - 4.0).sqrt();
            let vr = momentum::vortex_ring_branch(eta as f32).unwrap() as f64;
            let wm = momentum::windmill_branch(eta as f32).unwrap() as f64;
            // Near η = −2 the square root amplifies the f32 rounding of η: sqrt(4 ε |η|).
            let tol = 4e-7 * vr.max(1.0) + 2.0 * (f32::EPSILON as f64 * eta.abs()).sqrt() + SQRT_REL * d;
            assert!((vr - (-eta + d) / 2.0).abs() <= tol, "P4 at {eta}");
            assert!((wm - (-eta - d) / 2.0).abs() <= tol, "P5 at {eta}");
            // Vieta: the P4 and P5 roots of ν² + ην + 1 = 0 multiply to 1.
            assert!((vr * wm - 1.0).abs() <= 1e-6 * vr.max(1.0), "P4·P5 at {eta}");
        } else {
            assert!(momentum::vortex_ring_branch(eta as f32).is_none());
            assert!(momentum::windmill_branch(eta as f32).is_none());
        }
    }
}

/// f32 (P13) solver against the f64 reference root on a dense grid η ∈ [−30, 10] (the
/// accepted range; densest on [−4, 2]), μ̄ ∈ [0, 10]; the iteration bound is never reached.
/// Tolerance 2e-6 relative: the solver stops at 1e-6 relative steps, plus f32 rounding.
#[test]
fn p13_matches_reference_and_iteration_bound_holds() {
    let mut worst = (0.0_f64, 0.0, 0.0);
    let mut max_iter = 0;
    let mut etas: Vec<f64> = (0..=600).map(|i| -4.0 + 0.01 * i as f64).collect();
    etas.extend((0..=52).map(|i| -30.0 + 0.5 * i as f64));
    etas.extend((0..=16).map(|i| 2.0 + 0.5 * i as f64));
    let mus: Vec<f64> = (0..=60).map(|i| 0.05 * i as f64).chain((1..=14).map(|i| 3.0 + 0.5 * i as f64)).collect();
    for &eta in &etas {
        for &mu in &mus {
            let (e32, m32) = (eta as f32, mu as f32);
            let s = momentum::solve(MassFlow::Augmented, e32, m32);
            let roots = reference::momentum_roots(e32 as f64, m32 as f64, true);
            assert_eq!(roots.len(), 1, "(P13) must have one root at η = {eta}, μ̄ = {mu}: {roots:?}");
            let rel = (s.nu as f64 - roots[0]).abs() / roots[0];
            if rel > worst.0 {
                worst = (rel, eta, mu);
            }
            max_iter = max_iter.max(s.iterations);
            assert!(!s.status.contains(Status::NOT_CONVERGED), "no convergence at η = {eta}, μ̄ = {mu}");
        }
    }
    report::report(
        "momentum",
        &format!(
        "P13 f32 vs f64 over {} points: worst relative error {:.2e} at η = {}, μ̄ = {}; most iterations {max_iter} (bound {MAX_ITERATIONS})",
        etas.len() * mus.len(),
        worst.0,
        worst.1,
        worst.2
    ));
    assert!(worst.0 <= 2e-6);
    assert!(max_iter < MAX_ITERATIONS);
}

/// ν_η and ν_μ of (P13) against f64 central differences of the reference root.
/// Tolerance 1e-4 absolute: f32 evaluation of the implicit-derivative formula (≈ 1e-6
/// relative) and the O(h²) error of the difference with h = 1e-5.
#[test]
fn p13_derivatives_match_finite_differences() {
    let h = 1e-5;
    for i in 0..=60 {
        for j in 0..=12 {
            let (eta, mu) = (-4.0 + 0.1 * i as f64, 0.25 * j as f64);
            let s = momentum::solve(MassFlow::Augmented, eta as f32, mu as f32);
            let de = (reference::p13(eta + h, mu) - reference::p13(eta - h, mu)) / (2.0 * h);
            let dm = (reference::p13(eta, mu + h) - reference::p13(eta, (mu - h).abs())) / (2.0 * h);
            assert!((s.nu_eta as f64 - de).abs() < 1e-4, "ν_η at ({eta}, {mu}): {} vs {de}", s.nu_eta);
            if mu > 0.0 {
                assert!((s.nu_mu as f64 - dm).abs() < 1e-4, "ν_μ at ({eta}, {mu}): {} vs {dm}", s.nu_mu);
            } else {
                assert!(s.nu_mu.abs() < 1e-6);
            }
        }
    }
}

/// MODEL.md §2/§4: (P13) alone has d(η+ν)/dη ≥ 0.44 (heave-stable everywhere); momentum
/// theory's helicopter branch likewise has 1 + ν_η > 0 — computed here from the f32 solver.
#[test]
fn p13_is_monotonic() {
    let mut min_slope = f32::INFINITY;
    for i in 0..=600 {
        for j in 0..=30 {
            let s = momentum::solve(MassFlow::Augmented, -4.0 + 0.01 * i as f32, 0.1 * j as f32);
            min_slope = min_slope.min(1.0 + s.nu_eta);
        }
    }
    report::report("momentum", &format!("min d(η+ν)/dη of (P13) on η ∈ [−4, 2], μ̄ ∈ [0, 3]: {min_slope}"));
    // MODEL.md reports 0.44 to two digits.
    assert!((min_slope - 0.44).abs() < 0.01, "{min_slope}");
}
