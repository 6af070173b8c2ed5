//! The VRS monitor as an FMI 2.0 co-simulation FMU.
//!
//! FMI 2.0 rather than 3.0: the tools the users have (FMPy, Simulink's FMU Import, Dymola,
//! OpenModelica, most test benches) all import 2.0 co-simulation FMUs, while 3.0 import is
//! still partial in several of them; nothing here needs 3.0 (no clocks, no arrays).
//!
//! The model: the monitor of the no_std crate, [`vrs_monitor::Monitor`], with the ground tables
//! computed from the parameters (rotor, envelope, RVM constants) when initialisation ends, by
//! the ground library as `host-sim boundary --emit` computes them. Its variables are the
//! parameters, then the inputs and outputs of the monitor's one schema
//! ([`vrs_monitor::schema::INPUTS`] without `dt_s`, [`vrs_monitor::schema::OUTPUTS`]): the same
//! names, units and descriptions as the C header, Python and `host-sim replay`. Value
//! references are their indices. Defaults are `MonitorConfig::DAUPHIN`'s, so with its defaults
//! the FMU is the monitor `host-sim replay --rotor dauphin` runs.
//!
//! Sampling: `fmi2DoStep(t, h)` takes the inputs set for time t as one sample of the monitor,
//! with dt = t − (the previous step's t) (0 at the first step), and its outputs are that
//! sample's when the step returns (at t + h): a sampled block with one step of output delay,
//! as a discrete controller is. The outputs before the first step are the unusable sample's
//! (level 3, NaN values).
//!
//! Soundness under any importer: live instances are registered, so a null, freed or foreign
//! pointer gets fmi2Error and is never dereferenced, and a second fmi2FreeInstance is harmless;
//! caller arrays are read and written one element at a time through raw pointers (overlapping
//! arrays are no undefined behaviour); a null array with n > 0 is fmi2Error; a NaN or
//! non-increasing time is fmi2Error; every export catches panics, and a caught panic moves the
//! instance to the error state (fmi2Error); the logger is called only after the instance's
//! borrow has ended, from messages queued during the call. None reads a clock.
#![deny(unsafe_op_in_unsafe_fn)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::fmt::Write as _;
use std::sync::{Mutex, OnceLock};
use vrs_monitor::schema::{self, Kind as SchemaKind};
use vrs_monitor::{
    Hysteresis, Inputs, Monitor, MonitorConfig, OperatingRange, Outputs, Rotor, RvmConstants, Thrust, Tracking,
};

/// The model's identifier (the library's name inside the FMU).
pub const MODEL_IDENTIFIER: &str = "vrs_monitor";
/// The FMU's GUID (changes whenever a variable or its meaning changes).
pub const GUID: &str = "{5f0e6c2a-3b1d-4e7a-9c21-vrs-monitor-4}";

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

/// The parameters, value references 0 to `PARAMETERS.len() - 1`.
pub const PARAMETERS: &[Variable] = &[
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
];

/// First value reference of the inputs (the schema's, after the parameters).
pub const INPUT_VR: usize = PARAMETERS.len();
/// First value reference of the outputs (the schema's, after the inputs).
pub const OUTPUT_VR: usize = INPUT_VR + schema::INPUTS.len() - 1;

/// An input's start value: the Dauphin's nominal sample, the weight as the thrust source.
const fn input_start(name: &str) -> f64 {
    if str_eq(name, "thrust_source") {
        schema::THRUST_WEIGHT as f64
    } else if str_eq(name, "mass_kg") {
        D.nominal_mass_kg as f64
    } else if str_eq(name, "load_factor") {
        1.0
    } else if str_eq(name, "density_kg_m3") {
        D.nominal_density_kg_m3 as f64
    } else if str_eq(name, "rotor_speed_rad_s") {
        D.rotor.rotor_speed_rad_s as f64
    } else {
        0.0
    }
}

/// The FMU's variable kind of a schema kind: levels, flags and codes are Integers.
const fn kind_of(k: SchemaKind) -> Kind {
    match k {
        SchemaKind::Real => Real,
        SchemaKind::Bool => Boolean,
        SchemaKind::Level | SchemaKind::Flags | SchemaKind::Code => Integer,
    }
}

/// Every variable, in value-reference order: the parameters, then the schema's inputs (all
/// but `dt_s`, which the FMU takes from the step times) and outputs.
pub fn variables() -> &'static [Variable] {
    static ALL: OnceLock<Vec<Variable>> = OnceLock::new();
    ALL.get_or_init(|| {
        let mut v: Vec<Variable> = PARAMETERS.to_vec();
        for f in schema::INPUTS.iter().skip(1) {
            v.push(Variable {
                name: f.name,
                kind: kind_of(f.kind),
                causality: Input,
                start: input_start(f.name),
                unit: f.unit,
                description: f.description,
            });
        }
        for f in &schema::OUTPUTS {
            v.push(Variable {
                name: f.name,
                kind: kind_of(f.kind),
                causality: Output,
                start: NAN,
                unit: f.unit,
                description: f.description,
            });
        }
        v
    })
}

/// The value reference of input `name` (a compile-time lookup: a wrong name does not build).
const fn input(name: &str) -> usize {
    let mut i = 1;
    while i < schema::INPUTS.len() {
        if str_eq(schema::INPUTS[i].name, name) {
            return INPUT_VR + i - 1;
        }
        i += 1;
    }
    panic!("no such input")
}

/// The value reference of input `name`, resolved at compile time.
macro_rules! input {
    ($name:literal) => {
        const { input($name) }
    };
}

/// The value reference of parameter `name` (a compile-time lookup: a wrong name does not
/// build).
const fn vr(name: &str) -> usize {
    let mut i = 0;
    while i < PARAMETERS.len() {
        if str_eq(PARAMETERS[i].name, name) {
            return i;
        }
        i += 1;
    }
    panic!("no such parameter")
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

/// The value reference of a parameter by name, resolved at compile time.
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

/// `s` as XML attribute text.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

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
    for (i, var) in variables().iter().enumerate() {
        let (causality, variability) = match var.causality {
            Parameter => ("parameter", "fixed"),
            Input => ("input", if var.kind == Real { "continuous" } else { "discrete" }),
            Output => ("output", if var.kind == Real { "continuous" } else { "discrete" }),
        };
        let _ = write!(
            x,
            "    <ScalarVariable name=\"{}\" valueReference=\"{i}\" causality=\"{causality}\" variability=\"{variability}\" description=\"{}\"",
            var.name,
            escape(var.description)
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
        variables().iter().enumerate().filter(|(_, v)| v.causality == Output).map(|(i, _)| i + 1).collect();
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

/// The monitor of `c`, or the configuration's error (naming the field and its range): the
/// ground tables computed by the ground library (once per configuration in this process, as
/// host-sim and Python compute them).
pub fn monitor(c: MonitorConfig) -> Result<Monitor<'static>, String> {
    c.validate().map_err(|e| e.to_string())?;
    vrs_ground::monitors::rvm(c)
}

/// Where an instance is in FMI's state machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
    /// After an error (or a caught panic): only getting values, fmi2Reset and fmi2FreeInstance.
    Error,
}

/// The outputs' values of `o`, by variable: the schema's values in its order.
fn write_outputs(values: &mut [f64], o: &Outputs) {
    for (slot, v) in values.iter_mut().skip(OUTPUT_VR).zip(o.values()) {
        *slot = v.to_f64();
    }
}

/// The outputs before any step: the unusable sample's (level 3, NaN values, no flag).
fn initial_outputs(values: &mut [f64]) {
    for (slot, f) in values.iter_mut().skip(OUTPUT_VR).zip(&schema::OUTPUTS) {
        *slot = match f.kind {
            SchemaKind::Level => 3.0,
            SchemaKind::Real => f64::NAN,
            SchemaKind::Bool | SchemaKind::Flags | SchemaKind::Code => 0.0,
        };
    }
}

/// A message for the environment's logger, queued while the instance is borrowed and sent
/// after.
struct Message {
    status: c_int,
    category: &'static str,
    text: String,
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
    queued: Vec<Message>,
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
        let mut values: Vec<f64> = variables().iter().map(|v| v.start).collect();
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
            queued: Vec::new(),
        }
    }

    /// Queues a message for the logger (sent once the call's borrow of the instance ends).
    fn log(&mut self, status: c_int, category: &'static str, text: &str) {
        if status == OK && !self.logging {
            return;
        }
        self.queued.push(Message { status, category, text: text.into() });
    }

    /// An error: logged, the status returned; fmi2Error and worse move to the error state.
    fn fail(&mut self, status: c_int, message: &str) -> c_int {
        self.log(status, "logStatusError", message);
        if status >= ERROR {
            self.phase = Phase::Error;
        }
        status
    }

    /// Sets variable `vr` to `value` where FMI 2.0 allows it in the current phase.
    pub fn set(&mut self, vr: usize, value: f64) -> c_int {
        let vars = variables();
        let Some(var) = vars.get(vr) else {
            return self.fail(ERROR, &format!("value reference {vr} does not exist (0 to {})", vars.len() - 1));
        };
        let allowed = match var.causality {
            Parameter => matches!(self.phase, Phase::Instantiated | Phase::Initialization),
            Input => matches!(self.phase, Phase::Instantiated | Phase::Initialization | Phase::Stepping),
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

    /// One sample: the inputs as set for `time`, dt from the previous step's time. The time
    /// must be finite and later than the previous step's, the step size finite and ≥ 0.
    pub fn step(&mut self, time: f64, step: f64) -> c_int {
        if self.phase != Phase::Stepping {
            return self.fail(ERROR, "fmi2DoStep: not after fmi2ExitInitializationMode");
        }
        if !(time.is_finite() && step.is_finite() && step >= 0.0) || self.last_time.is_some_and(|p| time <= p) {
            let after = self.last_time.map_or(String::new(), |p| format!(" (the previous step at t = {p})"));
            return self.fail(
                ERROR,
                &format!("fmi2DoStep at t = {time} with h = {step}: the time must be finite and increase{after}"),
            );
        }
        let x = |i: usize| self.values[i] as f32;
        let source = self.values[input!("thrust_source")];
        // An integer variable holds an exact integer; anything else is no source.
        let source = if (0.0..=f64::from(u32::MAX)).contains(&source) { source as u32 } else { 0 };
        let inputs = Inputs {
            vx_m_s: x(input!("vx_m_s")),
            vz_m_s: x(input!("vz_m_s")),
            thrust: Thrust::from_source(source, x(input!("thrust_n")), x(input!("mass_kg")), x(input!("load_factor"))),
            density_kg_m3: x(input!("density_kg_m3")),
            rotor_speed_rad_s: x(input!("rotor_speed_rad_s")),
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
        let queued = std::mem::take(&mut self.queued);
        *self = Instance::new(&name);
        (self.logger, self.environment, self.logging, self.queued) = (logger, environment, logging, queued);
    }
}

// ---- the registry of live instances -----------------------------------------------------------

/// The addresses of the live instances (each a `Box<Instance>` leaked by fmi2Instantiate):
/// a pointer not in it was never an instance, or was freed, and is never dereferenced.
static LIVE: Mutex<Vec<usize>> = Mutex::new(Vec::new());

fn live() -> std::sync::MutexGuard<'static, Vec<usize>> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Sends queued messages to the logger; called with no borrow of the instance alive.
///
/// # Safety
/// `logger` is the environment's fmi2CallbackLogger (or None).
unsafe fn send(logger: Option<Logger>, environment: *mut c_void, name: &str, messages: Vec<Message>) {
    let Some(logger) = logger else { return };
    let Ok(name) = CString::new(name) else { return };
    for m in messages {
        let (Ok(cat), Ok(msg)) = (CString::new(m.category), CString::new(m.text)) else { continue };
        // SAFETY: the logger is the environment's fmi2CallbackLogger, called as FMI 2.0 defines
        // it; every string is NUL-terminated and lives across the call; "%s" takes the one
        // string argument passed. No reference into an instance is alive.
        unsafe { logger(environment, name.as_ptr(), m.status, cat.as_ptr(), c"%s".as_ptr(), msg.as_ptr()) };
    }
}

/// Runs `f` on the instance `c`: a null, freed or foreign pointer gets fmi2Error without a
/// dereference; a panic is caught, the instance moved to the error state, fmi2Error returned;
/// the messages `f` queued go to the logger after the instance's borrow has ended.
///
/// # Safety
/// `c` is any pointer (FMI 2.0: one thread at a time per instance).
unsafe fn with(c: *mut c_void, f: impl FnOnce(&mut Instance) -> c_int) -> c_int {
    if c.is_null() || !live().contains(&(c as usize)) {
        return ERROR;
    }
    let (status, logger, environment, name, messages) = {
        // SAFETY: registered, so a live `Box<Instance>` from fmi2Instantiate not yet freed;
        // FMI 2.0 calls one instance from one thread at a time, and no other reference to it
        // exists during the call.
        let inst = unsafe { &mut *c.cast::<Instance>() };
        let status = match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(&mut *inst))) {
            Ok(s) => s,
            Err(_) => inst.fail(ERROR, "internal error (a panic, caught): the instance is in the error state"),
        };
        (status, inst.logger, inst.environment, inst.name.clone(), std::mem::take(&mut inst.queued))
    };
    // SAFETY: the environment's logger; the instance is no longer borrowed.
    unsafe { send(logger, environment, &name, messages) };
    status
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

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// The modelDescription.xml of this library (what `build_fmu.py` writes into the FMU), as a
/// NUL-terminated string owned by the library (null if it could not be made).
#[no_mangle]
pub extern "C" fn vrs_fmu_model_description() -> *const c_char {
    static XML: OnceLock<CString> = OnceLock::new();
    std::panic::catch_unwind(|| XML.get_or_init(|| CString::new(model_description()).unwrap_or_default()).as_ptr())
        .unwrap_or(std::ptr::null())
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
    let made = std::panic::catch_unwind(|| {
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
        let refused = if fmu_type != CO_SIMULATION {
            Some("this FMU is for co-simulation only (fmi2CoSimulation)".to_string())
        } else if guid != GUID {
            Some(format!("GUID {guid} is not this FMU's {GUID}"))
        } else {
            None
        };
        if let Some(why) = refused {
            let (logger, env) = (inst.logger, inst.environment);
            // SAFETY: the environment's logger; the instance is not registered or borrowed.
            unsafe { send(logger, env, &name, vec![Message { status: ERROR, category: "logStatusError", text: why }]) };
            return std::ptr::null_mut();
        }
        let p = Box::into_raw(Box::new(inst));
        live().push(p as usize);
        p.cast::<c_void>()
    });
    made.unwrap_or(std::ptr::null_mut())
}

/// Frees an instance; a null, freed or foreign pointer is ignored (a second free is harmless).
///
/// # Safety
/// `c` is any pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    let _ = std::panic::catch_unwind(|| {
        let registered = {
            let mut l = live();
            let at = l.iter().position(|&p| p == c as usize);
            at.map(|i| l.swap_remove(i)).is_some()
        };
        if registered {
            // SAFETY: it was registered, so a live Box<Instance> from fmi2Instantiate; removed
            // from the registry first, so freed once and never reached again.
            drop(unsafe { Box::from_raw(c.cast::<Instance>()) });
        }
    });
}

/// # Safety
/// `c` is any pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: *mut c_void,
    on: c_int,
    _n: usize,
    _categories: *const *const c_char,
) -> c_int {
    // SAFETY: any pointer is checked against the registry.
    unsafe {
        with(c, |i| {
            i.logging = on != 0;
            OK
        })
    }
}

/// # Safety
/// `c` is any pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: *mut c_void,
    _tolerance_defined: c_int,
    _tolerance: f64,
    _start_time: f64,
    _stop_time_defined: c_int,
    _stop_time: f64,
) -> c_int {
    // SAFETY: any pointer is checked against the registry.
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
/// `c` is any pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> c_int {
    // SAFETY: any pointer is checked against the registry.
    unsafe { with(c, Instance::enter_initialization) }
}

/// # Safety
/// `c` is any pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> c_int {
    // SAFETY: any pointer is checked against the registry.
    unsafe { with(c, Instance::exit_initialization) }
}

/// # Safety
/// `c` is any pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> c_int {
    // SAFETY: any pointer is checked against the registry.
    unsafe {
        with(c, |i| {
            if matches!(i.phase, Phase::Stepping | Phase::Initialization) {
                i.phase = Phase::Terminated;
                OK
            } else {
                i.fail(ERROR, "fmi2Terminate: not initialised or stepping")
            }
        })
    }
}

/// # Safety
/// `c` is any pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> c_int {
    // SAFETY: any pointer is checked against the registry.
    unsafe {
        with(c, |i| {
            i.reset();
            OK
        })
    }
}

/// Reads `n` variables into `out`, converted by `conv`, one element at a time through the raw
/// pointers (arrays may overlap; null with n > 0 is an error).
///
/// # Safety
/// `c` any pointer; `vrs` and `out` null or `n` readable / writable elements.
unsafe fn get_values<T>(
    c: *mut c_void,
    vrs: *const c_uint,
    n: usize,
    out: *mut T,
    kind: Kind,
    conv: fn(f64) -> T,
) -> c_int {
    let body = |i: &mut Instance| {
        if n > 0 && (vrs.is_null() || out.is_null()) {
            return i.fail(ERROR, &format!("a null array for {n} {kind:?} values"));
        }
        for k in 0..n {
            // SAFETY: k < n elements, non-null, valid by the caller's guarantee; unaligned and
            // overlapping arrays are read and written as such.
            let r = unsafe { vrs.add(k).read_unaligned() } as usize;
            match (i.get(r), variables().get(r)) {
                (Some(v), Some(var)) if var.kind == kind => {
                    // SAFETY: as above.
                    unsafe { out.add(k).write_unaligned(conv(v)) }
                }
                _ => return i.fail(ERROR, &format!("value reference {r} is not a {kind:?} variable")),
            }
        }
        OK
    };
    // SAFETY: any pointer is checked against the registry.
    unsafe { with(c, body) }
}

/// Sets `n` variables from `values`, converted by `conv`, one element at a time (as
/// [`get_values`]).
///
/// # Safety
/// `c` any pointer; `vrs` and `values` null or `n` readable elements.
unsafe fn set_values<T>(
    c: *mut c_void,
    vrs: *const c_uint,
    n: usize,
    values: *const T,
    kind: Kind,
    conv: fn(T) -> f64,
) -> c_int {
    let body = |i: &mut Instance| {
        if n > 0 && (vrs.is_null() || values.is_null()) {
            return i.fail(ERROR, &format!("a null array for {n} {kind:?} values"));
        }
        for k in 0..n {
            // SAFETY: k < n elements, non-null, readable by the caller's guarantee.
            let (r, v) = unsafe { (vrs.add(k).read_unaligned() as usize, values.add(k).read_unaligned()) };
            if variables().get(r).map(|x| x.kind) != Some(kind) {
                return i.fail(ERROR, &format!("value reference {r} is not a {kind:?} variable"));
            }
            let s = i.set(r, conv(v));
            if s != OK {
                return s;
            }
        }
        OK
    };
    // SAFETY: any pointer is checked against the registry.
    unsafe { with(c, body) }
}

/// # Safety
/// `c` any pointer; `vr` and `value` null or `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(c: *mut c_void, vr: *const c_uint, n: usize, value: *mut f64) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { get_values(c, vr, n, value, Real, |v| v) }
}

/// # Safety
/// `c` any pointer; `vr` and `value` null or `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(c: *mut c_void, vr: *const c_uint, n: usize, value: *mut c_int) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { get_values(c, vr, n, value, Integer, |v| v as c_int) }
}

/// # Safety
/// `c` any pointer; `vr` and `value` null or `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(c: *mut c_void, vr: *const c_uint, n: usize, value: *mut c_int) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { get_values(c, vr, n, value, Boolean, |v| c_int::from(v != 0.0)) }
}

/// # Safety
/// `c` any pointer; `vr` and `value` null or `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(c: *mut c_void, vr: *const c_uint, n: usize, value: *const f64) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { set_values(c, vr, n, value, Real, |v| v) }
}

/// # Safety
/// `c` any pointer; `vr` and `value` null or `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(c: *mut c_void, vr: *const c_uint, n: usize, value: *const c_int) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { set_values(c, vr, n, value, Integer, f64::from) }
}

/// # Safety
/// `c` any pointer; `vr` and `value` null or `n` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(c: *mut c_void, vr: *const c_uint, n: usize, value: *const c_int) -> c_int {
    // SAFETY: as the caller guarantees.
    unsafe { set_values(c, vr, n, value, Boolean, |v| if v != 0 { 1.0 } else { 0.0 }) }
}

/// OK for no variables, else an error: the model has no String variables.
///
/// # Safety
/// `c` any pointer.
unsafe fn no_strings(c: *mut c_void, n: usize) -> c_int {
    // SAFETY: any pointer is checked against the registry.
    unsafe { with(c, |i| if n == 0 { OK } else { i.fail(ERROR, "the model has no String variables") }) }
}

/// The model has no String variables.
///
/// # Safety
/// `c` any pointer.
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
/// `c` any pointer.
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
/// `c` any pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(c: *mut c_void, time: f64, step: f64, _no_prior_state: c_int) -> c_int {
    // SAFETY: any pointer is checked against the registry.
    unsafe { with(c, |i| i.step(time, step)) }
}

/// # Safety
/// `c` any pointer.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: *mut c_void) -> c_int {
    // SAFETY: any pointer is checked against the registry.
    unsafe { with(c, |i| i.fail(ERROR, "fmi2CancelStep: steps complete synchronously")) }
}

/// Refused: the capability flags say these are not provided.
macro_rules! not_provided {
    ($($name:ident($($arg:ident: $ty:ty),*);)*) => {$(
        /// Not provided (see the model description's capability flags).
        ///
        /// # Safety
        /// `c` any pointer.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: *mut c_void, $($arg: $ty),*) -> c_int {
            $(let _ = $arg;)*
            // SAFETY: any pointer is checked against the registry.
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
        let vars = variables();
        for (i, v) in vars.iter().enumerate() {
            assert_eq!(vars.iter().position(|w| w.name == v.name), Some(i), "{}", v.name);
        }
    }

    /// The inputs and outputs are the schema's, in its order (the parameters before them).
    #[test]
    fn the_inputs_and_outputs_are_the_schemas() {
        let vars = variables();
        let inputs: Vec<&str> = vars.iter().filter(|v| v.causality == Input).map(|v| v.name).collect();
        let want: Vec<&str> = schema::INPUTS.iter().skip(1).map(|f| f.name).collect();
        assert_eq!(inputs, want);
        let outputs: Vec<&str> = vars.iter().filter(|v| v.causality == Output).map(|v| v.name).collect();
        let want: Vec<&str> = schema::OUTPUTS.iter().map(|f| f.name).collect();
        assert_eq!(outputs, want);
        assert_eq!(vars[OUTPUT_VR].name, "level");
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
        assert_eq!(i.values[input!("thrust_source")], f64::from(schema::THRUST_WEIGHT));
    }
}
