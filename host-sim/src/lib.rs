//! host-sim as a library: the std harness of vrs-monitor (presets and rotor files, the
//! monitors as firmware builds them, the strict CSV reader, the studies and the tools behind
//! every `host-sim` command). The `host-sim` binary is its command line; the Python package
//! (`ffi/python`) reads presets and rotor files and emits ground tables through it, so both
//! read a file the same way.

pub mod flags;
pub mod lines;
pub mod model_spec;
pub mod monitors;
pub mod plot;
pub mod presets;
pub mod science;
pub mod table;
pub mod tooling;
pub mod written;

pub use science::{
    bemt_boundary, boundary_cmd, calibrate, closure_study, curve, dauphin, inflow, kring, noise_study, power, profile,
    replay, report, scatter, sensitivity, simulate, validate,
};
pub use tooling::{c_abi, callgrind, grid_dump, target_bench};
