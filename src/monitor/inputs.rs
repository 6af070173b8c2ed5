//! The monitor's inputs, their accepted ranges, and the flags that say which were rejected
//! (MODEL.md §4). Checked once per sample ([`check`]); a rejected input makes the sample
//! unusable, never a panic.

use crate::monitor::G;

/// Thrust input: measured, or from mass and load factor.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Thrust {
    /// Rotor thrust, N.
    Newtons(f32),
    /// Thrust = mass · g · load factor.
    Weight {
        /// Mass, kg.
        mass_kg: f32,
        /// Load factor n (1 in steady flight).
        load_factor: f32,
    },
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

/// Which inputs were rejected, and why (a [`bitflags`] set over `u16`; serialised as the bits).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct InputFlags(u16);

bitflags::bitflags! {
    impl InputFlags: u16 {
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
    }
}

impl InputFlags {
    /// Flags that make a sample unusable.
    const UNUSABLE: InputFlags = InputFlags(0x3FF);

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
