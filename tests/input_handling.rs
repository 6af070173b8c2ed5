//! The firmware path's handling of bad time steps, unusable inputs and malformed table words:
//! each reproducer a reviewer reported, as a test named for what it checks.
//!
//! - An invalid time step (NaN, 0, negative, infinite, over 10 s) keeps the velocity filter,
//!   the dV_z/dt filter and the alert timers on the last valid step: the sample's outputs are
//!   those of the same sample at the last valid dt, bit for bit, but for the `DT_INVALID` flag.
//! - Each kind of unusable input has its own flag; the criteria of an unusable sample say "no
//!   sample" (`Status::INPUTS_UNUSABLE`), never "not finite" for a finite value.
//! - Every word of the tables a check refuses is named as itself.

use vrs_monitor::{
    BoundaryTables, ConfigError, InputFlags, Inputs, MonitorConfig, Outputs, Status, TablesError, Thrust, G,
    TABLE_WORDS,
};

mod monitors;

fn sample(vx: f32, vz: f32) -> Inputs {
    Inputs {
        vx_m_s: vx,
        vz_m_s: vz,
        thrust: Thrust::Weight { mass_kg: 3500.0, load_factor: 1.0 },
        density_kg_m3: 1.225,
        rotor_speed_rad_s: 36.65,
    }
}

/// `a` and `b` equal bit for bit in every value (NaN equal to NaN), flags aside.
fn same_but_flags(a: &Outputs, b: &Outputs) -> bool {
    let c = |x: &vrs_monitor::Criterion, y: &vrs_monitor::Criterion| {
        [x.nu, x.eta_plus_nu, x.one_plus_nu_eta, x.z_w_per_s].map(f32::to_bits)
            == [y.nu, y.eta_plus_nu, y.one_plus_nu_eta, y.z_w_per_s].map(f32::to_bits)
            && x.descent_margin_m_s.map(f32::to_bits) == y.descent_margin_m_s.map(f32::to_bits)
            && x.forward_speed_to_exit_m_s.map(f32::to_bits) == y.forward_speed_to_exit_m_s.map(f32::to_bits)
            && (x.inside, x.status) == (y.inside, y.status)
    };
    (a.level, a.raw_level, a.johnson_2005_inside) == (b.level, b.raw_level, b.johnson_2005_inside)
        && [a.eta, a.mu_bar, a.v_h_m_s, a.ct, a.vz_rate_m_s2].map(f32::to_bits)
            == [b.eta, b.mu_bar, b.v_h_m_s, b.ct, b.vz_rate_m_s2].map(f32::to_bits)
        && a.time_to_warning_s.map(f32::to_bits) == b.time_to_warning_s.map(f32::to_bits)
        && c(&a.criteria.warning, &b.criteria.warning)
        && c(&a.criteria.caution, &b.criteria.caution)
}

/// 3 s at −2 m/s, then a step to −8 m/s whose second sample has the time step `bad_dt`; then
/// 3 s more. Returns the run with `bad_dt` and the run with 0.02 s there, sample by sample.
fn step_runs(bad_dt: f32) -> (Vec<Outputs>, Vec<Outputs>) {
    let run = |dt_at_step: f32| {
        let mut m = monitors::dauphin();
        let mut out = Vec::new();
        for k in 0..300 {
            let vz = if k < 150 { -2.0 } else { -8.0 };
            let dt = if k == 151 { dt_at_step } else { 0.02 };
            out.push(m.update(dt, &sample(1.0, vz)));
        }
        out
    };
    (run(bad_dt), run(0.02))
}

/// The reproducer: at 50 Hz with the 0.5 s filter, one sample with a NaN time step moved the
/// filtered V_z from −2.23 straight to −8.0 (the filter restarted at the raw sample). It must
/// move as with the last valid step (to about −2.45), and every later output must be the
/// clean run's.
#[test]
fn a_nan_time_step_keeps_the_velocity_filter() {
    let (bad, good) = step_runs(f32::NAN);
    let vz = |o: &Outputs| o.eta * o.v_h_m_s;
    assert!((vz(&bad[150]) + 2.23).abs() < 0.01, "filtered V_z after the first −8 sample: {}", vz(&bad[150]));
    assert!(bad[151].input_flags.contains(InputFlags::DT_INVALID));
    assert!(vz(&bad[151]) > -2.6, "the NaN-dt sample restarted the filter: V_z {}", vz(&bad[151]));
    for k in 0..300 {
        assert!(same_but_flags(&bad[k], &good[k]), "sample {k}: {:?}\n  vs {:?}", bad[k], good[k]);
    }
}

/// A duplicate timestamp (dt = 0) neither restarts the filter at the raw sample nor lets the
/// sample through unfiltered: the sample counts as one at the last valid step.
#[test]
fn a_duplicate_timestamp_keeps_the_velocity_filter() {
    let (bad, good) = step_runs(0.0);
    assert!(bad[151].input_flags.contains(InputFlags::DT_INVALID));
    for k in 0..300 {
        assert!(same_but_flags(&bad[k], &good[k]), "sample {k}: {:?}\n  vs {:?}", bad[k], good[k]);
    }
}

/// The other invalid steps (negative, infinite, longer than 10 s) do the same.
#[test]
fn every_invalid_time_step_runs_on_the_last_valid_one() {
    for dt in [-0.02, f32::INFINITY, f32::NEG_INFINITY, 11.0, 1.0e-9] {
        let (bad, good) = step_runs(dt);
        assert!(bad[151].input_flags.contains(InputFlags::DT_INVALID), "dt {dt}");
        for k in 0..300 {
            assert!(same_but_flags(&bad[k], &good[k]), "dt {dt}, sample {k}");
        }
    }
}

/// The dV_z/dt filter too: a NaN step inside a steady deceleration leaves the rate as the
/// clean run's (it restarted the rate from the next sample's difference).
#[test]
fn an_invalid_time_step_keeps_the_vertical_acceleration_filter() {
    let run = |bad: f32| {
        let mut m = monitors::dauphin();
        let mut last = None;
        for k in 0..200 {
            let dt = if k == 100 { bad } else { 0.02 };
            last = Some(m.update(dt, &sample(1.0, -0.01 * k as f32)));
        }
        last.unwrap()
    };
    assert_eq!(run(f32::NAN).vz_rate_m_s2.to_bits(), run(0.02).vz_rate_m_s2.to_bits());
}

/// Before any valid step there is no clock: the first sample (dt 0, as replay and the FMU give
/// it) starts the filter at its own value.
#[test]
fn the_first_sample_starts_the_filter() {
    let mut m = monitors::dauphin();
    let o = m.update(0.0, &sample(1.0, -4.0));
    assert!(o.input_flags.contains(InputFlags::DT_INVALID));
    assert!((o.eta * o.v_h_m_s + 4.0).abs() < 1e-5, "V_z {}", o.eta * o.v_h_m_s);
}

/// The reproducer: a density of 5.0 kg/m³ was flagged "not finite" in the criteria. Each kind
/// of unusable input has its own input flag, and the criteria of an unusable sample carry
/// `INPUTS_UNUSABLE` only.
#[test]
fn an_out_of_range_density_is_not_called_not_finite() {
    let mut m = monitors::dauphin();
    m.update(0.02, &sample(1.0, -2.0));
    let o = m.update(0.02, &Inputs { density_kg_m3: 5.0, ..sample(1.0, -2.0) });
    // The monitor's own states (holding, warming up) aside, the density's flag alone.
    let own = InputFlags::HOLDING_LAST_LEVEL | InputFlags::WARMING_UP;
    assert_eq!(o.input_flags & !own, InputFlags::DENSITY_OUT_OF_RANGE);
    for c in [&o.criteria.warning, &o.criteria.caution] {
        assert_eq!(c.status, Status::INPUTS_UNUSABLE, "criteria status of an out-of-range density");
        assert!(!c.status.contains(Status::INPUT_NOT_FINITE));
    }
}

/// Each unusable input, one at a time: exactly its own flag.
#[test]
fn each_unusable_input_has_its_own_flag() {
    let weight = |mass_kg, load_factor| Thrust::Weight { mass_kg, load_factor };
    let base = sample(1.0, -2.0);
    let cases: [(Inputs, InputFlags); 14] = [
        (Inputs { vx_m_s: f32::NAN, ..base }, InputFlags::VX_NOT_FINITE),
        (Inputs { vx_m_s: 151.0, ..base }, InputFlags::VX_OUT_OF_RANGE),
        (Inputs { vz_m_s: f32::INFINITY, ..base }, InputFlags::VZ_NOT_FINITE),
        (Inputs { vz_m_s: -151.0, ..base }, InputFlags::VZ_OUT_OF_RANGE),
        (Inputs { thrust: Thrust::Newtons(f32::NAN), ..base }, InputFlags::THRUST_NOT_FINITE),
        (Inputs { thrust: Thrust::Newtons(0.0), ..base }, InputFlags::THRUST_OUT_OF_RANGE),
        (Inputs { thrust: Thrust::Newtons(-3500.0 * G), ..base }, InputFlags::THRUST_OUT_OF_RANGE),
        (Inputs { thrust: weight(f32::NAN, 1.0), ..base }, InputFlags::THRUST_NOT_FINITE),
        (Inputs { thrust: weight(3500.0, 9.0), ..base }, InputFlags::THRUST_OUT_OF_RANGE),
        (Inputs { density_kg_m3: f32::NAN, ..base }, InputFlags::DENSITY_NOT_FINITE),
        (Inputs { density_kg_m3: 0.0, ..base }, InputFlags::DENSITY_OUT_OF_RANGE),
        (Inputs { rotor_speed_rad_s: f32::NEG_INFINITY, ..base }, InputFlags::ROTOR_SPEED_NOT_FINITE),
        (Inputs { rotor_speed_rad_s: 100.0, ..base }, InputFlags::ROTOR_SPEED_OUT_OF_RANGE),
        (Inputs { rotor_speed_rad_s: 0.0, ..base }, InputFlags::ROTOR_SPEED_OUT_OF_RANGE),
    ];
    for (inputs, flag) in cases {
        let mut m = monitors::dauphin();
        let o = m.update(0.02, &inputs);
        assert_eq!(o.input_flags, flag, "{inputs:?}");
        assert_eq!(o.criteria.warning.status, Status::INPUTS_UNUSABLE, "{inputs:?}");
        assert!(o.eta.is_nan() && o.criteria.warning.nu.is_nan(), "no value for an unusable sample");
    }
}

/// CRC-32 (IEEE) of every word but the last, by the `crc` crate.
fn crc_of(words: &[u32; TABLE_WORDS]) -> u32 {
    let crc = crc::Crc::<u32>::new(&crc::CRC_32_ISO_HDLC);
    let mut d = crc.digest();
    for w in &words[..TABLE_WORDS - 1] {
        d.update(&w.to_le_bytes());
    }
    d.finalize()
}

/// The reproducer: an out-of-range word 17 (k_x of (M11)) was reported as word 10. Every rotor
/// and constant word set outside its field's range (with the CRC made valid) is named as
/// itself.
#[test]
fn every_rotor_and_constant_word_is_named() {
    let good = monitors::tables(&MonitorConfig::DAUPHIN).words();
    // A value outside each field's range: rotor words 4–9, constant words 10–17.
    let bad: [(usize, u32); 14] = [
        (4, 0.05f32.to_bits()),  // radius_m below 0.1
        (5, 1),                  // blades below 2
        (6, 0.5f32.to_bits()),   // solidity above 0.3
        (7, 9.0f32.to_bits()),   // lift slope above 7
        (8, 0.3f32.to_bits()),   // twist above 0.2
        (9, 0.5f32.to_bits()),   // rotor speed below 1
        (10, 1.5f32.to_bits()),  // k_gamma above 1
        (11, 0.1f32.to_bits()),  // nu_peak below 0.5
        (12, 0.0f32.to_bits()),  // eta_peak above −0.5
        (13, 2.0f32.to_bits()),  // core_radius above 1
        (14, 0.1f32.to_bits()),  // spacing_factor below 0.25
        (15, 1.5f32.to_bits()),  // axial_strength above 1
        (16, 0.75f32.to_bits()), // in_plane_age_offset above 0.5
        (17, 0.2f32.to_bits()),  // in_plane_transport below 0.5
    ];
    for (word, value) in bad {
        let mut w = good;
        w[word] = value;
        w[TABLE_WORDS - 1] = crc_of(&w);
        let t: &'static BoundaryTables = Box::leak(Box::new(BoundaryTables::from_words(w)));
        let e = vrs_monitor::Monitor::new(MonitorConfig::DAUPHIN, t).map(|_| ()).unwrap_err();
        assert_eq!(e, ConfigError::Tables(TablesError::Malformed { word: word as u16 }), "word {word}");
    }
}
