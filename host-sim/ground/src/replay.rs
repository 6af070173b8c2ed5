//! The monitor over a recorded descent: the replay's rules over in-memory samples, shared by
//! `host-sim replay` (samples parsed from a CSV file) and the Python package (samples from
//! arrays).
//!
//! Rules:
//! - **Every sample goes to the monitor as firmware would receive it**: a NaN, an infinity, an
//!   out-of-range value or a measured thrust of 0 is not refused here but flagged by the monitor
//!   (its `input_flags`), and the sample is listed as unusable with a reason that names the
//!   field and its accepted range ([`Unusable`]). Its output row is written like any other.
//! - **Time**: `time_s` must be finite, within ±[`TIME_LIMIT_S`], and later than the previous
//!   processed sample by at most [`MAX_GAP_S`]. A sample that is not is held back one sample:
//!   if the next follows the previous processed one, the held sample was a glitch and is
//!   rejected ([`BadRow`], never processed); if the next follows the held one, the recording
//!   jumped, and the held sample starts a new time segment with a fresh monitor (no hysteresis
//!   or filter state carries over the gap), listed as a [`ClockJump`].
//! - dt is the difference of consecutive processed times (0 for a segment's first sample: the
//!   monitor flags `DT_INVALID` and starts its filters there).
//!
//! Positions: a sample carries a `line` the caller chooses (the CSV file's physical line, an
//! array's index); messages never contain it, the caller adds it.

use crate::rows::{BadRow, Reason};
use serde::Serialize;
use std::collections::BTreeMap;
use vrs_monitor::input_range;
use vrs_monitor::{AlertLevel, InputFlags, Inputs, Monitor, Outputs, Thrust};

/// Longest accepted step between consecutive samples, s (the monitor's longest dt).
pub const MAX_GAP_S: f64 = 10.0;
/// Accepted |time_s|, s (about 115 days).
pub const TIME_LIMIT_S: f64 = 1.0e7;
/// Rejected and unusable rows kept in the summary (all are counted, by reason).
pub const ROWS_KEPT: usize = 10_000;

/// One sample: where it came from, its time and the monitor's inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Its position (a file's physical line, an array's index).
    pub line: u64,
    /// Time, s.
    pub time_s: f64,
    /// The inputs as recorded.
    pub inputs: Inputs,
}

/// A processed sample whose inputs the monitor found unusable.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct Unusable {
    /// Its position.
    pub line: u64,
    /// The monitor's input flags, by name.
    pub flags: Vec<String>,
    /// Each unusable input with its value and accepted range.
    pub reason: String,
}

/// A jump of the recording's clock: a new time segment from `line`.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct ClockJump {
    /// Its position.
    pub line: u64,
    /// Its time, s.
    pub time_s: f64,
    /// Time of the previous processed sample, s.
    pub after_s: f64,
}

/// What a replay found.
#[derive(Serialize, Debug, Default)]
pub struct Summary {
    /// The input's name.
    pub file: String,
    /// Set when the monitor has no region to alert in (its model's heave-stability regions are
    /// empty over the C_T range): "never" then says nothing about the descent.
    pub monitor_cannot_warn: Option<String>,
    /// Header names read as another column's (`alias → name`).
    pub aliases_used: Vec<String>,
    /// Columns skipped at the user's request.
    pub ignored_columns: Vec<String>,
    /// Rows (samples) read, processed, and rejected (not processed).
    pub rows_read: u64,
    pub rows_processed: u64,
    pub rows_rejected: u64,
    /// Rejected rows by reason.
    pub rejected_by_reason: BTreeMap<&'static str, u64>,
    /// Processed samples whose inputs the monitor found unusable, and by flag.
    pub samples_unusable: u64,
    pub unusable_by_flag: BTreeMap<String, u64>,
    pub blank_lines: u64,
    pub comment_lines: u64,
    /// Time spent in each level shown, s.
    pub time_clear_s: f64,
    pub time_caution_s: f64,
    pub time_warning_s: f64,
    pub time_invalid_s: f64,
    /// Time inside Johnson 2005's zero-damping region (the monitor's second criterion), s,
    /// and how it overlaps the level shown (Caution or Warning).
    pub time_johnson_2005_s: f64,
    pub time_johnson_2005_and_alert_s: f64,
    pub time_alert_only_s: f64,
    pub first_caution_s: Option<f64>,
    pub first_warning_s: Option<f64>,
    /// V_z (m/s) at the first Caution and first Warning.
    pub first_caution_vz_m_s: Option<f32>,
    pub first_warning_vz_m_s: Option<f32>,
    pub descent_threshold_m_s: f32,
    /// First time the descent rate exceeded the threshold.
    pub threshold_exceeded_s: Option<f64>,
    /// threshold_exceeded_s − first_warning_s (positive: the warning came first).
    pub warning_lead_s: Option<f64>,
    /// The first [`ROWS_KEPT`] rejected rows.
    pub bad_rows: Vec<BadRow>,
    pub bad_rows_truncated: bool,
    /// The first [`ROWS_KEPT`] unusable samples.
    pub unusable_rows: Vec<Unusable>,
    pub unusable_rows_truncated: bool,
    /// Time segments: 1, plus one for each jump of the recording's clock.
    pub time_segments: u64,
    pub clock_jumps: Vec<ClockJump>,
}

impl Summary {
    /// Whether any row was rejected or any sample unusable (host-sim exits 3 then).
    pub fn has_bad_rows(&self) -> bool {
        self.rows_rejected + self.samples_unusable > 0
    }
}

/// Where a replay's results go.
pub trait Sink {
    /// A processed sample's outputs.
    fn row(&mut self, line: u64, time_s: f64, outputs: &Outputs) -> Result<(), String>;
    /// A row that was not processed.
    fn rejected(&mut self, row: &BadRow);
    /// A processed sample the monitor found unusable.
    fn unusable(&mut self, row: &Unusable);
}

/// The replay's running state (rules in the module docs).
pub struct Replay {
    fresh: Monitor<'static>,
    monitor: Monitor<'static>,
    nominal_rotor_speed_rad_s: f32,
    s: Summary,
    last_time: Option<f64>,
    held: Option<Sample>,
}

impl Replay {
    /// A replay through `monitor` (configured for a rotor of nominal speed
    /// `nominal_rotor_speed_rad_s`, for the messages' ranges), counting the time to the first
    /// descent faster than `descent_threshold_m_s`.
    pub fn new(monitor: Monitor<'static>, nominal_rotor_speed_rad_s: f32, descent_threshold_m_s: f32) -> Replay {
        Replay {
            fresh: monitor.clone(),
            monitor,
            nominal_rotor_speed_rad_s,
            s: Summary { descent_threshold_m_s, time_segments: 1, ..Summary::default() },
            last_time: None,
            held: None,
        }
    }

    /// The summary so far (to set the input's name and the reader's counts).
    pub fn summary_mut(&mut self) -> &mut Summary {
        &mut self.s
    }

    /// A row that is not a sample (the reader could not parse it): counted and passed on.
    pub fn reject(&mut self, row: BadRow, sink: &mut dyn Sink) {
        self.s.rows_read += 1;
        self.rejected(row, sink);
    }

    fn rejected(&mut self, row: BadRow, sink: &mut dyn Sink) {
        let s = &mut self.s;
        s.rows_rejected += 1;
        *s.rejected_by_reason.entry(row.kind.name()).or_default() += 1;
        sink.rejected(&row);
        if s.bad_rows.len() < ROWS_KEPT {
            s.bad_rows.push(row);
        } else {
            s.bad_rows_truncated = true;
        }
    }

    /// One sample, by the time rules.
    pub fn sample(&mut self, x: Sample, sink: &mut dyn Sink) -> Result<(), String> {
        self.s.rows_read += 1;
        if !x.time_s.is_finite() {
            self.rejected(BadRow::new(x.line, Reason::NotFinite, "time_s is not finite"), sink);
            return Ok(());
        }
        if x.time_s.abs() > TIME_LIMIT_S {
            let why = format!("time_s = {:e} s is implausible (accepted ±{TIME_LIMIT_S:e} s)", x.time_s);
            self.rejected(BadRow::new(x.line, Reason::OutOfRange, why), sink);
            return Ok(());
        }
        let Some(prev) = self.last_time else {
            return self.process(&x, false, sink);
        };
        match time_step_fault(x.time_s, prev) {
            None => {
                if let Some(h) = self.held.take() {
                    let reason = time_step_fault(h.time_s, prev).unwrap_or_default();
                    self.rejected(BadRow::new(h.line, Reason::Time, reason), sink);
                }
                self.process(&x, false, sink)
            }
            Some(_) => match self.held.take() {
                Some(h) if time_step_fault(x.time_s, h.time_s).is_none() => {
                    self.s.clock_jumps.push(ClockJump { line: h.line, time_s: h.time_s, after_s: prev });
                    self.process(&h, true, sink)?;
                    self.process(&x, false, sink)
                }
                Some(h) => {
                    let reason = time_step_fault(h.time_s, prev).unwrap_or_default();
                    self.rejected(BadRow::new(h.line, Reason::Time, reason), sink);
                    self.held = Some(x);
                    Ok(())
                }
                None => {
                    self.held = Some(x);
                    Ok(())
                }
            },
        }
    }

    /// The end of the input: a sample still held is rejected; the summary.
    pub fn finish(mut self, sink: &mut dyn Sink) -> Summary {
        if let (Some(h), Some(prev)) = (self.held.take(), self.last_time) {
            let reason = format!(
                "{} (the last row: no later row confirms a jump)",
                time_step_fault(h.time_s, prev).unwrap_or_default()
            );
            self.rejected(BadRow::new(h.line, Reason::Time, reason), sink);
        }
        let mut s = self.s;
        s.warning_lead_s = match (s.first_warning_s, s.threshold_exceeded_s) {
            (Some(w), Some(t)) => Some(t - w),
            _ => None,
        };
        s
    }

    /// Runs one sample through the monitor (`restart`: as the first of a new segment).
    fn process(&mut self, r: &Sample, restart: bool, sink: &mut dyn Sink) -> Result<(), String> {
        if restart {
            self.monitor = self.fresh.clone();
            self.s.time_segments += 1;
            self.last_time = None;
        }
        let dt = self.last_time.map_or(0.0, |p| r.time_s - p);
        self.last_time = Some(r.time_s);
        let o = self.monitor.update(dt as f32, &r.inputs);
        let s = &mut self.s;
        s.rows_processed += 1;
        match o.level {
            AlertLevel::Clear => s.time_clear_s += dt,
            AlertLevel::Caution => s.time_caution_s += dt,
            AlertLevel::Warning => s.time_warning_s += dt,
            AlertLevel::Invalid => s.time_invalid_s += dt,
        }
        let alert = matches!(o.level, AlertLevel::Caution | AlertLevel::Warning);
        s.time_johnson_2005_s += if o.johnson_2005_inside { dt } else { 0.0 };
        s.time_johnson_2005_and_alert_s += if o.johnson_2005_inside && alert { dt } else { 0.0 };
        s.time_alert_only_s += if alert && !o.johnson_2005_inside { dt } else { 0.0 };
        if alert && s.first_caution_s.is_none() {
            s.first_caution_s = Some(r.time_s);
            s.first_caution_vz_m_s = Some(r.inputs.vz_m_s);
        }
        if o.level == AlertLevel::Warning && s.first_warning_s.is_none() {
            s.first_warning_s = Some(r.time_s);
            s.first_warning_vz_m_s = Some(r.inputs.vz_m_s);
        }
        let usable = !o.input_flags.is_unusable();
        if usable && -r.inputs.vz_m_s > s.descent_threshold_m_s && s.threshold_exceeded_s.is_none() {
            s.threshold_exceeded_s = Some(r.time_s);
        }
        if o.input_flags.is_unusable() {
            let u = Unusable {
                line: r.line,
                flags: unusable_flags(o.input_flags),
                reason: unusable_reason(&r.inputs, o.input_flags, self.nominal_rotor_speed_rad_s),
            };
            s.samples_unusable += 1;
            for f in &u.flags {
                *s.unusable_by_flag.entry(f.clone()).or_default() += 1;
            }
            sink.unusable(&u);
            if s.unusable_rows.len() < ROWS_KEPT {
                s.unusable_rows.push(u);
            } else {
                s.unusable_rows_truncated = true;
            }
        }
        sink.row(r.line, r.time_s, &o)
    }
}

/// Why `t` does not follow `prev` (None: it does: later, by at most [`MAX_GAP_S`]).
fn time_step_fault(t: f64, prev: f64) -> Option<String> {
    if t <= prev {
        Some(format!("time_s = {t} does not increase (previous good row: {prev})"))
    } else if t - prev > MAX_GAP_S {
        Some(format!(
            "time_s = {t} jumps {:.6} s after the previous good row ({prev}; at most {MAX_GAP_S} s)",
            t - prev
        ))
    } else {
        None
    }
}

/// The names of the flags in `flags` that make a sample unusable, lower case (the crate's
/// names: `density_out_of_range`, ...).
pub fn unusable_flags(flags: InputFlags) -> Vec<String> {
    let kept = InputFlags::DT_INVALID
        | InputFlags::HOLDING_LAST_LEVEL
        | InputFlags::WARMING_UP
        | InputFlags::CT_OUTSIDE_TABLES
        | InputFlags::MODEL_INPUT_CLAMPED;
    (flags & !kept).iter_names().map(|(n, _)| n.to_ascii_lowercase()).collect()
}

/// Each unusable input of a sample with its value and accepted range, `; `-separated.
pub fn unusable_reason(x: &Inputs, flags: InputFlags, nominal_rotor_speed_rad_s: f32) -> String {
    let mut why = Vec::new();
    let speed = input_range::SPEED_MAX_M_S;
    let mut value = |flag_nf: InputFlags, flag_range: InputFlags, name: &str, v: f32, lo: f32, hi: f32, unit: &str| {
        if flags.contains(flag_nf) {
            why.push(format!("{name} = {v} is not finite"));
        } else if flags.contains(flag_range) {
            let u = if unit.is_empty() { String::new() } else { format!(" {unit}") };
            why.push(format!("{name} = {}{u} is outside {} to {}{u}", compact(v), compact(lo), compact(hi)));
        }
    };
    value(InputFlags::VX_NOT_FINITE, InputFlags::VX_OUT_OF_RANGE, "vx_m_s", x.vx_m_s, -speed, speed, "m/s");
    value(InputFlags::VZ_NOT_FINITE, InputFlags::VZ_OUT_OF_RANGE, "vz_m_s", x.vz_m_s, -speed, speed, "m/s");
    match x.thrust {
        Thrust::Newtons(t) => {
            let (lo, hi) = input_range::THRUST_N;
            value(InputFlags::THRUST_NOT_FINITE, InputFlags::THRUST_OUT_OF_RANGE, "thrust_n", t, lo, hi, "N")
        }
        Thrust::Weight { mass_kg, load_factor } => {
            let ((m0, m1), (n0, n1)) = (input_range::MASS_KG, input_range::LOAD_FACTOR);
            let bad = |v: f32, lo: f32, hi: f32| !(v.is_finite() && v >= lo && v <= hi);
            if bad(mass_kg, m0, m1) {
                value(InputFlags::THRUST_NOT_FINITE, InputFlags::THRUST_OUT_OF_RANGE, "mass_kg", mass_kg, m0, m1, "kg");
            }
            if bad(load_factor, n0, n1) {
                let f = (InputFlags::THRUST_NOT_FINITE, InputFlags::THRUST_OUT_OF_RANGE);
                value(f.0, f.1, "load_factor", load_factor, n0, n1, "");
            }
        }
        Thrust::Unknown => {}
    }
    let (d0, d1) = input_range::DENSITY_KG_M3;
    let density = x.density_kg_m3;
    value(InputFlags::DENSITY_NOT_FINITE, InputFlags::DENSITY_OUT_OF_RANGE, "density_kg_m3", density, d0, d1, "kg/m3");
    let (f0, f1) = input_range::ROTOR_SPEED_FRACTION;
    let (w0, w1) = (f0 * nominal_rotor_speed_rad_s, f1 * nominal_rotor_speed_rad_s);
    let omega = x.rotor_speed_rad_s;
    let f = (InputFlags::ROTOR_SPEED_NOT_FINITE, InputFlags::ROTOR_SPEED_OUT_OF_RANGE);
    value(f.0, f.1, "rotor_speed_rad_s", omega, w0, w1, "rad/s");
    if flags.contains(InputFlags::THRUST_SOURCE_INVALID) {
        why.push("the thrust source is neither measured (1) nor the weight (2)".into());
    }
    if flags.contains(InputFlags::TABLES_CORRUPTED) {
        why.push("the boundary tables no longer match their CRC-32".into());
    }
    why.join("; ")
}

/// A number as a reader wants it: plain in the usual range, in exponent form when very large
/// or very small.
fn compact(v: f32) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}
