//! The boundary tables the monitor interpolates, held to an error budget against the boundary
//! search itself (`stability::boundary::crossing` at each μ̄, and the closing μ̄ bisected on
//! it): for the Dauphin across its envelope and for random helicopter-like rotors, at C_T nodes
//! and between them (midway, where the interpolation across C_T errs most, and at random C_T).
//!
//! The measure, per edge (entry and exit): every point of the searched boundary, sampled every
//! 0.002 in μ̄, lies within the η budget of the table's boundary at some μ̄ within 0.005 of it
//! (the closing budget), and every point of the table's boundary within the η budget of the
//! searched one in the same way. Both edges are curves: through their samples, and ended by
//! the closing point where they meet. Near the closing point, where the edges turn vertical,
//! this is the distance a μ̄ budget allows; elsewhere it is |Δη| at (nearly) the same μ̄. A searched
//! point that jumps by more than 0.02 from both its neighbours while they agree (a marginal
//! plateau of the stability indicator, where the search's bisection lands on either side) is
//! not a boundary the tables could follow: such points are counted and reported, not scored.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::sync::Mutex;
use vrs_monitor::inflow::params::RvmConfig;
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::stability::boundary::{crossing, RegionTable, BOUNDARY_NODES};
use vrs_monitor::{BoundaryTables, MonitorConfig, OperatingRange, Rotor, RvmConstants, CT_NODES, G};

mod report;

/// The η budget of each edge and the closing-μ̄ budget: the accuracy the boundary needs for an
/// alert to be placed to within 0.01 V_h of descent rate and 0.005 V_h of forward speed, far
/// coarser than the search's own resolution (1.2e-5 in η) and the tables' quantisation (6.1e-5).
const ETA_BUDGET: f32 = 0.01;
const CLOSING_BUDGET: f32 = 0.005;
/// Sampling of the searched boundary in μ̄, and the μ̄ window of the measure.
const STEP: f32 = 0.002;
/// The largest change of an edge between two samples taken as continuous (the steepest the
/// searched edges turn, at the closing point, is about 0.025 per sample).
const BRIDGE: f32 = 0.05;

/// The worst errors found, for the report.
#[derive(Clone, Copy, Debug, Default)]
struct Worst {
    entry: f32,
    exit: f32,
    closing: f32,
    outliers: usize,
    points: usize,
    /// μ̄ of the worst entry and exit error, and the closing μ̄.
    at: (f32, f32, f32),
}

impl Worst {
    fn merge(&mut self, o: &Worst) {
        if o.entry > self.entry {
            self.at.0 = o.at.0;
        }
        if o.exit > self.exit {
            self.at.1 = o.at.1;
        }
        self.entry = self.entry.max(o.entry);
        self.exit = self.exit.max(o.exit);
        self.closing = self.closing.max(o.closing);
        self.outliers += o.outliers;
        self.points += o.points;
    }
}

fn region(ms: &[&RingVortexModel], sa: f32, ct: f32, mu: f32) -> (f32, f32) {
    let (mut e, mut x) = (f32::NAN, f32::NAN);
    for m in ms {
        let c = crossing(*m, sa, ct, mu);
        if c.has_region() && !c.eta_entry.is_nan() {
            e = if e.is_nan() { c.eta_entry } else { e.max(c.eta_entry) };
            x = if x.is_nan() { c.eta_exit } else { x.min(c.eta_exit) };
        }
    }
    (e, x)
}

/// The searched closing μ̄ of the union of the models' regions: a 0.01 scan, then 20 bisections.
fn closing(ms: &[&RingVortexModel], sa: f32, ct: f32) -> f32 {
    let any = |mu: f32| ms.iter().any(|m| crossing(*m, sa, ct, mu).has_region());
    let Some(last) = (0..=300).map(|j| 0.01 * j as f32).rfind(|&mu| any(mu)) else {
        return f32::NAN;
    };
    let (mut a, mut b) = (last, last + 0.01);
    for _ in 0..20 {
        let m = 0.5 * (a + b);
        if any(m) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The region's closing point as searched: where the edges meet, the η of the indicator's
/// minimum just inside the closing μ̄ (of the model whose region closes last).
fn tip(ms: &[&RingVortexModel], sa: f32, ct: f32, close: f32) -> f32 {
    let mu = close - 1e-4;
    ms.iter().map(|m| crossing(*m, sa, ct, mu)).find(|c| c.has_region()).map_or(f32::NAN, |c| c.eta_at_min)
}

/// One table against the search at `ct`: the union of the models' regions (the Caution table
/// encloses the Warning region). Each edge is a list of (μ̄, η), sampled every [`STEP`] and
/// ended by the closing point, where the edges meet.
fn score(table: &RegionTable, ms: &[&RingVortexModel], sa: f32, ct: f32) -> Worst {
    let close = closing(ms, sa, ct);
    let mut w = Worst::default();
    if close.is_nan() || table.empty {
        assert!(close.is_nan() && table.empty, "C_T {ct}: searched closing {close}, table empty {}", table.empty);
        return w;
    }
    w.closing = (table.mu_bar_max - close).abs();
    w.at.2 = close;
    let n = (table.mu_bar_max.max(close) / STEP) as usize + 2;
    let grid = |j: usize| STEP * j as f32;
    let mut searched: Vec<(f32, f32, f32)> = (0..n)
        .map(grid)
        .filter(|&mu| mu < close)
        .map(|mu| {
            let (e, x) = region(ms, sa, ct, mu);
            (mu, e, x)
        })
        .collect();
    let t = tip(ms, sa, ct, close);
    searched.push((close, t, t));
    let mut tabled: Vec<(f32, f32, f32)> =
        (0..n).map(grid).filter_map(|mu| table.interval(mu).map(|(e, x)| (mu, e, x))).collect();
    let last = BOUNDARY_NODES - 1;
    let (e, x) = table.node(last);
    tabled.push((table.mu_bar_max, e, x));
    for edge in 0..2 {
        let of = |v: &(f32, f32, f32)| if edge == 0 { v.1 } else { v.2 };
        // Distance from η = x to the curve through the points of `v` within the closing budget
        // of μ̄: to each point, and to each step between neighbours (a continuous edge takes every
        // value between two samples; a step of more than BRIDGE is not bridged).
        let nearest = |v: &[(f32, f32, f32)], mu: f32, x: f32| {
            let mut d = f32::INFINITY;
            for (k, p) in v.iter().enumerate() {
                let y = of(p);
                if (p.0 - mu).abs() > CLOSING_BUDGET + 1e-6 || y.is_nan() {
                    continue;
                }
                d = d.min((y - x).abs());
                if let Some(q) = v.get(k + 1).filter(|q| (q.0 - mu).abs() <= CLOSING_BUDGET + 1e-6) {
                    let z = of(q);
                    if !z.is_nan() && (z - y).abs() <= BRIDGE && (x - y) * (x - z) <= 0.0 {
                        d = 0.0;
                    }
                }
            }
            d
        };
        let (mut worst, mut at) = (0.0f32, 0.0f32);
        for (j, p) in searched.iter().enumerate() {
            let s = of(p);
            if s.is_nan() {
                continue;
            }
            if j > 0 && j + 1 < searched.len() {
                let (a, b) = (of(&searched[j - 1]), of(&searched[j + 1]));
                if (s - a).abs() > 0.02 && (s - b).abs() > 0.02 && (a - b).abs() < 0.01 {
                    w.outliers += 1;
                    continue;
                }
            }
            let d = nearest(&tabled, p.0, s);
            if d > worst {
                (worst, at) = (d, p.0);
            }
            w.points += 1;
        }
        for p in &tabled {
            let d = nearest(&searched, p.0, of(p));
            if d > worst {
                (worst, at) = (d, p.0);
            }
        }
        if edge == 0 {
            (w.entry, w.at.0) = (worst, at);
        } else {
            (w.exit, w.at.1) = (worst, at);
        }
    }
    w
}

/// Both tables of `config` at `ct` against the search.
fn check(config: &MonitorConfig, tables: &BoundaryTables, ct: f32, what: &str) -> Worst {
    let k = config.constants;
    let m2 = RingVortexModel::new(RvmConfig { constants: k, rings: 2, blades: config.rotor.blades }).unwrap();
    let m3 = m2.with_rings(3).unwrap();
    let sa = config.rotor.disk().sigma_a;
    let (at, outside) = tables.at(ct);
    assert!(!outside, "{what}: C_T {ct} inside the span");
    let mut w = score(&at.warning, &[&m2], sa, ct);
    let c = score(&at.caution, &[&m3, &m2], sa, ct);
    if std::env::var("VRS_TABLE_ACCURACY_VERBOSE").is_ok() {
        println!("{what} C_T {ct}: W {w:?}\n   C {c:?}");
    }
    w.merge(&c);
    assert!(
        w.entry <= ETA_BUDGET && w.exit <= ETA_BUDGET && w.closing <= CLOSING_BUDGET,
        "{what}, C_T {ct}: entry {:.4} (at μ̄ {:.3}), exit {:.4} (at {:.3}), closing {:.4} (closes at {:.3})",
        w.entry,
        w.at.0,
        w.exit,
        w.at.1,
        w.closing,
        w.at.2
    );
    w
}

/// The C_T to check: every node and every midpoint between nodes.
fn nodes_and_midpoints(t: &BoundaryTables) -> Vec<f32> {
    let c = t.ct_nodes();
    let mut v: Vec<f32> = c.to_vec();
    v.extend((0..CT_NODES - 1).map(|k| 0.5 * (c[k] + c[k + 1])));
    v
}

#[test]
fn dauphin_tables_within_budget() {
    let config = MonitorConfig::DAUPHIN;
    let t = BoundaryTables::compute(&config.rotor, config.constants, config.ct_range()).unwrap();
    let mut worst = Worst::default();
    for ct in nodes_and_midpoints(&t) {
        worst.merge(&check(&config, &t, ct, "Dauphin"));
    }
    report::report(
        "table_accuracy",
        &format!(
            "Dauphin, {} C_T (nodes and midpoints): worst entry {:.4}, exit {:.4} in η, closing {:.4} in μ̄ \
             ({} points scored, {} marginal points of the search skipped)",
            2 * CT_NODES - 1,
            worst.entry,
            worst.exit,
            worst.closing,
            worst.points,
            worst.outliers
        ),
    );
}

/// A helicopter-like rotor with its envelope: radius 3–10 m, 2–7 blades, solidity 0.05–0.12,
/// lift slope 5.5–6.3 /rad, twist −20° … −6°, tip speed 190–230 m/s, nominal C_T 0.005–0.010 at
/// sea level; the envelope ±30 % in mass, density 0.8–1.3 kg/m³, load factor 0.9–1.3, rotor
/// speed ±5 %; calibrated constants.
fn helicopter() -> impl Strategy<Value = MonitorConfig> {
    (3.0f32..10.0, 2u8..=7, 0.05f32..0.12, 5.5f32..6.3, -0.35f32..-0.1, 190.0f32..230.0, 0.005f32..0.010).prop_map(
        |(radius_m, blades, solidity, lift_slope_per_rad, twist_rad, tip, ct)| {
            let rotor =
                Rotor { radius_m, blades, solidity, lift_slope_per_rad, twist_rad, rotor_speed_rad_s: tip / radius_m };
            let mass = ct * 1.225 * rotor.disk_area_m2() * tip * tip / G;
            MonitorConfig {
                rotor,
                constants: RvmConstants::CALIBRATED,
                nominal_mass_kg: mass,
                nominal_density_kg_m3: 1.225,
                operating: OperatingRange {
                    mass_kg: (0.7 * mass, 1.3 * mass),
                    density_kg_m3: (0.8, 1.3),
                    load_factor: (0.9, 1.3),
                    rotor_speed_fraction: (0.95, 1.05),
                },
                ..MonitorConfig::DAUPHIN
            }
        },
    )
}

/// Random helicopter-like rotors: their tables within the budget at the midpoints of two random
/// C_T intervals and at two random C_T. From a fixed seed, so the figures reproduce.
#[test]
fn random_rotors_within_budget() {
    let worst = Mutex::new(Worst::default());
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner =
        TestRunner::new_with_rng(Config { cases: 20, failure_persistence: None, ..Config::default() }, rng);
    let result = runner.run(&(helicopter(), [0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0]), |(config, r)| {
        let (lo, hi) = config.ct_range();
        let t = BoundaryTables::compute(&config.rotor, config.constants, (lo, hi)).unwrap();
        let c = t.ct_nodes();
        let interval = |u: f32| ((u * (CT_NODES - 1) as f32) as usize).min(CT_NODES - 2);
        let cts = [
            0.5 * (c[interval(r[0])] + c[interval(r[0]) + 1]),
            0.5 * (c[interval(r[1])] + c[interval(r[1]) + 1]),
            lo + (hi - lo) * r[2],
            lo + (hi - lo) * r[3],
        ];
        for ct in cts {
            let w = check(&config, &t, ct, &format!("{:?}", config.rotor));
            worst.lock().unwrap().merge(&w);
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let w = worst.into_inner().unwrap();
    report::report(
        "table_accuracy",
        &format!(
            "20 random helicopter-like rotors, 4 C_T each: worst entry {:.4}, exit {:.4} in η, closing {:.4} in μ̄ \
             ({} points scored, {} marginal points of the search skipped)",
            w.entry, w.exit, w.closing, w.points, w.outliers
        ),
    );
}
