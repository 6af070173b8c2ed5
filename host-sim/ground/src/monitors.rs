//! The monitors the ground side runs (host-sim, Python, the FMU). The RVM's is the firmware's:
//! [`vrs_monitor::Monitor::new`] with boundary tables computed here as the ground generates them
//! (`host-sim boundary --emit`), or given (read from an emitted file), so a replay gives what
//! the firmware would. A comparison model's verdict comes from its own region at the nominal
//! C_T ([`vrs_monitor::Monitor::with_comparison_model`]).

use crate::model_spec::ModelSpec;
use crate::presets::RotorPreset;
use std::sync::Mutex;
use vrs_monitor::inflow::models::Model;
use vrs_monitor::{BoundaryTables, Monitor, MonitorConfig, Rotor, RvmConstants};

/// The tables computed so far in this process, by (rotor, constants, C_T range): each is
/// computed once (about 0.2 s) and kept for the process's life.
type Cache = Vec<(Rotor, RvmConstants, (f32, f32), &'static BoundaryTables)>;
static TABLES: Mutex<Cache> = Mutex::new(Vec::new());

/// The boundary tables of `config` (its rotor, constants and operating C_T range).
pub fn tables(config: &MonitorConfig) -> Result<&'static BoundaryTables, String> {
    let key = (config.rotor, config.constants, config.ct_range());
    let mut cache = TABLES.lock().map_err(|_| "the boundary-table cache is poisoned".to_string())?;
    if let Some(&(.., t)) = cache.iter().find(|(r, c, range, _)| (*r, *c, *range) == key) {
        return Ok(t);
    }
    let t = crate::tables::compute(&config.rotor, config.constants, key.2)?;
    let t: &'static BoundaryTables = Box::leak(Box::new(t));
    cache.push((key.0, key.1, key.2, t));
    Ok(t)
}

/// The RVM monitor of `config`, with its tables.
pub fn rvm(config: MonitorConfig) -> Result<Monitor<'static>, String> {
    Monitor::new(config, tables(&config)?).map_err(|e| format!("monitor configuration: {e}"))
}

/// The monitor of `model` for `rotor`: the RVM's ([`rvm`]) or a comparison model's.
pub fn for_model(rotor: &RotorPreset, model: &Model) -> Result<Monitor<'static>, String> {
    for_model_with(rotor, model, |c| c)
}

/// [`for_model`] with the configuration edited by `edit` (the rotor's, then `edit`).
pub fn for_model_with(
    rotor: &RotorPreset,
    model: &Model,
    edit: impl Fn(MonitorConfig) -> MonitorConfig,
) -> Result<Monitor<'static>, String> {
    match model.rvm() {
        Some(c) => rvm(edit(rotor.monitor_config(*c))),
        None => Monitor::with_comparison_model(edit(rotor.monitor_config(RvmConstants::CALIBRATED)), *model)
            .map_err(|e| format!("monitor configuration: {e}")),
    }
}

/// The monitor of a model name (`model_spec`) for `rotor`.
pub fn for_name(rotor: &RotorPreset, model: &str) -> Result<Monitor<'static>, String> {
    for_model(rotor, &ModelSpec::parse(model)?.model)
}

/// Why `monitor` can never raise an alert, or never a Warning (None: it can raise both): its
/// model's heave-unstable regions are empty at every C_T of `config`'s operating range
/// (33 C_T values from the lowest to the highest).
pub fn cannot_warn(monitor: &Monitor<'_>, config: &MonitorConfig) -> Option<String> {
    let (lo, hi) = config.ct_range();
    let (mut warning, mut caution) = (false, false);
    for k in 0..=32 {
        let (b, _) = monitor.boundaries_at(lo + (hi - lo) * k as f32 / 32.0);
        warning |= !b.warning.empty;
        caution |= !b.caution.empty;
    }
    let range = format!("at any C_T from {lo:.5} to {hi:.5}");
    match (warning, caution) {
        (false, false) => {
            Some(format!("its model has no heave-unstable region (Warning and Caution regions empty) {range}"))
        }
        (false, true) => Some(format!("its Warning (N = 2) region is empty {range}: it can raise Caution only")),
        (true, false) => Some(format!("its Caution (N = 3) region is empty {range}: it can raise Warning only")),
        (true, true) => None,
    }
}

/// How a replay's monitor is configured beyond its rotor and model: the product's
/// configuration (`MonitorConfig::DAUPHIN`'s hysteresis and tracking) with these.
#[derive(Clone, Debug)]
pub struct Options {
    /// Time constant of the velocity filter, s (0 to 5).
    pub velocity_filter_s: f32,
    /// The operating envelope (None: the rotor's default, or the one `tables` records).
    pub envelope: Option<vrs_monitor::OperatingRange>,
    /// Tables to use instead of computing them (read from a file `host-sim boundary --emit`
    /// wrote: the firmware's own); the RVM only, with the constants they hold.
    pub tables: Option<crate::tables::ReadTables>,
}

impl Default for Options {
    fn default() -> Options {
        Options { velocity_filter_s: MonitorConfig::DAUPHIN.velocity_filter_s, envelope: None, tables: None }
    }
}

/// The monitor of `model` (a model name) for `rotor` with `options`: the configuration a
/// firmware build of the same choices holds, so the outputs are its outputs bit for bit. With
/// tables given, the model must be the RVM and its constants are the tables' (a model name
/// naming other constants is refused); the tables must be `rotor`'s and cover the envelope.
pub fn for_options(rotor: &RotorPreset, model: &str, options: &Options) -> Result<Monitor<'static>, String> {
    let filter = options.velocity_filter_s;
    if !(0.0..=5.0).contains(&filter) {
        return Err(format!("velocity_filter_s = {filter} is outside the accepted range [0, 5]"));
    }
    let spec = ModelSpec::parse(model)?;
    let envelope = options.envelope.or(options.tables.as_ref().and_then(|t| t.envelope));
    let edit =
        |c: MonitorConfig| MonitorConfig { velocity_filter_s: filter, operating: envelope.unwrap_or(c.operating), ..c };
    let Some(read) = &options.tables else {
        return for_model_with(rotor, &spec.model, edit);
    };
    let constants = read.tables.constants();
    match spec.model.rvm() {
        Some(c) if *c == constants => {}
        Some(_) => {
            return Err(format!(
                "model {model}: its constants are not the tables' ({}); give the tables' preset or --model rvm:FILE",
                read.preset.as_deref().unwrap_or("unnamed")
            ))
        }
        None => return Err(format!("model {model}: tables hold the RVM's boundary; a comparison model has its own")),
    }
    let tables: &'static BoundaryTables = Box::leak(Box::new(read.tables));
    let config = edit(rotor.monitor_config(constants));
    if envelope.is_none() {
        // Tables over a C_T range given as such record no envelope: the monitor is checked
        // against the tables' span at its nominal point only.
        let ct = rotor.ct();
        let [lo, hi] = [tables.ct_nodes()[0], tables.ct_nodes()[vrs_monitor::CT_NODES - 1]];
        if !(lo..=hi).contains(&ct) {
            return Err(format!("the tables span C_T {lo}..{hi}, not the rotor's nominal C_T {ct}"));
        }
        let nominal = vrs_monitor::OperatingRange {
            mass_kg: (rotor.mass_kg, rotor.mass_kg),
            density_kg_m3: (rotor.density_kg_m3, rotor.density_kg_m3),
            load_factor: (1.0, 1.0),
            rotor_speed_fraction: (1.0, 1.0),
        };
        return Monitor::new(MonitorConfig { operating: nominal, ..config }, tables)
            .map_err(|e| format!("monitor configuration: {e}"));
    }
    Monitor::new(config, tables).map_err(|e| format!("monitor configuration: {e}"))
}
