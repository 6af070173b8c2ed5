//! The blade-element rotor against (M6), momentum theory and closed
//! forms.

use vrs_monitor::bemt::{Airfoil, Blade, Inflow, INFLOW_ITERATIONS, STATIONS};
use vrs_monitor::inflow::params::RvmConfig;
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::rotor::Rotor;

mod report;

fn simple_blade() -> Blade {
    let mut rotor = Rotor::CASTLES_GRAY;
    rotor.twist_rad = 0.0;
    Blade {
        rotor,
        taper_ratio: 1.0,
        root_cutout: 0.0,
        tip_loss: 1.0,
        airfoil: Airfoil::linear(5.73, 0.01),
        inflow: Inflow::Uniform,
    }
}

/// Zero rings, zero twist, constant chord, linear airfoil, no tip loss, uniform inflow: the
/// trimmed hover collective is (M6)'s θ0 = 3 (2 C_T/(σa) + λ/2), λ = sqrt(C_T/2) (momentum theory),
/// to 1e-3 relative (the 20-station midpoint rule misses ∫r²dr by 1/(12·20²) relative to 1/3,
/// which moves the λ term by 6e-4 of itself), and ν = 1.
#[test]
fn hover_reproduces_m6_and_momentum_theory() {
    let b = simple_blade();
    for ct in [0.004f32, 0.006, 0.008] {
        let s = b.trim(None, ct, 0.0);
        let sa = b.rotor.solidity * 5.73;
        let lambda = (ct / 2.0).sqrt();
        let theta_m6 = 3.0 * (2.0 * ct / sa + 0.5 * lambda);
        assert!((s.ct - ct).abs() < 1e-6 * ct.max(1e-3) * 10.0, "trim: {} vs {ct}", s.ct);
        assert!(((s.theta_0 - theta_m6) / theta_m6).abs() < 1e-3, "C_T {ct}: θ0 {} vs (M6) {theta_m6}", s.theta_0);
        assert!((s.nu - 1.0).abs() < 1e-5 && s.nu_radial.iter().all(|v| (v - 1.0).abs() < 1e-5));
        // Hover torque: C_Q = C_T λ + σ c_d0 / 8 (uniform inflow, constant c_d), same quadrature
        // budget (1e-3 relative).
        let cq = s.ct * lambda + b.rotor.solidity * 0.01 / 8.0;
        assert!(((s.cq - cq) / cq).abs() < 1e-3, "C_Q {} vs {cq}", s.cq);
    }
}

/// With rings the station inflow averages (area-weighted) to the uniform model's ν: the disk
/// mean of T2 is k_ring (MODEL.md §3.1). Tolerance 5e-3: 20 midpoint stations against the ring
/// field's peak near r = 1 (width ≈ the core), plus both tables' interpolation errors
/// (measured: 8.6e-4).
#[test]
fn ring_inflow_averages_to_the_uniform_model() {
    let b = simple_blade();
    let m = RingVortexModel::new(RvmConfig::paper(2, 3)).unwrap();
    let mut worst = 0.0f32;
    for mu_z in [0.0f32, -0.02, -0.04, -0.06] {
        let s = b.trim(Some(&m), 0.004, mu_z);
        let dr = 1.0 / STATIONS as f32;
        let mean: f32 = s.r.iter().zip(&s.nu_radial).map(|(r, v)| 2.0 * r * v * dr).sum();
        worst = worst.max((mean - s.nu).abs() / s.nu);
    }
    report::report(
        "bemt",
        &format!("area mean of the station inflow vs the uniform model's ν: worst relative difference {worst:.2e}"),
    );
    assert!(worst < 5e-3, "{worst}");
}

/// Trim converges within its bounds on a grid of C_T and η (paper constants, 2 rings, Castles &
/// Gray blade with NACA 0015, tip loss 0.97): the trimmed C_T is within 1e-5 relative of the
/// target, except where C_T(θ0) jumps across it (two inflow branches near the turbulent-wake
/// transition), which the trim must flag — those points are counted and reported.
#[test]
fn trim_converges_on_a_grid() {
    let mut b = simple_blade();
    b.airfoil = Airfoil::NACA0015;
    b.tip_loss = 0.97;
    b.root_cutout = 0.15;
    let m = RingVortexModel::new(RvmConfig::paper(2, 3)).unwrap();
    let (mut most, mut jumps) = (0, Vec::new());
    for ct in [0.002f32, 0.004, 0.005] {
        for eta in [0.5f32, 0.0, -0.5, -1.0, -1.5, -2.0] {
            let mu_z = eta * (ct / 2.0).sqrt();
            let s = b.trim(Some(&m), ct, mu_z);
            most = most.max(s.iterations);
            assert!(!s.status.contains(vrs_monitor::Status::NOT_CONVERGED), "C_T {ct}, η {eta}");
            if s.status.contains(vrs_monitor::Status::ROOT_NOT_UNIQUE) {
                jumps.push((ct, eta, s.ct));
            } else {
                assert!(((s.ct - ct) / ct).abs() < 1e-5, "C_T {ct}, η {eta}: trimmed to {} unflagged", s.ct);
            }
        }
    }
    report::report(
        "bemt",
        &format!("trim grid (18 points): most bisection steps on C_T {most} (bound {INFLOW_ITERATIONS}); C_T(θ0) jumps across the target at {jumps:?}"),
    );
    assert!(jumps.is_empty(), "C_T(θ0) jumps across the target: {jumps:?}");
}
