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

/// Sample `i` as the C ABI takes it (`VrsInputs`, ffi/include/vrs_monitor.h), with its dt first,
/// as 32-bit words: dt, vx, vz (f32 bits), the thrust source (an integer: 1 measured, 2 the
/// weight), thrust, mass, load factor, density, rotor speed (f32 bits; NaN where the source
/// does not use the field).
pub fn c_abi_row(i: usize) -> [u32; 9] {
    let (_, dt, x) = sample(i);
    let (source, thrust, mass, load_factor) = x.thrust.to_source();
    [
        dt.to_bits(),
        x.vx_m_s.to_bits(),
        x.vz_m_s.to_bits(),
        source,
        thrust.to_bits(),
        mass.to_bits(),
        load_factor.to_bits(),
        x.density_kg_m3.to_bits(),
        x.rotor_speed_rad_s.to_bits(),
    ]
}

/// Samples of each contract descent ([`contract`]).
pub const CONTRACT_LEN: usize = 1500;
/// The contract descents' sample period, s (their times are k · this, computed in f64).
pub const CONTRACT_DT_S: f64 = 0.02;

/// Which thrust a contract descent gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContractThrust {
    /// A measured thrust (`thrust_n`): its bad samples include 0, negative, NaN, infinite.
    Measured,
    /// The weight (`mass_kg`, `load_factor`): bad masses and load factors.
    Weight,
}

/// Sample `i` of the contract descent every interface is checked on (the C ABI, the FMU,
/// Python, `host-sim replay`, the Rust crate: the same values, bit for bit, and the same
/// flags): 30 s at 50 Hz on the Dauphin at 3500 kg — hover, a descent at 2 m/s forward to
/// 12 m/s down (through Caution and Warning), a recovery by forward speed to 15 m/s — with a
/// bad sample of each kind every 37 samples (NaN, infinite and out-of-range speeds, a thrust
/// of 0, negative, NaN or infinite, or a bad mass or load factor, bad densities and rotor
/// speeds) and a 1.5 s run of unusable samples (longer than the 1 s hold). Returns (time, s;
/// inputs); time is `i · CONTRACT_DT_S` in f64, so dt is the f32 of a difference of those.
pub fn contract(thrust: ContractThrust, i: usize) -> (f64, Inputs) {
    let t = i as f64 * CONTRACT_DT_S;
    let tf = t as f32;
    // The flight: hover 2 s, descent ramp 0.6 m/s² to 12 m/s down at 2 m/s forward, hold, then
    // forward speed +1.5 m/s² to 15 m/s while the descent eases.
    let vz = if tf < 2.0 {
        0.0
    } else if tf < 22.0 {
        -(0.6 * (tf - 2.0)).min(12.0)
    } else {
        -12.0 + 0.8 * (tf - 22.0)
    };
    let vx = if tf < 22.0 { 2.0 } else { (2.0 + 1.5 * (tf - 22.0)).min(15.0) };
    let good = |vx: f32, vz: f32| Inputs {
        vx_m_s: vx,
        vz_m_s: vz,
        thrust: match thrust {
            ContractThrust::Measured => Thrust::Newtons(3500.0 * vrs_monitor::G),
            ContractThrust::Weight => Thrust::Weight { mass_kg: 3500.0, load_factor: 1.0 },
        },
        density_kg_m3: 1.225,
        rotor_speed_rad_s: 36.65,
    };
    let mut x = good(vx, vz);
    // 1.5 s of NaN density: the hold ends and the level reads Invalid.
    if (1000..1075).contains(&i) {
        x.density_kg_m3 = f32::NAN;
        return (t, x);
    }
    if i % 37 != 36 {
        return (t, x);
    }
    let bad_thrust = |k: usize| match (thrust, k % 4) {
        (ContractThrust::Measured, 0) => Thrust::Newtons(0.0),
        (ContractThrust::Measured, 1) => Thrust::Newtons(-1000.0),
        (ContractThrust::Measured, 2) => Thrust::Newtons(f32::NAN),
        (ContractThrust::Measured, _) => Thrust::Newtons(f32::INFINITY),
        (ContractThrust::Weight, 0) => Thrust::Weight { mass_kg: 0.0, load_factor: 1.0 },
        (ContractThrust::Weight, 1) => Thrust::Weight { mass_kg: f32::NAN, load_factor: 1.0 },
        (ContractThrust::Weight, 2) => Thrust::Weight { mass_kg: 3500.0, load_factor: 9.0 },
        (ContractThrust::Weight, _) => Thrust::Weight { mass_kg: 3500.0, load_factor: f32::NEG_INFINITY },
    };
    let k = i / 37;
    match k % 12 {
        0 => x.vx_m_s = f32::NAN,
        1 => x.vx_m_s = 200.0,
        2 => x.vz_m_s = f32::NEG_INFINITY,
        3 => x.vz_m_s = -151.0,
        4..=7 => x.thrust = bad_thrust(k / 12 + k % 12),
        8 => x.density_kg_m3 = 5.0,
        9 => x.density_kg_m3 = 0.1,
        10 => x.rotor_speed_rad_s = 0.0,
        _ => x.rotor_speed_rad_s = f32::NAN,
    }
    (t, x)
}
