//! One interface for every inflow model: anything that gives ν, ν_η and ν_μ at a flight point
//! can drive the heave-stability test ([`crate::stability`]) and the VRS boundary.

use crate::momentum::{self, MassFlow, MomentumSolution};
use crate::rvm::{FlightPoint, InflowSolution, RingVortexModel, RootChoice};

/// A steady inflow model: ν(η, μ̄, C_T) with its derivatives (MODEL.md §2–3).
pub trait InflowModel {
    /// Solves at `point`; `choice` picks the branch where the model has several roots.
    fn solve(&self, point: FlightPoint, choice: RootChoice) -> InflowSolution;
}

impl InflowModel for RingVortexModel {
    fn solve(&self, point: FlightPoint, choice: RootChoice) -> InflowSolution {
        RingVortexModel::solve(self, point, choice)
    }
}

/// Momentum theory (P1) or the augmented equation (P13) as an [`InflowModel`] (no rings).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct MomentumModel(pub MassFlow);

impl InflowModel for MomentumModel {
    fn solve(&self, point: FlightPoint, _choice: RootChoice) -> InflowSolution {
        // C_T does not enter momentum theory; it is still checked like every input.
        let (_, s_ct) = crate::limits::ct(point.ct);
        let m = if s_ct.is_unusable() {
            MomentumSolution::UNUSABLE
        } else {
            momentum::solve(self.0, point.eta, point.mu_bar)
        };
        let mut s = InflowSolution::from_momentum(m, point.eta, point.mu_bar);
        if !s.status.is_unusable() {
            s.status |= s_ct;
        }
        s
    }
}
