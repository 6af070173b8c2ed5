//! The monitor against the f64 reference's heave stability, the firmware contract (never panics, never a
//! Clear from an unusable input), hysteresis, margins and the rotor-frame helper.

use monitors::dauphin;
use proptest::prelude::*;
use vrs_monitor::frames::rotor_airspeed;
use vrs_monitor::inflow::models::{Johnson2005, Model};
use vrs_monitor::{AlertLevel, ConfigError, InputFlags, Inputs, Monitor, MonitorConfig, Thrust, Tracking, G};

mod monitors;
mod reference_model;
mod report;

/// The Dauphin's tables (every configuration error below is found before they are read).
fn tables() -> &'static vrs_monitor::BoundaryTables {
    monitors::tables(&MonitorConfig::DAUPHIN)
}

const MASS: f32 = 3500.0;
const RHO: f32 = 1.225;
const OMEGA: f32 = 36.65;

fn v_h() -> f32 {
    let r = MonitorConfig::DAUPHIN.rotor;
    r.hover_induced_velocity_m_s(MASS * G, RHO)
}

fn at(mu_bar: f32, eta: f32) -> Inputs {
    let vh = v_h();
    Inputs {
        vx_m_s: mu_bar * vh,
        vz_m_s: eta * vh,
        thrust: Thrust::Weight { mass_kg: MASS, load_factor: 1.0 },
        density_kg_m3: RHO,
        rotor_speed_rad_s: OMEGA,
    }
}

/// The raw level (the verdict at the sample's point, before the alert rules' persistence) of a
/// fresh monitor's first valid sample against the f64 reference's heave
/// stability: on a grid μ̄ 0 … 1.2 step 0.1 × η 0.3 … −2.2 step 0.05 at the Dauphin's nominal
/// C_T, the reference's 1 + ν_η (central difference, h = 1e-4, of its hover-side root of (M3)
/// with the calibrated constants) says N = 2 unstable → Warning, else N = 3 unstable → Caution,
/// else Clear (D > 0 everywhere, `tests/stability.rs`, so the sign of 1 + ν_η is the verdict).
/// Points where the reference root is not unique, and points next to a reference sign change
/// (a grid neighbour in η or μ̄ with the other sign: the tables interpolate the boundary
/// between 12 nodes), are skipped; every other point must agree.
#[test]
fn level_agrees_with_the_f64_reference_stability() {
    use vrs_monitor::inflow::params::RvmConstants;
    let base = dauphin();
    let r = MonitorConfig::DAUPHIN.rotor;
    let ct = f64::from(r.thrust_coefficient(MASS * G, RHO, OMEGA));
    let (nm, ne) = (13usize, 51usize);
    let grid: Vec<(usize, usize)> = (0..nm).flat_map(|i| (0..ne).map(move |j| (i, j))).collect();
    let mu = |i: usize| 0.1 * i as f64;
    let eta = |j: usize| 0.3 - 0.05 * j as f64;
    // Per point and ring count: Some(unstable) where the reference root is unique, else None.
    let verdicts = |rings: usize| -> Vec<Option<bool>> {
        let reference = reference_model::reference(RvmConstants::CALIBRATED, rings, usize::from(r.blades));
        vrs_tables_gen::tables::parallel_map(&grid, |&(i, j)| {
            let h = 1e-4;
            let (lo, at, hi) = (
                reference.solve(eta(j) - h, mu(i), ct),
                reference.solve(eta(j), mu(i), ct),
                reference.solve(eta(j) + h, mu(i), ct),
            );
            if lo.roots.len() != 1 || at.roots.len() != 1 || hi.roots.len() != 1 {
                return None;
            }
            Some(1.0 + (hi.nu - lo.nu) / (2.0 * h) < 0.0)
        })
    };
    let (v2, v3) = (verdicts(2), verdicts(3));
    let near_change = |v: &[Option<bool>], i: usize, j: usize| {
        let here = v[i * ne + j];
        [(i.wrapping_sub(1), j), (i + 1, j), (i, j.wrapping_sub(1)), (i, j + 1)]
            .iter()
            .filter(|&&(a, b)| a < nm && b < ne)
            .any(|&(a, b)| v[a * ne + b] != here)
    };
    let (mut checked, mut skipped, mut counts) = (0usize, 0usize, [0usize; 3]);
    for (k, &(i, j)) in grid.iter().enumerate() {
        let (Some(u2), Some(u3)) = (v2[k], v3[k]) else {
            skipped += 1;
            continue;
        };
        if near_change(&v2, i, j) || near_change(&v3, i, j) {
            skipped += 1;
            continue;
        }
        let want = if u2 {
            AlertLevel::Warning
        } else if u3 {
            AlertLevel::Caution
        } else {
            AlertLevel::Clear
        };
        let out = base.clone().update(0.1, &at(mu(i) as f32, eta(j) as f32));
        assert_eq!(out.raw_level, want, "mu_bar {}, eta {}: reference N=2 unstable {u2}, N=3 {u3}", mu(i), eta(j));
        checked += 1;
        counts[match want {
            AlertLevel::Clear => 0,
            AlertLevel::Caution => 1,
            _ => 2,
        }] += 1;
    }
    report::report(
        "monitor",
        &format!(
            "level vs f64 reference stability: {checked} grid points agree (clear {}, caution {}, warning {}), {skipped} skipped (non-unique or next to a sign change)",
            counts[0], counts[1], counts[2]
        ),
    );
    assert!(counts[1] >= 20 && counts[2] >= 20, "too few Caution/Warning points checked: {counts:?}");
}

/// Hover and slow descents (η ≥ −0.15, μ̄ = 0) are Clear; e.g. a Dauphin descending at
/// 350 ft/min (1.78 m/s, η ≈ −0.15) is not in VRS.
#[test]
fn hover_and_slow_descent_are_clear() {
    for j in 0..=30 {
        let eta = 0.3 - 0.015 * j as f32;
        assert_eq!(dauphin().update(0.1, &at(0.0, eta)).raw_level, AlertLevel::Clear, "eta {eta}");
    }
    let ft_min = 350.0 * 0.3048 / 60.0;
    let mut m = dauphin();
    let mut inputs = at(0.0, 0.0);
    inputs.vz_m_s = -ft_min;
    assert_eq!(monitors::warm_up(&mut m, 0.1, &inputs).level, AlertLevel::Clear);
}

/// Margins: the descent margin is the distance to the entry times V_h, and adding the
/// forward-speed margin takes the point out of the region.
#[test]
fn margins_are_consistent_with_the_boundary() {
    let base = dauphin();
    let vh = v_h();
    let out = base.clone().update(0.1, &at(0.0, 0.0));
    let (e3, _) = base.boundaries().caution.interval(0.0).unwrap();
    let (e2, _) = base.boundaries().warning.interval(0.0).unwrap();
    // f32: V_h and η differ from the test's by a few ulps.
    assert!((out.criteria.caution.descent_margin_m_s.unwrap() - (0.0 - e3) * vh).abs() < 1e-3);
    assert!((out.criteria.warning.descent_margin_m_s.unwrap() - (0.0 - e2) * vh).abs() < 1e-3);
    assert_eq!(out.criteria.caution.forward_speed_to_exit_m_s, Some(0.0));
    let (mu, eta) = (0.1, -0.9);
    let out = base.clone().update(0.1, &at(mu, eta));
    assert_eq!(out.raw_level, AlertLevel::Warning);
    assert_eq!(out.criteria.warning.descent_margin_m_s, Some(0.0));
    let dv = out.criteria.warning.forward_speed_to_exit_m_s.expect("the region closes");
    assert!(dv > 0.0);
    let mu_out = mu + dv / vh;
    assert!(!base.boundaries().warning.contains(mu_out + 1e-3, eta));
    assert!(base.boundaries().warning.contains(mu_out - 1e-2, eta));
    // Below the region (faster than its exit) more descent does not enter it.
    assert_eq!(base.clone().update(0.1, &at(0.0, -2.5)).criteria.warning.descent_margin_m_s, None);
}

/// Time to Warning from the filtered vertical acceleration: a steady 0.3 m/s² increase of
/// the descent rate from hover. After the filter has settled (5 time constants) the
/// prediction matches the raw Warning onset within 2 % (the filter's residual lag e^−5 ≈ 0.7 %
/// of the rate, and the 0.05 s sampling).
#[test]
fn time_to_warning_predicts_the_onset() {
    let mut m = dauphin();
    let vh = v_h();
    let (dt, a) = (0.05, 0.3);
    let mut predicted = None;
    let mut onset = None;
    for k in 0..2000 {
        let t = dt * k as f32;
        let mut inp = at(0.0, 0.0);
        inp.vz_m_s = -a * t;
        let out = m.update(dt, &inp);
        if (t - 5.0).abs() < 1e-4 {
            predicted = out.time_to_warning_s.map(|p| p + t);
        }
        if out.raw_level == AlertLevel::Warning && onset.is_none() {
            onset = Some(t);
        }
        if k > 0 && t < 4.0 {
            assert!(out.vz_rate_m_s2 < 0.0);
        }
    }
    let (p, o) = (predicted.unwrap(), onset.unwrap());
    report::report(
        "monitor",
        &format!("time to warning at t = 5 s predicts onset at {p:.2} s, raw Warning at {o:.2} s (V_h {vh:.2} m/s)"),
    );
    assert!((p - o).abs() <= 0.02 * o, "predicted {p}, onset {o}");
    // A steady descent (no acceleration) gives no prediction.
    let mut m = dauphin();
    let mut out = m.update(dt, &at(0.0, -0.1));
    for _ in 0..100 {
        out = m.update(dt, &at(0.0, -0.1));
    }
    assert_eq!(out.time_to_warning_s, None);
}

/// Hysteresis: crossing into Warning and back faster than the entry time shows no change;
/// a slow crossing switches after the configured time (to one sample). The rules on the raw
/// levels the samples place: without the velocity filter.
#[test]
fn hysteresis_prevents_chatter_and_switches_after_the_configured_time() {
    let cfg = MonitorConfig::DAUPHIN;
    let dt = 0.05;
    let (clear, warning) = (at(0.0, 0.0), at(0.0, -0.9));
    let mut m = monitors::dauphin_unfiltered();
    assert_eq!(monitors::warm_up(&mut m, dt, &clear).level, AlertLevel::Clear);
    // Fast chatter: 0.5 s in, 0.5 s out, for 20 s (entry time 1 s).
    let mut switched = 0;
    let mut last = AlertLevel::Clear;
    for k in 0..400 {
        let inside = (k / 10) % 2 == 0;
        let out = m.update(dt, if inside { &warning } else { &clear });
        assert_eq!(out.raw_level, if inside { AlertLevel::Warning } else { AlertLevel::Clear });
        if out.level != last {
            switched += 1;
            last = out.level;
        }
    }
    assert_eq!(switched, 0, "the level chattered");
    // Slow crossing: stay inside; the level changes after entry_s.
    let mut t_in = None;
    let mut t = 0.0;
    for _ in 0..100 {
        t += dt;
        if m.update(dt, &warning).level == AlertLevel::Warning && t_in.is_none() {
            t_in = Some(t);
        }
    }
    let t_in = t_in.unwrap();
    assert!((t_in - cfg.hysteresis.entry_s).abs() <= dt + 1e-4, "entered after {t_in} s");
    // And out again after exit_s.
    let mut t_out = None;
    t = 0.0;
    for _ in 0..200 {
        t += dt;
        if m.update(dt, &clear).level == AlertLevel::Clear && t_out.is_none() {
            t_out = Some(t);
        }
    }
    let t_out = t_out.unwrap();
    assert!((t_out - cfg.hysteresis.exit_s).abs() <= dt + 1e-4, "left after {t_out} s");
}

/// Unusable inputs: Invalid before the first valid sample; a Warning is held for
/// `invalid_hold_s` with the flag, then Invalid; a Clear is never held.
#[test]
fn unusable_inputs_hold_a_warning_then_report_invalid() {
    let mut bad = at(0.0, -0.9);
    bad.density_kg_m3 = f32::NAN;
    let mut m = dauphin();
    let out = m.update(0.1, &bad);
    assert_eq!(out.level, AlertLevel::Invalid);
    assert!(out.input_flags.contains(InputFlags::DENSITY_NOT_FINITE));
    assert_eq!(monitors::warm_up(&mut m, 0.1, &at(0.0, -0.9)).level, AlertLevel::Warning);
    let out = m.update(0.5, &bad);
    assert_eq!(out.level, AlertLevel::Warning);
    assert!(out.input_flags.contains(InputFlags::HOLDING_LAST_LEVEL));
    assert_eq!(m.update(0.6, &bad).level, AlertLevel::Invalid);
    let mut m = dauphin();
    assert_eq!(monitors::warm_up(&mut m, 0.1, &at(0.0, 0.0)).level, AlertLevel::Clear);
    assert_eq!(m.update(0.1, &bad).level, AlertLevel::Invalid);
}

#[test]
fn configuration_errors_name_the_field() {
    let mut c = MonitorConfig::DAUPHIN;
    c.hysteresis.entry_s = -1.0;
    assert_eq!(
        Monitor::new(c, tables()).unwrap_err().to_string(),
        "hysteresis.entry_s = -1 is outside the accepted range [0, 10]"
    );
    let mut c = MonitorConfig::DAUPHIN;
    c.rotor.solidity = 0.9;
    assert!(matches!(Monitor::new(c, tables()), Err(ConfigError::Rotor(_))));
    assert_eq!(
        Monitor::new(c, tables()).unwrap_err().to_string(),
        "rotor: solidity = 0.9 is outside the accepted range [0.01, 0.3]"
    );
    let mut c = MonitorConfig::DAUPHIN;
    c.constants.k_gamma = 2.0;
    assert_eq!(
        Monitor::new(c, tables()).unwrap_err().to_string(),
        "model: k_gamma = 2 is outside the accepted range [0, 1]"
    );
}

/// The rotor-frame helper against closed forms: level attitude; 90° yaw; 10° nose-down pitch
/// in a descent (quaternion of a pitch θ: [cos θ/2, 0, sin θ/2, 0]).
#[test]
fn rotor_airspeed_closed_forms() {
    let level = [1.0, 0.0, 0.0, 0.0];
    let r = rotor_airspeed([10.0, 0.0, 2.0], [0.0, 0.0, 0.0], level);
    assert!((r.vx_m_s - 10.0).abs() < 1e-6 && (r.vz_m_s + 2.0).abs() < 1e-6);
    // Wind from ahead adds airspeed: 5 m/s of wind blowing south (towards −N).
    let r = rotor_airspeed([10.0, 0.0, 0.0], [-5.0, 0.0, 0.0], level);
    assert!((r.vx_m_s - 15.0).abs() < 1e-6);
    let h = std::f32::consts::FRAC_PI_4;
    let r = rotor_airspeed([0.0, 10.0, -1.0], [0.0; 3], [h.cos(), 0.0, 0.0, h.sin()]);
    assert!((r.vx_m_s - 10.0).abs() < 1e-5 && (r.vz_m_s - 1.0).abs() < 1e-5);
    let th = -10f64.to_radians();
    let (v, w) = (20.0f64, 3.0f64);
    let q = [(th / 2.0).cos() as f32, 0.0, (th / 2.0).sin() as f32, 0.0];
    let r = rotor_airspeed([v as f32, 0.0, w as f32], [0.0; 3], q);
    let u_b = th.cos() * v - th.sin() * w;
    let w_b = th.sin() * v + th.cos() * w;
    assert!((f64::from(r.vx_m_s) - u_b.abs()).abs() < 1e-4 && (f64::from(r.vz_m_s) + w_b).abs() < 1e-4);
}

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => -60.0f32..60.0,
        1 => proptest::num::f32::ANY,
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => Just(f32::NEG_INFINITY),
        1 => Just(0.0f32),
        1 => Just(-1.0f32),
        1 => Just(1e30f32),
    ]
}

fn any_inputs() -> impl Strategy<Value = (f32, Inputs)> {
    (any_f32(), any_f32(), any_f32(), any_f32(), any_f32(), any_f32(), any_f32(), any::<bool>(), 0u8..4).prop_map(
        |(dt, vx, vz, t, rho, om, n, weight, sane)| {
            // Mix plausible and arbitrary values so that sequences reach every level.
            let thrust = if weight {
                Thrust::Weight { mass_kg: if sane > 0 { MASS } else { t }, load_factor: if sane > 1 { 1.0 } else { n } }
            } else {
                Thrust::Newtons(if sane > 0 { MASS * G } else { t })
            };
            let inputs = Inputs {
                vx_m_s: vx,
                vz_m_s: vz / 4.0,
                thrust,
                density_kg_m3: if sane > 0 { RHO } else { rho },
                rotor_speed_rad_s: if sane > 0 { OMEGA } else { om },
            };
            (if sane > 2 { 0.05 } else { dt }, inputs)
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]
    /// Any f32 input sequence never panics, and an unusable sample never yields Clear.
    #[test]
    fn update_never_panics_and_unusable_is_never_clear(seq in proptest::collection::vec(any_inputs(), 1..40)) {
        let mut m = dauphin();
        for (dt, inputs) in seq {
            let out = m.update(dt, &inputs);
            if out.input_flags.is_unusable() {
                prop_assert_ne!(out.level, AlertLevel::Clear);
                prop_assert_eq!(out.raw_level, AlertLevel::Invalid);
            } else {
                prop_assert!(out.eta.is_finite() && out.mu_bar.is_finite() && out.criteria.warning.nu.is_finite() && out.criteria.caution.z_w_per_s.is_finite());
            }
        }
    }
}

/// The monitor configured with Johnson's 2005 model: Warning exactly inside his zero-damping
/// region (μ̄ = 0: −1.5 < η < −0.45), never Caution.
#[test]
fn monitor_with_johnson_2005() {
    let model = Model::Johnson2005(Johnson2005 { kappa: 1.0, f: 1.0 });
    let m = Monitor::with_comparison_model(MonitorConfig::DAUPHIN, model).unwrap();
    assert!(m.boundaries().caution.empty);
    let (e, x) = m.boundaries().warning.interval(0.0).unwrap();
    assert!((e + 0.45).abs() < 2e-3 && (x + 1.5).abs() < 2e-3, "({e}, {x})");
    for (eta, want) in [
        (0.0, AlertLevel::Clear),
        (-0.4, AlertLevel::Clear),
        (-0.5, AlertLevel::Warning),
        (-1.4, AlertLevel::Warning),
        (-1.6, AlertLevel::Clear),
    ] {
        assert_eq!(m.clone().update(0.1, &at(0.0, eta)).raw_level, want, "eta {eta}");
    }
}

/// The comparison-model monitor (ground studies) refuses the RVM, whose monitor is built from
/// boundary tables, and says so.
#[test]
fn comparison_model_monitor_refuses_the_rvm() {
    let rvm = Model::Rvm(vrs_monitor::RvmConstants::CALIBRATED);
    let e = Monitor::with_comparison_model(MonitorConfig::DAUPHIN, rvm).map(|_| ()).unwrap_err();
    assert_eq!(e, ConfigError::ModelNotSupported);
    assert!(e.to_string().contains("boundary tables"), "{e}");
}

/// A sudden thrust change (load factor 1 → 1.5 at a steady −5 m/s descent, V_x 3 m/s, so η
/// and C_T jump), with each tracking: the tracked criteria carry `TRACKING` until they settle,
/// settle within 8 samples at every sample (8 Newton steps) and within 45 staggered (one step
/// per count per five samples: 8 cycles, plus the cycle under way at the step), and then agree
/// with the f64 reference's root at the new point to 5.4e-4 (the tables' share, ≤ 2.4e-4 by
/// `tests/rvm_reference.rs`, plus the tracker's 1e-4 · ν stop).
#[test]
fn tracking_recovers_from_a_thrust_step() {
    use vrs_monitor::Status;
    for (tracking, bound) in [(Tracking::EverySample, 8), (Tracking::Staggered, 45)] {
        let mut m = monitors::monitor(MonitorConfig { tracking, ..MonitorConfig::DAUPHIN });
        let input = |n: f32| Inputs {
            vx_m_s: 3.0,
            vz_m_s: -5.0,
            thrust: Thrust::Weight { mass_kg: MASS, load_factor: n },
            density_kg_m3: RHO,
            rotor_speed_rad_s: OMEGA,
        };
        let mut last = m.update(0.02, &input(1.0));
        for _ in 0..150 {
            last = m.update(0.02, &input(1.0));
        }
        assert!(!last.criteria.warning.status.contains(Status::TRACKING), "{tracking:?}: not settled before the step");
        let mut settled_after = None;
        for k in 1..=100 {
            last = m.update(0.02, &input(1.5));
            let tracking_flag = last.criteria.warning.status.contains(Status::TRACKING)
                || last.criteria.caution.status.contains(Status::TRACKING);
            if !tracking_flag && settled_after.is_none() {
                settled_after = Some(k);
            }
        }
        let n = settled_after.expect("settles");
        // Every sample: the criteria are this sample's, flagged until settled. Staggered: until a
        // step at the new point completes the criteria are the last completed step's, at the
        // old point, with that step's flags.
        if tracking == Tracking::EverySample {
            assert!(n > 1, "{tracking:?}: the first sample after the step must be flagged");
        }
        assert!(n <= bound, "{tracking:?}: settled after {n} samples");
        for (rings, got) in [(2usize, last.criteria.warning.nu), (3, last.criteria.caution.nu)] {
            let r = reference_model::reference(vrs_monitor::RvmConstants::CALIBRATED, rings, 4).solve(
                f64::from(last.eta),
                f64::from(last.mu_bar),
                f64::from(last.ct),
            );
            let e = r.roots.iter().map(|x| (f64::from(got) - x).abs()).fold(f64::INFINITY, f64::min);
            assert!(e < 5.4e-4, "{tracking:?} N = {rings}: {got} vs reference roots {:?}", r.roots);
        }
        report::report("monitor", &format!("thrust step 1 → 1.5 g, {tracking:?}: criteria settled after {n} samples"));
    }
}

/// The velocity filter (`MonitorConfig::velocity_filter_s`) is the first-order low-pass it says,
/// started as the running mean: its n-th sample x gives y ← y + a (x − y) with
/// a = max(dt / (τ + dt), 1 / n), restated here in f64 over a start at −0.3 V_h, a hover sample
/// and a step to −8 m/s for 100 samples, to f32 rounding (1e-5 m/s); with τ = 0 the samples pass
/// unfiltered; the first sample starts it at its own value.
#[test]
fn velocity_filter_is_the_first_order_low_pass() {
    let dt = 0.02f32;
    for tau in [0.0f32, 0.5] {
        let mut m = monitors::monitor(MonitorConfig { velocity_filter_s: tau, ..MonitorConfig::DAUPHIN });
        let vh = MonitorConfig::DAUPHIN.rotor.hover_induced_velocity_m_s(3500.0 * G, 1.225);
        let first = m.update(dt, &at(0.0, -0.3));
        assert!((first.eta - -0.3).abs() < 1e-6, "the first sample starts the filter: {}", first.eta);
        let gain = |n: usize| {
            let a = if tau > 0.0 { f64::from(dt) / f64::from(tau + dt) } else { 1.0 };
            a.max(1.0 / n as f64)
        };
        m.update(dt, &at(0.0, 0.0));
        let mut y = -0.3 * f64::from(vh) * (1.0 - gain(2)); // after the hover sample
        for k in 1..=100 {
            let o = m.update(dt, &at(0.0, -8.0 / vh));
            y += gain(k + 2) * (-8.0 - y);
            let got = f64::from(o.eta * o.v_h_m_s);
            assert!((got - y).abs() < 1e-5, "tau {tau}, sample {k}: V_z {got} against {y}");
        }
    }
    let bad = MonitorConfig { velocity_filter_s: 6.0, ..MonitorConfig::DAUPHIN };
    let e = vrs_monitor::Monitor::new(bad, monitors::tables(&MonitorConfig::DAUPHIN)).unwrap_err();
    assert!(e.to_string().contains("velocity_filter_s"), "{e}");
}
