//! `host-sim calibrate`: fits the RVM constants, by Nelder–Mead (argmin) from several starts,
//! and writes the result as a model preset (TOML). Targets (`--target`):
//! - `castles-gray-johnson` (default): (a) the Castles & Gray mean induced velocity with N = 2
//!   and (b) a boundary target built from Johnson's 2005 zero-damping region on the Dauphin;
//! - `bemt-rvm`: the reduced (uniform) model's ν(η) at μ̄ = 0 against the blade-element rotor
//!   with rings and the three-state inflow (the paper's full model, `--bemt-preset` constants,
//!   default the paper's) on the Castles & Gray rotor at C_T 0.004, N = 2 and N = 3, η 0.5 …
//!   −2.4: the reduced model made to reproduce the full one.

use crate::presets::{self, RotorPreset};
use crate::science::castles_gray;
use argmin::core::{CostFunction, Error, Executor, State};
use argmin::solver::neldermead::NelderMead;
use clap::Args as ClapArgs;
use serde::Serialize;
use std::path::PathBuf;
use vrs_monitor::inflow::johnson2005::zero_damping_points;
use vrs_monitor::inflow::params::{RvmConfig, RvmConstants};
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_monitor::stability::boundary::RegionTable;

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Where to write the preset (TOML; `-`: standard output, the summary then on standard
    /// error).
    #[arg(long, default_value = "out/calibrated.toml")]
    pub out: PathBuf,
    /// Nelder–Mead iterations per start (1–10000).
    #[arg(long, default_value_t = 250, value_parser = clap::value_parser!(u64).range(1..=10_000))]
    pub iterations: u64,
    /// Weight of the boundary target against the Castles & Gray target (0 to 100).
    #[arg(long, default_value_t = 1.0, value_parser = crate::flags::in_range(0.0, 100.0))]
    pub boundary_weight: f64,
    /// Castles & Gray data (default: the shipped table; `-`: standard input).
    #[arg(long)]
    pub data: Option<PathBuf>,
    /// Columns of --data to skip, comma-separated (any other unknown column is an error).
    #[arg(long, value_delimiter = ',')]
    pub ignore_columns: Vec<String>,
    /// What to fit: castles-gray-johnson, or bemt-rvm (see the module docs).
    #[arg(long, default_value = "castles-gray-johnson", value_parser = ["castles-gray-johnson", "bemt-rvm"])]
    pub target: String,
    /// Constants of the blade-element model for `--target bemt-rvm`: paper, calibrated or a file.
    #[arg(long, default_value = "paper")]
    pub bemt_preset: String,
    /// Name written into the preset (1 to 64 letters, digits, `-`, `_`, `.`; default:
    /// calibrated, or bemt-fit for --target bemt-rvm).
    #[arg(long, value_parser = crate::flags::label)]
    pub name: Option<String>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

impl Args {
    /// The preset's name.
    fn preset_name(&self) -> &str {
        self.name.as_deref().unwrap_or(if self.target == "bemt-rvm" { "bemt-fit" } else { "calibrated" })
    }

    /// The command line that writes the same preset again, byte for byte (every flag that
    /// shapes it).
    fn command(&self) -> String {
        let mut c = String::from("host-sim calibrate");
        if self.target == "bemt-rvm" {
            c.push_str(&format!(" --target bemt-rvm --bemt-preset {}", self.bemt_preset));
        }
        c.push_str(&format!(" --iterations {} --boundary-weight {}", self.iterations, self.boundary_weight));
        if let Some(d) = &self.data {
            c.push_str(&format!(" --data {}", d.display()));
        }
        if !self.ignore_columns.is_empty() {
            c.push_str(&format!(" --ignore-columns {}", self.ignore_columns.join(",")));
        }
        c.push_str(&format!(" --name {} --out {}", self.preset_name(), self.out.display()));
        c
    }
}

/// Fitted parameters and their search ranges (physical limits, see docs/model-and-calibration.md "Calibration").
pub const NAMES: [&str; 6] = ["k_gamma", "nu_peak", "eta_peak", "core_radius", "spacing_factor", "axial_strength"];
pub const LOWER: [f64; 6] = [0.02, 1.5, -2.2, 0.05, 0.5, 0.0];
pub const UPPER: [f64; 6] = [0.35, 4.0, -0.8, 0.4, 4.0, 1.0];
/// a of (M10), not fitted: the mean age of a ring's vorticity (MODEL.md §3).
pub const IN_PLANE_AGE_OFFSET: f32 = 0.5;
/// k_x of (M11), not fitted: the rings' in-plane transport factor (MODEL.md §3.2).
pub const IN_PLANE_TRANSPORT: f32 = 1.0;
/// Samples of the boundary target: μ̄ = 0, 0.025, …, 1.2. Dense, so that the target changes
/// little when a region's closure moves between samples (each sample is a table lookup).
pub const MU_SAMPLES: usize = 49;
/// μ̄ of sample `i`.
fn mu_sample(i: usize) -> f32 {
    0.025 * i as f32
}
/// N = 3 entry at μ̄ = 0 must stay below this η (hover and slow descents Clear), with margin.
pub const HOVER_CLEAR_ETA: f32 = -0.2;
/// Weight of the hover-Clear term (a hard requirement, so heavily weighted).
const HOVER_WEIGHT: f32 = 10.0;
/// Weight of the "fill Johnson's region" pull relative to the "stay inside" terms.
const FILL_WEIGHT: f32 = 0.3;

/// The forward-flight terms of the fitted model (MODEL.md (M9), (M10)).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Mechanism {
    /// Whether p of (M9) is fitted (false: p = 0, the paper's (P8)).
    pub fit_axial_strength: bool,
    /// a of (M10), held fixed.
    pub in_plane_age_offset: f32,
    /// k_x of (M11), held fixed (1: the free stream, the paper's (M1)).
    pub in_plane_transport: f32,
}

impl Mechanism {
    /// The monitor's model: (M9) fitted, (M10) at the mean age.
    pub const ADOPTED: Mechanism = Mechanism {
        fit_axial_strength: true,
        in_plane_age_offset: IN_PLANE_AGE_OFFSET,
        in_plane_transport: IN_PLANE_TRANSPORT,
    };

    /// The constants of parameter vector `p` (order of [`NAMES`]).
    pub fn constants(&self, p: &[f64]) -> RvmConstants {
        RvmConstants {
            k_gamma: p[0] as f32,
            nu_peak: p[1] as f32,
            eta_peak: p[2] as f32,
            core_radius: p[3] as f32,
            spacing_factor: p[4] as f32,
            axial_strength: if self.fit_axial_strength { p[5] as f32 } else { 0.0 },
            in_plane_age_offset: self.in_plane_age_offset,
            in_plane_transport: self.in_plane_transport,
        }
    }
}

fn constants(p: &[f64]) -> RvmConstants {
    Mechanism::ADOPTED.constants(p)
}

/// Residuals of one parameter set.
#[derive(Clone, Debug, Serialize)]
pub struct Residuals {
    /// RMS of ν − λ1 (thrust) over the Castles & Gray points with λ2 ≤ 2.4, N = 2.
    pub castles_gray_rms: f64,
    pub castles_gray_points: usize,
    /// RMS of the boundary-target terms (η units), over the μ̄ samples.
    pub boundary_rms: f64,
    /// Boundary at μ̄ = 0 (η_entry, η_exit) for N = 2 and N = 3 (None: no region).
    pub n2_at_0: Option<(f32, f32)>,
    pub n3_at_0: Option<(f32, f32)>,
    /// μ̄ where each region closes (None: empty or does not close by μ̄ = 3).
    pub n2_closes_at: Option<f32>,
    pub n3_closes_at: Option<f32>,
    /// The two regions at every μ̄ sample are nested (N = 2 inside N = 3).
    pub nested: bool,
}

/// The calibration problem.
pub struct Problem {
    pub points: Vec<(f32, f32, f32)>, // (η, C_T, λ1)
    pub rotor: RotorPreset,
    pub boundary_weight: f64,
    pub mechanism: Mechanism,
}

impl Problem {
    pub fn new(points: &[castles_gray::Point], rotor: RotorPreset, boundary_weight: f64) -> Problem {
        let points = points
            .iter()
            .filter(|p| p.lambda2 <= 2.4)
            .filter_map(|p| p.lambda1_thrust.map(|l1| (-p.lambda2 as f32, p.ct as f32, l1 as f32)))
            .collect();
        Problem { points, rotor, boundary_weight, mechanism: Mechanism::ADOPTED }
    }

    /// Residuals of `c`, or the configuration error.
    pub fn residuals(&self, c: RvmConstants) -> Result<Residuals, String> {
        let cg = RingVortexModel::new(RvmConfig { constants: c, rings: 2, blades: 3 }).map_err(|e| e.to_string())?;
        let mut sq = 0.0;
        for &(eta, ct, l1) in &self.points {
            let s = cg.solve(FlightPoint { eta, mu_bar: 0.0, ct }, RootChoice::HoverSide);
            sq += f64::from(s.nu - l1).powi(2);
        }
        let castles_gray_rms = (sq / self.points.len().max(1) as f64).sqrt();
        let blades = self.rotor.rotor.blades;
        let m2 = RingVortexModel::new(RvmConfig { constants: c, rings: 2, blades }).map_err(|e| e.to_string())?;
        let m3 = RingVortexModel::new(RvmConfig { constants: c, rings: 3, blades }).map_err(|e| e.to_string())?;
        let (sa, ct) = (self.rotor.sigma_a(), self.rotor.ct());
        let t2 = RegionTable::compute(&m2, sa, ct);
        let t3 = RegionTable::compute(&m3, sa, ct);
        let (terms, nested) = boundary_terms(&t2, &t3);
        let boundary_rms = (terms.iter().map(|t| f64::from(*t).powi(2)).sum::<f64>() / terms.len() as f64).sqrt();
        let closes = |t: &RegionTable| (!t.empty && t.closes).then_some(t.mu_bar_max);
        Ok(Residuals {
            castles_gray_rms,
            castles_gray_points: self.points.len(),
            boundary_rms,
            n2_at_0: t2.interval(0.0),
            n3_at_0: t3.interval(0.0),
            n2_closes_at: closes(&t2),
            n3_closes_at: closes(&t3),
            nested,
        })
    }
}

/// The boundary-target terms (η units) and whether N = 2 lies inside N = 3 at every sample.
/// Johnson's interval J = [X', N'] where it exists (μ̄ < 0.95): N = 2 inside J (a hinge of
/// weight one) and filling it (weight [`FILL_WEIGHT`]); N = 3 around J (hinge). Beyond J: no
/// N = 2 region (its width), and no N = 3 region at μ̄ ≥ 1.2. At μ̄ = 0 the N = 3 entry
/// below [`HOVER_CLEAR_ETA`].
pub fn boundary_terms(t2: &RegionTable, t3: &RegionTable) -> (Vec<f32>, bool) {
    let mut terms = Vec::new();
    let mut nested = true;
    let asym = |d: f32| if d > 0.0 { d } else { FILL_WEIGHT * d };
    for mu in (0..MU_SAMPLES).map(mu_sample) {
        let (i2, i3) = (t2.interval(mu), t3.interval(mu));
        if let Some((e2, x2)) = i2 {
            match i3 {
                Some((e3, x3)) if e3 >= e2 && x3 <= x2 => {}
                _ => nested = false,
            }
        }
        match zero_damping_points(mu) {
            Some((n, x)) => {
                let width = n - x;
                match i2 {
                    Some((e2, x2)) => {
                        terms.push(asym(e2 - n));
                        terms.push(asym(x - x2));
                    }
                    None => {
                        terms.push(width);
                        terms.push(width);
                    }
                }
                match i3 {
                    Some((e3, x3)) => {
                        terms.push((n - e3).max(0.0));
                        terms.push((x3 - x).max(0.0));
                    }
                    None => {
                        terms.push(width);
                        terms.push(width);
                    }
                }
            }
            None => {
                terms.push(i2.map_or(0.0, |(e, x)| e - x));
                terms.push(if mu >= 1.2 { i3.map_or(0.0, |(e, x)| e - x) } else { 0.0 });
            }
        }
    }
    let hover = t3.interval(0.0).map_or(0.0, |(e3, _)| (e3 - HOVER_CLEAR_ETA).max(0.0));
    terms.push(HOVER_WEIGHT * hover);
    (terms, nested)
}

/// A calibration cost inside the search ranges ([`LOWER`], [`UPPER`]); [`InBox`] gives it to
/// argmin with the penalty outside them.
pub trait BoxCost {
    /// The cost at `p`, inside the ranges.
    fn cost_in_box(&self, p: &[f64]) -> f64;
}

/// A [`BoxCost`] as an argmin cost: outside the ranges, 10 plus how far outside.
struct InBox<P>(P);

impl<P: BoxCost> CostFunction for InBox<P> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, p: &Vec<f64>) -> Result<f64, Error> {
        let outside: f64 = p
            .iter()
            .zip(LOWER.iter().zip(UPPER.iter()))
            .map(|(v, (lo, hi))| (lo - v).max(0.0) + (v - hi).max(0.0))
            .sum();
        Ok(if outside > 0.0 { 10.0 + outside } else { self.0.cost_in_box(p) })
    }
}

impl BoxCost for Problem {
    fn cost_in_box(&self, p: &[f64]) -> f64 {
        match self.residuals(self.mechanism.constants(p)) {
            Ok(r) => r.castles_gray_rms.powi(2) + self.boundary_weight * r.boundary_rms.powi(2),
            Err(_) => 10.0,
        }
    }
}

/// Starting points of the multi-start search: the paper's constants, the two
/// exploratory points, and one-ring-per-revolution spacing.
pub fn starts() -> Vec<Vec<f64>> {
    vec![
        vec![0.13335, 2.5, -1.5, 0.1034, 1.0, 0.5],
        vec![0.28, 2.5, -1.5, 0.1034, 1.0, 0.5],
        vec![0.22, 2.5, -1.2, 0.1034, 1.0, 0.5],
        vec![0.13335, 2.5, -1.5, 0.1034, 4.0, 0.5],
    ]
}

fn simplex(start: &[f64]) -> Vec<Vec<f64>> {
    let mut s = vec![start.to_vec()];
    for i in 0..start.len() {
        let mut v = start.to_vec();
        v[i] += 0.15 * (UPPER[i] - LOWER[i]) * if v[i] + 0.15 * (UPPER[i] - LOWER[i]) > UPPER[i] { -1.0 } else { 1.0 };
        s.push(v);
    }
    s
}

/// Runs Nelder–Mead from `start` (stopping at a simplex spread of `tolerance`); returns (best
/// parameters, best cost).
pub fn fit<P: BoxCost>(problem: P, start: &[f64], iterations: u64, tolerance: f64) -> Result<(Vec<f64>, f64), String> {
    let solver = NelderMead::new(simplex(start)).with_sd_tolerance(tolerance).map_err(|e| e.to_string())?;
    let res = Executor::new(InBox(problem), solver)
        .configure(|s| s.max_iters(iterations))
        .run()
        .map_err(|e| e.to_string())?;
    let best = res.state().get_best_param().cloned().ok_or("no result")?;
    Ok((best, res.state().get_best_cost()))
}

/// [`fit`] from every start of [`starts`], one thread each; the results in start order.
fn fit_all<P: BoxCost>(
    make: impl Fn() -> P + Sync,
    iterations: u64,
    tolerance: f64,
) -> Result<Vec<(Vec<f64>, f64)>, String> {
    let make = &make;
    let results: Vec<Result<(Vec<f64>, f64), String>> = std::thread::scope(|scope| {
        let handles: Vec<_> =
            starts().into_iter().map(|s| scope.spawn(move || fit(make(), &s, iterations, tolerance))).collect();
        handles.into_iter().map(|h| h.join().unwrap_or_else(|_| Err("fit panicked".into()))).collect()
    });
    results.into_iter().collect()
}

/// The default calibration's fit: the best start's parameters and cost, and every start's
/// result (multi-start Nelder–Mead, [`starts`]).
#[allow(clippy::type_complexity)]
pub fn fit_best(
    make: impl Fn() -> Problem + Sync,
    iterations: u64,
) -> Result<(Vec<f64>, f64, Vec<(Vec<f64>, f64)>), String> {
    let results = fit_all(make, iterations, 1e-7)?;
    let (best, cost) = results.iter().min_by(|x, y| x.1.total_cmp(&y.1)).cloned().ok_or("no start")?;
    Ok((best, cost, results))
}

#[derive(Serialize)]
struct Out {
    constants: [(String, f64); 6],
    cost: f64,
    residuals: Residuals,
    paper_residuals: Residuals,
    starts: Vec<(Vec<f64>, f64)>,
}

/// Writes the preset to `--out` (`-`: standard output).
fn write_preset(a: &Args, toml: &str) -> Result<(), String> {
    if a.out.as_os_str() == "-" {
        print!("{toml}");
        return Ok(());
    }
    if let Some(dir) = a.out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(&a.out, toml).map_err(|e| format!("cannot write {}: {e}", a.out.display()))
}

/// Prints the summary `text` with where the preset went: on standard output, or on standard
/// error when the preset itself went there (`--out -`).
fn print_summary(a: &Args, mut text: String) {
    if a.out.as_os_str() == "-" {
        text.push_str("wrote the preset to standard output\n");
        eprint!("{text}");
    } else {
        text.push_str(&format!("wrote {}\n", a.out.display()));
        print!("{text}");
    }
}

pub fn run(a: &Args) -> Result<(), String> {
    if a.out.as_os_str() == "-" && a.json {
        return Err("--out - and --json both write standard output: write the preset to a file, or drop --json".into());
    }
    if a.target == "bemt-rvm" {
        return run_bemt(a);
    }
    let (file, points, bad) = castles_gray::load(a.data.as_deref(), &a.ignore_columns)?;
    for b in &bad {
        eprintln!("{file}:{}: skipped: {}", b.line, b.reason);
    }
    let rotor = presets::rotor("dauphin")?;
    let make = || Problem::new(&points, rotor.clone(), a.boundary_weight);
    let (best, cost, results) = fit_best(make, a.iterations)?;
    let problem = make();
    let c = constants(&best);
    let residuals = problem.residuals(c)?;
    let paper_residuals = problem.residuals(RvmConstants::PAPER)?;
    let toml = preset_toml(c, &residuals, &file, a);
    write_preset(a, &toml)?;
    if a.json {
        let out = Out {
            constants: std::array::from_fn(|i| (NAMES[i].to_string(), best[i])),
            cost,
            residuals,
            paper_residuals,
            starts: results,
        };
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
    } else {
        let mut t = format!(
            "calibration of the RVM constants (Nelder–Mead, {} starts × {} iterations)\n",
            starts().len(),
            a.iterations
        );
        t.push_str(&constants_text(&best));
        t.push_str(&edges_text(&problem, &best));
        t.push_str(&residuals_text("calibrated", &residuals));
        t.push_str(&residuals_text("paper", &paper_residuals));
        print_summary(a, t);
    }
    Ok(())
}

fn fmt_interval(i: Option<(f32, f32)>) -> String {
    i.map_or("none".into(), |(e, x)| format!("entry {e:.3}, exit {x:.3}"))
}

/// The fitted parameters with their search ranges, a line each.
fn constants_text(best: &[f64]) -> String {
    NAMES
        .iter()
        .enumerate()
        .map(|(i, n)| format!("  {n:15} = {:.5}   (search range [{}, {}])\n", best[i], LOWER[i], UPPER[i]))
        .collect()
}

/// A line for each fitted constant within 5 % of its search range's width from an end: the
/// cost at that end and midway to it, the other constants held at the fit, against the cost at
/// the fit. A cost that falls toward the end says the fit is pinned there (the range, or the
/// tables behind it, is too narrow for what the data ask); one that rises says the minimum is
/// inside.
fn edges_text<P: BoxCost>(problem: &P, best: &[f64]) -> String {
    let at = problem.cost_in_box(best);
    let mut t = String::new();
    for (i, n) in NAMES.iter().enumerate() {
        let width = UPPER[i] - LOWER[i];
        let end = if best[i] - LOWER[i] < 0.05 * width {
            LOWER[i]
        } else if UPPER[i] - best[i] < 0.05 * width {
            UPPER[i]
        } else {
            continue;
        };
        let cost = |v: f64| {
            let mut p = best.to_vec();
            p[i] = v;
            problem.cost_in_box(&p)
        };
        let (half, edge) = (cost(0.5 * (best[i] + end)), cost(end));
        let verdict = if edge > at && half >= at { "the minimum is inside the range" } else { "pinned to the end" };
        t.push_str(&format!(
            "  {n} is within 5 % of its range's end {end}: cost {at:.6} at the fit, {half:.6} midway to the end, \
             {edge:.6} at it ({verdict})\n"
        ));
    }
    t
}

/// Two lines on `r`: the targets' residuals, the axial regions and closures.
fn residuals_text(name: &str, r: &Residuals) -> String {
    format!(
        "  {name}: Castles & Gray RMS(nu − lambda1) = {:.4} over {} points; boundary-target RMS = {:.4}\n\
         \x20   mu_bar = 0: N = 2 {}; N = 3 {}; closes at mu_bar: N = 2 {}, N = 3 {}; nested: {}\n",
        r.castles_gray_rms,
        r.castles_gray_points,
        r.boundary_rms,
        fmt_interval(r.n2_at_0),
        fmt_interval(r.n3_at_0),
        r.n2_closes_at.map_or("never".to_string(), |m| format!("{m:.3}")),
        r.n3_closes_at.map_or("never".to_string(), |m| format!("{m:.3}")),
        r.nested
    )
}

/// The constants' lines of a preset file (`before_age`: lines written before the not-fitted
/// age offset).
fn constants_toml(c: &RvmConstants, before_age: &str) -> String {
    format!(
        "k_gamma = {:.5}\nnu_peak = {:.5}\neta_peak = {:.5}\ncore_radius = {:.5}\nspacing_factor = {:.5}\n\
         axial_strength = {:.5}\n{before_age}in_plane_age_offset = {}\nin_plane_transport = {}\n",
        c.k_gamma,
        c.nu_peak,
        c.eta_peak,
        c.core_radius,
        c.spacing_factor,
        c.axial_strength,
        c.in_plane_age_offset,
        c.in_plane_transport
    )
}

fn preset_toml(c: RvmConstants, r: &Residuals, data: &str, a: &Args) -> String {
    format!(
        "# Model preset written by `{}`.\n\
         # Targets: (a) Castles & Gray λ1 (thrust), N = 2, data {data}; (b) the Dauphin boundary\n\
         # against Johnson's 2005 zero-damping region (N = 2 inside, N = 3 around, hover Clear).\n\
         name = \"{}\"\n{}\n\
         [calibration]\n\
         castles_gray_rms = {:.5}\ncastles_gray_points = {}\nboundary_rms = {:.5}\n\
         n2_entry_at_0 = {}\nn2_exit_at_0 = {}\nn3_entry_at_0 = {}\nn3_exit_at_0 = {}\n\
         n2_closes_at = {}\nn3_closes_at = {}\nnested = {}\n",
        a.command(),
        a.preset_name(),
        constants_toml(&c, "# not fitted (MODEL.md (M10), (M11)):\n"),
        r.castles_gray_rms,
        r.castles_gray_points,
        r.boundary_rms,
        r.n2_at_0.map_or(f32::NAN, |v| v.0),
        r.n2_at_0.map_or(f32::NAN, |v| v.1),
        r.n3_at_0.map_or(f32::NAN, |v| v.0),
        r.n3_at_0.map_or(f32::NAN, |v| v.1),
        r.n2_closes_at.unwrap_or(f32::NAN),
        r.n3_closes_at.unwrap_or(f32::NAN),
        r.nested,
    )
}

/// C_T, blades and η grid of the `bemt-rvm` target (the Castles & Gray rotor).
const BEMT_CT: f32 = 0.004;
const BEMT_BLADES: u8 = 3;

/// The `bemt-rvm` problem: target ν(η) of the blade-element model for N = 2 and N = 3.
#[derive(Clone)]
pub struct BemtProblem {
    pub eta: Vec<f32>,
    pub target: [Vec<f32>; 2],
}

impl BemtProblem {
    /// Trims the blade-element model along the grid (about 120 trims).
    pub fn new(constants: RvmConstants) -> Result<BemtProblem, String> {
        let eta: Vec<f32> = (0..=58).map(|i| 0.5 - 0.05 * i as f32).collect();
        let blade = crate::science::validate::castles_gray_blade(vrs_monitor::bemt::Inflow::ThreeState);
        let lh = (BEMT_CT / 2.0).sqrt();
        let curve = |rings| -> Result<Vec<f32>, String> {
            let m =
                RingVortexModel::new(RvmConfig { constants, rings, blades: BEMT_BLADES }).map_err(|e| e.to_string())?;
            Ok(eta.iter().map(|&e| blade.trim(Some(&m), BEMT_CT, e * lh).nu).collect())
        };
        Ok(BemtProblem { target: [curve(2)?, curve(3)?], eta })
    }

    /// RMS of ν_reduced − ν_bemt over both curves, and per ring count.
    pub fn rms(&self, c: RvmConstants) -> Result<(f64, [f64; 2]), String> {
        let mut per = [0.0; 2];
        for (k, rings) in [2u8, 3].into_iter().enumerate() {
            let m = RingVortexModel::new(RvmConfig { constants: c, rings, blades: BEMT_BLADES })
                .map_err(|e| e.to_string())?;
            let mut prev = f32::NAN;
            let mut sq = 0.0;
            for (&eta, &t) in self.eta.iter().zip(&self.target[k]) {
                let choice = RootChoice::Near(prev);
                let s = m.solve(FlightPoint { eta, mu_bar: 0.0, ct: BEMT_CT }, choice);
                prev = s.nu;
                sq += f64::from(s.nu - t).powi(2);
            }
            per[k] = (sq / self.eta.len() as f64).sqrt();
        }
        Ok(((0.5 * (per[0].powi(2) + per[1].powi(2))).sqrt(), per))
    }
}

impl BoxCost for BemtProblem {
    fn cost_in_box(&self, p: &[f64]) -> f64 {
        self.rms(constants(p)).map_or(10.0, |r| r.0.powi(2))
    }
}

#[derive(Serialize)]
struct BemtOut {
    target: &'static str,
    bemt_preset: String,
    constants: [(String, f64); 6],
    rms: f64,
    rms_n2_n3: [f64; 2],
    rms_with_bemt_constants: [f64; 2],
    dauphin: Residuals,
}

fn run_bemt(a: &Args) -> Result<(), String> {
    let bemt = presets::model(&a.bemt_preset)?;
    let problem = BemtProblem::new(bemt.constants)?;
    let before = problem.rms(bemt.constants)?.1;
    let results = fit_all(|| problem.clone(), a.iterations, 1e-9)?;
    let (best, _) = results.iter().min_by(|x, y| x.1.total_cmp(&y.1)).cloned().ok_or("no start")?;
    let c = constants(&best);
    let (rms, per) = problem.rms(c)?;
    // The fitted constants' Dauphin boundary (the default target's residuals, for the record).
    let (_, points, _) = castles_gray::load(a.data.as_deref(), &a.ignore_columns)?;
    let dauphin = Problem::new(&points, presets::rotor("dauphin")?, a.boundary_weight).residuals(c)?;
    let toml = format!(
        "# Model preset written by `{}`.\n\
         # Target: the blade-element rotor with rings and the three-state inflow (constants {}), Castles & Gray\n\
         # rotor, C_T {BEMT_CT}, N = 2 and 3, eta 0.5 .. -2.4; RMS of nu {rms:.5} (N = 2 {:.5}, N = 3 {:.5}).\n\
         name = \"{}\"\n{}",
        a.command(),
        bemt.name,
        per[0],
        per[1],
        a.preset_name(),
        constants_toml(&c, "")
    );
    write_preset(a, &toml)?;
    if a.json {
        let out = BemtOut {
            target: "bemt-rvm",
            bemt_preset: bemt.name,
            constants: std::array::from_fn(|i| (NAMES[i].to_string(), best[i])),
            rms,
            rms_n2_n3: per,
            rms_with_bemt_constants: before,
            dauphin,
        };
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
        return Ok(());
    }
    let mut t = format!(
        "calibration of the reduced model to the blade-element RVM (constants {}), Castles & Gray rotor, C_T {BEMT_CT}\n",
        bemt.name
    );
    t.push_str(&constants_text(&best));
    t.push_str(&format!(
        "  RMS(ν_reduced − ν_bemt): fitted {:.4} (N = 2 {:.4}, N = 3 {:.4}); with the blade-element model's own constants N = 2 {:.4}, N = 3 {:.4}\n",
        rms, per[0], per[1], before[0], before[1]
    ));
    t.push_str(&residuals_text("fitted, on the Dauphin", &dauphin));
    print_summary(a, t);
    Ok(())
}
