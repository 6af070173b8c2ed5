//! The alert logic (docs/monitor.md "Alert rules"): from each sample's raw level to the level shown,
//! with time hysteresis per threshold in the manner of PX4's land detector. A pure state
//! machine: it is fed the time step and the raw level, never reads a clock, and costs the same
//! for every sample.
//!
//! Rules (the tests in `tests/stress_regressions.rs` and `tests/alert_logic.rs` check them):
//! 1. **Two thresholds**, "at least Caution" and "at least Warning", each with its own shown
//!    state. The level shown is Warning when the Warning threshold is shown, else Caution when
//!    the Caution threshold is, else Clear. A raw Warning is also at least Caution, so raw
//!    levels alternating between Caution and Warning keep the Caution threshold's run going.
//!    While the Warning threshold is shown the Caution threshold is shown too: it does not
//!    lower before the Warning threshold does (its evidence toward Clear goes on counting, so
//!    a clean exit from Warning to Clear takes `exit_s`, not twice).
//! 2. **Persistence, as evidence.** A usable sample in the state not shown starts a run (its
//!    evidence 0) or, within one, adds its dt to the evidence; a usable sample in the state
//!    shown takes its dt off, and the run ends when the evidence would fall to zero or below.
//!    The threshold changes state at the first usable sample at which the evidence reaches
//!    `entry_s` (raising) or `exit_s` (lowering). Each dt is rounded to whole microseconds, so
//!    50 × 0.1 s is exactly 5 s. A clean change (every sample in the new state) shows after
//!    exactly its wait; a noisy one is not restarted by each sample of the old state but
//!    delayed by twice their time. With a wait of 0 the change shows at its first sample.
//! 3. **Time steps.** A sample whose dt is invalid carries the last valid dt (the sample rate
//!    is taken as unchanged). Before any valid dt there is no clock: nothing is held, and a
//!    warmed-up state's changes show at once (the warm-up itself, rule 5, needs time to pass).
//! 4. **Unusable samples** (no raw level) neither confirm nor break a run: a run's evidence
//!    grows by their dt as by a sample in its state (time goes on). While
//!    the time since the last usable sample is at most `invalid_hold_s`, the logic keeps its
//!    state: a shown Caution or Warning is held (flagged), a shown Clear reads `Invalid` (an
//!    unusable sample never reads Clear). Past the hold the state is forgotten and `Invalid`
//!    is shown.
//! 5. **Warm-up.** At start and after a forgotten state nothing is known: both thresholds start
//!    down at the first usable sample, whose raw level starts its run (evidence 0) as any
//!    other change would, and a raise is shown only once its evidence reaches `entry_s`, as
//!    in rule 2 (with or without a clock: before one no evidence grows). Until `entry_s` has
//!    passed since that first usable sample (the warm-up) a level not raised reads `Invalid`,
//!    flagged warming up; then Clear. A monitor that starts inside a region therefore shows it
//!    `entry_s` after its first usable sample — the same wait as a raise in flight — and a
//!    noisy first sample raises nothing its successors do not confirm.

/// The alert level.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum AlertLevel {
    /// Outside the Caution region: heave stable even with the advance-warning ring count.
    Clear,
    /// Inside the Caution region (N = 3, advance warning), outside the Warning region.
    Caution,
    /// Inside the Warning region (N = 2): heave unstable with the nominal rings (VRS).
    Warning,
    /// No verdict: inputs unusable (longer than the hold time, or since start), or the monitor
    /// warming up (the alert rules' warm-up, docs/monitor.md: the flag `WARMING_UP`).
    Invalid,
}

impl AlertLevel {
    /// Lower-case name.
    pub const fn name(self) -> &'static str {
        match self {
            AlertLevel::Clear => "clear",
            AlertLevel::Caution => "caution",
            AlertLevel::Warning => "warning",
            AlertLevel::Invalid => "invalid",
        }
    }
}

/// Time hysteresis (rules in the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Hysteresis {
    /// Time a more severe threshold must persist before it is shown, s (0 ..= 10).
    pub entry_s: f32,
    /// Time a less severe threshold must persist before it is shown, s (0 ..= 30).
    pub exit_s: f32,
    /// Longest time since the last usable sample for which the state is kept and a Caution or
    /// Warning held, s (0 ..= 10); then `Invalid`.
    pub invalid_hold_s: f32,
}

/// No run in progress.
const NO_RUN: u32 = u32::MAX;

/// Seconds to whole microseconds, rounded half away from zero as `roundf` (inputs ≤ 30 s: no
/// overflow; `as` saturates NaN and negative values to 0). Truncation, then the exact
/// remainder: `t as f32` is exact below 2^24 and every f32 from there on is an integer.
fn micros(s: f32) -> u32 {
    let x = s * 1.0e6;
    let t = x as u32;
    t + u32::from(x - t as f32 >= 0.5)
}

/// One threshold: its shown state and the evidence of a run of the other state (µs,
/// [`NO_RUN`] when none).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
struct Threshold {
    shown: bool,
    run_us: u32,
}

impl Threshold {
    const DOWN: Threshold = Threshold { shown: false, run_us: NO_RUN };

    /// Time of an unusable sample: it counts to a run in progress (rule 4).
    fn elapse(&mut self, dt_us: u32) {
        if self.run_us != NO_RUN {
            self.run_us = self.run_us.saturating_add(dt_us);
        }
    }

    /// One usable sample `dt_us` after the previous one that is (`above`) or is not past this
    /// threshold (rule 2); `floor`: a more severe threshold is shown, so this one stays shown
    /// (rule 1).
    fn sample(&mut self, above: bool, dt_us: u32, entry_us: u32, exit_us: u32, clock: bool, floor: bool) {
        if above == self.shown {
            // Evidence for the state shown: taken off the run's, which ends at zero.
            self.run_us = if self.run_us != NO_RUN && self.run_us > dt_us { self.run_us - dt_us } else { NO_RUN };
        } else {
            self.run_us = if self.run_us == NO_RUN { 0 } else { self.run_us.saturating_add(dt_us) };
            let wait = if above { entry_us } else { exit_us };
            if (!clock || self.run_us >= wait) && (above || !floor) {
                self.shown = above;
                self.run_us = NO_RUN;
            }
        }
        if floor && !self.shown {
            *self = Threshold { shown: true, run_us: NO_RUN };
        }
    }
}

/// What the alert logic shows after a sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Shown {
    /// The level shown.
    pub level: AlertLevel,
    /// An unusable sample for which a Caution or Warning is being held.
    pub holding: bool,
    /// Warming up (rule 5): a state is known but `entry_s` has not passed since its first
    /// usable sample.
    pub warming_up: bool,
}

/// The alert logic's state (rules in the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct AlertLogic {
    entry_us: u32,
    exit_us: u32,
    hold_us: u32,
    /// "At least Caution", "at least Warning".
    thresholds: [Threshold; 2],
    /// A state is known (false at start and after it was forgotten).
    known: bool,
    /// Time since the known state's first usable sample, µs (saturating; the warm-up ends at
    /// `entry_us`).
    warm_us: u32,
    /// The last valid dt, µs (0: none yet, no clock).
    period_us: u32,
    /// Time since the last usable sample, µs.
    unusable_us: u32,
    shown: AlertLevel,
}

impl AlertLogic {
    /// The logic with hysteresis `h` (checked by the caller), showing `Invalid`.
    pub fn new(h: &Hysteresis) -> AlertLogic {
        AlertLogic {
            entry_us: micros(h.entry_s),
            exit_us: micros(h.exit_s),
            hold_us: micros(h.invalid_hold_s),
            thresholds: [Threshold::DOWN; 2],
            known: false,
            warm_us: 0,
            period_us: 0,
            unusable_us: 0,
            shown: AlertLevel::Invalid,
        }
    }

    /// The level shown after the last sample.
    pub fn level(&self) -> AlertLevel {
        self.shown
    }

    /// Whether a state is known (false at start and after a dropout past the hold).
    pub fn known(&self) -> bool {
        self.known
    }

    /// One sample: `dt_s` its time step when valid (None: invalid), `raw` its level when the
    /// inputs were usable (None: unusable).
    pub fn step(&mut self, dt_s: Option<f32>, raw: Option<AlertLevel>) -> Shown {
        if let Some(dt) = dt_s {
            self.period_us = micros(dt);
        }
        let dt_us = self.period_us;
        let clock = dt_us > 0;
        // Time goes on for a known state's warm-up, usable sample or not (rule 5).
        self.warm_us = if self.known { self.warm_us.saturating_add(dt_us) } else { 0 };
        let warming = self.warm_us < self.entry_us;
        let holding = match raw {
            Some(raw) => {
                self.unusable_us = 0;
                if !self.known {
                    // Rule 5: from nothing, both thresholds down, this sample starts the runs.
                    self.thresholds = [Threshold::DOWN; 2];
                    self.known = true;
                }
                // While warming up a raise needs its evidence, clock or not (rule 5).
                let clock = clock || warming;
                let above = [raw != AlertLevel::Clear, raw == AlertLevel::Warning];
                let [caution, warning] = &mut self.thresholds;
                // Warning first: the Caution threshold does not fall below it (rule 1).
                warning.sample(above[1], dt_us, self.entry_us, self.exit_us, clock, false);
                caution.sample(above[0], dt_us, self.entry_us, self.exit_us, clock, warning.shown);
                false
            }
            None => {
                for t in &mut self.thresholds {
                    t.elapse(dt_us);
                }
                self.unusable_us = self.unusable_us.saturating_add(dt_us);
                if !clock || self.unusable_us > self.hold_us {
                    self.known = false;
                    self.thresholds = [Threshold::DOWN; 2];
                }
                self.known && self.thresholds[0].shown
            }
        };
        let [caution, warning] = self.thresholds;
        let warming_up = self.known && warming;
        self.shown = if !self.known || (raw.is_none() && !holding) {
            AlertLevel::Invalid
        } else if warning.shown {
            AlertLevel::Warning
        } else if caution.shown {
            AlertLevel::Caution
        } else if warming_up {
            AlertLevel::Invalid
        } else {
            AlertLevel::Clear
        };
        Shown { level: self.shown, holding, warming_up }
    }
}
