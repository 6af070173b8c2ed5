//! # Inflow models: the induced velocity at the disk (MODEL.md §2–3, §7)
//!
//! This layer turns a flight condition into the mean induced velocity ν = V_i / V_h and its
//! slopes ν_η, ν_μ, which the stability layer needs. Every model answers through one
//! interface, [`InflowModel`], with one result type, [`InflowSolution`], at one input type,
//! [`FlightPoint`]; [`RootChoice`] says which root to return where a model has several.
//!
//! - [`momentum`]: momentum theory (P1), (P3)–(P5) and the augmented equation (P13).
//! - [`rings`]: the rings' positions (M1) with the mean-age sweep (M10), (P6), (P7), and
//!   k_ring with the core (M5), from table T1.
//! - [`params`]: the RVM's constants and configuration, validated once, with typed errors.
//! - [`rvm`]: the ring vortex model, the self-consistent ν of (M3) with the strength (M9),
//!   solved by a bounded, bracketed Newton iteration, and the fixed-cost tracking step.
//! - `models` (feature `comparison-models`): the models we compare with (momentum theory,
//!   (P13), Johnson 2005 via `johnson2005`, Leishman, Young, Johnson 1980) behind the same
//!   interface.
//!
//! Contract: every evaluation takes any `f32` and returns a value; non-finite inputs give NaN
//! outputs flagged [`crate::Status::INPUT_NOT_FINITE`], out-of-range inputs are clamped and
//! flagged. The shared types live here, so the models depend on this module and not on each
//! other.

pub mod johnson2005;
#[cfg(feature = "comparison-models")]
pub mod models;
pub mod momentum;
pub mod params;
pub mod rings;
pub mod rvm;

use crate::support::limits;
use crate::Status;

/// Most rings the model carries (the capacity of every ring array).
pub const MAX_RINGS: usize = 4;

/// Relative step below which a tracking solver ([`rvm::RingVortexModel::track`],
/// [`momentum::track`]) counts as settled: half the worst interpolation error of table T1
/// (2.1e-4), so a settled tracked ν is as good as the table allows.
pub const TRACK_TOLERANCE: f32 = 1.0e-4;

/// An operating point: η = V_z / V_h (climb positive), μ̄ = V_x / V_h, C_T.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FlightPoint {
    /// η = V_z / V_h, positive in climb.
    pub eta: f32,
    /// μ̄ = V_x / V_h (only |μ̄| matters).
    pub mu_bar: f32,
    /// Thrust coefficient T / (ρ A (Ω R)²); sets the ring spacing (M1).
    pub ct: f32,
}

impl FlightPoint {
    /// Checks the point once against [`crate::support::limits`]: η clamped to
    /// [`limits::ETA_MIN`], [`limits::ETA_MAX`], |μ̄| to [0, [`limits::MU_BAR_MAX`]], C_T to
    /// [`limits::CT_MIN`], [`limits::CT_MAX`], each clamp flagged
    /// [`Status::INPUT_CLAMPED`]; a non-finite value gives `Err` with
    /// [`Status::INPUT_NOT_FINITE`].
    pub fn check(self) -> Result<CheckedPoint, Status> {
        let (eta, s_eta) = limits::eta(self.eta);
        let (mu_bar, s_mu) = limits::mu_bar(self.mu_bar);
        let (ct, s_ct) = limits::ct(self.ct);
        let status = s_eta | s_mu | s_ct;
        if status.is_unusable() {
            Err(status)
        } else {
            Ok(CheckedPoint { eta, mu_bar, ct, status })
        }
    }
}

/// A [`FlightPoint`] checked once ([`FlightPoint::check`], the only way to build one): finite
/// and inside the accepted ranges, with the flags of what was clamped. The models take it and
/// do not check again.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CheckedPoint {
    eta: f32,
    mu_bar: f32,
    ct: f32,
    status: Status,
}

impl CheckedPoint {
    /// Hover at the smallest C_T accepted (a placeholder before the first real point).
    pub const HOVER: CheckedPoint = CheckedPoint { eta: 0.0, mu_bar: 0.0, ct: limits::CT_MIN, status: Status::OK };

    /// η = V_z / V_h, as used.
    pub fn eta(&self) -> f32 {
        self.eta
    }
    /// |μ̄| = |V_x| / V_h, as used.
    pub fn mu_bar(&self) -> f32 {
        self.mu_bar
    }
    /// C_T, as used.
    pub fn ct(&self) -> f32 {
        self.ct
    }
    /// [`Status::INPUT_CLAMPED`] when the check clamped a value, else [`Status::OK`].
    pub fn status(&self) -> Status {
        self.status
    }
}

/// Which root of (M3) to return where there are several.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum RootChoice {
    /// The largest root: the branch continuous with hover (stateless use).
    HoverSide,
    /// The root nearest this ν (a monitor with state passes its previous root, to stay on
    /// the branch it is on). A non-finite ν — no previous root yet — means `HoverSide`.
    Near(f32),
    /// The stable root nearest this ν: of the roots where F of (M3) rises (the equilibria
    /// the inflow returns to; a root where F falls, the middle one of three, repels it), the
    /// nearest. A rotor's inflow continued from its state at this ν: on the branch it is on,
    /// and past the fold where that branch ends, the remaining stable root. A non-finite ν
    /// means `HoverSide`. Models with one root treat it as `Near`.
    StableNear(f32),
}

/// One ring of the solution.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Ring {
    /// In-plane offset of the ring centre, x / R (swept aft).
    pub x: f32,
    /// Axial offset, z / R, positive below the disk.
    pub z: f32,
    /// k_ring(x, z) of (M2).
    pub k_ring: f32,
}

/// Work done by the solvers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Iterations {
    /// Newton steps of the (P13) solver.
    pub momentum: u8,
    /// Newton steps of the ring equation (M3).
    pub rings: u8,
    /// Whether the uniqueness scan ran (uniqueness not proven by the slope bound).
    pub scanned: bool,
}

/// The result of one evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct InflowSolution {
    /// η used (after clamping).
    pub eta: f32,
    /// |μ̄| used (after clamping).
    pub mu_bar: f32,
    /// ν = V_i / V_h, total mean induced velocity (M3).
    pub nu: f32,
    /// ν0 from (P13), the baseline without rings.
    pub nu0: f32,
    /// Γ / (R V_h) of every ring, (P8) with (M9): k_Γ (ν + δ); 0 without rings.
    pub strength: f32,
    /// η + ν, total normalised flow through the disk (positive down).
    pub eta_plus_nu: f32,
    /// ∂ν/∂η at fixed μ̄ and C_T.
    pub nu_eta: f32,
    /// ∂ν/∂μ̄ at fixed η and C_T.
    pub nu_mu: f32,
    /// The rings, youngest first; entries past `ring_count` are zero.
    pub rings: [Ring; MAX_RINGS],
    /// Number of rings N.
    pub ring_count: u8,
    /// Solver work.
    pub iterations: Iterations,
    /// Flags.
    pub status: Status,
}

impl InflowSolution {
    /// A solution of a model without rings: η and μ̄ as used, ν and its derivatives, flags.
    pub fn without_rings(eta: f32, mu_bar: f32, nu: f32, nu_eta: f32, nu_mu: f32, status: Status) -> InflowSolution {
        InflowSolution {
            eta,
            mu_bar,
            nu,
            nu0: nu,
            strength: 0.0,
            eta_plus_nu: eta + nu,
            nu_eta,
            nu_mu,
            rings: [Ring::default(); MAX_RINGS],
            ring_count: 0,
            iterations: Iterations::default(),
            status,
        }
    }

    /// The result for unusable (non-finite) inputs: NaN values flagged `INPUT_NOT_FINITE`.
    pub fn unusable_input() -> InflowSolution {
        InflowSolution::unusable(0)
    }

    pub(crate) fn unusable(ring_count: u8) -> InflowSolution {
        InflowSolution {
            eta: f32::NAN,
            mu_bar: f32::NAN,
            nu: f32::NAN,
            nu0: f32::NAN,
            strength: f32::NAN,
            eta_plus_nu: f32::NAN,
            nu_eta: f32::NAN,
            nu_mu: f32::NAN,
            rings: [Ring::default(); MAX_RINGS],
            ring_count,
            iterations: Iterations::default(),
            status: Status::INPUT_NOT_FINITE,
        }
    }
}

/// The part of an [`InflowSolution`] the heave derivative (M7) and the monitor's criteria use.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct InflowState {
    /// η used.
    pub eta: f32,
    /// |μ̄| used.
    pub mu_bar: f32,
    /// ν.
    pub nu: f32,
    /// ∂ν/∂η.
    pub nu_eta: f32,
    /// ∂ν/∂μ̄.
    pub nu_mu: f32,
    /// Flags.
    pub status: Status,
}

impl InflowSolution {
    /// The part the heave derivative and the criteria use.
    pub fn state(&self) -> InflowState {
        InflowState {
            eta: self.eta,
            mu_bar: self.mu_bar,
            nu: self.nu,
            nu_eta: self.nu_eta,
            nu_mu: self.nu_mu,
            status: self.status,
        }
    }
}

/// A steady inflow model: ν(η, μ̄, C_T) with its derivatives (MODEL.md §2–3).
pub trait InflowModel {
    /// Solves at a checked point; `choice` picks the branch where the model has several roots.
    fn solve_checked(&self, point: &CheckedPoint, choice: RootChoice) -> InflowSolution;

    /// Rings the model carries (0 for a model without rings).
    fn ring_count(&self) -> u8 {
        0
    }

    /// Checks `point` ([`FlightPoint::check`]) and solves; a non-finite input gives NaN
    /// outputs flagged [`Status::INPUT_NOT_FINITE`].
    fn solve(&self, point: FlightPoint, choice: RootChoice) -> InflowSolution {
        match point.check() {
            Ok(p) => self.solve_checked(&p, choice),
            Err(_) => InflowSolution::unusable(self.ring_count()),
        }
    }
}
