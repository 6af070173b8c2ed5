//! # The monitor's one schema: every input and output, flat
//!
//! Each value the monitor takes or gives has one definition here — its name, its unit, what it
//! means and what "no value" is — and every interface is generated from it or checked against
//! it by a test (docs/monitor.md, "One schema"):
//!
//! | interface | inputs | outputs |
//! |---|---|---|
//! | Rust | [`crate::Inputs`] (the thrust as [`crate::Thrust`]) | [`crate::Outputs`] (`Option` for "no value"), flattened by [`Outputs::values`] |
//! | C and C++ | `VrsInputs` | `VrsOutputs`, nested per threshold: `warning.nu` is `nu_warning` |
//! | Python | `Monitor.update`'s arguments | its dict's keys, `replay`'s arrays |
//! | FMU | the input variables | the output variables |
//! | `host-sim replay` | the CSV's columns (`time_s` for `dt_s`) | the CSV's columns after `line` and `time_s` |
//!
//! **The flattening rule**: a per-threshold value `x` with unit suffix `_u` is
//! `x_warning_u` / `x_caution_u` (the threshold before the unit: `z_w_per_s` →
//! `z_w_warning_per_s`); one without a unit suffix is `x_warning` (`nu` → `nu_warning`).
//!
//! **No value** has one spelling per medium: `None` in Rust, NaN in every float of C, the FMU,
//! Python and CSV (an empty CSV field never means anything). Flags and levels always have a
//! value.

use crate::monitor::alert::AlertLevel;
use crate::monitor::outputs::{Criterion, Outputs};

/// [`INPUTS`]' `thrust_source`: the thrust is measured (`thrust_n`).
pub const THRUST_MEASURED: u32 = 1;
/// [`INPUTS`]' `thrust_source`: the thrust is the weight (`mass_kg` · g · `load_factor`).
pub const THRUST_WEIGHT: u32 = 2;

/// How a value is carried.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Kind {
    /// An alert level, as its code: 0 clear, 1 caution, 2 warning, 3 invalid
    /// ([`AlertLevel::code`]).
    Level,
    /// An IEEE-754 single (NaN: no value).
    Real,
    /// True or false (1 or 0).
    Bool,
    /// A set of flag bits ([`crate::InputFlags`] or [`crate::Status`]).
    Flags,
    /// An integer code (the thrust source: [`THRUST_MEASURED`], [`THRUST_WEIGHT`]).
    Code,
}

/// One value of the schema.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Field {
    /// Its flat name (every interface's).
    pub name: &'static str,
    /// How it is carried.
    pub kind: Kind,
    /// SI unit ("" when non-dimensional or not a quantity).
    pub unit: &'static str,
    /// What it is (the C header's, the FMU's and Python's description).
    pub description: &'static str,
    /// When it has no value (NaN; `None` in Rust), or "" when it always has one.
    pub no_value: &'static str,
}

const fn field(
    name: &'static str,
    kind: Kind,
    unit: &'static str,
    description: &'static str,
    no_value: &'static str,
) -> Field {
    Field { name, kind, unit, description, no_value }
}

const UNUSABLE: &str = "an unusable sample";

/// Every input, in the order of the C ABI's `VrsInputs` (with `dt_s`, the time step, first:
/// an argument of `update` in Rust and C, derived from the time in the FMU and replay).
pub const INPUTS: [Field; 9] = [
    field(
        "dt_s",
        Kind::Real,
        "s",
        "Time since the previous sample (1e-6 to 10 s; else the last valid one is used)",
        "",
    ),
    field("vx_m_s", Kind::Real, "m/s", "In-plane (edgewise) airspeed of the rotor, |V_x| <= 150 m/s", ""),
    field(
        "vz_m_s",
        Kind::Real,
        "m/s",
        "Axial airspeed along the rotor axis, positive up (climb), |V_z| <= 150 m/s",
        "",
    ),
    field(
        "thrust_source",
        Kind::Code,
        "",
        "Which thrust is given: 1 measured (thrust_n), 2 the weight (mass_kg x g x load_factor)",
        "",
    ),
    field("thrust_n", Kind::Real, "N", "Measured rotor thrust, 1e-3 to 1e7 N (thrust_source 1)", "the weight is given"),
    field("mass_kg", Kind::Real, "kg", "Mass, 0.1 to 1e5 kg (thrust_source 2)", "the thrust is measured"),
    field("load_factor", Kind::Real, "", "Load factor n, 0.2 to 4 (thrust_source 2)", "the thrust is measured"),
    field("density_kg_m3", Kind::Real, "kg/m3", "Air density, 0.3 to 1.5 kg/m3", ""),
    field("rotor_speed_rad_s", Kind::Real, "rad/s", "Rotor speed, 0.3 to 2 x nominal", ""),
];

/// Outputs of [`OUTPUTS`] before the per-threshold ones.
const HEAD: usize = 9;
/// Per-threshold outputs (each twice: Warning, then Caution).
pub const PER_THRESHOLD: usize = 8;
/// Number of outputs.
pub const OUTPUT_COUNT: usize = HEAD + 2 * PER_THRESHOLD + 1;

/// The per-threshold fields, written once: stem, unit suffix, kind, unit, description and "no
/// value"; [`CRITERION`] names them as the nested structs do (`Criterion`, `VrsCriterion`), and
/// [`OUTPUTS`] flattened by the rule of the module docs (the threshold between stem and unit
/// suffix), by construction.
macro_rules! criterion_fields {
    ($($stem:literal $suffix:literal $kind:ident $unit:literal $desc:literal $none:expr;)*) => {
        /// The per-threshold values as the nested structs name them ([`crate::Criterion`], the
        /// C ABI's `VrsCriterion`), in their order.
        pub const CRITERION: [Field; PER_THRESHOLD] =
            [$(field(concat!($stem, $suffix), Kind::$kind, $unit, $desc, $none)),*];
        const WARNING: [Field; PER_THRESHOLD] = [$(field(
            concat!($stem, "_warning", $suffix), Kind::$kind, $unit, concat!($desc, " (Warning, N = 2)"), $none
        )),*];
        const CAUTION: [Field; PER_THRESHOLD] = [$(field(
            concat!($stem, "_caution", $suffix), Kind::$kind, $unit, concat!($desc, " (Caution, N = 3)"), $none
        )),*];
    };
}

criterion_fields! {
    "nu" "" Real "" "nu = V_i / V_h of (M3)" UNUSABLE;
    "eta_plus_nu" "" Real "" "eta + nu, the normalised flow through the disk" UNUSABLE;
    "one_plus_nu_eta" "" Real "" "1 + nu_eta = d(eta + nu)/d eta (negative: heave unstable)" UNUSABLE;
    "z_w" "_per_s" Real "1/s" "Heave eigenvalue Z_w of (M7) (positive: unstable)" UNUSABLE;
    "descent_margin" "_m_s" Real "m/s"
        "Descent-rate increase, at the current V_x, until the region is entered (0 inside)"
        "no region at this V_x, the rotor already past it, or an unusable sample";
    "forward_speed_to_exit" "_m_s" Real "m/s"
        "Forward-speed increase, at the current V_z, that leaves the region (0 outside)"
        "inside a region still open at the table's end (status REGION_OPEN), or an unusable sample";
    "status" "" Flags "" "Model status flags (Status bits, the C ABI's VRS_STATUS_ constants)" "";
    "inside" "" Bool "" "Inside the region (Caution's contains Warning's)" "";
}

/// The outputs before the per-threshold ones, in `VrsOutputs`' order.
const HEAD_FIELDS: [Field; HEAD] = [
    field(
        "level",
        Kind::Level,
        "",
        "Level shown (after the alert rules): 0 clear, 1 caution, 2 warning, 3 invalid",
        "",
    ),
    field("raw_level", Kind::Level, "", "This sample's level (before the alert rules)", ""),
    field(
        "input_flags",
        Kind::Flags,
        "",
        "Inputs rejected and why (InputFlags bits, the C ABI's VRS_INPUT_ constants)",
        "",
    ),
    field("eta", Kind::Real, "", "eta = V_z / V_h (the filtered V_z)", UNUSABLE),
    field("mu_bar", Kind::Real, "", "mu_bar = |V_x| / V_h (the filtered V_x)", UNUSABLE),
    field("v_h_m_s", Kind::Real, "m/s", "Hover induced velocity V_h = sqrt(T / (2 rho A))", UNUSABLE),
    field("ct", Kind::Real, "", "Thrust coefficient C_T = T / (rho A (Omega R)^2)", UNUSABLE),
    field("vz_rate_m_s2", Kind::Real, "m/s2", "Filtered dV_z/dt (negative: descent rate increasing)", UNUSABLE),
    field(
        "time_to_warning_s",
        Kind::Real,
        "s",
        "Predicted time to Warning at the filtered dV_z/dt (0 inside the Warning region)",
        "not converging on Warning, or an unusable sample",
    ),
];

/// The last output.
const JOHNSON: Field = field(
    "johnson_2005_inside",
    Kind::Bool,
    "",
    "Inside Johnson 2005's zero-damping region (a second criterion beside the verdict; it does not set the level)",
    "",
);

const fn assemble() -> [Field; OUTPUT_COUNT] {
    let mut out = [JOHNSON; OUTPUT_COUNT];
    let mut i = 0;
    while i < HEAD {
        out[i] = HEAD_FIELDS[i];
        i += 1;
    }
    let mut k = 0;
    while k < PER_THRESHOLD {
        out[HEAD + k] = WARNING[k];
        out[HEAD + PER_THRESHOLD + k] = CAUTION[k];
        k += 1;
    }
    out
}

/// Every output, flat, in the order of the C ABI's `VrsOutputs` with its nested criteria
/// flattened by the rule in the module docs (Warning's, then Caution's).
pub const OUTPUTS: [Field; OUTPUT_COUNT] = assemble();

/// One output value, as [`Kind`] carries it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Value {
    /// A level's code.
    Level(u8),
    /// A single (NaN: no value).
    Real(f32),
    /// A boolean.
    Bool(bool),
    /// Flag bits.
    Flags(u32),
}

impl Value {
    /// The value as a double (FMI and Python carry every number as one): the level's code, the
    /// single widened exactly, 1 or 0, the bits.
    pub fn to_f64(self) -> f64 {
        match self {
            Value::Level(c) => f64::from(c),
            Value::Real(v) => f64::from(v),
            Value::Bool(b) => f64::from(u8::from(b)),
            Value::Flags(f) => f64::from(f),
        }
    }
}

fn nan(v: Option<f32>) -> Value {
    Value::Real(v.unwrap_or(f32::NAN))
}

fn criterion(c: &Criterion) -> [Value; PER_THRESHOLD] {
    [
        Value::Real(c.nu),
        Value::Real(c.eta_plus_nu),
        Value::Real(c.one_plus_nu_eta),
        Value::Real(c.z_w_per_s),
        nan(c.descent_margin_m_s),
        nan(c.forward_speed_to_exit_m_s),
        Value::Flags(u32::from(c.status.bits())),
        Value::Bool(c.inside),
    ]
}

impl Outputs {
    /// The outputs flat, in [`OUTPUTS`]' order, `None` as NaN: what the C ABI, the FMU,
    /// Python and replay carry.
    pub fn values(&self) -> [Value; OUTPUT_COUNT] {
        let [w0, w1, w2, w3, w4, w5, w6, w7] = criterion(&self.criteria.warning);
        let [c0, c1, c2, c3, c4, c5, c6, c7] = criterion(&self.criteria.caution);
        [
            Value::Level(self.level.code()),
            Value::Level(self.raw_level.code()),
            Value::Flags(self.input_flags.bits()),
            Value::Real(self.eta),
            Value::Real(self.mu_bar),
            Value::Real(self.v_h_m_s),
            Value::Real(self.ct),
            Value::Real(self.vz_rate_m_s2),
            nan(self.time_to_warning_s),
            w0,
            w1,
            w2,
            w3,
            w4,
            w5,
            w6,
            w7,
            c0,
            c1,
            c2,
            c3,
            c4,
            c5,
            c6,
            c7,
            Value::Bool(self.johnson_2005_inside),
        ]
    }
}

impl AlertLevel {
    /// The level's code in every flat interface: 0 clear, 1 caution, 2 warning, 3 invalid.
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The level of a code (None outside 0 ..= 3).
    pub const fn from_code(code: u8) -> Option<AlertLevel> {
        match code {
            0 => Some(AlertLevel::Clear),
            1 => Some(AlertLevel::Caution),
            2 => Some(AlertLevel::Warning),
            3 => Some(AlertLevel::Invalid),
            _ => None,
        }
    }
}
