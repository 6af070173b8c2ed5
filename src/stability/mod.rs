//! # Stability: from the inflow to the VRS boundary (MODEL.md §4)
//!
//! The heave derivative at fixed collective (M7) and its eigenvalue Z_w for any inflow model's
//! solution, and ([`boundary`]) the VRS region of a ring count: where Z_w > 0 in the (μ̄, η)
//! plane, found by a bounded search and stored as a fixed-size table the monitor looks up.
//! Contract: D of (M7) is positive wherever the models are defined, so the sign of
//! 1 + ν_η = d(η + ν)/dη is the verdict; the coupled heave–inflow eigenvalue crosses at the same
//! place (`tests/stability.rs`).

pub mod boundary;

use crate::inflow::{InflowSolution, InflowState};

/// The heave derivative and its factors at one flight condition.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct HeaveStability {
    /// 1 + ν_η = d(η + ν)/dη: negative means the flow through the disk grows as the descent
    /// gets faster — the source of the instability.
    pub one_plus_nu_eta: f32,
    /// D = 1 + σ a (ν − η ν_η − μ̄ ν_μ) / (8 sqrt(2 C_T)) of (M7) (the V_h feedback).
    pub d: f32,
    /// ∂T/∂V_z of (M7), N per (m/s), V_z positive up.
    pub dthrust_dvz_n_per_m_s: f32,
    /// Z_w = (∂T/∂V_z) / m, 1/s. Stable when negative.
    pub z_w_per_s: f32,
}

/// The non-dimensional factors of (M7): (1 + ν_η, D), with σa = solidity × lift slope.
pub fn heave_factors(sigma_a: f32, ct: f32, s: &InflowSolution) -> (f32, f32) {
    heave_factors_with(sigma_a, crate::support::math::sqrt(2.0 * ct), &s.state())
}

/// [`heave_factors`] with sqrt(2 C_T) given (`root_2ct`: computed once for several criteria).
pub fn heave_factors_with(sigma_a: f32, root_2ct: f32, s: &InflowState) -> (f32, f32) {
    let e = s.nu - s.eta * s.nu_eta - s.mu_bar * s.nu_mu;
    (1.0 + s.nu_eta, 1.0 + sigma_a * e / (8.0 * root_2ct))
}

/// (M7): ∂T/∂V_z = −ρ A Ω R (σ a / 4) (1 + ν_η) / D and Z_w = (∂T/∂V_z) / m, for density ρ
/// (kg/m³), disk area A (m²), tip speed Ω R (m/s), σa, C_T, and mass m (kg).
#[allow(clippy::too_many_arguments)]
pub fn heave_stability(
    density_kg_m3: f32,
    disk_area_m2: f32,
    tip_speed_m_s: f32,
    sigma_a: f32,
    ct: f32,
    mass_kg: f32,
    s: &InflowSolution,
) -> HeaveStability {
    let root_2ct = crate::support::math::sqrt(2.0 * ct);
    heave_stability_with(density_kg_m3, disk_area_m2, tip_speed_m_s, sigma_a, root_2ct, mass_kg, &s.state())
}

/// [`heave_stability`] with sqrt(2 C_T) given.
#[allow(clippy::too_many_arguments)]
pub fn heave_stability_with(
    density_kg_m3: f32,
    disk_area_m2: f32,
    tip_speed_m_s: f32,
    sigma_a: f32,
    root_2ct: f32,
    mass_kg: f32,
    s: &InflowState,
) -> HeaveStability {
    let (one_plus_nu_eta, d) = heave_factors_with(sigma_a, root_2ct, s);
    let dthrust = -density_kg_m3 * disk_area_m2 * tip_speed_m_s * 0.25 * sigma_a * one_plus_nu_eta / d;
    HeaveStability { one_plus_nu_eta, d, dthrust_dvz_n_per_m_s: dthrust, z_w_per_s: dthrust / mass_kg }
}
