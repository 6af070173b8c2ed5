//! # vrs-monitor: the ring vortex model for an onboard vortex-ring-state monitor
//!
//! `#![no_std]`, no heap, `f32` only, no `unsafe`, no panicking path. The physics is the ring
//! vortex model (RVM) of Chen & Prasad, "Simplified Rotor Inflow Model for Descent Flight";
//! every equation is stated in `MODEL.md` (shipped as `src/MODEL.md`), and
//! each item's doc names its equation: (Pn) in the paper, (Mn) in MODEL.md.
//!
//! ## Layers
//! - [`table`] and [`ring_tables`]: the generated lookup tables T1 (k_ring, the disk mean of a
//!   ring's normal velocity) and T2 (a unit ring's field), bicubic Hermite, C¹, i16 storage,
//!   with far-field scaling outside their domain.
//! - [`momentum`]: momentum theory (P1), (P3)–(P5) and the augmented equation (P13).
//! - [`rings`]: ring geometry (M1) with the mean-age sweep (M10), (P6), (P7) and k_ring with
//!   the core (M5).
//! - [`rvm`]: the self-consistent induced velocity with rings (M3), their strength in forward
//!   flight (M9), and the derivatives ν_η, ν_μ, for N = 0 ..= [`params::MAX_RINGS`] rings.
//! - [`solver`]: the bounded, bracketed Newton iteration both solvers use.
//! - [`params`]: the validated configuration ([`params::RvmConfig`]) and its typed errors.
//! - [`limits`] and [`Status`]: accepted input ranges and the flags every result carries.
//! - [`alert`]: the alert logic — raw level to level shown, hysteresis per threshold, bounded
//!   holds (a pure state machine fed the time step); [`monitor`] runs it on every sample.
//!
//! ## Contracts
//! - **Configuration** is validated once ([`rvm::RingVortexModel::new`]) and fails with a
//!   [`params::ParamError`] naming the field and its accepted range.
//! - **Evaluation** ([`rvm::RingVortexModel::solve`], [`momentum::solve`]) takes any `f32`
//!   (NaN, ±inf, subnormal, negative) and returns a value: non-finite inputs give NaN outputs
//!   flagged [`Status::INPUT_NOT_FINITE`]; out-of-range inputs are clamped and flagged
//!   [`Status::INPUT_CLAMPED`]; a NaN output never comes back without that flag.
//! - **Bounds**: every loop is bounded by a constant ([`momentum::MAX_ITERATIONS`],
//!   [`rvm::MAX_ITERATIONS`], [`rvm::SCAN_INTERVALS`], [`params::MAX_RINGS`], the table sizes).
//! - **Fixed cost**: [`monitor::Monitor::update`] runs the same work for every valid sample (a
//!   fixed number of safeguarded Newton steps continued from the previous sample's roots,
//!   [`rvm::RingVortexModel::track`], [`momentum::track`]; no early exits); its criteria carry
//!   [`Status::TRACKING`] until the tracked roots settle. Firmware that needs only the RVM uses
//!   [`monitor::RvmMonitor`], which links no comparison model.
//! - **Units**: SI at the API; non-dimensional quantities named as in MODEL.md (`eta` = V_z/V_h,
//!   positive in climb; `mu_bar` = V_x/V_h; `nu` = V_i/V_h, positive down through the disk).
//! - **MSRV**: Rust 1.95 (the only toolchain tested).
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod alert;
pub mod bemt;
pub mod boundary;
pub mod finite_state;
pub mod frames;
pub mod inflow;
pub mod johnson2005;
pub mod limits;
pub mod math;
pub mod models;
pub mod momentum;
pub mod monitor;
pub mod params;
pub mod ring_tables;
pub mod rings;
pub mod rotor;
pub mod rvm;
pub mod solver;
pub mod stability;
pub mod status;
pub mod table;

pub use status::Status;

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
