//! The square root every module uses: `libm::sqrtf` (correctly rounded), or with the
//! `fast-math` feature micromath's bit-level estimate (about 5 % off) refined by two Newton
//! steps y ← (y + x/y)/2, whose relative error is then about 1e-6 (each step squares it and
//! halves it) — at roughly a sixth of libm's instructions on a Cortex-M4F.

/// √x for x ≥ 0 (NaN for x < 0 or NaN; +inf for +inf).
#[cfg(not(feature = "fast-math"))]
#[inline]
pub fn sqrt(x: f32) -> f32 {
    libm::sqrtf(x)
}

/// √x for x ≥ 0 (NaN for x < 0 or NaN; +inf for +inf); see the module docs.
#[cfg(feature = "fast-math")]
#[inline]
pub fn sqrt(x: f32) -> f32 {
    use micromath::F32Ext;
    if x.is_nan() || x <= f32::MIN_POSITIVE || x == f32::INFINITY {
        // 0, subnormals, negative, NaN, +inf: the seed is poor or meaningless there.
        return libm::sqrtf(x);
    }
    let mut y = F32Ext::sqrt(x);
    y = 0.5 * (y + x / y);
    0.5 * (y + x / y)
}

/// The larger of `a` and `b`, a NaN operand ignored (as `f32::max`), by comparisons: on an FPU
/// without a max instruction (the Cortex-M4F's) `f32::max` is a call into libm.
#[inline]
pub fn max(a: f32, b: f32) -> f32 {
    if a.is_nan() || a < b {
        b
    } else {
        a
    }
}

/// The smaller of `a` and `b`, a NaN operand ignored (as `f32::min`); see [`max`].
#[inline]
pub fn min(a: f32, b: f32) -> f32 {
    if a.is_nan() || b < a {
        b
    } else {
        a
    }
}
