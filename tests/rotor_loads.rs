//! The crate's f32 blade-element closed forms, (M6) thrust at a collective and (M8) torque,
//! against the f64 reference and the closed form.

use vrs_monitor::rotor::Rotor;
use vrs_tables_gen::reference;

/// (M6) on a grid of collectives, advance and inflow ratios, both MODEL.md §8 rotors: within
/// 1e-6 of C_T (f32 rounding of a sum of five terms of size up to σa θ0 / 6 ≈ 0.02, a few
/// ulps of 2e-9 each, and of the f32 inputs; 1e-6 is 1.5e-4 of the Dauphin's C_T 0.0068,
/// far below anything a study reads).
#[test]
fn thrust_at_collective_matches_the_f64_reference() {
    let mut worst = 0.0f64;
    for r in [Rotor::DAUPHIN, Rotor::CASTLES_GRAY] {
        let sigma_a = f64::from(r.solidity * r.lift_slope_per_rad);
        for i in 0..=20 {
            for j in 0..=10 {
                for k in 0..=20 {
                    let theta0 = (-5.0 + 1.0 * f64::from(i)).to_radians();
                    let mu = 0.04 * f64::from(j);
                    let lambda = -0.2 + 0.02 * f64::from(k);
                    let (t, m, l) = (theta0 as f32, mu as f32, lambda as f32);
                    let want = reference::thrust_coefficient_at_collective(
                        sigma_a,
                        f64::from(r.twist_rad),
                        f64::from(t),
                        f64::from(m),
                        f64::from(l),
                    );
                    let got = f64::from(r.thrust_coefficient_at_collective(t, m, l));
                    worst = worst.max((got - want).abs());
                }
            }
        }
    }
    assert!(worst < 1e-6, "worst |ΔC_T| {worst:e}");
}

/// (M8) against its closed form evaluated in f64: relative 1e-6 (f32 rounding of two products
/// and a square root, a few ulps).
#[test]
fn torque_matches_its_closed_form() {
    let r = Rotor::CASTLES_GRAY;
    let (kappa, cd0) = (1.15f32, 0.01f32);
    for ct in [0.002f32, 0.004, 0.008] {
        for k in 0..=30 {
            let flow = -1.0 + 0.1 * k as f32;
            let mu = 0.01 * k as f32;
            let (c, f, m) = (f64::from(ct), f64::from(flow), f64::from(mu));
            let want = f64::from(kappa) * c * f * (c / 2.0).sqrt()
                + f64::from(r.solidity) * f64::from(cd0) * (1.0 + 4.65 * m * m) / 8.0;
            let got = f64::from(r.torque_coefficient(ct, flow, mu, kappa, cd0));
            assert!((got - want).abs() <= 1e-6 * want.abs().max(1e-4), "C_T {ct}, η + ν {flow}: {got} vs {want}");
        }
    }
}
