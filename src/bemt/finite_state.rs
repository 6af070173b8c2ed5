//! The augmented three-state inflow of the paper's Appendix A (A1)–(A8): Peters–He radial
//! inflow shapes of the 0th harmonic with the augmented mass-flow parameters, in steady state.
//!
//! - States x = [α₁⁰, α₃⁰, α₅⁰]; induced inflow λ_i(r) = Σ_j α_j φ_j(r) (normalised by ΩR) with
//!   the normalised Peters–He shapes φ₁ = √3, φ₃ = √7 (1 − 5/2 r²),
//!   φ₅ = √11 (1 − 7 r² + 63/8 r⁴).
//! - (A1) in steady state: L⁻¹ Ṽ x = τ with L⁻¹ of (A3) and Ṽ = diag(V_T, V, V) of (A4).
//! - Pressure coefficients τ_n = ¼ Σ_stations dC_T φ_n(r) — Peters and He's
//!   τ_n = (1/2π) Σ_q ∫ L_q φ_n dr / (ρΩ²R³) with the factor ½ of their right-hand side ½τ
//!   absorbed. The paper writes (A1) with τ alone; without the ½ a uniformly loaded rotor in
//!   hover would get twice the momentum-theory inflow (checked in `tests/finite_state.rs`).
//! - Mass flow (A4)–(A8), normalised by λ_h = sqrt(C_T/2) and written with η = V_z/V_h
//!   (climb positive); a = η / (2.72 (1 + μ̄²)). The printed equations use λ in (A5) but λ̄ in
//!   (A6)–(A8), and we read them so:
//!   - (A5), the first state's (the mean's) parameter, with λ the total inflow of the steady
//!     augmented momentum theory, λ/λ_h = η + ν0 with ν0 the (P13) root:
//!     V_T/λ_h = sqrt(a² + μ̄² + (η + ν0)²). With one state and uniform loading the first
//!     state's equation is then (P13) exactly — the reduced model's augmented momentum theory.
//!   - (A6) for the higher states with the values of (A7)–(A8): λ̄/λ_h = η + ν_m, where (A7)
//!     λ̄ = −μ_z + λ̄_m has μ_z positive in descent, and ν_m = λ̄_m / λ_h is the (A8) root
//!     ν_m sqrt(μ̄² + (η + ν_m)²) = 1 on its helicopter branch ([`crate::inflow::momentum::solve`] with
//!     (P1)); V/λ_h = (a² + μ̄² + (η + 2ν_m)(η + ν_m)) / sqrt(a² + μ̄² + (η + ν_m)²). On that
//!     branch η + ν_m = 1/ν_m > 0, so V stays positive at every η.
//!
//!   Two other readings were tried and dropped: (A8)'s root in (A5) as well puts the (P1)
//!   helicopter-branch value into V_T in the vortex-ring state (ν_m = 2.0 at η = −1.5 against
//!   (P13)'s 1.70) and the blade-element inflow peak falls about 20 % below the reduced
//!   model's; the first state's own inflow in (A5) and (A6) makes V change sign in the
//!   vortex-ring state and the fixed point with the rings fails to converge.
//! - Neither parameter depends on the states, so the steady problem is linear in the states
//!   for given loads.
//!
//! In hover V = 2 V_T; V_T carries the augmentation, so the first state (the mean) behaves as
//! (P13) and stays finite through the vortex-ring state.

use crate::inflow::momentum::{self, MassFlow, AUGMENTATION};
use crate::Status;

/// Number of inflow states.
pub const STATES: usize = 3;
/// (A2) apparent-mass matrix M = diag(2/π · H_j) (unused in steady state; kept for the
/// unsteady form M ẋ + L⁻¹ Ṽ x = τ).
#[allow(clippy::approx_constant)] // 0.6366 is (A2) as printed (2/π to four decimals)
pub const M: [f32; STATES] = [0.6366, 0.2829, 0.1811];
/// (A3) L⁻¹, as printed.
pub const L_INV: [[f32; STATES]; STATES] =
    [[1.4694, -0.4988, 0.2274], [-0.4988, 1.8624, -0.6174], [0.2274, -0.6174, 1.7591]];
/// L = (L⁻¹)⁻¹, by cofactors at compile time.
pub const L: [[f32; STATES]; STATES] = invert(L_INV);

const fn invert(a: [[f32; 3]; 3]) -> [[f32; 3]; 3] {
    let c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    let c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    let c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    let det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    let c10 = a[0][2] * a[2][1] - a[0][1] * a[2][2];
    let c11 = a[0][0] * a[2][2] - a[0][2] * a[2][0];
    let c12 = a[0][1] * a[2][0] - a[0][0] * a[2][1];
    let c20 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    let c21 = a[0][2] * a[1][0] - a[0][0] * a[1][2];
    let c22 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    [[c00 / det, c10 / det, c20 / det], [c01 / det, c11 / det, c21 / det], [c02 / det, c12 / det, c22 / det]]
}

/// The normalised radial shapes (φ₁, φ₃, φ₅) at r / R.
pub fn shapes(r: f32) -> [f32; STATES] {
    let r2 = r * r;
    [1.732_050_8, 2.645_751_3 * (1.0 - 2.5 * r2), 3.316_624_8 * (1.0 - 7.0 * r2 + 7.875 * r2 * r2)]
}

/// Induced inflow Σ α_j φ_j(r) of states `x` at r / R (normalised like the states).
pub fn inflow_at(x: &[f32; STATES], r: f32) -> f32 {
    let p = shapes(r);
    x[0] * p[0] + x[1] * p[1] + x[2] * p[2]
}

/// (A4)–(A8): the mass-flow parameters V_T and V over λ_h.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct MassFlowParameters {
    /// V_T / λ_h of (A5) (first state).
    pub v_t: f32,
    /// V / λ_h of (A6) (higher states).
    pub v: f32,
    /// ν0, the (P13) root in (A5).
    pub nu0: f32,
    /// ν_m = λ̄_m / λ_h of (A8).
    pub nu_m: f32,
    /// Flags of the two momentum solves.
    pub status: Status,
}

impl MassFlowParameters {
    /// (A5)–(A8) at (η, μ̄) (climb positive; see the module docs).
    pub fn at(eta: f32, mu_bar: f32) -> MassFlowParameters {
        let p13 = momentum::solve(MassFlow::Augmented, eta, mu_bar);
        let m = momentum::solve(MassFlow::Plain, eta, mu_bar);
        let (eta, mu) = (crate::support::limits::eta(eta).0, crate::support::limits::mu_bar(mu_bar).0);
        let a = eta / (AUGMENTATION * (1.0 + mu * mu));
        let q = a * a + mu * mu;
        // Floors: the roots vanish only at η = 0 = μ̄ with ν = 0, which neither equation allows.
        let lam_0 = eta + p13.nu;
        let v_t = crate::support::math::sqrt(q + lam_0 * lam_0).max(1e-6);
        let lam = eta + m.nu;
        let root = crate::support::math::sqrt(q + lam * lam).max(1e-6);
        MassFlowParameters {
            v_t,
            v: (q + (lam + m.nu) * lam) / root,
            nu0: p13.nu,
            nu_m: m.nu,
            status: p13.status | m.status,
        }
    }
}

/// τ_n = ¼ Σ_k dC_T,k φ_n(r_k) from the thrust-coefficient increments `dct` of elements at
/// `r` (see the module docs for the ¼).
pub fn pressure_coefficients<const N: usize>(r: &[f32; N], dct: &[f32; N]) -> [f32; STATES] {
    let mut tau = [0.0; STATES];
    for (rk, dk) in r.iter().zip(dct) {
        let p = shapes(*rk);
        for (t, pn) in tau.iter_mut().zip(p) {
            *t += 0.25 * dk * pn;
        }
    }
    tau
}

/// The steady states of (A1): Ṽ x = L τ, i.e. x_1 = (L τ)_1 / V_T, x_{2,3} = (L τ)_{2,3} / V,
/// with V_T, V already scaled by λ_h (states normalised by ΩR).
pub fn steady_states(tau: &[f32; STATES], v_t: f32, v: f32) -> [f32; STATES] {
    let lt = |i: usize| L[i][0] * tau[0] + L[i][1] * tau[1] + L[i][2] * tau[2];
    [lt(0) / v_t, lt(1) / v, lt(2) / v]
}

/// Residual L⁻¹ Ṽ x − τ of (A1) in steady state (for checks).
pub fn residual(x: &[f32; STATES], tau: &[f32; STATES], v_t: f32, v: f32) -> [f32; STATES] {
    let vx = [v_t * x[0], v * x[1], v * x[2]];
    let row = |i: usize| L_INV[i][0] * vx[0] + L_INV[i][1] * vx[1] + L_INV[i][2] * vx[2] - tau[i];
    [row(0), row(1), row(2)]
}
