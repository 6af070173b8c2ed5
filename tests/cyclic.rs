//! The 3 000-instruction monitor (`CyclicMonitor`, issue #15): its verdict and margins are the
//! per-sample monitor's, to the bit, because they come from the boundary alone; its inflow
//! criteria, one Newton step per count per five samples, settle on the f64 reference's root.

use std::sync::OnceLock;
use vrs_monitor::inflow::params::RvmConstants;
use vrs_monitor::monitor::{BoundaryTables, CyclicMonitor, Inputs, MonitorConfig, Outputs, Thrust, G};
use vrs_monitor::{RvmMonitor, Status};

mod reference_model;

fn tables() -> &'static BoundaryTables {
    static T: OnceLock<BoundaryTables> = OnceLock::new();
    T.get_or_init(|| {
        let c = MonitorConfig::DAUPHIN;
        BoundaryTables::compute(&c.rotor, RvmConstants::CALIBRATED, c.ct_range()).expect("valid constants")
    })
}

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

/// What does not depend on the tracker: levels, margins, exit speeds, flags other than the
/// criteria's own (TRACKING).
fn verdict(o: &Outputs) -> impl PartialEq + std::fmt::Debug {
    let bits = |v: Option<f32>| v.map(f32::to_bits);
    let c = |k: &vrs_monitor::monitor::Criterion| {
        (
            k.inside,
            bits(k.descent_margin_m_s),
            bits(k.forward_speed_to_exit_m_s),
            k.status.contains(Status::REGION_OPEN),
        )
    };
    (o.level, o.raw_level, o.input_flags.bits(), o.eta.to_bits(), c(&o.criteria.warning), c(&o.criteria.caution))
}

/// Along descents at several forward speeds (0.02 s samples, the descent rate growing by
/// 0.5 m/s² from hover to V_z/V_h = −3), a weight change and the canned profile, the cyclic
/// monitor's verdict, margins and exit speeds equal the per-sample monitor's bit for bit.
#[test]
fn the_verdict_is_the_per_sample_monitors() {
    let cfg = MonitorConfig::DAUPHIN;
    let mut cyclic = CyclicMonitor::from_tables(cfg, tables()).unwrap();
    let mut full = RvmMonitor::from_tables(cfg, tables()).unwrap();
    let mut n = 0;
    for mu_bar in [0.0f32, 0.3, 0.6, 0.9, 1.2] {
        for k in 0..1200 {
            let mut i = at(mu_bar, -0.0025 * k as f32);
            if k > 600 {
                i.thrust = Thrust::Weight { mass_kg: 5000.0, load_factor: 1.2 };
            }
            let (a, b) = (cyclic.update(0.02, &i), full.update(0.02, &i));
            assert_eq!(verdict(&a), verdict(&b), "mu_bar {mu_bar}, sample {k}");
            n += 1;
        }
    }
    for i in 0..vrs_canned::LEN {
        let (_, dt, inputs) = vrs_canned::sample(i);
        assert_eq!(verdict(&cyclic.update(dt, &inputs)), verdict(&full.update(dt, &inputs)), "canned {i}");
        n += 1;
    }
    println!("cyclic vs per-sample monitor: {n} samples, verdicts and margins identical");
}

/// Held at a point, the cyclic criteria settle — `TRACKING` clears within 75 samples (the
/// per-sample tracker's bound of 12 Newton steps, one per five samples, plus the baselines'
/// start) — on the f64 reference's root within the per-sample tracker's budget (5.4e-4, as in
/// `tests/tracking.rs`), wherever that root is unique; before that the criteria are finite and
/// flagged `TRACKING`.
#[test]
fn criteria_settle_on_the_reference() {
    let (r2, r3) = (
        reference_model::reference(RvmConstants::CALIBRATED, 2, 4),
        reference_model::reference(RvmConstants::CALIBRATED, 3, 4),
    );
    let (mut worst, mut slowest, mut points) = (0.0f64, 0usize, 0usize);
    for mu_bar in [0.0f32, 0.25, 0.5, 1.0] {
        for eta in [0.5f32, 0.0, -0.5, -1.0, -1.5, -2.0, -2.5] {
            let mut m = CyclicMonitor::from_tables(MonitorConfig::DAUPHIN, tables()).unwrap();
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
            assert!(n <= 75, "mu_bar {mu_bar} eta {eta}: settled after {n}");
            for (got, want) in [(last.criteria.warning.nu, w2.nu), (last.criteria.caution.nu, w3.nu)] {
                let d = (f64::from(got) - want).abs();
                assert!(d <= 5.4e-4, "mu_bar {mu_bar} eta {eta}: nu {got} vs {want}");
                worst = worst.max(d);
            }
            slowest = slowest.max(n);
            points += 1;
        }
    }
    assert!(points >= 20, "only {points} points with unique roots");
    println!("cyclic criteria: {points} points, worst |Δν| {worst:.2e} against the f64 reference, settled within {slowest} samples");
}
