//! # vrs-ground: the ground side of vrs-monitor, as a library
//!
//! What a ground tool does before and after a flight, with typed arguments and no command line:
//! host-sim's CLI, the Python package and the FMU all call these functions, so a rotor file, a
//! set of tables or a replayed descent means the same thing in each.
//!
//! - [`presets`]: rotor presets and rotor files, model presets and preset files, validated with
//!   errors that name the field and its range.
//! - [`model_spec`]: the model names (`rvm`, `rvm-paper`, `mt`, ...).
//! - [`monitors`]: the monitors as firmware builds them (tables computed once per process, or
//!   given), with the replay's options (velocity filter, envelope, tables).
//! - [`tables`]: the boundary tables for a rotor, preset and envelope, emitted as Rust or C
//!   with their provenance, and read back from such a file.
//! - [`replay`]: the monitor over a sequence of in-memory samples with the replay's rules
//!   (time increasing by at most 10 s, glitches and clock jumps, unusable samples listed), and
//!   its summary.
//! - [`rows`], [`names`]: rejected rows and checked names, as every reader reports them.
//!
//! It depends on vrs-monitor, serde, toml and crc only: no CLI, plotting or CSV crate.

pub mod jsbsim;
pub mod model_spec;
pub mod monitors;
pub mod names;
pub mod presets;
pub mod replay;
pub mod rows;
pub mod tables;
