//! One range check for every numeric flag: a clap value parser that accepts a
//! finite number inside the flag's stated range and otherwise names the range, so that
//! `--ct=nan` or `--vx-over-vh 50` is refused before anything runs. The ranges are stated in
//! each flag's help by [`in_range`]'s caller.

use std::str::FromStr;

/// A value parser for a number in [`lo`, `hi`] (inclusive); NaN and infinities are refused,
/// and a value that overflows the type (1e39 for f32) is called that.
pub fn in_range<T>(lo: T, hi: T) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync + 'static
where
    T: FromStr + PartialOrd + Copy + std::fmt::Display + Send + Sync + 'static + Finite,
{
    move |s: &str| {
        let v: T = s.trim().parse().map_err(|_| format!("not a number (accepted: {lo} to {hi})"))?;
        if !v.finite() {
            let what = if s.trim().to_ascii_lowercase().contains("nan") || s.to_ascii_lowercase().contains("inf") {
                "not finite"
            } else {
                "too large for single precision"
            };
            return Err(format!("{what} (accepted: {lo} to {hi})"));
        }
        if v < lo || v > hi {
            return Err(format!("outside the accepted range {lo} to {hi}"));
        }
        Ok(v)
    }
}

/// Finiteness of the float types the flags use.
pub trait Finite {
    /// Neither NaN nor infinite.
    fn finite(self) -> bool;
}

impl Finite for f32 {
    fn finite(self) -> bool {
        self.is_finite()
    }
}

impl Finite for f64 {
    fn finite(self) -> bool {
        self.is_finite()
    }
}

/// A value parser for `LO,HI`: two numbers in [`lo`, `hi`] with LO < HI (LO = HI when
/// `allow_equal`), each checked as by [`in_range`].
pub fn pair_in_range(
    lo: f32,
    hi: f32,
    allow_equal: bool,
) -> impl Fn(&str) -> Result<(f32, f32), String> + Clone + Send + Sync + 'static {
    move |s: &str| {
        let one = in_range(lo, hi);
        let (a, b) = s.split_once(',').ok_or_else(|| format!("`{s}`: give LO,HI (two numbers, {lo} to {hi})"))?;
        let (a, b) = (one(a).map_err(|e| format!("LO: {e}"))?, one(b).map_err(|e| format!("HI: {e}"))?);
        if a > b || (a == b && !allow_equal) {
            return Err(format!("LO = {a} must be below HI = {b}"));
        }
        Ok((a, b))
    }
}

pub use vrs_ground::names::{identifier, label};
