//! The monitor's inputs, their accepted ranges, and the flags that say which were rejected
//! (MODEL.md §4). Checked once per sample ([`check`]); a rejected input makes the sample
//! unusable, never a panic.

use crate::monitor::G;

/// Thrust input: measured, or from mass and load factor. The caller says which; a measured
/// thrust is checked as such (0, negative, NaN or infinite: unusable), never replaced by the
/// weight.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Thrust {
    /// Rotor thrust, N (source [`crate::schema::THRUST_MEASURED`]).
    Newtons(f32),
    /// Thrust = mass · g · load factor (source [`crate::schema::THRUST_WEIGHT`]).
    Weight {
        /// Mass, kg.
        mass_kg: f32,
        /// Load factor n (1 in steady flight).
        load_factor: f32,
    },
    /// No valid thrust source was given (an interface's integer source code was neither
    /// measured nor weight): the sample is unusable, flagged
    /// [`InputFlags::THRUST_SOURCE_INVALID`].
    Unknown,
}

impl Thrust {
    /// The thrust that a source code of the flat schema gives
    /// ([`crate::schema::THRUST_MEASURED`]: `thrust_n`; [`crate::schema::THRUST_WEIGHT`]:
    /// `mass_kg` and `load_factor`; any other code: [`Thrust::Unknown`]). The C ABI and the FMU
    /// read their integer field through this.
    pub const fn from_source(source: u32, thrust_n: f32, mass_kg: f32, load_factor: f32) -> Thrust {
        match source {
            crate::schema::THRUST_MEASURED => Thrust::Newtons(thrust_n),
            crate::schema::THRUST_WEIGHT => Thrust::Weight { mass_kg, load_factor },
            _ => Thrust::Unknown,
        }
    }

    /// The flat schema's (thrust_source, thrust_n, mass_kg, load_factor): NaN for the fields the
    /// source does not use.
    pub const fn to_source(self) -> (u32, f32, f32, f32) {
        match self {
            Thrust::Newtons(t) => (crate::schema::THRUST_MEASURED, t, f32::NAN, f32::NAN),
            Thrust::Weight { mass_kg, load_factor } => (crate::schema::THRUST_WEIGHT, f32::NAN, mass_kg, load_factor),
            Thrust::Unknown => (0, f32::NAN, f32::NAN, f32::NAN),
        }
    }
}

/// One sample of the monitor's inputs (SI; rotor frame, see [`crate::monitor::frames`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Inputs {
    /// In-plane (edgewise) airspeed of the rotor, m/s (sign irrelevant; |V_x| ≤ 150).
    pub vx_m_s: f32,
    /// Axial airspeed along the rotor axis, m/s, positive up (climb); |V_z| ≤ 150.
    pub vz_m_s: f32,
    /// Thrust or weight.
    pub thrust: Thrust,
    /// Air density, kg/m³ (0.3 ..= 1.5).
    pub density_kg_m3: f32,
    /// Rotor speed Ω, rad/s (0.3 ..= 2 × nominal).
    pub rotor_speed_rad_s: f32,
}

/// Accepted input ranges.
pub mod input_range {
    /// |V_x|, |V_z| at most, m/s.
    pub const SPEED_MAX_M_S: f32 = 150.0;
    /// Thrust, N.
    pub const THRUST_N: (f32, f32) = (1.0e-3, 1.0e7);
    /// Mass, kg.
    pub const MASS_KG: (f32, f32) = (0.1, 1.0e5);
    /// Load factor.
    pub const LOAD_FACTOR: (f32, f32) = (0.2, 4.0);
    /// Density, kg/m³.
    pub const DENSITY_KG_M3: (f32, f32) = (0.3, 1.5);
    /// Rotor speed as a fraction of nominal.
    pub const ROTOR_SPEED_FRACTION: (f32, f32) = (0.3, 2.0);
    /// Time step, s.
    pub const DT_S: (f32, f32) = (1.0e-6, 10.0);
}

/// Which inputs were rejected, and why (a [`bitflags`] set over `u32`; serialised as the bits,
/// the C ABI's `VRS_INPUT_` constants and Python's `vrs_monitor.InputFlags`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct InputFlags(u32);

bitflags::bitflags! {
    impl InputFlags: u32 {
        /// V_x is NaN or infinite.
        const VX_NOT_FINITE = 1 << 0;
        /// |V_x| > 150 m/s.
        const VX_OUT_OF_RANGE = 1 << 1;
        /// V_z is NaN or infinite.
        const VZ_NOT_FINITE = 1 << 2;
        /// |V_z| > 150 m/s.
        const VZ_OUT_OF_RANGE = 1 << 3;
        /// Thrust (or mass, or load factor) is NaN or infinite.
        const THRUST_NOT_FINITE = 1 << 4;
        /// Thrust, mass or load factor outside its range (zero or negative included).
        const THRUST_OUT_OF_RANGE = 1 << 5;
        /// Density is NaN or infinite.
        const DENSITY_NOT_FINITE = 1 << 6;
        /// Density outside 0.3 ..= 1.5 kg/m³ (zero or negative included).
        const DENSITY_OUT_OF_RANGE = 1 << 7;
        /// Rotor speed is NaN or infinite.
        const ROTOR_SPEED_NOT_FINITE = 1 << 8;
        /// Rotor speed outside 0.3 ..= 2 × nominal.
        const ROTOR_SPEED_OUT_OF_RANGE = 1 << 9;
        /// dt is NaN, ≤ 0 or > 10 s: the sample is still classified and the alert timers
        /// advance by the last valid dt (before any valid dt there is no clock; see
        /// [`crate::monitor::alert`]).
        const DT_INVALID = 1 << 10;
        /// η, μ̄ or C_T was outside the model's range and was clamped (the level is still
        /// valid).
        const MODEL_INPUT_CLAMPED = 1 << 11;
        /// Inputs are unusable and the last valid level is being held (at most
        /// `invalid_hold_s`).
        const HOLDING_LAST_LEVEL = 1 << 12;
        /// The sample's C_T lies outside the ground-generated tables' span: the boundary of
        /// the nearer end is used (the verdict stands, for a C_T the tables do not cover).
        const CT_OUTSIDE_TABLES = 1 << 13;
        /// The thrust source was not one the interface defines (the C ABI's and the FMU's
        /// `thrust_source` neither 1, measured, nor 2, weight): the sample is unusable.
        const THRUST_SOURCE_INVALID = 1 << 14;
        /// The boundary tables no longer match their CRC-32 (re-verified one word per update
        /// while the monitor runs: a flash bit flip or a corruption of tables held in RAM):
        /// from then on every sample is unusable (latched; configure the monitor again).
        const TABLES_CORRUPTED = 1 << 15;
        /// Set by the C ABI only: the storage passed to `vrs_monitor_update` holds no monitor
        /// this library's `vrs_monitor_init` wrote (never initialised, a refused init, or
        /// another build's or layout's storage): no verdict.
        const MONITOR_NOT_INITIALISED = 1 << 16;
        /// The monitor is warming up: at start, or after a dropout longer than
        /// `invalid_hold_s`, it shows `Invalid` until the entry time has passed since the first
        /// usable sample (an alert whose evidence is complete by then is shown; see
        /// [`crate::monitor::alert`], rule 5).
        const WARMING_UP = 1 << 17;
    }
}

impl InputFlags {
    /// Flags that make a sample unusable: every input's (bits 0–9), the thrust source, the
    /// tables' corruption and uninitialised storage.
    const UNUSABLE: InputFlags = InputFlags(0x3FF | 1 << 14 | 1 << 15 | 1 << 16);

    /// True when a flag that makes the sample unusable is set.
    pub const fn is_unusable(self) -> bool {
        self.intersects(Self::UNUSABLE)
    }
}

/// Checks one sample against [`input_range`] (`nominal_rad_s`: the configured rotor speed);
/// returns the flags and the thrust, N (as given, or mass · g · load factor).
pub(crate) fn check(dt_s: f32, i: &Inputs, nominal_rad_s: f32) -> (InputFlags, f32) {
    let mut f = InputFlags::default();
    let speed = input_range::SPEED_MAX_M_S;
    f.set(InputFlags::VX_NOT_FINITE, !i.vx_m_s.is_finite());
    f.set(InputFlags::VX_OUT_OF_RANGE, i.vx_m_s.is_finite() && libm::fabsf(i.vx_m_s) > speed);
    f.set(InputFlags::VZ_NOT_FINITE, !i.vz_m_s.is_finite());
    f.set(InputFlags::VZ_OUT_OF_RANGE, i.vz_m_s.is_finite() && libm::fabsf(i.vz_m_s) > speed);
    let within = |v: f32, (lo, hi): (f32, f32)| v >= lo && v <= hi;
    let thrust = match i.thrust {
        Thrust::Newtons(t) => {
            f.set(InputFlags::THRUST_NOT_FINITE, !t.is_finite());
            f.set(InputFlags::THRUST_OUT_OF_RANGE, t.is_finite() && !within(t, input_range::THRUST_N));
            t
        }
        Thrust::Weight { mass_kg, load_factor } => {
            f.set(InputFlags::THRUST_NOT_FINITE, !mass_kg.is_finite() || !load_factor.is_finite());
            f.set(
                InputFlags::THRUST_OUT_OF_RANGE,
                (mass_kg.is_finite() && !within(mass_kg, input_range::MASS_KG))
                    || (load_factor.is_finite() && !within(load_factor, input_range::LOAD_FACTOR)),
            );
            mass_kg * G * load_factor
        }
        Thrust::Unknown => {
            f.insert(InputFlags::THRUST_SOURCE_INVALID);
            f32::NAN
        }
    };
    f.set(InputFlags::DENSITY_NOT_FINITE, !i.density_kg_m3.is_finite());
    f.set(
        InputFlags::DENSITY_OUT_OF_RANGE,
        i.density_kg_m3.is_finite() && !within(i.density_kg_m3, input_range::DENSITY_KG_M3),
    );
    let (lo, hi) = input_range::ROTOR_SPEED_FRACTION;
    f.set(InputFlags::ROTOR_SPEED_NOT_FINITE, !i.rotor_speed_rad_s.is_finite());
    f.set(
        InputFlags::ROTOR_SPEED_OUT_OF_RANGE,
        i.rotor_speed_rad_s.is_finite() && !within(i.rotor_speed_rad_s, (lo * nominal_rad_s, hi * nominal_rad_s)),
    );
    f.set(InputFlags::DT_INVALID, !within(dt_s, input_range::DT_S));
    (f, thrust)
}
