//! # vrs-monitor's C and C++ ABI
//!
//! The monitor firmware links (`vrs_monitor::Monitor`) for C and C++: caller-owned storage (no
//! heap, no globals), a configuration struct checked once with an error code and the field it
//! names, boundary tables generated on the ground (`host-sim boundary --emit c`) checked word by
//! word, and an update that takes plain C structs and returns one. The header
//! `include/vrs_monitor.h` is generated from this file by cbindgen (`cargo run --release
//! --manifest-path ffi/header/Cargo.toml`), which also checks that its structs are the crate's
//! one schema (`vrs_monitor::schema`: the names flattened, the descriptions) and that its flag
//! constants are the crate's bits.
//!
//! Soundness: nothing the caller provides is read as a Rust `bool`, enum or reference to a
//! type with invalid bit patterns. The configuration and inputs are `f32` and `u32` fields (the
//! thrust source an integer code, checked like any field); the tables are an array of `u32`
//! words (any bit pattern is a value), checked — magic, layout, CRC-32, every field's range —
//! before any field is decoded, and re-verified one word per update while the monitor runs;
//! pointers are checked for null and alignment before they are dereferenced. Init writes the
//! caller's storage through raw pointers and never reads it (it may hold anything); update
//! reads the storage's mark first, which must be this build's (magic, ABI version and a hash of
//! the layout and the build), so storage another build left (`.noinit` RAM across a firmware
//! update) is refused.
//!
//! Contract: no function panics or allocates; a refused init returns its code and writes the
//! error struct (when one is given); an update of storage that no successful init of this
//! build wrote returns `VRS_LEVEL_INVALID` with NaN values and `VRS_INPUT_MONITOR_NOT_INITIALISED`.
//! `unsafe` is confined to this file: the pointer reads and writes — each with the caller's
//! obligation stated at the function and a SAFETY note at the block.
#![no_std]
#![deny(unsafe_op_in_unsafe_fn, missing_docs)]

use core::ffi::c_char;
use core::mem::{align_of, size_of};
use vrs_monitor::{
    BoundaryTables, ConfigError, Criterion, Hysteresis, InputFlags, Inputs, Monitor, MonitorConfig, OperatingRange,
    Outputs, ParamError, Rotor, RvmConstants, Status, TablesError, Thrust, Tracking,
};

/// Version of this ABI (the header's `VRS_ABI_VERSION`; [`vrs_abi_version`] returns the
/// library's): changes whenever a type, a constant's meaning or a function's contract changes.
pub const VRS_ABI_VERSION: u32 = 5;

/// Bytes of [`VrsMonitor`] (the C test checks `sizeof(VrsMonitor)`): the monitor's state and
/// the init's mark.
pub const VRS_MONITOR_SIZE: usize = 456;
/// Alignment of [`VrsMonitor`], bytes.
pub const VRS_MONITOR_ALIGN: usize = 8;
/// 32-bit words of [`VrsBoundaryTables`] (layout: `vrs_monitor::BoundaryTables`).
pub const VRS_TABLE_WORDS: usize = 497;
/// C_T nodes of the boundary tables.
pub const VRS_CT_NODES: usize = 16;
/// μ̄ nodes of each boundary table.
pub const VRS_BOUNDARY_NODES: usize = 12;

/// Most instructions of one `vrs_monitor_update` on a Cortex-M4F with the staggered tracking
/// (host-sim/firmware/budgets.toml's `insns_max`, checked by `host-sim target-bench`).
pub const VRS_UPDATE_INSTRUCTIONS_BUDGET: u32 = 3100;
/// Most stack one `vrs_monitor_update` uses, bytes (budgets.toml's `stack_bytes`).
pub const VRS_UPDATE_STACK_BUDGET_BYTES: u32 = 800;
/// Most instructions of one `vrs_monitor_init` (budgets.toml's `init_insns_max`).
pub const VRS_INIT_INSTRUCTIONS_BUDGET: u32 = 42_000;
/// Most stack one `vrs_monitor_init` uses, bytes (budgets.toml's `init_stack_bytes`): size the
/// calling task's stack for this, not for the update's.
pub const VRS_INIT_STACK_BUDGET_BYTES: u32 = 3600;

/// [`VrsConfig::tracking`]: the inflow criteria staggered over five samples (the update within
/// [`VRS_UPDATE_INSTRUCTIONS_BUDGET`]; criteria up to nine samples old).
pub const VRS_TRACKING_STAGGERED: u32 = 0;
/// [`VrsConfig::tracking`]: the criteria at every sample (more instructions per update:
/// host-sim/figures/TARGET.md).
pub const VRS_TRACKING_EVERY_SAMPLE: u32 = 1;

/// [`VrsInputs::thrust_source`]: the thrust is measured ([`VrsInputs::thrust_n`]).
pub const VRS_THRUST_MEASURED: u32 = 1;
/// [`VrsInputs::thrust_source`]: the thrust is the weight ([`VrsInputs::mass_kg`] · g ·
/// [`VrsInputs::load_factor`]).
pub const VRS_THRUST_WEIGHT: u32 = 2;
const _: () = assert!(VRS_THRUST_MEASURED == vrs_monitor::schema::THRUST_MEASURED);
const _: () = assert!(VRS_THRUST_WEIGHT == vrs_monitor::schema::THRUST_WEIGHT);

/// [`VrsOutputs::input_flags`]: V_x is NaN or infinite.
pub const VRS_INPUT_VX_NOT_FINITE: u32 = 1 << 0;
/// |V_x| > 150 m/s.
pub const VRS_INPUT_VX_OUT_OF_RANGE: u32 = 1 << 1;
/// V_z is NaN or infinite.
pub const VRS_INPUT_VZ_NOT_FINITE: u32 = 1 << 2;
/// |V_z| > 150 m/s.
pub const VRS_INPUT_VZ_OUT_OF_RANGE: u32 = 1 << 3;
/// The thrust (or mass, or load factor) the source names is NaN or infinite.
pub const VRS_INPUT_THRUST_NOT_FINITE: u32 = 1 << 4;
/// The thrust, mass or load factor the source names is outside its range (zero or negative
/// included).
pub const VRS_INPUT_THRUST_OUT_OF_RANGE: u32 = 1 << 5;
/// Density is NaN or infinite.
pub const VRS_INPUT_DENSITY_NOT_FINITE: u32 = 1 << 6;
/// Density outside 0.3 to 1.5 kg/m³.
pub const VRS_INPUT_DENSITY_OUT_OF_RANGE: u32 = 1 << 7;
/// Rotor speed is NaN or infinite.
pub const VRS_INPUT_ROTOR_SPEED_NOT_FINITE: u32 = 1 << 8;
/// Rotor speed outside 0.3 to 2 × nominal.
pub const VRS_INPUT_ROTOR_SPEED_OUT_OF_RANGE: u32 = 1 << 9;
/// dt is NaN, ≤ 0 or > 10 s: the filters and timers run on the last valid dt (not unusable).
pub const VRS_INPUT_DT_INVALID: u32 = 1 << 10;
/// η, μ̄ or C_T outside the model's range was clamped (the level is still valid).
pub const VRS_INPUT_MODEL_INPUT_CLAMPED: u32 = 1 << 11;
/// Inputs unusable; the last valid level is held (at most `invalid_hold_s`).
pub const VRS_INPUT_HOLDING_LAST_LEVEL: u32 = 1 << 12;
/// C_T outside the tables' span: the nearer end's boundary is used (not unusable).
pub const VRS_INPUT_CT_OUTSIDE_TABLES: u32 = 1 << 13;
/// [`VrsInputs::thrust_source`] is neither [`VRS_THRUST_MEASURED`] nor [`VRS_THRUST_WEIGHT`].
pub const VRS_INPUT_THRUST_SOURCE_INVALID: u32 = 1 << 14;
/// The tables no longer match their CRC-32 (re-verified one word per update): every later
/// sample unusable; initialise again.
pub const VRS_INPUT_TABLES_CORRUPTED: u32 = 1 << 15;
/// The storage holds no monitor this library's init wrote (never initialised, a refused init,
/// or another build's or layout's storage): no update ran.
pub const VRS_INPUT_MONITOR_NOT_INITIALISED: u32 = 1 << 16;
/// Warming up (at start, or after a dropout longer than the hold): the level reads
/// `VRS_LEVEL_INVALID` until the entry time has passed since the first usable sample, unless
/// an alert's evidence is complete.
pub const VRS_INPUT_WARMING_UP: u32 = 1 << 17;

/// [`VrsCriterion::status`]: an input to the model was NaN or infinite.
pub const VRS_STATUS_INPUT_NOT_FINITE: u16 = 1 << 0;
/// An input to the model was outside its range and clamped.
pub const VRS_STATUS_INPUT_CLAMPED: u16 = 1 << 1;
/// (M3) has more than one root here (or a close pair could not be excluded).
pub const VRS_STATUS_ROOT_NOT_UNIQUE: u16 = 1 << 2;
/// A ring lay outside the tabulated domain (far-field scaling used).
pub const VRS_STATUS_TABLE_DOMAIN_LEFT: u16 = 1 << 3;
/// A solver reached its bound, or the tracking has been confined to a bracket too long.
pub const VRS_STATUS_NOT_CONVERGED: u16 = 1 << 4;
/// The tracked root has not settled yet.
pub const VRS_STATUS_TRACKING: u16 = 1 << 5;
/// Inside a region still open at the end of its table (no exit speed).
pub const VRS_STATUS_REGION_OPEN: u16 = 1 << 6;
/// The criteria are an earlier sample's point that differs from this one's (staggered).
pub const VRS_STATUS_STALE: u16 = 1 << 7;
/// The sample was unusable (see `input_flags`): the criteria carry no value.
pub const VRS_STATUS_INPUTS_UNUSABLE: u16 = 1 << 8;

/// Every `VRS_INPUT_` constant with the crate's name of its flag (checked below, and by the
/// header generator against the header).
const INPUT_FLAGS: [(u32, InputFlags); 18] = [
    (VRS_INPUT_VX_NOT_FINITE, InputFlags::VX_NOT_FINITE),
    (VRS_INPUT_VX_OUT_OF_RANGE, InputFlags::VX_OUT_OF_RANGE),
    (VRS_INPUT_VZ_NOT_FINITE, InputFlags::VZ_NOT_FINITE),
    (VRS_INPUT_VZ_OUT_OF_RANGE, InputFlags::VZ_OUT_OF_RANGE),
    (VRS_INPUT_THRUST_NOT_FINITE, InputFlags::THRUST_NOT_FINITE),
    (VRS_INPUT_THRUST_OUT_OF_RANGE, InputFlags::THRUST_OUT_OF_RANGE),
    (VRS_INPUT_DENSITY_NOT_FINITE, InputFlags::DENSITY_NOT_FINITE),
    (VRS_INPUT_DENSITY_OUT_OF_RANGE, InputFlags::DENSITY_OUT_OF_RANGE),
    (VRS_INPUT_ROTOR_SPEED_NOT_FINITE, InputFlags::ROTOR_SPEED_NOT_FINITE),
    (VRS_INPUT_ROTOR_SPEED_OUT_OF_RANGE, InputFlags::ROTOR_SPEED_OUT_OF_RANGE),
    (VRS_INPUT_DT_INVALID, InputFlags::DT_INVALID),
    (VRS_INPUT_MODEL_INPUT_CLAMPED, InputFlags::MODEL_INPUT_CLAMPED),
    (VRS_INPUT_HOLDING_LAST_LEVEL, InputFlags::HOLDING_LAST_LEVEL),
    (VRS_INPUT_CT_OUTSIDE_TABLES, InputFlags::CT_OUTSIDE_TABLES),
    (VRS_INPUT_THRUST_SOURCE_INVALID, InputFlags::THRUST_SOURCE_INVALID),
    (VRS_INPUT_TABLES_CORRUPTED, InputFlags::TABLES_CORRUPTED),
    (VRS_INPUT_MONITOR_NOT_INITIALISED, InputFlags::MONITOR_NOT_INITIALISED),
    (VRS_INPUT_WARMING_UP, InputFlags::WARMING_UP),
];
/// Every `VRS_STATUS_` constant with the crate's flag.
const STATUS_FLAGS: [(u16, Status); 9] = [
    (VRS_STATUS_INPUT_NOT_FINITE, Status::INPUT_NOT_FINITE),
    (VRS_STATUS_INPUT_CLAMPED, Status::INPUT_CLAMPED),
    (VRS_STATUS_ROOT_NOT_UNIQUE, Status::ROOT_NOT_UNIQUE),
    (VRS_STATUS_TABLE_DOMAIN_LEFT, Status::TABLE_DOMAIN_LEFT),
    (VRS_STATUS_NOT_CONVERGED, Status::NOT_CONVERGED),
    (VRS_STATUS_TRACKING, Status::TRACKING),
    (VRS_STATUS_REGION_OPEN, Status::REGION_OPEN),
    (VRS_STATUS_STALE, Status::STALE),
    (VRS_STATUS_INPUTS_UNUSABLE, Status::INPUTS_UNUSABLE),
];
const _: () = {
    let mut i = 0;
    let mut all = 0;
    while i < INPUT_FLAGS.len() {
        assert!(INPUT_FLAGS[i].0 == INPUT_FLAGS[i].1.bits(), "a VRS_INPUT_ constant is not the crate's bit");
        all |= INPUT_FLAGS[i].0;
        i += 1;
    }
    assert!(all == InputFlags::all().bits(), "a crate input flag has no VRS_INPUT_ constant");
    let mut i = 0;
    let mut all = 0;
    while i < STATUS_FLAGS.len() {
        assert!(STATUS_FLAGS[i].0 == STATUS_FLAGS[i].1.bits(), "a VRS_STATUS_ constant is not the crate's bit");
        all |= STATUS_FLAGS[i].0;
        i += 1;
    }
    assert!(all == Status::all().bits(), "a crate status flag has no VRS_STATUS_ constant");
};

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
/// Init: a table word outside its field's range (the error: field `tables word`, the word's index in
/// `value`, the layout's first and last index in `min` and `max`).
pub const VRS_INIT_TABLES_MALFORMED: u32 = 9;
/// Init: the tables are for another rotor; the error names the first field that differs,
/// its value in the configuration (`value`) and in the tables (`min` = `max`). Take the
/// rotor from the tables with [`vrs_tables_read`].
pub const VRS_INIT_TABLES_ROTOR_MISMATCH: u32 = 10;
/// Init: the tables are for other model constants (named as for
/// [`VRS_INIT_TABLES_ROTOR_MISMATCH`]), or the configuration asks for a model the tables do
/// not hold.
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
/// [`vrs_monitor_update`], and write it no other way. Its bytes must have been written before
/// an update reads them: a static (zeroed by C), memset, or any earlier init (successful or
/// not) — an update of such storage that no successful init of this build wrote is refused.
#[repr(C)]
pub struct VrsMonitor {
    /// Written last by a successful init: "VRSM" in the high 32 bits, [`vrs_layout_id`] in the
    /// low; cleared first by every init. Any other value: no monitor.
    pub mark: u64,
    /// The monitor.
    pub storage: [u64; VRS_MONITOR_STORAGE_WORDS],
}

/// 64-bit words of [`VrsMonitor::storage`]: `(VRS_MONITOR_SIZE - 8) / 8`.
pub const VRS_MONITOR_STORAGE_WORDS: usize = 56;
const _: () = assert!(8 + 8 * VRS_MONITOR_STORAGE_WORDS == VRS_MONITOR_SIZE);

/// FNV-1a (32-bit) of `bytes`, continued from `h`.
const fn fnv1a(mut h: u32, bytes: &[u8]) -> u32 {
    let mut i = 0;
    while i < bytes.len() {
        h = (h ^ bytes[i] as u32).wrapping_mul(0x0100_0193);
        i += 1;
    }
    h
}

/// This build's layout: the ABI version, the storage's and the monitor's size and alignment,
/// the tables' size, and the build (a hash of the sources, the compiler, the target and the
/// profile, from build.rs), hashed.
const LAYOUT_ID: u32 = {
    let mut h = fnv1a(0x811C_9DC5, env!("VRS_BUILD_ID").as_bytes());
    let sizes = [
        VRS_ABI_VERSION,
        VRS_MONITOR_SIZE as u32,
        size_of::<Monitor<'static>>() as u32,
        align_of::<Monitor<'static>>() as u32,
        vrs_monitor::TABLE_WORDS as u32,
    ];
    let mut i = 0;
    while i < sizes.len() {
        h = fnv1a(h, &sizes[i].to_le_bytes());
        i += 1;
    }
    h
};

/// The mark of storage a successful init of this build wrote.
const MARK: u64 = (0x5652_534D << 32) | LAYOUT_ID as u64; // "VRSM", the layout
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

/// One sample's inputs (SI; rotor frame), as `vrs_monitor::schema::INPUTS` defines them (the
/// time step is `vrs_monitor_update`'s argument). Every field is range-checked; a NaN or
/// infinite value is flagged in the outputs' `input_flags`, never silently replaced; the
/// fields the thrust source does not use are not read.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsInputs {
    /// In-plane (edgewise) airspeed of the rotor, |V_x| <= 150 m/s
    pub vx_m_s: f32,
    /// Axial airspeed along the rotor axis, positive up (climb), |V_z| <= 150 m/s
    pub vz_m_s: f32,
    /// Which thrust is given: 1 measured (thrust_n), 2 the weight (mass_kg x g x load_factor)
    pub thrust_source: u32,
    /// Measured rotor thrust, 1e-3 to 1e7 N (thrust_source 1)
    pub thrust_n: f32,
    /// Mass, 0.1 to 1e5 kg (thrust_source 2)
    pub mass_kg: f32,
    /// Load factor n, 0.2 to 4 (thrust_source 2)
    pub load_factor: f32,
    /// Air density, 0.3 to 1.5 kg/m3
    pub density_kg_m3: f32,
    /// Rotor speed, 0.3 to 2 x nominal
    pub rotor_speed_rad_s: f32,
}

/// One threshold's criteria (`vrs_monitor::schema::CRITERION`; NaN where a value does not
/// exist).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsCriterion {
    /// nu = V_i / V_h of (M3)
    pub nu: f32,
    /// eta + nu, the normalised flow through the disk
    pub eta_plus_nu: f32,
    /// 1 + nu_eta = d(eta + nu)/d eta (negative: heave unstable)
    pub one_plus_nu_eta: f32,
    /// Heave eigenvalue Z_w of (M7) (positive: unstable)
    pub z_w_per_s: f32,
    /// Descent-rate increase, at the current V_x, until the region is entered (0 inside)
    pub descent_margin_m_s: f32,
    /// Forward-speed increase, at the current V_z, that leaves the region (0 outside)
    pub forward_speed_to_exit_m_s: f32,
    /// Model status flags (Status bits, the C ABI's VRS_STATUS_ constants)
    pub status: u16,
    /// Inside the region (Caution's contains Warning's)
    pub inside: u8,
}

/// What [`vrs_monitor_update`] returns (`vrs_monitor::schema::OUTPUTS`, its criteria nested
/// per threshold; NaN where a value does not exist).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct VrsOutputs {
    /// Level shown (after the alert rules): 0 clear, 1 caution, 2 warning, 3 invalid
    pub level: u8,
    /// This sample's level (before the alert rules)
    pub raw_level: u8,
    /// Inputs rejected and why (InputFlags bits, the C ABI's VRS_INPUT_ constants)
    pub input_flags: u32,
    /// eta = V_z / V_h (the filtered V_z)
    pub eta: f32,
    /// mu_bar = |V_x| / V_h (the filtered V_x)
    pub mu_bar: f32,
    /// Hover induced velocity V_h = sqrt(T / (2 rho A))
    pub v_h_m_s: f32,
    /// Thrust coefficient C_T = T / (rho A (Omega R)^2)
    pub ct: f32,
    /// Filtered dV_z/dt (negative: descent rate increasing)
    pub vz_rate_m_s2: f32,
    /// Predicted time to Warning at the filtered dV_z/dt (0 inside the Warning region)
    pub time_to_warning_s: f32,
    /// The Warning (N = 2) criteria.
    pub warning: VrsCriterion,
    /// The Caution (N = 3) criteria.
    pub caution: VrsCriterion,
    /// Inside Johnson 2005's zero-damping region (a second criterion beside the verdict; it does not set the level)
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

    /// The malformed word: field "tables word", its index in `value` (0 to the last word).
    fn word(word: u16) -> VrsInitError {
        VrsInitError::new("tables word", f32::from(word), 0.0, (VRS_TABLE_WORDS - 1) as f32)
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
        ConfigError::Tables(TablesError::RotorMismatch { field, tables, config }) => {
            (VRS_INIT_TABLES_ROTOR_MISMATCH, VrsInitError::new(field.name(), config, tables, tables))
        }
        ConfigError::Tables(TablesError::ModelMismatch { field, tables, config }) => {
            (VRS_INIT_TABLES_MODEL_MISMATCH, VrsInitError::new(field.name(), config, tables, tables))
        }
        ConfigError::ModelNotSupported => (VRS_INIT_TABLES_MODEL_MISMATCH, none()),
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
        rotor: c_rotor(&r),
        constants: c_constants(&k),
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

/// A rotor in C form.
fn c_rotor(r: &Rotor) -> VrsRotor {
    VrsRotor {
        radius_m: r.radius_m,
        blades: u32::from(r.blades),
        solidity: r.solidity,
        lift_slope_per_rad: r.lift_slope_per_rad,
        twist_rad: r.twist_rad,
        rotor_speed_rad_s: r.rotor_speed_rad_s,
    }
}

/// Model constants in C form.
fn c_constants(k: &RvmConstants) -> VrsRvmConstants {
    VrsRvmConstants {
        k_gamma: k.k_gamma,
        nu_peak: k.nu_peak,
        eta_peak: k.eta_peak,
        core_radius: k.core_radius,
        spacing_factor: k.spacing_factor,
        axial_strength: k.axial_strength,
        in_plane_age_offset: k.in_plane_age_offset,
        in_plane_transport: k.in_plane_transport,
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
/// `monitor` (when usable) is marked uninitialised. The storage is written, never read: it may
/// hold anything, or nothing yet.
///
/// # Safety
/// Each pointer is null (refused) or points to memory valid for its type: `config` and
/// `tables` initialised, `monitor` and `error` writable (their contents are not read);
/// `tables` must stay valid and unchanged for as long as the monitor is used (a `const` in
/// flash; a later corruption is flagged by the updates, `VRS_INPUT_TABLES_CORRUPTED`);
/// `monitor` is not used by another thread or interrupt during the call.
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
    // SAFETY: null, misaligned (not written) or writable by the caller's guarantee.
    unsafe { write_error(error, detail) };
    code
}

/// Writes `detail` to `error` when it is non-null and aligned.
///
/// # Safety
/// `error` is null or writable.
unsafe fn write_error(error: *mut VrsInitError, detail: VrsInitError) {
    if usable(error).is_ok() {
        // SAFETY: non-null and aligned, writable by the caller's guarantee; a write through
        // the raw pointer reads nothing.
        unsafe { error.write(detail) };
    }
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
    // SAFETY: non-null and aligned, writable by the caller's guarantee; the field is written
    // through a raw pointer (no reference to storage that may hold no valid value).
    unsafe { (&raw mut (*monitor).mark).write(0) };
    usable(config).map_err(|c| pointer(c, "config"))?;
    usable(tables).map_err(|c| pointer(c, "tables"))?;
    // SAFETY: non-null and aligned; VrsConfig has only f32 and u32 fields, so any initialised
    // bytes are a value of it.
    let c = unsafe { config.read() };
    // SAFETY: non-null and aligned (BoundaryTables has VrsBoundaryTables's size and alignment,
    // asserted above, and is made of u32 words only, so any initialised bytes are a value of
    // it); valid and unchanged for the monitor's life by the caller's guarantee.
    let t: &'static BoundaryTables = unsafe { &*tables.cast::<BoundaryTables>() };
    let monitor_value = Monitor::new(self::config(&c)?, t).map_err(|e| classify(&e))?;
    // SAFETY: the storage is 8-aligned and large enough (asserted at compile time) and
    // writable; the write through the raw pointer neither reads nor drops what was there.
    unsafe { (&raw mut (*monitor).storage).cast::<Monitor<'static>>().write(monitor_value) };
    // SAFETY: as for the first write of the mark; written last, after the monitor.
    unsafe { (&raw mut (*monitor).mark).write(MARK) };
    Ok(())
}

/// Checks `tables` (magic, layout, CRC-32, every field's range, as init does) and writes the
/// rotor and the model constants they were generated for to `rotor` and `constants` (each when
/// not null): the values a configuration must hold for init to accept these tables. Returns
/// `VRS_INIT_OK`, or the tables' refusal (`VRS_INIT_NULL_POINTER` for a null `tables`, `error`
/// then written as by init); nothing is written to `rotor` and `constants` on a refusal.
///
/// # Safety
/// `tables` is null or valid and initialised; `rotor`, `constants` and `error` are null or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn vrs_tables_read(
    tables: *const VrsBoundaryTables,
    rotor: *mut VrsRotor,
    constants: *mut VrsRvmConstants,
    error: *mut VrsInitError,
) -> u32 {
    let result = match usable(tables) {
        Err(code) => Err((code, VrsInitError::new("tables", f32::NAN, f32::NAN, f32::NAN))),
        Ok(()) => {
            // SAFETY: non-null and aligned, initialised by the caller's guarantee; any bytes
            // are a value of the all-u32 type.
            let t: &BoundaryTables = unsafe { &*tables.cast::<BoundaryTables>() };
            t.validate().map(|()| t).map_err(|e| classify(&ConfigError::Tables(e)))
        }
    };
    match result {
        Ok(t) => {
            let (r, k) = (t.rotor(), t.constants());
            if usable(rotor).is_ok() {
                // SAFETY: non-null and aligned, writable by the caller's guarantee.
                unsafe { rotor.write(c_rotor(&r)) };
            }
            if usable(constants).is_ok() {
                // SAFETY: as for the rotor.
                unsafe { constants.write(c_constants(&k)) };
            }
            VRS_INIT_OK
        }
        Err((code, detail)) => {
            // SAFETY: null or writable by the caller's guarantee.
            unsafe { write_error(error, detail) };
            code
        }
    }
}

/// The layout identifier this library marks its storage with (the low 32 bits of
/// [`VrsMonitor::mark`]): equal between two libraries only if their ABI version, storage and
/// monitor layout, tables and build (sources, compiler, target, profile) are. Firmware that
/// keeps a monitor in RAM across a reset can log it; storage marked by another build is
/// refused.
#[no_mangle]
pub extern "C" fn vrs_layout_id() -> u32 {
    LAYOUT_ID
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

/// The outputs in C form.
fn outputs(o: &Outputs) -> VrsOutputs {
    VrsOutputs {
        level: o.level.code(),
        raw_level: o.raw_level.code(),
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

/// The inputs in the crate's form (the thrust source through `Thrust::from_source`: an
/// unknown code is `Thrust::Unknown`, flagged by the monitor).
fn inputs(i: &VrsInputs) -> Inputs {
    Inputs {
        vx_m_s: i.vx_m_s,
        vz_m_s: i.vz_m_s,
        thrust: Thrust::from_source(i.thrust_source, i.thrust_n, i.mass_kg, i.load_factor),
        density_kg_m3: i.density_kg_m3,
        rotor_speed_rad_s: i.rotor_speed_rad_s,
    }
}

/// The inputs of a sample that came without any (a null or misaligned `inputs`): every value
/// NaN and no thrust source, so the monitor flags each input.
const NO_INPUTS: VrsInputs = VrsInputs {
    vx_m_s: f32::NAN,
    vz_m_s: f32::NAN,
    thrust_source: 0,
    thrust_n: f32::NAN,
    mass_kg: f32::NAN,
    load_factor: f32::NAN,
    density_kg_m3: f32::NAN,
    rotor_speed_rad_s: f32::NAN,
};

/// Processes one sample taken `dt_s` seconds after the previous one. Never panics, bounded
/// time. Storage that no successful init of this build wrote, or a null or misaligned
/// `monitor`, gives `VRS_LEVEL_INVALID` with NaN values and
/// `VRS_INPUT_MONITOR_NOT_INITIALISED` (nothing is updated); a null or misaligned `inputs` is
/// a sample without inputs (every value NaN: each input flagged, the sample unusable).
///
/// # Safety
/// `monitor` is null or points to a `VrsMonitor` whose bytes have been written (a zeroed
/// static, memset, an init of any build) and that only [`vrs_monitor_init`] has written since
/// it was marked, not in use by another thread or interrupt during the call; `inputs` is null
/// or valid.
#[no_mangle]
pub unsafe extern "C" fn vrs_monitor_update(
    monitor: *mut VrsMonitor,
    dt_s: f32,
    inputs: *const VrsInputs,
) -> VrsOutputs {
    if usable(monitor.cast_const()).is_err() {
        return NOT_INITIALISED;
    }
    // SAFETY: non-null and aligned; its bytes written by the caller's guarantee; read through
    // the raw pointer as a u64 (any bits are a value).
    if unsafe { (&raw const (*monitor).mark).read() } != MARK {
        return NOT_INITIALISED;
    }
    let i = if usable(inputs).is_ok() {
        // SAFETY: non-null and aligned; VrsInputs has only f32 and u32 fields.
        unsafe { inputs.read() }
    } else {
        NO_INPUTS
    };
    // SAFETY: the mark is this build's, written only after a monitor of this layout was written
    // into the storage, which is aligned and large enough for it; nothing else writes the
    // storage, and no other reference to it exists during the call.
    let mon = unsafe { &mut *(&raw mut (*monitor).storage).cast::<Monitor<'static>>() };
    outputs(&mon.update(dt_s, &self::inputs(&i)))
}

/// The criteria of an update that could not run.
const NO_CRITERION: VrsCriterion = VrsCriterion {
    nu: f32::NAN,
    eta_plus_nu: f32::NAN,
    one_plus_nu_eta: f32::NAN,
    z_w_per_s: f32::NAN,
    descent_margin_m_s: f32::NAN,
    forward_speed_to_exit_m_s: f32::NAN,
    status: VRS_STATUS_INPUTS_UNUSABLE,
    inside: 0,
};

/// The outputs of an update that could not run: no monitor in the storage.
const NOT_INITIALISED: VrsOutputs = VrsOutputs {
    level: VRS_LEVEL_INVALID,
    raw_level: VRS_LEVEL_INVALID,
    input_flags: VRS_INPUT_MONITOR_NOT_INITIALISED,
    eta: f32::NAN,
    mu_bar: f32::NAN,
    v_h_m_s: f32::NAN,
    ct: f32::NAN,
    vz_rate_m_s2: f32::NAN,
    time_to_warning_s: f32::NAN,
    warning: NO_CRITERION,
    caution: NO_CRITERION,
    johnson_2005_inside: 0,
};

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
