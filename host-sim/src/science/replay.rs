//! `host-sim replay`: streams a recorded or synthetic descent profile through the monitor,
//! one output row per sample, in constant memory, by the ground library's replay rules
//! ([`vrs_ground::replay`]): every sample goes to the monitor as firmware would receive it (an
//! unusable one is flagged and listed, its row written), rows that are not samples (a field
//! that is not a number, a bad time) are listed with their line and reason and skipped.
//!
//! Input columns (by header name): `time_s`, `vx_m_s`, `vz_m_s` required; `thrust_n`, or
//! `mass_kg` with an optional `load_factor`; `density_kg_m3`; `rotor_speed_rad_s` — optional,
//! missing ones come from the rotor preset. The reading is [`crate::table`]'s: strict. Output
//! columns: `line`, `time_s`, then the monitor's one schema ([`vrs_monitor::schema::OUTPUTS`]).
//! Exit status: 0 all rows good; 3 some rows rejected or samples unusable; 1 the file could not
//! be read at all or has no data rows; 2 bad command-line arguments.

use crate::lines::quote;
use crate::presets::{self, RotorPreset};
use crate::table::{self, BadRow, Column, Header, Item, Reason, Rejections, Schema, Table};
use clap::Args as ClapArgs;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use vrs_ground::replay::{Replay, Sample, Sink, Summary, Unusable};
use vrs_monitor::monitor::{Inputs, Outputs, Thrust};
use vrs_monitor::schema::{Value, OUTPUTS};

#[derive(ClapArgs, Debug)]
#[command(after_long_help = REPLAY_HELP)]
pub struct Args {
    /// Input CSV (see below for the columns; `-`: standard input).
    pub file: PathBuf,
    /// Rotor: dauphin, castles-gray, a rotor TOML file, or a JSBSim FGRotor or aircraft file (.xml).
    #[arg(long, default_value = "dauphin")]
    pub rotor: String,
    /// Inflow model: mt, augmented, rvm (= rvm-calibrated), rvm-paper, rvm-calibrated, rvm:FILE.toml, johnson2005, leishman, young, johnson1980 (leishman is refused: heave-unstable at hover).
    #[arg(long, default_value = "rvm-calibrated")]
    pub model: String,
    /// Boundary tables to use, a file `host-sim boundary --emit rust|c` wrote (the firmware's
    /// own, so the replay is that firmware's bit for bit); its envelope is the one the file
    /// records unless --mass-kg ... give one. The RVM only, with the tables' constants.
    #[arg(long)]
    pub tables: Option<PathBuf>,
    /// Operating envelope of the monitor: mass range, kg, LO,HI (0.1 to 1e5; default: the
    /// Dauphin's 2000,5500 scaled to the rotor preset's nominal mass). The tables are computed
    /// for it (or, with --tables, must cover it).
    #[arg(long, value_parser = crate::flags::pair_in_range(0.1, 1.0e5, true))]
    pub mass_kg: Option<(f32, f32)>,
    /// Envelope: air density range, kg/m³, LO,HI (0.3 to 1.5; default 0.7,1.4).
    #[arg(long, value_parser = crate::flags::pair_in_range(0.3, 1.5, true))]
    pub density_kg_m3: Option<(f32, f32)>,
    /// Envelope: load factor range, LO,HI (0.2 to 4; default 0.8,1.5).
    #[arg(long, value_parser = crate::flags::pair_in_range(0.2, 4.0, true))]
    pub load_factor: Option<(f32, f32)>,
    /// Envelope: rotor speed range as a fraction of the nominal, LO,HI (0.3 to 2; default
    /// 0.95,1.05).
    #[arg(long, value_parser = crate::flags::pair_in_range(0.3, 2.0, true))]
    pub rotor_speed_fraction: Option<(f32, f32)>,
    /// Output CSV, one row per processed sample (`-`: standard output, the summary then on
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
    /// Rejected rows and unusable samples listed on standard error (0 to 1e9); the rest are
    /// counted by reason.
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
  vx_m_s             required; in-plane airspeed, accepted |vx| <= 150 m/s
  vz_m_s             required; axial airspeed (positive up), accepted |vz| <= 150 m/s
  thrust_n           optional; the measured thrust, accepted 1e-3 to 1e7 N
  mass_kg            optional; 0.1 to 1e5 kg (the thrust is then the weight; default: the
                     rotor preset's mass)
  load_factor        optional; 0.2 to 4 (default 1)
  density_kg_m3      optional; 0.3 to 1.5 (else the rotor preset's)
  rotor_speed_rad_s  optional; 0.3 to 2 x nominal (else nominal); alias: rotor_rad_s
The names are those of the monitor's one schema (vrs_monitor::schema, the C ABI's VrsInputs;
the thrust source is the column given: thrust_n measured, mass_kg/load_factor the weight). A
column not listed here, a column given twice, or thrust_n beside mass_kg/load_factor is an
error naming it (skip columns with --ignore-columns). Every row must have the header's number
of fields.
Every sample goes to the monitor as firmware would receive it: a value outside its accepted
range, NaN or inf (a measured thrust of 0 included) is flagged by the monitor (input_flags),
its row is written, and it is listed on stderr as FILE:LINE: unusable: REASON. A row that is
not a sample (an empty field, text that is not a number, a wrong field count) is listed as
FILE:LINE: rejected: REASON and skipped. Listings: the first --list-rejected of them, then a
count by reason. A row that jumps in time is held one row: a glitch if the next row follows
the previous good row (rejected), a clock jump if it follows the held row (a new time segment
with a fresh monitor, listed in the summary).
Output columns (-o): line, time_s, then the schema's outputs: level, raw_level (codes: 0 clear,
1 caution, 2 warning, 3 invalid), input_flags, eta, mu_bar, v_h_m_s, ct, vz_rate_m_s2,
time_to_warning_s, then per threshold (warning, caution) nu_*, eta_plus_nu_*,
one_plus_nu_eta_*, z_w_*_per_s, descent_margin_*_m_s, forward_speed_to_exit_*_m_s, status_*,
inside_*, and johnson_2005_inside. No value is NaN; flags are their bits in decimal (the C
header's VRS_INPUT_ and VRS_STATUS_ constants).
Exit status: 0 every row good; 3 some rows rejected or samples unusable; 1 the input could not
be read or has no data rows (nothing written); 2 bad command-line arguments.";

/// The replay format's columns, in [`Columns`] order: the schema's input names;
/// `rotor_rad_s` is accepted for `rotor_speed_rad_s`.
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

/// A field as a number (NaN and infinities included: the monitor flags them).
fn field(rec: &csv::StringRecord, i: usize, name: &str) -> Result<f32, Bad> {
    let s = rec.get(i).unwrap_or("").trim();
    if s.is_empty() {
        return Err((Reason::EmptyField, format!("field `{name}` is empty")));
    }
    s.parse().map_err(|_| (Reason::NotANumber, format!("field `{name}` = `{}` is not a number", quote(s))))
}

/// Parses one row into a sample (its values as recorded), or says why it is not one.
fn parse_row(line: u64, rec: &csv::StringRecord, c: &Columns, rotor: &RotorPreset) -> Result<Sample, Bad> {
    let ts = rec.get(c.time).unwrap_or("").trim();
    if ts.is_empty() {
        return Err((Reason::EmptyField, "field `time_s` is empty".into()));
    }
    let time_s = ts
        .parse::<f64>()
        .map_err(|_| (Reason::NotANumber, format!("field `time_s` = `{}` is not a number", quote(ts))))?;
    let load_factor = match c.load {
        Some(j) => field(rec, j, "load_factor")?,
        None => 1.0,
    };
    let thrust = match (c.thrust, c.mass) {
        (Some(i), _) => Thrust::Newtons(field(rec, i, "thrust_n")?),
        (None, Some(i)) => Thrust::Weight { mass_kg: field(rec, i, "mass_kg")?, load_factor },
        (None, None) => Thrust::Weight { mass_kg: rotor.mass_kg, load_factor },
    };
    let inputs = Inputs {
        vx_m_s: field(rec, c.vx, "vx_m_s")?,
        vz_m_s: field(rec, c.vz, "vz_m_s")?,
        thrust,
        density_kg_m3: match c.density {
            Some(i) => field(rec, i, "density_kg_m3")?,
            None => rotor.density_kg_m3,
        },
        rotor_speed_rad_s: match c.rotor {
            Some(i) => field(rec, i, "rotor_speed_rad_s")?,
            None => rotor.rotor.rotor_speed_rad_s,
        },
    };
    Ok(Sample { line, time_s, inputs })
}

/// The output CSV header: `line`, `time_s`, then the schema's outputs.
pub fn output_header() -> Vec<&'static str> {
    ["line", "time_s"].into_iter().chain(OUTPUTS.iter().map(|f| f.name)).collect()
}

/// One value as the CSV writes it: a level's code, a single in its shortest round-trip form
/// (`NaN` for no value), 0 or 1, flag bits in decimal.
pub fn csv_value(v: Value) -> String {
    match v {
        Value::Level(c) => c.to_string(),
        Value::Real(x) => x.to_string(),
        Value::Bool(b) => u8::from(b).to_string(),
        Value::Flags(f) => f.to_string(),
    }
}

fn output_row(line: u64, time: f64, o: &Outputs) -> Vec<String> {
    [line.to_string(), time.to_string()].into_iter().chain(o.values().into_iter().map(csv_value)).collect()
}

/// Where the CLI's replay writes: the CSV rows, and the listing on stderr.
struct CliSink<'a> {
    writer: Option<csv::Writer<&'a mut dyn Write>>,
    listing: Rejections,
    unusable_listed: u64,
    limit: u64,
    name: String,
    progress: &'a ProgressBar,
}

impl Sink for CliSink<'_> {
    fn row(&mut self, line: u64, time_s: f64, o: &Outputs) -> Result<(), String> {
        match self.writer.as_mut() {
            Some(w) => w.write_record(output_row(line, time_s, o)).map_err(|e| e.to_string()),
            None => Ok(()),
        }
    }
    fn rejected(&mut self, row: &BadRow) {
        if let Some(l) = self.listing.add(row) {
            self.progress.suspend(|| eprintln!("{l}"));
        }
    }
    fn unusable(&mut self, row: &Unusable) {
        if self.unusable_listed < self.limit {
            self.unusable_listed += 1;
            let line = format!("{}:{}: unusable: {} ({})", self.name, row.line, row.reason, row.flags.join("|"));
            self.progress.suspend(|| eprintln!("{line}"));
        }
    }
}

/// Replays the table read from `input` (named `name`) through `replay`, the rows to `out`.
/// Constant memory: one physical line at a time (LF, CRLF or CR endings; numbered as an editor
/// numbers them); rows beyond [`vrs_ground::replay::ROWS_KEPT`] are counted, not kept.
fn replay_file(
    input: impl BufRead,
    name: &str,
    rotor: &RotorPreset,
    mut replay: Replay,
    ignore: &[String],
    sink: &mut CliSink<'_>,
) -> Result<Summary, String> {
    let mut table = Table::new(input, &SCHEMA, ignore).map_err(|e| format!("{name}: {e}"))?;
    let cols = Columns::new(&table.header).map_err(|e| format!("{name}: line {} (header): {e}", table.header_line))?;
    {
        let s = replay.summary_mut();
        s.file = name.to_string();
        s.aliases_used = table.header.aliases_used.clone();
        s.ignored_columns = ignore.to_vec();
    }
    if let Some(w) = sink.writer.as_mut() {
        w.write_record(output_header()).map_err(|e| e.to_string())?;
    }
    let read_err = |e: std::io::Error| format!("cannot read {name}: {e}");
    let mut rows = 0u64;
    loop {
        let parsed = match table.next_item().map_err(read_err)? {
            None => break,
            Some(Item::Bad(b)) => Err(b),
            Some(Item::Row(line, rec)) => parse_row(line, rec, &cols, rotor).map_err(|(k, r)| BadRow::new(line, k, r)),
        };
        rows += 1;
        if rows.is_multiple_of(4096) {
            sink.progress.set_position(table.bytes);
        }
        match parsed {
            Ok(sample) => replay.sample(sample, sink)?,
            Err(bad) => replay.reject(bad, sink),
        }
    }
    let mut s = replay.finish(sink);
    if let Some(w) = sink.writer.as_mut() {
        w.flush().map_err(|e| e.to_string())?;
    }
    if s.rows_read == 0 {
        return Err(format!("{name}: no data rows after the header"));
    }
    s.blank_lines = table.blank_lines;
    s.comment_lines = table.comment_lines;
    Ok(s)
}

/// The monitor a replay's flags ask for (rotor, model, filter, envelope, tables).
pub fn monitor_for(a: &Args, rotor: &RotorPreset) -> Result<vrs_monitor::Monitor<'static>, String> {
    let tables = match &a.tables {
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            Some(vrs_ground::tables::read(&p.display().to_string(), &text)?)
        }
        None => None,
    };
    let given =
        a.mass_kg.is_some() || a.density_kg_m3.is_some() || a.load_factor.is_some() || a.rotor_speed_fraction.is_some();
    let envelope = given.then(|| {
        vrs_ground::tables::envelope(rotor, a.mass_kg, a.density_kg_m3, a.load_factor, a.rotor_speed_fraction)
    });
    let options = vrs_ground::monitors::Options { velocity_filter_s: a.velocity_filter_s, envelope, tables };
    vrs_ground::monitors::for_options(rotor, &a.model, &options)
}

/// Runs the command; returns the exit code.
pub fn run(a: &Args) -> Result<u8, String> {
    let to_stdout = a.output.as_deref() == Some(Path::new("-"));
    if to_stdout && a.json {
        eprintln!("error: -o - and --json both write standard output: write the rows to a file, or drop --json");
        return Ok(2);
    }
    let rotor = presets::rotor(&a.rotor)?;
    let monitor = monitor_for(a, &rotor)?;
    let cannot_warn =
        crate::monitors::cannot_warn(&monitor, &rotor.monitor_config(vrs_monitor::RvmConstants::CALIBRATED));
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
    let (mut s, listing, unusable_listed) = {
        let mut sink = CliSink {
            writer: out.map(csv::Writer::from_writer),
            listing: Rejections::new(&name, a.list_rejected),
            unusable_listed: 0,
            limit: a.list_rejected,
            name: name.clone(),
            progress: &progress,
        };
        let replay = Replay::new(monitor, rotor.rotor.rotor_speed_rad_s, a.descent_threshold_m_s);
        let s = replay_file(input, &name, &rotor, replay, &a.ignore_columns, &mut sink)?;
        let CliSink { listing, unusable_listed, .. } = sink;
        (s, listing, unusable_listed)
    };
    progress.finish_and_clear();
    for l in listing.finish() {
        eprintln!("{l}");
    }
    if s.samples_unusable > unusable_listed {
        let by: Vec<String> = s.unusable_by_flag.iter().map(|(k, n)| format!("{n} {k}")).collect();
        eprintln!(
            "{name}: {} more unusable samples not listed ({} in all: {})",
            s.samples_unusable - unusable_listed,
            s.samples_unusable,
            by.join(", ")
        );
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
    Ok(if s.has_bad_rows() { 3 } else { 0 })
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
    if s.samples_unusable > 0 {
        let by: Vec<String> = s.unusable_by_flag.iter().map(|(k, n)| format!("{n} {k}")).collect();
        let _ = writeln!(
            o,
            "  unusable samples (processed, flagged by the monitor): {} ({})",
            s.samples_unusable,
            by.join(", ")
        );
    }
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
        "  second criterion: inside Johnson 2005's zero-damping region {:.1} s ({:.1} s of it with a \
         caution or warning shown, {:.1} s without); caution or warning outside it {:.1} s",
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
