//! After a jump of the inputs — any two samples within the accepted ranges, the second held,
//! the monitor's velocity filter off so that the point itself jumps —
//! each tracking of the monitor settles on a root of the ring equation (M3) or says it did not,
//! and no criterion is shown unflagged while it is further from the root it settles on than
//! the tables' budget.
//!
//! The properties, for each of `Tracking::EverySample` and `Tracking::Staggered`:
//! 1. **Settles or flags.** Within [`SETTLE_SAMPLES`] samples of the jump (every sample) or
//!    five times that (staggered: one Newton step per ring count per five samples) each
//!    criterion is settled (no `TRACKING`) with ν within [`NU_BUDGET`] of a root of (M3) by the
//!    f64 reference (`vrs_tables_gen::reference`, every root of a 64-interval scan), or carries
//!    `NOT_CONVERGED`.
//! 2. **No unflagged stale criterion.** At every sample after the jump, a criterion that
//!    carries none of `TRACKING`, `STALE`, `NOT_CONVERGED` has ν within [`NU_BUDGET`] of the
//!    value it settles on (the last sample's, settled).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::sync::Mutex;
use vrs_monitor::{input_range, Criterion, Inputs, MonitorConfig, RvmConstants, Status, Thrust, Tracking};

mod monitors;
mod reference_model;
mod report;

/// Samples within which every criterion settles after a jump with the tracking at every
/// sample: twice the most measured over the cases below (see the report line), so a property
/// failure means a tracker that no longer converges, not a slow case.
const SETTLE_SAMPLES: usize = 40;
/// ν budget of a settled criterion against the reference root and of an unflagged one against
/// where it settles: the tables' η budget (tests/table_accuracy.rs), the accuracy the verdict
/// is held to; the settled tracker itself is within 5.4e-4 of the reference
/// (tests/monitor_tracking.rs).
const NU_BUDGET: f32 = 0.01;
/// Samples held before the jump (the trackers settled there, or flagged).
const BEFORE: usize = 100;

fn inputs(vx: f32, vz: f32, mass: f32, load_factor: f32, rho: f32, omega: f32) -> Inputs {
    Inputs {
        vx_m_s: vx,
        vz_m_s: vz,
        thrust: Thrust::Weight { mass_kg: mass, load_factor },
        density_kg_m3: rho,
        rotor_speed_rad_s: omega,
    }
}

/// A sample anywhere in the accepted ranges (`input_range`) that a Dauphin monitor can
/// receive: V_x 0–60 m/s, V_z −45 … +10 m/s, mass 1 500–21 500 kg, load factor, density and
/// rotor speed over their whole accepted ranges.
fn sample() -> impl Strategy<Value = Inputs> {
    let omega = MonitorConfig::DAUPHIN.rotor.rotor_speed_rad_s;
    let (n, rho, w) = (input_range::LOAD_FACTOR, input_range::DENSITY_KG_M3, input_range::ROTOR_SPEED_FRACTION);
    (0.0f32..60.0, -45.0f32..10.0, 1500.0f32..21500.0, n.0..n.1, rho.0..rho.1, w.0..w.1)
        .prop_map(move |(vx, vz, m, n, rho, w)| inputs(vx, vz, m, n, rho, w * omega))
}

/// What one jump showed: samples until both criteria settled, and the worst |Δν| of an
/// unflagged criterion from where it settles.
#[derive(Debug, Default, Clone, Copy)]
struct Seen {
    settled_after: usize,
    unflagged_stale: f32,
    flagged_not_converged: bool,
}

const FLAGS: Status = Status::TRACKING.union(Status::STALE).union(Status::NOT_CONVERGED);

/// Holds `before`, jumps to `after` and holds it; checks the two properties.
fn jump(tracking: Tracking, before: &Inputs, after: &Inputs) -> Result<Seen, String> {
    // Without the velocity filter: the point itself jumps and is then held.
    let mut m = monitors::monitor(MonitorConfig { tracking, velocity_filter_s: 0.0, ..MonitorConfig::DAUPHIN });
    for _ in 0..BEFORE {
        m.update(0.02, before);
    }
    let bound = if tracking == Tracking::Staggered { 5 * SETTLE_SAMPLES } else { SETTLE_SAMPLES };
    let outputs: Vec<_> = (0..bound + 10).map(|_| m.update(0.02, after)).collect();
    let last = outputs.last().expect("samples");
    let pick = |o: &vrs_monitor::Outputs, k: usize| -> Criterion {
        if k == 0 {
            o.criteria.warning
        } else {
            o.criteria.caution
        }
    };
    let mut seen = Seen::default();
    for (k, rings) in [(0, 2), (1, 3)] {
        let end = pick(last, k);
        if end.status.contains(Status::NOT_CONVERGED) {
            seen.flagged_not_converged = true;
            continue;
        }
        // Settled at the bound, and from then on.
        let settled = outputs.iter().rposition(|o| pick(o, k).status.contains(Status::TRACKING)).map_or(0, |i| i + 1);
        if settled > bound {
            return Err(format!("{tracking:?}, N = {rings}: still TRACKING {settled} samples after the jump"));
        }
        seen.settled_after = seen.settled_after.max(settled);
        // On a root of (M3), by the reference at the monitor's point (where the point was not
        // clamped into the model's range: C_T is reported unclamped).
        let r = reference_model::reference(RvmConstants::CALIBRATED, rings, 4).solve(
            f64::from(last.eta),
            f64::from(last.mu_bar),
            f64::from(last.ct),
        );
        let nearest = r.roots.iter().map(|x| (x - f64::from(end.nu)).abs()).fold(f64::INFINITY, f64::min);
        if !end.status.contains(Status::INPUT_CLAMPED) && nearest > f64::from(NU_BUDGET) {
            return Err(format!(
                "{tracking:?}, N = {rings}: settled on nu {} , {nearest:.4} from the nearest root of {:?}",
                end.nu, r.roots
            ));
        }
        for (i, o) in outputs.iter().enumerate() {
            let c = pick(o, k);
            if !c.status.intersects(FLAGS) {
                let d = (c.nu - end.nu).abs();
                if d > NU_BUDGET {
                    return Err(format!(
                        "{tracking:?}, N = {rings}: sample {i} after the jump unflagged ({}) at nu {}, {d:.4} from the {} it settles on",
                        c.status, c.nu, end.nu
                    ));
                }
                seen.unflagged_stale = seen.unflagged_stale.max(d);
            }
        }
    }
    Ok(seen)
}

/// Jumps that made the N = 3 tracker alternate between two values for good (found by a random
/// search over the accepted ranges; each held before and after as in [`jump`]).
#[test]
fn reported_two_cycles_settle() {
    let cases = [
        (
            inputs(38.195, -6.220, 7861.4, 0.945, 1.0599, 28.514),
            inputs(4.788, -33.910, 16149.8, 0.7623, 0.7551, 29.509),
        ),
        (
            inputs(31.643, -23.300, 20080.8, 1.5728, 0.9736, 13.024),
            inputs(6.240, -39.542, 9536.8, 1.7244, 0.9247, 14.981),
        ),
        (
            inputs(47.541, -40.068, 20107.9, 3.8813, 0.7038, 15.529),
            inputs(9.872, -41.810, 13059.2, 1.1825, 0.8075, 41.982),
        ),
        (
            inputs(57.597, 6.044, 3632.5, 0.8903, 1.3305, 64.760),
            inputs(10.776, -34.961, 8566.1, 2.5007, 1.4593, 34.470),
        ),
        (inputs(6.911, -0.916, 2531.5, 2.9198, 1.0608, 65.676), inputs(3.409, -18.798, 9852.6, 0.3757, 0.8940, 16.286)),
    ];
    for (before, after) in &cases {
        for tracking in [Tracking::EverySample, Tracking::Staggered] {
            let seen = jump(tracking, before, after).unwrap_or_else(|e| panic!("{before:?} -> {after:?}: {e}"));
            assert!(!seen.flagged_not_converged, "{tracking:?}: {before:?} -> {after:?} flagged NOT_CONVERGED");
        }
    }
}

/// The reported staleness: after a jump into a descent, the staggered criteria are those of
/// the old point for up to nine samples; they must be flagged, not shown as settled values.
#[test]
fn criteria_of_the_old_point_are_flagged_stale() {
    let before = inputs(5.55, -34.98, 3500.0, 1.0, 1.225, 36.65);
    let after = inputs(5.55, -34.98, 17921.0, 1.0, 1.225, 36.65);
    let mut m = monitors::dauphin_unfiltered();
    for _ in 0..BEFORE {
        m.update(0.02, &before);
    }
    let settled = m.update(0.02, &before).criteria.warning.nu;
    let o = m.update(0.02, &after);
    assert_eq!(o.criteria.warning.nu, settled, "the staggered criteria are still the old point's");
    assert!(o.criteria.warning.status.contains(Status::STALE), "{}", o.criteria.warning.status);
}

/// The property over random jumps, from a fixed seed (the figures reproduce).
#[test]
fn every_tracker_settles_or_flags_after_any_jump() {
    let worst = Mutex::new((Seen::default(), Seen::default(), 0usize));
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner =
        TestRunner::new_with_rng(Config { cases: 400, failure_persistence: None, ..Config::default() }, rng);
    let result = runner.run(&(sample(), sample()), |(before, after)| {
        for (i, tracking) in [Tracking::EverySample, Tracking::Staggered].into_iter().enumerate() {
            let seen = jump(tracking, &before, &after).map_err(TestCaseError::fail)?;
            let mut w = worst.lock().unwrap();
            let slot = if i == 0 { &mut w.0 } else { &mut w.1 };
            slot.settled_after = slot.settled_after.max(seen.settled_after);
            slot.unflagged_stale = slot.unflagged_stale.max(seen.unflagged_stale);
            w.2 += usize::from(seen.flagged_not_converged);
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let (every, staggered, flagged) = worst.into_inner().unwrap();
    report::report(
        "tracker_jumps",
        &format!(
            "400 random jumps over the accepted input ranges: settled within {} samples (every sample) and {} \
             (staggered); worst unflagged |Δν| from the settled value {:.1e} / {:.1e}; {flagged} criteria flagged \
             NOT_CONVERGED",
            every.settled_after, staggered.settled_after, every.unflagged_stale, staggered.unflagged_stale
        ),
    );
}
