//! The monitor's model strategy: which models a [`crate::Monitor`] accepts, and how it follows
//! their inflow roots from sample to sample at a fixed cost. Derived from the one model choice
//! [`Model`]: [`AnyTracker`] (the default) is `Model` with the RVM's payload replaced by its
//! tracker; [`RvmTracker`] takes the RVM only, so firmware that uses
//! [`crate::RvmMonitor`] links no comparison model.

use crate::inflow::models::{ConfiguredModel, Model};
use crate::inflow::momentum::{self, MomentumSolution};
use crate::inflow::params::RvmConfig;
use crate::inflow::rvm::{PartialSum, RingVortexModel};
use crate::inflow::{CheckedPoint, InflowSolution, InflowState, RootChoice};
use crate::monitor::config::ConfigError;
use crate::monitor::outputs::Criteria;
use crate::stability::boundary::RegionTable;

/// Builds the per-threshold inflow state once, then gives the Warning and Caution solutions
/// at each valid sample.
pub trait Tracker: Clone + core::fmt::Debug + Sized {
    /// Validates `model` for a rotor with `blades` blades and builds the tracker.
    fn new(model: &Model, blades: u8) -> Result<Self, ConfigError>;
    /// The Warning and Caution boundary tables of its models at C_T = `ct` (σa = solidity ×
    /// lift slope): the boundary search, at configuration.
    fn boundaries(&self, sigma_a: f32, ct: f32) -> Result<Criteria<RegionTable>, ConfigError>;
    /// The Warning and Caution solutions at `point` (a comparison model gives its one
    /// solution for both).
    fn evaluate(&mut self, point: &CheckedPoint) -> Criteria<InflowState>;
}

/// The RVM with N = 2 (Warning) and N = 3 (Caution) rings on the fixed-cost path: the tracked
/// (P13) baselines at (η, μ̄) and (η, 0) ([`RingVortexModel::track_baseline`]) and one tracked
/// ring step per ring count ([`RingVortexModel::track`]) per sample, each continued from the
/// previous sample's root.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RvmTracker {
    models: Criteria<RingVortexModel>,
    nu0: f32,
    nu0_axial: f32,
    nu: Criteria<f32>,
}

impl Tracker for RvmTracker {
    fn new(model: &Model, blades: u8) -> Result<Self, ConfigError> {
        let Model::Rvm(constants) = *model else {
            return Err(ConfigError::ModelNotSupported);
        };
        let warning = RingVortexModel::new(RvmConfig { constants, rings: 2, blades })?;
        let models = Criteria { warning, caution: warning.with_rings(3)? };
        let nan = Criteria { warning: f32::NAN, caution: f32::NAN };
        Ok(RvmTracker { models, nu0: f32::NAN, nu0_axial: f32::NAN, nu: nan })
    }

    fn boundaries(&self, sigma_a: f32, ct: f32) -> Result<Criteria<RegionTable>, ConfigError> {
        let warning = RegionTable::compute(&self.models.warning, sigma_a, ct);
        let mut caution = RegionTable::compute(&self.models.caution, sigma_a, ct);
        caution.enclose(&warning);
        Ok(Criteria { warning, caution })
    }

    fn evaluate(&mut self, point: &CheckedPoint) -> Criteria<InflowState> {
        // Fixed cost: one tracked (P13) baseline at (η, μ̄) and one at (η, 0) for (M9), shared
        // by both ring counts (same constants), one ring step each.
        let (base, axial, offset) = self.models.warning.track_baseline(point, self.nu0, self.nu0_axial);
        let warning = self.models.warning.track(point, self.nu.warning, &base, &offset);
        let caution = self.models.caution.track(point, self.nu.caution, &base, &offset);
        (self.nu0, self.nu0_axial) = (base.nu, axial.nu);
        self.nu = Criteria { warning: warning.nu, caution: caution.nu };
        Criteria { warning: warning.state(), caution: caution.state() }
    }
}

/// Any [`Model`]: the RVM as [`RvmTracker`], or a comparison model solved in full at each
/// sample, continued from its previous root.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct AnyTracker {
    model: Model<RvmTracker>,
    prev_nu: f32,
}

impl Tracker for AnyTracker {
    fn new(model: &Model, blades: u8) -> Result<Self, ConfigError> {
        let model = if model.rvm().is_some() {
            Model::Rvm(RvmTracker::new(model, blades)?)
        } else {
            model.try_map_rvm(|_| Err(ConfigError::ModelNotSupported))?
        };
        Ok(AnyTracker { model, prev_nu: f32::NAN })
    }

    fn boundaries(&self, sigma_a: f32, ct: f32) -> Result<Criteria<RegionTable>, ConfigError> {
        if let Model::Rvm(t) = &self.model {
            return t.boundaries(sigma_a, ct);
        }
        // A comparison model: its one region as the Warning table.
        let configured: ConfiguredModel = self.model.try_map_rvm(|_| Err(ConfigError::ModelNotSupported))?;
        Ok(Criteria { warning: RegionTable::compute(&configured, sigma_a, ct), caution: RegionTable::EMPTY })
    }

    fn evaluate(&mut self, point: &CheckedPoint) -> Criteria<InflowState> {
        if let Model::Rvm(t) = &mut self.model {
            return t.evaluate(point);
        }
        let s = self
            .model
            .solve_comparison(point, RootChoice::Near(self.prev_nu))
            .unwrap_or_else(InflowSolution::unusable_input);
        self.prev_nu = s.nu;
        Criteria { warning: s.state(), caution: s.state() }
    }
}

/// Steps of [`CyclicTracker`]'s cycle: (ring count, ring) whose k_ring the step looks up.
/// The Caution count's three rings, then the Warning count's two; a count's Newton step
/// completes at its last ring.
const CYCLE: [(u8, usize); 5] = [(3, 1), (3, 2), (3, 3), (2, 1), (2, 2)];

/// What a completed step leaves for the criteria until the next completes.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
struct Completed {
    nu: f32,
    nu_eta: f32,
    nu_mu: f32,
    status: crate::Status,
}

/// The RVM with N = 2 and N = 3 on a five-sample cycle (issue #15's 3 000-instruction update):
/// every sample does the same work — one (P13) Newton step (the baseline at (η, μ̄) and the
/// axial one at (η, 0) by turns), one ring's k_ring lookup added to the sum of the step in
/// progress, and one evaluation of that step — at the point frozen at the cycle's first sample.
/// The N = 3 step completes at the third sample, the N = 2 step at the fifth
/// ([`RingVortexModel::add_ring`], [`RingVortexModel::finish_step`]).
///
/// The cost: the criteria (ν, ν_η, Z_w) are those of the last completed step, at a point up to
/// nine samples old (0.18 s at 50 Hz), and each count takes one Newton step per cycle, so they
/// settle five times slower than with [`RvmTracker`] (flagged [`crate::Status::TRACKING`] until
/// then); before a count's first step completes its criteria are the (P13) baseline's, flagged
/// the same. The verdict and the margins do not depend on the tracker: they come from the
/// boundary tables at the current sample.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CyclicTracker {
    /// The N = 2 model (N = 3 is the same with three rings).
    model: RingVortexModel,
    phase: u8,
    /// The point of the cycle (frozen at its first sample).
    point: CheckedPoint,
    base: MomentumSolution,
    axial: MomentumSolution,
    /// Start of the step in progress and its ring sum so far.
    x: f32,
    acc: PartialSum,
    /// The last completed steps (their ν is where the next step of that count starts).
    done: Criteria<Completed>,
    /// η and μ̄ of the completed steps' points.
    done_at: (f32, f32),
}

impl Tracker for CyclicTracker {
    fn new(model: &Model, blades: u8) -> Result<Self, ConfigError> {
        let Model::Rvm(constants) = *model else {
            return Err(ConfigError::ModelNotSupported);
        };
        let warning = RingVortexModel::new(RvmConfig { constants, rings: 2, blades })?;
        warning.with_rings(3)?;
        let none = Completed { nu: f32::NAN, nu_eta: f32::NAN, nu_mu: f32::NAN, status: crate::Status::TRACKING };
        Ok(CyclicTracker {
            model: warning,
            phase: 0,
            point: CheckedPoint::HOVER,
            base: MomentumSolution::UNUSABLE,
            axial: MomentumSolution::UNUSABLE,
            x: f32::NAN,
            acc: PartialSum::default(),
            done: Criteria { warning: none, caution: none },
            done_at: (f32::NAN, f32::NAN),
        })
    }

    fn boundaries(&self, sigma_a: f32, ct: f32) -> Result<Criteria<RegionTable>, ConfigError> {
        let warning = RegionTable::compute(&self.model, sigma_a, ct);
        let mut caution = RegionTable::compute(&self.model.with_rings(3)?, sigma_a, ct);
        caution.enclose(&warning);
        Ok(Criteria { warning, caution })
    }

    fn evaluate(&mut self, point: &CheckedPoint) -> Criteria<InflowState> {
        // The same work at every sample: a (P13) step, the ring spacing, a step start, one
        // ring, one step evaluation; only which of them is kept depends on the phase.
        let phase = usize::from(self.phase) % CYCLE.len();
        if phase == 0 {
            self.point = *point;
        }
        let p = self.point;
        let spacing = self.model.spacing(p.ct());
        // One (P13) step: the baseline at (η, μ̄) on even samples, the axial one on odd.
        let aug = momentum::MassFlow::Augmented;
        let even = phase.is_multiple_of(2);
        let (prev, mu) = if even { (self.base.nu, p.mu_bar()) } else { (self.axial.nu, 0.0) };
        let stepped = momentum::track_checked::<1>(aug, p.eta(), mu, prev);
        if even {
            self.base = stepped;
        } else {
            self.axial = stepped;
        }
        let offset = self.model.strength_offset(&self.base, &self.axial);
        let base = MomentumSolution { status: self.base.status | self.axial.status, ..self.base };
        let (rings, m) = CYCLE.get(phase).copied().unwrap_or((2, 1));
        let caution = rings == 3;
        let done = if caution { self.done.caution } else { self.done.warning };
        let start = core::hint::black_box(self.model.step_start(rings, done.nu, &base, &offset));
        if m == 1 {
            self.x = start;
            self.acc = PartialSum::default();
        }
        self.model.add_ring(&mut self.acc, m, self.x, &p, spacing);
        let s = core::hint::black_box(self.model.finish_step(rings, self.x, &self.acc, &p, &base, &offset));
        if usize::from(rings) == m {
            let c = Completed { nu: s.nu, nu_eta: s.nu_eta, nu_mu: s.nu_mu, status: s.status };
            if caution {
                self.done.caution = c;
            } else {
                self.done.warning = c;
            }
            self.done_at = (p.eta(), p.mu_bar());
        }
        self.phase = ((phase + 1) % CYCLE.len()) as u8;
        // The criteria: the completed steps', or the baseline's before the first.
        let solution = |c: &Completed| {
            if c.nu.is_finite() {
                let (eta, mu_bar) = self.done_at;
                InflowState { eta, mu_bar, nu: c.nu, nu_eta: c.nu_eta, nu_mu: c.nu_mu, status: c.status }
            } else {
                let b = &self.base;
                let status = b.status.with(crate::Status::TRACKING) | point.status();
                InflowState {
                    eta: point.eta(),
                    mu_bar: point.mu_bar(),
                    nu: b.nu,
                    nu_eta: b.nu_eta,
                    nu_mu: b.nu_mu,
                    status,
                }
            }
        };
        Criteria { warning: solution(&self.done.warning), caution: solution(&self.done.caution) }
    }
}
