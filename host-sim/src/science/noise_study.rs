//! `host-sim noise-study`: the alert under sensor noise. Each scenario (descents into the VRS
//! at several V_x/V_h, and normal flight that must stay Clear) is flown by the Dauphin monitor
//! (`MonitorConfig::DAUPHIN`, as the firmware configures it) without noise and then with noise
//! added to the measured V_x and V_z — white, or coloured (first-order Gauss–Markov, the
//! correlation time [`CORRELATION_S`]) — at each level and sample rate, over many seeds.
//! Reported per scenario, noise and rate: the delay of the first Caution and of the first
//! Warning against the noise-free run (median and worst over the seeds; "missed" counts runs
//! with none), the chatter of the level shown (changes per minute), and for normal flight the
//! false alerts (a Caution or Warning shown) per hour. Then each flight condition from power-up
//! and after dropouts of the airspeed ([`DROPOUTS_S`]), at σ up to 2 m/s: the runs that show any
//! alert in normal flight, and in a VRS descent the time to the first Warning.

use crate::presets;
use crate::science::profile::{self, Kind};
use clap::Args as ClapArgs;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::PathBuf;
use vrs_monitor::{AlertLevel, Inputs, RvmConstants, Thrust};

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Seeds per scenario, noise and rate (1 to 1000).
    #[arg(long, default_value_t = 50, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub seeds: u32,
    /// Seeds per row from power-up and after dropouts (1 to 5000).
    #[arg(long, default_value_t = START_SEEDS, value_parser = clap::value_parser!(u32).range(1..=5000))]
    pub start_seeds: u32,
    /// Write noise_study.json to this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// Correlation time of the coloured noise, s (a Gauss–Markov error of air data or GPS
/// velocity, which varies over about a second).
pub const CORRELATION_S: f64 = 0.5;
/// Noise levels (standard deviation on each of V_x and V_z), m/s.
pub const LEVELS_M_S: [f64; 2] = [0.5, 1.0];
/// Sample rates, Hz.
pub const RATES_HZ: [f64; 2] = [20.0, 50.0];
/// Seeds per row in the report (FIGURES.md).
pub const REPORT_SEEDS: u32 = 50;
/// Length of each normal-flight run, s.
const NORMAL_S: f64 = 300.0;

/// Noise-free samples (t, V_x, V_z) of a scenario.
type Path = Vec<(f64, f64, f64)>;

/// A scenario: a name, whether it must stay Clear, and its path at a V_h and a rate.
struct Scenario {
    name: &'static str,
    normal: bool,
    path: fn(v_h: f64, rate_hz: f64) -> Path,
}

fn descent(vx_over_vh: f64, v_h: f64, rate_hz: f64) -> Vec<(f64, f64, f64)> {
    let kind = Kind::ConstantVx { vx_over_vh, hold_s: 5.0, ramp_m_s2: 0.3, max_descent_m_s: 25.0 };
    profile::samples(&kind, v_h, rate_hz).collect()
}

fn steady(vx: f64, vz: f64, rate_hz: f64) -> Vec<(f64, f64, f64)> {
    let n = (NORMAL_S * rate_hz).round() as usize;
    (0..n).map(|k| (k as f64 / rate_hz, vx, vz)).collect()
}

/// A segmented approach from 30 m/s: `steep_deg` for `steep_s`, then `shallow_deg` while
/// decelerating at `decel_m_s2` to hover.
fn approach(
    steep_deg: f64,
    steep_s: f64,
    shallow_deg: f64,
    decel_m_s2: f64,
    v_h: f64,
    rate_hz: f64,
) -> Vec<(f64, f64, f64)> {
    let kind = Kind::SegmentedApproach { speed_m_s: 30.0, steep_deg, steep_s, shallow_deg, decel_m_s2 };
    profile::samples(&kind, v_h, rate_hz).collect()
}

const SCENARIOS: [Scenario; 8] = [
    Scenario { name: "descent, V_x/V_h 0", normal: false, path: |v, r| descent(0.0, v, r) },
    Scenario { name: "descent, V_x/V_h 0.23", normal: false, path: |v, r| descent(0.23, v, r) },
    Scenario { name: "descent, V_x/V_h 0.69", normal: false, path: |v, r| descent(0.69, v, r) },
    Scenario { name: "descent, V_x/V_h 0.92", normal: false, path: |v, r| descent(0.92, v, r) },
    Scenario { name: "hover", normal: true, path: |_, r| steady(0.0, 0.0, r) },
    Scenario { name: "level flight, 30 m/s", normal: true, path: |_, r| steady(30.0, 0.0, r) },
    Scenario { name: "3° approach, 30 m/s to hover", normal: true, path: |v, r| approach(3.0, 20.0, 3.0, 0.25, v, r) },
    Scenario {
        name: "segmented approach (9°, then 4°)",
        normal: true,
        path: |v, r| approach(9.0, 40.0, 4.0, 0.4, v, r),
    },
];

/// The noise of one run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Noise {
    White,
    Coloured,
}

/// What one run showed.
#[derive(Clone, Debug, Default)]
struct Run {
    first_caution_s: Option<f64>,
    first_warning_s: Option<f64>,
    /// The first sample showing Warning at or after the run's reference time (power-up, or
    /// the dropout's end), s after it.
    first_warning_after_s: Option<f64>,
    changes: u32,
    alerts: u32,
    duration_s: f64,
}

/// Flies `path` with noise (`sigma` 0: none) from `seed`.
fn fly(path: &[(f64, f64, f64)], rate_hz: f64, noise: Noise, sigma: f64, seed: u64) -> Result<Run, String> {
    fly_with_dropout(path, rate_hz, noise, sigma, seed, None)
}

/// [`fly`] with the samples of `dropout` (from, to) in s unusable (the airspeed lost: NaN),
/// the first Warning timed from the dropout's end (from power-up without one).
fn fly_with_dropout(
    path: &[(f64, f64, f64)],
    rate_hz: f64,
    noise: Noise,
    sigma: f64,
    seed: u64,
    dropout: Option<(f64, f64)>,
) -> Result<Run, String> {
    let rotor = presets::rotor("dauphin")?;
    let mut m = crate::monitors::rvm(rotor.monitor_config(RvmConstants::CALIBRATED))?;
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let normal = Normal::new(0.0, 1.0).map_err(|e| e.to_string())?;
    let dt = 1.0 / rate_hz;
    let phi = if noise == Noise::Coloured { (-dt / CORRELATION_S).exp() } else { 0.0 };
    let drive = (1.0 - phi * phi).sqrt();
    let (mut ex, mut ez) = (sigma * normal.sample(&mut rng), sigma * normal.sample(&mut rng));
    let mut run = Run::default();
    let mut last = AlertLevel::Invalid;
    let after = dropout.map_or(0.0, |d| d.1);
    for (k, &(t, vx, vz)) in path.iter().enumerate() {
        if k > 0 {
            ex = phi * ex + drive * sigma * normal.sample(&mut rng);
            ez = phi * ez + drive * sigma * normal.sample(&mut rng);
        }
        let lost = dropout.is_some_and(|(a, b)| t >= a && t < b);
        let inputs = Inputs {
            vx_m_s: if lost { f32::NAN } else { (vx + ex) as f32 },
            vz_m_s: if lost { f32::NAN } else { (vz + ez) as f32 },
            thrust: Thrust::Weight { mass_kg: rotor.mass_kg, load_factor: 1.0 },
            density_kg_m3: rotor.density_kg_m3,
            rotor_speed_rad_s: rotor.rotor.rotor_speed_rad_s,
        };
        let level = m.update(dt as f32, &inputs).level;
        let alert = matches!(level, AlertLevel::Caution | AlertLevel::Warning);
        if alert && run.first_caution_s.is_none() {
            run.first_caution_s = Some(t);
        }
        if level == AlertLevel::Warning && run.first_warning_s.is_none() {
            run.first_warning_s = Some(t);
        }
        if level == AlertLevel::Warning && t >= after && run.first_warning_after_s.is_none() {
            run.first_warning_after_s = Some(t - after);
        }
        // A change from Invalid (the warm-up's end) is not chatter.
        if k > 0 && level != last && last != AlertLevel::Invalid {
            run.changes += 1;
            let was = matches!(last, AlertLevel::Caution | AlertLevel::Warning);
            run.alerts += u32::from(alert && !was);
        }
        last = level;
        run.duration_s = t + dt;
    }
    Ok(run)
}

/// Delays of one event over the seeds, s: the median over all seeds (a run that missed the
/// event counts as an infinite delay; none when that makes the median infinite), the largest
/// of the runs that had it, and how many missed it.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Delay {
    pub median_s: Option<f64>,
    pub worst_s: Option<f64>,
    pub missed: u32,
}

fn delays(clean: Option<f64>, noisy: &[Option<f64>]) -> Delay {
    let Some(c) = clean else {
        return Delay { median_s: None, worst_s: None, missed: 0 };
    };
    let mut d: Vec<f64> = noisy.iter().map(|t| t.map_or(f64::INFINITY, |t| t - c)).collect();
    d.sort_by(f64::total_cmp);
    let missed = d.iter().filter(|x| x.is_infinite()).count() as u32;
    let n = d.len();
    let median = if n == 0 {
        f64::INFINITY
    } else if n % 2 == 1 {
        d[n / 2]
    } else {
        0.5 * (d[n / 2 - 1] + d[n / 2])
    };
    let worst = d.iter().copied().rfind(|x| x.is_finite());
    Delay { median_s: median.is_finite().then_some(median), worst_s: worst, missed }
}

/// One row of the study.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    pub scenario: &'static str,
    pub normal: bool,
    pub noise: Noise,
    pub sigma_m_s: f64,
    pub rate_hz: f64,
    pub seeds: u32,
    /// First Caution and first Warning of the noise-free run, s.
    pub clean_caution_s: Option<f64>,
    pub clean_warning_s: Option<f64>,
    pub caution_delay: Delay,
    pub warning_delay: Delay,
    /// Changes of the level shown per minute, mean over the seeds.
    pub changes_per_min: f64,
    /// Alerts (Clear → Caution or Warning shown) per hour over all seeds (normal flight).
    pub false_alerts_per_h: f64,
}

/// The whole study.
#[derive(Clone, Debug, Serialize)]
pub struct Study {
    pub correlation_s: f64,
    pub rows: Vec<Row>,
    /// From power-up and after dropouts.
    pub start: Vec<StartRow>,
}

/// The study with `seeds` runs per row, and `start_seeds` per row from power-up and dropouts.
pub fn compute(seeds: u32, start_seeds: u32) -> Result<Study, String> {
    let v_h = f64::from(presets::rotor("dauphin")?.v_h_m_s());
    let mut jobs = Vec::new();
    for (si, _) in SCENARIOS.iter().enumerate() {
        for rate in RATES_HZ {
            for noise in [Noise::White, Noise::Coloured] {
                for sigma in LEVELS_M_S {
                    jobs.push((si, rate, noise, sigma));
                }
            }
        }
    }
    // The boundary tables once, before the threads (each monitor then borrows them).
    crate::monitors::tables(&presets::rotor("dauphin")?.monitor_config(RvmConstants::CALIBRATED))?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    // Job k on thread k mod threads (the rows are put back in job order).
    let mut rows: Vec<(usize, Result<Row, String>)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let jobs = &jobs;
                scope.spawn(move || {
                    (t..jobs.len())
                        .step_by(threads)
                        .map(|k| {
                            let (si, rate, noise, sigma) = jobs[k];
                            (k, row(si, rate, noise, sigma, seeds, v_h))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_else(|_| vec![(0, Err("a study thread panicked".into()))]))
            .collect()
    });
    rows.sort_by_key(|r| r.0);
    let rows: Vec<Result<Row, String>> = rows.into_iter().map(|r| r.1).collect();
    let rows = rows.into_iter().collect::<Result<_, _>>()?;
    Ok(Study { correlation_s: CORRELATION_S, rows, start: compute_start(start_seeds)? })
}

fn row(si: usize, rate_hz: f64, noise: Noise, sigma: f64, seeds: u32, v_h: f64) -> Result<Row, String> {
    let s = &SCENARIOS[si];
    let path = (s.path)(v_h, rate_hz);
    let clean = fly(&path, rate_hz, noise, 0.0, 0)?;
    if s.normal && clean.first_caution_s.is_some() {
        return Err(format!("the normal-flight scenario '{}' alerts without noise", s.name));
    }
    // Seeds distinct per scenario, rate, noise and level, reproducible.
    let base = 1_000_000 * si as u64 + 10_000 * rate_hz as u64 + if noise == Noise::Coloured { 5_000 } else { 0 };
    let base = base + (100.0 * sigma) as u64 * 1_000;
    let runs: Vec<Run> =
        (0..seeds).map(|k| fly(&path, rate_hz, noise, sigma, base + u64::from(k))).collect::<Result<_, _>>()?;
    let cautions: Vec<_> = runs.iter().map(|r| r.first_caution_s).collect();
    let warnings: Vec<_> = runs.iter().map(|r| r.first_warning_s).collect();
    let minutes: f64 = runs.iter().map(|r| r.duration_s).sum::<f64>() / 60.0;
    let changes: f64 = runs.iter().map(|r| f64::from(r.changes)).sum();
    let alerts: f64 = runs.iter().map(|r| f64::from(r.alerts)).sum();
    Ok(Row {
        scenario: s.name,
        normal: s.normal,
        noise,
        sigma_m_s: sigma,
        rate_hz,
        seeds,
        clean_caution_s: clean.first_caution_s,
        clean_warning_s: clean.first_warning_s,
        caution_delay: delays(clean.first_caution_s, &cautions),
        warning_delay: delays(clean.first_warning_s, &warnings),
        changes_per_min: changes / minutes,
        false_alerts_per_h: if s.normal { alerts / (minutes / 60.0) } else { 0.0 },
    })
}

/// Noise levels of the start-up and dropout study, m/s.
pub const START_LEVELS_M_S: [f64; 3] = [0.5, 1.0, 2.0];
/// Seeds per row of the start-up and dropout study in the report.
pub const START_SEEDS: u32 = 200;
/// Dropouts (airspeed lost) of the study, s: inside the Dauphin's 1 s hold, and past it.
pub const DROPOUTS_S: [f64; 3] = [0.5, 2.0, 10.0];
/// Flight before a dropout, and after power-up or a dropout, s.
const BEFORE_S: f64 = 10.0;
const AFTER_S: f64 = 20.0;

/// A flight condition of the start-up and dropout study: a name, whether it must stay Clear,
/// and its noise-free (V_x, V_z) at a V_h.
struct Condition {
    name: &'static str,
    normal: bool,
    velocity: fn(v_h: f64) -> (f64, f64),
}

const CONDITIONS: [Condition; 5] = [
    Condition { name: "hover", normal: true, velocity: |_| (0.0, 0.0) },
    Condition { name: "level flight, 30 m/s", normal: true, velocity: |_| (30.0, 0.0) },
    // The 3° approach at 30 m/s, and the segmented approach's 9° segment.
    Condition { name: "3° approach, 30 m/s", normal: true, velocity: |_| (30.0, -30.0 * 3f64.to_radians().tan()) },
    Condition { name: "9° approach, 30 m/s", normal: true, velocity: |_| (30.0, -30.0 * 9f64.to_radians().tan()) },
    // Well inside the Warning region (η −0.9 at V_x 0).
    Condition { name: "VRS descent, η −0.9", normal: false, velocity: |v_h| (0.0, -0.9 * v_h) },
];

/// One row of the start-up and dropout study: a condition flown from power-up, or flown
/// [`BEFORE_S`] and then without airspeed for `dropout_s`, then [`AFTER_S`] more.
#[derive(Clone, Debug, Serialize)]
pub struct StartRow {
    pub condition: &'static str,
    pub normal: bool,
    /// None: from power-up.
    pub dropout_s: Option<f64>,
    pub noise: Noise,
    pub sigma_m_s: f64,
    pub rate_hz: f64,
    pub seeds: u32,
    /// Runs that showed a Caution or Warning at any sample (normal flight: false alerts).
    pub runs_alerting: u32,
    /// VRS descent: the first Warning shown after power-up or the dropout's end, s, without
    /// noise; and over the seeds (median, worst, runs with none).
    pub clean_warning_s: Option<f64>,
    pub warning_after: Delay,
}

fn start_row(
    ci: usize,
    dropout_s: Option<f64>,
    rate_hz: f64,
    noise: Noise,
    sigma: f64,
    seeds: u32,
    v_h: f64,
) -> Result<StartRow, String> {
    let c = &CONDITIONS[ci];
    let (vx, vz) = (c.velocity)(v_h);
    let from = dropout_s.map_or(0.0, |d| BEFORE_S + d);
    let n = ((from + AFTER_S) * rate_hz).round() as usize;
    let path: Path = (0..n).map(|k| (k as f64 / rate_hz, vx, vz)).collect();
    let window = dropout_s.map(|d| (BEFORE_S, BEFORE_S + d));
    // Time of the first Warning shown from power-up or the dropout's end.
    let warning_after = |r: &Run| r.first_warning_after_s;
    let fly_row = |sigma: f64, seed: u64| fly_with_dropout(&path, rate_hz, noise, sigma, seed, window);
    let clean = fly_row(0.0, 0)?;
    let base = 50_000_000
        + 1_000_000 * ci as u64
        + 100_000 * dropout_s.map_or(0, |d| 1 + (d * 2.0) as u64)
        + 1_000 * rate_hz as u64
        + if noise == Noise::Coloured { 500 } else { 0 }
        + (100.0 * sigma) as u64;
    let base = base * 1_000;
    let runs: Vec<Run> = (0..seeds).map(|k| fly_row(sigma, base + u64::from(k))).collect::<Result<_, _>>()?;
    let times: Vec<Option<f64>> = runs.iter().map(warning_after).collect();
    Ok(StartRow {
        condition: c.name,
        normal: c.normal,
        dropout_s,
        noise,
        sigma_m_s: sigma,
        rate_hz,
        seeds,
        runs_alerting: runs.iter().filter(|r| r.first_caution_s.is_some()).count() as u32,
        clean_warning_s: warning_after(&clean),
        warning_after: if c.normal { delays(None, &times) } else { delays(Some(0.0), &times) },
    })
}

/// The start-up and dropout study: every condition from power-up and after each dropout, at
/// each rate, noise and level, `seeds` runs each.
pub fn compute_start(seeds: u32) -> Result<Vec<StartRow>, String> {
    let v_h = f64::from(presets::rotor("dauphin")?.v_h_m_s());
    let mut jobs = Vec::new();
    for ci in 0..CONDITIONS.len() {
        for dropout in std::iter::once(None).chain(DROPOUTS_S.iter().map(|d| Some(*d))) {
            for rate in RATES_HZ {
                for noise in [Noise::White, Noise::Coloured] {
                    for sigma in START_LEVELS_M_S {
                        jobs.push((ci, dropout, rate, noise, sigma));
                    }
                }
            }
        }
    }
    crate::monitors::tables(&presets::rotor("dauphin")?.monitor_config(RvmConstants::CALIBRATED))?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut rows: Vec<(usize, Result<StartRow, String>)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let jobs = &jobs;
                scope.spawn(move || {
                    (t..jobs.len())
                        .step_by(threads)
                        .map(|k| {
                            let (ci, d, rate, noise, sigma) = jobs[k];
                            (k, start_row(ci, d, rate, noise, sigma, seeds, v_h))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_else(|_| vec![(0, Err("a study thread panicked".into()))]))
            .collect()
    });
    rows.sort_by_key(|r| r.0);
    rows.into_iter().map(|r| r.1).collect()
}

/// The start-up and dropout study as a Markdown table.
pub fn start_markdown(rows: &[StartRow]) -> String {
    let mut md = String::from(
        "| condition | from | noise | σ m/s | rate Hz | runs with an alert | Warning after, clean s | \
         Warning after, median / worst s (missed) |\n|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let from = r.dropout_s.map_or_else(|| "power-up".to_string(), |d| format!("a {d} s dropout"));
        let noise = match r.noise {
            Noise::White => "white",
            Noise::Coloured => "coloured",
        };
        let (clean, after) = if r.normal {
            ("—".to_string(), "—".to_string())
        } else {
            let d = &r.warning_after;
            let t = |v: Option<f64>| v.map_or_else(|| "—".to_string(), |t| format!("{t:.2}"));
            (t(r.clean_warning_s), format!("{} / {} ({})", t(d.median_s), t(d.worst_s), d.missed))
        };
        writeln!(
            md,
            "| {} | {from} | {noise} | {} | {} | {} of {} | {clean} | {after} |",
            r.condition, r.sigma_m_s, r.rate_hz, r.runs_alerting, r.seeds
        )
        .ok();
    }
    md
}

fn secs(v: Option<f64>) -> String {
    v.map_or_else(|| "—".to_string(), |x| format!("{x:+.2}"))
}

/// The study as a Markdown table (for FIGURES.md and the terminal).
pub fn markdown(study: &Study) -> String {
    let mut md = String::from(
        "| scenario | noise | σ m/s | rate Hz | clean Caution s | Caution delay median / worst s (missed) | \
         Warning delay median / worst s (missed) | level changes /min | false alerts /h |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for r in &study.rows {
        let delay = |d: &Delay| {
            if d.median_s.is_none() && d.missed == 0 {
                "—".to_string()
            } else {
                format!("{} / {} ({})", secs(d.median_s), secs(d.worst_s), d.missed)
            }
        };
        let noise = match r.noise {
            Noise::White => "white",
            Noise::Coloured => "coloured",
        };
        writeln!(
            md,
            "| {} | {noise} | {} | {} | {} | {} | {} | {:.2} | {} |",
            r.scenario,
            r.sigma_m_s,
            r.rate_hz,
            r.clean_caution_s.map_or_else(|| "—".to_string(), |t| format!("{t:.2}")),
            delay(&r.caution_delay),
            delay(&r.warning_delay),
            r.changes_per_min,
            if r.normal { format!("{:.1}", r.false_alerts_per_h) } else { "—".to_string() },
        )
        .ok();
    }
    md
}

/// Writes `dir/noise_study.json`.
pub fn write_json(study: &Study, dir: &std::path::Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    crate::written::json_file(&dir.join("noise_study.json"), study)
}

pub fn run(a: &Args) -> Result<(), String> {
    let study = compute(a.seeds, a.start_seeds)?;
    if let Some(dir) = &a.out {
        write_json(&study, dir)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&study).map_err(|e| e.to_string())?);
    } else {
        println!(
            "noise study: the Dauphin monitor, {} seeds per row; coloured noise: Gauss–Markov, correlation {} s\n",
            a.seeds, CORRELATION_S
        );
        print!("{}", markdown(&study));
        println!("\nFrom power-up and after dropouts ({} seeds per row):\n", a.start_seeds);
        print!("{}", start_markdown(&study.start));
    }
    Ok(())
}
