//! f64 generator of the ring-vortex lookup tables of `vrs-monitor`, and the f64 reference of
//! the ring vortex model used by its tests and by host-sim.
pub mod coaxial;
pub mod disk_mean;
pub mod elliptic;
pub mod emit;
pub mod grid;
pub mod reference;
pub mod ring_field;
pub mod tables;
