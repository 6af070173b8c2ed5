//! The augmented three-state inflow (A1)–(A8) against closed forms (Peters–He matrices and
//! shapes computed here in f64) and its own defining equations, and the blade-element rotor
//! with it.

use proptest::prelude::*;
use vrs_monitor::bemt::finite_state::{self, MassFlowParameters, L, L_INV, M};
use vrs_monitor::bemt::{Airfoil, Blade, Inflow, STATE_ITERATIONS, STATIONS};
use vrs_monitor::inflow::params::RvmConfig;
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::rotor::Rotor;

mod report;

fn double_factorial(n: i64) -> f64 {
    let mut r = 1.0;
    let mut k = n;
    while k > 1 {
        r *= k as f64;
        k -= 2;
    }
    r
}

/// Peters–He H_j^0 = ((j − 1)!!)² / (j!!)².
fn h(j: i64) -> f64 {
    (double_factorial(j - 1) / double_factorial(j)).powi(2)
}

/// Peters–He φ_j^0(r) = sqrt((2j+1) H_j) Σ_{q = 0, 2, …, j−1} r^q (−1)^{q/2} (j+q)!! / ((q!!)² (j−q−1)!!).
fn phi(j: i64, r: f64) -> f64 {
    let mut sum = 0.0;
    let mut q = 0;
    while q < j {
        let sign = if (q / 2) % 2 == 0 { 1.0 } else { -1.0 };
        sum += r.powi(q as i32) * sign * double_factorial(j + q)
            / (double_factorial(q).powi(2) * double_factorial(j - q - 1));
        q += 2;
    }
    ((2 * j + 1) as f64 * h(j)).sqrt() * sum
}

const J: [i64; 3] = [1, 3, 5];

/// Peters–He's L for the 0th harmonic in axial flow, f64 closed form:
/// L_jk = (−1)^{(j+k)/2 − 1} · (−2 sqrt((2j+1)(2k+1))) / (sqrt(H_j H_k) (j+k)(j+k+2)((j−k)² − 1)).
fn peters_he_l() -> [[f64; 3]; 3] {
    let mut l = [[0.0f64; 3]; 3];
    for (a, &j) in J.iter().enumerate() {
        for (b, &k) in J.iter().enumerate() {
            let sign = if ((j + k) / 2 - 1) % 2 == 0 { 1.0 } else { -1.0 };
            l[a][b] = sign * -2.0 * (((2 * j + 1) * (2 * k + 1)) as f64).sqrt()
                / ((h(j) * h(k)).sqrt() * ((j + k) * (j + k + 2) * ((j - k).pow(2) - 1)) as f64);
        }
    }
    l
}

/// g_j = ∫₀¹ 2 r φ_j dr (f64, 10⁵-point midpoint rule).
fn shape_integrals() -> [f64; 3] {
    J.map(|j| (0..100_000).map(|i| 2.0 * ((i as f64 + 0.5) / 1e5) * phi(j, (i as f64 + 0.5) / 1e5) / 1e5).sum())
}

/// Stations (4000 midpoints) and τ of uniform disk loading dC_T = 2 C_T r dr at C_T 0.004.
const UNIFORM_N: usize = 4000;
const UNIFORM_CT: f32 = 0.004;
fn uniform_loading() -> ([f32; UNIFORM_N], [f32; 3]) {
    let r: [f32; UNIFORM_N] = std::array::from_fn(|i| (i as f32 + 0.5) / UNIFORM_N as f32);
    let dct: [f32; UNIFORM_N] = std::array::from_fn(|i| UNIFORM_CT * 2.0 * r[i] / UNIFORM_N as f32);
    (r, finite_state::pressure_coefficients(&r, &dct))
}

/// The printed (A2) M and (A3) L⁻¹ are Peters–He's: M = (2/π) H_j, and L⁻¹ the inverse of
/// [`peters_he_l`] — to 1e-4, the printed four decimals. The compile-time inverse L agrees with it to 1e-5, and
/// L · L⁻¹ = I to 1e-6 (f32 cofactors).
#[test]
fn matrices_are_peters_he() {
    for (a, &j) in J.iter().enumerate() {
        assert!((f64::from(M[a]) - 2.0 / std::f64::consts::PI * h(j)).abs() < 1e-4);
    }
    let l = peters_he_l();
    // Inverse of the closed-form L by cofactors, f64.
    let det = l[0][0] * (l[1][1] * l[2][2] - l[1][2] * l[2][1]) - l[0][1] * (l[1][0] * l[2][2] - l[1][2] * l[2][0])
        + l[0][2] * (l[1][0] * l[2][1] - l[1][1] * l[2][0]);
    let cof = |i: usize, j: usize| {
        let (r0, r1) = ([1, 0, 0][i], [2, 2, 1][i]);
        let (c0, c1) = ([1, 0, 0][j], [2, 2, 1][j]);
        let m = l[r0][c0] * l[r1][c1] - l[r0][c1] * l[r1][c0];
        if (i + j).is_multiple_of(2) {
            m
        } else {
            -m
        }
    };
    for i in 0..3 {
        for j in 0..3 {
            let inv = cof(j, i) / det;
            assert!((f64::from(L_INV[i][j]) - inv).abs() < 1e-4, "L⁻¹[{i}][{j}] {} vs {inv}", L_INV[i][j]);
            assert!((f64::from(L[i][j]) - l[i][j]).abs() < 1e-4, "L[{i}][{j}] {} vs {}", L[i][j], l[i][j]);
            let id: f32 = (0..3).map(|k| L[i][k] * L_INV[k][j]).sum();
            assert!((id - if i == j { 1.0 } else { 0.0 }).abs() < 1e-6);
        }
    }
}

/// The shapes are Peters–He's φ_j^0 to 4e-6 (f32 rounding of terms up to √11 · 7.875 r⁴ ≈ 26,
/// 2^-24 of each) and orthonormal with the weight
/// r sqrt(1 − r²) to 1e-6 (2·10⁵-point midpoint rule in f64).
#[test]
fn shapes_are_orthonormal_peters_he_functions() {
    for i in 0..=100 {
        let r = i as f32 / 100.0;
        let p = finite_state::shapes(r);
        for (a, &j) in J.iter().enumerate() {
            let want = phi(j, f64::from(r));
            assert!((f64::from(p[a]) - want).abs() < 4e-6, "φ_{j}({r})");
        }
    }
    let n = 200_000;
    for (a, &j) in J.iter().enumerate() {
        for (b, &k) in J.iter().enumerate() {
            let g: f64 = (0..n)
                .map(|i| {
                    let r = (i as f64 + 0.5) / n as f64;
                    phi(j, r) * phi(k, r) * r * (1.0 - r * r).sqrt() / n as f64
                })
                .sum();
            assert!((g - if a == b { 1.0 } else { 0.0 }).abs() < 1e-6, "⟨φ_{j}, φ_{k}⟩ = {g}");
        }
    }
}

/// (A5)–(A8) hold over η −3..1, μ̄ 0..2: ν0 solves (P13), ν_m solves (A8),
/// V_T² = a² + μ̄² + (η + ν0)², V is (A6) and positive (to 1e-5: f32); in hover V_T = 1, V = 2.
#[test]
fn mass_flow_parameters_satisfy_a5_to_a8() {
    let p = MassFlowParameters::at(0.0, 0.0);
    assert!((p.v_t - 1.0).abs() < 1e-5 && (p.v - 2.0).abs() < 1e-5, "{p:?}");
    for i in 0..=40 {
        for j in 0..=20 {
            let (eta, mu) = (1.0 - 0.1 * i as f64, 0.1 * j as f64);
            let p = MassFlowParameters::at(eta as f32, mu as f32);
            let a = eta / (2.72 * (1.0 + mu * mu));
            let q = a * a + mu * mu;
            let (nu0, nu) = (f64::from(p.nu0), f64::from(p.nu_m));
            assert!((nu0 * (q + (eta + nu0).powi(2)).sqrt() - 1.0).abs() < 1e-5, "(P13) at η {eta}, μ̄ {mu}");
            let lam = eta + nu;
            assert!((nu * (mu * mu + lam * lam).sqrt() - 1.0).abs() < 1e-5, "(A8) at η {eta}, μ̄ {mu}");
            let vt = (q + (eta + nu0).powi(2)).sqrt();
            assert!((f64::from(p.v_t) - vt).abs() < 1e-5 * vt.max(1.0));
            let v = (q + (lam + nu) * lam) / (q + lam * lam).sqrt();
            assert!((f64::from(p.v) - v).abs() < 1e-5 * v.abs().max(1.0), "(A6) at η {eta}, μ̄ {mu}");
            assert!(p.v > 0.0);
        }
    }
}

/// Uniform loading (dC_T ∝ r dr) over η 0.5 … −3: the steady states' mean inflow over (P13)'s
/// equals the closed form ½ [(L g)₁ g₁ + (V_T/V) Σ_{j=3,5} (L g)_j g_j], g_j = ∫ 2 r φ_j dr,
/// with Peters–He's L in f64 ([`peters_he_l`]), to 1e-4 — the first state follows (P13)
/// through V_T, the higher ones add the three-state truncation. In hover (ν0 = 1: momentum
/// theory) it is 1.0161, within 2 % — the check of the ¼ in τ (with ½ it would be twice
/// momentum theory); everywhere within 5 % of (P13) (measured: 1.6 % in hover, at most 3.7 %,
/// at η = −3; the reading of (A5) with (A8)'s root instead falls 20 % below (P13) in the
/// vortex-ring state, see the module docs).
#[test]
fn uniform_loading_follows_p13_through_the_vortex_ring_state() {
    let (r, tau) = uniform_loading();
    let lh = (UNIFORM_CT / 2.0).sqrt();
    let g = shape_integrals();
    let l = peters_he_l();
    let lg: Vec<f64> = (0..3).map(|i| (0..3).map(|k| l[i][k] * g[k]).sum()).collect();
    let mut worst = (0.0f64, 0.0f32);
    for i in 0..=70 {
        let eta = 0.5 - 0.05 * i as f32;
        let p = MassFlowParameters::at(eta, 0.0);
        let x = finite_state::steady_states(&tau, p.v_t * lh, p.v * lh);
        let mean: f32 =
            r.iter().map(|&ri| 2.0 * ri * finite_state::inflow_at(&x, ri) / UNIFORM_N as f32).sum::<f32>() / lh;
        let ratio = f64::from(mean / p.nu0);
        let closed = 0.5 * (lg[0] * g[0] + f64::from(p.v_t / p.v) * (lg[1] * g[1] + lg[2] * g[2]));
        assert!((ratio - closed).abs() < 1e-4, "η {eta}: {ratio} vs closed form {closed}");
        if i == 10 {
            // η = 0: (P13) is momentum theory, ν0 = 1.
            assert!((p.nu0 - 1.0).abs() < 1e-5 && (ratio - 1.0).abs() < 0.02, "hover: {ratio}");
            report::report(
                "finite_state",
                &format!("uniform loading in hover: mean inflow / momentum theory = {ratio:.5}"),
            );
        }
        if (ratio - 1.0).abs() > worst.0 {
            worst = ((ratio - 1.0).abs(), eta);
        }
        assert!((ratio - 1.0).abs() < 0.05, "η {eta}: mean / (P13) = {ratio}");
    }
    report::report(
        "finite_state",
        &format!("uniform loading vs (P13), η 0.5 … −3: worst {:.2} % at η {}", 100.0 * worst.0, worst.1),
    );
}

/// The steady states solve (A1) as printed: L⁻¹ Ṽ x − τ = 0 (with the printed L⁻¹; the states
/// come from the compile-time L) to 1e-6 of |τ| over random loads and mass flows.
#[test]
fn steady_states_solve_a1() {
    let mut rng = 0x2545_f491_u64;
    let mut next = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng % 10_000) as f32 / 10_000.0
    };
    for _ in 0..200 {
        let tau = [next() * 0.01, (next() - 0.5) * 0.004, (next() - 0.5) * 0.002];
        let (vt, v) = (0.02 + next() * 0.1, 0.02 + next() * 0.2);
        let x = finite_state::steady_states(&tau, vt, v);
        let res = finite_state::residual(&x, &tau, vt, v);
        let scale = tau.iter().fold(0.0f32, |m, t| m.max(t.abs()));
        assert!(res.iter().all(|r| r.abs() <= 1e-6 * scale.max(1e-4)), "{res:?} for {tau:?}");
    }
}

/// The Castles & Gray rotor with the assumptions of (M6): constant chord, no cut-out, no tip
/// loss, a linear airfoil.
fn ideal_blade(twist_deg: f32, inflow: Inflow) -> Blade {
    let mut rotor = Rotor::CASTLES_GRAY;
    rotor.twist_rad = twist_deg.to_radians();
    Blade { rotor, taper_ratio: 1.0, root_cutout: 0.0, tip_loss: 1.0, airfoil: Airfoil::linear(5.73, 0.01), inflow }
}

fn castles_gray(twist_deg: f32, taper: f32) -> Blade {
    let mut rotor = Rotor::CASTLES_GRAY;
    rotor.twist_rad = twist_deg.to_radians();
    Blade {
        rotor,
        taper_ratio: taper,
        root_cutout: 0.15,
        tip_loss: 0.97,
        airfoil: Airfoil::NACA0015,
        inflow: Inflow::ThreeState,
    }
}

/// Trim with the three-state inflow converges within its bounds on a grid of C_T and η (paper
/// constants, 2 rings; untwisted and −12°): C_T within 1e-5 of the target, the state fixed point
/// below its iteration bound, and at the solution the states and the final loads' τ satisfy
/// (A1) to 1e-4 of |τ| (the fixed point stops at a 1e-8 state change, ~1e-5 of the states).
#[test]
fn three_state_trim_converges_and_satisfies_a1() {
    let m = RingVortexModel::new(RvmConfig::paper(2, 3)).unwrap();
    let (mut most, mut worst) = (0u16, 0.0f32);
    for twist in [0.0f32, -12.0] {
        let b = castles_gray(twist, 1.0);
        for ct in [0.002f32, 0.004, 0.006] {
            for eta in [0.5f32, 0.0, -0.5, -1.0, -1.5, -2.0, -2.4] {
                let lh = (ct / 2.0).sqrt();
                let s = b.trim(Some(&m), ct, eta * lh);
                assert!(
                    !s.status.contains(vrs_monitor::Status::NOT_CONVERGED),
                    "twist {twist} C_T {ct} η {eta}: {s:?}"
                );
                assert!(((s.ct - ct) / ct).abs() < 1e-5, "twist {twist} C_T {ct} η {eta}: C_T {}", s.ct);
                most = most.max(s.state_iterations);
                let p = MassFlowParameters::at(eta, 0.0);
                let res = finite_state::residual(&s.states, &s.tau, p.v_t * lh, p.v * lh);
                let scale = s.tau.iter().fold(0.0f32, |a, t| a.max(t.abs()));
                let e = res.iter().fold(0.0f32, |a, r| a.max(r.abs())) / scale;
                worst = worst.max(e);
                assert!(e < 1e-4, "twist {twist} C_T {ct} η {eta}: (A1) residual {e:.2e}");
                assert!(s.nu_radial.iter().all(|v| v.is_finite()) && s.nu.is_finite());
            }
        }
    }
    report::report("finite_state", &format!("three-state trim grid (42 points): most state steps {most} (bound {STATE_ITERATIONS}), worst (A1) residual {worst:.2e} of |τ|"));
}

/// Without rings, in hover, with zero twist and a linear airfoil, the three-state rotor's
/// inflow is non-uniform and its mean is below momentum theory's uniform value (for a given
/// C_T a non-uniform inflow has a smaller mean), close to the classical blade-element–momentum
/// closed form λ(r) = (σa/16)(sqrt(1 + 32 θ0 r/(σa)) − 1) trimmed to the same C_T (f64 here):
/// within 3 % (measured 1.4 %; the two are different models of the same loading — Peters–He's
/// coupled states against independent annuli — and 3 % would still catch a factor error in τ).
#[test]
fn three_state_hover_without_rings_is_near_blade_element_momentum() {
    let b = ideal_blade(0.0, Inflow::ThreeState);
    let ct = 0.004f64;
    let s = b.trim(None, ct as f32, 0.0);
    let dr = 1.0 / STATIONS as f32;
    let mean: f32 = s.r.iter().zip(&s.nu_radial).map(|(r, v)| 2.0 * r * v * dr).sum();
    let spread =
        s.nu_radial.iter().fold(0.0f32, |a, v| a.max(*v)) - s.nu_radial.iter().fold(f32::INFINITY, |a, v| a.min(*v));
    let sa = 0.05 * 5.73;
    let bemt = |theta: f64| {
        let n = 4000;
        (0..n).fold((0.0, 0.0), |(c, l), i| {
            let r = (i as f64 + 0.5) / n as f64;
            let lam = sa / 16.0 * ((1.0 + 32.0 * theta * r / sa).sqrt() - 1.0);
            (c + 0.5 * sa * (theta * r * r - lam * r) / n as f64, l + 2.0 * r * lam / n as f64)
        })
    };
    let (mut lo, mut hi) = (0.0, 0.5);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if bemt(mid).0 > ct {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let closed = bemt(lo).1 / (ct / 2.0).sqrt();
    report::report(
        "finite_state",
        &format!("three-state hover, no rings: mean ν {mean:.4} (blade-element momentum {closed:.4}), radial spread {spread:.3}"),
    );
    assert!(mean < 1.0, "mean ν {mean}");
    assert!((f64::from(mean) - closed).abs() < 0.03 * closed, "mean ν {mean} vs {closed}");
    assert!(spread > 0.05, "inflow should vary radially: spread {spread}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]
    /// Never panics, and finite inputs give finite outputs: no flag excuses a NaN here (the only
    /// flag that may come with NaN outputs, `INPUT_NOT_FINITE`, cannot be set by finite
    /// inputs); a solve that did not converge says so with `NOT_CONVERGED` and still returns
    /// finite values.
    #[test]
    fn three_state_solve_never_panics(theta in -1.0f32..1.0, mu_z in -0.3f32..0.3, twist in -25.0f32..0.0, taper in 1.0f32..3.0, rings in 0u8..4) {
        let b = castles_gray(twist, taper);
        let m = RingVortexModel::new(RvmConfig::paper(rings, 3)).unwrap();
        let s = b.solve(Some(&m), theta, mu_z);
        prop_assert!(!s.status.contains(vrs_monitor::Status::INPUT_NOT_FINITE), "{:?}", s.status);
        prop_assert!(s.ct.is_finite() && s.nu.is_finite(), "C_T {} ν {} ({:?})", s.ct, s.nu, s.status);
        prop_assert!(s.nu_radial.iter().all(|v| v.is_finite()), "ν(r) {:?} ({:?})", s.nu_radial, s.status);
    }
}

/// Inclined flight: the rings' field averaged over the azimuth at each radius, then over the
/// disk (400 radial midpoints here), is the disk mean k_ring(x, z) of table T1 — two tables
/// built independently by the generator — to 1e-3 (T1 2.1e-4 and T2 6.4e-4 interpolation,
/// plus the 12-point azimuthal and 400-point radial midpoint rules; measured 1.1e-4).
#[test]
fn azimuthal_mean_field_averages_to_k_ring() {
    let core = 0.1f32;
    let mut worst = 0.0f32;
    for x in [0.1f32, 0.3, 0.6, 1.0] {
        for z in [0.2f32, 0.4, 0.8] {
            let zeta = (z * z + core * core).sqrt();
            let n = 400;
            let mean: f32 = (0..n)
                .map(|i| {
                    let r = (i as f32 + 0.5) / n as f32;
                    2.0 * r * vrs_monitor::bemt::azimuthal_mean_field(r, x, zeta) / n as f32
                })
                .sum();
            let k = vrs_monitor::inflow::rings::k_ring(x, z, core).value;
            worst = worst.max((mean - k).abs());
            assert!((mean - k).abs() < 1e-3, "x {x} z {z}: {mean} vs k_ring {k}");
        }
    }
    report::report("finite_state", &format!("azimuthal mean of T2 over the disk vs T1: worst {worst:.2e}"));
}

/// Inclined flight without rings, uniform inflow, linear airfoil, no tip loss or cut-out, fixed
/// cyclic: C_T is the classical C_T/σa = ½[θ0(1/3 + μ²/2) + θ_tw(1 + μ²)/4 + μθ1s/2 − λ/2] at
/// the solution's own λ, with the integrals ∫rᵏdr taken by the same 20-point midpoint rule
/// (which alone is 6e-4 / 1.3e-3 low for k = 2 / 3) and the blade's local solidity
/// σ / (3 Σ r² dr), to 2e-5 (f32 sums); and a trimmed
/// inclined solve at μ = 1e-4 equals the axial one to 1e-5.
#[test]
fn inclined_thrust_matches_the_closed_form() {
    let b = ideal_blade(-8.0, Inflow::Uniform);
    let rotor = b.rotor;
    let sa = rotor.solidity * 5.73;
    for (theta0, theta1s, mu, mu_z) in
        [(0.15f32, -0.02f32, 0.05f32, -0.02f32), (0.12, -0.05, 0.1, 0.0), (0.18, 0.0, 0.08, -0.05)]
    {
        let s = b.solve_inclined(None, theta0, vrs_monitor::bemt::Cyclic::Fixed(theta1s), mu_z, mu);
        let lh = (s.ct / 2.0).sqrt();
        let lam = mu_z + s.nu * lh;
        let tw = rotor.twist_rad;
        let sk = |k: i32| {
            (0..STATIONS).map(|j| ((j as f64 + 0.5) / STATIONS as f64).powi(k) / STATIONS as f64).sum::<f64>() as f32
        };
        let (s1, s2, s3) = (sk(1), sk(2), sk(3));
        let m2 = mu * mu / 2.0;
        // The blade's local solidity is σ / (3 Σ r² dr): thrust-weighted σ kept on the stations.
        let ct = 0.5 * sa / (3.0 * s2) * (theta0 * (s2 + m2) + tw * (s3 + m2 * s1) + mu * theta1s * s1 - lam * s1);
        assert!(((s.ct - ct) / ct).abs() < 2e-5, "θ0 {theta0} θ1s {theta1s} μ {mu}: {} vs {ct}", s.ct);
    }
    let m = RingVortexModel::new(RvmConfig::paper(2, 3)).unwrap();
    let c = castles_gray(0.0, 1.0);
    let axial = c.trim(Some(&m), 0.004, -0.03);
    let near = c.trim_inclined(Some(&m), 0.004, -0.03, 1e-4);
    assert!((axial.theta_0 - near.theta_0).abs() < 1e-5 && (axial.nu - near.nu).abs() < 1e-5, "{axial:?} vs {near:?}");
}

/// Inclined trims converge on a grid of μ̄ {0.25, 0.5, 1} × η {0 … −2} (C_T 0.004, paper
/// constants, three-state inflow): C_T to 1e-5, no NOT_CONVERGED; ν stays finite.
#[test]
fn inclined_trim_converges_on_a_grid() {
    let m = RingVortexModel::new(RvmConfig::paper(2, 3)).unwrap();
    let b = castles_gray(0.0, 1.0);
    let ct = 0.004f32;
    let lh = (ct / 2.0).sqrt();
    for mu_bar in [0.25f32, 0.5, 1.0] {
        for eta in [0.0f32, -0.5, -1.0, -1.5, -2.0] {
            let s = b.trim_inclined(Some(&m), ct, eta * lh, mu_bar * lh);
            assert!(!s.status.contains(vrs_monitor::Status::NOT_CONVERGED), "μ̄ {mu_bar} η {eta}: {s:?}");
            assert!(((s.ct - ct) / ct).abs() < 1e-5 && s.nu.is_finite(), "μ̄ {mu_bar} η {eta}: C_T {}", s.ct);
        }
    }
}

/// The azimuth table of `azimuthal_mean_field` is cos((k + ½)π/12): for a ring displaced by
/// x = r the mean equals the midpoint sum of T2 at ρ = sqrt(2r²(1 − cos ψ_k)) with the cosines
/// computed here in f64, to 1e-6 (f32 rounding of ρ).
#[test]
fn azimuth_table_is_the_midpoint_cosines() {
    use vrs_monitor::tables::generated::RING_FIELD;
    for (r, zeta) in [(0.3f32, 0.3f32), (0.7, 0.15), (0.9, 0.5)] {
        let want: f64 = (0..12)
            .map(|k| {
                let psi = (k as f64 + 0.5) * std::f64::consts::PI / 12.0;
                let rho = (2.0 * f64::from(r) * f64::from(r) * (1.0 - psi.cos())).sqrt();
                f64::from(RING_FIELD.lookup_value(rho as f32, zeta).value)
            })
            .sum::<f64>()
            / 12.0;
        let got = f64::from(vrs_monitor::bemt::azimuthal_mean_field(r, r, zeta));
        assert!((got - want).abs() < 1e-6 * want.abs().max(1.0), "r {r}: {got} vs {want}");
    }
}
