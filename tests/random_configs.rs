//! Properties over random valid configurations (rotor, RVM constants, nominal
//! mass and density across the accepted ranges): the Warning region lies inside the Caution
//! region at every node of the Caution table and at points between nodes, and every ν the
//! full solver returns without `NOT_CONVERGED` solves (M3) by the f64 reference (quadrature,
//! no tables) within the table budget.

use proptest::prelude::*;
use vrs_monitor::inflow::params::{RvmConfig, RvmConstants};
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_monitor::stability::boundary::BOUNDARY_NODES;
use vrs_monitor::Status;
use vrs_monitor::{
    AlertLevel, BoundaryTables, ConfigError, Inputs, Monitor, MonitorConfig, OperatingRange, Rotor, Thrust, G,
};
use vrs_tables_gen::reference::p13;

mod reference_model;
mod report;

/// A configuration: the rotor, constants, and the nominal C_T (mass follows from it).
#[derive(Clone, Debug)]
struct Case {
    rotor: Rotor,
    constants: RvmConstants,
    ct: f32,
    density: f32,
}

fn case() -> impl Strategy<Value = Case> {
    (
        (0.3f32..15.0, 2u8..=12, 0.01f32..0.3, 2.0f32..7.0, -0.5f32..0.2, 100.0f32..250.0),
        // Half the constants across their whole ranges, half with strong, widely spaced rings
        // (where regions and multiple roots are common).
        prop_oneof![
            (0.0f32..1.0, 0.5f32..5.0, -3.0f32..-0.5, 0.01f32..1.0, 0.25f32..16.0),
            (0.15f32..0.4, 0.5f32..5.0, -2.0f32..-0.8, 0.03f32..0.5, 1.0f32..16.0),
        ],
        (0.001f32..0.04, 0.3f32..1.5, 0.0f32..1.0, 0.0f32..0.5, 0.5f32..1.0),
    )
        .prop_map(
            |(
                (radius_m, blades, solidity, lift, twist_rad, tip),
                (k, nu_peak, eta_peak, core, spacing),
                (ct, density, axial_strength, in_plane_age_offset, in_plane_transport),
            )| {
                Case {
                    rotor: Rotor {
                        radius_m,
                        blades,
                        solidity,
                        lift_slope_per_rad: lift,
                        twist_rad,
                        rotor_speed_rad_s: tip / radius_m,
                    },
                    constants: RvmConstants {
                        k_gamma: k,
                        nu_peak,
                        eta_peak,
                        core_radius: core.max(vrs_monitor::inflow::params::range::CORE_RADIUS.0),
                        spacing_factor: spacing,
                        axial_strength,
                        in_plane_age_offset,
                        in_plane_transport,
                    },
                    ct,
                    density,
                }
            },
        )
}

fn config(c: &Case) -> MonitorConfig {
    let r = &c.rotor;
    let tip = r.rotor_speed_rad_s * r.radius_m;
    let mass = c.ct * c.density * r.disk_area_m2() * tip * tip / G;
    MonitorConfig {
        rotor: c.rotor,
        constants: c.constants,
        nominal_mass_kg: mass,
        nominal_density_kg_m3: c.density,
        // An envelope about the nominal condition: ±10 % in mass, the nominal density, level
        // flight, nominal rotor speed.
        operating: OperatingRange {
            mass_kg: (0.9 * mass, 1.1 * mass),
            density_kg_m3: (c.density, c.density),
            load_factor: (1.0, 1.0),
            rotor_speed_fraction: (1.0, 1.0),
        },
        ..MonitorConfig::DAUPHIN
    }
}

use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

/// Runs `cases` random cases of `strategy` through `check`, from a fixed seed (so that the
/// counts asserted below are reproducible); fails on the first failing case (shrunk), and
/// returns how many cases `check` reported as checked (not skipped).
fn run<S: Strategy>(cases: u32, strategy: S, check: impl Fn(S::Value) -> Result<bool, TestCaseError>) -> usize
where
    S::Value: std::fmt::Debug,
{
    let checked = AtomicUsize::new(0);
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(Config { cases, ..Config::default() }, rng);
    let result = runner.run(&strategy, |v| {
        if check(v)? {
            checked.fetch_add(1, Relaxed);
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    checked.into_inner()
}

/// Warning ⊆ Caution: at each C_T node of the tables and each node of its Caution table the
/// Caution interval holds the Warning interval (exactly: the hull is built at those nodes);
/// at 41 × 9 points of the Warning region at the nominal C_T (between C_T nodes, where the
/// tables are interpolated) the Caution table alone holds the point or misses it by at most
/// the tables' η budget (0.01), and the monitor's Caution criteria say inside with a descent
/// margin of 0, an exit speed at least Warning's and a raw Warning. At least 16 of the random
/// configurations must have a Warning region, and 1 000 points lie inside one (else the
/// property says little).
#[test]
fn warning_lies_inside_caution() {
    let (with_region, points, outside) = (AtomicUsize::new(0), AtomicUsize::new(0), AtomicUsize::new(0));
    let n = 160;
    let accepted = run(n, case(), |c| {
        let cfg = config(&c);
        let Ok(tables) = BoundaryTables::compute(&cfg.rotor, cfg.constants, cfg.ct_range()) else {
            return Ok(false);
        };
        let m = match Monitor::new(cfg, &tables) {
            Ok(m) => m,
            // Refused configurations are the typed errors' business, not this property's.
            Err(
                ConfigError::Rotor(_)
                | ConfigError::Model(_)
                | ConfigError::OutOfRange { .. }
                | ConfigError::UnstableNearHover { .. },
            ) => return Ok(false),
            Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
        };
        for node in 0..vrs_monitor::CT_NODES {
            let (w, k) = (tables.node(node).warning, tables.node(node).caution);
            for i in 0..BOUNDARY_NODES {
                let mu = k.node_mu_bar(i);
                if let Some((e2, x2)) = w.interval(mu) {
                    let n = k.node(i);
                    prop_assert!(
                        n.0 >= e2 && n.1 <= x2,
                        "C_T node {node}, node {i} mu_bar {mu}: N=2 ({e2}, {x2}), caution {n:?}"
                    );
                }
            }
        }
        let w = m.boundaries().warning;
        if !w.empty {
            with_region.fetch_add(1, Relaxed);
        }
        // Between the Caution table's nodes its interpolated interval may not hold the Warning
        // interval exactly (the monitor then counts a Warning point as inside Caution too). The
        // Caution table alone leaves a Warning point out by at most the tables' η budget (0.01):
        // anything more would be a Caution region that does not nest, hidden by the monitor's
        // rule. And the rule itself: a point inside Warning is inside Caution with a descent
        // margin of exactly 0 and an exit speed at least Warning's.
        let k = m.boundaries().caution;
        let vh = cfg.rotor.hover_induced_velocity_m_s(cfg.nominal_mass_kg * G, cfg.nominal_density_kg_m3);
        for i in 0..=40 {
            let mu = w.mu_bar_max * i as f32 / 40.0;
            let Some((e2, x2)) = w.interval(mu) else { continue };
            for j in 1..10 {
                let eta = x2 + (e2 - x2) * j as f32 / 10.0;
                if !k.contains(mu, eta) {
                    let out = k.interval(mu).map_or(f32::INFINITY, |(e3, x3)| (eta - e3).max(x3 - eta).max(0.0));
                    outside.fetch_add(1, Relaxed);
                    prop_assert!(out <= 0.01, "mu_bar {mu}, eta {eta}: Warning {out} outside the Caution table");
                }
                let input = Inputs {
                    vx_m_s: mu * vh,
                    vz_m_s: eta * vh,
                    thrust: Thrust::Weight { mass_kg: cfg.nominal_mass_kg, load_factor: 1.0 },
                    density_kg_m3: cfg.nominal_density_kg_m3,
                    rotor_speed_rad_s: cfg.rotor.rotor_speed_rad_s,
                };
                let o = m.clone().update(0.02, &input);
                let (cw, cc) = (&o.criteria.warning, &o.criteria.caution);
                if cw.inside {
                    points.fetch_add(1, Relaxed);
                    prop_assert!(cc.inside && cc.descent_margin_m_s == Some(0.0), "mu_bar {mu}, eta {eta}: {o:?}");
                    if let (Some(a), Some(b)) = (cc.forward_speed_to_exit_m_s, cw.forward_speed_to_exit_m_s) {
                        prop_assert!(a >= b, "mu_bar {mu}, eta {eta}: Caution exit {a} < Warning exit {b}");
                    }
                    prop_assert_eq!(o.raw_level, AlertLevel::Warning);
                }
            }
        }
        Ok(true)
    });
    let (with_region, points, outside) = (with_region.into_inner(), points.into_inner(), outside.into_inner());
    report::report(
        "random_configs",
        &format!(
            "Warning inside Caution: {n} random configurations, {accepted} accepted, {with_region} with a Warning \
             region; {points} Warning points, {outside} of them outside the Caution table alone (each within 0.01)"
        ),
    );
    assert!(with_region >= 16, "only {with_region} of {n} configurations have a Warning region");
    assert!(points >= 1000, "only {points} points inside a Warning region were tried");
}

/// Every ν the full solver returns unflagged solves (M3) by the f64 reference: |F_ref(ν)| ≤
/// k_Γ ν N · 1e-3 (the table budget of MODEL.md §3.1 per ring) + 2e-5 ν0 (the solver's residual
/// tolerance and the (P13) solve), at points across the descent range, with `HoverSide` and
/// with `Near` from an arbitrary previous root. Reports how many were not unique.
#[test]
fn unflagged_roots_solve_the_ring_equation() {
    let (solves, not_unique, flagged) = (AtomicUsize::new(0), AtomicUsize::new(0), AtomicUsize::new(0));
    let eta = prop_oneof![-3.0f32..0.5, -2.0f32..-1.0];
    let points = proptest::collection::vec((eta, prop_oneof![0.0f32..1.5, 0.0f32..0.1], 0.2f32..5.0), 6);
    run(128, (case(), 2u8..=3, points), |(c, rings, points)| {
        let Ok(model) = RingVortexModel::new(RvmConfig { constants: c.constants, rings, blades: c.rotor.blades })
        else {
            return Ok(false);
        };
        let reference = reference_model::reference(c.constants, rings.into(), c.rotor.blades.into());
        for (eta, mu_bar, near) in points {
            for choice in [RootChoice::HoverSide, RootChoice::Near(near)] {
                let p = FlightPoint { eta, mu_bar, ct: c.ct };
                let s = model.solve(p, choice);
                solves.fetch_add(1, Relaxed);
                if s.status.contains(Status::ROOT_NOT_UNIQUE) {
                    not_unique.fetch_add(1, Relaxed);
                }
                if s.status.contains(Status::NOT_CONVERGED) {
                    flagged.fetch_add(1, Relaxed);
                    continue;
                }
                let (e, m, ct, nu) = (f64::from(eta), f64::from(mu_bar), f64::from(c.ct), f64::from(s.nu));
                let nu0 = p13(e, m);
                let k = f64::from(c.constants.k_gamma);
                let delta = reference.strength_offset(e, m);
                let f = nu - nu0 - k * (nu + delta) * reference.ring_sum(nu, e, m, ct);
                let tol = k * (nu + delta.abs()) * f64::from(rings) * 1e-3 + 2e-5 * nu0;
                prop_assert!(
                    f.abs() <= tol,
                    "{choice:?} at {p:?}: nu {nu}, |F| {:.2e} > {tol:.2e} ({:?})",
                    f.abs(),
                    s.status
                );
            }
        }
        Ok(true)
    });
    let (solves, not_unique, flagged) = (solves.into_inner(), not_unique.into_inner(), flagged.into_inner());
    report::report(
        "random_configs",
        &format!("(M3) residual vs f64 reference: {solves} solves, {not_unique} at non-unique points, {flagged} flagged not converged"),
    );
    assert!(not_unique > 0, "no non-unique point was reached: the Near path went untested");
    // A solve flagged NOT_CONVERGED is not held to the residual; the flag is documented as not
    // seen on the proven grid, so over random configurations it stays rare: at most 1 % of the
    // solves (else the property would be held on a shrinking sample).
    assert!(flagged * 100 <= solves, "{flagged} of {solves} solves flagged not converged (at most 1 %)");
}
