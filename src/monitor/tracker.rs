//! How the monitor follows the inflow roots from sample to sample at a fixed cost: the RVM's
//! Warning (N = 2) and Caution (N = 3) roots of (M3), one safeguarded Newton step per ring count
//! per tracking cycle, continued from the previous root ([`RvmTracker`]), on the schedule the
//! configuration chooses ([`Tracking`]); with the `comparison-models` feature, a comparison
//! model solved in full at each sample instead.

use crate::inflow::momentum::{self, MomentumSolution};
use crate::inflow::params::{RvmConfig, RvmConstants};
use crate::inflow::rvm::{PartialSum, RingVortexModel, StepGuard};
use crate::inflow::{CheckedPoint, InflowState};
use crate::monitor::config::ConfigError;
use crate::monitor::outputs::Criteria;
use crate::Status;

/// When the monitor advances the inflow criteria (ν, ν_η, Z_w); the verdict and the margins
/// come from the boundary tables at every sample whatever the choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Tracking {
    /// The tracking cycle spread over five samples (one k_ring lookup each): the budgeted
    /// update on a Cortex-M4F (host-sim/figures/TARGET.md). The criteria are those of the last
    /// completed step, at a point up to nine samples old (0.18 s at 50 Hz), and settle five
    /// times slower than [`Tracking::EverySample`]'s (both flagged [`Status::TRACKING`] until
    /// settled).
    Staggered,
    /// The whole cycle at every sample, at this sample's point (its instructions:
    /// host-sim/figures/TARGET.md), the criteria this sample's.
    EverySample,
}

/// Steps of the tracking cycle: (ring count, ring) whose k_ring the step looks up. The
/// Caution count's three rings, then the Warning count's two; a count's Newton step completes
/// at its last ring.
const CYCLE: [(u8, usize); 5] = [(3, 1), (3, 2), (3, 3), (2, 1), (2, 2)];

/// First-order change of ν between a completed step's point and this sample's above which the
/// criteria are flagged [`Status::STALE`] (half the tables' η budget, 0.01).
pub const STALE_NU: f32 = 0.005;
/// Change of η or μ̄ between the two points above which they are flagged whatever the slopes
/// say (across a fold the old point's slopes do not tell the new point's root).
pub const STALE_POINT: f32 = 0.02;
/// Relative change of C_T (the ring spacing) above which they are flagged.
pub const STALE_CT: f32 = 0.002;

/// Whether the criteria of `c`, completed at `at`, are too far from what they would be at
/// `now` to be shown as this sample's (the three bounds above). Fixed cost.
fn is_stale(c: &Completed, at: &CheckedPoint, now: &CheckedPoint) -> bool {
    let (d_eta, d_mu) = (libm::fabsf(now.eta() - at.eta()), libm::fabsf(now.mu_bar() - at.mu_bar()));
    let d_nu = libm::fabsf(c.nu_eta) * d_eta + libm::fabsf(c.nu_mu) * d_mu;
    let d_ct = libm::fabsf(now.ct() - at.ct());
    // Non-short-circuit `|`: the same work whatever the values (NaN slopes: not stale by them).
    (d_nu > STALE_NU) | (d_eta > STALE_POINT) | (d_mu > STALE_POINT) | (d_ct > STALE_CT * at.ct())
}

/// What a completed step leaves for the criteria until the next completes.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
struct Completed {
    nu: f32,
    nu_eta: f32,
    nu_mu: f32,
    status: Status,
}

/// The RVM with N = 2 and N = 3 on the tracking cycle [`CYCLE`]: each step does the same work
/// — one (P13) Newton step (the baseline at (η, μ̄) and the axial one at (η, 0) by turns), one
/// ring's k_ring lookup added to the sum of the Newton step in progress, and (staggered) one
/// evaluation of that step — at the point frozen at the cycle's first step. The N = 3 step
/// completes at the third step, the N = 2 step at the fifth ([`RingVortexModel::add_ring`],
/// [`RingVortexModel::finish_step`]). Before a count's first step completes its criteria are
/// the (P13) baseline's, flagged [`Status::TRACKING`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub(crate) struct RvmTracker {
    /// The N = 2 model (N = 3 is the same with three rings).
    model: RingVortexModel,
    every_sample: bool,
    phase: u8,
    /// The point of the cycle (frozen at its first step), and the previous cycle's.
    point: CheckedPoint,
    prev_point: CheckedPoint,
    /// The ring spacing s of (M1) at the cycle's point.
    spacing: f32,
    base: MomentumSolution,
    axial: MomentumSolution,
    /// Start of the Newton step in progress and its ring sum so far.
    x: f32,
    acc: PartialSum,
    /// The last completed steps (their ν is where the next step of that count starts).
    done: Criteria<Completed>,
    /// The memory of each count's steps that keeps them converging.
    guards: Criteria<StepGuard>,
}

impl RvmTracker {
    /// Validates the constants for N = 2 and N = 3 on a rotor of `blades` blades.
    pub(crate) fn new(constants: RvmConstants, blades: u8, tracking: Tracking) -> Result<Self, ConfigError> {
        let warning = RingVortexModel::new(RvmConfig { constants, rings: 2, blades })?;
        warning.with_rings(3)?;
        let none = Completed { nu: f32::NAN, nu_eta: f32::NAN, nu_mu: f32::NAN, status: Status::TRACKING };
        Ok(RvmTracker {
            model: warning,
            every_sample: tracking == Tracking::EverySample,
            phase: 0,
            point: CheckedPoint::HOVER,
            prev_point: CheckedPoint::HOVER,
            spacing: f32::NAN,
            base: MomentumSolution::UNUSABLE,
            axial: MomentumSolution::UNUSABLE,
            x: f32::NAN,
            acc: PartialSum::default(),
            done: Criteria { warning: none, caution: none },
            guards: Criteria { warning: StepGuard::NONE, caution: StepGuard::NONE },
        })
    }

    /// The Warning and Caution solutions after this sample's share of the cycle at `point`
    /// (`root_2ct`: sqrt(2 C_T) of the sample's unclamped C_T).
    pub(crate) fn evaluate(&mut self, point: &CheckedPoint, root_2ct: f32) -> Criteria<InflowState> {
        let steps = if self.every_sample { CYCLE.len() } else { 1 };
        for _ in 0..steps {
            self.step(point, root_2ct);
        }
        // The point of each count's completed step: this cycle's once the count's last ring of
        // it has run (Caution at phase 2, Warning at 4), the previous cycle's before.
        let ran = (usize::from(self.phase) + CYCLE.len() - 1) % CYCLE.len();
        let (this, prev) = (&self.point, &self.prev_point);
        let at = Criteria {
            warning: if self.every_sample || ran == 4 { this } else { prev },
            caution: if self.every_sample || ran >= 2 { this } else { prev },
        };
        // The criteria: the completed steps', or the baseline's before the first.
        let solution = |c: &Completed, at: &CheckedPoint| {
            if c.nu.is_finite() {
                let stale = is_stale(c, at, point);
                let status = c.status.with_if(Status::STALE, stale);
                InflowState { eta: at.eta(), mu_bar: at.mu_bar(), nu: c.nu, nu_eta: c.nu_eta, nu_mu: c.nu_mu, status }
            } else {
                let b = &self.base;
                let status = b.status.with(Status::TRACKING) | point.status();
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
        Criteria {
            warning: solution(&self.done.warning, at.warning),
            caution: solution(&self.done.caution, at.caution),
        }
    }

    /// One step of the cycle. Staggered, every sample does the same work — a (P13) step, the
    /// ring spacing, a step start, one ring, one step evaluation — and only which of them is
    /// kept depends on the phase; every sample, the evaluations that are not kept are skipped.
    fn step(&mut self, point: &CheckedPoint, root_2ct: f32) {
        let phase = usize::from(self.phase) % CYCLE.len();
        if phase == 0 {
            self.prev_point = self.point;
            self.point = *point;
            self.spacing = self.model.spacing_from_root(crate::support::limits::root_half_ct(root_2ct));
        }
        let p = self.point;
        let spacing = self.spacing;
        // One (P13) step: the baseline at (η, μ̄) on even phases, the axial one on odd.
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
        let last = usize::from(rings) == m;
        if last || !self.every_sample {
            let guard = if caution { &self.guards.caution } else { &self.guards.warning };
            let (s, next) =
                core::hint::black_box(self.model.finish_step(rings, self.x, &self.acc, &p, &base, &offset, guard));
            if last {
                let c = Completed { nu: s.nu, nu_eta: s.nu_eta, nu_mu: s.nu_mu, status: s.status };
                if caution {
                    (self.done.caution, self.guards.caution) = (c, next);
                } else {
                    (self.done.warning, self.guards.warning) = (c, next);
                }
            }
        }
        self.phase = ((phase + 1) % CYCLE.len()) as u8;
    }
}

/// A comparison model solved in full at each sample, continued from its previous root; its one
/// solution serves both criteria.
#[cfg(feature = "comparison-models")]
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub(crate) struct ComparisonTracker {
    model: crate::inflow::models::ConfiguredModel,
    prev_nu: f32,
}

#[cfg(feature = "comparison-models")]
impl ComparisonTracker {
    pub(crate) fn new(model: crate::inflow::models::ConfiguredModel) -> ComparisonTracker {
        ComparisonTracker { model, prev_nu: f32::NAN }
    }

    pub(crate) fn evaluate(&mut self, point: &CheckedPoint) -> Criteria<InflowState> {
        use crate::inflow::InflowModel as _;
        let s = self.model.solve_checked(point, crate::inflow::RootChoice::Near(self.prev_nu));
        self.prev_nu = s.nu;
        Criteria { warning: s.state(), caution: s.state() }
    }
}

/// The monitor's inflow tracker: the RVM's, or (ground studies) a comparison model's.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub(crate) enum Tracker {
    /// The ring vortex model.
    Rvm(RvmTracker),
    /// A comparison model.
    #[cfg(feature = "comparison-models")]
    Comparison(ComparisonTracker),
}

impl Tracker {
    pub(crate) fn evaluate(&mut self, point: &CheckedPoint, root_2ct: f32) -> Criteria<InflowState> {
        match self {
            Tracker::Rvm(t) => t.evaluate(point, root_2ct),
            #[cfg(feature = "comparison-models")]
            Tracker::Comparison(t) => t.evaluate(point),
        }
    }
}
