//! # vrs-monitor's C ABI
//!
//! vrs-monitor's `CyclicMonitor` (the update under 3 000 instructions on a Cortex-M4F: the
//! verdict every sample, the inflow criteria on a five-sample cycle) for C and C++ firmware:
//! caller-owned storage (no heap), a configuration struct checked once with an error code and
//! the field it names, boundary tables generated on the ground (`host-sim boundary --emit c`)
//! and checked by CRC-32, and an update that takes plain C structs and returns one. The header `include/vrs_monitor.h` is generated
//! from this file by cbindgen (`cargo run --release --manifest-path ffi/header/Cargo.toml`).
//!
//! Contract: no function panics or allocates; a null pointer is answered with an error code
//! (`init`) or an `Invalid` output (`update`). `unsafe` is confined to this file: the pointer
//! reads, the write of the monitor into the caller's storage and the reads back, and the
//! `'static` lifetime given to the tables — each with the caller's obligation stated at the
//! function and a SAFETY note at the block.
#![no_std]
#![deny(unsafe_op_in_unsafe_fn, missing_docs)]

use core::mem::{align_of, size_of};
use vrs_monitor::inflow::models::Model;
use vrs_monitor::inflow::params::{ParamError, RvmConstants};
use vrs_monitor::monitor::CyclicMonitor;
use vrs_monitor::monitor::{
    AlertLevel, BoundaryTables, ConfigError, Criterion, Hysteresis, Inputs, MonitorConfig, OperatingRange, Outputs,
    Thrust,
};
use vrs_monitor::rotor::Rotor;

/// 64-bit words of caller-owned storage a monitor needs (its 512-byte state budget).
pub const VRS_MONITOR_STORAGE_WORDS: usize = 64;
/// Nodes in μ̄ of each boundary table (vrs_monitor::stability::boundary::BOUNDARY_NODES).
pub const BOUNDARY_NODES: usize = 12;
/// C_T nodes of the ground-generated tables (vrs_monitor::monitor::boundaries::CT_NODES).
pub const CT_NODES: usize = 8;
const _: () = assert!(BOUNDARY_NODES == vrs_monitor::stability::boundary::BOUNDARY_NODES);
const _: () = assert!(CT_NODES == vrs_monitor::monitor::boundaries::CT_NODES);

/// Caller-owned storage for one monitor: 512 bytes, 8-byte aligned (a static, or a member of
/// the caller's state). Initialise with [`vrs_monitor_init`] before [`vrs_monitor_update`].
#[repr(C)]
pub struct VrsMonitor {
    /// Set by a successful init (a magic value), cleared by a failed one.
    pub initialised: u64,
    /// Opaque.
    pub storage: [u64; VRS_MONITOR_STORAGE_WORDS],
}

const MAGIC: u64 = 0x5652_534D_4F4E_0001; // "VRSMON", version 1
const _: () = assert!(size_of::<CyclicMonitor>() <= 8 * VRS_MONITOR_STORAGE_WORDS, "storage too small");
const _: () = assert!(align_of::<CyclicMonitor>() <= 8, "storage under-aligned");

/// The configuration (SI units; see vrs_monitor::MonitorConfig).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsConfig {
    /// The main rotor.
    pub rotor: Rotor,
    /// The RVM constants (must be those the boundary tables were generated for).
    pub constants: RvmConstants,
    /// Nominal mass, kg (0.1 ..= 1e5).
    pub nominal_mass_kg: f32,
    /// Nominal air density, kg/m³ (0.3 ..= 1.5).
    pub nominal_density_kg_m3: f32,
    /// Hysteresis: entry time, s (0 ..= 10).
    pub entry_s: f32,
    /// Hysteresis: exit time, s (0 ..= 30).
    pub exit_s: f32,
    /// Longest hold of a level over unusable samples, s (0 ..= 10).
    pub invalid_hold_s: f32,
    /// Time constant of the dV_z/dt filter, s (0.05 ..= 10).
    pub accel_filter_s: f32,
    /// Operating envelope: lowest and highest mass, kg.
    pub mass_kg: [f32; 2],
    /// Lowest and highest air density, kg/m³.
    pub density_kg_m3: [f32; 2],
    /// Lowest and highest load factor.
    pub load_factor: [f32; 2],
    /// Lowest and highest rotor speed, fraction of the nominal.
    pub rotor_speed_fraction: [f32; 2],
}

/// One sample's inputs (SI; rotor frame).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsInputs {
    /// In-plane airspeed, m/s.
    pub vx_m_s: f32,
    /// Axial airspeed, m/s, positive up.
    pub vz_m_s: f32,
    /// Thrust, N; used when > 0, else thrust = mass_kg · g · load_factor.
    pub thrust_n: f32,
    /// Mass, kg (when thrust_n ≤ 0).
    pub mass_kg: f32,
    /// Load factor (when thrust_n ≤ 0).
    pub load_factor: f32,
    /// Air density, kg/m³.
    pub density_kg_m3: f32,
    /// Rotor speed, rad/s.
    pub rotor_speed_rad_s: f32,
}

/// The alert level.
#[repr(u8)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VrsLevel {
    /// Outside the Caution region.
    Clear = 0,
    /// Inside the Caution (N = 3) region.
    Caution = 1,
    /// Inside the Warning (N = 2) region: VRS.
    Warning = 2,
    /// Inputs unusable: no verdict.
    Invalid = 3,
}

/// One threshold's criteria (NaN where a value does not exist).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsCriterion {
    /// ν = V_i / V_h.
    pub nu: f32,
    /// η + ν.
    pub eta_plus_nu: f32,
    /// 1 + ν_η (negative: unstable).
    pub one_plus_nu_eta: f32,
    /// Z_w, 1/s (positive: unstable).
    pub z_w_per_s: f32,
    /// Descent-rate increase until the region is entered, m/s (0 inside; NaN: none).
    pub descent_margin_m_s: f32,
    /// Forward-speed increase that leaves the region, m/s (NaN: none).
    pub forward_speed_to_exit_m_s: f32,
    /// Model status flags (vrs_monitor::Status bits).
    pub status: u16,
    /// Inside this threshold's region.
    pub inside: bool,
}

/// What [`vrs_monitor_update`] returns.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsOutputs {
    /// The level shown (after hysteresis).
    pub level: VrsLevel,
    /// This sample's level.
    pub raw_level: VrsLevel,
    /// Input flags (vrs_monitor::monitor::InputFlags bits).
    pub input_flags: u16,
    /// η = V_z / V_h.
    pub eta: f32,
    /// μ̄ = |V_x| / V_h.
    pub mu_bar: f32,
    /// V_h, m/s.
    pub v_h_m_s: f32,
    /// C_T.
    pub ct: f32,
    /// Filtered dV_z/dt, m/s².
    pub vz_rate_m_s2: f32,
    /// Predicted time to Warning, s (NaN: none).
    pub time_to_warning_s: f32,
    /// Warning (N = 2) criteria.
    pub warning: VrsCriterion,
    /// Caution (N = 3) criteria.
    pub caution: VrsCriterion,
}

/// Result of [`vrs_monitor_init`].
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VrsInitCode {
    /// Initialised.
    Ok = 0,
    /// A pointer argument was null.
    NullPointer = 1,
    /// A field outside its accepted range (named in the error).
    OutOfRange = 2,
    /// The model's constants are inconsistent (the ring loop gain).
    ModelInvalid = 3,
    /// The tables' CRC-32 does not match their contents.
    TablesCorrupted = 4,
    /// The tables are for another rotor.
    TablesRotorMismatch = 5,
    /// The tables are for other constants.
    TablesModelMismatch = 6,
    /// The tables do not cover the configuration's C_T range.
    TablesCtRange = 7,
    /// The tables are malformed (C_T nodes not ascending, values not finite).
    TablesMalformed = 8,
    /// The model's region reaches hover: no usable boundary.
    UnstableNearHover = 9,
}

/// Details of a refused configuration.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsInitError {
    /// The field, NUL-terminated (empty when the code names no field).
    pub field: [u8; 48],
    /// Its value (NaN when none).
    pub value: f32,
    /// Smallest accepted (NaN when none).
    pub min: f32,
    /// Largest accepted (NaN when none).
    pub max: f32,
}

impl VrsInitError {
    fn new(field: &str, value: f32, min: f32, max: f32) -> VrsInitError {
        let mut e = VrsInitError { field: [0; 48], value, min, max };
        for (d, s) in e.field.iter_mut().zip(field.bytes().take(47)) {
            *d = s;
        }
        e
    }
}

fn classify(e: &ConfigError) -> (VrsInitCode, VrsInitError) {
    use vrs_monitor::monitor::TablesError as T;
    let none = VrsInitError::new("", f32::NAN, f32::NAN, f32::NAN);
    match *e {
        ConfigError::Rotor(r) => (VrsInitCode::OutOfRange, VrsInitError::new(r.field.name(), r.value, r.min, r.max)),
        ConfigError::Model(ParamError::OutOfRange { field, value, min, max }) => {
            (VrsInitCode::OutOfRange, VrsInitError::new(field.name(), value, min, max))
        }
        ConfigError::Model(ParamError::LoopGainTooLarge { gain, max }) => {
            (VrsInitCode::ModelInvalid, VrsInitError::new("loop gain", gain, 0.0, max))
        }
        ConfigError::OutOfRange { name, value, min, max } => {
            (VrsInitCode::OutOfRange, VrsInitError::new(name, value, min, max))
        }
        ConfigError::Tables(T::Crc { .. }) => (VrsInitCode::TablesCorrupted, none),
        ConfigError::Tables(T::RotorMismatch) => (VrsInitCode::TablesRotorMismatch, none),
        ConfigError::Tables(T::ModelMismatch) | ConfigError::ModelNotSupported => {
            (VrsInitCode::TablesModelMismatch, none)
        }
        ConfigError::Tables(T::CtRange { lo, hi, need_lo, need_hi }) => {
            let field = if need_lo < lo { "operating C_T, lowest" } else { "operating C_T, highest" };
            let value = if need_lo < lo { need_lo } else { need_hi };
            (VrsInitCode::TablesCtRange, VrsInitError::new(field, value, lo, hi))
        }
        ConfigError::Tables(T::Malformed) => (VrsInitCode::TablesMalformed, none),
        ConfigError::UnstableNearHover { eta_entry, .. } => (
            VrsInitCode::UnstableNearHover,
            VrsInitError::new("region entry", eta_entry, f32::NEG_INFINITY, vrs_monitor::monitor::HOVER_CLEARANCE_ETA),
        ),
    }
}

fn config(c: &VrsConfig) -> MonitorConfig {
    MonitorConfig {
        rotor: c.rotor,
        model: Model::Rvm(c.constants),
        nominal_mass_kg: c.nominal_mass_kg,
        nominal_density_kg_m3: c.nominal_density_kg_m3,
        hysteresis: Hysteresis { entry_s: c.entry_s, exit_s: c.exit_s, invalid_hold_s: c.invalid_hold_s },
        accel_filter_s: c.accel_filter_s,
        operating: OperatingRange {
            mass_kg: (c.mass_kg[0], c.mass_kg[1]),
            density_kg_m3: (c.density_kg_m3[0], c.density_kg_m3[1]),
            load_factor: (c.load_factor[0], c.load_factor[1]),
            rotor_speed_fraction: (c.rotor_speed_fraction[0], c.rotor_speed_fraction[1]),
        },
    }
}

/// The Dauphin configuration (vrs_monitor::MonitorConfig::DAUPHIN): a starting point to edit.
#[no_mangle]
pub extern "C" fn vrs_config_dauphin() -> VrsConfig {
    let d = MonitorConfig::DAUPHIN;
    let o = d.operating;
    VrsConfig {
        rotor: d.rotor,
        constants: RvmConstants::CALIBRATED,
        nominal_mass_kg: d.nominal_mass_kg,
        nominal_density_kg_m3: d.nominal_density_kg_m3,
        entry_s: d.hysteresis.entry_s,
        exit_s: d.hysteresis.exit_s,
        invalid_hold_s: d.hysteresis.invalid_hold_s,
        accel_filter_s: d.accel_filter_s,
        mass_kg: [o.mass_kg.0, o.mass_kg.1],
        density_kg_m3: [o.density_kg_m3.0, o.density_kg_m3.1],
        load_factor: [o.load_factor.0, o.load_factor.1],
        rotor_speed_fraction: [o.rotor_speed_fraction.0, o.rotor_speed_fraction.1],
    }
}

/// Checks `config` and the ground-generated `tables` (CRC-32, rotor, constants, C_T span) and
/// initialises the monitor in `monitor`. Returns [`VrsInitCode::Ok`], or the reason with the
/// field, value and range in `error` (when not null).
///
/// # Safety
/// `monitor` and `config` must be valid pointers (or null: refused); `tables` must point to
/// tables that stay valid and unchanged for as long as the monitor is used (a `const` in
/// flash); `error` valid or null.
#[no_mangle]
pub unsafe extern "C" fn vrs_monitor_init(
    monitor: *mut VrsMonitor,
    config: *const VrsConfig,
    tables: *const BoundaryTables,
    error: *mut VrsInitError,
) -> VrsInitCode {
    // SAFETY: the caller guarantees each pointer is valid or null; null is checked first.
    let (Some(m), Some(c)) = (unsafe { monitor.as_mut() }, unsafe { config.as_ref() }) else {
        return VrsInitCode::NullPointer;
    };
    m.initialised = 0;
    // SAFETY: the caller guarantees the tables outlive the monitor unchanged (a flash
    // constant); null is checked.
    let t: Option<&'static BoundaryTables> = unsafe { tables.as_ref() };
    let Some(t) = t else {
        return VrsInitCode::NullPointer;
    };
    match CyclicMonitor::from_tables(self::config(c), t) {
        Ok(mon) => {
            // SAFETY: the storage is 8-aligned and large enough (asserted at compile time);
            // writing a value over bytes that hold no live object drops nothing.
            unsafe { m.storage.as_mut_ptr().cast::<CyclicMonitor>().write(mon) };
            m.initialised = MAGIC;
            VrsInitCode::Ok
        }
        Err(e) => {
            let (code, detail) = classify(&e);
            // SAFETY: valid or null by the caller's guarantee.
            if let Some(out) = unsafe { error.as_mut() } {
                *out = detail;
            }
            code
        }
    }
}

fn criterion(c: &Criterion) -> VrsCriterion {
    VrsCriterion {
        nu: c.nu,
        eta_plus_nu: c.eta_plus_nu,
        one_plus_nu_eta: c.one_plus_nu_eta,
        z_w_per_s: c.z_w_per_s,
        descent_margin_m_s: c.descent_margin_m_s.unwrap_or(f32::NAN),
        forward_speed_to_exit_m_s: c.forward_speed_to_exit_m_s.unwrap_or(f32::NAN),
        status: c.status.bits(),
        inside: c.inside,
    }
}

fn level(l: AlertLevel) -> VrsLevel {
    match l {
        AlertLevel::Clear => VrsLevel::Clear,
        AlertLevel::Caution => VrsLevel::Caution,
        AlertLevel::Warning => VrsLevel::Warning,
        AlertLevel::Invalid => VrsLevel::Invalid,
    }
}

/// The outputs in C form.
fn outputs(o: &Outputs) -> VrsOutputs {
    VrsOutputs {
        level: level(o.level),
        raw_level: level(o.raw_level),
        input_flags: o.input_flags.bits(),
        eta: o.eta,
        mu_bar: o.mu_bar,
        v_h_m_s: o.v_h_m_s,
        ct: o.ct,
        vz_rate_m_s2: o.vz_rate_m_s2,
        time_to_warning_s: o.time_to_warning_s.unwrap_or(f32::NAN),
        warning: criterion(&o.criteria.warning),
        caution: criterion(&o.criteria.caution),
    }
}

/// The inputs in the crate's form.
fn inputs(i: &VrsInputs) -> Inputs {
    let thrust = if i.thrust_n > 0.0 {
        Thrust::Newtons(i.thrust_n)
    } else {
        Thrust::Weight { mass_kg: i.mass_kg, load_factor: i.load_factor }
    };
    Inputs {
        vx_m_s: i.vx_m_s,
        vz_m_s: i.vz_m_s,
        thrust,
        density_kg_m3: i.density_kg_m3,
        rotor_speed_rad_s: i.rotor_speed_rad_s,
    }
}

/// Processes one sample taken `dt_s` after the previous one. Never panics; an uninitialised
/// monitor or a null pointer gives `Invalid` with NaN values.
///
/// # Safety
/// `monitor` must point to storage passed to a successful [`vrs_monitor_init`] (or to storage
/// whose `initialised` word is not the init's magic value, e.g. zeroed), `inputs` to valid
/// inputs; either may be null.
#[no_mangle]
pub unsafe extern "C" fn vrs_monitor_update(
    monitor: *mut VrsMonitor,
    dt_s: f32,
    inputs: *const VrsInputs,
) -> VrsOutputs {
    let invalid = VrsCriterion {
        nu: f32::NAN,
        eta_plus_nu: f32::NAN,
        one_plus_nu_eta: f32::NAN,
        z_w_per_s: f32::NAN,
        descent_margin_m_s: f32::NAN,
        forward_speed_to_exit_m_s: f32::NAN,
        status: vrs_monitor::Status::INPUT_NOT_FINITE.bits(),
        inside: false,
    };
    let unusable = VrsOutputs {
        level: VrsLevel::Invalid,
        raw_level: VrsLevel::Invalid,
        input_flags: 0,
        eta: f32::NAN,
        mu_bar: f32::NAN,
        v_h_m_s: f32::NAN,
        ct: f32::NAN,
        vz_rate_m_s2: f32::NAN,
        time_to_warning_s: f32::NAN,
        warning: invalid,
        caution: invalid,
    };
    // SAFETY: valid or null by the caller's guarantee.
    let (Some(m), Some(i)) = (unsafe { monitor.as_mut() }, unsafe { inputs.as_ref() }) else {
        return unusable;
    };
    if m.initialised != MAGIC {
        return unusable;
    }
    // SAFETY: the magic value is written only after a monitor was written into the storage,
    // which is aligned and large enough for it; nothing else writes the storage.
    let mon = unsafe { &mut *m.storage.as_mut_ptr().cast::<CyclicMonitor>() };
    outputs(&mon.update(dt_s, &self::inputs(i)))
}

#[cfg(not(test))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    extern "C" {
        /// Defined nowhere: it stays undefined in the library only if something can panic,
        /// which `.ci/check-link.sh` (and any C program's link) then reports.
        fn vrs_monitor_panic_path_is_reachable() -> !;
    }
    // SAFETY: never called while no panicking path exists (the link fails otherwise).
    unsafe { vrs_monitor_panic_path_is_reachable() }
}
