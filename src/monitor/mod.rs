//! # The monitor: what firmware calls (MODEL.md §4)
//!
//! Configured and validated once ([`MonitorConfig`] → [`Monitor`] or [`RvmMonitor`], typed
//! [`ConfigError`]s), then [`Monitor::update`] classifies each sample against the N = 2
//! ("Warning") and N = 3 ("Caution") heave-stability boundaries and feeds the alert logic
//! ([`alert`]) the time step; the verdict comes back beside the criteria it rests on (margins,
//! Z_w, ν). `update` never panics, never allocates, never reports `Clear` for an unusable
//! input, and costs the same for every valid sample: the inflow roots are tracked from sample to
//! sample by a fixed number of Newton steps ([`RvmInflows`]), and the verdict comes from the
//! boundary tables alone. [`frames`] turns navigation data into the rotor-frame airspeed the
//! monitor takes.

pub mod alert;
pub mod frames;

use crate::inflow::models::ComparisonModel;
use crate::inflow::params::{ParamError, RvmConfig, RvmConstants};
use crate::inflow::rvm::RingVortexModel;
use crate::inflow::InflowModel;
use crate::inflow::{FlightPoint, InflowSolution, RootChoice};
use crate::monitor::alert::AlertLogic;
pub use crate::monitor::alert::{AlertLevel, Hysteresis};
use crate::rotor::{Rotor, RotorError};
use crate::stability::boundary::RegionTable;
use crate::stability::heave_stability;
use crate::Status;

/// Standard gravity, m/s².
pub const G: f32 = 9.80665;
/// Highest region entry accepted, V_z / V_h: a model whose heave-unstable region reaches above
/// it (a descent slower than 0.1 V_h, 1.2 m/s on the Dauphin, where no VRS has been observed;
/// Johnson's 2005 entry is −0.45) is refused ([`ConfigError::UnstableNearHover`]).
pub const HOVER_CLEARANCE_ETA: f32 = -0.1;
/// Budget of the monitor's state, bytes (issue #3); checked at compile time below.
pub const STATE_BUDGET_BYTES: usize = 512;

/// The inflow model the monitor uses.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum MonitorModel {
    /// The RVM with these constants: Warning inside the N = 2 region, Caution inside N = 3.
    Rvm(RvmConstants),
    /// A comparison model: Warning inside its own heave-unstable region; it has no advance
    /// warning, so `Caution` never appears.
    Comparison(ComparisonModel),
}

/// Everything the monitor is configured with.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MonitorConfig {
    /// The main rotor.
    pub rotor: Rotor,
    /// The inflow model (the RVM with [`RvmConstants::CALIBRATED`] by default).
    pub model: MonitorModel,
    /// Nominal mass, kg (0.1 ..= 1e5): sets the boundary's C_T, and Z_w when only thrust is
    /// measured.
    pub nominal_mass_kg: f32,
    /// Nominal air density, kg/m³ (0.3 ..= 1.5), for the boundary's C_T.
    pub nominal_density_kg_m3: f32,
    /// Hysteresis times.
    pub hysteresis: Hysteresis,
    /// Time constant of the low-pass filter on dV_z/dt, s (0.05 ..= 10).
    pub accel_filter_s: f32,
}

impl MonitorConfig {
    /// The Dauphin SA 365N (MODEL.md §8) at 3500 kg, sea level, calibrated constants,
    /// 1 s entry / 2 s exit hysteresis, 1 s invalid hold, 1 s acceleration filter.
    pub const DAUPHIN: MonitorConfig = MonitorConfig {
        rotor: Rotor::DAUPHIN,
        model: MonitorModel::Rvm(RvmConstants::CALIBRATED),
        nominal_mass_kg: 3500.0,
        nominal_density_kg_m3: 1.225,
        hysteresis: Hysteresis { entry_s: 1.0, exit_s: 2.0, invalid_hold_s: 1.0 },
        accel_filter_s: 1.0,
    };
}

/// Why a configuration was rejected.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum ConfigError {
    /// A rotor field.
    Rotor(RotorError),
    /// A model constant.
    Model(ParamError),
    /// The monitor type does not take this model ([`RvmInflows`] takes the RVM only).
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

impl core::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            ConfigError::Rotor(e) => write!(f, "rotor: {e}"),
            ConfigError::Model(e) => write!(f, "model: {e}"),
            ConfigError::ModelNotSupported => f.write_str("model: this monitor type takes the RVM only"),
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

fn check(name: &'static str, value: f32, min: f32, max: f32) -> Result<(), ConfigError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange { name, value, min, max })
    }
}

/// Refuses a boundary table whose region reaches above [`HOVER_CLEARANCE_ETA`] (configuration
/// time only; kept out of line so that the firmware image carries one copy).
#[inline(never)]
fn check_clear_of_hover(t: &RegionTable) -> Result<(), ConfigError> {
    if t.empty {
        return Ok(());
    }
    let step = t.mu_bar_max / (crate::stability::boundary::BOUNDARY_NODES - 1) as f32;
    for (i, &eta_entry) in t.eta_entry.iter().enumerate() {
        if eta_entry > HOVER_CLEARANCE_ETA {
            return Err(ConfigError::UnstableNearHover { eta_entry, mu_bar: step * i as f32 });
        }
    }
    Ok(())
}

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

/// Which inputs were rejected, and why (bit set).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct InputFlags(u16);

impl InputFlags {
    /// V_x is NaN or infinite.
    pub const VX_NOT_FINITE: InputFlags = InputFlags(1 << 0);
    /// |V_x| > 150 m/s.
    pub const VX_OUT_OF_RANGE: InputFlags = InputFlags(1 << 1);
    /// V_z is NaN or infinite.
    pub const VZ_NOT_FINITE: InputFlags = InputFlags(1 << 2);
    /// |V_z| > 150 m/s.
    pub const VZ_OUT_OF_RANGE: InputFlags = InputFlags(1 << 3);
    /// Thrust (or mass, or load factor) is NaN or infinite.
    pub const THRUST_NOT_FINITE: InputFlags = InputFlags(1 << 4);
    /// Thrust, mass or load factor outside its range (zero or negative included).
    pub const THRUST_OUT_OF_RANGE: InputFlags = InputFlags(1 << 5);
    /// Density is NaN or infinite.
    pub const DENSITY_NOT_FINITE: InputFlags = InputFlags(1 << 6);
    /// Density outside 0.3 ..= 1.5 kg/m³ (zero or negative included).
    pub const DENSITY_OUT_OF_RANGE: InputFlags = InputFlags(1 << 7);
    /// Rotor speed is NaN or infinite.
    pub const ROTOR_SPEED_NOT_FINITE: InputFlags = InputFlags(1 << 8);
    /// Rotor speed outside 0.3 ..= 2 × nominal.
    pub const ROTOR_SPEED_OUT_OF_RANGE: InputFlags = InputFlags(1 << 9);
    /// dt is NaN, ≤ 0 or > 10 s: the sample is still classified and the alert timers advance
    /// by the last valid dt (before any valid dt there is no clock; see [`crate::monitor::alert`]).
    pub const DT_INVALID: InputFlags = InputFlags(1 << 10);
    /// η, μ̄ or C_T was outside the model's range and was clamped (the level is still valid).
    pub const MODEL_INPUT_CLAMPED: InputFlags = InputFlags(1 << 11);
    /// Inputs are unusable and the last valid level is being held (at most `invalid_hold_s`).
    pub const HOLDING_LAST_LEVEL: InputFlags = InputFlags(1 << 12);

    /// All flags with their names.
    pub const NAMED: [(InputFlags, &'static str); 13] = [
        (InputFlags::VX_NOT_FINITE, "vx_not_finite"),
        (InputFlags::VX_OUT_OF_RANGE, "vx_out_of_range"),
        (InputFlags::VZ_NOT_FINITE, "vz_not_finite"),
        (InputFlags::VZ_OUT_OF_RANGE, "vz_out_of_range"),
        (InputFlags::THRUST_NOT_FINITE, "thrust_not_finite"),
        (InputFlags::THRUST_OUT_OF_RANGE, "thrust_out_of_range"),
        (InputFlags::DENSITY_NOT_FINITE, "density_not_finite"),
        (InputFlags::DENSITY_OUT_OF_RANGE, "density_out_of_range"),
        (InputFlags::ROTOR_SPEED_NOT_FINITE, "rotor_speed_not_finite"),
        (InputFlags::ROTOR_SPEED_OUT_OF_RANGE, "rotor_speed_out_of_range"),
        (InputFlags::DT_INVALID, "dt_invalid"),
        (InputFlags::MODEL_INPUT_CLAMPED, "model_input_clamped"),
        (InputFlags::HOLDING_LAST_LEVEL, "holding_last_level"),
    ];
    /// Flags that make a sample unusable.
    const UNUSABLE: u16 = 0x3FF;

    /// Raw bits.
    pub const fn bits(self) -> u16 {
        self.0
    }
    /// True when every flag of `other` is set.
    pub const fn contains(self, other: InputFlags) -> bool {
        self.0 & other.0 == other.0
    }
    /// True when no flag is set.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }
    /// True when a flag that makes the sample unusable is set.
    pub const fn is_unusable(self) -> bool {
        self.0 & Self::UNUSABLE != 0
    }
    fn set(&mut self, f: InputFlags, cond: bool) {
        if cond {
            self.0 |= f.0;
        }
    }
}

/// The inflow and heave criteria for one ring count at the current point.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RingCriteria {
    /// ν = V_i / V_h (M3).
    pub nu: f32,
    /// η + ν, total normalised flow through the disk.
    pub eta_plus_nu: f32,
    /// 1 + ν_η = d(η + ν)/dη (negative: unstable).
    pub one_plus_nu_eta: f32,
    /// Z_w of (M7), 1/s (positive: unstable).
    pub z_w_per_s: f32,
    /// Inside this ring count's boundary table.
    pub inside: bool,
    /// Descent-rate increase, at the current V_x, until this region is entered, m/s: 0 inside,
    /// None where no region exists at this V_x or the rotor is already past it (faster).
    pub descent_margin_m_s: Option<f32>,
    /// Forward-speed increase, at the current V_z, that takes the rotor out of this region,
    /// m/s: 0 when outside; None inside a region still open at the table's end (flagged
    /// [`Status::REGION_OPEN`]).
    pub forward_speed_to_exit_m_s: Option<f32>,
    /// Model flags of the inflow solution, and [`Status::REGION_OPEN`].
    pub status: Status,
}

impl RingCriteria {
    const UNKNOWN: RingCriteria = RingCriteria {
        nu: f32::NAN,
        eta_plus_nu: f32::NAN,
        one_plus_nu_eta: f32::NAN,
        z_w_per_s: f32::NAN,
        inside: false,
        descent_margin_m_s: None,
        forward_speed_to_exit_m_s: None,
        status: Status::INPUT_NOT_FINITE,
    };

    /// The Caution criteria made to contain the Warning region `inner` (docs/monitor.md "Alert rules":
    /// Warning ⊆ Caution by construction). The tables already nest at the Caution table's
    /// nodes ([`RegionTable::enclose`]); between them a point inside `inner` counts as inside
    /// here too; the descent margin is the smaller of the two, the exit speed the larger.
    fn enclosing(mut self, inner: &RingCriteria) -> RingCriteria {
        self.descent_margin_m_s = match (self.descent_margin_m_s, inner.descent_margin_m_s) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        if inner.inside {
            self.inside = true;
            self.forward_speed_to_exit_m_s = match (self.forward_speed_to_exit_m_s, inner.forward_speed_to_exit_m_s) {
                (Some(a), Some(b)) => Some(a.max(b)),
                _ => None,
            };
            self.status = self.status.with_if(Status::REGION_OPEN, inner.status.contains(Status::REGION_OPEN));
        }
        self
    }
}

/// What [`Monitor::update`] returns.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Outputs {
    /// The level shown (after hysteresis).
    pub level: AlertLevel,
    /// The level of this sample alone (before hysteresis).
    pub raw_level: AlertLevel,
    /// η = V_z / V_h (NaN when inputs are unusable).
    pub eta: f32,
    /// μ̄ = |V_x| / V_h.
    pub mu_bar: f32,
    /// V_h = sqrt(T / (2 ρ A)), m/s.
    pub v_h_m_s: f32,
    /// C_T.
    pub ct: f32,
    /// Criteria with N = 2 (Warning boundary).
    pub rings_2: RingCriteria,
    /// Criteria with N = 3 (Caution boundary), which contain the Warning region: `inside` also
    /// where `rings_2.inside` is (docs/monitor.md "Warning ⊆ Caution"); for a comparison model, the same
    /// model as `rings_2` with an empty region of its own.
    pub rings_3: RingCriteria,
    /// Filtered dV_z/dt, m/s² (negative: descent rate increasing).
    pub vz_rate_m_s2: f32,
    /// Predicted time until Warning at the filtered vertical acceleration, s: 0 inside the
    /// Warning region, None when not converging on it.
    pub time_to_warning_s: Option<f32>,
    /// Rejected inputs and why.
    pub input_flags: InputFlags,
}

/// The inflow evaluation behind a [`Monitor`]: built once from the configuration (with the
/// two boundary tables), then asked for the N = 2 and N = 3 solutions at each valid sample.
/// [`AnyInflows`] (the default) takes every [`MonitorModel`]; [`RvmInflows`] takes the RVM
/// only, so firmware that uses `Monitor<RvmInflows>` links no comparison model.
pub trait Inflows: Clone + core::fmt::Debug + Sized {
    /// Validates `model` for a rotor with `blades` blades and builds the inflow state and the
    /// (N = 2, N = 3) boundary tables at C_T = `ct` (σa = solidity × lift slope).
    fn build(
        model: &MonitorModel,
        blades: u8,
        sigma_a: f32,
        ct: f32,
    ) -> Result<(Self, RegionTable, RegionTable), ConfigError>;
    /// The (N = 2, N = 3) solutions at `point` (a comparison model gives its one solution
    /// twice).
    fn evaluate(&mut self, point: FlightPoint) -> (InflowSolution, InflowSolution);
}

/// The RVM with N = 2 and N = 3 rings on the fixed-cost path: the tracked (P13) baselines at
/// (η, μ̄) and (η, 0) ([`RingVortexModel::track_baseline`]) and one tracked ring step per ring count
/// ([`RingVortexModel::track`]) per sample, each continued from the previous sample's root.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RvmInflows {
    rings_2: RingVortexModel,
    rings_3: RingVortexModel,
    nu0: f32,
    nu0_axial: f32,
    nu_2: f32,
    nu_3: f32,
}

impl Inflows for RvmInflows {
    fn build(
        model: &MonitorModel,
        blades: u8,
        sigma_a: f32,
        ct: f32,
    ) -> Result<(Self, RegionTable, RegionTable), ConfigError> {
        let MonitorModel::Rvm(constants) = *model else {
            return Err(ConfigError::ModelNotSupported);
        };
        let model = |rings| RingVortexModel::new(RvmConfig { constants, rings, blades }).map_err(ConfigError::Model);
        let (rings_2, rings_3) = (model(2)?, model(3)?);
        let warning = RegionTable::compute(&rings_2, sigma_a, ct);
        let mut caution = RegionTable::compute(&rings_3, sigma_a, ct);
        caution.enclose(&warning);
        Ok((
            RvmInflows { rings_2, rings_3, nu0: f32::NAN, nu0_axial: f32::NAN, nu_2: f32::NAN, nu_3: f32::NAN },
            warning,
            caution,
        ))
    }

    fn evaluate(&mut self, point: FlightPoint) -> (InflowSolution, InflowSolution) {
        // Fixed cost: one tracked (P13) baseline at (η, μ̄) and one at (η, 0) for (M9), shared
        // by both ring counts (same constants), one ring step each.
        let (base, axial, offset) = self.rings_2.track_baseline(point, self.nu0, self.nu0_axial);
        let s2 = self.rings_2.track(point, self.nu_2, &base, &offset);
        let s3 = self.rings_3.track(point, self.nu_3, &base, &offset);
        (self.nu0, self.nu0_axial, self.nu_2, self.nu_3) = (base.nu, axial.nu, s2.nu, s3.nu);
        (s2, s3)
    }
}

/// Any [`MonitorModel`]: the RVM as [`RvmInflows`], or a comparison model solved in full at
/// each sample (continued from the previous root).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum AnyInflows {
    /// The RVM.
    Rvm(RvmInflows),
    /// A comparison model and its previous root.
    Comparison(ComparisonModel, f32),
}

impl Inflows for AnyInflows {
    fn build(
        model: &MonitorModel,
        blades: u8,
        sigma_a: f32,
        ct: f32,
    ) -> Result<(Self, RegionTable, RegionTable), ConfigError> {
        match model {
            MonitorModel::Rvm(_) => {
                RvmInflows::build(model, blades, sigma_a, ct).map(|(m, t2, t3)| (AnyInflows::Rvm(m), t2, t3))
            }
            MonitorModel::Comparison(m) => {
                m.validate().map_err(ConfigError::Model)?;
                Ok((AnyInflows::Comparison(*m, f32::NAN), RegionTable::compute(m, sigma_a, ct), RegionTable::EMPTY))
            }
        }
    }

    fn evaluate(&mut self, point: FlightPoint) -> (InflowSolution, InflowSolution) {
        match self {
            AnyInflows::Rvm(m) => m.evaluate(point),
            AnyInflows::Comparison(m, prev) => {
                let choice = RootChoice::Near(*prev);
                let s = m.solve(point, choice);
                *prev = s.nu;
                (s, s)
            }
        }
    }
}

/// The monitor: configuration, the inflow state, the two boundary tables, and the filter and
/// hysteresis state. `I` chooses the models it accepts (see [`Inflows`]).
#[derive(Clone, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Monitor<I: Inflows = AnyInflows> {
    config: MonitorConfig,
    inflows: I,
    boundary_2: RegionTable,
    boundary_3: RegionTable,
    alert: AlertLogic,
    prev_vz: f32,
    vz_rate: f32,
}

const _: () = assert!(core::mem::size_of::<Monitor>() <= STATE_BUDGET_BYTES, "Monitor exceeds its 512-byte budget");
const _: () =
    assert!(core::mem::size_of::<Monitor<RvmInflows>>() <= STATE_BUDGET_BYTES, "Monitor exceeds its 512-byte budget");

impl Monitor {
    /// Validates `config` (each error names the field and its range) and builds the N = 2 and
    /// N = 3 boundary tables at the nominal C_T (about 10^4 inflow solves; see docs/timing-and-memory.md for the
    /// measured cost).
    pub fn new(config: MonitorConfig) -> Result<Monitor, ConfigError> {
        Monitor::build(config)
    }
}

/// A monitor that takes the RVM only and links no comparison model (for firmware).
pub type RvmMonitor = Monitor<RvmInflows>;

impl RvmMonitor {
    /// As [`Monitor::new`], for the RVM only: a comparison model is refused with
    /// [`ConfigError::ModelNotSupported`].
    pub fn new_rvm(config: MonitorConfig) -> Result<RvmMonitor, ConfigError> {
        Monitor::build(config)
    }
}

impl<I: Inflows> Monitor<I> {
    fn build(config: MonitorConfig) -> Result<Self, ConfigError> {
        config.rotor.validate().map_err(ConfigError::Rotor)?;
        check("nominal_mass_kg", config.nominal_mass_kg, 0.1, 1.0e5)?;
        check("nominal_density_kg_m3", config.nominal_density_kg_m3, 0.3, 1.5)?;
        check("hysteresis.entry_s", config.hysteresis.entry_s, 0.0, 10.0)?;
        check("hysteresis.exit_s", config.hysteresis.exit_s, 0.0, 30.0)?;
        check("hysteresis.invalid_hold_s", config.hysteresis.invalid_hold_s, 0.0, 10.0)?;
        check("accel_filter_s", config.accel_filter_s, 0.05, 10.0)?;
        let r = &config.rotor;
        let ct = r.thrust_coefficient(config.nominal_mass_kg * G, config.nominal_density_kg_m3, r.rotor_speed_rad_s);
        check(
            "nominal C_T (from mass, density, rotor)",
            ct,
            crate::support::limits::CT_MIN,
            crate::support::limits::CT_MAX,
        )?;
        let sigma_a = r.solidity * r.lift_slope_per_rad;
        let (inflows, boundary_2, boundary_3) = I::build(&config.model, r.blades, sigma_a, ct)?;
        check_clear_of_hover(&boundary_2)?;
        check_clear_of_hover(&boundary_3)?;
        Ok(Self {
            config,
            inflows,
            boundary_2,
            boundary_3,
            alert: AlertLogic::new(&config.hysteresis),
            prev_vz: f32::NAN,
            vz_rate: 0.0,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &MonitorConfig {
        &self.config
    }

    /// The Warning (N = 2) boundary table.
    pub fn warning_boundary(&self) -> &RegionTable {
        &self.boundary_2
    }

    /// The Caution (N = 3) boundary table.
    pub fn caution_boundary(&self) -> &RegionTable {
        &self.boundary_3
    }

    /// The level currently shown.
    pub fn level(&self) -> AlertLevel {
        self.alert.level()
    }

    /// The level of (μ̄, η) by the boundary tables alone: Warning inside N = 2, Caution inside
    /// N = 3, else Clear.
    pub fn classify(&self, mu_bar: f32, eta: f32) -> AlertLevel {
        if self.boundary_2.contains(mu_bar, eta) {
            AlertLevel::Warning
        } else if self.boundary_3.contains(mu_bar, eta) {
            AlertLevel::Caution
        } else {
            AlertLevel::Clear
        }
    }

    fn check_inputs(&self, dt_s: f32, i: &Inputs) -> (InputFlags, f32) {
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
        let nominal = self.config.rotor.rotor_speed_rad_s;
        let (lo, hi) = input_range::ROTOR_SPEED_FRACTION;
        f.set(InputFlags::ROTOR_SPEED_NOT_FINITE, !i.rotor_speed_rad_s.is_finite());
        f.set(
            InputFlags::ROTOR_SPEED_OUT_OF_RANGE,
            i.rotor_speed_rad_s.is_finite() && !within(i.rotor_speed_rad_s, (lo * nominal, hi * nominal)),
        );
        f.set(InputFlags::DT_INVALID, !within(dt_s, input_range::DT_S));
        (f, thrust)
    }

    /// Processes one sample taken `dt_s` seconds after the previous one. Never panics. The
    /// level shown follows the alert rules of [`crate::monitor::alert`] (per-threshold hysteresis;
    /// an unusable sample holds a Caution or Warning for at most `invalid_hold_s` and never
    /// yields `Clear`; `Invalid` before the first usable sample).
    pub fn update(&mut self, dt_s: f32, inputs: &Inputs) -> Outputs {
        let (mut flags, thrust_n) = self.check_inputs(dt_s, inputs);
        let dt = (!flags.contains(InputFlags::DT_INVALID)).then_some(dt_s);
        if flags.is_unusable() {
            return self.unusable(dt, flags);
        }
        let r = &self.config.rotor;
        let rho = inputs.density_kg_m3;
        let omega = inputs.rotor_speed_rad_s;
        let v_h = r.hover_induced_velocity_m_s(thrust_n, rho);
        let ct = r.thrust_coefficient(thrust_n, rho, omega);
        let eta = inputs.vz_m_s / v_h;
        let mu_bar = libm::fabsf(inputs.vx_m_s) / v_h;
        let mass = match inputs.thrust {
            Thrust::Weight { mass_kg, .. } => mass_kg,
            Thrust::Newtons(_) => self.config.nominal_mass_kg,
        };
        let point = FlightPoint { eta, mu_bar, ct };
        let (s2, s3) = self.inflows.evaluate(point);
        flags.set(InputFlags::MODEL_INPUT_CLAMPED, s2.status.contains(Status::INPUT_CLAMPED));
        let (area, tip, sigma_a) = (r.disk_area_m2(), omega * r.radius_m, r.solidity * r.lift_slope_per_rad);
        let criteria = |s: &InflowSolution, table: &RegionTable| {
            let h = heave_stability(rho, area, tip, sigma_a, ct, mass, s);
            // One interval lookup gives the verdict and both margins.
            let p = table.position(s.mu_bar, s.eta);
            let descent_margin_m_s = match p.interval {
                Some((entry, exit)) if s.eta > exit => Some(if s.eta >= entry { (s.eta - entry) * v_h } else { 0.0 }),
                _ => None,
            };
            RingCriteria {
                nu: s.nu,
                eta_plus_nu: s.eta_plus_nu,
                one_plus_nu_eta: h.one_plus_nu_eta,
                z_w_per_s: h.z_w_per_s,
                inside: p.inside,
                descent_margin_m_s,
                forward_speed_to_exit_m_s: p.mu_bar_to_leave.map(|m| (m - s.mu_bar) * v_h),
                status: s.status.with_if(Status::REGION_OPEN, p.inside && p.mu_bar_to_leave.is_none()),
            }
        };
        let rings_2 = criteria(&s2, &self.boundary_2);
        let rings_3 = criteria(&s3, &self.boundary_3).enclosing(&rings_2);
        let raw = if rings_2.inside {
            AlertLevel::Warning
        } else if rings_3.inside {
            AlertLevel::Caution
        } else {
            AlertLevel::Clear
        };
        self.filter_vz(dt.unwrap_or(0.0), inputs.vz_m_s);
        let shown = self.alert.step(dt, Some(raw));
        let time_to_warning_s = match rings_2.descent_margin_m_s {
            Some(m) if m <= 0.0 => Some(0.0),
            // A subnormal rate can make the quotient infinite: no prediction then.
            Some(m) if self.vz_rate < 0.0 => Some(m / -self.vz_rate).filter(|t| t.is_finite()),
            _ => None,
        };
        Outputs {
            level: shown.level,
            raw_level: raw,
            eta: s2.eta,
            mu_bar: s2.mu_bar,
            v_h_m_s: v_h,
            ct,
            rings_2,
            rings_3,
            vz_rate_m_s2: self.vz_rate,
            time_to_warning_s,
            input_flags: flags,
        }
    }

    fn filter_vz(&mut self, dt: f32, vz: f32) {
        if self.prev_vz.is_finite() && dt > 0.0 {
            let raw = (vz - self.prev_vz) / dt;
            let a = dt / (self.config.accel_filter_s + dt);
            self.vz_rate += a * (raw - self.vz_rate);
        }
        self.prev_vz = vz;
    }

    fn unusable(&mut self, dt: Option<f32>, mut flags: InputFlags) -> Outputs {
        self.prev_vz = f32::NAN;
        let shown = self.alert.step(dt, None);
        flags.set(InputFlags::HOLDING_LAST_LEVEL, shown.holding);
        Outputs {
            level: shown.level,
            raw_level: AlertLevel::Invalid,
            eta: f32::NAN,
            mu_bar: f32::NAN,
            v_h_m_s: f32::NAN,
            ct: f32::NAN,
            rings_2: RingCriteria::UNKNOWN,
            rings_3: RingCriteria::UNKNOWN,
            vz_rate_m_s2: f32::NAN,
            time_to_warning_s: None,
            input_flags: flags,
        }
    }
}
