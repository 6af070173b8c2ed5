//! Accepted ranges of the run-time inputs. Outside them an input is clamped and
//! [`Status::INPUT_CLAMPED`](crate::Status::INPUT_CLAMPED) is set; a NaN or infinite input sets
//! [`Status::INPUT_NOT_FINITE`](crate::Status::INPUT_NOT_FINITE).

use crate::Status;

/// Fastest descent accepted, η = V_z / V_h (MODEL.md §1); (P13) has been checked to η = −30.
pub const ETA_MIN: f32 = -30.0;
/// Fastest climb accepted.
pub const ETA_MAX: f32 = 10.0;
/// Largest in-plane speed accepted, μ̄ = V_x / V_h; only |μ̄| matters (MODEL.md §1).
pub const MU_BAR_MAX: f32 = 10.0;
/// Thrust-coefficient range accepted, C_T = T / (ρ A (Ω R)²).
pub const CT_MIN: f32 = 1.0e-4;
/// See [`CT_MIN`].
pub const CT_MAX: f32 = 0.05;

/// `v` limited to [lo, hi] without `f32::clamp`'s panic on lo > hi or NaN bounds: the
/// result is `lo` when v < lo, else `hi` when v > hi, else `v` (NaN stays NaN).
pub fn clamp(v: f32, lo: f32, hi: f32) -> f32 {
    if v < lo {
        lo
    } else if v > hi {
        hi
    } else {
        v
    }
}

/// Clamps `v` into [lo, hi]; flags a clamp, or a non-finite value (returned unchanged).
pub fn clamp_input(v: f32, lo: f32, hi: f32) -> (f32, Status) {
    if !v.is_finite() {
        (v, Status::INPUT_NOT_FINITE)
    } else if v < lo {
        (lo, Status::INPUT_CLAMPED)
    } else if v > hi {
        (hi, Status::INPUT_CLAMPED)
    } else {
        (v, Status::OK)
    }
}

/// η clamped to [ETA_MIN, ETA_MAX] with its flag.
pub fn eta(eta: f32) -> (f32, Status) {
    clamp_input(eta, ETA_MIN, ETA_MAX)
}

/// |μ̄| clamped to [0, MU_BAR_MAX] with its flag (a negative μ̄ is not an error).
pub fn mu_bar(mu_bar: f32) -> (f32, Status) {
    clamp_input(libm::fabsf(mu_bar), 0.0, MU_BAR_MAX)
}

/// C_T clamped to [CT_MIN, CT_MAX] with its flag.
pub fn ct(ct: f32) -> (f32, Status) {
    clamp_input(ct, CT_MIN, CT_MAX)
}

/// sqrt(C_T / 2) at [`CT_MIN`] and [`CT_MAX`] (the correctly rounded square roots: unit test).
const ROOT_HALF_CT: (f32, f32) = (0.007_071_067_6, 0.158_113_88);

/// sqrt(C_T / 2) of the clamped C_T from sqrt(2 C_T) of the raw one (`root_2ct`, which the
/// monitor has as 2 V_h / ΩR): the square root is monotonic, so clamping it is clamping C_T.
pub fn root_half_ct(root_2ct: f32) -> f32 {
    clamp(0.5 * root_2ct, ROOT_HALF_CT.0, ROOT_HALF_CT.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn root_half_ct_bounds_are_the_roots_of_the_ct_bounds() {
        assert_eq!(ROOT_HALF_CT.0, libm::sqrtf(0.5 * CT_MIN));
        assert_eq!(ROOT_HALF_CT.1, libm::sqrtf(0.5 * CT_MAX));
        assert_eq!(root_half_ct(libm::sqrtf(2.0 * 0.01)), libm::sqrtf(0.5 * 0.01));
    }
}
