//! The crate's square root against f64 over 2^-120 … 2^120 and the special values: within
//! 1 ulp with libm (correctly rounded, plus the f64 reference's own rounding), and within 2e-6
//! relative with the `fast-math` feature (micromath's 5 % seed after two Newton steps:
//! (0.05²/2)²/2 ≈ 8e-7, plus rounding).

use vrs_monitor::support::math::sqrt;

#[test]
fn sqrt_accuracy() {
    let tol = if cfg!(feature = "fast-math") { 2e-6 } else { f32::EPSILON as f64 };
    let mut worst = 0.0f64;
    for i in -1200..=1200 {
        let x = 2f64.powf(i as f64 / 10.0) * 1.37;
        let got = f64::from(sqrt(x as f32));
        let want = f64::from(x as f32).sqrt();
        worst = worst.max((got - want).abs() / want);
    }
    assert!(worst <= tol, "worst relative error {worst:.2e} (tolerance {tol:.1e})");
    assert_eq!(sqrt(0.0), 0.0);
    assert_eq!(sqrt(f32::INFINITY), f32::INFINITY);
    assert!(sqrt(-1.0).is_nan() && sqrt(f32::NAN).is_nan());
    assert!((f64::from(sqrt(f32::MIN_POSITIVE / 8.0)) - (f64::from(f32::MIN_POSITIVE) / 8.0).sqrt()).abs() < 1e-25);
}
