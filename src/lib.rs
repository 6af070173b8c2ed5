//! # vrs-monitor: the ring vortex model for an onboard vortex-ring-state monitor
//!
//! `#![no_std]`, no heap, `f32` only, no `unsafe`, no panicking path. The physics is the ring
//! vortex model (RVM) of Chen & Prasad, "Simplified Rotor Inflow Model for Descent Flight";
//! every equation is stated in `MODEL.md` (shipped as `src/MODEL.md`), and
//! each item's doc names its equation: (Pn) in the paper, (Mn) in MODEL.md.
//!
//! ## Layers
//! Each layer uses only the ones above it; each folder's `mod.rs` states its contract.
//! - [`support`]: the square root, input limits, [`Status`] flags, the bracketed Newton solver.
//! - [`tables`]: the generated tables T1 (k_ring) and T2 (a unit ring's field) and their C¹
//!   bicubic Hermite lookup.
//! - [`rotor`]: the rotor's geometry and the conversions to V_h and C_T.
//! - [`inflow`]: the inflow models behind one interface — momentum theory and (P13), the ring
//!   vortex model (M3) with (M9), (M10), and the comparison models.
//! - [`stability`]: the heave derivative (M7) and the VRS boundary tables.
//! - [`monitor`]: the configured monitor, its alert logic and the rotor-frame helper — what
//!   firmware calls ([`Monitor`], [`RvmMonitor`], re-exported here with their types).
//! - [`bemt`]: the paper's full blade-element model, beside the rest (ground studies only).
//!
//! ## Public API
//! - Firmware: the façade re-exported here ([`Monitor`], [`RvmMonitor`], [`CyclicMonitor`] —
//!   the under-3 000-instruction update —, [`MonitorConfig`], [`Inputs`], [`Outputs`],
//!   [`AlertLevel`], [`Status`]) and [`monitor`]'s types; C firmware uses `ffi/`.
//! - Ground tools (host-sim, the studies): [`inflow`] (the one model choice
//!   [`inflow::models::Model`] and every model), [`stability`], [`rotor`], [`bemt`], [`tables`]
//!   (checked against the generator by the tests) and [`support`]'s limits, flags and square
//!   root. The solver is internal.
//!
//! ## Contracts
//! - **Configuration** is validated once ([`MonitorConfig::validate`],
//!   [`inflow::models::Model::configure`], [`inflow::rvm::RingVortexModel::new`]) and fails with
//!   a typed error naming the field and its accepted range.
//! - **Checked once**: a flight point is range-checked once into an [`inflow::CheckedPoint`]
//!   ([`inflow::FlightPoint::check`]); the models take it and do not check again, and the
//!   rotor's per-sample constants ([`rotor::Disk`]) are computed at configuration.
//! - **Evaluation** ([`inflow::rvm::RingVortexModel::solve`], [`inflow::momentum::solve`]) takes any `f32`
//!   (NaN, ±inf, subnormal, negative) and returns a value: non-finite inputs give NaN outputs
//!   flagged [`Status::INPUT_NOT_FINITE`]; out-of-range inputs are clamped and flagged
//!   [`Status::INPUT_CLAMPED`]; a NaN output never comes back without that flag.
//! - **Bounds**: every loop is bounded by a constant ([`inflow::momentum::MAX_ITERATIONS`],
//!   [`inflow::rvm::MAX_ITERATIONS`], [`inflow::rvm::SCAN_INTERVALS`], [`inflow::MAX_RINGS`], the table sizes).
//! - **Fixed cost**: [`Monitor::update`] runs the same work for every valid sample (a
//!   fixed number of safeguarded Newton steps continued from the previous sample's roots,
//!   [`inflow::rvm::RingVortexModel::track`], [`inflow::momentum::track`]; no early exits); its criteria carry
//!   [`Status::TRACKING`] until the tracked roots settle. Firmware that needs only the RVM uses
//!   [`RvmMonitor`], which links no comparison model, or [`CyclicMonitor`], which spreads the
//!   tracking over a five-sample cycle (the verdict every sample; the criteria lag).
//! - **Units**: SI at the API; non-dimensional quantities named as in MODEL.md (`eta` = V_z/V_h,
//!   positive in climb; `mu_bar` = V_x/V_h; `nu` = V_i/V_h, positive down through the disk).
//! - **MSRV**: Rust 1.95 (the only toolchain tested).
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod bemt;
pub mod inflow;
pub mod monitor;
pub mod rotor;
pub mod stability;
pub mod support;
pub mod tables;

pub use monitor::alert::AlertLevel;
pub use monitor::{CyclicMonitor, Inputs, Monitor, MonitorConfig, Outputs, RvmMonitor};
pub use support::status::Status;

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
