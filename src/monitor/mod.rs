//! # The monitor: what firmware calls (MODEL.md §4)
//!
//! Configured and validated once ([`MonitorConfig`] and [`BoundaryTables`] → [`Monitor`],
//! typed [`ConfigError`]s), then [`Monitor::update`] checks each sample's [`Inputs`] once,
//! classifies the sample against the Warning (N = 2) and Caution (N = 3) heave-stability
//! boundaries at the sample's C_T, and feeds the alert logic ([`alert`]) the time step; the
//! verdict comes back beside the [`Criteria`] it rests on (margins, Z_w, ν). `update` never
//! panics, never allocates, never reports `Clear` for an unusable input, and costs the same for
//! every valid sample: the inflow roots are tracked from sample to sample by a fixed number of
//! Newton steps ([`tracker`], on the schedule [`Tracking`] chooses), and the verdict comes from
//! the boundary tables alone. [`frames`] turns navigation data into the rotor-frame airspeed
//! the monitor takes.
//!
//! - [`config`]: [`MonitorConfig`], [`ConfigError`].
//! - [`boundaries`]: [`BoundaryTables`], their layout and checks, [`TablesError`].
//! - [`inputs`]: [`Inputs`], their ranges, [`InputFlags`].
//! - [`tracker`]: the inflow tracking and its schedule.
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
pub use crate::monitor::tracker::Tracking;

use crate::inflow::{FlightPoint, InflowState};
use crate::monitor::alert::AlertLogic;
use crate::monitor::config::check_clear_of_hover;
use crate::monitor::tracker::{RvmTracker, Tracker};
use crate::rotor::Disk;
use crate::stability::boundary::RegionTable;
use crate::stability::heave_stability_with;
use crate::Status;

/// Standard gravity, m/s².
pub const G: f32 = 9.80665;
/// Most bytes of monitor state; checked at compile time below (the firmware budget,
/// host-sim/firmware/budgets.toml, is tighter).
pub const STATE_BUDGET_BYTES: usize = 512;

/// The VRS monitor: configured once from a [`MonitorConfig`] and the [`BoundaryTables`]
/// generated on the ground for it, then [`Monitor::update`] at every control cycle.
///
/// It holds the few configuration values a sample needs, the rotor's per-sample constants,
/// the inflow tracker, a reference to the tables (`'t`: in firmware a `static` in flash) with
/// the blend in use, and the filter and hysteresis state: at most [`STATE_BUDGET_BYTES`], no
/// heap. [`MonitorConfig::tracking`] chooses when the inflow criteria advance
/// ([`Tracking::Staggered`], the budgeted update on a Cortex-M4F, or
/// [`Tracking::EverySample`]); the verdict is the same either way.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Monitor<'t> {
    run: RunConstants,
    disk: Disk,
    tracker: Tracker,
    boundaries: Boundaries<'t>,
    alert: AlertLogic,
    /// The filtered V_x and V_z, m/s (NaN before the first usable sample, and after a dropout
    /// past the hold).
    velocity: (f32, f32),
    /// Samples the velocity filter has averaged since it started (exact to 2^24, then held).
    velocity_samples: f32,
    prev_vz: f32,
    vz_rate: f32,
    /// The last valid time step, s (0 before the first: no clock). A sample whose dt is
    /// invalid runs the filters on it, as the alert logic runs its timers.
    period_s: f32,
}

/// The configuration values a sample uses (the rest is consumed at configuration).
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
struct RunConstants {
    /// Nominal rotor speed, rad/s (the input check's reference).
    rotor_speed_rad_s: f32,
    /// Nominal mass, kg (Z_w when only thrust is measured).
    nominal_mass_kg: f32,
    /// C_T of the nominal mass and density (the model-level accessors' reference).
    #[cfg(feature = "model-api")]
    nominal_ct: f32,
    /// Time constant of the dV_z/dt filter, s.
    accel_filter_s: f32,
    /// Time constant of the V_x, V_z filter, s.
    velocity_filter_s: f32,
}

/// Where the boundary comes from.
#[derive(Clone, Copy, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
enum Boundaries<'t> {
    /// Generated on the ground across C_T, blended at the samples' C_T one stage per sample
    /// ([`BoundaryTables::blend_stage`]): `current` at the C_T taken at stage 0.
    Ground {
        /// The tables.
        tables: &'t BoundaryTables,
        /// The blend in use.
        current: Criteria<RegionTable>,
        /// The C_T node interval and fraction of the blend in progress.
        at: (u8, f32),
        /// Next stage.
        stage: u8,
        /// The tables' re-verification, one word per update.
        reverify: boundaries::Reverification,
    },
    /// A comparison model's region, searched at start-up for the nominal C_T, and Johnson
    /// 2005's region for the second criterion, made at start-up as the ground makes it.
    #[cfg(feature = "comparison-models")]
    Nominal(Criteria<RegionTable>, RegionTable),
}

impl Boundaries<'_> {
    /// This sample's boundary: one more stage of the ground tables' blend at the samples' C_T
    /// (and whether `ct` lies outside their span), or the nominal tables.
    fn step(&mut self, ct: f32) -> (&Criteria<RegionTable>, bool) {
        match self {
            Boundaries::Ground { tables, current, at, stage, .. } => {
                if *stage == 0 {
                    let (i, f) = tables.interval(ct);
                    *at = (i as u8, f);
                }
                tables.blend_stage((usize::from(at.0), at.1), *stage, current);
                *stage = (*stage + 1) % boundaries::BLEND_STAGES;
                (current, tables.outside(ct))
            }
            #[cfg(feature = "comparison-models")]
            Boundaries::Nominal(b, _) => (b, false),
        }
    }

    /// One step of the ground tables' re-verification (their CRC-32, one word per update):
    /// true once it has failed. A comparison model's tables are made at start-up, in RAM the
    /// monitor owns: nothing to re-verify.
    fn corrupted(&mut self) -> bool {
        match self {
            Boundaries::Ground { tables, reverify, .. } => tables.reverify_step(reverify),
            #[cfg(feature = "comparison-models")]
            Boundaries::Nominal(..) => false,
        }
    }

    /// Whether (μ̄, η) lies inside Johnson 2005's zero-damping region: the ground tables' (a
    /// comparison model's monitor: the same table, made at start-up, so every monitor answers
    /// alike).
    fn inside_johnson_2005(&self, mu_bar: f32, eta: f32) -> bool {
        match self {
            Boundaries::Ground { tables, .. } => tables.inside_johnson_2005(mu_bar, eta),
            #[cfg(feature = "comparison-models")]
            Boundaries::Nominal(_, johnson) => johnson.contains(mu_bar, eta),
        }
    }
}

const _: () = assert!(core::mem::size_of::<Monitor>() <= STATE_BUDGET_BYTES, "Monitor exceeds its 512-byte budget");

impl<'t> Monitor<'t> {
    /// Validates `config` (each error names the field and its range) and `tables` (the checks
    /// of [`BoundaryTables::check`]: format, CRC-32, generated for this rotor and these
    /// constants, covering [`MonitorConfig::ct_range`]), and builds the monitor. The tables
    /// are read, never copied: they must outlive the monitor (a `static` in firmware). On the
    /// ground or a host, [`BoundaryTables::compute`] makes them from the configuration.
    pub fn new(config: MonitorConfig, tables: &'t BoundaryTables) -> Result<Self, ConfigError> {
        let ct = config.validate()?;
        let tracker = RvmTracker::new(config.constants, config.rotor.blades, config.tracking)?;
        tables.check(&config.rotor, &config.constants, config.ct_range()).map_err(ConfigError::Tables)?;
        let current = tables.blended(ct);
        for k in 0..boundaries::CT_NODES {
            // The nodes' tables as the blend reads them (interpolation keeps the bound).
            let (w, c) = (tables.node_table(0, k), tables.node_table(1, k));
            check_clear_of_hover(&w)?;
            check_clear_of_hover(&c)?;
        }
        let (i, f) = tables.interval(ct);
        let reverify = boundaries::Reverification::NEW;
        let boundaries = Boundaries::Ground { tables, current, at: (i as u8, f), stage: 0, reverify };
        Ok(Monitor::assemble(&config, ct, Tracker::Rvm(tracker), boundaries))
    }

    /// A monitor whose verdict comes from a comparison model (ground studies, with the
    /// `comparison-models` feature): its heave-unstable region, searched at start-up for the
    /// nominal C_T (about 10^4 inflow solves), is the Warning region; it has no Caution region.
    /// `config.constants` is not used. The RVM is refused ([`ConfigError::ModelNotSupported`]):
    /// its monitor is [`Monitor::new`].
    #[cfg(feature = "comparison-models")]
    pub fn with_comparison_model(
        config: MonitorConfig,
        model: crate::inflow::models::Model,
    ) -> Result<Monitor<'static>, ConfigError> {
        let ct = config.validate()?;
        if model.rvm().is_some() {
            return Err(ConfigError::ModelNotSupported);
        }
        let configured = model.configure(0, config.rotor.blades)?;
        let warning = RegionTable::compute(&configured, config.rotor.disk().sigma_a, ct);
        check_clear_of_hover(&warning)?;
        let nominal = Criteria { warning, caution: RegionTable::EMPTY };
        let boundaries = Boundaries::Nominal(nominal, boundaries::johnson_2005_region());
        let tracker = Tracker::Comparison(tracker::ComparisonTracker::new(configured));
        Ok(Monitor::assemble(&config, ct, tracker, boundaries))
    }

    #[cfg_attr(not(feature = "model-api"), allow(unused_variables))]
    fn assemble(config: &MonitorConfig, nominal_ct: f32, tracker: Tracker, boundaries: Boundaries<'t>) -> Self {
        Self {
            run: RunConstants {
                rotor_speed_rad_s: config.rotor.rotor_speed_rad_s,
                nominal_mass_kg: config.nominal_mass_kg,
                #[cfg(feature = "model-api")]
                nominal_ct,
                accel_filter_s: config.accel_filter_s,
                velocity_filter_s: config.velocity_filter_s,
            },
            disk: config.rotor.disk(),
            tracker,
            boundaries,
            alert: AlertLogic::new(&config.hysteresis),
            velocity: (f32::NAN, f32::NAN),
            velocity_samples: 0.0,
            prev_vz: f32::NAN,
            vz_rate: 0.0,
            period_s: 0.0,
        }
    }

    /// The Warning and Caution boundary tables at C_T = `ct` (a comparison model's: its
    /// nominal tables whatever `ct` is) and whether `ct` lies outside the tables' span.
    #[cfg(feature = "model-api")]
    pub fn boundaries_at(&self, ct: f32) -> (Criteria<RegionTable>, bool) {
        match self.boundaries {
            Boundaries::Ground { tables, .. } => tables.at(ct),
            #[cfg(feature = "comparison-models")]
            Boundaries::Nominal(b, _) => (b, false),
        }
    }

    /// The Warning (N = 2) and Caution (N = 3) boundary tables at the nominal C_T (from the
    /// configuration's nominal mass and density).
    #[cfg(feature = "model-api")]
    pub fn boundaries(&self) -> Criteria<RegionTable> {
        self.boundaries_at(self.run.nominal_ct).0
    }

    /// The level of (μ̄, η) at the nominal C_T by the boundary tables alone: Warning inside
    /// N = 2, Caution inside N = 3, else Clear.
    #[cfg(feature = "model-api")]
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

    /// The level currently shown.
    pub fn level(&self) -> AlertLevel {
        self.alert.level()
    }

    /// Processes one sample taken `dt_s` seconds after the previous one. Never panics. The
    /// level shown follows the alert rules (docs/monitor.md "Alert rules": per-threshold hysteresis;
    /// an unusable sample holds a Caution or Warning for at most `invalid_hold_s` and never
    /// yields `Clear`; `Invalid` before the first usable sample). Each update also re-verifies
    /// one word of the tables' CRC-32: a corruption after start-up is flagged
    /// ([`InputFlags::TABLES_CORRUPTED`], every later sample unusable) within
    /// 2 × [`crate::TABLE_WORDS`] updates.
    pub fn update(&mut self, dt_s: f32, inputs: &Inputs) -> Outputs {
        let (mut flags, thrust_n) = inputs::check(dt_s, inputs, self.run.rotor_speed_rad_s);
        flags.set(InputFlags::TABLES_CORRUPTED, self.boundaries.corrupted());
        let dt = (!flags.contains(InputFlags::DT_INVALID)).then_some(dt_s);
        // An invalid dt (NaN, zero, negative, too long) runs the filters on the last valid
        // one, as the alert logic runs its timers (docs/monitor.md "Alert rules", rule 3).
        self.period_s = dt.unwrap_or(self.period_s);
        if flags.is_unusable() {
            return self.unusable(dt, flags);
        }
        let rho = inputs.density_kg_m3;
        let omega = inputs.rotor_speed_rad_s;
        let v_h = self.disk.hover_induced_velocity_m_s(thrust_n, rho);
        let ct = self.disk.thrust_coefficient(thrust_n, rho, omega);
        let (vx, vz) = self.filter_velocity(self.period_s, inputs.vx_m_s, inputs.vz_m_s);
        let eta_raw = vz / v_h;
        let mu_raw = libm::fabsf(vx) / v_h;
        let mass = match inputs.thrust {
            Thrust::Weight { mass_kg, .. } => mass_kg,
            Thrust::Newtons(_) | Thrust::Unknown => self.run.nominal_mass_kg,
        };
        // Finite inputs inside their ranges give a finite point; checked once here all the same.
        let Ok(point) = (FlightPoint { eta: eta_raw, mu_bar: mu_raw, ct }).check() else {
            return self.unusable(dt, flags);
        };
        let (area, tip, sigma_a) = (self.disk.area_m2, self.disk.tip_speed_m_s(omega), self.disk.sigma_a);
        // sqrt(2 C_T) = 2 V_h / (Ω R): C_T = T / (ρ A (Ω R)²) and V_h² = T / (2 ρ A).
        let root_2ct = 2.0 * v_h / tip;
        let s = self.tracker.evaluate(&point, root_2ct);
        flags.set(InputFlags::MODEL_INPUT_CLAMPED, point.status().contains(Status::INPUT_CLAMPED));
        let (tables, ct_outside) = self.boundaries.step(ct);
        flags.set(InputFlags::CT_OUTSIDE_TABLES, ct_outside);
        // The verdict and the margins at this sample's point; the inflow criteria from the
        // tracker's solution (a few samples old with the staggered tracking).
        let (eta, mu_bar) = (point.eta(), point.mu_bar());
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
        let johnson_2005_inside = self.boundaries.inside_johnson_2005(mu_bar, eta);
        self.filter_vz(self.period_s, vz);
        let shown = self.alert.step(dt, Some(raw));
        flags.set(InputFlags::WARMING_UP, shown.warming_up);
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
            johnson_2005_inside,
            vz_rate_m_s2: self.vz_rate,
            time_to_warning_s,
            input_flags: flags,
        }
    }

    /// The velocities through the first-order low-pass filter ([`MonitorConfig::velocity_filter_s`]):
    /// started at the first usable sample (and again after a dropout past the hold), then
    /// y ← y + a (x − y) with a = max(dt / (τ + dt), 1 / n) at its n-th sample and `dt` the last
    /// valid time step (before any, no clock: the sample itself): the running mean of its
    /// samples until the exponential filter weighs the newest more, so that no single sample,
    /// the first included, carries more than its share. An unusable sample between leaves it
    /// as it was.
    fn filter_velocity(&mut self, dt: f32, vx: f32, vz: f32) -> (f32, f32) {
        let (fx, fz) = self.velocity;
        self.velocity = if fz.is_finite() && dt > 0.0 {
            self.velocity_samples += 1.0;
            // dt > 0 and τ ≥ 0 (validated): both gains are finite and positive.
            let (a, mean) = (dt / (self.run.velocity_filter_s + dt), 1.0 / self.velocity_samples);
            let a = if mean > a { mean } else { a };
            (fx + a * (vx - fx), fz + a * (vz - fz))
        } else {
            self.velocity_samples = 1.0;
            (vx, vz)
        };
        self.velocity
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
        if !self.alert.known() {
            // Past the hold the state is forgotten, the filter's with it: it starts again.
            self.velocity = (f32::NAN, f32::NAN);
        }
        flags.set(InputFlags::HOLDING_LAST_LEVEL, shown.holding);
        flags.set(InputFlags::WARMING_UP, shown.warming_up);
        Outputs {
            level: shown.level,
            raw_level: AlertLevel::Invalid,
            eta: f32::NAN,
            mu_bar: f32::NAN,
            v_h_m_s: f32::NAN,
            ct: f32::NAN,
            criteria: Criteria { warning: Criterion::UNKNOWN, caution: Criterion::UNKNOWN },
            johnson_2005_inside: false,
            vz_rate_m_s2: f32::NAN,
            time_to_warning_s: None,
            input_flags: flags,
        }
    }
}
