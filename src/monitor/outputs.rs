//! What [`crate::Monitor::update`] returns: the verdict beside the criteria it rests on, per
//! alert threshold ([`Criteria`]: Warning from N = 2 rings, Caution from N = 3).

use crate::monitor::alert::AlertLevel;
use crate::monitor::inputs::InputFlags;
use crate::Status;

/// One thing per alert threshold: the Warning (N = 2, nominal rings) and the Caution (N = 3,
/// advance warning) criteria, boundary tables, or inflow solutions.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Criteria<T = Criterion> {
    /// For the Warning threshold (N = 2).
    pub warning: T,
    /// For the Caution threshold (N = 3).
    pub caution: T,
}

/// The inflow and heave criteria for one threshold at the current point.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Criterion {
    /// ν = V_i / V_h (M3).
    pub nu: f32,
    /// η + ν, total normalised flow through the disk.
    pub eta_plus_nu: f32,
    /// 1 + ν_η = d(η + ν)/dη (negative: unstable).
    pub one_plus_nu_eta: f32,
    /// Z_w of (M7), 1/s (positive: unstable).
    pub z_w_per_s: f32,
    /// Inside this threshold's boundary table.
    pub inside: bool,
    /// Descent-rate increase, at the current V_x, until this region is entered, m/s: 0 inside,
    /// None where no region exists at this V_x or the rotor is already past it (faster).
    pub descent_margin_m_s: Option<f32>,
    /// Forward-speed increase, at the current V_z, that takes the rotor out of this region,
    /// m/s: 0 when outside; None inside a region still open at the table's end (flagged
    /// [`Status::REGION_OPEN`]).
    pub forward_speed_to_exit_m_s: Option<f32>,
    /// Model flags of the inflow solution, and [`Status::REGION_OPEN`].
    pub status: Status,
}

impl Criterion {
    /// The criteria of an unusable sample.
    pub const UNKNOWN: Criterion = Criterion {
        nu: f32::NAN,
        eta_plus_nu: f32::NAN,
        one_plus_nu_eta: f32::NAN,
        z_w_per_s: f32::NAN,
        inside: false,
        descent_margin_m_s: None,
        forward_speed_to_exit_m_s: None,
        status: Status::INPUTS_UNUSABLE,
    };

    /// The Caution criteria made to contain the Warning region `inner` (docs/monitor.md
    /// "Alert rules": Warning ⊆ Caution by construction). The tables already nest at the
    /// Caution table's nodes ([`crate::stability::boundary::RegionTable::enclose`]); between
    /// them a point inside `inner` counts as inside here too; the descent margin is the
    /// smaller of the two, the exit speed the larger.
    pub(crate) fn enclosing(mut self, inner: &Criterion) -> Criterion {
        // With NaN for a missing value and the same work whatever is present: the smaller
        // margin of those present (`min` ignores one NaN), the larger exit speed if both exist.
        let nan = |v: Option<f32>| v.unwrap_or(f32::NAN);
        let margin = crate::support::math::min(nan(self.descent_margin_m_s), nan(inner.descent_margin_m_s));
        self.descent_margin_m_s = (!margin.is_nan()).then_some(margin);
        let (a, b) = (nan(self.forward_speed_to_exit_m_s), nan(inner.forward_speed_to_exit_m_s));
        let exit = (!(a.is_nan() | b.is_nan())).then_some(crate::support::math::max(a, b));
        let open = self.status.with_if(Status::REGION_OPEN, inner.status.contains(Status::REGION_OPEN));
        let i = inner.inside;
        self.forward_speed_to_exit_m_s = if i { exit } else { self.forward_speed_to_exit_m_s };
        self.status = if i { open } else { self.status };
        self.inside |= i;
        self
    }
}

/// What [`crate::Monitor::update`] returns.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Outputs {
    /// The level shown (after hysteresis).
    pub level: AlertLevel,
    /// The level of this sample alone (before hysteresis).
    pub raw_level: AlertLevel,
    /// η = V_z / V_h (NaN when inputs are unusable).
    pub eta: f32,
    /// μ̄ = |V_x| / V_h.
    pub mu_bar: f32,
    /// V_h = sqrt(T / (2 ρ A)), m/s.
    pub v_h_m_s: f32,
    /// C_T.
    pub ct: f32,
    /// The criteria per threshold. The Caution criteria contain the Warning region: `inside`
    /// also where `warning.inside` is (docs/monitor.md "Warning ⊆ Caution"); for a comparison
    /// model, the Caution criteria are the same model's with an empty region of their own.
    pub criteria: Criteria,
    /// Whether (μ̄, η) lies inside Johnson 2005's zero-damping region (MODEL.md §7, its
    /// published constants, carried in the boundary tables): a second, independent criterion
    /// reported beside the verdict, so a display or a log shows where the two models agree. It
    /// does not set the level. False for an unusable sample.
    pub johnson_2005_inside: bool,
    /// Filtered dV_z/dt, m/s² (negative: descent rate increasing).
    pub vz_rate_m_s2: f32,
    /// Predicted time until Warning at the filtered vertical acceleration, s: 0 inside the
    /// Warning region, None when not converging on it.
    pub time_to_warning_s: Option<f32>,
    /// Rejected inputs and why.
    pub input_flags: InputFlags,
}
