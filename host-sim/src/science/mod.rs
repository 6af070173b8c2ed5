//! The science commands: evaluations, curves, the boundary, calibration, validation against
//! data, the Dauphin study, replay and profiles, time simulation, power, scatter, the
//! blade-element studies, the closure study and the report that gathers their figures. They use
//! the crate's public API and the shared command-line infrastructure (`flags`, `lines`,
//! `model_spec`, `plot`, `presets`).

pub mod bemt_boundary;
pub mod boundary_cmd;
pub mod calibrate;
pub mod castles_gray;
pub mod closure_study;
pub mod curve;
pub mod dauphin;
pub mod figures;
pub mod inflow;
pub mod kring;
pub mod noise_study;
pub mod power;
pub mod profile;
pub mod replay;
pub mod report;
pub mod scatter;
pub mod sensitivity;
pub mod simulate;
pub mod validate;
