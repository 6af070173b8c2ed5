//! The monitor's inflow criteria with each tracking (`Tracking::Staggered`, one Newton step per
//! ring count per five samples; `Tracking::EverySample`, one per sample) settle on the f64
//! reference's root.

use vrs_monitor::{Inputs, MonitorConfig, RvmConstants, Status, Thrust, Tracking, G};

mod monitors;
mod reference_model;
mod report;

const MASS: f32 = 3500.0;
const RHO: f32 = 1.225;

fn at(mu_bar: f32, eta: f32) -> Inputs {
    let r = MonitorConfig::DAUPHIN.rotor;
    let vh = r.hover_induced_velocity_m_s(MASS * G, RHO);
    Inputs {
        vx_m_s: mu_bar * vh,
        vz_m_s: eta * vh,
        thrust: Thrust::Weight { mass_kg: MASS, load_factor: 1.0 },
        density_kg_m3: RHO,
        rotor_speed_rad_s: r.rotor_speed_rad_s,
    }
}

/// Held at a point, the criteria settle — `TRACKING` clears within 15 samples at every sample
/// (12 Newton steps, `tests/tracking.rs`'s bound, plus the (P13) baselines' start) and within
/// 75 staggered (the same steps, one per five samples) — on the f64 reference's root within the
/// tracker's budget (5.4e-4, as in `tests/tracking.rs`), wherever that root is unique; before
/// that the criteria are finite and flagged `TRACKING`.
#[test]
fn criteria_settle_on_the_reference() {
    for (tracking, bound) in [(Tracking::EverySample, 15), (Tracking::Staggered, 75)] {
        settle_on_the_reference(tracking, bound);
    }
}

fn settle_on_the_reference(tracking: Tracking, bound: usize) {
    let (r2, r3) = (
        reference_model::reference(RvmConstants::CALIBRATED, 2, 4),
        reference_model::reference(RvmConstants::CALIBRATED, 3, 4),
    );
    let (mut worst, mut slowest, mut points) = (0.0f64, 0usize, 0usize);
    for mu_bar in [0.0f32, 0.25, 0.5, 1.0] {
        for eta in [0.5f32, 0.0, -0.5, -1.0, -1.5, -2.0, -2.5] {
            let mut m = monitors::monitor(MonitorConfig { tracking, ..MonitorConfig::DAUPHIN });
            let i = at(mu_bar, eta);
            let first = m.update(0.02, &i);
            for c in [&first.criteria.warning, &first.criteria.caution] {
                assert!(c.nu.is_finite() && c.z_w_per_s.is_finite(), "first sample: {c:?}");
                assert!(c.status.contains(Status::TRACKING), "first sample: {c:?}");
            }
            let mut settled = None;
            let mut last = first;
            for k in 2..=100 {
                last = m.update(0.02, &i);
                let tracking = last.criteria.warning.status.contains(Status::TRACKING)
                    || last.criteria.caution.status.contains(Status::TRACKING);
                if settled.is_none() && !tracking {
                    settled = Some(k);
                }
            }
            let (e, u, ct) = (f64::from(last.eta), f64::from(last.mu_bar), f64::from(last.ct));
            let (w2, w3) = (r2.solve(e, u, ct), r3.solve(e, u, ct));
            if w2.roots.len() != 1 || w3.roots.len() != 1 {
                continue;
            }
            let n = settled.unwrap_or(usize::MAX);
            assert!(n <= bound, "{tracking:?}, mu_bar {mu_bar} eta {eta}: settled after {n}");
            for (got, want) in [(last.criteria.warning.nu, w2.nu), (last.criteria.caution.nu, w3.nu)] {
                let d = (f64::from(got) - want).abs();
                assert!(d <= 5.4e-4, "{tracking:?}, mu_bar {mu_bar} eta {eta}: nu {got} vs {want}");
                worst = worst.max(d);
            }
            slowest = slowest.max(n);
            points += 1;
        }
    }
    assert!(points >= 20, "only {points} points with unique roots");
    report::report(
        "monitor_tracking",
        &format!(
            "{tracking:?} criteria: {points} points, worst |Δν| {worst:.2e} against the f64 reference, settled within {slowest} samples"
        ),
    );
}
