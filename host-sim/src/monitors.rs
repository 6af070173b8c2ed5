//! The monitors host-sim runs. The RVM's is the firmware's: [`vrs_monitor::Monitor::new`] with
//! boundary tables computed here as the ground generates them (`host-sim boundary --emit`), so
//! a replay gives what the firmware would. A comparison model's verdict comes from its own
//! region at the nominal C_T ([`vrs_monitor::Monitor::with_comparison_model`]).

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
    let t = crate::science::emit_tables::compute(&config.rotor, config.constants, key.2)?;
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
