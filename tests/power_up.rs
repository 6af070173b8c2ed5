//! No alert from a cold or forgotten state (REQ-AL-5, REQ-AL-6; docs/monitor.md "Alert rules", rule 5, and "The
//! velocity filter"): after power-up, or a dropout longer than the hold, the monitor shows no
//! alert until the persistence the rules ask of any other change has been seen, and says it is
//! warming up meanwhile; a monitor that powers up inside the VRS still warns, after the entry
//! time.

mod monitors;

use vrs_monitor::{AlertLevel, InputFlags, Inputs, MonitorConfig, Thrust};

const DT_S: f32 = 0.02;
const MASS_KG: f32 = 2000.0;

fn inputs(vx_m_s: f32, vz_m_s: f32) -> Inputs {
    Inputs {
        vx_m_s,
        vz_m_s,
        thrust: Thrust::Weight { mass_kg: MASS_KG, load_factor: 1.0 },
        density_kg_m3: 1.225,
        rotor_speed_rad_s: MonitorConfig::DAUPHIN.rotor.rotor_speed_rad_s,
    }
}

/// The reported start-up: a vertical descent at −1.5 m/s (normal flight, clear of the Caution
/// region at 2000 kg), 50 Hz, whose first sample is a noisy one (V_x 1.167, V_z −3.136, inside
/// the Caution region). The levels shown over 5 s.
fn noisy_first_sample(m: &mut vrs_monitor::Monitor<'_>, samples: usize) -> Vec<(AlertLevel, InputFlags)> {
    (0..samples)
        .map(|i| {
            let x = if i == 0 { inputs(1.167, -3.136) } else { inputs(0.0, -1.5) };
            let o = m.update(DT_S, &x);
            (o.level, o.input_flags)
        })
        .collect()
}

#[test]
fn a_noisy_first_sample_raises_no_caution() {
    let mut m = monitors::dauphin();
    // The first sample is inside the Caution region on its own (its raw level): the case.
    let mut probe = monitors::dauphin();
    assert_eq!(probe.update(DT_S, &inputs(1.167, -3.136)).raw_level, AlertLevel::Caution);
    let shown = noisy_first_sample(&mut m, 250);
    let alerts: Vec<usize> =
        (0..shown.len()).filter(|&i| matches!(shown[i].0, AlertLevel::Caution | AlertLevel::Warning)).collect();
    assert!(alerts.is_empty(), "Caution or Warning shown at samples {alerts:?}");
    // Warming up (Invalid, flagged) for the entry time, then Clear.
    let entry = MonitorConfig::DAUPHIN.hysteresis.entry_s;
    let warm = (entry / DT_S).round() as usize;
    for (i, (level, flags)) in shown.iter().enumerate() {
        if i < warm {
            assert_eq!((*level, flags.contains(InputFlags::WARMING_UP)), (AlertLevel::Invalid, true), "sample {i}");
        } else {
            assert_eq!((*level, flags.contains(InputFlags::WARMING_UP)), (AlertLevel::Clear, false), "sample {i}");
        }
    }
}

#[test]
fn a_noisy_sample_after_a_long_dropout_raises_no_caution() {
    let mut m = monitors::dauphin();
    let levels: Vec<AlertLevel> = (0..250).map(|_| m.update(DT_S, &inputs(0.0, -1.5)).level).collect();
    assert_eq!(levels.last(), Some(&AlertLevel::Clear));
    // A dropout longer than the hold (NaN airspeed): the state is forgotten.
    let hold = MonitorConfig::DAUPHIN.hysteresis.invalid_hold_s;
    let dropout = (hold / DT_S).round() as usize + 10;
    for _ in 0..dropout {
        m.update(DT_S, &inputs(f32::NAN, f32::NAN));
    }
    assert_eq!(m.update(DT_S, &inputs(f32::NAN, f32::NAN)).level, AlertLevel::Invalid);
    let shown = noisy_first_sample(&mut m, 250);
    // Warming up again: the state before the dropout is forgotten, filter included.
    assert_eq!((shown[0].0, shown[0].1.contains(InputFlags::WARMING_UP)), (AlertLevel::Invalid, true));
    assert!(shown.iter().all(|s| !matches!(s.0, AlertLevel::Caution | AlertLevel::Warning)), "{shown:?}");
    assert_eq!(shown.last().map(|s| s.0), Some(AlertLevel::Clear));
}

/// Powering up in a deep VRS descent (−9 m/s vertical at 2000 kg, η ≈ −1.0, inside the Warning
/// region from the first sample): Warning shown at the entry time, not later (the bound
/// docs/monitor.md states), and nothing lower shown before it.
#[test]
fn powering_up_inside_the_vrs_warns_after_the_entry_time() {
    let mut m = monitors::dauphin();
    let entry = MonitorConfig::DAUPHIN.hysteresis.entry_s;
    let warm = (entry / DT_S).round() as usize;
    for i in 0..=warm {
        let o = m.update(DT_S, &inputs(0.0, -9.0));
        assert_eq!(o.raw_level, AlertLevel::Warning, "sample {i}");
        let want = if i < warm { AlertLevel::Invalid } else { AlertLevel::Warning };
        assert_eq!(o.level, want, "sample {i}");
    }
}
