//! The monitor's model strategy: which models a [`crate::Monitor`] accepts, and how it follows
//! their inflow roots from sample to sample at a fixed cost. Derived from the one model choice
//! [`Model`]: [`AnyTracker`] (the default) is `Model` with the RVM's payload replaced by its
//! tracker; [`RvmTracker`] takes the RVM only, so firmware that uses
//! [`crate::RvmMonitor`] links no comparison model.

use crate::inflow::models::{ConfiguredModel, Model};
use crate::inflow::params::RvmConfig;
use crate::inflow::rvm::RingVortexModel;
use crate::inflow::{CheckedPoint, InflowSolution, RootChoice};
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
    fn evaluate(&mut self, point: &CheckedPoint) -> Criteria<InflowSolution>;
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

    fn evaluate(&mut self, point: &CheckedPoint) -> Criteria<InflowSolution> {
        // Fixed cost: one tracked (P13) baseline at (η, μ̄) and one at (η, 0) for (M9), shared
        // by both ring counts (same constants), one ring step each.
        let (base, axial, offset) = self.models.warning.track_baseline(point, self.nu0, self.nu0_axial);
        let warning = self.models.warning.track(point, self.nu.warning, &base, &offset);
        let caution = self.models.caution.track(point, self.nu.caution, &base, &offset);
        (self.nu0, self.nu0_axial) = (base.nu, axial.nu);
        self.nu = Criteria { warning: warning.nu, caution: caution.nu };
        Criteria { warning, caution }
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

    fn evaluate(&mut self, point: &CheckedPoint) -> Criteria<InflowSolution> {
        if let Model::Rvm(t) = &mut self.model {
            return t.evaluate(point);
        }
        let s = self
            .model
            .solve_comparison(point, RootChoice::Near(self.prev_nu))
            .unwrap_or_else(InflowSolution::unusable_input);
        self.prev_nu = s.nu;
        Criteria { warning: s, caution: s }
    }
}
