//! The crate's square root against the correctly rounded one (the f64 square root rounded to
//! f32) over whole binades and the special values: exact with libm, within 2e-6 relative with
//! the `fast-math` feature (micromath's 5 % seed after two Newton steps: (0.05²/2)²/2 ≈ 8e-7,
//! plus rounding).

use vrs_monitor::support::math::sqrt;

/// The correctly rounded square root: `(x as f64).sqrt() as f32` (a double square root rounds
/// once to f32 correctly: 53 bits hold more than twice the 24 of a single's, so no double
/// rounding can err), exact for every f32 of whole binades — [1, 2) and [2, 4), every
/// mantissa of both exponent parities, 16.8 M values — and of the subnormal binade's top and
/// the largest normal binade. With `fast-math` (micromath's seed and two Newton steps) the same
/// values within 2e-6 relative (the seed's 5 % squared twice and halved, plus rounding).
#[test]
fn sqrt_is_correctly_rounded_over_whole_binades() {
    let mut worst = 0.0f64;
    let mut inexact = 0u64;
    let binade = |lo: f32| {
        let (a, b) = (lo.to_bits(), (2.0 * lo).to_bits());
        (a..b).map(f32::from_bits)
    };
    let (sub_lo, sub_hi) = ((f32::MIN_POSITIVE / 2.0).to_bits(), f32::MIN_POSITIVE.to_bits());
    let top = f32::MAX.to_bits() & 0xFF80_0000; // the largest normal binade's first value
    let values = binade(1.0)
        .chain(binade(2.0))
        .chain((sub_lo..sub_hi).map(f32::from_bits))
        .chain((top..=f32::MAX.to_bits()).map(f32::from_bits));
    let mut n = 0u64;
    for x in values {
        n += 1;
        let (got, want) = (sqrt(x), (f64::from(x)).sqrt() as f32);
        if got.to_bits() != want.to_bits() {
            inexact += 1;
            worst = worst.max((f64::from(got) - f64::from(want)).abs() / f64::from(want));
        }
    }
    assert_eq!(n, 2 * (1 << 23) + (1 << 22) + (1 << 23));
    if cfg!(feature = "fast-math") {
        assert!(worst <= 2e-6, "worst relative error {worst:.2e} of {inexact} inexact (tolerance 2e-6)");
    } else {
        assert_eq!(inexact, 0, "{inexact} of {n} square roots not correctly rounded (worst {worst:.2e})");
    }
    assert_eq!(sqrt(0.0), 0.0);
    assert_eq!(sqrt(-0.0).to_bits(), (-0.0f32).to_bits());
    assert_eq!(sqrt(f32::INFINITY), f32::INFINITY);
    assert!(sqrt(-1.0).is_nan() && sqrt(f32::NAN).is_nan() && sqrt(f32::NEG_INFINITY).is_nan());
}
