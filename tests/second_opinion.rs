//! The monitor's second criterion: Johnson 2005's zero-damping region (MODEL.md §7) as the
//! boundary tables carry it, against its closed form evaluated here in f64 from the published
//! constants (V_zN = −0.45, V_zX = −1.5, V_xM = 0.95; NASA TP-2005-213477, Table 4), and as
//! the monitor reports it beside its verdict.
//!
//! The measure is a distance in the (μ̄, η) plane, not |Δη| at equal μ̄: the closed form's
//! entry edge N' = mid + half (1 − (μ̄/V_xM)²)^0.2 turns vertical at V_xM (its slope is
//! infinite there), so in the last 0.015 of μ̄ before the closing point η falls by 0.26 and no
//! table of 12 nodes follows it in η at fixed μ̄; it follows it to within a short distance
//! across the edge, which is what places an alert.

use vrs_monitor::monitor::boundaries::johnson_2005_region;
use vrs_monitor::stability::boundary::BOUNDARY_NODES;
use vrs_monitor::{Inputs, MonitorConfig, Thrust, G};

mod monitors;
mod report;

/// Budget of the distance, in the (μ̄, η) plane, between the table's edges and the closed
/// form's: 0.01 V_h, the boundary tables' own η budget (tests/table_accuracy.rs: an alert
/// placed to within 0.01 V_h of descent rate). The 12 nodes and the 1/8192 quantisation give
/// 0.0076 at worst (the entry edge next to the closing point) by the estimate this budget was
/// set from.
const DISTANCE_BUDGET: f64 = 0.01;

const V_ZN: f64 = -0.45;
const V_ZX: f64 = -1.5;
const V_XM: f64 = 0.95;

/// The closed form (N', X') at μ̄ ∈ [0, V_xM]: at V_xM both are the midpoint.
fn zero_damping(mu_bar: f64) -> (f64, f64) {
    let (mid, half) = (0.5 * (V_ZN + V_ZX), 0.5 * (V_ZN - V_ZX));
    let w = (1.0 - (mu_bar / V_XM).powi(2)).max(0.0);
    (mid + half * w.powf(0.2), mid - half * w.powf(1.5))
}

/// Distance from `p` to the segment a–b.
fn to_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 { (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
    (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
}

/// Distance from `p` to a polyline.
fn to_polyline(p: (f64, f64), line: &[(f64, f64)]) -> f64 {
    line.windows(2).map(|s| to_segment(p, s[0], s[1])).fold(f64::INFINITY, f64::min)
}

/// μ̄ samples of [0, V_xM]: uniform every 1e-4, and ever closer to V_xM (where N' is steepest).
fn samples() -> Vec<f64> {
    let mut v: Vec<f64> = (0..9500).map(|i| i as f64 * 1e-4).collect();
    v.extend((0..=1400).map(|e| V_XM * (1.0 - 10f64.powf(-f64::from(e) / 200.0))));
    v.push(V_XM);
    v
}

/// Both edges both ways: every closed-form point within the budget of the table's polyline,
/// every table node within the budget of the closed form's (a fine polyline of it).
#[test]
fn the_tables_region_is_johnsons_within_its_budget() {
    let t = johnson_2005_region();
    assert!(t.closes && !t.empty);
    assert_eq!(t.mu_bar_max, V_XM as f32, "the region closes at V_xM");
    let mut worst = [0.0f64; 2];
    for (edge, name) in ["entry N'", "exit X'"].iter().enumerate() {
        let pick = |p: (f32, f32)| f64::from(if edge == 0 { p.0 } else { p.1 });
        let table: Vec<(f64, f64)> =
            (0..BOUNDARY_NODES).map(|i| (f64::from(t.node_mu_bar(i)), pick(t.node(i)))).collect();
        let closed: Vec<(f64, f64)> = samples()
            .into_iter()
            .map(|m| {
                let (n, x) = zero_damping(m);
                (m, if edge == 0 { n } else { x })
            })
            .collect();
        let a = closed.iter().map(|p| to_polyline(*p, &table)).fold(0.0, f64::max);
        let b = table.iter().map(|p| to_polyline(*p, &closed)).fold(0.0, f64::max);
        worst[edge] = a.max(b);
        assert!(
            worst[edge] <= DISTANCE_BUDGET,
            "Johnson 2005's {name} edge: the table lies {:.4} from the closed form (budget {DISTANCE_BUDGET})",
            worst[edge]
        );
    }
    report::report(
        "second_opinion",
        &format!(
            "Johnson 2005 region in the tables against its f64 closed form: entry edge within {:.4}, exit edge within {:.4} in the (mu_bar, eta) plane (budget {DISTANCE_BUDGET})",
            worst[0], worst[1]
        ),
    );
}

/// The monitor's `johnson_2005_inside` on a grid over μ̄ 0 … 1.2 × η 0.2 … −2.2 (steps 0.01 and
/// 0.02) at the Dauphin's nominal point, each sample a fresh monitor's first: equal to the f64
/// closed form at every point farther than the budget from its edges (in the plane), whatever
/// the RVM's verdict; false for an unusable sample. Both answers occur and the level is not
/// changed by the second criterion (the verdict agrees with `classify`, the RVM tables alone).
#[test]
fn the_monitor_reports_johnsons_region_beside_its_verdict() {
    let config = MonitorConfig::DAUPHIN;
    let (mass, rho, omega) = (3500.0f32, 1.225f32, 36.65f32);
    let v_h = config.rotor.hover_induced_velocity_m_s(mass * G, rho);
    let closed: Vec<(f64, f64)> = samples().into_iter().map(|m| (m, zero_damping(m).0)).collect();
    let closed_exit: Vec<(f64, f64)> = samples().into_iter().map(|m| (m, zero_damping(m).1)).collect();
    let (mut inside, mut outside, mut near, mut only_johnson, mut only_rvm) = (0, 0, 0, 0, 0);
    for i in 0..=120 {
        for j in 0..=120 {
            let (mu, eta) = (0.01 * f64::from(i), 0.2 - 0.02 * f64::from(j));
            let mut m = monitors::dauphin();
            let o = m.update(
                0.02,
                &Inputs {
                    vx_m_s: mu as f32 * v_h,
                    vz_m_s: eta as f32 * v_h,
                    thrust: Thrust::Weight { mass_kg: mass, load_factor: 1.0 },
                    density_kg_m3: rho,
                    rotor_speed_rad_s: omega,
                },
            );
            // The point as the monitor placed it.
            let p = (f64::from(o.mu_bar), f64::from(o.eta));
            let want = p.0 < V_XM && {
                let (n, x) = zero_damping(p.0);
                p.1 < n && p.1 > x
            };
            let distance = to_polyline(p, &closed).min(to_polyline(p, &closed_exit));
            if distance <= DISTANCE_BUDGET {
                near += 1;
                continue;
            }
            assert_eq!(o.johnson_2005_inside, want, "at mu_bar {:.4}, eta {:.4}", p.0, p.1);
            assert_eq!(o.raw_level, m.classify(o.mu_bar, o.eta), "the second criterion moved the level at {p:?}");
            let rvm = o.criteria.caution.inside;
            if want {
                inside += 1;
            } else {
                outside += 1;
            }
            only_johnson += usize::from(want && !rvm);
            only_rvm += usize::from(!want && rvm);
        }
    }
    assert!(inside > 500 && outside > 500, "{inside} points inside, {outside} outside: the grid misses the region");
    let mut m = monitors::dauphin();
    let bad = Inputs {
        vx_m_s: 0.0,
        vz_m_s: f32::NAN,
        thrust: Thrust::Weight { mass_kg: mass, load_factor: 1.0 },
        density_kg_m3: rho,
        rotor_speed_rad_s: omega,
    };
    assert!(!m.update(0.02, &bad).johnson_2005_inside, "an unusable sample is never inside");
    report::report(
        "second_opinion",
        &format!(
            "monitor's johnson_2005_inside against the closed form: {inside} inside and {outside} outside agree, {near} within {DISTANCE_BUDGET} of an edge not scored; Johnson's region only {only_johnson}, the RVM's Caution only {only_rvm}"
        ),
    );
}
