//! Disk mean of a ring's normal velocity (f64): k_ring of MODEL.md §3 (M2), with the core
//! (M5) applied as an effective axial offset ζ = sqrt(z² + δ²).
//!
//! Because the axial offset z is the same for every point of the disk, the core of (M5)
//! enters only through ζ, and k_δ(x, z) = k_bare(x, sqrt(z² + δ²)), where k_bare is the mean
//! for the core-less line vortex. The tables therefore store k_bare over ζ ≥ ζ_min and the
//! core radius stays a run-time parameter.
//!
//! Quadrature: in polar coordinates (ρ, φ) about the ring axis the integrand depends on ρ
//! only, so the area mean is the 1-D integral
//!   k = (1/π) ∫ w(ρ, ζ) ρ Θ(ρ; x) dρ,
//! Θ the angle of the circle of radius ρ (centre offset x) inside the unit disk. The range is
//! split where Θ has its square-root kinks (ρ = |1 − x|, 1 + x) and around the peak of w at
//! ρ = 1, and each piece is integrated by the double-exponential (tanh-sinh) rule.

use crate::ring_field::ring_axial_velocity;
use core::f64::consts::PI;

/// Core radius δ/R that gives k_ring(0, 0) = 0.75, the paper's in-plane value (MODEL.md (M5)).
pub const PAPER_CORE_RADIUS: f64 = 0.1034;

/// MODEL.md §3.1 reference values of k_ring with the paper's core: (x, |z|, k_ring), three
/// decimals (the first is the calibration point of the core).
pub const MODEL_MD_K_RING_VALUES: [(f64, f64, f64); 10] = [
    (0.0, 0.0, 0.750),
    (0.0, 0.1, 0.647),
    (0.0, 0.2, 0.510),
    (0.0, 0.5, 0.276),
    (0.25, 0.0, 0.557),
    (0.5, 0.0, 0.389),
    (1.0, 0.0, 0.168),
    (0.5, 0.2, 0.326),
    (1.0, 0.5, 0.110),
    (1.75, 0.0, -0.052),
];

/// Absolute error target of each quadrature piece.
pub const PIECE_TARGET_ERROR: f64 = 1e-13;

/// A disk-mean value with the quadrature's own error estimate (sum over the pieces).
#[derive(Clone, Copy, Debug)]
pub struct DiskMean {
    pub value: f64,
    pub error_estimate: f64,
}

/// Angle (rad) of the circle of radius `rho` centred at in-plane offset `x` ≥ 0 that lies
/// inside the unit disk.
fn angle_inside(rho: f64, x: f64) -> f64 {
    if rho <= 0.0 {
        return if x < 1.0 { 2.0 * PI } else { 0.0 };
    }
    if x == 0.0 {
        return if rho < 1.0 { 2.0 * PI } else { 0.0 };
    }
    let c = (1.0 - x * x - rho * rho) / (2.0 * x * rho);
    if c >= 1.0 {
        2.0 * PI
    } else if c <= -1.0 {
        0.0
    } else {
        2.0 * (PI - c.acos())
    }
}

/// (M2) for the core-less ring: mean over the unit disk of the normal velocity · R/Γ induced
/// by a unit ring with centre offset `x` in-plane and `zeta` > 0 axially.
pub fn k_ring_bare(x: f64, zeta: f64) -> DiskMean {
    k_ring_bare_tol(x, zeta, PIECE_TARGET_ERROR)
}

/// [`k_ring_bare`] with the absolute error target `tol` for each quadrature piece.
pub fn k_ring_bare_tol(x: f64, zeta: f64, tol: f64) -> DiskMean {
    let x = x.abs();
    let zeta = zeta.abs();
    let lo = if x > 1.0 { x - 1.0 } else { 0.0 };
    let hi = x + 1.0;
    // Breakpoints: kinks of Θ and the neighbourhood of the ring line (ρ = 1).
    let mut breaks: [f64; 10] =
        [lo, (1.0 - x).abs(), 1.0 - 3.0 * zeta, 1.0 - zeta, 1.0, 1.0 + zeta, 1.0 + 3.0 * zeta, hi, hi, hi];
    breaks.sort_by(|a, b| a.total_cmp(b));
    let integrand = |rho: f64| ring_axial_velocity(rho, zeta) * rho * angle_inside(rho, x);
    let mut value = 0.0;
    let mut error_estimate = 0.0;
    let mut prev = lo;
    for &b in breaks.iter() {
        let b = b.clamp(lo, hi);
        if b > prev + 1e-15 {
            let out = quadrature::double_exponential::integrate(integrand, prev, b, tol);
            value += out.integral;
            error_estimate += out.error_estimate;
            prev = b;
        }
    }
    DiskMean { value: value / PI, error_estimate: error_estimate / PI }
}

/// (M2) with the core (M5): k_ring(x, z) for core radius δ/R = `core`.
pub fn k_ring(x: f64, z: f64, core: f64) -> f64 {
    k_ring_bare(x, (z * z + core * core).sqrt()).value
}

/// Brute-force area mean on a polar grid about the disk centre (composite midpoint rule in r
/// and ψ): slow, independent of the 1-D reduction, used only to check it.
pub fn k_ring_bare_area_sum(x: f64, zeta: f64, nr: usize, npsi: usize) -> f64 {
    let mut sum = 0.0;
    let dr = 1.0 / nr as f64;
    let dpsi = 2.0 * PI / npsi as f64;
    for i in 0..nr {
        let r = (i as f64 + 0.5) * dr;
        for j in 0..npsi {
            let psi = (j as f64 + 0.5) * dpsi;
            let (s, c) = psi.sin_cos();
            let rho = ((r * c - x).powi(2) + (r * s).powi(2)).sqrt();
            sum += ring_axial_velocity(rho, zeta) * r * dr * dpsi;
        }
    }
    sum / PI
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 1-D reduction against an independent brute-force area sum over the disk.
    #[test]
    fn one_dimensional_reduction_matches_area_sum() {
        for &(x, zeta) in &[(0.0, 0.3), (0.5, 0.2), (1.0, 0.5), (1.75, 0.15), (0.3, 1.0)] {
            let k = k_ring_bare(x, zeta).value;
            let b = k_ring_bare_area_sum(x, zeta, 800, 1600);
            // Midpoint rule error ~ (Δ/ζ)² · |k|: 1/800 step, ζ ≥ 0.15 → ≲ 1e-4 relative.
            assert!((k - b).abs() < 2e-4 * k.abs().max(0.01), "({x}, {zeta}): {k} vs {b}");
        }
    }

    /// MODEL.md (M5): δ = 0.1034 gives k_ring(0, 0) = 0.75, and its table of reference values.
    #[test]
    fn model_md_reference_values() {
        for (x, z, want) in MODEL_MD_K_RING_VALUES {
            let k = k_ring(x, z, PAPER_CORE_RADIUS);
            // MODEL.md gives three decimals: ±5e-4 rounding plus 5e-4 for the core radius
            // being given to four digits.
            assert!((k - want).abs() < 1e-3, "k_ring({x}, {z}) = {k:.5}, MODEL.md {want}");
        }
    }
}
