//! The bounded, bracketed Newton iteration shared by the (P13) and (M3) solvers.

use crate::support::limits::clamp;

/// A root found by [`bracketed_newton`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Root {
    /// The last iterate (inside the bracket).
    pub x: f32,
    /// Newton or bisection steps taken.
    pub iterations: u8,
    /// Whether a step fell below the tolerance before the iteration bound.
    pub converged: bool,
}

/// Root of `f` on [lo, hi] where f(lo) ≤ 0 ≤ f(hi); `f` returns (f(x), f'(x)).
///
/// Starts at `start` (clamped into the bracket), keeps the sign-change bracket and takes the
/// Newton step when it stays inside, else bisects. Stops when a step is ≤ `tolerance` · |x|
/// or f(x) = 0, or after `max_iterations` steps.
pub fn bracketed_newton(
    mut f: impl FnMut(f32) -> (f32, f32),
    start: f32,
    mut lo: f32,
    mut hi: f32,
    max_iterations: u8,
    tolerance: f32,
) -> Root {
    let mut x = clamp(start, lo, hi);
    let mut iterations = 0;
    for _ in 0..max_iterations {
        iterations += 1;
        let (fx, dfx) = f(x);
        if fx > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        let newton = if dfx > 0.0 { x - fx / dfx } else { f32::NAN };
        let next = if newton >= lo && newton <= hi { newton } else { 0.5 * (lo + hi) };
        let step = libm::fabsf(next - x);
        x = next;
        if step <= tolerance * libm::fabsf(x) || fx == 0.0 {
            return Root { x, iterations, converged: true };
        }
    }
    Root { x, iterations, converged: false }
}

/// One safeguarded Newton step for a root of `f` in [lo, hi] where f(lo) ≤ 0 ≤ f(hi), from
/// `x` with f(x) = `fx`, f'(x) = `dfx`, without a bracket kept between calls: the sign of f(x)
/// says which side of `x` a root lies on, and the Newton step is taken when it lands strictly
/// on that side inside [lo, hi], else the step goes halfway to that end. Fixed cost; the
/// tracking solvers use it (one or a fixed number of calls per update).
pub fn safeguarded_step(x: f32, fx: f32, dfx: f32, lo: f32, hi: f32) -> f32 {
    let newton = if dfx > 0.0 { x - fx / dfx } else { f32::NAN };
    let (a, b) = if fx > 0.0 { (lo, x) } else { (x, hi) };
    if newton >= a && newton <= b {
        newton
    } else {
        0.5 * (a + b)
    }
}
