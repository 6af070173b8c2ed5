//! Complete elliptic integrals K(m) and E(m) by the arithmetic–geometric mean (f64).
//!
//! Parameter convention: m = k² (as in MODEL.md §3.1, (M4)), 0 ≤ m < 1.

/// Iteration cap of the AGM. It converges quadratically: about 5 steps reach 1e-15 for
/// m ≤ 0.99; 12 steps are enough for m as close to 1 as 1 − 1e-12.
const AGM_MAX_STEPS: usize = 12;

/// Complete elliptic integrals of the first and second kind, `(K(m), E(m))`, m = k².
///
/// AGM of 1 and sqrt(1 − m): K = π / (2 M); E = K · (1 − Σ 2^(n−1) c_n²) with c_0² = m
/// (Abramowitz & Stegun 17.6). Returns `(inf, 1)` at m = 1 and NaN for m outside [0, 1].
pub fn complete_elliptic(m: f64) -> (f64, f64) {
    if !(0.0..=1.0).contains(&m) {
        return (f64::NAN, f64::NAN);
    }
    if m == 1.0 {
        return (f64::INFINITY, 1.0);
    }
    let mut a = 1.0_f64;
    let mut b = (1.0 - m).sqrt();
    let mut sum = 0.5 * m; // 2^(−1) c_0²
    let mut pow2 = 0.5_f64;
    for _ in 0..AGM_MAX_STEPS {
        let c = 0.5 * (a - b);
        if c.abs() <= 1e-17 * a {
            break;
        }
        let a_next = 0.5 * (a + b);
        b = (a * b).sqrt();
        a = a_next;
        pow2 *= 2.0;
        sum += pow2 * c * c;
    }
    let k = core::f64::consts::FRAC_PI_2 / a;
    (k, k * (1.0 - sum))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed forms and published values (A&S Table 17.1, DLMF 19.20): K(0) = E(0) = π/2;
    /// K(1/2) = Γ(1/4)² / (4 sqrt(π)); E(1/2) from Legendre's relation.
    #[test]
    fn matches_closed_forms() {
        let (k0, e0) = complete_elliptic(0.0);
        assert!((k0 - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!((e0 - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let (k, e) = complete_elliptic(0.5);
        // Γ(1/4) = 3.6256099082219083119
        let gamma_quarter = 3.625_609_908_221_908_f64;
        let k_exact = gamma_quarter * gamma_quarter / (4.0 * core::f64::consts::PI.sqrt());
        assert!((k - k_exact).abs() < 1e-14, "K(1/2) = {k}, exact {k_exact}");
        // Legendre: 2 E K − K² = π/2 at m = 1/2.
        assert!((2.0 * e * k - k * k - core::f64::consts::FRAC_PI_2).abs() < 1e-14);
        // A&S Table 17.1 at m = 0.9: K = 2.5780921133481733, E = 1.1047747327040733.
        let (k9, e9) = complete_elliptic(0.9);
        assert!((k9 - 2.578_092_113_348_173).abs() < 1e-13);
        assert!((e9 - 1.104_774_732_704_073).abs() < 1e-13);
    }

    /// Legendre's relation E K' + E' K − K K' = π/2 holds for any m (m' = 1 − m).
    #[test]
    fn legendre_relation() {
        for i in 1..100 {
            let m = i as f64 / 100.0;
            let (k, e) = complete_elliptic(m);
            let (kp, ep) = complete_elliptic(1.0 - m);
            let lhs = e * kp + ep * k - k * kp;
            assert!((lhs - core::f64::consts::FRAC_PI_2).abs() < 1e-13, "m = {m}: {lhs}");
        }
    }
}
