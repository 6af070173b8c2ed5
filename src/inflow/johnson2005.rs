//! Johnson's 2005 VRS model (NASA TP-2005-213477, MODEL.md §7): its zero-damping points, the
//! published stand-in for the flight-test VRS boundary (the calibration's target) and the
//! monitor's second criterion (the region in the boundary tables,
//! [`crate::monitor::boundaries::johnson_2005_region`]). The model's inflow is
//! `inflow::models::Johnson2005` (feature `comparison-models`).

/// V_zN / V_h: upper zero-damping point in axial flight (Table 4).
pub const V_ZN: f32 = -0.45;
/// V_zX / V_h: lower zero-damping point in axial flight.
pub const V_ZX: f32 = -1.5;
/// V_xM / V_h: edgewise speed where the zero-damping region closes.
pub const V_XM: f32 = 0.95;

/// Zero-damping points (N', X') in η = V_z / V_h at μ̄ = V_x / V_h (MODEL.md §7):
/// N' = ½(V_zN + V_zX) + ½(V_zN − V_zX)(1 − (μ̄/V_xM)²)^0.2,
/// X' = ½(V_zN + V_zX) − ½(V_zN − V_zX)(1 − (μ̄/V_xM)²)^1.5;
/// None for μ̄ ≥ V_xM (no region) or non-finite μ̄.
pub fn zero_damping_points(mu_bar: f32) -> Option<(f32, f32)> {
    let q = mu_bar / V_XM;
    let w = 1.0 - q * q;
    if w.is_nan() || w <= 0.0 {
        return None;
    }
    let (mid, half) = (0.5 * (V_ZN + V_ZX), 0.5 * (V_ZN - V_ZX));
    Some((mid + half * fifth_root(w), mid - half * w * crate::support::math::sqrt(w)))
}

/// w^(1/5) for w ∈ (0, 1] by Newton's method from w^(1/4) (f32 only: `libm::powf` computes in
/// double precision internally). 8 steps reach f32 precision for w ≥ 1e-12.
fn fifth_root(w: f32) -> f32 {
    let mut y = crate::support::math::sqrt(crate::support::math::sqrt(w));
    for _ in 0..8 {
        let y2 = y * y;
        let y4 = y2 * y2;
        y -= (y4 * y - w) / (5.0 * y4);
    }
    y
}
