//! The comparison models (MODEL.md §7) against their own defining conditions and closed forms.

use vrs_monitor::inflow::johnson2005::zero_damping_points;
use vrs_monitor::inflow::models::{Johnson1980, Johnson2005, Leishman, Young, J05_V_ZD, J05_V_ZE};
use vrs_monitor::inflow::momentum;
use vrs_monitor::inflow::InflowModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_monitor::stability::boundary::crossing;

fn nu(m: &impl InflowModel, eta: f32, mu: f32) -> (f32, f32) {
    let s = m.solve(FlightPoint { eta, mu_bar: mu, ct: 0.006 }, RootChoice::HoverSide);
    (s.nu, s.nu_eta)
}

/// Johnson 2005: d(V_z + v)/dV_z = 0 at N' and X' for V_x/V_h ∈ {0, 0.3, 0.6, 0.9}, both from
/// the model's slope and from differences of its values on each side of the point (the
/// joins are C¹ only, so each side separately: one-sided differences with h = 2e-3 and 4e-3,
/// Richardson-extrapolated, error O(h²·v''') ≲ 1e-3 plus f32 rounding 1e-7/h ≈ 1e-4).
#[test]
fn johnson2005_zero_damping_at_n_and_x() {
    let m = Johnson2005::DEFAULT;
    for mu in [0.0f32, 0.3, 0.6, 0.9] {
        let (n, x) = zero_damping_points(mu).unwrap();
        for (name, p) in [("N'", n), ("X'", x)] {
            let (_, slope) = nu(&m, p, mu);
            assert!((1.0 + slope).abs() < 1e-4, "{name} at mu_bar {mu}: 1 + dv/dVz = {}", 1.0 + slope);
            let flow = |v: f32| v + nu(&m, v, mu).0;
            for side in [1.0f32, -1.0] {
                let h = 2e-3 * side;
                let d1 = (flow(p + h) - flow(p)) / h;
                let d2 = (flow(p + 2.0 * h) - flow(p)) / (2.0 * h);
                let fd = 2.0 * d1 - d2;
                assert!(fd.abs() < 2e-3, "{name} at mu_bar {mu}, side {side}: difference {fd}");
            }
        }
    }
}

/// Johnson 2005: value and slope continuous at every join (A', B' of the baseline; D', N',
/// X', E' of the increment) for V_x/V_h ∈ {0, 0.3, 0.6, 0.9}. Tolerances: the change over
/// ±1e-4 is slope · 2e-4 plus f32 rounding (value 1e-5); slope jump < 2e-2 (C¹ by
/// construction; the finite step sees the curvature, |v''| · 2e-4 ≲ 1e-2).
#[test]
fn johnson2005_continuous_at_every_join() {
    let m = Johnson2005::DEFAULT;
    for mu in [0.0f32, 0.3, 0.6, 0.9] {
        let (a, b) = Johnson2005::baseline_joins(mu);
        let (n, x) = zero_damping_points(mu).unwrap();
        let e = J05_V_ZE + (x - (-1.5));
        for (name, j) in [("A'", a), ("B'", b), ("D'", J05_V_ZD), ("N'", n), ("X'", x), ("E'", e)] {
            let h = 1e-4;
            let (lo, slo) = nu(&m, j - h, mu);
            let (hi, shi) = nu(&m, j + h, mu);
            let expected = 0.5 * (slo + shi) * 2.0 * h;
            assert!((hi - lo - expected).abs() < 1e-4, "{name} = {j} at mu_bar {mu}: jump {}", hi - lo);
            assert!((shi - slo).abs() < 2e-2, "{name} = {j} at mu_bar {mu}: slope jump {} -> {}", slo, shi);
        }
    }
}

/// The boundary search finds Johnson's zero-damping points as this model's VRS boundary
/// (an independent check of the search: (1 + ν_η) vanishes exactly at N' and X'). Tolerance
/// 2e-3 in η: the search's 1.2e-5 plus the indicator's D factor, which does not move a zero.
#[test]
fn boundary_search_recovers_johnson_zero_damping_points() {
    let m = Johnson2005::DEFAULT;
    for mu in [0.0f32, 0.3, 0.6] {
        let c = crossing(&m, 0.083 * 5.73, 0.0068, mu);
        let (n, x) = zero_damping_points(mu).unwrap();
        assert!((c.eta_entry - n).abs() < 2e-3, "mu_bar {mu}: entry {} vs N' {n}", c.eta_entry);
        assert!((c.eta_exit - x).abs() < 2e-3, "mu_bar {mu}: exit {} vs X' {x}", c.eta_exit);
    }
}

/// Leishman: ν(0) = κ, ν(−1) = κ + 0.816, ν(−2) = κ + 0.026 (the polynomial's defining
/// coefficients summed), slope k1 = −1.125 at η = 0; momentum theory outside [−2, 0].
#[test]
fn leishman_defining_values() {
    for kappa in [1.0f32, 1.15] {
        let m = Leishman { kappa };
        for (eta, want) in [
            (0.0f32, kappa),
            (-1.0, kappa + 1.125 - 1.372 + 1.718 - 0.655),
            (-2.0, kappa + 2.25 - 5.488 + 13.744 - 10.48),
        ] {
            assert!((nu(&m, eta, 0.0).0 - want).abs() < 1e-5, "eta {eta}");
        }
        assert!((nu(&m, 0.0, 0.0).1 + 1.125).abs() < 1e-6);
        assert!((nu(&m, 0.5, 0.0).0 - momentum::helicopter_branch(0.5)).abs() < 1e-5);
        assert!((nu(&m, -3.0, 0.0).0 - momentum::windmill_branch(-3.0).unwrap()).abs() < 1e-5);
    }
}

/// Young: ν = 1 − η on [−1.5, 0], 7 + 3η on [−2, −1.5): ν(0) = 1, ν(−1.5) = 2.5, ν(−2) = 1,
/// continuous with momentum theory at both ends.
#[test]
fn young_defining_values() {
    for (eta, want) in [(0.0f32, 1.0f32), (-0.7, 1.7), (-1.5, 2.5), (-1.75, 1.75), (-2.0, 1.0)] {
        assert!((nu(&Young, eta, 0.0).0 - want).abs() < 1e-6, "eta {eta}");
    }
    assert!((nu(&Young, 1e-4, 0.0).0 - 1.0).abs() < 1e-3);
    assert!((nu(&Young, -2.0001, 0.0).0 - 1.0).abs() < 2e-2, "windmill branch meets at its fold");
}

/// Johnson 1980: ν = η(0.373η² + 0.598μ̄² − 1.991) on (−2, −1); joins momentum theory at
/// η = −1 (golden ratio 1.618) and nearly at η = −2 (0.998 against 1).
#[test]
fn johnson1980_defining_values() {
    let f = |eta: f32, mu: f32| eta * (0.373 * eta * eta + 0.598 * mu * mu - 1.991);
    for mu in [0.0f32, 0.5] {
        for eta in [-1.9f32, -1.5, -1.1] {
            assert!((nu(&Johnson1980, eta, mu).0 - f(eta, mu)).abs() < 1e-6);
        }
    }
    assert!((nu(&Johnson1980, -1.0001, 0.0).0 - 1.618).abs() < 1e-3);
    assert!((nu(&Johnson1980, -0.9999, 0.0).0 - 1.618).abs() < 1e-3);
    assert!((nu(&Johnson1980, -1.9999, 0.0).0 - 0.998).abs() < 1e-3);
}

/// The windmill branch of (P1) at μ̄ = 0 is (P5); with one root it is the helicopter root.
#[test]
fn windmill_branch_is_p5() {
    for i in 0..=80 {
        let eta = -2.0 - 0.1 * i as f32;
        let w = momentum::solve_windmill(eta, 0.0).nu;
        assert!(
            (w - momentum::windmill_branch(eta).unwrap()).abs()
                < 2e-4 * w.max(1.0) + 1e-3 * (eta + 2.0 == 0.0) as i32 as f32,
            "eta {eta}: {w}"
        );
    }
    let h = momentum::solve_windmill(-1.0, 0.0).nu;
    assert!((h - momentum::helicopter_branch(-1.0)).abs() < 1e-5);
}
