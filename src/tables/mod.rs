//! # Tables: the precomputed ring field (MODEL.md §3.1)
//!
//! The elliptic-integral field of a vortex ring is too costly for a flight computer, so the
//! f64 generator (`tables/gen`) tabulates it once: T1 = k_ring(x, ζ), the disk mean of a ring's
//! normal velocity, and T2 = w(ρ, ζ)·R/Γ, a unit ring's field, each with its slopes on a graded
//! grid, stored as i16 with a scale and a CRC-32. [`generated`] includes that file (checked in,
//! with its provenance header; CI regenerates it and fails on a difference); [`lookup`] is the
//! C¹ bicubic Hermite interpolation with far-field scaling outside the grid. Contract: a lookup
//! takes any `f32`, costs the same everywhere, and states its interpolation error in the
//! generated header (≤ 1e-3 absolute, MODEL.md's budget).

pub mod generated;
pub mod lookup;
