//! host-sim as a library: the std harness of vrs-monitor (the strict CSV reader, the studies
//! and the tools behind every `host-sim` command). The `host-sim` binary is its command line.
//! What the ground side shares with the Python package and the FMU — presets and rotor files,
//! the monitors as firmware builds them, the boundary tables and their files, the replay's
//! rules — is the ground library `vrs-ground` (host-sim/ground), re-exported here under its
//! module names.

pub use vrs_ground::{model_spec, monitors, presets};

pub mod flags;
pub mod lines;
pub mod plot;
pub mod science;
pub mod table;
pub mod tooling;
pub mod written;

pub use science::{
    bemt_boundary, boundary_cmd, calibrate, closure_study, curve, dauphin, inflow, kring, noise_study, power, profile,
    replay, report, scatter, sensitivity, simulate, validate,
};
pub use tooling::{c_abi, callgrind, grid_dump, target_bench, test_report};
