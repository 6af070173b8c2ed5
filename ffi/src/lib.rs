//! # vrs-monitor's C and C++ ABI
//!
//! The monitor firmware links (`vrs_monitor::Monitor`) for C and C++: caller-owned storage (no
//! heap, no globals), a configuration struct checked once with an error code and the field it
//! names, boundary tables generated on the ground (`host-sim boundary --emit c`) checked word by
//! word, and an update that takes plain C structs and returns one. The header
//! `include/vrs_monitor.h` is generated from this file by cbindgen (`cargo run --release
//! --manifest-path ffi/header/Cargo.toml`).
//!
//! Soundness: nothing the caller provides is read as a Rust `bool`, enum or reference to a
//! type with invalid bit patterns. The configuration and inputs are `f32` and `u32` fields; the
//! tables are an array of `u32` words (any bit pattern is a value), checked — magic, layout,
//! CRC-32, every field's range — before any field is decoded; pointers are checked for null and
//! alignment before they are dereferenced.
//!
//! Contract: no function panics or allocates; a refused init returns its code and writes the
//! error struct (when one is given); an update of storage that no successful init wrote
//! returns `VRS_LEVEL_INVALID` with NaN values. `unsafe` is confined to this file: the pointer
//! reads, the write of the monitor into the caller's storage and the reads back — each with
//! the caller's obligation stated at the function and a SAFETY note at the block.
#![no_std]
#![deny(unsafe_op_in_unsafe_fn, missing_docs)]

use core::ffi::c_char;
use core::mem::{align_of, size_of};
use vrs_monitor::{
    AlertLevel, BoundaryTables, ConfigError, Criterion, Hysteresis, Inputs, Monitor, MonitorConfig, OperatingRange,
    Outputs, ParamError, Rotor, RvmConstants, TablesError, Thrust, Tracking,
};

/// Version of this ABI (the header's `VRS_ABI_VERSION`; [`vrs_abi_version`] returns the
/// library's): changes whenever a type, a constant's meaning or a function's contract changes.
pub const VRS_ABI_VERSION: u32 = 3;

/// Bytes of [`VrsMonitor`] (the C test checks `sizeof(VrsMonitor)`): the monitor's state and
/// the init's mark.
pub const VRS_MONITOR_SIZE: usize = 432;
/// Alignment of [`VrsMonitor`], bytes.
pub const VRS_MONITOR_ALIGN: usize = 8;
/// 32-bit words of [`VrsBoundaryTables`] (layout: `vrs_monitor::BoundaryTables`).
pub const VRS_TABLE_WORDS: usize = 497;
/// C_T nodes of the boundary tables.
pub const VRS_CT_NODES: usize = 16;
/// μ̄ nodes of each boundary table.
pub const VRS_BOUNDARY_NODES: usize = 12;

/// [`VrsConfig::tracking`]: the inflow criteria staggered over five samples (the update under
/// 3 000 instructions on a Cortex-M4F; criteria up to nine samples old).
pub const VRS_TRACKING_STAGGERED: u32 = 0;
/// [`VrsConfig::tracking`]: the criteria at every sample (about twice the instructions).
pub const VRS_TRACKING_EVERY_SAMPLE: u32 = 1;

/// Level: outside the Caution region.
pub const VRS_LEVEL_CLEAR: u8 = 0;
/// Level: inside the Caution (N = 3) region.
pub const VRS_LEVEL_CAUTION: u8 = 1;
/// Level: inside the Warning (N = 2) region: VRS.
pub const VRS_LEVEL_WARNING: u8 = 2;
/// Level: inputs unusable, no verdict.
pub const VRS_LEVEL_INVALID: u8 = 3;

/// Init: initialised.
pub const VRS_INIT_OK: u32 = 0;
/// Init: a pointer argument was null.
pub const VRS_INIT_NULL_POINTER: u32 = 1;
/// Init: a pointer argument is not aligned for its type.
pub const VRS_INIT_MISALIGNED: u32 = 2;
/// Init: a configuration field outside its accepted range (named in the error).
pub const VRS_INIT_OUT_OF_RANGE: u32 = 3;
/// Init: the model's constants are inconsistent (the ring loop gain; named in the error).
pub const VRS_INIT_MODEL_INVALID: u32 = 4;
/// Init: the model's region reaches hover: no usable boundary.
pub const VRS_INIT_UNSTABLE_NEAR_HOVER: u32 = 5;
/// Init: the tables' first word is not the magic: not boundary tables.
pub const VRS_INIT_TABLES_MAGIC: u32 = 6;
/// Init: tables of another layout version or node counts (regenerate them).
pub const VRS_INIT_TABLES_LAYOUT: u32 = 7;
/// Init: the tables' CRC-32 does not match their contents (corrupted).
pub const VRS_INIT_TABLES_CORRUPTED: u32 = 8;
/// Init: a table word outside its field's range (the error names the word).
pub const VRS_INIT_TABLES_MALFORMED: u32 = 9;
/// Init: the tables are for another rotor.
pub const VRS_INIT_TABLES_ROTOR_MISMATCH: u32 = 10;
/// Init: the tables are for other model constants.
pub const VRS_INIT_TABLES_MODEL_MISMATCH: u32 = 11;
/// Init: the tables do not cover the configuration's C_T range (named in the error).
pub const VRS_INIT_TABLES_CT_RANGE: u32 = 12;

const _: () = assert!(VRS_TABLE_WORDS == vrs_monitor::TABLE_WORDS);
const _: () = assert!(VRS_CT_NODES == vrs_monitor::CT_NODES);
const _: () = assert!(VRS_BOUNDARY_NODES == vrs_monitor::BOUNDARY_NODES);
const _: () = assert!(size_of::<VrsBoundaryTables>() == size_of::<BoundaryTables>());
const _: () = assert!(align_of::<VrsBoundaryTables>() == align_of::<BoundaryTables>());

/// Caller-owned storage for one monitor (a static, or a member of the caller's state; one per
/// monitor, never shared). Opaque: initialise it with [`vrs_monitor_init`] before
/// [`vrs_monitor_update`], and write it no other way.
#[repr(C)]
pub struct VrsMonitor {
    /// Set by a successful init (a magic value), cleared by a failed one.
    pub initialised: u64,
    /// The monitor.
    pub storage: [u64; VRS_MONITOR_STORAGE_WORDS],
}

/// 64-bit words of [`VrsMonitor::storage`]: `(VRS_MONITOR_SIZE - 8) / 8`.
pub const VRS_MONITOR_STORAGE_WORDS: usize = 53;
const _: () = assert!(8 + 8 * VRS_MONITOR_STORAGE_WORDS == VRS_MONITOR_SIZE);

const MAGIC: u64 = 0x5652_534D_4F4E_0000 | VRS_ABI_VERSION as u64; // "VRSMON", ABI version
const _: () = assert!(size_of::<VrsMonitor>() == VRS_MONITOR_SIZE);
const _: () = assert!(align_of::<VrsMonitor>() == VRS_MONITOR_ALIGN);
const _: () = assert!(
    size_of::<Monitor<'static>>() <= 8 * VRS_MONITOR_STORAGE_WORDS,
    "storage too small: raise VRS_MONITOR_SIZE (and VRS_ABI_VERSION)"
);
const _: () = assert!(align_of::<Monitor<'static>>() <= VRS_MONITOR_ALIGN, "storage under-aligned");

/// The boundary tables: [`VRS_TABLE_WORDS`] 32-bit words written by `host-sim boundary --emit
/// c` (layout: the generated file's comments and `vrs_monitor::BoundaryTables`). Read in place:
/// they must stay valid and unchanged while a monitor uses them (a `const` in flash).
#[repr(C)]
pub struct VrsBoundaryTables {
    /// The words.
    pub words: [u32; VRS_TABLE_WORDS],
}

/// The main rotor (SI; angles in radians).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsRotor {
    /// Radius, m (0.1 ..= 30).
    pub radius_m: f32,
    /// Number of blades (2 ..= 12).
    pub blades: u32,
    /// Solidity (0.01 ..= 0.3).
    pub solidity: f32,
    /// Blade-section lift slope, 1/rad (2 ..= 7).
    pub lift_slope_per_rad: f32,
    /// Linear twist root to tip, rad (−0.5 ..= 0.2).
    pub twist_rad: f32,
    /// Nominal rotor speed, rad/s (1 ..= 500).
    pub rotor_speed_rad_s: f32,
}

/// The ring vortex model's constants (MODEL.md §3; must be those the tables were generated for).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsRvmConstants {
    /// k_Γ of (P8).
    pub k_gamma: f32,
    /// ν_peak of (P6).
    pub nu_peak: f32,
    /// η_peak of (P6).
    pub eta_peak: f32,
    /// δ / R, the core radius of (M5).
    pub core_radius: f32,
    /// Ring spacing factor of (M1).
    pub spacing_factor: f32,
    /// p of (M9).
    pub axial_strength: f32,
    /// a of (M10).
    pub in_plane_age_offset: f32,
    /// k_x of (M11).
    pub in_plane_transport: f32,
}

/// The configuration (SI; see `vrs_monitor::MonitorConfig`).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsConfig {
    /// The main rotor.
    pub rotor: VrsRotor,
    /// The RVM constants.
    pub constants: VrsRvmConstants,
    /// [`VRS_TRACKING_STAGGERED`] or [`VRS_TRACKING_EVERY_SAMPLE`].
    pub tracking: u32,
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
    /// Time constant of the low-pass filter on V_x and V_z, s (0 ..= 5; 0: none).
    pub velocity_filter_s: f32,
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

/// One sample's inputs (SI; rotor frame). Every field is range-checked; a NaN or infinite
/// value is flagged in the outputs' `input_flags`, never silently replaced.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsInputs {
    /// In-plane airspeed, m/s.
    pub vx_m_s: f32,
    /// Axial airspeed, m/s, positive up.
    pub vz_m_s: f32,
    /// Measured rotor thrust, N. Exactly 0 means "not measured": the thrust is then
    /// mass_kg · g · load_factor. Any other value, NaN and negative ones included, is the
    /// measured thrust and is checked as such.
    pub thrust_n: f32,
    /// Mass, kg (used when thrust_n is 0).
    pub mass_kg: f32,
    /// Load factor (used when thrust_n is 0).
    pub load_factor: f32,
    /// Air density, kg/m³.
    pub density_kg_m3: f32,
    /// Rotor speed, rad/s.
    pub rotor_speed_rad_s: f32,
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
    /// Model status flags (`vrs_monitor::Status` bits).
    pub status: u16,
    /// 1 inside this threshold's region, else 0.
    pub inside: u8,
}

/// What [`vrs_monitor_update`] returns.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsOutputs {
    /// The level shown (after hysteresis): a `VRS_LEVEL_` value.
    pub level: u8,
    /// This sample's level.
    pub raw_level: u8,
    /// Input flags (`vrs_monitor::InputFlags` bits).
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
    /// 1 inside Johnson 2005's zero-damping region (the tables' second criterion, beside the
    /// verdict; it does not set the level), else 0.
    pub johnson_2005_inside: u8,
}

/// Details of a refused init.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsInitError {
    /// The field, NUL-terminated (empty when the code names no field).
    pub field: [c_char; 48],
    /// Its value (NaN when none).
    pub value: f32,
    /// Smallest accepted (NaN when none).
    pub min: f32,
    /// Largest accepted (NaN when none).
    pub max: f32,
}

impl VrsInitError {
    /// Out of line: one copy for every refusal (init only).
    #[inline(never)]
    fn new(field: &str, value: f32, min: f32, max: f32) -> VrsInitError {
        let mut e = VrsInitError { field: [0; 48], value, min, max };
        for (d, s) in e.field.iter_mut().zip(field.bytes().take(47)) {
            *d = s as c_char;
        }
        e
    }

    fn none() -> VrsInitError {
        VrsInitError::new("", f32::NAN, f32::NAN, f32::NAN)
    }

    /// "tables word N".
    fn word(word: u16) -> VrsInitError {
        let mut e = VrsInitError::new("tables word ", f32::from(word), 0.0, (VRS_TABLE_WORDS - 1) as f32);
        let mut digits = [0u8; 5];
        let mut n = word;
        let mut len = 0;
        loop {
            if let Some(d) = digits.get_mut(len) {
                *d = b'0' + (n % 10) as u8;
            }
            n /= 10;
            len += 1;
            if n == 0 || len >= digits.len() {
                break;
            }
        }
        let at = "tables word ".len();
        for (k, slot) in e.field.iter_mut().skip(at).take(len).enumerate() {
            *slot = digits.get(len - 1 - k).copied().unwrap_or(b'?') as c_char;
        }
        e
    }
}

fn classify(e: &ConfigError) -> (u32, VrsInitError) {
    let none = VrsInitError::none;
    match *e {
        ConfigError::Rotor(r) => (VRS_INIT_OUT_OF_RANGE, VrsInitError::new(r.field.name(), r.value, r.min, r.max)),
        ConfigError::Model(ParamError::OutOfRange { field, value, min, max }) => {
            (VRS_INIT_OUT_OF_RANGE, VrsInitError::new(field.name(), value, min, max))
        }
        ConfigError::Model(ParamError::LoopGainTooLarge { gain, max }) => {
            (VRS_INIT_MODEL_INVALID, VrsInitError::new("loop gain", gain, 0.0, max))
        }
        ConfigError::OutOfRange { name, value, min, max } => {
            (VRS_INIT_OUT_OF_RANGE, VrsInitError::new(name, value, min, max))
        }
        ConfigError::Tables(TablesError::Magic { .. }) => (VRS_INIT_TABLES_MAGIC, none()),
        ConfigError::Tables(TablesError::Layout { version, .. }) => (
            VRS_INIT_TABLES_LAYOUT,
            VrsInitError::new(
                "tables layout version",
                version as f32,
                vrs_monitor::TABLES_LAYOUT_VERSION as f32,
                vrs_monitor::TABLES_LAYOUT_VERSION as f32,
            ),
        ),
        ConfigError::Tables(TablesError::Crc { .. }) => (VRS_INIT_TABLES_CORRUPTED, none()),
        ConfigError::Tables(TablesError::Malformed { word }) => (VRS_INIT_TABLES_MALFORMED, VrsInitError::word(word)),
        ConfigError::Tables(TablesError::RotorMismatch) => (VRS_INIT_TABLES_ROTOR_MISMATCH, none()),
        ConfigError::Tables(TablesError::ModelMismatch) | ConfigError::ModelNotSupported => {
            (VRS_INIT_TABLES_MODEL_MISMATCH, none())
        }
        ConfigError::Tables(TablesError::CtRange { lo, hi, need_lo, need_hi }) => {
            let field = if need_lo < lo { "operating C_T, lowest" } else { "operating C_T, highest" };
            let value = if need_lo < lo { need_lo } else { need_hi };
            (VRS_INIT_TABLES_CT_RANGE, VrsInitError::new(field, value, lo, hi))
        }
        ConfigError::UnstableNearHover { eta_entry, .. } => (
            VRS_INIT_UNSTABLE_NEAR_HOVER,
            VrsInitError::new("region entry", eta_entry, f32::NEG_INFINITY, vrs_monitor::HOVER_CLEARANCE_ETA),
        ),
    }
}

/// The crate's configuration, or the error of the one field this conversion checks.
fn config(c: &VrsConfig) -> Result<MonitorConfig, (u32, VrsInitError)> {
    let tracking = match c.tracking {
        VRS_TRACKING_STAGGERED => Tracking::Staggered,
        VRS_TRACKING_EVERY_SAMPLE => Tracking::EverySample,
        other => return Err((VRS_INIT_OUT_OF_RANGE, VrsInitError::new("tracking", other as f32, 0.0, 1.0))),
    };
    let r = &c.rotor;
    if r.blades > u32::from(u8::MAX) {
        return Err((VRS_INIT_OUT_OF_RANGE, VrsInitError::new("blades", r.blades as f32, 2.0, 12.0)));
    }
    let k = &c.constants;
    Ok(MonitorConfig {
        rotor: Rotor {
            radius_m: r.radius_m,
            blades: r.blades as u8,
            solidity: r.solidity,
            lift_slope_per_rad: r.lift_slope_per_rad,
            twist_rad: r.twist_rad,
            rotor_speed_rad_s: r.rotor_speed_rad_s,
        },
        constants: RvmConstants {
            k_gamma: k.k_gamma,
            nu_peak: k.nu_peak,
            eta_peak: k.eta_peak,
            core_radius: k.core_radius,
            spacing_factor: k.spacing_factor,
            axial_strength: k.axial_strength,
            in_plane_age_offset: k.in_plane_age_offset,
            in_plane_transport: k.in_plane_transport,
        },
        tracking,
        nominal_mass_kg: c.nominal_mass_kg,
        nominal_density_kg_m3: c.nominal_density_kg_m3,
        hysteresis: Hysteresis { entry_s: c.entry_s, exit_s: c.exit_s, invalid_hold_s: c.invalid_hold_s },
        velocity_filter_s: c.velocity_filter_s,
        accel_filter_s: c.accel_filter_s,
        operating: OperatingRange {
            mass_kg: (c.mass_kg[0], c.mass_kg[1]),
            density_kg_m3: (c.density_kg_m3[0], c.density_kg_m3[1]),
            load_factor: (c.load_factor[0], c.load_factor[1]),
            rotor_speed_fraction: (c.rotor_speed_fraction[0], c.rotor_speed_fraction[1]),
        },
    })
}

/// The version of the ABI this library implements ([`VRS_ABI_VERSION`]): compare with the
/// header's at start-up.
#[no_mangle]
pub extern "C" fn vrs_abi_version() -> u32 {
    VRS_ABI_VERSION
}

/// The Dauphin configuration (`vrs_monitor::MonitorConfig::DAUPHIN`): a starting point to edit.
#[no_mangle]
pub extern "C" fn vrs_config_dauphin() -> VrsConfig {
    let d = MonitorConfig::DAUPHIN;
    let (r, k, o) = (d.rotor, d.constants, d.operating);
    VrsConfig {
        rotor: VrsRotor {
            radius_m: r.radius_m,
            blades: u32::from(r.blades),
            solidity: r.solidity,
            lift_slope_per_rad: r.lift_slope_per_rad,
            twist_rad: r.twist_rad,
            rotor_speed_rad_s: r.rotor_speed_rad_s,
        },
        constants: VrsRvmConstants {
            k_gamma: k.k_gamma,
            nu_peak: k.nu_peak,
            eta_peak: k.eta_peak,
            core_radius: k.core_radius,
            spacing_factor: k.spacing_factor,
            axial_strength: k.axial_strength,
            in_plane_age_offset: k.in_plane_age_offset,
            in_plane_transport: k.in_plane_transport,
        },
        tracking: match d.tracking {
            Tracking::Staggered => VRS_TRACKING_STAGGERED,
            Tracking::EverySample => VRS_TRACKING_EVERY_SAMPLE,
        },
        nominal_mass_kg: d.nominal_mass_kg,
        nominal_density_kg_m3: d.nominal_density_kg_m3,
        entry_s: d.hysteresis.entry_s,
        exit_s: d.hysteresis.exit_s,
        invalid_hold_s: d.hysteresis.invalid_hold_s,
        velocity_filter_s: d.velocity_filter_s,
        accel_filter_s: d.accel_filter_s,
        mass_kg: [o.mass_kg.0, o.mass_kg.1],
        density_kg_m3: [o.density_kg_m3.0, o.density_kg_m3.1],
        load_factor: [o.load_factor.0, o.load_factor.1],
        rotor_speed_fraction: [o.rotor_speed_fraction.0, o.rotor_speed_fraction.1],
    }
}

/// Whether `p` is non-null and aligned for `T`.
fn usable<T>(p: *const T) -> Result<(), u32> {
    if p.is_null() {
        Err(VRS_INIT_NULL_POINTER)
    } else if !(p as usize).is_multiple_of(align_of::<T>()) {
        Err(VRS_INIT_MISALIGNED)
    } else {
        Ok(())
    }
}

/// Checks `config` and the ground-generated `tables` (magic, layout, CRC-32, every field's
/// range, rotor, constants, C_T span) and initialises the monitor in `monitor`. Returns
/// `VRS_INIT_OK`, or the reason; on every other return `*error` (when `error` is not null)
/// holds the field, its value and its accepted range (an empty field where none applies) and
/// `monitor` (when usable) is marked uninitialised.
///
/// # Safety
/// Each pointer is null (refused) or points to a valid, initialised object of its type;
/// `tables` must stay valid and unchanged for as long as the monitor is used (a `const` in
/// flash); `monitor` is not used by another thread or interrupt during the call.
#[no_mangle]
pub unsafe extern "C" fn vrs_monitor_init(
    monitor: *mut VrsMonitor,
    config: *const VrsConfig,
    tables: *const VrsBoundaryTables,
    error: *mut VrsInitError,
) -> u32 {
    // SAFETY: by the caller's guarantee each pointer is null or valid; `init` dereferences
    // only those `usable` passed.
    let (code, detail) = match unsafe { init(monitor, config, tables) } {
        Ok(()) => return VRS_INIT_OK,
        Err(e) => e,
    };
    if usable(error).is_ok() {
        // SAFETY: non-null and aligned, valid by the caller's guarantee.
        unsafe { error.write(detail) };
    }
    code
}

/// [`vrs_monitor_init`] but for the error struct.
///
/// # Safety
/// As [`vrs_monitor_init`].
unsafe fn init(
    monitor: *mut VrsMonitor,
    config: *const VrsConfig,
    tables: *const VrsBoundaryTables,
) -> Result<(), (u32, VrsInitError)> {
    let pointer = |code: u32, name: &str| (code, VrsInitError::new(name, f32::NAN, f32::NAN, f32::NAN));
    usable(monitor.cast_const()).map_err(|c| pointer(c, "monitor"))?;
    // SAFETY: non-null and aligned; valid by the caller's guarantee, and not in use elsewhere.
    let m = unsafe { &mut *monitor };
    m.initialised = 0;
    usable(config).map_err(|c| pointer(c, "config"))?;
    usable(tables).map_err(|c| pointer(c, "tables"))?;
    // SAFETY: non-null and aligned; VrsConfig has only f32 and u32 fields, so any initialised
    // bytes are a value of it.
    let c = unsafe { config.read() };
    // SAFETY: non-null and aligned (BoundaryTables has VrsBoundaryTables's size and alignment,
    // asserted above, and is made of u32 words only, so any initialised bytes are a value of
    // it); valid and unchanged for the monitor's life by the caller's guarantee.
    let t: &'static BoundaryTables = unsafe { &*tables.cast::<BoundaryTables>() };
    let monitor = Monitor::new(self::config(&c)?, t).map_err(|e| classify(&e))?;
    // SAFETY: the storage is 8-aligned and large enough (asserted at compile time); writing a
    // value over bytes that hold no live object drops nothing.
    unsafe { m.storage.as_mut_ptr().cast::<Monitor<'static>>().write(monitor) };
    m.initialised = MAGIC;
    Ok(())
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
        inside: u8::from(c.inside),
    }
}

fn level(l: AlertLevel) -> u8 {
    match l {
        AlertLevel::Clear => VRS_LEVEL_CLEAR,
        AlertLevel::Caution => VRS_LEVEL_CAUTION,
        AlertLevel::Warning => VRS_LEVEL_WARNING,
        AlertLevel::Invalid => VRS_LEVEL_INVALID,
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
        johnson_2005_inside: u8::from(o.johnson_2005_inside),
    }
}

/// The inputs in the crate's form.
fn inputs(i: &VrsInputs) -> Inputs {
    let thrust = if i.thrust_n == 0.0 {
        Thrust::Weight { mass_kg: i.mass_kg, load_factor: i.load_factor }
    } else {
        Thrust::Newtons(i.thrust_n)
    };
    Inputs {
        vx_m_s: i.vx_m_s,
        vz_m_s: i.vz_m_s,
        thrust,
        density_kg_m3: i.density_kg_m3,
        rotor_speed_rad_s: i.rotor_speed_rad_s,
    }
}

/// Processes one sample taken `dt_s` seconds after the previous one. Never panics, bounded
/// time; storage no successful init wrote, or a null or misaligned pointer, gives
/// `VRS_LEVEL_INVALID` with NaN values.
///
/// # Safety
/// `monitor` is null or points to a `VrsMonitor` that only [`vrs_monitor_init`] wrote (or
/// whose `initialised` word is not the init's magic value, e.g. zeroed storage), not in use by
/// another thread or interrupt during the call; `inputs` is null or valid.
#[no_mangle]
pub unsafe extern "C" fn vrs_monitor_update(
    monitor: *mut VrsMonitor,
    dt_s: f32,
    inputs: *const VrsInputs,
) -> VrsOutputs {
    if usable(monitor.cast_const()).is_err() || usable(inputs).is_err() {
        return unusable();
    }
    // SAFETY: non-null and aligned; valid and not in use elsewhere by the caller's guarantee.
    let m = unsafe { &mut *monitor };
    if m.initialised != MAGIC {
        return unusable();
    }
    // SAFETY: non-null and aligned; VrsInputs has only f32 fields.
    let i = unsafe { inputs.read() };
    // SAFETY: the magic value is written only after a monitor was written into the storage,
    // which is aligned and large enough for it; nothing else writes the storage.
    let mon = unsafe { &mut *m.storage.as_mut_ptr().cast::<Monitor<'static>>() };
    outputs(&mon.update(dt_s, &self::inputs(&i)))
}

/// The outputs of an update that could not run.
fn unusable() -> VrsOutputs {
    let invalid = VrsCriterion {
        nu: f32::NAN,
        eta_plus_nu: f32::NAN,
        one_plus_nu_eta: f32::NAN,
        z_w_per_s: f32::NAN,
        descent_margin_m_s: f32::NAN,
        forward_speed_to_exit_m_s: f32::NAN,
        status: vrs_monitor::Status::INPUTS_UNUSABLE.bits(),
        inside: 0,
    };
    VrsOutputs {
        level: VRS_LEVEL_INVALID,
        raw_level: VRS_LEVEL_INVALID,
        input_flags: 0,
        eta: f32::NAN,
        mu_bar: f32::NAN,
        v_h_m_s: f32::NAN,
        ct: f32::NAN,
        vz_rate_m_s2: f32::NAN,
        time_to_warning_s: f32::NAN,
        warning: invalid,
        caution: invalid,
        johnson_2005_inside: 0,
    }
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
