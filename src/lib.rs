//! # vrs-monitor: the ring vortex model for an onboard vortex-ring-state monitor
//!
//! `#![no_std]`, no heap, `f32` only, no `unsafe`, no panicking path. The physics is the ring
//! vortex model (RVM) of Chen & Prasad, "Simplified Rotor Inflow Model for Descent Flight";
//! every equation is stated in `MODEL.md` (shipped as `src/MODEL.md`), and each item's doc
//! names its equation: (Pn) in the paper, (Mn) in MODEL.md.
//!
//! ## What firmware uses
//! One type, [`Monitor`]: built once with [`Monitor::new`] from a [`MonitorConfig`] and the
//! [`BoundaryTables`] generated on the ground for it (`host-sim boundary --emit rust|c`, a
//! `static` in flash, CRC-32 checked), then [`Monitor::update`] at every control cycle with the
//! time step and the [`Inputs`]; the [`Outputs`] carry the [`AlertLevel`] beside the
//! [`Criteria`] it rests on and the [`InputFlags`] and [`Status`] flags. [`Tracking`] in the
//! configuration chooses when the diagnostic inflow criteria advance: staggered over five
//! samples (the budgeted update: TARGET.md) or every sample. C and C++
//! firmware use the same monitor through `ffi/`.
//!
//! On the ground or a host, [`BoundaryTables::compute`] makes the tables from the
//! configuration (two boundary searches per C_T node, about 0.2 s on a desktop).
//!
//! ## Features
//! The default build is the firmware build: the façade above and nothing else. Ground tools
//! and the tests enable:
//! - `model-api`: the layers below as public modules (the RVM and (P13) solvers, the tables
//!   and their lookup, the heave derivative and the boundary search, the rotor's disk);
//! - `comparison-models`: momentum theory, Johnson 2005, Leishman, Young and Johnson 1980
//!   behind the same interface, and `Monitor::with_comparison_model`;
//! - `blade-element`: the paper's full blade-element model (`bemt`);
//! - `serde` (configuration, inputs and outputs), `defmt` (logging on the target), `fast-math`
//!   (micromath's square root; its cost in docs/timing-and-memory.md).
//!
//! ## Layers
//! Each layer uses only the ones above it; each folder's `mod.rs` states its contract.
//! - `support`: the square root, input limits, [`Status`] flags, the bracketed Newton solver.
//! - `tables`: the generated tables T1 (k_ring) and T2 (a unit ring's field) and their C¹
//!   bicubic Hermite lookup.
//! - `rotor`: the rotor's geometry and the conversions to V_h and C_T.
//! - `inflow`: the inflow models behind one interface — momentum theory and (P13), the ring
//!   vortex model (M3) with (M9), (M10), and (feature) the comparison models.
//! - `stability`: the heave derivative (M7) and the VRS boundary search.
//! - `monitor`: the configured monitor, its boundary tables, inflow tracking, alert logic and
//!   the rotor-frame helper ([`frames`]).
//! - `bemt` (feature): the paper's full blade-element model, beside the rest.
//!
//! ## Contracts
//! - **Configuration** is validated once ([`Monitor::new`]) and fails with a typed
//!   [`ConfigError`] naming the field and its accepted range, or the [`TablesError`] of the
//!   tables.
//! - **Update**: [`Monitor::update`] takes any `f32` (NaN, ±inf, subnormal, negative) and
//!   returns a value; an unusable input is flagged, never reported `Clear`, and never panics.
//! - **Bounds**: every loop is bounded by a constant (iteration limits, ring counts, table
//!   sizes); the update does the same work for every valid sample.
//! - **Units**: SI at the API; non-dimensional quantities named as in MODEL.md (`eta` = V_z/V_h,
//!   positive in climb; `mu_bar` = V_x/V_h; `nu` = V_i/V_h, positive down through the disk).
//! - **MSRV**: Rust 1.95 (the only toolchain tested).
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
// The firmware build reaches the layers only through the monitor: what only ground tools call
// is unused there.
#![cfg_attr(not(feature = "model-api"), allow(dead_code))]

#[cfg(feature = "blade-element")]
pub mod bemt;
#[cfg(feature = "model-api")]
pub mod inflow;
#[cfg(not(feature = "model-api"))]
mod inflow;
#[cfg(feature = "model-api")]
pub mod monitor;
#[cfg(not(feature = "model-api"))]
mod monitor;
#[cfg(feature = "model-api")]
pub mod rotor;
#[cfg(not(feature = "model-api"))]
mod rotor;
pub mod schema;
#[cfg(feature = "model-api")]
pub mod stability;
#[cfg(not(feature = "model-api"))]
mod stability;
#[cfg(feature = "model-api")]
pub mod support;
#[cfg(not(feature = "model-api"))]
mod support;
#[cfg(feature = "model-api")]
pub mod tables;
#[cfg(not(feature = "model-api"))]
mod tables;

pub use inflow::params::{Field as ParamField, ParamError, RvmConstants};
pub use monitor::boundaries::{CT_NODES, TABLES_LAYOUT_VERSION, TABLES_MAGIC, TABLE_WORDS};
pub use monitor::{
    frames, input_range, AlertLevel, BoundaryTables, ConfigError, Criteria, Criterion, Hysteresis, InputFlags, Inputs,
    Monitor, MonitorConfig, OperatingRange, Outputs, TablesError, Thrust, Tracking, G, HOVER_CLEARANCE_ETA,
    STATE_BUDGET_BYTES,
};
pub use rotor::{Rotor, RotorError, RotorField};
pub use support::status::Status;

/// μ̄ nodes of each boundary table.
pub const BOUNDARY_NODES: usize = stability::boundary::BOUNDARY_NODES;

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

/// docs/monitor.md's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../docs/monitor.md")]
pub struct MonitorDocDoctests;
