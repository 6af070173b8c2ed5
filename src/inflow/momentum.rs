//! Momentum theory (MODEL.md §2): the closed-form axial branches (P3)–(P5) and a bounded,
//! bracketed Newton solver for (P1) and for the augmented equation (P13), with the
//! derivatives ν_η = ∂ν/∂η and ν_μ = ∂ν/∂μ̄ of the root.

use crate::inflow::InflowSolution;
use crate::support::limits;
use crate::support::solver::bracketed_newton;
use crate::Status;

/// Constant of the augmented mass-flow term of (P13).
pub const AUGMENTATION: f32 = 2.72;
/// Iteration bound of [`solve`]; the tests prove on a dense grid that it is never reached.
pub const MAX_ITERATIONS: u8 = 16;
/// Relative step size at which [`solve`] stops.
pub const TOLERANCE: f32 = 1.0e-6;

/// (P3), helicopter branch, all η: ν = (−η + sqrt(η² + 4)) / 2 (written without cancellation
/// in climb).
pub fn helicopter_branch(eta: f32) -> f32 {
    let r = crate::support::math::sqrt(eta * eta + 4.0);
    if eta > 0.0 {
        2.0 / (eta + r)
    } else {
        0.5 * (r - eta)
    }
}

/// (P4), the middle (vortex-ring) root for η ≤ −2: ν = (−η + sqrt(η² − 4)) / 2.
pub fn vortex_ring_branch(eta: f32) -> Option<f32> {
    (eta <= -2.0).then(|| 0.5 * (crate::support::math::sqrt(eta * eta - 4.0) - eta))
}

/// (P5), windmill branch for η ≤ −2: ν = (−η − sqrt(η² − 4)) / 2 = 2 / (−η + sqrt(η² − 4)).
pub fn windmill_branch(eta: f32) -> Option<f32> {
    (eta <= -2.0).then(|| 2.0 / (crate::support::math::sqrt(eta * eta - 4.0) - eta))
}

/// Which mass-flow equation [`solve`] uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum MassFlow {
    /// (P1): ν · sqrt(μ̄² + (ν + η)²) = 1 (the root reached from the helicopter branch).
    Plain,
    /// (P13): ν · sqrt((η / (2.72 (1 + μ̄²)))² + μ̄² + (η + ν)²) = 1 (one positive root).
    Augmented,
}

/// A momentum-theory root with its derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct MomentumSolution {
    /// ν = V_i / V_h.
    pub nu: f32,
    /// ∂ν/∂η at fixed μ̄.
    pub nu_eta: f32,
    /// ∂ν/∂μ̄ at fixed η.
    pub nu_mu: f32,
    /// Newton steps used (≤ [`MAX_ITERATIONS`]).
    pub iterations: u8,
    /// Input and solver flags.
    pub status: Status,
}

impl MomentumSolution {
    /// The value returned for unusable (non-finite) inputs.
    pub const UNUSABLE: MomentumSolution = MomentumSolution {
        nu: f32::NAN,
        nu_eta: f32::NAN,
        nu_mu: f32::NAN,
        iterations: 0,
        status: Status::INPUT_NOT_FINITE,
    };
}

/// h(ν) = ν² ((ν + η)² + c) − 1 of (P1)/(P13) at checked (η, μ̄): c = a² + μ̄² with
/// a = η / (2.72 (1 + μ̄²)) (a = 0 for (P1)), and the root's upper bound min(ν_hel, 1/sqrt(c)).
#[derive(Clone, Copy)]
struct MassFlowEquation {
    eta: f32,
    mu: f32,
    inv_aug: f32,
    a: f32,
    c: f32,
    hi: f32,
}

impl MassFlowEquation {
    /// The equation at (η, μ̄) checked against [`crate::support::limits`] with the input flags; None for
    /// unusable inputs.
    fn checked(mass_flow: MassFlow, eta: f32, mu_bar: f32) -> Option<(MassFlowEquation, Status)> {
        let (eta, s_eta) = limits::eta(eta);
        let (mu, s_mu) = limits::mu_bar(mu_bar);
        let status = s_eta | s_mu;
        (!status.is_unusable()).then(|| (MassFlowEquation::new(mass_flow, eta, mu), status))
    }

    fn new(mass_flow: MassFlow, eta: f32, mu: f32) -> MassFlowEquation {
        let inv_aug = match mass_flow {
            MassFlow::Plain => 0.0,
            MassFlow::Augmented => 1.0 / (AUGMENTATION * (1.0 + mu * mu)),
        };
        let a = eta * inv_aug;
        let c = a * a + mu * mu;
        let mut hi = helicopter_branch(eta);
        // Computed for every c, the same work at hover as elsewhere: c = 0 (hover, where
        // `sqrtf` would take its fast exit) is raised to the smallest normal number, whose cap
        // 9e18 never binds, as an infinite one would not.
        let cap = 1.0 / crate::support::math::sqrt(crate::support::math::max(c, f32::MIN_POSITIVE));
        if cap < hi {
            hi = cap;
        }
        MassFlowEquation { eta, mu, inv_aug, a, c, hi }
    }

    /// The equation with an upper bound that takes no square root, for the tracking steps:
    /// ν_hel ≤ 1 − min(η, 0) (sqrt(η² + 4) ≤ |η| + 2) and 1/sqrt(c) ≤ 1/max(|a|, μ̄) (c ≥ a², μ̄²);
    /// looser than [`MassFlowEquation::new`]'s, still above the root, which is what the
    /// safeguard needs.
    fn tracking(mass_flow: MassFlow, eta: f32, mu: f32) -> MassFlowEquation {
        let inv_aug = match mass_flow {
            MassFlow::Plain => 0.0,
            MassFlow::Augmented => 1.0 / (AUGMENTATION * (1.0 + mu * mu)),
        };
        let a = eta * inv_aug;
        let c = a * a + mu * mu;
        let hel = 1.0 - crate::support::math::min(eta, 0.0);
        let cap = 1.0 / crate::support::math::max(crate::support::math::max(libm::fabsf(a), mu), f32::MIN_POSITIVE);
        let hi = crate::support::math::min(hel, cap);
        MassFlowEquation { eta, mu, inv_aug, a, c, hi }
    }

    /// h(ν) and h'(ν).
    fn h(&self, nu: f32) -> (f32, f32) {
        let w = nu + self.eta;
        (nu * nu * (w * w + self.c) - 1.0, 2.0 * nu * (w * w + self.c) + 2.0 * nu * nu * w)
    }

    /// The solution at root `nu` with the implicit derivatives of
    /// G(ν, η, μ̄) = ν² (a² + μ̄² + (η + ν)²) − 1 = 0.
    fn solution(&self, nu: f32, iterations: u8, status: Status) -> MomentumSolution {
        let (a, mu) = (self.a, self.mu);
        let w = nu + self.eta;
        let g_nu = 2.0 * nu * (self.c + w * w) + 2.0 * nu * nu * w;
        let da_deta = self.inv_aug;
        let da_dmu = -2.0 * mu * a * self.inv_aug * AUGMENTATION; // ∂a/∂μ̄ = −2 μ̄ a / (1 + μ̄²)
        let g_eta = nu * nu * (2.0 * a * da_deta + 2.0 * w);
        let g_mu = nu * nu * (2.0 * a * da_dmu + 2.0 * mu);
        let (nu_eta, nu_mu) = if g_nu > 0.0 { (-g_eta / g_nu, -g_mu / g_nu) } else { (0.0, 0.0) };
        MomentumSolution { nu, nu_eta, nu_mu, iterations, status }
    }
}

/// Solves (P1) or (P13) for ν at (η, μ̄) (inputs checked against [`crate::support::limits`]).
///
/// h(ν) = ν² ((ν + η)² + c) − 1 with c = a² + μ̄², a = η / (2.72 (1 + μ̄²)) (a = 0 for (P1)).
/// The root lies in (0, min(ν_hel, 1/sqrt(c))], ν_hel from (P3); Newton starts at that upper
/// bound and keeps a sign-change bracket, bisecting whenever a step would leave it. At most
/// [`MAX_ITERATIONS`] steps; stops when a step is below [`TOLERANCE`] · ν.
pub fn solve(mass_flow: MassFlow, eta: f32, mu_bar: f32) -> MomentumSolution {
    let Some((eq, status)) = MassFlowEquation::checked(mass_flow, eta, mu_bar) else {
        return MomentumSolution::UNUSABLE;
    };
    solve_equation(&eq, status)
}

/// [`solve`] at η and |μ̄| already checked (a [`crate::inflow::CheckedPoint`]'s, or its η with
/// μ̄ = 0): no second check, no input flags (the point carries them).
pub(crate) fn solve_checked(mass_flow: MassFlow, eta: f32, mu: f32) -> MomentumSolution {
    solve_equation(&MassFlowEquation::new(mass_flow, eta, mu), Status::OK)
}

fn solve_equation(eq: &MassFlowEquation, status: Status) -> MomentumSolution {
    let root = bracketed_newton(|nu| eq.h(nu), eq.hi, 0.0, eq.hi, MAX_ITERATIONS, TOLERANCE);
    eq.solution(root.x, root.iterations, status.with_if(Status::NOT_CONVERGED, !root.converged))
}

/// Safeguarded Newton steps per [`track`] call.
pub const TRACK_STEPS: u8 = 2;

/// (P1) or (P13) at (η, μ̄) continued from `prev`, the root at a nearby earlier point (NaN:
/// none; then from the upper bound, as [`solve`]), by exactly [`TRACK_STEPS`] safeguarded
/// Newton steps (Newton clamped into the root's bracket) — the monitor's fixed-cost path. Flags
/// [`Status::TRACKING`] while the last step exceeds [`crate::inflow::TRACK_TOLERANCE`] · ν.
pub fn track(mass_flow: MassFlow, eta: f32, mu_bar: f32, prev: f32) -> MomentumSolution {
    let Some((eq, status)) = MassFlowEquation::checked(mass_flow, eta, mu_bar) else {
        return MomentumSolution::UNUSABLE;
    };
    track_equation::<TRACK_STEPS>(&eq, status, prev)
}

/// [`track`] at η and |μ̄| already checked (as [`solve_checked`]), with `STEPS` Newton steps.
pub(crate) fn track_checked<const STEPS: u8>(mass_flow: MassFlow, eta: f32, mu: f32, prev: f32) -> MomentumSolution {
    track_equation::<STEPS>(&MassFlowEquation::tracking(mass_flow, eta, mu), Status::OK, prev)
}

fn track_equation<const STEPS: u8>(eq: &MassFlowEquation, status: Status, prev: f32) -> MomentumSolution {
    let mut x = if prev.is_finite() { limits::clamp(prev, 0.0, eq.hi) } else { eq.hi };
    let mut step = 0.0;
    for _ in 0..STEPS {
        let (h, dh) = eq.h(x);
        let next = crate::support::solver::safeguarded_step(x, h, dh, 0.0, eq.hi);
        step = libm::fabsf(next - x);
        x = next;
    }
    let settled = step <= crate::inflow::TRACK_TOLERANCE * x;
    eq.solution(x, STEPS, status.with_if(Status::TRACKING, !settled))
}

/// (P1) on the windmill branch: the smallest positive root of h(ν) = ν²((ν + η)² + μ̄²) − 1
/// (the root reached from fast descent), with its derivatives. Where (P1) has one root it is
/// that root. h rises from −1 at ν = 0 to its first local maximum at
/// ν₁ = (−3η − sqrt(η² − 8μ̄²)) / 4 (when η < 0 and η² ≥ 8μ̄²); when h(ν₁) ≥ 0 the windmill
/// root is bracketed in (0, ν₁], else the only root is the helicopter one.
pub fn solve_windmill(eta: f32, mu_bar: f32) -> MomentumSolution {
    let (e, s_eta) = limits::eta(eta);
    let (mu, s_mu) = limits::mu_bar(mu_bar);
    if (s_eta | s_mu).is_unusable() {
        return MomentumSolution::UNUSABLE;
    }
    let c = mu * mu;
    let disc = e * e - 8.0 * c;
    let h = |nu: f32| {
        let w = nu + e;
        (nu * nu * (w * w + c) - 1.0, 2.0 * nu * (w * w + c) + 2.0 * nu * nu * w)
    };
    if e < 0.0 && disc >= 0.0 {
        let nu1 = 0.25 * (-3.0 * e - crate::support::math::sqrt(disc));
        if nu1 > 0.0 && h(nu1).0 >= 0.0 {
            let root = bracketed_newton(h, 0.5 * nu1, 0.0, nu1, MAX_ITERATIONS, TOLERANCE);
            let nu = root.x;
            let w = nu + e;
            let g_nu = 2.0 * nu * (c + w * w) + 2.0 * nu * nu * w;
            let (nu_eta, nu_mu) = if libm::fabsf(g_nu) > 1e-9 {
                (-(2.0 * nu * nu * w) / g_nu, -(2.0 * nu * nu * mu) / g_nu)
            } else {
                (0.0, 0.0)
            };
            let status = (s_eta | s_mu).with_if(Status::NOT_CONVERGED, !root.converged);
            return MomentumSolution { nu, nu_eta, nu_mu, iterations: root.iterations, status };
        }
    }
    solve(MassFlow::Plain, eta, mu_bar)
}

impl InflowSolution {
    /// A momentum-theory result (P1 or P13) in the same form, with no rings.
    pub fn from_momentum(m: MomentumSolution, eta: f32, mu_bar: f32) -> InflowSolution {
        if m.status.is_unusable() {
            return InflowSolution::unusable(0);
        }
        let mut s = InflowSolution::without_rings(
            limits::eta(eta).0,
            limits::mu_bar(mu_bar).0,
            m.nu,
            m.nu_eta,
            m.nu_mu,
            m.status,
        );
        s.iterations.momentum = m.iterations;
        s
    }
}
