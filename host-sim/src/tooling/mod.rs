//! Build and timing tooling, apart from the science: `target-bench` (the firmware image under
//! QEMU with its budgets; `target_trace`, its instruction trace by stage), `callgrind` (host instruction counts), `grid-dump` (bit-level output
//! dumps to compare two builds), `c-replay` (the foreign interfaces against Rust) and
//! `test-report` (the tests' measured figures as a generated file). The firmware image
//! (`host-sim/firmware`), the link-time probe (`host-sim/link-check`) and the canned profile they replay (`host-sim/canned`, the
//! `vrs-canned` crate) live beside this module.

pub mod c_abi;
pub mod callgrind;
pub mod grid_dump;
pub mod target_bench;
pub mod target_trace;
pub mod test_report;
