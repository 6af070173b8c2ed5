//! The verdict does not depend on the tracking, and the monitor is a pure function of its
//! inputs (docs/requirements.md, REQ-DT-2 and REQ-DT-3): a staggered and an every-sample
//! Dauphin monitor fed the same samples show the same levels, margins and exit speeds, bit for
//! bit; and a copy of a monitor taken mid-flight continues exactly as the original.

mod monitors;

use vrs_monitor::{Inputs, Outputs, Thrust};

/// A descent through the regions and back with pseudo-random noise (a fixed linear congruential
/// sequence: the same samples on every run), unusable samples every 97th.
fn samples() -> Vec<(f32, Inputs)> {
    let mut state = 12345u32;
    let mut noise = move || {
        state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (state >> 8) as f32 / (1u32 << 24) as f32 - 0.5
    };
    (0..3000)
        .map(|k| {
            let t = k as f32 * 0.02;
            // Hover, a descent to −10 m/s over 30 s at a slowly rising forward speed, and back.
            let vz = -10.0 * (t / 30.0).min(2.0 - t / 30.0).max(0.0) + noise();
            let vx = 0.2 * t + noise();
            let inputs = Inputs {
                vx_m_s: if k % 97 == 96 { f32::NAN } else { vx },
                vz_m_s: vz,
                thrust: Thrust::Weight { mass_kg: 3200.0 + 10.0 * noise(), load_factor: 1.0 },
                density_kg_m3: 1.225,
                rotor_speed_rad_s: 36.65,
            };
            (0.02, inputs)
        })
        .collect()
}

/// Everything that comes from the boundary tables and the alert logic, as bits.
fn verdict(o: &Outputs) -> Vec<u32> {
    let bits = |v: Option<f32>| v.map_or(u32::MAX, f32::to_bits);
    let mut v = vec![o.level as u32, o.raw_level as u32, o.input_flags.bits(), o.eta.to_bits(), o.mu_bar.to_bits()];
    for c in [&o.criteria.warning, &o.criteria.caution] {
        v.extend([u32::from(c.inside), bits(c.descent_margin_m_s), bits(c.forward_speed_to_exit_m_s)]);
    }
    v.extend([u32::from(o.johnson_2005_inside), bits(o.time_to_warning_s)]);
    v
}

#[test]
fn the_verdict_is_the_same_with_either_tracking() {
    let (mut staggered, mut every) = (monitors::dauphin(), monitors::dauphin_every_sample());
    let mut levels = [0usize; 4];
    for (k, (dt, x)) in samples().iter().enumerate() {
        let (a, b) = (staggered.update(*dt, x), every.update(*dt, x));
        assert_eq!(verdict(&a), verdict(&b), "sample {k}");
        levels[a.level as usize] += 1;
    }
    // The samples visit every level (else the comparison would prove little).
    assert!(levels.iter().all(|n| *n > 0), "levels shown: {levels:?}");
}

#[test]
fn a_copy_continues_as_the_original() {
    let s = samples();
    let mut m = monitors::dauphin();
    for (dt, x) in &s[..1500] {
        m.update(*dt, x);
    }
    let mut copy = m.clone();
    for (k, (dt, x)) in s[1500..].iter().enumerate() {
        let (a, b) = (m.update(*dt, x), copy.update(*dt, x));
        assert_eq!(format!("{a:?}"), format!("{b:?}"), "sample {k} after the copy");
    }
}
