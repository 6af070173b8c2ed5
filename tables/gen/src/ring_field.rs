//! Velocity field of a circular vortex ring (f64), MODEL.md §3.1 (M4).
//!
//! Unit ring: radius a = 1 (one rotor radius), circulation Γ = 1. The returned velocity is
//! w · R / Γ, the normal (axial) component, positive in the sense the ring induces inside
//! itself (downwash through the rotor disk for the rings of the model).

use crate::elliptic::complete_elliptic;

/// (M4): axial velocity · R/Γ of the unit ring at distance `rho` from its axis and axial
/// offset `z` (both in ring radii). Singular on the ring itself (rho = 1, z = 0).
pub fn ring_axial_velocity(rho: f64, z: f64) -> f64 {
    let rho = rho.abs();
    let d2 = (1.0 + rho) * (1.0 + rho) + z * z;
    let d = d2.sqrt();
    let m = 4.0 * rho / d2;
    let (k, e) = complete_elliptic(m);
    let q2 = (1.0 - rho) * (1.0 - rho) + z * z;
    (k + (1.0 - rho * rho - z * z) / q2 * e) / (2.0 * core::f64::consts::PI * d)
}

/// Closed form on the axis: w · R/Γ = (1/2) (1 + z²)^(−3/2).
pub fn on_axis_velocity(z: f64) -> f64 {
    0.5 * (1.0 + z * z).powf(-1.5)
}

/// Direct Biot–Savart sum over `segments` straight pieces of the unit ring (midpoint rule,
/// spectrally accurate for a smooth periodic integrand away from the ring): an independent
/// check of (M4).
pub fn biot_savart_axial_velocity(rho: f64, z: f64, segments: usize) -> f64 {
    // Ring in the plane z = 0 around the z axis, circulation +1 counter-clockwise seen
    // from +z, so that it induces +z velocity inside; the field point is (rho, 0, z).
    let n = segments as f64;
    let dphi = 2.0 * core::f64::consts::PI / n;
    let mut w = 0.0;
    for i in 0..segments {
        let phi = (i as f64 + 0.5) * dphi;
        let (s, c) = phi.sin_cos();
        // dl = (−sin φ, cos φ, 0) dφ; r = p − ring point.
        let rx = rho - c;
        let ry = -s;
        let rz = z;
        let r3 = (rx * rx + ry * ry + rz * rz).powf(1.5);
        // z component of dl × r = dl_x r_y − dl_y r_x.
        let cross_z = (-s) * ry - c * rx;
        w += cross_z / r3 * dphi;
    }
    w / (4.0 * core::f64::consts::PI)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// MODEL.md §3.1 acceptance: the on-axis closed form and the Biot–Savart sum agree with
    /// (M4) to 1e-9. 4096 segments make the midpoint rule exact to ~1e-15 at these points
    /// (all at least 0.2 ring radii from the ring line).
    #[test]
    fn m4_matches_on_axis_closed_form_and_biot_savart() {
        for &z in &[0.0, 0.1, 0.5, 1.0, 3.0, -2.0] {
            let w = ring_axial_velocity(0.0, z);
            assert!((w - on_axis_velocity(z)).abs() < 1e-9, "axis z = {z}");
        }
        for &(rho, z) in &[(0.0, 0.3), (0.5, 0.0), (0.8, 0.2), (1.0, 0.3), (1.5, 0.0), (2.5, 1.0), (0.3, -0.7)] {
            let w = ring_axial_velocity(rho, z);
            let b = biot_savart_axial_velocity(rho, z, 4096);
            assert!((w - b).abs() < 1e-9, "(rho, z) = ({rho}, {z}): M4 {w}, Biot–Savart {b}");
        }
    }

    /// Far field: a ring is a dipole of moment πa²Γ; on the disk plane w → −1/(4ρ³).
    #[test]
    fn far_field_is_dipole() {
        let rho = 200.0;
        let w = ring_axial_velocity(rho, 0.0);
        let dipole = -1.0 / (4.0 * rho * rho * rho);
        assert!(((w - dipole) / dipole).abs() < 1e-3, "{w} vs {dipole}");
    }
}
