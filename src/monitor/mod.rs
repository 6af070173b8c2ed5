//! # The monitor: what firmware calls (MODEL.md §4)
//!
//! Configured and validated once ([`MonitorConfig`] → [`Monitor`] or [`RvmMonitor`], typed
//! [`ConfigError`]s), then [`Monitor::update`] checks each sample's [`Inputs`] once, classifies
//! the sample against the Warning (N = 2) and Caution (N = 3) heave-stability boundaries, and
//! feeds the alert logic ([`alert`]) the time step; the verdict comes back beside the
//! [`Criteria`] it rests on (margins, Z_w, ν). `update` never panics, never allocates, never
//! reports `Clear` for an unusable input, and costs the same for every valid sample: the inflow
//! roots are tracked from sample to sample by a fixed number of Newton steps ([`tracker`]), and
//! the verdict comes from the boundary tables alone. [`frames`] turns navigation data into the
//! rotor-frame airspeed the monitor takes.
//!
//! - [`config`]: [`MonitorConfig`], [`ConfigError`].
//! - [`inputs`]: [`Inputs`], their ranges, [`InputFlags`].
//! - [`tracker`]: the model strategy, derived from the one model choice.
//! - [`alert`]: the time hysteresis, a pure state machine fed the time step.
//! - [`outputs`]: [`Outputs`] and the per-threshold [`Criteria`].

pub mod alert;
pub mod boundaries;
pub mod config;
pub mod frames;
pub mod inputs;
pub mod outputs;
pub mod tracker;

pub use crate::monitor::alert::{AlertLevel, Hysteresis};
pub use crate::monitor::boundaries::{BoundaryTables, TablesError};
pub use crate::monitor::config::{ConfigError, MonitorConfig, OperatingRange, HOVER_CLEARANCE_ETA};
pub use crate::monitor::inputs::{input_range, InputFlags, Inputs, Thrust};
pub use crate::monitor::outputs::{Criteria, Criterion, Outputs};
pub use crate::monitor::tracker::{AnyTracker, CyclicTracker, RvmTracker, Tracker};

use crate::inflow::{FlightPoint, InflowState};
use crate::monitor::alert::AlertLogic;
use crate::monitor::config::check_clear_of_hover;
use crate::rotor::Disk;
use crate::stability::boundary::RegionTable;
use crate::stability::heave_stability_with;
use crate::support::limits::{CT_MAX, CT_MIN};
use crate::Status;

/// Standard gravity, m/s².
pub const G: f32 = 9.80665;
/// Budget of the monitor's state, bytes (issue #3); checked at compile time below.
pub const STATE_BUDGET_BYTES: usize = 512;

/// The monitor: the few configuration values a sample needs, the rotor's per-sample
/// constants, the tracker, the boundary (two tables, or a reference to the ground tables), and
/// the filter and hysteresis state. `T` chooses the models it accepts (see
/// [`tracker`]).
#[derive(Clone, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Monitor<T: Tracker = AnyTracker> {
    run: RunConstants,
    disk: Disk,
    tracker: T,
    boundaries: Boundaries,
    alert: AlertLogic,
    prev_vz: f32,
    vz_rate: f32,
}

/// The configuration values a sample uses (the rest is consumed at configuration).
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
struct RunConstants {
    /// Nominal rotor speed, rad/s (the input check's reference).
    rotor_speed_rad_s: f32,
    /// Nominal mass, kg (Z_w when only thrust is measured).
    nominal_mass_kg: f32,
    /// C_T of the nominal mass and density.
    nominal_ct: f32,
    /// Time constant of the dV_z/dt filter, s.
    accel_filter_s: f32,
}

/// Where the boundary comes from.
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
enum Boundaries {
    /// Computed at start-up for the nominal C_T.
    Nominal(Criteria<RegionTable>),
    /// Generated on the ground across C_T (in flash), blended at the samples' C_T one stage
    /// per sample ([`BoundaryTables::blend_stage`]): `current` at the C_T `ct` taken at
    /// stage 0.
    Ground {
        /// The tables.
        tables: &'static BoundaryTables,
        /// The blend in use.
        current: Criteria<RegionTable>,
        /// C_T of the blend in progress.
        ct: f32,
        /// Next stage.
        stage: u8,
    },
}

impl Boundaries {
    /// This sample's boundary: the nominal tables, or one more stage of the ground tables'
    /// blend at the samples' C_T (and whether `ct` lies outside their span).
    fn step(&mut self, ct: f32) -> (&Criteria<RegionTable>, bool) {
        match self {
            Boundaries::Nominal(b) => (b, false),
            Boundaries::Ground { tables, current, ct: blend_ct, stage } => {
                if *stage == 0 {
                    *blend_ct = ct;
                }
                tables.blend_stage(*blend_ct, *stage, current);
                *stage = (*stage + 1) % boundaries::BLEND_STAGES;
                (current, tables.outside(ct))
            }
        }
    }
}

const _: () = assert!(core::mem::size_of::<Monitor>() <= STATE_BUDGET_BYTES, "Monitor exceeds its 512-byte budget");
const _: () =
    assert!(core::mem::size_of::<RvmMonitor>() <= STATE_BUDGET_BYTES, "RvmMonitor exceeds its 512-byte budget");
const _: () =
    assert!(core::mem::size_of::<CyclicMonitor>() <= STATE_BUDGET_BYTES, "CyclicMonitor exceeds its 512-byte budget");

impl Monitor {
    /// Validates `config` (each error names the field and its range) and builds the N = 2 and
    /// N = 3 boundary tables at the nominal C_T (about 10^4 inflow solves; see
    /// docs/timing-and-memory.md for the measured cost).
    pub fn new(config: MonitorConfig) -> Result<Monitor, ConfigError> {
        Monitor::build(config)
    }
}

/// A monitor that takes the RVM only and links no comparison model (for firmware).
pub type RvmMonitor = Monitor<RvmTracker>;

impl RvmMonitor {
    /// As [`Monitor::new`], for the RVM only: a comparison model is refused with
    /// [`ConfigError::ModelNotSupported`].
    pub fn new_rvm(config: MonitorConfig) -> Result<RvmMonitor, ConfigError> {
        Monitor::build(config)
    }
}

/// The RVM monitor of the 3 000-instruction update: the criteria on a five-sample cycle
/// ([`CyclicTracker`]; the verdict every sample as with the others). For firmware, with
/// [`Monitor::from_tables`].
pub type CyclicMonitor = Monitor<CyclicTracker>;

impl<T: Tracker> Monitor<T> {
    /// A monitor whose boundary was generated on the ground (`host-sim boundary --emit
    /// rust|c`) instead of searched at start-up: checks the tables' CRC-32 and that they are
    /// for this rotor and these RVM constants and cover [`MonitorConfig::ct_range`]
    /// ([`ConfigError::Tables`] otherwise). The boundary follows the samples' C_T: the tables
    /// are blended at it one stage per sample ([`BoundaryTables::blend_stage`]), a lag of up to
    /// ten samples.
    pub fn from_tables(config: MonitorConfig, tables: &'static BoundaryTables) -> Result<Self, ConfigError> {
        let ct = config.validate()?;
        let Some(constants) = config.model.rvm() else {
            return Err(ConfigError::Tables(TablesError::ModelMismatch));
        };
        let (lo, hi) = config.ct_range();
        for (name, ct) in [("operating C_T, lowest", lo), ("operating C_T, highest", hi)] {
            if !(CT_MIN..=CT_MAX).contains(&ct) {
                return Err(ConfigError::OutOfRange { name, value: ct, min: CT_MIN, max: CT_MAX });
            }
        }
        tables.check(&config.rotor, constants, (lo, hi)).map_err(ConfigError::Tables)?;
        for (w, c) in tables.warning.iter().zip(tables.caution.iter()) {
            check_clear_of_hover(w)?;
            check_clear_of_hover(c)?;
        }
        let tracker = T::new(&config.model, config.rotor.blades)?;
        let current = tables.at(ct).0;
        Ok(Monitor::assemble(&config, ct, tracker, Boundaries::Ground { tables, current, ct, stage: 0 }))
    }

    fn build(config: MonitorConfig) -> Result<Self, ConfigError> {
        let ct = config.validate()?;
        let tracker = T::new(&config.model, config.rotor.blades)?;
        let boundaries = tracker.boundaries(config.rotor.disk().sigma_a, ct)?;
        check_clear_of_hover(&boundaries.warning)?;
        check_clear_of_hover(&boundaries.caution)?;
        Ok(Monitor::assemble(&config, ct, tracker, Boundaries::Nominal(boundaries)))
    }

    fn assemble(config: &MonitorConfig, nominal_ct: f32, tracker: T, boundaries: Boundaries) -> Self {
        Self {
            run: RunConstants {
                rotor_speed_rad_s: config.rotor.rotor_speed_rad_s,
                nominal_mass_kg: config.nominal_mass_kg,
                nominal_ct,
                accel_filter_s: config.accel_filter_s,
            },
            disk: config.rotor.disk(),
            tracker,
            boundaries,
            alert: AlertLogic::new(&config.hysteresis),
            prev_vz: f32::NAN,
            vz_rate: 0.0,
        }
    }

    /// The Warning and Caution boundary tables at C_T = `ct` (the nominal tables whatever `ct`
    /// is when they were computed at start-up) and whether `ct` lies outside the ground
    /// tables' span (then the nearer end's tables).
    pub fn boundaries_at(&self, ct: f32) -> (Criteria<RegionTable>, bool) {
        match self.boundaries {
            Boundaries::Nominal(b) => (b, false),
            Boundaries::Ground { tables, .. } => tables.at(ct),
        }
    }

    /// The Warning (N = 2) and Caution (N = 3) boundary tables at the nominal C_T (from the
    /// configuration's nominal mass and density).
    pub fn boundaries(&self) -> Criteria<RegionTable> {
        self.boundaries_at(self.run.nominal_ct).0
    }

    /// The level currently shown.
    pub fn level(&self) -> AlertLevel {
        self.alert.level()
    }

    /// The level of (μ̄, η) by the boundary tables alone: Warning inside N = 2, Caution inside
    /// N = 3, else Clear.
    pub fn classify(&self, mu_bar: f32, eta: f32) -> AlertLevel {
        let b = self.boundaries();
        if b.warning.contains(mu_bar, eta) {
            AlertLevel::Warning
        } else if b.caution.contains(mu_bar, eta) {
            AlertLevel::Caution
        } else {
            AlertLevel::Clear
        }
    }

    /// Processes one sample taken `dt_s` seconds after the previous one. Never panics. The
    /// level shown follows the alert rules of [`crate::monitor::alert`] (per-threshold hysteresis;
    /// an unusable sample holds a Caution or Warning for at most `invalid_hold_s` and never
    /// yields `Clear`; `Invalid` before the first usable sample).
    pub fn update(&mut self, dt_s: f32, inputs: &Inputs) -> Outputs {
        let (mut flags, thrust_n) = inputs::check(dt_s, inputs, self.run.rotor_speed_rad_s);
        let dt = (!flags.contains(InputFlags::DT_INVALID)).then_some(dt_s);
        if flags.is_unusable() {
            return self.unusable(dt, flags);
        }
        let rho = inputs.density_kg_m3;
        let omega = inputs.rotor_speed_rad_s;
        let v_h = self.disk.hover_induced_velocity_m_s(thrust_n, rho);
        let ct = self.disk.thrust_coefficient(thrust_n, rho, omega);
        let eta_raw = inputs.vz_m_s / v_h;
        let mu_raw = libm::fabsf(inputs.vx_m_s) / v_h;
        let mass = match inputs.thrust {
            Thrust::Weight { mass_kg, .. } => mass_kg,
            Thrust::Newtons(_) => self.run.nominal_mass_kg,
        };
        // Finite inputs inside their ranges give a finite point; checked once here all the same.
        let Ok(point) = (FlightPoint { eta: eta_raw, mu_bar: mu_raw, ct }).check() else {
            return self.unusable(dt, flags);
        };
        let s = self.tracker.evaluate(&point);
        flags.set(InputFlags::MODEL_INPUT_CLAMPED, point.status().contains(Status::INPUT_CLAMPED));
        let (tables, ct_outside) = self.boundaries.step(ct);
        flags.set(InputFlags::CT_OUTSIDE_TABLES, ct_outside);
        let (area, tip, sigma_a) = (self.disk.area_m2, self.disk.tip_speed_m_s(omega), self.disk.sigma_a);
        // The verdict and the margins at this sample's point; the inflow criteria from the
        // tracker's solution (a few samples old with `CyclicTracker`).
        let (eta, mu_bar) = (point.eta(), point.mu_bar());
        let root_2ct = crate::support::math::sqrt(2.0 * ct);
        let criterion = |s: &InflowState, table: &RegionTable| {
            let h = heave_stability_with(rho, area, tip, sigma_a, root_2ct, mass, s);
            // One interval lookup gives the verdict and both margins.
            let p = table.position(mu_bar, eta);
            // The same work whether or not there is an interval (NaN bounds compare false).
            let (entry, exit) = p.interval.unwrap_or((f32::NAN, f32::NAN));
            let margin = if eta >= entry { (eta - entry) * v_h } else { 0.0 };
            let descent_margin_m_s = (p.interval.is_some() & (eta > exit)).then_some(margin);
            Criterion {
                nu: s.nu,
                eta_plus_nu: s.eta + s.nu,
                one_plus_nu_eta: h.one_plus_nu_eta,
                z_w_per_s: h.z_w_per_s,
                inside: p.inside,
                descent_margin_m_s,
                forward_speed_to_exit_m_s: p.mu_bar_to_leave.map(|m| (m - mu_bar) * v_h),
                status: s.status.with_if(Status::REGION_OPEN, p.inside && p.mu_bar_to_leave.is_none()),
            }
        };
        let warning = criterion(&s.warning, &tables.warning);
        let caution = criterion(&s.caution, &tables.caution).enclosing(&warning);
        let raw = if warning.inside {
            AlertLevel::Warning
        } else if caution.inside {
            AlertLevel::Caution
        } else {
            AlertLevel::Clear
        };
        self.filter_vz(dt.unwrap_or(0.0), inputs.vz_m_s);
        let shown = self.alert.step(dt, Some(raw));
        let time_to_warning_s = match warning.descent_margin_m_s {
            Some(m) if m <= 0.0 => Some(0.0),
            // A subnormal rate can make the quotient infinite: no prediction then.
            Some(m) if self.vz_rate < 0.0 => Some(m / -self.vz_rate).filter(|t| t.is_finite()),
            _ => None,
        };
        Outputs {
            level: shown.level,
            raw_level: raw,
            eta,
            mu_bar,
            v_h_m_s: v_h,
            ct,
            criteria: Criteria { warning, caution },
            vz_rate_m_s2: self.vz_rate,
            time_to_warning_s,
            input_flags: flags,
        }
    }

    fn filter_vz(&mut self, dt: f32, vz: f32) {
        if self.prev_vz.is_finite() && dt > 0.0 {
            let raw = (vz - self.prev_vz) / dt;
            let a = dt / (self.run.accel_filter_s + dt);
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
            criteria: Criteria { warning: Criterion::UNKNOWN, caution: Criterion::UNKNOWN },
            vz_rate_m_s2: f32::NAN,
            time_to_warning_s: None,
            input_flags: flags,
        }
    }
}
