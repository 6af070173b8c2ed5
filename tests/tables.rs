//! The generated tables against the f64 generator: golden values, self-check CRC, the
//! interpolation error budget (≤ 1e-3, MODEL.md §3.1), slopes, and the far-field behaviour.

use vrs_monitor::inflow::rings::k_ring;
use vrs_monitor::tables::generated::{K_RING, K_RING_GOLDEN, RING_FIELD, RING_FIELD_GOLDEN};
use vrs_monitor::tables::lookup::HermiteTable;
use vrs_tables_gen::disk_mean::{k_ring_bare, MODEL_MD_K_RING_VALUES, PAPER_CORE_RADIUS};
use vrs_tables_gen::reference;
use vrs_tables_gen::ring_field::ring_axial_velocity;
use vrs_tables_gen::tables::crc32_of;

mod report;

/// The interpolation budget of MODEL.md §3.1.
const BUDGET: f64 = 1e-3;

#[test]
fn crc_of_the_shipped_data_matches_the_header() {
    for t in [&K_RING, &RING_FIELD] {
        assert_eq!(
            crc32_of(&[t.f, t.fa, t.fb, t.fab]),
            t.crc32,
            "table data and its CRC disagree: regenerate the tables"
        );
    }
}

#[test]
fn golden_values_within_budget() {
    for (table, golden) in [(&K_RING, &K_RING_GOLDEN[..]), (&RING_FIELD, &RING_FIELD_GOLDEN[..])] {
        for &[a, zeta, want] in golden {
            let got = table.lookup(a, zeta).value;
            assert!((got - want).abs() as f64 <= BUDGET, "({a}, {zeta}): table {got}, golden {want}");
        }
    }
}

/// MODEL.md §3.1: k_ring(0, 0) = 0.750 ± 0.001 and the other reference values within 2e-3,
/// with the paper's core, through the crate's public k_ring (table + core handling); also
/// against the f64 quadrature itself at the budget.
#[test]
fn model_md_reference_values() {
    let core = PAPER_CORE_RADIUS as f32;
    let k00 = k_ring(0.0, 0.0, core).value;
    assert!((k00 - 0.750).abs() <= 1e-3, "k_ring(0, 0) = {k00}");
    for (x, z, want) in MODEL_MD_K_RING_VALUES.into_iter().skip(1) {
        let (x, z, want) = (x as f32, z as f32, want as f32);
        let got = k_ring(x, z, core).value;
        assert!((got - want).abs() <= 2e-3, "k_ring({x}, {z}) = {got}, MODEL.md {want}");
        // Symmetry: k_ring is even in x and z.
        assert_eq!(k_ring(-x, -z, core).value, got);
        let exact = reference::k_ring(x as f64, z as f64, PAPER_CORE_RADIUS);
        assert!((got as f64 - exact).abs() <= BUDGET, "k_ring({x}, {z}) = {got}, f64 {exact}");
    }
}

/// The ring field against an independent closed form (not the generator's quadrature): on the
/// ring's axis the disk mean is Maxwell's coaxial mutual inductance (tables/gen's `coaxial`,
/// its elliptic integrals by the AGM). The generator's quadrature matches it to 1e-11 (its
/// pieces' error target is 1e-13 each), the crate's table T1 within the interpolation budget
/// (1e-3), over ζ from the table's smallest to 20 ring radii; far away both decay as the
/// dipole's 1/(2 ζ³) (to 1 % at ζ = 20).
#[test]
fn the_coaxial_ring_field_is_maxwells_closed_form() {
    use vrs_tables_gen::coaxial::{elliptic_agm, k_ring_coaxial};
    // K(0) = E(0) = π/2; K and E at k = sin 45°: 1.854074677301372, 1.350643881047675 (DLMF 19.6,
    // A&S table 17.1).
    let (k0, e0) = elliptic_agm(0.0);
    assert!((k0 - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && (e0 - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    let (k45, e45) = elliptic_agm(std::f64::consts::FRAC_1_SQRT_2);
    assert!((k45 - 1.854_074_677_301_372).abs() < 1e-14 && (e45 - 1.350_643_881_047_675).abs() < 1e-14);
    let zeta_min = f64::from(K_RING.b.min);
    let (mut worst_gen, mut worst_table) = (0.0f64, 0.0f64);
    for i in 0..=400 {
        let zeta = zeta_min * (20.0 / zeta_min).powf(i as f64 / 400.0);
        let exact = k_ring_coaxial(zeta);
        worst_gen = worst_gen.max((k_ring_bare(0.0, zeta).value - exact).abs());
        if zeta <= f64::from(K_RING.b.max) {
            worst_table = worst_table.max((f64::from(K_RING.lookup(0.0, zeta as f32).value) - exact).abs());
        }
    }
    assert!(worst_gen <= 1e-11, "the generator's quadrature is {worst_gen:.2e} off the closed form on the axis");
    assert!(worst_table <= BUDGET, "T1 is {worst_table:.2e} off the closed form on the axis");
    let dipole = 1.0 / (2.0 * 20.0f64.powi(3));
    assert!((k_ring_coaxial(20.0) / dipole - 1.0).abs() < 0.01);
    report::report(
        "tables",
        &format!("ring field on the axis vs Maxwell's closed form: quadrature {worst_gen:.1e}, T1 {worst_table:.1e} (budget 1e-3)"),
    );
}

/// Deterministic pseudo-random points (xorshift), so the test needs no RNG crate.
fn points(n: usize, seed: u64) -> impl Iterator<Item = (f64, f64)> {
    let mut s = seed;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n).map(move |_| (next(), next()))
}

fn check_budget(table: &HermiteTable, exact: impl Fn(f64, f64) -> f64, n: usize) {
    let (a0, a1) = (table.a.min as f64, table.a.max as f64);
    let (b0, b1) = (table.b.min as f64, table.b.max as f64);
    let mut worst = (0.0, 0.0, 0.0);
    for (u, v) in points(n, 0x9E37_79B9_7F4A_7C15) {
        let (a, b) = (a0 + u * (a1 - a0), b0 + v * (b1 - b0));
        let e = (table.lookup(a as f32, b as f32).value as f64 - exact(a, b)).abs();
        if e > worst.0 {
            worst = (e, a, b);
        }
    }
    report::report(
        "tables",
        &format!(
            "worst table error {:.2e} at ({:.4}, {:.4}) over {n} random points (budget 1e-3)",
            worst.0, worst.1, worst.2
        ),
    );
    assert!(worst.0 <= BUDGET, "table error {:.2e} at ({}, {}) exceeds 1e-3", worst.0, worst.1, worst.2);
}

#[test]
fn k_ring_table_error_within_budget_at_random_points() {
    check_budget(&K_RING, |x, z| k_ring_bare(x, z).value, 4000);
}

#[test]
fn ring_field_table_error_within_budget_at_random_points() {
    check_budget(&RING_FIELD, ring_axial_velocity, 20000);
}

/// The slopes of the C¹ interpolant against f64 central differences of the exact function.
/// Tolerance: 2 % of the slope plus 2e-2 absolute — the slope of a cubic interpolant carries
/// one order of h less accuracy than its value (≈ budget / h with h ≈ 0.05–0.9).
#[test]
fn k_ring_slopes_match_finite_differences() {
    let h = 1e-5;
    let f = |x: f64, z: f64| k_ring_bare(x, z).value;
    for (u, v) in points(400, 7) {
        let (x, z) = (0.05 + 4.9 * u, 0.08 + 4.9 * v);
        let s = K_RING.lookup(x as f32, z as f32);
        let dx = (f(x + h, z) - f(x - h, z)) / (2.0 * h);
        let dz = (f(x, z + h) - f(x, z - h)) / (2.0 * h);
        assert!((s.d_a as f64 - dx).abs() <= 0.02 * dx.abs() + 2e-2, "∂k/∂x at ({x}, {z}): {} vs {dx}", s.d_a);
        assert!((s.d_b as f64 - dz).abs() <= 0.02 * dz.abs() + 2e-2, "∂k/∂ζ at ({x}, {z}): {} vs {dz}", s.d_b);
    }
}

/// Outside the domain: continuous at the edge, and |p|⁻³ decay (the ring is a dipole far
/// away), within the budget of the exact value at 1.5× and 3× the domain size.
#[test]
fn far_field_is_continuous_and_decays() {
    let xm = K_RING.a.max;
    for &z in &[0.1_f32, 1.0, 3.0] {
        let inside = K_RING.lookup(xm * (1.0 - 1e-6), z).value;
        let outside = K_RING.lookup(xm * (1.0 + 1e-6), z);
        assert!(outside.outside);
        assert!((inside - outside.value).abs() < 1e-5, "discontinuity at x = x_max, z = {z}");
    }
    for &(x, z) in &[(7.5_f64, 0.2_f64), (0.0, 7.5), (6.0, 6.0), (15.0, 1.0), (1.0, 15.0)] {
        let got = K_RING.lookup(x as f32, z as f32);
        let exact = k_ring_bare(x, z).value;
        assert!(got.outside);
        assert!((got.value as f64 - exact).abs() <= BUDGET, "far field ({x}, {z}): {} vs {exact}", got.value);
    }
}
