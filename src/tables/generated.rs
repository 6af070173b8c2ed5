//! The generated tables T1 (k_ring) and T2 (unit-ring field), MODEL.md §3.1.
//!
//! Source: `tables/generated/ring_tables.rs`, written by `cargo run --release -p
//! vrs-tables-gen` (its header states the grid, the storage and the measured error).
//! Both are functions of the effective axial offset ζ = sqrt(z² + δ²) of the core-less ring.
#![allow(clippy::all)]

include!(concat!(env!("CARGO_MANIFEST_DIR"), "/tables/generated/ring_tables.rs"));
