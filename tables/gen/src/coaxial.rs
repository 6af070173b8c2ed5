//! The disk mean of a ring's normal velocity on the ring's own axis, in closed form: an
//! independent check of the quadrature of [`crate::disk_mean`] and the f64 reference's value
//! for axial flight (every ring coaxial with the disk, x = 0).
//!
//! The flux of a unit ring's velocity field (radius a = 1, circulation Γ = 1) through a coaxial
//! disk of radius b = 1 at axial distance ζ is Maxwell's mutual inductance of two coaxial
//! circles, with Γ for μ₀ I (the ring's velocity is the Biot–Savart field of a current loop,
//! Γ / (4π) for μ₀ I / (4π)):
//!   Φ = √(a b) [(2/k − k) K(k) − (2/k) E(k)],   k² = 4 a b / ((a + b)² + ζ²),
//! K and E the complete elliptic integrals of modulus k. The disk mean is Φ / (π b²), so
//!   k_bare(0, ζ) = [(2/k − k) K(k) − (2/k) E(k)] / π,   k² = 4 / (4 + ζ²).
//! K and E here come from the arithmetic–geometric mean (not [`crate::elliptic`], the
//! quadrature's own): K = π / (2 AGM(1, k')), E = K (1 − Σ 2^(n−1) c_n²), k' = √(1 − k²).
//! Far away it tends to the dipole's 1 / (2 ζ³), on the axis's closed form's decay.

use core::f64::consts::PI;

/// K(k) and E(k) by the arithmetic–geometric mean, to the last bits of f64 (the iteration
/// converges quadratically: six or seven steps).
pub fn elliptic_agm(k: f64) -> (f64, f64) {
    let (mut a, mut b) = (1.0, (1.0 - k * k).sqrt());
    let mut c = k;
    let mut sum = 0.5 * c * c; // 2^(0−1) c_0²
    let mut pow = 0.5;
    for _ in 0..40 {
        if c.abs() < 1e-17 {
            break;
        }
        let (a1, b1) = (0.5 * (a + b), (a * b).sqrt());
        c = 0.5 * (a - b);
        pow *= 2.0;
        sum += pow * c * c;
        (a, b) = (a1, b1);
    }
    let kk = PI / (2.0 * a);
    (kk, kk * (1.0 - sum))
}

/// k_bare(0, ζ): the disk mean of a unit ring's normal velocity over the coaxial unit disk at
/// axial distance ζ > 0 (the module docs' closed form).
pub fn k_ring_coaxial(zeta: f64) -> f64 {
    let k = (4.0 / (4.0 + zeta * zeta)).sqrt();
    let (kk, e) = elliptic_agm(k);
    ((2.0 / k - k) * kk - (2.0 / k) * e) / PI
}
