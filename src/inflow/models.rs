//! The inflow models engineers use today, behind the same [`InflowModel`] interface as the
//! RVM (MODEL.md §7), so the heave-stability test, the boundary and the monitor work with any
//! of them: Johnson (2005), Leishman's polynomial, Young's piecewise model and Johnson (1980).
//! Leishman, Young and Johnson (1980) are axial-flight fits: inside their η range they are
//! used as published (Leishman and Young ignore μ̄); outside it, momentum theory (P1) —
//! the helicopter branch above the range, the windmill branch below it.

use crate::inflow::johnson2005::{zero_damping_points, V_XM, V_ZN, V_ZX};
use crate::inflow::momentum::{self, MassFlow, MomentumSolution};
use crate::inflow::params::{check, range, Field, ParamError, RvmConfig, RvmConstants};
use crate::inflow::rvm::RingVortexModel;
use crate::inflow::InflowModel;
use crate::inflow::{CheckedPoint, InflowSolution, RootChoice};

/// Momentum theory (P1) on the branch for η relative to a range [lo, hi]: helicopter above,
/// windmill below. Returns (ν, ν_η, ν_μ).
fn momentum_outside(eta: f32, mu: f32, lo: f32) -> (f32, f32, f32) {
    let m: MomentumSolution =
        if eta <= lo { momentum::solve_windmill(eta, mu) } else { momentum::solve(MassFlow::Plain, eta, mu) };
    (m.nu, m.nu_eta, m.nu_mu)
}

/// Cubic Hermite through (a, fa, da) and (b, fb, db) at x: (value, slope).
fn hermite(a: f32, fa: f32, da: f32, b: f32, fb: f32, db: f32, x: f32) -> (f32, f32) {
    let h = b - a;
    if libm::fabsf(h) < 1e-6 {
        return (fa, da);
    }
    let t = (x - a) / h;
    let (t2, t3) = (t * t, t * t * t);
    let v = (2.0 * t3 - 3.0 * t2 + 1.0) * fa
        + (t3 - 2.0 * t2 + t) * h * da
        + (-2.0 * t3 + 3.0 * t2) * fb
        + (t3 - t2) * h * db;
    let d = ((6.0 * t2 - 6.0 * t) * fa
        + (3.0 * t2 - 4.0 * t + 1.0) * h * da
        + (-6.0 * t2 + 6.0 * t) * fb
        + (3.0 * t2 - 2.0 * t) * h * db)
        / h;
    (v, d)
}

/// Leishman's empirical curve for −2 ≤ η ≤ 0 (MODEL.md §7):
/// ν = κ + k1 η + k2 η² + k3 η³ + k4 η⁴, k1..k4 = −1.125, −1.372, −1.718, −0.655.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Leishman {
    /// κ: 1.15 in Leishman (induced-power factor), 1.0 for a pure shape comparison.
    pub kappa: f32,
}

/// Leishman's coefficients k1..k4.
pub const LEISHMAN_K: [f32; 4] = [-1.125, -1.372, -1.718, -0.655];

impl InflowModel for Leishman {
    fn solve_checked(&self, p: &CheckedPoint, _: RootChoice) -> InflowSolution {
        let (eta, mu, s) = (p.eta(), p.mu_bar(), p.status());
        let (nu, de, dm) = if (-2.0..=0.0).contains(&eta) {
            let [k1, k2, k3, k4] = LEISHMAN_K;
            let nu = self.kappa + eta * (k1 + eta * (k2 + eta * (k3 + eta * k4)));
            (nu, k1 + eta * (2.0 * k2 + eta * (3.0 * k3 + eta * 4.0 * k4)), 0.0)
        } else {
            momentum_outside(eta, mu, -2.0)
        };
        InflowSolution::without_rings(eta, mu, nu, de, dm, s)
    }
}

/// Young (1978), as usually quoted (MODEL.md §7): ν = 1 − η for −1.5 ≤ η ≤ 0,
/// ν = 7 + 3η for −2 ≤ η < −1.5.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Young;

impl InflowModel for Young {
    fn solve_checked(&self, p: &CheckedPoint, _: RootChoice) -> InflowSolution {
        let (eta, mu, s) = (p.eta(), p.mu_bar(), p.status());
        let (nu, de, dm) = if (-1.5..=0.0).contains(&eta) {
            (1.0 - eta, -1.0, 0.0)
        } else if (-2.0..-1.5).contains(&eta) {
            (7.0 + 3.0 * eta, 3.0, 0.0)
        } else {
            momentum_outside(eta, mu, -2.0)
        };
        InflowSolution::without_rings(eta, mu, nu, de, dm, s)
    }
}

/// Johnson (1980, Helicopter Theory): ν = η (0.373 η² + 0.598 μ̄² − 1.991) for −2 < η < −1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Johnson1980;

impl InflowModel for Johnson1980 {
    fn solve_checked(&self, p: &CheckedPoint, _: RootChoice) -> InflowSolution {
        let (eta, mu, s) = (p.eta(), p.mu_bar(), p.status());
        let (nu, de, dm) = if eta > -2.0 && eta < -1.0 {
            let m2 = mu * mu;
            (eta * (0.373 * eta * eta + 0.598 * m2 - 1.991), 1.119 * eta * eta + 0.598 * m2 - 1.991, 1.196 * mu * eta)
        } else {
            momentum_outside(eta, mu, -2.0)
        };
        InflowSolution::without_rings(eta, mu, nu, de, dm, s)
    }
}

/// Johnson (2005), NASA TP-2005-213477 (MODEL.md §7): a baseline (momentum theory joined
/// across the descent range by a cubic) plus a VRS increment Δ(V_z + v) that creates the
/// zero-damping points N' and X'; v = κ (v_base + f Δ).
///
/// All velocities are over V_h (V_z = η, V_x = μ̄). Choices where the report leaves room (two
/// public implementations differ): every join matches value and slope (C¹) — the baseline
/// cubic between B' and A', the increment at D', N', X', E'; the increment at N' and X' is the
/// axial one, ((V_z + v)_N − (V_zN + v_base(0, V_zN))) and likewise at X, scaled by
/// g = (1 − (μ̄/V_xM)⁶)^½. ν_μ is a central difference in μ̄ (h = 1e-3).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Johnson2005 {
    /// κ, induced-power factor (1 by default).
    pub kappa: f32,
    /// f, scale of the VRS increment (1 by default; 0 gives the baseline alone).
    pub f: f32,
}

/// Baseline joins of Johnson (2005), Table 4: V_zA, V_zB, V_xC (over V_h).
pub const J05_V_ZA: f32 = -1.5;
/// See [`J05_V_ZA`].
pub const J05_V_ZB: f32 = -2.1;
/// See [`J05_V_ZA`].
pub const J05_V_XC: f32 = 0.75;
/// Increment joins V_zD, V_zE.
pub const J05_V_ZD: f32 = -0.2;
/// See [`J05_V_ZD`].
pub const J05_V_ZE: f32 = -2.0;
/// Total flow (V_z + v) at the zero-damping points N and X.
pub const J05_FLOW_N: f32 = 0.85;
/// See [`J05_FLOW_N`].
pub const J05_FLOW_X: f32 = 1.25;

impl Johnson2005 {
    /// κ = f = 1.
    pub const DEFAULT: Johnson2005 = Johnson2005 { kappa: 1.0, f: 1.0 };

    /// Baseline joins (A', B') at μ̄: A' = V_zA + 0.2 (μ̄/V_xC)², B' likewise, and for
    /// μ̄/V_xC > 0.5, B' += 0.7 (A' − B') (2 μ̄/V_xC − 1)³.
    pub fn baseline_joins(mu: f32) -> (f32, f32) {
        let q = mu / J05_V_XC;
        let a = J05_V_ZA + 0.2 * q * q;
        let mut b = J05_V_ZB + 0.2 * q * q;
        if q > 0.5 {
            let r = 2.0 * q - 1.0;
            b += 0.7 * (a - b) * r * r * r;
        }
        (a, b)
    }

    /// The baseline v_base and dv_base/dη at (η, μ̄).
    pub fn baseline(eta: f32, mu: f32) -> (f32, f32) {
        if eta >= 0.0 || mu >= J05_V_XC {
            let m = momentum::solve(MassFlow::Plain, eta, mu);
            return (m.nu, m.nu_eta);
        }
        let (a, b) = Johnson2005::baseline_joins(mu);
        if eta > a {
            let m = momentum::solve(MassFlow::Plain, eta, mu);
            (m.nu, m.nu_eta)
        } else if eta < b {
            let m = momentum::solve_windmill(eta, mu);
            (m.nu, m.nu_eta)
        } else {
            let ma = momentum::solve(MassFlow::Plain, a, mu);
            let mb = momentum::solve_windmill(b, mu);
            hermite(b, mb.nu, mb.nu_eta, a, ma.nu, ma.nu_eta, eta)
        }
    }

    /// The VRS increment Δ(V_z + v) and its η-slope at (η, μ̄) (zero outside E' < η < D').
    pub fn increment(eta: f32, mu: f32) -> (f32, f32) {
        let Some((n, x)) = zero_damping_points(mu) else { return (0.0, 0.0) };
        let (d, e) = (J05_V_ZD, J05_V_ZE + (x - V_ZX));
        if eta >= d || eta <= e || eta >= 0.0 {
            return (0.0, 0.0);
        }
        let q = mu / V_XM;
        let q2 = q * q;
        let g = crate::support::math::sqrt((1.0 - q2 * q2 * q2).max(0.0));
        let amp_n = g * (J05_FLOW_N - (V_ZN + Johnson2005::baseline(V_ZN, 0.0).0));
        let amp_x = g * (J05_FLOW_X - (V_ZX + Johnson2005::baseline(V_ZX, 0.0).0));
        let slope_n = -(1.0 + Johnson2005::baseline(n, mu).1);
        let slope_x = -(1.0 + Johnson2005::baseline(x, mu).1);
        if eta >= n {
            hermite(n, amp_n, slope_n, d, 0.0, 0.0, eta)
        } else if eta >= x {
            hermite(x, amp_x, slope_x, n, amp_n, slope_n, eta)
        } else {
            hermite(e, 0.0, 0.0, x, amp_x, slope_x, eta)
        }
    }

    /// v and dv/dη at (η, μ̄): κ (v_base + f Δ).
    pub fn value(&self, eta: f32, mu: f32) -> (f32, f32) {
        let (vb, db) = Johnson2005::baseline(eta, mu);
        let (dv, dd) = Johnson2005::increment(eta, mu);
        (self.kappa * (vb + self.f * dv), self.kappa * (db + self.f * dd))
    }
}

impl InflowModel for Johnson2005 {
    fn solve_checked(&self, p: &CheckedPoint, _: RootChoice) -> InflowSolution {
        let (eta, mu, s) = (p.eta(), p.mu_bar(), p.status());
        let (nu, de) = self.value(eta, mu);
        let h = 1e-3;
        let dm = if mu > h { (self.value(eta, mu + h).0 - self.value(eta, mu - h).0) / (2.0 * h) } else { 0.0 };
        InflowSolution::without_rings(eta, mu, nu, de, dm, s)
    }
}

/// The one model choice: every inflow model the crate has, as one enum (MODEL.md §3, §7).
///
/// `R` is what the RVM variant carries, so one enum serves every stage: in a configuration,
/// the RVM's constants (`Model`, the default); configured for one ring count, a validated
/// [`RingVortexModel`] ([`ConfiguredModel`], an [`InflowModel`]); inside the monitor, its
/// N = 2 / N = 3 tracker. The comparison variants are plain data in every stage.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Model<R = RvmConstants> {
    /// The ring vortex model (M3).
    Rvm(R),
    /// Momentum theory (P1), helicopter branch.
    MomentumTheory,
    /// The augmented equation (P13).
    Augmented,
    /// Johnson (2005).
    Johnson2005(Johnson2005),
    /// Leishman's polynomial.
    Leishman(Leishman),
    /// Young's piecewise model.
    Young,
    /// Johnson (1980).
    Johnson1980,
}

/// A [`Model`] configured for one ring count: what the boundary search and the studies solve.
pub type ConfiguredModel = Model<RingVortexModel>;

impl Model {
    /// Every model with its published or calibrated parameters, in the order the comparison
    /// studies list them: momentum theory, (P13), the RVM with the paper's then the calibrated
    /// constants, Johnson (2005) with κ = f = 1, Leishman with κ = 1.15 (his induced-power
    /// factor, MODEL.md §7), Young, Johnson (1980).
    pub const ALL: [Model; 8] = [
        Model::MomentumTheory,
        Model::Augmented,
        Model::Rvm(RvmConstants::PAPER),
        Model::Rvm(RvmConstants::CALIBRATED),
        Model::Johnson2005(Johnson2005::DEFAULT),
        Model::Leishman(Leishman { kappa: 1.15 }),
        Model::Young,
        Model::Johnson1980,
    ];

    /// Validates the parameters and configures the model for `rings` rings (RVM only) on a
    /// rotor of `blades` blades.
    pub fn configure(self, rings: u8, blades: u8) -> Result<ConfiguredModel, ParamError> {
        self.try_map_rvm(|constants| RingVortexModel::new(RvmConfig { constants, rings, blades }))
    }
}

impl<R> Model<R> {
    /// The same model with the RVM's payload replaced by `f`'s result, after
    /// [`Model::validate`].
    pub fn try_map_rvm<S, E: From<ParamError>>(self, f: impl FnOnce(R) -> Result<S, E>) -> Result<Model<S>, E> {
        self.validate()?;
        Ok(match self {
            Model::Rvm(r) => Model::Rvm(f(r)?),
            Model::MomentumTheory => Model::MomentumTheory,
            Model::Augmented => Model::Augmented,
            Model::Johnson2005(m) => Model::Johnson2005(m),
            Model::Leishman(m) => Model::Leishman(m),
            Model::Young => Model::Young,
            Model::Johnson1980 => Model::Johnson1980,
        })
    }

    /// Checks a comparison model's parameters: κ in [`range::KAPPA`], f in
    /// [`range::INCREMENT_SCALE`] (the RVM's constants are checked with its ring count and
    /// blades, by [`Model::configure`]).
    pub fn validate(&self) -> Result<(), ParamError> {
        match self {
            Model::Johnson2005(m) => {
                check(Field::Kappa, m.kappa, range::KAPPA)?;
                check(Field::IncrementScale, m.f, range::INCREMENT_SCALE).map(|_| ())
            }
            Model::Leishman(m) => check(Field::Kappa, m.kappa, range::KAPPA).map(|_| ()),
            _ => Ok(()),
        }
    }

    /// The RVM's payload, None for a comparison model.
    pub fn rvm(&self) -> Option<&R> {
        match self {
            Model::Rvm(r) => Some(r),
            _ => None,
        }
    }

    /// A comparison model's solution (None for the RVM, whose payload solves itself).
    pub fn solve_comparison(&self, p: &CheckedPoint, c: RootChoice) -> Option<InflowSolution> {
        Some(match self {
            Model::Rvm(_) => return None,
            Model::MomentumTheory => MomentumModel(MassFlow::Plain).solve_checked(p, c),
            Model::Augmented => MomentumModel(MassFlow::Augmented).solve_checked(p, c),
            Model::Johnson2005(m) => m.solve_checked(p, c),
            Model::Leishman(m) => m.solve_checked(p, c),
            Model::Young => Young.solve_checked(p, c),
            Model::Johnson1980 => Johnson1980.solve_checked(p, c),
        })
    }
}

impl InflowModel for ConfiguredModel {
    fn solve_checked(&self, p: &CheckedPoint, c: RootChoice) -> InflowSolution {
        match self {
            Model::Rvm(m) => m.solve_checked(p, c),
            other => other.solve_comparison(p, c).unwrap_or_else(InflowSolution::unusable_input),
        }
    }

    fn ring_count(&self) -> u8 {
        self.rvm().map_or(0, |m| m.config().rings)
    }
}

/// Momentum theory (P1) or the augmented equation (P13) as an [`InflowModel`] (no rings).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct MomentumModel(pub MassFlow);

impl InflowModel for MomentumModel {
    fn solve_checked(&self, point: &CheckedPoint, _choice: RootChoice) -> InflowSolution {
        // C_T does not enter momentum theory; it is checked like every input.
        let m = momentum::solve_checked(self.0, point.eta(), point.mu_bar());
        let mut s = InflowSolution::without_rings(
            point.eta(),
            point.mu_bar(),
            m.nu,
            m.nu_eta,
            m.nu_mu,
            m.status | point.status(),
        );
        s.iterations.momentum = m.iterations;
        s
    }
}
