//! Regression tests, each a reproducer found by stress testing, named for the property it
//! checks. The alert-logic rules the tests check are those of docs/monitor.md ("Alert rules")
//! (per-threshold hysteresis, persistence as evidence counted from the first sample of the new
//! state in whole microseconds, unusable samples transparent within the hold, holds bounded),
//! on the raw levels the samples place: those tests use monitors without the velocity filter.

use monitors::dauphin;
use vrs_monitor::inflow::models::{Leishman, Model};
use vrs_monitor::inflow::params::RvmConfig;
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_monitor::{
    AlertLevel, ConfigError, Hysteresis, InputFlags, Inputs, Monitor, MonitorConfig, OperatingRange, Rotor,
    RvmConstants, Status, Thrust, BOUNDARY_NODES, G,
};

mod monitors;
mod reference_model;

/// A Dauphin monitor with 5 s entry and exit times.
fn slow_dauphin() -> Monitor<'static> {
    let h = Hysteresis { entry_s: 5.0, exit_s: 5.0, invalid_hold_s: 1.0 };
    monitors::monitor(MonitorConfig { hysteresis: h, velocity_filter_s: 0.0, ..MonitorConfig::DAUPHIN })
}

fn vz(v: f32, vx: f32) -> Inputs {
    Inputs {
        vx_m_s: vx,
        vz_m_s: v,
        thrust: Thrust::Weight { mass_kg: 3500.0, load_factor: 1.0 },
        density_kg_m3: 1.225,
        rotor_speed_rad_s: 36.65,
    }
}

fn eta(e: f32) -> Inputs {
    let vh = MonitorConfig::DAUPHIN.rotor.hover_induced_velocity_m_s(3500.0 * G, 1.225);
    vz(e * vh, 0.0)
}

/// raw Warning and raw Caution alternating every sample (a stress run's pair,
/// −5.553 / −5.314 m/s, straddled the Warning entry of its calibration; here the pair is
/// placed 0.12 m/s either side of the shipped calibration's Warning entry at V_x = 0, inside
/// the Caution region) is "at least Caution" throughout: Caution must show after entry_s
/// (1 s = 50 samples; shown at the 51st sample of the run, 1.00 s after its first), not Clear
/// for 10 s.
#[test]
fn alternating_warning_and_caution_escalates_to_caution() {
    let mut m = monitors::dauphin_unfiltered();
    let vh = MonitorConfig::DAUPHIN.rotor.hover_induced_velocity_m_s(3500.0 * G, 1.225);
    let (entry, _) = m.boundaries().warning.interval(0.0).expect("a Warning region at V_x = 0");
    let (warning_vz, caution_vz) = (entry * vh - 0.12, entry * vh + 0.12);
    assert_eq!(monitors::warm_up(&mut m, 0.02, &vz(0.0, 0.0)).level, AlertLevel::Clear);
    let mut first_caution = None;
    for k in 0..500 {
        let v = if k % 2 == 0 { warning_vz } else { caution_vz };
        let o = m.update(0.02, &vz(v, 0.0));
        assert_eq!(o.raw_level, if k % 2 == 0 { AlertLevel::Warning } else { AlertLevel::Caution }, "sample {k}");
        assert_ne!(o.level, AlertLevel::Warning, "Warning never persisted 1 s, sample {k}");
        if o.level == AlertLevel::Caution && first_caution.is_none() {
            first_caution = Some(k);
        }
    }
    assert_eq!(first_caution, Some(50));
}

/// Caution shown, then constant Warning inputs with rotor speed NaN on every 25th
/// sample: the glitches neither restart nor freeze the Warning's persistence.
#[test]
fn glitches_do_not_block_escalation() {
    let mut m = monitors::dauphin_unfiltered();
    monitors::warm_up(&mut m, 0.02, &eta(0.0));
    for _ in 0..60 {
        m.update(0.02, &eta(-0.35));
    }
    assert_eq!(m.level(), AlertLevel::Caution);
    let mut first_warning = None;
    for k in 0..3000 {
        let mut i = eta(-0.9);
        if k % 25 == 24 {
            i.rotor_speed_rad_s = f32::NAN;
        }
        let o = m.update(0.02, &i);
        if o.level == AlertLevel::Warning && first_warning.is_none() {
            first_warning = Some(k);
        }
    }
    // 1 s after the first Warning sample: sample 50 (a glitch at sample 49 is held as Caution).
    assert_eq!(first_warning, Some(50));
}

/// Warning shown, then hover with a NaN every 25th sample: Clear after exit_s.
#[test]
fn glitches_do_not_block_deescalation() {
    let mut m = monitors::dauphin_unfiltered();
    monitors::warm_up(&mut m, 0.02, &eta(-0.9));
    assert_eq!(m.level(), AlertLevel::Warning);
    let mut first_clear = None;
    for k in 0..3000 {
        let mut i = eta(0.0);
        if k % 25 == 24 {
            i.density_kg_m3 = f32::NAN;
        }
        let o = m.update(0.02, &i);
        if o.level == AlertLevel::Clear && first_clear.is_none() {
            first_clear = Some(k);
        }
    }
    // exit_s = 2 s after the first hover sample = sample 100 (not a glitch sample).
    assert_eq!(first_clear, Some(100));
}

/// hover, one Caution sample, one unusable sample, Caution: the single bad sample
/// must not end the pending time (Caution shows 1 s after the first Caution sample, not at once).
#[test]
fn one_unusable_sample_does_not_bypass_the_entry_time() {
    let mut m = monitors::dauphin_unfiltered();
    assert_eq!(monitors::warm_up(&mut m, 0.02, &eta(0.0)).level, AlertLevel::Clear);
    assert_eq!(m.update(0.02, &eta(-0.35)).level, AlertLevel::Clear);
    let mut bad = eta(-0.35);
    bad.vx_m_s = f32::NAN;
    assert_eq!(m.update(0.02, &bad).level, AlertLevel::Invalid, "an unusable sample never shows Clear");
    let mut levels = Vec::new();
    for _ in 0..60 {
        levels.push(m.update(0.02, &eta(-0.35)).level);
    }
    // First Caution sample was sample 1; 1 s later is sample 51 = the 49th of this loop.
    let first = levels.iter().position(|l| *l == AlertLevel::Caution);
    assert_eq!(first, Some(48), "{levels:?}");
    assert!(levels[..48].iter().all(|l| *l == AlertLevel::Clear));
}

/// a hold ends even when the unusable samples also carry an invalid dt.
#[test]
fn a_hold_ends_when_dt_is_also_invalid() {
    let mut m = monitors::dauphin_unfiltered();
    monitors::warm_up(&mut m, 0.02, &eta(-0.9));
    assert_eq!(m.level(), AlertLevel::Warning);
    let mut bad = eta(-0.9);
    bad.density_kg_m3 = 1e-40;
    let mut holding = 0;
    for _ in 0..1000 {
        let o = m.update(f32::INFINITY, &bad);
        if o.input_flags.contains(InputFlags::HOLDING_LAST_LEVEL) {
            holding += 1;
        }
    }
    assert_eq!(m.level(), AlertLevel::Invalid);
    // The invalid dt carries the last valid one (0.02 s): 1 s of hold = 50 samples.
    assert_eq!(holding, 50);
    // Without any valid dt since start there is no clock: the warm-up cannot pass (no time, no
    // evidence), so the level stays Invalid, flagged warming up, and nothing is held.
    let mut m = monitors::dauphin_unfiltered();
    for _ in 0..1000 {
        let o = m.update(0.0, &eta(-0.9));
        assert!(o.level == AlertLevel::Invalid && o.input_flags.contains(InputFlags::WARMING_UP));
    }
    let mut bad = eta(-0.9);
    bad.rotor_speed_rad_s = f32::NAN;
    let o = m.update(0.0, &bad);
    assert_eq!(o.level, AlertLevel::Invalid);
    for _ in 0..1000 {
        m.update(0.0, &bad);
    }
    assert_eq!(m.level(), AlertLevel::Invalid);
}

/// The usable side: valid inputs with an invalid dt must not freeze a pending change
/// either (a million `update(0.0, …)` would otherwise hide a Warning for ever): the sample
/// carries the last valid dt and is flagged.
#[test]
fn an_invalid_dt_carries_the_last_valid_one() {
    let mut m = monitors::dauphin_unfiltered();
    monitors::warm_up(&mut m, 0.02, &eta(0.0));
    let mut first = None;
    for k in 0..200 {
        let o = m.update(0.0, &eta(-0.9));
        assert!(o.input_flags.contains(InputFlags::DT_INVALID));
        if o.level == AlertLevel::Warning && first.is_none() {
            first = Some(k);
        }
    }
    assert_eq!(first, Some(50));
}

/// persistence counts from the first sample of the new level. Entry 5 s, dt 3 s:
/// shown at the third sample (6 s after the first), not the second (3 s); 50 × 0.1 s reaches
/// 5 s exactly (the f32 sum falls 1 ulp short: time is counted in whole microseconds).
#[test]
fn persistence_counts_from_the_first_sample_robustly_to_rounding() {
    let mut m = slow_dauphin();
    monitors::warm_up(&mut m, 3.0, &eta(0.0));
    assert_eq!(m.update(3.0, &eta(-0.9)).level, AlertLevel::Clear, "0 s after the first Warning sample");
    assert_eq!(m.update(3.0, &eta(-0.9)).level, AlertLevel::Clear, "3 s after");
    assert_eq!(m.update(3.0, &eta(-0.9)).level, AlertLevel::Warning, "6 s after");
    let mut m = slow_dauphin();
    monitors::warm_up(&mut m, 0.1, &eta(0.0));
    let levels: Vec<_> = (0..=50).map(|_| m.update(0.1, &eta(-0.9)).level).collect();
    assert!(levels[..50].iter().all(|l| *l == AlertLevel::Clear));
    assert_eq!(levels[50], AlertLevel::Warning, "5 s = 50 steps of 0.1 s after the first sample");
}

/// the stress test's configuration where the N = 2 interval is not inside the N = 3
/// interval. Raw Warning at V_z = −0.785 m/s must come with Caution's region too.
#[test]
fn warning_is_inside_caution_for_the_reproducer() {
    let rotor = Rotor {
        radius_m: 1.1570435,
        blades: 4,
        solidity: 0.12488542,
        lift_slope_per_rad: 4.86819,
        twist_rad: -0.45629346,
        rotor_speed_rad_s: 7.6284504,
    };
    let constants = RvmConstants {
        k_gamma: 1.0,
        nu_peak: 4.821883,
        eta_peak: -1.3945287,
        core_radius: 0.4833709,
        spacing_factor: 16.0,
        axial_strength: 0.0,
        in_plane_age_offset: 0.0,
        in_plane_transport: 1.0,
    };
    let config = MonitorConfig {
        rotor,
        constants,
        nominal_mass_kg: 1.1652809,
        nominal_density_kg_m3: 1.028039,
        operating: OperatingRange {
            mass_kg: (1.0, 1.3),
            density_kg_m3: (1.028039, 1.028039),
            load_factor: (1.0, 1.0),
            rotor_speed_fraction: (1.0, 1.0),
        },
        ..MonitorConfig::DAUPHIN
    };
    let m = monitors::monitor(config);
    let i = |vx: f32, vz: f32| Inputs {
        vx_m_s: vx,
        vz_m_s: vz,
        thrust: Thrust::Weight { mass_kg: 1.1652809, load_factor: 1.0 },
        density_kg_m3: 1.028039,
        rotor_speed_rad_s: 7.6284504,
    };
    let o = m.clone().update(0.02, &i(0.0, -0.78508765));
    assert!(o.raw_level != AlertLevel::Warning || o.criteria.caution.inside, "raw Warning outside Caution: {o:?}");
    // At every node of the Caution table its interval holds the Warning interval.
    let (w, c) = (m.boundaries().warning, m.boundaries().caution);
    for k in 0..BOUNDARY_NODES {
        let mu = c.node_mu_bar(k);
        if let Some((e2, x2)) = w.interval(mu) {
            let (e3, x3) = c.interval(mu).unwrap_or((f32::NAN, f32::NAN));
            assert!(e3 >= e2 && x3 <= x2, "node {k}, mu_bar {mu}: N=2 ({e2}, {x2}) vs N=3 ({e3}, {x3})");
        }
    }
    // Between nodes, every point of the Warning region shows Caution's region too.
    let vh = o.v_h_m_s;
    for k in 0..=100 {
        let mu = w.mu_bar_max * k as f32 / 100.0;
        if let Some((e2, x2)) = w.interval(mu) {
            for j in 1..10 {
                let eta = x2 + (e2 - x2) * j as f32 / 10.0;
                let o = m.clone().update(0.02, &i(mu * vh, eta * vh));
                assert!(!o.criteria.warning.inside || o.criteria.caution.inside, "mu_bar {mu}, eta {eta}");
            }
        }
    }
}

/// The calibrated constants the stress test ran with (before the shipped preset was made
/// the one `host-sim calibrate` reproduces); the root-choice reproducers are defined with them.
const STRESS_TEST_CONSTANTS: RvmConstants = RvmConstants {
    k_gamma: 0.21476,
    nu_peak: 2.49439,
    eta_peak: -1.32426,
    core_radius: 0.06712,
    spacing_factor: 1.89483,
    axial_strength: 0.0,
    in_plane_age_offset: 0.0,
    in_plane_transport: 1.0,
};

/// `RootChoice::Near` at a point with three roots returned a non-root unflagged.
/// The f64 reference's roots there are 1.9615, 2.7905 and 3.1441; the answer must be one of
/// them within the table budget (3e-3, tests/rvm_reference.rs) or carry `NOT_CONVERGED`.
#[test]
fn near_returns_a_root_or_says_it_did_not_converge() {
    let model = RingVortexModel::new(RvmConfig { constants: STRESS_TEST_CONSTANTS, rings: 3, blades: 4 }).unwrap();
    let p = FlightPoint { eta: -1.5979708, mu_bar: 0.00023739338, ct: 0.027535098 };
    let reference = reference_model::reference(STRESS_TEST_CONSTANTS, 3, 4);
    let r = reference.solve(f64::from(p.eta), f64::from(p.mu_bar), f64::from(p.ct));
    assert_eq!(r.roots.len(), 3, "{:?}", r.roots);
    for near in [1.5, 1.9, 2.2, 2.5, 2.8, 2.95, 3.1, 3.3, 4.0] {
        let s = model.solve(p, RootChoice::Near(near));
        let err = r.roots.iter().map(|x| (f64::from(s.nu) - x).abs()).fold(f64::INFINITY, f64::min);
        assert!(
            err < 3e-3 || s.status.contains(Status::NOT_CONVERGED),
            "Near({near}) gave {} ({:?}), reference roots {:?}",
            s.nu,
            s.status,
            r.roots
        );
        assert!(s.status.contains(Status::ROOT_NOT_UNIQUE));
    }
    // The nearest root is returned: 2.95 is nearer 2.7905 than 3.1441.
    let s = model.solve(p, RootChoice::Near(2.95));
    assert!((f64::from(s.nu) - 2.7905).abs() < 3e-3, "{}", s.nu);
}

/// Leishman's polynomial is heave-unstable at hover (its slope at η = 0 is −1.125,
/// so 1 + ν_η < 0 for −0.05 < η < 0 at every μ̄): the monitor refuses it by name.
#[test]
fn a_model_unstable_at_hover_is_refused() {
    let model = Model::Leishman(Leishman { kappa: 1.0 });
    let e = Monitor::with_comparison_model(MonitorConfig::DAUPHIN, model).map(|_| ()).unwrap_err();
    assert!(matches!(e, ConfigError::UnstableNearHover { .. }), "{e:?}");
    assert!(e.to_string().contains("hover"), "{e}");
}

/// a region still open at the table's end has no exit speed (None) and says so.
#[test]
fn an_open_region_reports_no_exit_speed() {
    // A table that does not close within the search (as Leishman's did: it ignores μ̄).
    use vrs_monitor::stability::boundary::{RegionTable, MU_BAR_SCAN_MAX};
    let t = RegionTable::from_nodes(MU_BAR_SCAN_MAX, false, &[(-0.4, -1.5); BOUNDARY_NODES]);
    for mu in [0.0, 1.0, 2.9, 3.0, 50.0] {
        let p = t.position(mu, -1.0);
        assert!(p.inside, "mu_bar {mu}");
        assert_eq!(p.mu_bar_to_leave, None, "mu_bar {mu}");
    }
    assert_eq!(t.position(1.0, 0.0).mu_bar_to_leave, Some(1.0));
}

/// V_z −0.0 then −1e-40 (a subnormal acceleration): no infinite time to Warning.
#[test]
fn time_to_warning_is_finite_or_none() {
    let mut m = dauphin();
    let a = m.update(0.02, &vz(-0.0, 0.0));
    let b = m.update(0.02, &vz(-1e-40, 0.0));
    for o in [a, b] {
        assert!(o.time_to_warning_s.is_none_or(f32::is_finite), "{:?}", o.time_to_warning_s);
    }
}
