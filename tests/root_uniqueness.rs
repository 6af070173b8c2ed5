//! Non-unique roots of the ring equation (M3) are flagged however close the pair: at random
//! points of the descent region, wherever the f64 reference finds two or more roots by a fine
//! scan, the crate's stateless solve raises `ROOT_NOT_UNIQUE`. The crate's scan cannot miss
//! a pair: a sub-interval without a sign change is cleared only when the slope bound of F
//! excludes two roots in it, else refined, and a sub-interval still unresolved raises the
//! flag (`RingVortexModel::solve`).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
use vrs_monitor::inflow::params::{RvmConfig, RvmConstants};
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_monitor::Status;
use vrs_tables_gen::reference;

mod reference_model;
mod report;

/// Sub-intervals of the reference's scan of the root's bracket (about 4 wide): pairs down to
/// 0.004 apart are resolved; closer ones are left to the crate (flagged or not, not scored).
const REFERENCE_SCAN: usize = 1000;

/// Every root of (M3) with (M9) by the f64 reference, on [`REFERENCE_SCAN`] sub-intervals.
fn reference_roots(c: RvmConstants, rings: u8, eta: f64, mu: f64, ct: f64) -> Vec<f64> {
    let r = reference_model::reference(c, usize::from(rings), 4);
    let nu0 = reference::p13(eta, mu);
    let delta = r.strength_offset(eta, mu);
    let n = f64::from(rings);
    let k_max = reference::k_ring(0.0, 0.0, r.core_radius) + 1e-9;
    let at = |k: f64| (nu0 + r.k_gamma * delta * n * k) / (1.0 - r.k_gamma * n * k);
    let f = |nu: f64| nu - nu0 - r.k_gamma * (nu + delta) * r.ring_sum(nu, eta, mu, ct);
    reference::scan_roots(f, at(-0.2), at(k_max), REFERENCE_SCAN)
}

/// Points of the descent region where the branches overlap: η −1.9 … −1.1, μ̄ 0 … 0.5, C_T
/// 0.008 … 0.035, N = 2 or 3, the calibrated constants.
fn point() -> impl Strategy<Value = (u8, f32, f32, f32)> {
    (prop_oneof![Just(2u8), Just(3u8)], -1.9f32..-1.1, 0.0f32..0.5, 0.008f32..0.035)
}

#[test]
fn every_resolved_pair_is_flagged() {
    let (multi, flagged_single, points) = (AtomicUsize::new(0), AtomicUsize::new(0), AtomicUsize::new(0));
    let closest = std::sync::Mutex::new(f64::INFINITY);
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner =
        TestRunner::new_with_rng(Config { cases: 300, failure_persistence: None, ..Config::default() }, rng);
    let c = RvmConstants::CALIBRATED;
    let result = runner.run(&point(), |(rings, eta, mu, ct)| {
        let m = RingVortexModel::new(RvmConfig { constants: c, rings, blades: 4 }).expect("valid");
        let s = m.solve(FlightPoint { eta, mu_bar: mu, ct }, RootChoice::HoverSide);
        let roots = reference_roots(c, rings, f64::from(eta), f64::from(mu), f64::from(ct));
        let flagged = s.status.contains(Status::ROOT_NOT_UNIQUE);
        points.fetch_add(1, Relaxed);
        if roots.len() >= 2 {
            multi.fetch_add(1, Relaxed);
            let gap = roots.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
            let mut g = closest.lock().unwrap();
            *g = g.min(gap);
            prop_assert!(
                flagged,
                "N = {rings}, eta {eta}, mu_bar {mu}, C_T {ct}: roots {roots:?}, solve {} ({})",
                s.nu,
                s.status
            );
        } else if flagged {
            flagged_single.fetch_add(1, Relaxed);
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let (multi, extra, points) = (multi.into_inner(), flagged_single.into_inner(), points.into_inner());
    assert!(multi >= 20, "only {multi} of {points} points with several roots: the property says little");
    report::report(
        "root_uniqueness",
        &format!(
            "{points} random points of the descent region: {multi} with several roots by the reference \
             (closest pair {:.4} apart), every one flagged ROOT_NOT_UNIQUE; {extra} flagged where the \
             reference resolves one root (a pair closer than its scan, or a tangency)",
            closest.into_inner().unwrap()
        ),
    );
}
