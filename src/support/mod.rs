//! # Support: what every layer uses
//!
//! The numerical ground floor, with no physics of its own: the square root ([`math`], `libm` or
//! the opt-in `fast-math` estimate), the accepted input ranges and the clamping that enforces
//! them ([`limits`]), the status flags every result carries ([`status`], re-exported as
//! [`crate::Status`]), and the bounded, bracketed Newton iteration both inflow solvers use
//! (`solver`, crate-internal). Contract: nothing here panics, allocates or loops without a constant bound.

pub mod crc;
pub mod limits;
pub mod math;
pub(crate) mod solver;
pub mod status;
