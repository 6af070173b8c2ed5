//! Shared by the integration tests: monitors built as firmware builds them, from boundary
//! tables generated for their configuration (`BoundaryTables::compute`, as `host-sim boundary
//! --emit` does), each configuration's tables computed once per test binary and kept.
#![allow(dead_code)]

use std::sync::Mutex;
use vrs_monitor::{BoundaryTables, InputFlags, Inputs, Monitor, MonitorConfig, Outputs, Tracking};

/// The tables of `config` (its rotor, constants and operating C_T range), computed once.
pub fn tables(config: &MonitorConfig) -> &'static BoundaryTables {
    type Key = (vrs_monitor::Rotor, vrs_monitor::RvmConstants, (f32, f32));
    static CACHE: Mutex<Vec<(Key, &'static BoundaryTables)>> = Mutex::new(Vec::new());
    let key = (config.rotor, config.constants, config.ct_range());
    let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, t)) = cache.iter().find(|(k, _)| *k == key) {
        return t;
    }
    let t = BoundaryTables::compute(&key.0, key.1, key.2).expect("valid constants");
    let t: &'static BoundaryTables = Box::leak(Box::new(t));
    cache.push((key, t));
    t
}

/// The monitor of `config` with its tables.
pub fn monitor(config: MonitorConfig) -> Monitor<'static> {
    Monitor::new(config, tables(&config)).expect("valid configuration")
}

/// `MonitorConfig::DAUPHIN`'s monitor.
pub fn dauphin() -> Monitor<'static> {
    monitor(MonitorConfig::DAUPHIN)
}

/// The Dauphin's monitor with the criteria tracked at every sample.
pub fn dauphin_every_sample() -> Monitor<'static> {
    monitor(MonitorConfig { tracking: Tracking::EverySample, ..MonitorConfig::DAUPHIN })
}

/// The Dauphin's monitor without the velocity filter: for tests of the alert rules on the raw
/// levels their samples place (the filter would average alternating or stepped inputs).
pub fn dauphin_unfiltered() -> Monitor<'static> {
    monitor(MonitorConfig { velocity_filter_s: 0.0, ..MonitorConfig::DAUPHIN })
}

/// `m` through its warm-up (docs/monitor.md "Alert rules", rule 5) at `inputs`, one sample
/// every `dt_s`: the output of the first sample that is no longer warming up (at most 10 s).
pub fn warm_up(m: &mut Monitor<'_>, dt_s: f32, inputs: &Inputs) -> Outputs {
    let mut o = m.update(dt_s, inputs);
    for _ in 0..(10.0 / dt_s) as usize {
        if !o.input_flags.contains(InputFlags::WARMING_UP) {
            break;
        }
        o = m.update(dt_s, inputs);
    }
    o
}
