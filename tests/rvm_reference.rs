//! The f32 ring vortex model against the f64 reference (direct quadrature, no tables) on the
//! dense grid: η ∈ [−4, 2], μ̄ ∈ [0, 3], C_T ∈ {0.002, 0.006, 0.012},
//! N_b ∈ {2, 3, 4, 5, 7}, N = 0..=4, paper constants.

use vrs_monitor::inflow::params::{RvmConfig, RvmConstants};
use vrs_monitor::inflow::rvm::{self, RingVortexModel};
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_monitor::Status;
use vrs_tables_gen::reference::ReferenceConfig;
use vrs_tables_gen::tables::parallel_map;

mod reference_model;
mod report;

const CTS: [f64; 3] = [0.002, 0.006, 0.012];
const BLADES: [u8; 5] = [2, 3, 4, 5, 7];
/// The budget for N = 0..=3 where the root is unique: the table budget (1e-3 in k_ring)
/// times the ring gain ν k_Γ N ≤ 2.5 · 0.133 · 3 ≈ 1, amplified by 1 / F'(ν) ≲ 3.
const BUDGET: f64 = 3e-3;

/// A grid point: (η, μ̄, C_T, N_b).
type Point = (f64, f64, f64, u8);

/// The grid with every `stride`-th node in η and μ̄ (1: η step 0.1, μ̄ step 0.25).
fn grid(stride: usize) -> Vec<Point> {
    let mut v = Vec::new();
    for i in (0..=60).step_by(stride) {
        for j in (0..=12).step_by(stride) {
            for &ct in &CTS {
                for &nb in &BLADES {
                    v.push((-4.0 + 0.1 * i as f64, 0.25 * j as f64, ct, nb));
                }
            }
        }
    }
    v
}

#[derive(Clone, Default)]
struct Row {
    err: f64,
    unique: bool,
    flagged: bool,
    iterations: u8,
    converged: bool,
    scanned: bool,
}

fn compare(rings: u8, stride: usize) -> Vec<(Point, Row)> {
    let pts = grid(stride);
    let rows = parallel_map(&pts, |&(eta, mu, ct, nb)| {
        let model = RingVortexModel::new(RvmConfig::paper(rings, nb)).expect("paper config is valid");
        let (e32, m32, c32) = (eta as f32, mu as f32, ct as f32);
        let s = model.solve(FlightPoint { eta: e32, mu_bar: m32, ct: c32 }, RootChoice::HoverSide);
        let r = ReferenceConfig::paper(rings as usize, nb as usize).solve(e32 as f64, m32 as f64, c32 as f64);
        Row {
            err: (s.nu as f64 - r.nu).abs(),
            unique: r.roots.len() == 1,
            flagged: s.status.contains(Status::ROOT_NOT_UNIQUE),
            iterations: s.iterations.rings,
            converged: !s.status.contains(Status::NOT_CONVERGED),
            scanned: s.iterations.scanned,
        }
    });
    pts.into_iter().zip(rows).collect()
}

fn summarise(rings: u8, rows: &[(Point, Row)]) -> (f64, usize) {
    let unique: Vec<_> = rows.iter().filter(|r| r.1.unique).collect();
    let worst = unique.iter().max_by(|a, b| a.1.err.total_cmp(&b.1.err)).expect("grid not empty");
    let worst_any = rows.iter().max_by(|a, b| a.1.err.total_cmp(&b.1.err)).expect("grid not empty");
    let max_iter = rows.iter().map(|r| r.1.iterations).max().unwrap_or(0);
    let non_unique = rows.len() - unique.len();
    let flagged = rows.iter().filter(|r| r.1.flagged).count();
    let scanned = rows.iter().filter(|r| r.1.scanned).count();
    let (p, w) = worst;
    let (pa, wa) = worst_any;
    report::report(
        "rvm_reference",
        &format!(
        "N = {rings}: grid eta -4..2 x mu_bar 0..3 (steps 0.1 / 0.25 times the stride) x C_T {CTS:?} x N_b {BLADES:?} = {} points; \
         unique roots {}; worst |dnu| where unique {:.2e} at eta {:.1}, mu_bar {:.2}, C_T {}, N_b {}; \
         worst overall {:.2e} at eta {:.1}, mu_bar {:.2}, C_T {}, N_b {} (reference roots unique: {}); \
         non-unique (reference) {non_unique}, flagged by the crate {flagged}, scans {scanned}; most Newton steps {max_iter} (bound {})",
        rows.len(),
        unique.len(),
        w.err,
        p.0,
        p.1,
        p.2,
        p.3,
        wa.err,
        pa.0,
        pa.1,
        pa.2,
        pa.3,
        wa.unique,
        rvm::MAX_ITERATIONS
    ));
    assert!(rows.iter().all(|r| r.1.converged), "N = {rings}: a solve hit its iteration bound");
    assert!(max_iter < rvm::MAX_ITERATIONS);
    (w.err, non_unique)
}

#[test]
fn no_rings_is_p13() {
    let rows = compare(0, 1);
    let (worst, _) = summarise(0, &rows);
    assert!(worst <= 1e-5, "{worst}");
}

/// N = 1 (not used by the monitor) on every second node in η and μ̄, as N = 4, to keep CI's
/// time (the full grid measured within the same budget with the grid on every node).
#[test]
fn one_ring_within_budget() {
    let (worst, _) = summarise(1, &compare(1, 2));
    assert!(worst <= BUDGET, "{worst}");
}

#[test]
fn two_rings_within_budget() {
    let (worst, _) = summarise(2, &compare(2, 1));
    assert!(worst <= BUDGET, "{worst}");
}

#[test]
fn three_rings_within_budget() {
    let (worst, _) = summarise(3, &compare(3, 1));
    assert!(worst <= BUDGET, "{worst}");
}

/// N = 4 (reported only; the monitor uses N = 2 and 3) where the reference root
/// is unique, on every second node in η and μ̄ (η step 0.2, μ̄ step 0.5: 3 255 points, a
/// quarter of the full grid, to keep CI's time): the same table budget (1e-3 in k_ring) times
/// the ring gain ν k_Γ N ≤ 2.5 · 0.133 · 4 ≈ 1.3 (ν stays below 2.5 on the grid's unique
/// roots), amplified by 1 / F'(ν) ≲ 3: 4e-3. Measured 1.2e-4 on the full grid; the iteration
/// bound holds too (checked in `summarise`).
const BUDGET_4: f64 = 4e-3;

#[test]
fn four_rings_within_budget() {
    let (worst, _) = summarise(4, &compare(4, 2));
    assert!(worst <= BUDGET_4, "{worst}");
}

/// Worst |Δν_η| and |Δν_μ| (with η and N where they occur) of the crate's implicit slopes of
/// (M3) against central differences (h = 1e-4) of the f64 reference root, N = 2 and 3, C_T
/// 0.006, N_b 4, η −4 … 2 step 0.25 × μ̄ ∈ {0, 0.4, 0.8, 1.5}, at points where the reference
/// root is unique at η ± h and μ̄ ± h.
fn derivative_errors(c: RvmConstants) -> ((f64, f64, u8), (f64, f64, u8)) {
    let h = 1e-4;
    let mut pts = Vec::new();
    for rings in [2u8, 3] {
        for i in 0..=24 {
            for &mu in &[0.0, 0.4, 0.8, 1.5] {
                pts.push((rings, -4.0 + 0.25 * i as f64, mu));
            }
        }
    }
    let rows = parallel_map(&pts, |&(rings, eta, mu)| {
        let m = RingVortexModel::new(RvmConfig { constants: c, rings, blades: 4 }).unwrap();
        let s = m.solve(FlightPoint { eta: eta as f32, mu_bar: mu as f32, ct: 0.006 }, RootChoice::HoverSide);
        let r = reference_model::reference(c, rings as usize, 4);
        let unique = |e: f64, u: f64| r.solve(e, u, 0.006).roots.len() == 1;
        let nu = |e: f64, u: f64| r.solve(e, u, 0.006).nu;
        if !(unique(eta + h, mu) && unique(eta - h, mu) && unique(eta, mu + h) && (mu == 0.0 || unique(eta, mu - h))) {
            return None;
        }
        let d_eta = (nu(eta + h, mu) - nu(eta - h, mu)) / (2.0 * h);
        let d_mu = if mu > 0.0 { (nu(eta, mu + h) - nu(eta, mu - h)) / (2.0 * h) } else { 0.0 };
        // The point's budget: a slope error ε of the table in ∂k/∂z enters ∂S/∂η through
        // Σ ∂z_m/∂η = c Σ s m and F' through Σ ∂z_m/∂ν = Σ s m, each times k_Γ (ν + δ); ν_η
        // and ν_μ = −F_η / F' err by k_Γ (ν + δ) ε Σ s m (c + |ν_η| + |ν_μ|) / F'.
        let root = r.solve(eta, mu, 0.006);
        let delta = r.strength_offset(eta, mu);
        let f = |n: f64| n - root.nu0 - r.k_gamma * (n + delta) * r.ring_sum(n, eta, mu, 0.006);
        let f_nu = (f(root.nu + 1e-6) - f(root.nu - 1e-6)) / 2e-6;
        let spacing = vrs_tables_gen::reference::ring_spacing(0.006, 4, r.spacing_factor);
        let sum_dz: f64 = (1..=usize::from(rings)).map(|m| spacing * m as f64).sum();
        let conv = -r.nu_peak / r.eta_peak;
        let budget =
            SLOPE_ERROR * r.k_gamma * (root.nu + delta) * sum_dz * (conv + d_eta.abs() + d_mu.abs()) / f_nu.abs();
        Some(((s.nu_eta as f64 - d_eta).abs() / budget, (s.nu_mu as f64 - d_mu).abs() / budget))
    });
    let (mut we, mut wm) = ((0.0, 0.0, 0), (0.0, 0.0, 0));
    for (&(rings, eta, _), row) in pts.iter().zip(&rows) {
        let Some((ee, em)) = *row else { continue };
        if ee > we.0 {
            we = (ee, eta, rings);
        }
        if em > wm.0 {
            wm = (em, eta, rings);
        }
    }
    (we, wm)
}

/// The table's worst slope error in ∂k/∂z, in the cells near ζ = δ (`tests/tables.rs` bounds
/// it by 2e-2; 1e-2 is the worst measured there).
const SLOPE_ERROR: f64 = 1e-2;

/// ν_η and ν_μ of (M3) (implicit differentiation with the table's slopes) against central
/// differences of the f64 reference root (see [`derivative_errors`]), for the paper's and the
/// calibrated constants (the latter with the (M9) strength offset and the (M10) sweep, whose
/// slopes enter ν_η and ν_μ too), each within its point's budget: the table's slope error
/// ([`SLOPE_ERROR`]) carried through the implicit derivative (the ring gain
/// k_Γ (ν + δ) Σ ∂z_m/∂η reaches 1.2 with the calibrated constants, F' falls to 0.45 in the
/// VRS region); the differences' O(h²) and root-tolerance errors are ≲ 1e-6. The report gives
/// the worst error as a fraction of its budget.
#[test]
fn derivatives_match_reference_differences() {
    for (name, c) in [("paper", RvmConstants::PAPER), ("calibrated", RvmConstants::CALIBRATED)] {
        let (we, wm) = derivative_errors(c);
        report::report(
            "rvm_reference",
            &format!(
                "derivatives, {name} constants, N = 2, 3, C_T 0.006, N_b 4, eta -4..2 step 0.25 x mu_bar {{0, 0.4, 0.8, 1.5}}: worst |d nu_eta| {:.2} of its budget (eta {}, N = {}), worst |d nu_mu| {:.2} of its budget (eta {}, N = {})",
                we.0, we.1, we.2, wm.0, wm.1, wm.2
            ),
        );
        assert!(we.0 <= 1.0 && wm.0 <= 1.0, "{name}: errors over budget (fraction, eta, N): {we:?} {wm:?}");
    }
}

/// The calibrated constants (the monitor's default: smaller core, larger k_Γ) on the grid
/// the monitor meets: η ∈ [−4, 2] step 0.1 × μ̄ ∈ [0, 3] step 0.25 × C_T ∈ {0.004, 0.0068}
/// × N_b ∈ {3, 4}, N = 2 and 3; same 3e-3 budget where the reference root is unique.
#[test]
fn calibrated_constants_within_budget() {
    let c = RvmConstants::CALIBRATED;
    let mut pts = Vec::new();
    for rings in [2u8, 3] {
        for i in 0..=60 {
            for j in 0..=12 {
                for &ct in &[0.004, 0.0068] {
                    for &nb in &[3u8, 4] {
                        pts.push((rings, -4.0 + 0.1 * i as f64, 0.25 * j as f64, ct, nb));
                    }
                }
            }
        }
    }
    let rows = parallel_map(&pts, |&(rings, eta, mu, ct, nb)| {
        let m = RingVortexModel::new(RvmConfig { constants: c, rings, blades: nb }).unwrap();
        let (e32, m32, c32) = (eta as f32, mu as f32, ct as f32);
        let s = m.solve(FlightPoint { eta: e32, mu_bar: m32, ct: c32 }, RootChoice::HoverSide);
        let r = reference_model::reference(c, rings as usize, nb as usize).solve(e32 as f64, m32 as f64, c32 as f64);
        ((s.nu as f64 - r.nu).abs(), r.roots.len(), s.status.contains(Status::ROOT_NOT_UNIQUE), s.iterations.rings)
    });
    for rings in [2u8, 3] {
        let sel: Vec<_> = pts.iter().zip(&rows).filter(|(p, _)| p.0 == rings).collect();
        let unique: Vec<_> = sel.iter().filter(|(_, r)| r.1 == 1).collect();
        let (wp, wr) = unique.iter().max_by(|a, b| a.1 .0.total_cmp(&b.1 .0)).map(|x| (x.0, x.1)).unwrap();
        let non_unique = sel.len() - unique.len();
        let flagged = sel.iter().filter(|(_, r)| r.2).count();
        let max_iter = sel.iter().map(|(_, r)| r.3).max().unwrap();
        report::report(
            "rvm_reference",
            &format!(
                "calibrated constants, N = {rings}: {} points; worst |dnu| where unique {:.2e} at eta {:.1}, mu_bar {:.2}, C_T {}, N_b {}; non-unique (reference) {non_unique}, flagged {flagged}; most Newton steps {max_iter}",
                sel.len(), wr.0, wp.1, wp.2, wp.3, wp.4
            ),
        );
        assert!(wr.0 <= BUDGET, "N = {rings}: {}", wr.0);
        assert!(max_iter < rvm::MAX_ITERATIONS);
    }
}
