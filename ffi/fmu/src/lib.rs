//! The VRS monitor as an FMI 2.0 co-simulation FMU.
//!
//! FMI 2.0 rather than 3.0: the tools the users have (FMPy, Simulink's FMU Import, Dymola,
//! OpenModelica, most test benches) all import 2.0 co-simulation FMUs, while 3.0 import is
//! still partial in several of them; nothing here needs 3.0 (no clocks, no arrays).
//!
//! The model: the monitor of the no_std crate, [`vrs_monitor::Monitor`], with the ground tables
//! computed from the parameters (rotor, envelope, RVM constants) when initialisation ends, as
//! `host-sim boundary --emit` computes them. Its variables are [`VARIABLES`]; value references
//! are their indices. Defaults are `MonitorConfig::DAUPHIN`'s, so with its defaults the FMU is
//! the monitor `host-sim replay --rotor dauphin` runs.
//!
//! Sampling: `fmi2DoStep(t, h)` takes the inputs set for time t as one sample of the monitor,
//! with dt = t − (the previous step's t) (0 at the first step), and its outputs are that
//! sample's when the step returns (at t + h): a sampled block with one step of output delay,
//! as a discrete controller is. The outputs before the first step are the unusable sample's
//! (level 3, NaN values).
//!
//! Every exported function catches panics and reports `fmi2Fatal`; none reads a clock.
#![deny(unsafe_op_in_unsafe_fn)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::fmt::Write as _;
use std::sync::Mutex;
use vrs_monitor::{
    BoundaryTables, Hysteresis, Inputs, Monitor, MonitorConfig, OperatingRange, Outputs, Rotor, RvmConstants, Thrust,
    Tracking,
};

/// The model's identifier (the library's name inside the FMU).
pub const MODEL_IDENTIFIER: &str = "vrs_monitor";
/// The FMU's GUID (changes whenever a variable or its meaning changes).
pub const GUID: &str = "{5f0e6c2a-3b1d-4e7a-9c21-vrs-monitor-3}";

/// Type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
}

/// Causality of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Fixed at initialisation.
    Parameter,
    Input,
    Output,
}

/// One variable of the model description.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    pub name: &'static str,
    pub kind: Kind,
    pub causality: Causality,
    /// Start value of a parameter or input (outputs have none).
    pub start: f64,
    pub unit: &'static str,
    pub description: &'static str,
}

const fn v(
    name: &'static str,
    kind: Kind,
    causality: Causality,
    start: f64,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable { name, kind, causality, start, unit, description }
}

use Causality::{Input, Output, Parameter};
use Kind::{Boolean, Integer, Real};

const D: MonitorConfig = MonitorConfig::DAUPHIN;
const NAN: f64 = f64::NAN;

/// Every variable, in value-reference order.
pub const VARIABLES: &[Variable] = &[
    // The rotor.
    v("radius_m", Real, Parameter, D.rotor.radius_m as f64, "m", "Rotor radius R"),
    v("blades", Integer, Parameter, D.rotor.blades as f64, "", "Number of blades N_b"),
    v("solidity", Real, Parameter, D.rotor.solidity as f64, "", "Rotor solidity sigma"),
    v("lift_slope_per_rad", Real, Parameter, D.rotor.lift_slope_per_rad as f64, "1/rad", "Blade lift-curve slope a"),
    v("twist_rad", Real, Parameter, D.rotor.twist_rad as f64, "rad", "Linear blade twist theta_tw"),
    v(
        "rotor_speed_nominal_rad_s",
        Real,
        Parameter,
        D.rotor.rotor_speed_rad_s as f64,
        "rad/s",
        "Nominal rotor speed Omega",
    ),
    // The nominal condition and the envelope the ground tables cover.
    v("nominal_mass_kg", Real, Parameter, D.nominal_mass_kg as f64, "kg", "Nominal mass (Z_w when thrust is measured)"),
    v("nominal_density_kg_m3", Real, Parameter, D.nominal_density_kg_m3 as f64, "kg/m3", "Nominal air density"),
    v("mass_min_kg", Real, Parameter, D.operating.mass_kg.0 as f64, "kg", "Envelope: lowest mass"),
    v("mass_max_kg", Real, Parameter, D.operating.mass_kg.1 as f64, "kg", "Envelope: highest mass"),
    v("density_min_kg_m3", Real, Parameter, D.operating.density_kg_m3.0 as f64, "kg/m3", "Envelope: lowest density"),
    v("density_max_kg_m3", Real, Parameter, D.operating.density_kg_m3.1 as f64, "kg/m3", "Envelope: highest density"),
    v("load_factor_min", Real, Parameter, D.operating.load_factor.0 as f64, "", "Envelope: lowest load factor"),
    v("load_factor_max", Real, Parameter, D.operating.load_factor.1 as f64, "", "Envelope: highest load factor"),
    v(
        "rotor_speed_fraction_min",
        Real,
        Parameter,
        D.operating.rotor_speed_fraction.0 as f64,
        "",
        "Envelope: lowest rotor speed / nominal",
    ),
    v(
        "rotor_speed_fraction_max",
        Real,
        Parameter,
        D.operating.rotor_speed_fraction.1 as f64,
        "",
        "Envelope: highest rotor speed / nominal",
    ),
    // The RVM constants (MODEL.md names).
    v("k_gamma", Real, Parameter, D.constants.k_gamma as f64, "", "RVM ring strength factor k_Gamma (P8)"),
    v("nu_peak", Real, Parameter, D.constants.nu_peak as f64, "", "RVM peak induced velocity nu_peak"),
    v("eta_peak", Real, Parameter, D.constants.eta_peak as f64, "", "RVM eta at the peak"),
    v("core_radius", Real, Parameter, D.constants.core_radius as f64, "", "Ring core radius delta/R (M5)"),
    v("spacing_factor", Real, Parameter, D.constants.spacing_factor as f64, "", "Ring spacing factor (M1)"),
    v("axial_strength", Real, Parameter, D.constants.axial_strength as f64, "", "Forward-flight strength p (M9)"),
    v(
        "in_plane_age_offset",
        Real,
        Parameter,
        D.constants.in_plane_age_offset as f64,
        "",
        "Aft sweep age offset a (M10)",
    ),
    v(
        "in_plane_transport",
        Real,
        Parameter,
        D.constants.in_plane_transport as f64,
        "",
        "Wake transport factor k_x (M11)",
    ),
    // The monitor's configuration.
    v(
        "every_sample_tracking",
        Boolean,
        Parameter,
        0.0,
        "",
        "Track the inflow criteria at every sample (false: staggered, the firmware's)",
    ),
    v("entry_s", Real, Parameter, D.hysteresis.entry_s as f64, "s", "Time inside a region before its level is shown"),
    v("exit_s", Real, Parameter, D.hysteresis.exit_s as f64, "s", "Time outside before a level is cleared"),
    v(
        "invalid_hold_s",
        Real,
        Parameter,
        D.hysteresis.invalid_hold_s as f64,
        "s",
        "Longest hold of a level over unusable samples",
    ),
    v(
        "velocity_filter_s",
        Real,
        Parameter,
        D.velocity_filter_s as f64,
        "s",
        "Time constant of the V_x, V_z low-pass filter",
    ),
    v("accel_filter_s", Real, Parameter, D.accel_filter_s as f64, "s", "Time constant of the dV_z/dt filter"),
    // Inputs.
    v("vx_m_s", Real, Input, 0.0, "m/s", "In-plane airspeed V_x"),
    v("vz_m_s", Real, Input, 0.0, "m/s", "Axial airspeed V_z (positive up)"),
    v("thrust_n", Real, Input, 0.0, "N", "Measured thrust (0: the weight, mass_kg x g x load_factor)"),
    v("mass_kg", Real, Input, D.nominal_mass_kg as f64, "kg", "Mass"),
    v("load_factor", Real, Input, 1.0, "", "Load factor"),
    v("density_kg_m3", Real, Input, D.nominal_density_kg_m3 as f64, "kg/m3", "Air density"),
    v("rotor_speed_rad_s", Real, Input, D.rotor.rotor_speed_rad_s as f64, "rad/s", "Rotor speed"),
    // Outputs.
    v("level", Integer, Output, NAN, "", "Level shown: 0 clear, 1 caution, 2 warning, 3 invalid"),
    v("raw_level", Integer, Output, NAN, "", "This sample's level (before hysteresis)"),
    v("eta", Real, Output, NAN, "", "eta = V_z / V_h"),
    v("mu_bar", Real, Output, NAN, "", "mu_bar = |V_x| / V_h"),
    v("v_h_m_s", Real, Output, NAN, "m/s", "Hover induced velocity V_h"),
    v("ct", Real, Output, NAN, "", "Thrust coefficient C_T"),
    v("vz_rate_m_s2", Real, Output, NAN, "m/s2", "Filtered dV_z/dt"),
    v("time_to_warning_s", Real, Output, NAN, "s", "Predicted time to Warning (NaN: none)"),
    v("johnson_2005_inside", Boolean, Output, NAN, "", "Inside Johnson 2005's zero-damping region (second criterion)"),
    v("input_flags", Integer, Output, NAN, "", "Input flags (vrs_monitor::InputFlags bits)"),
    v("nu_warning", Real, Output, NAN, "", "nu of the Warning (N = 2) criteria"),
    v("one_plus_nu_eta_warning", Real, Output, NAN, "", "1 + nu_eta, N = 2 (negative: unstable)"),
    v("z_w_warning_per_s", Real, Output, NAN, "1/s", "Heave eigenvalue Z_w, N = 2 (positive: unstable)"),
    v("inside_warning", Boolean, Output, NAN, "", "Inside the Warning region"),
    v("descent_margin_warning_m_s", Real, Output, NAN, "m/s", "Descent-rate increase until Warning (NaN: none)"),
    v(
        "forward_speed_to_exit_warning_m_s",
        Real,
        Output,
        NAN,
        "m/s",
        "Forward-speed increase that leaves Warning (NaN: none)",
    ),
    v("status_warning", Integer, Output, NAN, "", "Model status flags, N = 2"),
    v("nu_caution", Real, Output, NAN, "", "nu of the Caution (N = 3) criteria"),
    v("one_plus_nu_eta_caution", Real, Output, NAN, "", "1 + nu_eta, N = 3"),
    v("z_w_caution_per_s", Real, Output, NAN, "1/s", "Heave eigenvalue Z_w, N = 3"),
    v("inside_caution", Boolean, Output, NAN, "", "Inside the Caution region"),
    v("descent_margin_caution_m_s", Real, Output, NAN, "m/s", "Descent-rate increase until Caution (NaN: none)"),
    v(
        "forward_speed_to_exit_caution_m_s",
        Real,
        Output,
        NAN,
        "m/s",
        "Forward-speed increase that leaves Caution (NaN: none)",
    ),
    v("status_caution", Integer, Output, NAN, "", "Model status flags, N = 3"),
];

/// The value reference of `name` (a compile-time lookup: a wrong name does not build).
const fn vr(name: &str) -> usize {
    let mut i = 0;
    while i < VARIABLES.len() {
        if str_eq(VARIABLES[i].name, name) {
            return i;
        }
        i += 1;
    }
    panic!("no such variable")
}

const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The value reference of a variable by name, resolved at compile time.
macro_rules! at {
    ($name:literal) => {
        const { vr($name) }
    };
}

/// The units the variables use, as FMI 2.0 base-unit exponents (kg, m, s, rad).
const UNITS: &[(&str, [i32; 4])] = &[
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("kg", [1, 0, 0, 0]),
    ("kg/m3", [1, -3, 0, 0]),
    ("N", [1, 1, -2, 0]),
    ("s", [0, 0, 1, 0]),
    ("1/s", [0, 0, -1, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
    ("1/rad", [0, 0, 0, -1]),
];

/// The FMU's modelDescription.xml.
pub fn model_description() -> String {
    let mut x = String::new();
    let _ = writeln!(x, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"vrs_monitor\" guid=\"{GUID}\" \
         description=\"Vortex-ring-state monitor of a helicopter rotor (ring vortex model of Chen and Prasad): \
         Warning and Caution levels, margins and heave-stability criteria\" \
         generationTool=\"vrs-monitor-fmu {}\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">",
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" \
         canInterpolateInputs=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" \
         canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"false\" canSerializeFMUstate=\"false\" \
         providesDirectionalDerivative=\"false\"/>"
    );
    let _ = writeln!(x, "  <UnitDefinitions>");
    for (name, [kg, m, s, rad]) in UNITS {
        let mut attrs = String::new();
        for (k, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
            if *e != 0 {
                let _ = write!(attrs, " {k}=\"{e}\"");
            }
        }
        let _ = writeln!(x, "    <Unit name=\"{name}\"><BaseUnit{attrs}/></Unit>");
    }
    let _ = writeln!(x, "  </UnitDefinitions>");
    let _ = writeln!(x, "  <DefaultExperiment startTime=\"0\" stopTime=\"60\" stepSize=\"0.05\"/>");
    let _ = writeln!(x, "  <ModelVariables>");
    for (i, var) in VARIABLES.iter().enumerate() {
        let (causality, variability) = match var.causality {
            Parameter => ("parameter", "fixed"),
            Input => ("input", if var.kind == Real { "continuous" } else { "discrete" }),
            Output => ("output", if var.kind == Real { "continuous" } else { "discrete" }),
        };
        let _ = write!(
            x,
            "    <ScalarVariable name=\"{}\" valueReference=\"{i}\" causality=\"{causality}\" variability=\"{variability}\" description=\"{}\"",
            var.name, var.description
        );
        if var.causality == Parameter {
            x.push_str(" initial=\"exact\"");
        }
        x.push('>');
        let start = match var.causality {
            Output => String::new(),
            _ => match var.kind {
                // Shortest form that reads back to the same double.
                Real => format!(" start=\"{:?}\"", var.start),
                Integer => format!(" start=\"{}\"", var.start as i64),
                Boolean => format!(" start=\"{}\"", var.start != 0.0),
            },
        };
        let unit =
            if var.unit.is_empty() || var.kind != Real { String::new() } else { format!(" unit=\"{}\"", var.unit) };
        let tag = match var.kind {
            Real => "Real",
            Integer => "Integer",
            Boolean => "Boolean",
        };
        let _ = writeln!(x, "<{tag}{start}{unit}/></ScalarVariable>");
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    let outputs: Vec<usize> =
        VARIABLES.iter().enumerate().filter(|(_, v)| v.causality == Output).map(|(i, _)| i + 1).collect();
    let _ = writeln!(x, "    <Outputs>");
    for i in &outputs {
        let _ = writeln!(x, "      <Unknown index=\"{i}\"/>");
    }
    let _ = writeln!(x, "    </Outputs>");
    let _ = writeln!(x, "    <InitialUnknowns>");
    for i in &outputs {
        let _ = writeln!(x, "      <Unknown index=\"{i}\"/>");
    }
    let _ = writeln!(x, "    </InitialUnknowns>");
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

/// The configuration the parameters in `values` give.
fn config(values: &[f64]) -> MonitorConfig {
    let f = |i: usize| values[i] as f32;
    let blades = values[at!("blades")];
    MonitorConfig {
        rotor: Rotor {
            radius_m: f(at!("radius_m")),
            // Out of u8's range: 0, which the rotor's check refuses by name.
            blades: if (0.0..=255.0).contains(&blades) { blades as u8 } else { 0 },
            solidity: f(at!("solidity")),
            lift_slope_per_rad: f(at!("lift_slope_per_rad")),
            twist_rad: f(at!("twist_rad")),
            rotor_speed_rad_s: f(at!("rotor_speed_nominal_rad_s")),
        },
        constants: RvmConstants {
            k_gamma: f(at!("k_gamma")),
            nu_peak: f(at!("nu_peak")),
            eta_peak: f(at!("eta_peak")),
            core_radius: f(at!("core_radius")),
            spacing_factor: f(at!("spacing_factor")),
            axial_strength: f(at!("axial_strength")),
            in_plane_age_offset: f(at!("in_plane_age_offset")),
            in_plane_transport: f(at!("in_plane_transport")),
        },
        tracking: if values[at!("every_sample_tracking")] != 0.0 { Tracking::EverySample } else { Tracking::Staggered },
        nominal_mass_kg: f(at!("nominal_mass_kg")),
        nominal_density_kg_m3: f(at!("nominal_density_kg_m3")),
        hysteresis: Hysteresis {
            entry_s: f(at!("entry_s")),
            exit_s: f(at!("exit_s")),
            invalid_hold_s: f(at!("invalid_hold_s")),
        },
        velocity_filter_s: f(at!("velocity_filter_s")),
        accel_filter_s: f(at!("accel_filter_s")),
        operating: OperatingRange {
            mass_kg: (f(at!("mass_min_kg")), f(at!("mass_max_kg"))),
            density_kg_m3: (f(at!("density_min_kg_m3")), f(at!("density_max_kg_m3"))),
            load_factor: (f(at!("load_factor_min")), f(at!("load_factor_max"))),
            rotor_speed_fraction: (f(at!("rotor_speed_fraction_min")), f(at!("rotor_speed_fraction_max"))),
        },
    }
}

/// The ground tables of each configuration met in this process, computed once (about 0.2 s)
/// and kept for the process's life (a monitor borrows its tables).
type Cache = Vec<(Rotor, RvmConstants, (f32, f32), &'static BoundaryTables)>;
static TABLES: Mutex<Cache> = Mutex::new(Vec::new());

/// The monitor of `c`, or the configuration's error (naming the field and its range).
pub fn monitor(c: MonitorConfig) -> Result<Monitor<'static>, String> {
    c.validate().map_err(|e| e.to_string())?;
    let key = (c.rotor, c.constants, c.ct_range());
    let tables = {
        let mut cache = TABLES.lock().unwrap_or_else(|e| e.into_inner());
        match cache.iter().find(|(r, k, range, _)| (*r, *k, *range) == key) {
            Some(&(.., t)) => t,
            None => {
                let t = BoundaryTables::compute(&c.rotor, c.constants, key.2).map_err(|e| e.to_string())?;
                let t: &'static BoundaryTables = Box::leak(Box::new(t));
                cache.push((key.0, key.1, key.2, t));
                t
            }
        }
    };
    Monitor::new(c, tables).map_err(|e| e.to_string())
}

/// Where an instance is in FMI's state machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
    Error,
}

/// The outputs' values of `o`, by variable.
fn write_outputs(values: &mut [f64], o: &Outputs) {
    let nan = |v: Option<f32>| v.map_or(f64::NAN, f64::from);
    let b = |x: bool| if x { 1.0 } else { 0.0 };
    let (w, c) = (&o.criteria.warning, &o.criteria.caution);
    for (i, value) in [
        (at!("level"), f64::from(o.level as u8)),
        (at!("raw_level"), f64::from(o.raw_level as u8)),
        (at!("eta"), f64::from(o.eta)),
        (at!("mu_bar"), f64::from(o.mu_bar)),
        (at!("v_h_m_s"), f64::from(o.v_h_m_s)),
        (at!("ct"), f64::from(o.ct)),
        (at!("vz_rate_m_s2"), f64::from(o.vz_rate_m_s2)),
        (at!("time_to_warning_s"), nan(o.time_to_warning_s)),
        (at!("johnson_2005_inside"), b(o.johnson_2005_inside)),
        (at!("input_flags"), f64::from(o.input_flags.bits())),
        (at!("nu_warning"), f64::from(w.nu)),
        (at!("one_plus_nu_eta_warning"), f64::from(w.one_plus_nu_eta)),
        (at!("z_w_warning_per_s"), f64::from(w.z_w_per_s)),
        (at!("inside_warning"), b(w.inside)),
        (at!("descent_margin_warning_m_s"), nan(w.descent_margin_m_s)),
        (at!("forward_speed_to_exit_warning_m_s"), nan(w.forward_speed_to_exit_m_s)),
        (at!("status_warning"), f64::from(w.status.bits())),
        (at!("nu_caution"), f64::from(c.nu)),
        (at!("one_plus_nu_eta_caution"), f64::from(c.one_plus_nu_eta)),
        (at!("z_w_caution_per_s"), f64::from(c.z_w_per_s)),
        (at!("inside_caution"), b(c.inside)),
        (at!("descent_margin_caution_m_s"), nan(c.descent_margin_m_s)),
        (at!("forward_speed_to_exit_caution_m_s"), nan(c.forward_speed_to_exit_m_s)),
        (at!("status_caution"), f64::from(c.status.bits())),
    ] {
        values[i] = value;
    }
}

/// The outputs before any step: the unusable sample's.
fn initial_outputs(values: &mut [f64]) {
    for (v, var) in values.iter_mut().zip(VARIABLES) {
        if var.causality == Output {
            *v = f64::NAN;
        }
    }
    for (i, value) in [
        (at!("level"), 3.0),
        (at!("raw_level"), 3.0),
        (at!("input_flags"), 0.0),
        (at!("status_warning"), 0.0),
        (at!("status_caution"), 0.0),
        (at!("johnson_2005_inside"), 0.0),
        (at!("inside_warning"), 0.0),
        (at!("inside_caution"), 0.0),
    ] {
        values[i] = value;
    }
}

/// One FMU instance.
pub struct Instance {
    name: String,
    logger: Option<Logger>,
    environment: *mut c_void,
    logging: bool,
    phase: Phase,
    values: Vec<f64>,
    monitor: Option<Monitor<'static>>,
    last_time: Option<f64>,
}

/// The environment's logger (`fmi2CallbackLogger`, variadic in C: called with a "%s" format).
type Logger = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

/// FMI 2.0's status codes.
pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;
pub const FATAL: c_int = 4;

impl Instance {
    /// A fresh instance: parameters and inputs at their starts, outputs unusable.
    pub fn new(name: &str) -> Instance {
        let mut values: Vec<f64> = VARIABLES.iter().map(|v| v.start).collect();
        initial_outputs(&mut values);
        Instance {
            name: name.into(),
            logger: None,
            environment: std::ptr::null_mut(),
            logging: false,
            phase: Phase::Instantiated,
            values,
            monitor: None,
            last_time: None,
        }
    }

    fn log(&self, status: c_int, category: &str, message: &str) {
        let Some(logger) = self.logger else { return };
        if status == OK && !self.logging {
            return;
        }
        let (Ok(name), Ok(cat), Ok(msg)) =
            (CString::new(self.name.clone()), CString::new(category), CString::new(message))
        else {
            return;
        };
        // SAFETY: the logger is the environment's fmi2CallbackLogger, called as FMI 2.0 defines
        // it; every string is NUL-terminated and lives across the call; "%s" takes the one
        // string argument passed.
        unsafe { logger(self.environment, name.as_ptr(), status, cat.as_ptr(), c"%s".as_ptr(), msg.as_ptr()) };
    }

    /// An error: logged, the status returned.
    fn fail(&mut self, status: c_int, message: &str) -> c_int {
        self.log(status, "logStatusError", message);
        if status >= ERROR {
            self.phase = Phase::Error;
        }
        status
    }

    /// Sets variable `vr` to `value` where FMI 2.0 allows it in the current phase.
    pub fn set(&mut self, vr: usize, value: f64) -> c_int {
        let Some(var) = VARIABLES.get(vr) else {
            return self.fail(ERROR, &format!("value reference {vr} does not exist (0 to {})", VARIABLES.len() - 1));
        };
        let allowed = match var.causality {
            Parameter => matches!(self.phase, Phase::Instantiated | Phase::Initialization),
            Input => self.phase != Phase::Terminated && self.phase != Phase::Error,
            Output => false,
        };
        if !allowed {
            return self
                .fail(ERROR, &format!("{} cannot be set now ({:?}, {:?})", var.name, var.causality, self.phase));
        }
        self.values[vr] = value;
        OK
    }

    /// The value of variable `vr`.
    pub fn get(&self, vr: usize) -> Option<f64> {
        self.values.get(vr).copied()
    }

    pub fn enter_initialization(&mut self) -> c_int {
        if self.phase != Phase::Instantiated {
            return self.fail(ERROR, "fmi2EnterInitializationMode: not after fmi2Instantiate");
        }
        self.phase = Phase::Initialization;
        OK
    }

    /// Builds the monitor from the parameters (the ground tables computed here).
    pub fn exit_initialization(&mut self) -> c_int {
        if self.phase != Phase::Initialization {
            return self.fail(ERROR, "fmi2ExitInitializationMode: not in initialization mode");
        }
        match monitor(config(&self.values)) {
            Ok(m) => {
                self.monitor = Some(m);
                self.phase = Phase::Stepping;
                OK
            }
            Err(e) => self.fail(ERROR, &format!("the parameters are refused: {e}")),
        }
    }

    /// One sample: the inputs as set for `time`, dt from the previous step's time.
    pub fn step(&mut self, time: f64, step: f64) -> c_int {
        if self.phase != Phase::Stepping {
            return self.fail(ERROR, "fmi2DoStep: not after fmi2ExitInitializationMode");
        }
        if !(step.is_finite() && step >= 0.0) || self.last_time.is_some_and(|p| time <= p) {
            return self.fail(ERROR, &format!("fmi2DoStep at t = {time} with h = {step}: time must increase"));
        }
        let x = |i: usize| self.values[i] as f32;
        let thrust_n = x(at!("thrust_n"));
        let inputs = Inputs {
            vx_m_s: x(at!("vx_m_s")),
            vz_m_s: x(at!("vz_m_s")),
            thrust: if thrust_n == 0.0 {
                Thrust::Weight { mass_kg: x(at!("mass_kg")), load_factor: x(at!("load_factor")) }
            } else {
                Thrust::Newtons(thrust_n)
            },
            density_kg_m3: x(at!("density_kg_m3")),
            rotor_speed_rad_s: x(at!("rotor_speed_rad_s")),
        };
        let dt = self.last_time.map_or(0.0, |p| (time - p) as f32);
        self.last_time = Some(time);
        let Some(m) = self.monitor.as_mut() else { return self.fail(ERROR, "no monitor") };
        let o = m.update(dt, &inputs);
        write_outputs(&mut self.values, &o);
        OK
    }

    pub fn reset(&mut self) {
        let (name, logger, environment, logging) = (self.name.clone(), self.logger, self.environment, self.logging);
        *self = Instance::new(&name);
        (self.logger, self.environment, self.logging) = (logger, environment, logging);
    }
}

// ---- the FMI 2.0 C functions ----------------------------------------------------------------

/// fmi2CallbackFunctions.
#[repr(C)]
pub struct CallbackFunctions {
    logger: Option<Logger>,
    allocate_memory: *const c_void,
    free_memory: *const c_void,
    step_finished: *const c_void,
    component_environment: *mut c_void,
}

/// Runs `f` on the instance `c` (null or freed: fmi2Error), catching panics (fmi2Fatal).
///
/// # Safety
/// `c` is null or a pointer `fmi2Instantiate` returned and `fmi2FreeInstance` has not freed,
/// used by one thread at a time (FMI 2.0's rule).
unsafe fn with(c: *mut c_void, f: impl FnOnce(&mut Instance) -> c_int) -> c_int {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: by the caller's guarantee, `c` is a live instance from `Box::into_raw`.
    let inst = unsafe { &mut *c.cast::<Instance>() };
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(inst))).unwrap_or(FATAL)
}

/// A C string, or "" for null.
///
/// # Safety
/// `s` is null or a NUL-terminated string.
unsafe fn text(s: *const c_char) -> String {
    if s.is_null() {
        return String::new();
    }
    // SAFETY: non-null and NUL-terminated by the caller's guarantee.
    unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
}

/// `n` elements at `p` as a slice (empty for n = 0 or null).
///
/// # Safety
/// `p` is null or points to `n` valid elements.
unsafe fn elements<'a, T>(p: *const T, n: usize) -> &'a [T] {
    if p.is_null() || n == 0 {
        return &[];
    }
    // SAFETY: `n` valid elements at `p` by the caller's guarantee.
    unsafe { std::slice::from_raw_parts(p, n) }
}

/// `n` writable elements at `p` (empty for n = 0 or null).
///
/// # Safety
/// `p` is null or points to `n` writable elements.
unsafe fn elements_mut<'a, T>(p: *mut T, n: usize) -> &'a mut [T] {
    if p.is_null() || n == 0 {
        return &mut [];
    }
    // SAFETY: `n` writable elements at `p` by the caller's guarantee.
    unsafe { std::slice::from_raw_parts_mut(p, n) }
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// The modelDescription.xml of this library (what `build_fmu.py` writes into the FMU), as a
/// NUL-terminated string owned by the library.
#[no_mangle]
pub extern "C" fn vrs_fmu_model_description() -> *const c_char {
    static XML: std::sync::OnceLock<CString> = std::sync::OnceLock::new();
    XML.get_or_init(|| CString::new(model_description()).unwrap_or_default()).as_ptr()
}

/// # Safety
/// FMI 2.0's contract for fmi2Instantiate: the strings are null or NUL-terminated, `functions`
/// is null or valid for the instance's life.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    _resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> *mut c_void {
    // SAFETY: null or NUL-terminated by the caller's guarantee.
    let (name, guid) = unsafe { (text(instance_name), text(guid)) };
    // SAFETY: null or valid by the caller's guarantee.
    let callbacks = unsafe { functions.as_ref() };
    let mut inst = Instance::new(&name);
    if let Some(cb) = callbacks {
        (inst.logger, inst.environment) = (cb.logger, cb.component_environment);
    }
    inst.logging = logging_on != 0;
    const CO_SIMULATION: c_int = 1;
    if fmu_type != CO_SIMULATION {
        inst.log(ERROR, "logStatusError", "this FMU is for co-simulation only (fmi2CoSimulation)");
        return std::ptr::null_mut();
    }
    if guid != GUID {
        inst.log(ERROR, "logStatusError", &format!("GUID {guid} is not this FMU's {GUID}"));
        return std::ptr::null_mut();
    }
    Box::into_raw(Box::new(inst)).cast()
}

/// # Safety
/// `c` is null or an instance not yet freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    if !c.is_null() {
        // SAFETY: from Box::into_raw in fmi2Instantiate, freed once by the caller's guarantee.
        drop(unsafe { Box::from_raw(c.cast::<Instance>()) });
    }
}

/// # Safety
/// `c` as for every function: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: *mut c_void,
    on: c_int,
    _n: usize,
    _categories: *const *const c_char,
) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe {
        with(c, |i| {
            i.logging = on != 0;
            OK
        })
    }
}

/// # Safety
/// `c`: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: *mut c_void,
    _tolerance_defined: c_int,
    _tolerance: f64,
    _start_time: f64,
    _stop_time_defined: c_int,
    _stop_time: f64,
) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe {
        with(c, |i| {
            if i.phase == Phase::Instantiated {
                OK
            } else {
                i.fail(ERROR, "fmi2SetupExperiment: not after fmi2Instantiate")
            }
        })
    }
}

/// # Safety
/// `c`: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { with(c, Instance::enter_initialization) }
}

/// # Safety
/// `c`: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { with(c, Instance::exit_initialization) }
}

/// # Safety
/// `c`: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe {
        with(c, |i| {
            i.phase = Phase::Terminated;
            OK
        })
    }
}

/// # Safety
/// `c`: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe {
        with(c, |i| {
            i.reset();
            OK
        })
    }
}

/// Reads `n` variables into `out`, converted by `conv`.
///
/// # Safety
/// `c`: null or a live instance; `vrs` and `out` null or `n` elements.
unsafe fn get_values<T>(
    c: *mut c_void,
    vrs: *const c_uint,
    n: usize,
    out: *mut T,
    kind: Kind,
    conv: fn(f64) -> T,
) -> c_int {
    // SAFETY: as the caller guarantees.
    let (vrs, out) = unsafe { (elements(vrs, n), elements_mut(out, n)) };
    // SAFETY: as the caller guarantees.
    unsafe {
        with(c, |i| {
            for (r, o) in vrs.iter().zip(out.iter_mut()) {
                match (i.get(*r as usize), VARIABLES.get(*r as usize)) {
                    (Some(v), Some(var)) if var.kind == kind => *o = conv(v),
                    _ => return i.fail(ERROR, &format!("value reference {r} is not a {kind:?} variable")),
                }
            }
            OK
        })
    }
}

/// Sets `n` variables from `values`, converted by `conv`.
///
/// # Safety
/// `c`: null or a live instance; `vrs` and `values` null or `n` elements.
unsafe fn set_values<T: Copy>(
    c: *mut c_void,
    vrs: *const c_uint,
    n: usize,
    values: *const T,
    kind: Kind,
    conv: fn(T) -> f64,
) -> c_int {
    // SAFETY: as the caller guarantees.
    let (vrs, values) = unsafe { (elements(vrs, n), elements(values, n)) };
    // SAFETY: as the caller guarantees.
    unsafe {
        with(c, |i| {
            for (r, v) in vrs.iter().zip(values) {
                if VARIABLES.get(*r as usize).map(|x| x.kind) != Some(kind) {
                    return i.fail(ERROR, &format!("value reference {r} is not a {kind:?} variable"));
                }
                let s = i.set(*r as usize, conv(*v));
                if s != OK {
                    return s;
                }
            }
            OK
        })
    }
}

/// # Safety
/// FMI 2.0: `c` a live instance, `vr` and `value` `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(c: *mut c_void, vr: *const c_uint, n: usize, value: *mut f64) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { get_values(c, vr, n, value, Real, |v| v) }
}

/// # Safety
/// FMI 2.0: `c` a live instance, `vr` and `value` `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(c: *mut c_void, vr: *const c_uint, n: usize, value: *mut c_int) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { get_values(c, vr, n, value, Integer, |v| v as c_int) }
}

/// # Safety
/// FMI 2.0: `c` a live instance, `vr` and `value` `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(c: *mut c_void, vr: *const c_uint, n: usize, value: *mut c_int) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { get_values(c, vr, n, value, Boolean, |v| c_int::from(v != 0.0)) }
}

/// # Safety
/// FMI 2.0: `c` a live instance, `vr` and `value` `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(c: *mut c_void, vr: *const c_uint, n: usize, value: *const f64) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { set_values(c, vr, n, value, Real, |v| v) }
}

/// # Safety
/// FMI 2.0: `c` a live instance, `vr` and `value` `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(c: *mut c_void, vr: *const c_uint, n: usize, value: *const c_int) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { set_values(c, vr, n, value, Integer, f64::from) }
}

/// # Safety
/// FMI 2.0: `c` a live instance, `vr` and `value` `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(c: *mut c_void, vr: *const c_uint, n: usize, value: *const c_int) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { set_values(c, vr, n, value, Boolean, |v| if v != 0 { 1.0 } else { 0.0 }) }
}

/// OK for no variables, else an error: the model has no String variables.
///
/// # Safety
/// `c`: null or a live instance.
unsafe fn no_strings(c: *mut c_void, n: usize) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { with(c, |i| if n == 0 { OK } else { i.fail(ERROR, "the model has no String variables") }) }
}

/// The model has no String variables.
///
/// # Safety
/// `c`: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: *mut c_void,
    _vr: *const c_uint,
    n: usize,
    _value: *mut *const c_char,
) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { no_strings(c, n) }
}

/// The model has no String variables.
///
/// # Safety
/// `c`: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: *mut c_void,
    _vr: *const c_uint,
    n: usize,
    _value: *const *const c_char,
) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { no_strings(c, n) }
}

/// # Safety
/// `c`: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(c: *mut c_void, time: f64, step: f64, _no_prior_state: c_int) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { with(c, |i| i.step(time, step)) }
}

/// # Safety
/// `c`: null or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: *mut c_void) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { with(c, |i| i.fail(ERROR, "fmi2CancelStep: steps complete synchronously")) }
}

/// Refused: the capability flags say these are not provided.
macro_rules! not_provided {
    ($($name:ident($($arg:ident: $ty:ty),*);)*) => {$(
        /// Not provided (see the model description's capability flags).
        ///
        /// # Safety
        /// `c`: null or a live instance.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: *mut c_void, $($arg: $ty),*) -> c_int {
            $(let _ = $arg;)*
            // SAFETY: as the caller guarantees.
            unsafe { with(c, |i| i.fail(ERROR, concat!(stringify!($name), " is not provided"))) }
        }
    )*};
}

not_provided! {
    fmi2GetFMUstate(state: *mut *mut c_void);
    fmi2SetFMUstate(state: *mut c_void);
    fmi2FreeFMUstate(state: *mut *mut c_void);
    fmi2SerializedFMUstateSize(state: *mut c_void, size: *mut usize);
    fmi2SerializeFMUstate(state: *mut c_void, bytes: *mut c_char, size: usize);
    fmi2DeSerializeFMUstate(bytes: *const c_char, size: usize, state: *mut *mut c_void);
    fmi2GetDirectionalDerivative(u: *const c_uint, nu: usize, z: *const c_uint, nz: usize, dv: *const f64, dz: *mut f64);
    fmi2SetRealInputDerivatives(vr: *const c_uint, n: usize, order: *const c_int, value: *const f64);
    fmi2GetRealOutputDerivatives(vr: *const c_uint, n: usize, order: *const c_int, value: *mut f64);
    fmi2GetStatus(kind: c_int, value: *mut c_int);
    fmi2GetRealStatus(kind: c_int, value: *mut f64);
    fmi2GetIntegerStatus(kind: c_int, value: *mut c_int);
    fmi2GetBooleanStatus(kind: c_int, value: *mut c_int);
    fmi2GetStringStatus(kind: c_int, value: *mut *const c_char);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_is_unique_and_found() {
        for (i, v) in VARIABLES.iter().enumerate() {
            assert_eq!(VARIABLES.iter().position(|w| w.name == v.name), Some(i), "{}", v.name);
        }
    }

    /// The defaults are the product's configuration (so the FMU runs host-sim's Dauphin monitor).
    #[test]
    fn the_defaults_are_the_dauphins() {
        let i = Instance::new("t");
        let c = config(&i.values);
        assert_eq!(c.rotor, MonitorConfig::DAUPHIN.rotor);
        assert_eq!(c.constants, MonitorConfig::DAUPHIN.constants);
        assert_eq!(c.ct_range(), MonitorConfig::DAUPHIN.ct_range());
        assert_eq!((c.velocity_filter_s, c.nominal_mass_kg), (0.5, 3500.0));
    }
}
