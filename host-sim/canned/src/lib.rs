//! The canned descent profile replayed on the target (host-sim/firmware) and on the host
//! (`host-sim target-bench`, `grid-dump`, `callgrind`, the benchmarks): one crate, so the inputs
//! are identical everywhere. Seven input classes of `PER_CLASS` updates each, 50 Hz; Dauphin at
//! 3500 kg, sea level, 36.65 rad/s.
#![no_std]
#![forbid(unsafe_code)]

use vrs_monitor::{Inputs, Thrust};

/// Input classes, in profile order.
pub const CLASSES: [&str; 7] = ["hover", "climb", "vrs_entry", "deep_vrs", "windmill_brake", "high_speed", "invalid"];
/// Updates per class.
pub const PER_CLASS: usize = 20;
/// Total updates.
pub const LEN: usize = CLASSES.len() * PER_CLASS;
/// Time step, s.
pub const DT_S: f32 = 0.02;

/// Sample `i` (0 ≤ i < LEN): (class index, dt, inputs).
pub fn sample(i: usize) -> (usize, f32, Inputs) {
    let class = i / PER_CLASS;
    let k = (i % PER_CLASS) as f32;
    let (vx, vz, density) = match class {
        0 => (0.0, 0.0, 1.225),
        1 => (2.0, 3.0, 1.225),
        2 => (1.0, -3.0 - 0.2 * k, 1.225),
        3 => (0.5, -12.0 - 0.05 * k, 1.225),
        4 => (0.0, -30.0 - 0.1 * k, 1.225),
        5 => (40.0 + 0.1 * k, -5.0, 1.225),
        _ => (0.0, -8.0, f32::NAN),
    };
    let inputs = Inputs {
        vx_m_s: vx,
        vz_m_s: vz,
        thrust: Thrust::Weight { mass_kg: 3500.0, load_factor: 1.0 },
        density_kg_m3: density,
        rotor_speed_rad_s: 36.65,
    };
    (class, DT_S, inputs)
}

/// Sample `i` as the C ABI takes it (`VrsInputs`, ffi/include/vrs_monitor.h), with its dt first:
/// dt, vx, vz, thrust (0: not measured, from the weight), mass, load factor, density, rotor
/// speed.
pub fn c_abi_row(i: usize) -> [f32; 8] {
    let (_, dt, x) = sample(i);
    let (thrust, mass, load_factor) = match x.thrust {
        Thrust::Newtons(t) => (t, 0.0, 0.0),
        Thrust::Weight { mass_kg, load_factor } => (0.0, mass_kg, load_factor),
    };
    [dt, x.vx_m_s, x.vz_m_s, thrust, mass, load_factor, x.density_kg_m3, x.rotor_speed_rad_s]
}
