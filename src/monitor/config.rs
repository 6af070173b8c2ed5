//! What the monitor is configured with, and why a configuration is refused (MODEL.md §4).
//! Validated once, at [`crate::Monitor::new`]; each error names the field and its range.

use crate::inflow::params::{ParamError, RvmConstants};
use crate::monitor::alert::Hysteresis;
use crate::monitor::boundaries::TablesError;
use crate::monitor::tracker::Tracking;
use crate::monitor::G;
use crate::rotor::{Rotor, RotorError};
use crate::stability::boundary::{RegionTable, BOUNDARY_NODES};
use crate::support::limits;

/// Highest region entry accepted, V_z / V_h: a model whose heave-unstable region reaches above
/// it (a descent slower than 0.1 V_h, 1.2 m/s on the Dauphin, where no VRS has been observed;
/// Johnson's 2005 entry is −0.45) is refused ([`ConfigError::UnstableNearHover`]).
pub const HOVER_CLEARANCE_ETA: f32 = -0.1;

/// Everything the monitor is configured with.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MonitorConfig {
    /// The main rotor.
    pub rotor: Rotor,
    /// The RVM's constants ([`RvmConstants::CALIBRATED`] by default): Warning inside the
    /// N = 2 region, Caution inside N = 3. The boundary tables must be generated for them.
    pub constants: RvmConstants,
    /// When the inflow criteria are advanced ([`Tracking`]: staggered over five samples, the
    /// budgeted update, or every sample).
    pub tracking: Tracking,
    /// Nominal mass, kg (0.1 ..= 1e5): sets the boundary's C_T, and Z_w when only thrust is
    /// measured.
    pub nominal_mass_kg: f32,
    /// Nominal air density, kg/m³ (0.3 ..= 1.5), for the boundary's C_T.
    pub nominal_density_kg_m3: f32,
    /// Hysteresis times.
    pub hysteresis: Hysteresis,
    /// Time constant of the first-order low-pass filter on the measured V_x and V_z, s
    /// (0 ..= 5; 0: none): the verdict, the margins and dV_z/dt are those of the filtered
    /// velocities, so that sensor noise is averaged over about this time (docs/monitor.md,
    /// "Sensor noise").
    pub velocity_filter_s: f32,
    /// Time constant of the low-pass filter on dV_z/dt, s (0.05 ..= 10).
    pub accel_filter_s: f32,
    /// The flight conditions the aircraft operates in: the C_T range that ground-generated
    /// boundary tables must cover ([`MonitorConfig::ct_range`]).
    pub operating: OperatingRange,
}

/// The operating envelope, as (lowest, highest) pairs inside the input ranges
/// ([`crate::monitor::input_range`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct OperatingRange {
    /// Mass, kg.
    pub mass_kg: (f32, f32),
    /// Air density, kg/m³.
    pub density_kg_m3: (f32, f32),
    /// Load factor n.
    pub load_factor: (f32, f32),
    /// Rotor speed as a fraction of the nominal.
    pub rotor_speed_fraction: (f32, f32),
}

impl MonitorConfig {
    /// The Dauphin SA 365N (MODEL.md §8) at 3500 kg, sea level, calibrated constants, the
    /// staggered tracking, 1 s entry / 2 s exit hysteresis, 1 s invalid hold, 1 s acceleration
    /// filter, an envelope of 2000–5500 kg, 0.7–1.4 kg/m³, load factor 0.8–1.5 and rotor speed
    /// ±5 %.
    pub const DAUPHIN: MonitorConfig = MonitorConfig {
        rotor: Rotor::DAUPHIN,
        constants: RvmConstants::CALIBRATED,
        tracking: Tracking::Staggered,
        nominal_mass_kg: 3500.0,
        nominal_density_kg_m3: 1.225,
        hysteresis: Hysteresis { entry_s: 1.0, exit_s: 2.0, invalid_hold_s: 1.0 },
        velocity_filter_s: 0.5,
        accel_filter_s: 1.0,
        operating: OperatingRange {
            mass_kg: (2000.0, 5500.0),
            density_kg_m3: (0.7, 1.4),
            load_factor: (0.8, 1.5),
            rotor_speed_fraction: (0.95, 1.05),
        },
    };

    /// The C_T range of [`MonitorConfig::operating`]: lightest, slowest-loaded, densest and
    /// fastest-turning to the opposite corner.
    pub fn ct_range(&self) -> (f32, f32) {
        let (r, o) = (&self.rotor, &self.operating);
        let omega = r.rotor_speed_rad_s;
        let ct = |m: f32, n: f32, rho: f32, w: f32| r.thrust_coefficient(m * G * n, rho, w * omega);
        (
            ct(o.mass_kg.0, o.load_factor.0, o.density_kg_m3.1, o.rotor_speed_fraction.1),
            ct(o.mass_kg.1, o.load_factor.1, o.density_kg_m3.0, o.rotor_speed_fraction.0),
        )
    }

    /// Checks every field but the model constants (the monitor checks those when it builds the
    /// model) and returns the nominal C_T.
    pub fn validate(&self) -> Result<f32, ConfigError> {
        self.rotor.validate().map_err(ConfigError::Rotor)?;
        check("nominal_mass_kg", self.nominal_mass_kg, 0.1, 1.0e5)?;
        check("nominal_density_kg_m3", self.nominal_density_kg_m3, 0.3, 1.5)?;
        check("hysteresis.entry_s", self.hysteresis.entry_s, 0.0, 10.0)?;
        check("hysteresis.exit_s", self.hysteresis.exit_s, 0.0, 30.0)?;
        check("hysteresis.invalid_hold_s", self.hysteresis.invalid_hold_s, 0.0, 10.0)?;
        check("velocity_filter_s", self.velocity_filter_s, 0.0, 5.0)?;
        check("accel_filter_s", self.accel_filter_s, 0.05, 10.0)?;
        let o = &self.operating;
        use crate::monitor::input_range as ir;
        check_pair("operating.mass_kg", o.mass_kg, ir::MASS_KG)?;
        check_pair("operating.density_kg_m3", o.density_kg_m3, ir::DENSITY_KG_M3)?;
        check_pair("operating.load_factor", o.load_factor, ir::LOAD_FACTOR)?;
        check_pair("operating.rotor_speed_fraction", o.rotor_speed_fraction, ir::ROTOR_SPEED_FRACTION)?;

        let r = &self.rotor;
        let ct = r.thrust_coefficient(self.nominal_mass_kg * G, self.nominal_density_kg_m3, r.rotor_speed_rad_s);
        check("nominal C_T (from mass, density, rotor)", ct, limits::CT_MIN, limits::CT_MAX)?;
        let (lo, hi) = self.ct_range();
        check("operating C_T, lowest", lo, limits::CT_MIN, limits::CT_MAX)?;
        check("operating C_T, highest", hi, limits::CT_MIN, limits::CT_MAX)?;
        Ok(ct)
    }
}

/// Why a configuration was rejected.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum ConfigError {
    /// A rotor field.
    Rotor(RotorError),
    /// A model constant.
    Model(ParamError),
    /// Boundary tables refused ([`crate::Monitor::new`]).
    Tables(TablesError),
    /// A comparison-model monitor was asked for the RVM (with the `comparison-models`
    /// feature; the RVM's monitor is [`crate::Monitor::new`], with boundary tables).
    ModelNotSupported,
    /// The model's heave-unstable region reaches up to η = `eta_entry` > [`HOVER_CLEARANCE_ETA`]
    /// (at μ̄ = `mu_bar`): a model that calls hover or a near-hover descent unstable gives no
    /// usable boundary (Leishman's polynomial: its slope at η = 0 is −1.125, so 1 + ν_η < 0
    /// for −0.05 < η < 0 at every μ̄).
    UnstableNearHover {
        /// Entry of the region, V_z / V_h.
        eta_entry: f32,
        /// Where, V_x / V_h.
        mu_bar: f32,
    },
    /// A monitor field (`name` = `value` outside [`min`, `max`]).
    OutOfRange {
        /// Field name.
        name: &'static str,
        /// Value given.
        value: f32,
        /// Smallest accepted.
        min: f32,
        /// Largest accepted.
        max: f32,
    },
}

impl From<ParamError> for ConfigError {
    fn from(e: ParamError) -> ConfigError {
        ConfigError::Model(e)
    }
}

impl core::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            ConfigError::Rotor(e) => write!(f, "rotor: {e}"),
            ConfigError::Model(e) => write!(f, "model: {e}"),
            ConfigError::Tables(e) => write!(f, "{e}"),
            ConfigError::ModelNotSupported => {
                f.write_str("model: the RVM's monitor is built from boundary tables (Monitor::new)")
            }
            ConfigError::UnstableNearHover { eta_entry, mu_bar } => write!(
                f,
                "model: heave unstable near hover (region entry at V_z/V_h = {eta_entry} at V_x/V_h = {mu_bar}, \
                 above {HOVER_CLEARANCE_ETA}): no usable VRS boundary"
            ),
            ConfigError::OutOfRange { name, value, min, max } => {
                write!(f, "{name} = {value} is outside the accepted range [{min}, {max}]")
            }
        }
    }
}

impl core::error::Error for ConfigError {}

fn check(name: &'static str, value: f32, min: f32, max: f32) -> Result<(), ConfigError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange { name, value, min, max })
    }
}

/// A (lowest, highest) pair: each inside `range`, lowest ≤ highest (the highest is checked
/// against [lowest, range's top]).
fn check_pair(name: &'static str, (lo, hi): (f32, f32), range: (f32, f32)) -> Result<(), ConfigError> {
    check(name, lo, range.0, range.1)?;
    check(name, hi, lo, range.1)
}

/// Refuses a boundary table whose region reaches above [`HOVER_CLEARANCE_ETA`] (configuration
/// time only; kept out of line so that the firmware image carries one copy).
#[inline(never)]
pub(crate) fn check_clear_of_hover(t: &RegionTable) -> Result<(), ConfigError> {
    if t.empty {
        return Ok(());
    }
    for i in 0..BOUNDARY_NODES {
        let (eta_entry, _) = t.node(i);
        if eta_entry > HOVER_CLEARANCE_ETA {
            return Err(ConfigError::UnstableNearHover { eta_entry, mu_bar: t.node_mu_bar(i) });
        }
    }
    Ok(())
}
