//! `host-sim replay`: streams a recorded or synthetic descent profile through the monitor,
//! one output row per good input row, in constant memory. Bad rows are reported with their
//! line and reason and skipped; every good row is processed.
//!
//! Input columns (by header name): `time_s`, `vx_m_s`, `vz_m_s` required; `thrust_n`, or
//! `mass_kg` with an optional `load_factor`; `density_kg_m3`; `rotor_speed_rad_s` — optional,
//! missing ones come from the rotor preset. The reading is [`crate::table`]'s: strict. Exit
//! status: 0 all rows good, 3 some rows rejected, 1 the file could not be read at all or has no
//! data rows.

use crate::lines::quote;
use crate::presets::{self, RotorPreset};
use crate::table::{self, BadRow, Column, Header, Item, Reason, Rejections, Schema, Table};
use clap::Args as ClapArgs;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use vrs_monitor::monitor::{AlertLevel, Inputs, Monitor, Outputs, Thrust};
use vrs_monitor::Status;

#[derive(ClapArgs, Debug)]
#[command(after_long_help = REPLAY_HELP)]
pub struct Args {
    /// Input CSV (see below for the columns; `-`: standard input).
    pub file: PathBuf,
    /// Rotor: dauphin, castles-gray, or a rotor TOML file.
    #[arg(long, default_value = "dauphin")]
    pub rotor: String,
    /// Inflow model: mt, augmented, rvm (= rvm-calibrated), rvm-paper, rvm-calibrated, rvm:FILE.toml, johnson2005, leishman, young, johnson1980 (leishman is refused: heave-unstable at hover).
    #[arg(long, default_value = "rvm-calibrated")]
    pub model: String,
    /// Output CSV, one row per good input row (`-`: standard output, the summary then on
    /// standard error).
    #[arg(short = 'o', long)]
    pub output: Option<PathBuf>,
    /// Descent rate whose first exceedance ends the warning lead time, m/s (0 to 150).
    #[arg(long, default_value_t = 10.0, value_parser = crate::flags::in_range(0.0f32, 150.0))]
    pub descent_threshold_m_s: f32,
    /// Time constant of the monitor's low-pass filter on V_x and V_z, s (0 to 5; 0: none;
    /// the default is the product's, `MonitorConfig::DAUPHIN`).
    #[arg(long, default_value_t = vrs_monitor::MonitorConfig::DAUPHIN.velocity_filter_s, value_parser = crate::flags::in_range(0.0f32, 5.0))]
    pub velocity_filter_s: f32,
    /// Columns of the input to skip, comma-separated (any other unknown column is an error).
    #[arg(long, value_delimiter = ',')]
    pub ignore_columns: Vec<String>,
    /// Rejected rows listed on standard error (0 to 1e9); the rest are counted by reason.
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u64).range(0..=1_000_000_000))]
    pub list_rejected: u64,
    /// Machine-readable summary on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `replay --help`: columns, ranges, rules and exit codes.
const REPLAY_HELP: &str = "\
Input columns, by header name (any order; LF, CRLF or CR line endings; `,` between fields, `.`
as the decimal mark, no quoting; lines starting with `#` are comments):
  time_s             required; increasing by at most 10 s per row; |time_s| <= 1e7
  vx_m_s             required; in-plane airspeed, |vx| <= 150 m/s
  vz_m_s             required; axial airspeed (positive up), |vz| <= 150 m/s
  thrust_n           optional; 1e-3 to 1e7 N (else mass_kg x g x load_factor)
  mass_kg            optional; 0.1 to 1e5 kg (else the rotor preset's mass)
  load_factor        optional; 0.2 to 4 (default 1)
  density_kg_m3      optional; 0.3 to 1.5 (else the rotor preset's)
  rotor_speed_rad_s  optional; 0.3 to 2 x nominal (else nominal); alias: rotor_rad_s
The names are those of the crate's Inputs and the C ABI's VrsInputs. A column not listed here,
a column given twice, or thrust_n beside mass_kg/load_factor is an error naming it (skip
columns with --ignore-columns). Every row must have the header's number of fields.
Bad rows are listed on stderr as FILE:LINE: rejected: REASON (physical line numbers; the first
--list-rejected of them, then a count by reason) and skipped; every good row is processed. A
row that jumps in time is held one row: a glitch if the next row follows the previous good row
(rejected), a clock jump if it follows the held row (a new time segment with a fresh monitor,
listed in the summary).
Output columns (-o): line, time_s, level, raw_level, eta, mu_bar, v_h_m_s, nu_2, nu_3,
  z_w_2_per_s, z_w_3_per_s, eta_plus_nu_2, descent_margin_caution_m_s,
  descent_margin_warning_m_s, forward_speed_to_clear_m_s, time_to_warning_s, flags.
Exit status: 0 every row good; 3 some rows rejected; 1 the input could not be read or has no
data rows (nothing written); 2 bad command-line arguments.";

/// Bad rows kept in the JSON summary (all are counted, by reason).
pub const BAD_ROWS_KEPT: usize = 10_000;

/// The replay format's columns, in [`Columns`] order: the names of [`Inputs`] (and of the C
/// ABI's `VrsInputs`); `rotor_rad_s` is accepted for `rotor_speed_rad_s`.
pub const SCHEMA: Schema = Schema {
    what: "replay",
    columns: &[
        Column { name: "time_s", aliases: &[], required: true },
        Column { name: "vx_m_s", aliases: &[], required: true },
        Column { name: "vz_m_s", aliases: &[], required: true },
        Column { name: "thrust_n", aliases: &[], required: false },
        Column { name: "mass_kg", aliases: &[], required: false },
        Column { name: "load_factor", aliases: &[], required: false },
        Column { name: "density_kg_m3", aliases: &[], required: false },
        Column { name: "rotor_speed_rad_s", aliases: &["rotor_rad_s"], required: false },
    ],
};

/// A jump of the recording's clock: a new time segment from `line`.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct ClockJump {
    pub line: u64,
    pub time_s: f64,
    /// Time of the previous good row, s.
    pub after_s: f64,
}

/// What a replay found.
#[derive(Serialize, Debug, Default)]
pub struct Summary {
    pub file: String,
    /// Set when the monitor has no region to alert in (its model's heave-stability regions are
    /// empty over the C_T range): "never" then says nothing about the descent.
    pub monitor_cannot_warn: Option<String>,
    /// Header names read as another column's (`alias → name`).
    pub aliases_used: Vec<String>,
    /// Columns skipped at the user's request (--ignore-columns).
    pub ignored_columns: Vec<String>,
    pub rows_read: u64,
    pub rows_processed: u64,
    pub rows_rejected: u64,
    /// Rejected rows by reason.
    pub rejected_by_reason: std::collections::BTreeMap<&'static str, u64>,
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
    /// The first [`BAD_ROWS_KEPT`] rejected rows.
    pub bad_rows: Vec<BadRow>,
    pub bad_rows_truncated: bool,
    /// Time segments: 1, plus one for each jump of the recording's clock (see [`replay`]).
    pub time_segments: u64,
    pub clock_jumps: Vec<ClockJump>,
}

/// Field indices of an input file.
struct Columns {
    time: usize,
    vx: usize,
    vz: usize,
    thrust: Option<usize>,
    mass: Option<usize>,
    load: Option<usize>,
    density: Option<usize>,
    rotor: Option<usize>,
}

impl Columns {
    fn new(h: &Header) -> Result<Columns, String> {
        let (thrust, mass, load) = (h.get(3), h.get(4), h.get(5));
        if thrust.is_some() && (mass.is_some() || load.is_some()) {
            return Err("both thrust_n and mass_kg/load_factor: the thrust is either measured \
                        or the weight; give one (skip the other with --ignore-columns)"
                .into());
        }
        // The required columns are there: the header was checked against SCHEMA.
        Ok(Columns {
            time: h.get(0).unwrap_or(0),
            vx: h.get(1).unwrap_or(0),
            vz: h.get(2).unwrap_or(0),
            thrust,
            mass,
            load,
            density: h.get(6),
            rotor: h.get(7),
        })
    }
}

type Bad = (Reason, String);

fn field(rec: &csv::StringRecord, i: usize, name: &str) -> Result<f32, Bad> {
    let s = rec.get(i).unwrap_or("").trim();
    if s.is_empty() {
        return Err((Reason::EmptyField, format!("field `{name}` is empty")));
    }
    let v: f32 =
        s.parse().map_err(|_| (Reason::NotANumber, format!("field `{name}` = `{}` is not a number", quote(s))))?;
    if !v.is_finite() {
        let why = if s.to_ascii_lowercase().contains("inf") || s.to_ascii_lowercase().contains("nan") {
            "is not finite"
        } else {
            "overflows single precision"
        };
        return Err((Reason::NotFinite, format!("field `{name}` = `{}` {why}", quote(s))));
    }
    Ok(v)
}

fn range(name: &str, v: f32, lo: f32, hi: f32, unit: &str) -> Result<f32, Bad> {
    if v >= lo && v <= hi {
        Ok(v)
    } else {
        let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        Err((Reason::OutOfRange, format!("{name} = {}{unit} is implausible (accepted {lo} to {hi}{unit})", compact(v))))
    }
}

/// A number as a reader wants it: plain in the usual range, in exponent form when very large
/// or very small (not 31 digits for 1e30).
fn compact(v: f32) -> String {
    if v != 0.0 && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Parses one row into (time, inputs), with the reason when it is bad.
fn parse_row(rec: &csv::StringRecord, c: &Columns, rotor: &RotorPreset) -> Result<(f64, Inputs), Bad> {
    let ts = rec.get(c.time).unwrap_or("").trim();
    if ts.is_empty() {
        return Err((Reason::EmptyField, "field `time_s` is empty".into()));
    }
    let time = ts
        .parse::<f64>()
        .map_err(|_| (Reason::NotANumber, format!("field `time_s` = `{}` is not a number", quote(ts))))?;
    if !time.is_finite() {
        return Err((Reason::NotFinite, "field `time_s` is not finite".into()));
    }
    if time.abs() > TIME_LIMIT_S {
        return Err((Reason::OutOfRange, format!("time_s = {time:e} s is implausible (accepted ±{TIME_LIMIT_S:e} s)")));
    }
    let vx = range("vx_m_s", field(rec, c.vx, "vx_m_s")?, -150.0, 150.0, "m/s")?;
    let vz = range("vz_m_s", field(rec, c.vz, "vz_m_s")?, -150.0, 150.0, "m/s")?;
    let load_factor = match c.load {
        Some(j) => range("load_factor", field(rec, j, "load_factor")?, 0.2, 4.0, "")?,
        None => 1.0,
    };
    let thrust = match (c.thrust, c.mass) {
        (Some(i), _) => Thrust::Newtons(range("thrust_n", field(rec, i, "thrust_n")?, 1e-3, 1e7, "N")?),
        (None, Some(i)) => {
            Thrust::Weight { mass_kg: range("mass_kg", field(rec, i, "mass_kg")?, 0.1, 1e5, "kg")?, load_factor }
        }
        (None, None) => Thrust::Weight { mass_kg: rotor.mass_kg, load_factor },
    };
    let density_kg_m3 = match c.density {
        Some(i) => range("density_kg_m3", field(rec, i, "density_kg_m3")?, 0.3, 1.5, "kg/m3")?,
        None => rotor.density_kg_m3,
    };
    let nominal = rotor.rotor.rotor_speed_rad_s;
    let rotor_speed_rad_s = match c.rotor {
        Some(i) => {
            range("rotor_speed_rad_s", field(rec, i, "rotor_speed_rad_s")?, 0.3 * nominal, 2.0 * nominal, "rad/s")?
        }
        None => nominal,
    };
    Ok((time, Inputs { vx_m_s: vx, vz_m_s: vz, thrust, density_kg_m3, rotor_speed_rad_s }))
}

/// The output CSV header.
pub const OUTPUT_HEADER: [&str; 18] = [
    "line",
    "time_s",
    "level",
    "raw_level",
    "eta",
    "mu_bar",
    "v_h_m_s",
    "nu_2",
    "nu_3",
    "z_w_2_per_s",
    "z_w_3_per_s",
    "eta_plus_nu_2",
    "descent_margin_caution_m_s",
    "descent_margin_warning_m_s",
    "forward_speed_to_clear_m_s",
    "time_to_warning_s",
    "johnson_2005_inside",
    "flags",
];

/// The input flags, then the model flags of either ring count (`tracking` while the
/// fixed-cost tracker settles, `table_domain_left`, ...), `|`-separated.
fn flag_names(o: &Outputs) -> String {
    let model = o.criteria.warning.status | o.criteria.caution.status;
    // A sample with unusable inputs has no model result: its `input_not_finite` is implied.
    let model = if o.input_flags.is_unusable() { Status::OK } else { model };
    let inputs = o.input_flags.iter_names().map(|(n, _)| n);
    inputs.chain(model.iter_names().map(|(n, _)| n)).map(str::to_ascii_lowercase).collect::<Vec<_>>().join("|")
}

fn opt(v: Option<f32>) -> String {
    v.map(|x| x.to_string()).unwrap_or_default()
}

fn output_row(line: u64, time: f64, o: &Outputs) -> [String; 18] {
    [
        line.to_string(),
        time.to_string(),
        o.level.name().into(),
        o.raw_level.name().into(),
        o.eta.to_string(),
        o.mu_bar.to_string(),
        o.v_h_m_s.to_string(),
        o.criteria.warning.nu.to_string(),
        o.criteria.caution.nu.to_string(),
        o.criteria.warning.z_w_per_s.to_string(),
        o.criteria.caution.z_w_per_s.to_string(),
        o.criteria.warning.eta_plus_nu.to_string(),
        opt(o.criteria.caution.descent_margin_m_s),
        opt(o.criteria.warning.descent_margin_m_s),
        opt(o.criteria.caution.forward_speed_to_exit_m_s),
        opt(o.time_to_warning_s),
        u8::from(o.johnson_2005_inside).to_string(),
        flag_names(o),
    ]
}

/// Longest accepted step between consecutive rows, s (the monitor's longest dt).
pub const MAX_GAP_S: f64 = 10.0;
/// Accepted |time_s|, s (about 115 days).
pub const TIME_LIMIT_S: f64 = 1.0e7;

/// A good row: its line, time and inputs.
struct Row {
    line: u64,
    time: f64,
    inputs: Inputs,
}

/// The replay's running state: the monitor (and a fresh copy for a new time segment), the
/// writer and the summary.
struct Replayer<'w> {
    fresh: Monitor<'static>,
    monitor: Monitor<'static>,
    writer: Option<csv::Writer<&'w mut dyn Write>>,
    on_row: Option<RowSink<'w>>,
    threshold: f32,
    s: Summary,
    last_time: Option<f64>,
}

impl Replayer<'_> {
    /// Runs one good row through the monitor (`restart`: as the first row of a new segment).
    fn process(&mut self, r: &Row, restart: bool) -> Result<(), String> {
        if restart {
            self.monitor = self.fresh.clone();
            self.s.time_segments += 1;
            self.last_time = None;
        }
        let dt = self.last_time.map_or(0.0, |p| r.time - p);
        self.last_time = Some(r.time);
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
        if matches!(o.level, AlertLevel::Caution | AlertLevel::Warning) && s.first_caution_s.is_none() {
            s.first_caution_s = Some(r.time);
            s.first_caution_vz_m_s = Some(r.inputs.vz_m_s);
        }
        if o.level == AlertLevel::Warning && s.first_warning_s.is_none() {
            s.first_warning_s = Some(r.time);
            s.first_warning_vz_m_s = Some(r.inputs.vz_m_s);
        }
        if -r.inputs.vz_m_s > self.threshold && s.threshold_exceeded_s.is_none() {
            s.threshold_exceeded_s = Some(r.time);
        }
        if let Some(w) = self.writer.as_mut() {
            w.write_record(output_row(r.line, r.time, &o)).map_err(|e| e.to_string())?;
        }
        if let Some(f) = self.on_row.as_mut() {
            f(r.line, r.time, &o);
        }
        Ok(())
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

/// Called with each good row's line, time and outputs.
pub type RowSink<'a> = &'a mut dyn FnMut(u64, f64, &Outputs);

/// Where a replay's rows and rejections go.
pub struct Sinks<'a> {
    /// Output rows as CSV (none: not written).
    pub out: Option<&'a mut dyn Write>,
    /// Called with each good row's line, time and outputs, in order (the Python package's
    /// arrays).
    pub on_row: Option<RowSink<'a>>,
    /// Called with each rejected row.
    pub on_bad: &'a mut dyn FnMut(&BadRow),
    pub progress: &'a ProgressBar,
}

/// Replays the table read from `input` (named `name`) through `monitor`. Constant memory: one
/// physical line at a time (LF, CRLF or CR endings; numbered as an editor numbers them); bad
/// rows beyond [`BAD_ROWS_KEPT`] are counted, not kept.
///
/// Time rule: a row must come later than the previous good row by at most [`MAX_GAP_S`]. A
/// row that does not is held back one row: if the next row follows the previous good row, the
/// held row was a glitch and is rejected; if the next row follows the held row, the recording
/// jumped, and the held row starts a new time segment (a fresh monitor: no hysteresis or
/// filter state carries over the gap).
pub fn replay(
    input: impl BufRead,
    name: &str,
    rotor: &RotorPreset,
    monitor: Monitor<'static>,
    threshold: f32,
    ignore: &[String],
    sinks: Sinks<'_>,
) -> Result<Summary, String> {
    let Sinks { out, on_row, on_bad, progress } = sinks;
    let mut table = Table::new(input, &SCHEMA, ignore).map_err(|e| format!("{name}: {e}"))?;
    let cols = Columns::new(&table.header).map_err(|e| format!("{name}: line {} (header): {e}", table.header_line))?;
    let mut r = Replayer {
        fresh: monitor.clone(),
        monitor,
        writer: out.map(csv::Writer::from_writer),
        on_row,
        threshold,
        s: Summary {
            file: name.to_string(),
            descent_threshold_m_s: threshold,
            time_segments: 1,
            aliases_used: table.header.aliases_used.clone(),
            ignored_columns: ignore.to_vec(),
            ..Summary::default()
        },
        last_time: None,
    };
    if let Some(w) = r.writer.as_mut() {
        w.write_record(OUTPUT_HEADER).map_err(|e| e.to_string())?;
    }
    let mut held: Option<Row> = None;
    let read_err = |e: std::io::Error| format!("cannot read {name}: {e}");
    loop {
        let (line, parsed) = match table.next_item().map_err(read_err)? {
            None => break,
            Some(Item::Bad(b)) => (b.line, Err((b.kind, b.reason))),
            Some(Item::Row(line, rec)) => (line, parse_row(rec, &cols, rotor)),
        };
        r.s.rows_read += 1;
        if r.s.rows_read.is_multiple_of(4096) {
            progress.set_position(table.bytes);
        }
        let row = match parsed {
            Ok((time, inputs)) => Row { line, time, inputs },
            Err((kind, reason)) => {
                reject(&mut r.s, on_bad, BadRow::new(line, kind, reason));
                continue;
            }
        };
        let Some(prev) = r.last_time else {
            r.process(&row, false)?;
            continue;
        };
        match time_step_fault(row.time, prev) {
            None => {
                if let Some(h) = held.take() {
                    let reason = time_step_fault(h.time, prev).unwrap_or_default();
                    reject(&mut r.s, on_bad, BadRow::new(h.line, Reason::Time, reason));
                }
                r.process(&row, false)?;
            }
            Some(_) => match held.take() {
                Some(h) if time_step_fault(row.time, h.time).is_none() => {
                    r.s.clock_jumps.push(ClockJump { line: h.line, time_s: h.time, after_s: prev });
                    r.process(&h, true)?;
                    r.process(&row, false)?;
                }
                Some(h) => {
                    let reason = time_step_fault(h.time, prev).unwrap_or_default();
                    reject(&mut r.s, on_bad, BadRow::new(h.line, Reason::Time, reason));
                    held = Some(row);
                }
                None => held = Some(row),
            },
        }
    }
    if let (Some(h), Some(prev)) = (held.take(), r.last_time) {
        let reason = format!(
            "{} (the last row: no later row confirms a jump)",
            time_step_fault(h.time, prev).unwrap_or_default()
        );
        reject(&mut r.s, on_bad, BadRow::new(h.line, Reason::Time, reason));
    }
    if let Some(w) = r.writer.as_mut() {
        w.flush().map_err(|e| e.to_string())?;
    }
    if r.s.rows_read == 0 {
        return Err(format!("{name}: no data rows after the header"));
    }
    let mut s = r.s;
    s.blank_lines = table.blank_lines;
    s.comment_lines = table.comment_lines;
    s.warning_lead_s = match (s.first_warning_s, s.threshold_exceeded_s) {
        (Some(w), Some(t)) => Some(t - w),
        _ => None,
    };
    Ok(s)
}

fn reject(s: &mut Summary, on_bad: &mut dyn FnMut(&BadRow), b: BadRow) {
    s.rows_rejected += 1;
    *s.rejected_by_reason.entry(b.kind.name()).or_default() += 1;
    on_bad(&b);
    if s.bad_rows.len() < BAD_ROWS_KEPT {
        s.bad_rows.push(b);
    } else {
        s.bad_rows_truncated = true;
    }
}

/// The monitor a replay runs: `model` (a model name, `crate::model_spec`) on `rotor`, with the
/// product's configuration but the velocity filter's time constant (s).
pub fn monitor(rotor: &RotorPreset, model: &str, velocity_filter_s: f32) -> Result<Monitor<'static>, String> {
    let spec = crate::model_spec::ModelSpec::parse(model)?;
    let edit = |c| vrs_monitor::MonitorConfig { velocity_filter_s, ..c };
    crate::monitors::for_model_with(rotor, &spec.model, edit)
}

/// Runs the command; returns the exit code.
pub fn run(a: &Args) -> Result<u8, String> {
    let rotor = presets::rotor(&a.rotor)?;
    let monitor = monitor(&rotor, &a.model, a.velocity_filter_s)?;
    let cannot_warn =
        crate::monitors::cannot_warn(&monitor, &rotor.monitor_config(vrs_monitor::RvmConstants::CALIBRATED));
    let to_stdout = a.output.as_deref() == Some(Path::new("-"));
    if to_stdout && a.json {
        return Err("-o - and --json both write standard output: write the rows to a file, or drop --json".into());
    }
    let from_stdin = a.file == Path::new("-");
    let size = if from_stdin { 0 } else { std::fs::metadata(&a.file).map(|m| m.len()).unwrap_or(0) };
    let progress = if from_stdin || to_stdout { ProgressBar::hidden() } else { ProgressBar::new(size) };
    progress.set_style(
        ProgressStyle::with_template("{spinner} replay [{bar:40}] {bytes}/{total_bytes} {bytes_per_sec} eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    // The input must open before anything is created, and the output must not be the input;
    // rows go to a temporary file beside the output, renamed over it only at the end.
    let input = table::open(&a.file)?;
    let mut file_out = match &a.output {
        Some(p) if !to_stdout => Some(std::io::BufWriter::with_capacity(1 << 16, OutputFile::create(p, &a.file)?)),
        _ => None,
    };
    let stdout = std::io::stdout();
    let mut stdout_rows = to_stdout.then(|| std::io::BufWriter::with_capacity(1 << 16, stdout.lock()));
    let out: Option<&mut dyn Write> = match (&mut file_out, &mut stdout_rows) {
        (Some(w), _) => Some(w),
        (None, Some(w)) => Some(w),
        (None, None) => None,
    };
    let name = table::display(&a.file);
    let mut listing = Rejections::new(&name, a.list_rejected);
    let mut on_bad = |b: &BadRow| {
        if let Some(l) = listing.add(b) {
            progress.suspend(|| eprintln!("{l}"));
        }
    };
    let sinks = Sinks { out, on_row: None, on_bad: &mut on_bad, progress: &progress };
    let mut s = replay(input, &name, &rotor, monitor, a.descent_threshold_m_s, &a.ignore_columns, sinks)?;
    progress.finish_and_clear();
    for l in listing.finish() {
        eprintln!("{l}");
    }
    if let Some(w) = file_out {
        w.into_inner().map_err(|e| e.to_string())?.persist()?;
    }
    if let Some(mut w) = stdout_rows {
        w.flush().map_err(|e| e.to_string())?;
    }
    s.monitor_cannot_warn = cannot_warn.map(|why| format!("model {}: {why}", a.model));
    if a.json {
        println!("{}", serde_json::to_string_pretty(&s).map_err(|e| e.to_string())?);
    } else if to_stdout {
        eprint!("{}", summary_text(&s));
    } else {
        print!("{}", summary_text(&s));
    }
    Ok(if s.rows_rejected > 0 { 3 } else { 0 })
}

/// An output file written through a temporary file in the same folder and renamed over the
/// destination by [`OutputFile::persist`]; dropped unpersisted (an error), it is removed and
/// the destination is untouched.
pub struct OutputFile {
    tmp: tempfile::NamedTempFile,
    path: PathBuf,
}

impl OutputFile {
    /// Refuses `path` when it is `input` (the same file by any name), else creates the
    /// temporary file.
    pub fn create(path: &Path, input: &Path) -> Result<OutputFile, String> {
        if let (Ok(a), Ok(b)) = (std::fs::canonicalize(path), std::fs::canonicalize(input)) {
            if a == b {
                return Err(format!("the output {} is the input file: refusing to overwrite it", path.display()));
            }
        }
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        let mut builder = tempfile::Builder::new();
        builder.prefix(".host-sim-");
        // The finished file gets the usual permissions of a new file, not a temporary's 0600.
        #[cfg(unix)]
        builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o644));
        let tmp = builder.tempfile_in(dir).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
        Ok(OutputFile { tmp, path: path.to_path_buf() })
    }

    /// Renames the finished file over the destination.
    pub fn persist(self) -> Result<(), String> {
        self.tmp.persist(&self.path).map(|_| ()).map_err(|e| format!("cannot write {}: {e}", self.path.display()))
    }
}

impl Write for OutputFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.tmp.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.tmp.flush()
    }
}

fn t(v: Option<f64>) -> String {
    v.map_or("never".into(), |x| format!("{x:.2} s"))
}

/// The summary as text lines.
pub fn summary_text(s: &Summary) -> String {
    use std::fmt::Write as _;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "replay of {}: {} rows read, {} processed, {} rejected{}",
        s.file,
        s.rows_read,
        s.rows_processed,
        s.rows_rejected,
        if s.rejected_by_reason.is_empty() {
            String::new()
        } else {
            let by: Vec<String> = s.rejected_by_reason.iter().map(|(k, n)| format!("{n} {k}")).collect();
            format!(" ({})", by.join(", "))
        }
    );
    if s.blank_lines + s.comment_lines > 0 {
        let _ = writeln!(o, "  skipped: {} blank lines, {} comment lines", s.blank_lines, s.comment_lines);
    }
    if !s.aliases_used.is_empty() {
        let _ = writeln!(o, "  columns read by their alias: {}", s.aliases_used.join(", "));
    }
    if !s.ignored_columns.is_empty() {
        let _ = writeln!(o, "  columns ignored: {}", s.ignored_columns.join(", "));
    }
    for j in &s.clock_jumps {
        let _ = writeln!(
            o,
            "  clock jump at line {}: time_s {} after {} (a new time segment, a fresh monitor)",
            j.line, j.time_s, j.after_s
        );
    }
    if let Some(why) = &s.monitor_cannot_warn {
        let _ = writeln!(o, "  NOTE: this monitor cannot warn: {why}");
    }
    let _ = writeln!(
        o,
        "  time in level: clear {:.1} s, caution {:.1} s, warning {:.1} s, invalid {:.1} s",
        s.time_clear_s, s.time_caution_s, s.time_warning_s, s.time_invalid_s
    );
    let _ = writeln!(
        o,
        "  second criterion: inside Johnson 2005's zero-damping region {:.1} s ({:.1} s of it with a          caution or warning shown, {:.1} s without); caution or warning outside it {:.1} s",
        s.time_johnson_2005_s,
        s.time_johnson_2005_and_alert_s,
        s.time_johnson_2005_s - s.time_johnson_2005_and_alert_s,
        s.time_alert_only_s
    );
    let at = |v: Option<f32>| v.map_or(String::new(), |v| format!(" (V_z {v:.2} m/s)"));
    let _ = writeln!(
        o,
        "  first caution: {}{}, first warning: {}{}",
        t(s.first_caution_s),
        at(s.first_caution_vz_m_s),
        t(s.first_warning_s),
        at(s.first_warning_vz_m_s)
    );
    let _ = writeln!(
        o,
        "  descent rate first above {} m/s: {}; warning lead time: {}",
        s.descent_threshold_m_s,
        t(s.threshold_exceeded_s),
        t(s.warning_lead_s)
    );
    o
}
