//! Properties of k_ring the crate's solver relies on: for every ζ, k_ring is largest at x = 0,
//! and k_ring(0, ζ) decreases with ζ — so k_ring(0, δ) bounds every ring's k_ring from above
//! for a core δ (the bracket of (M3)). Checked on the table's own nodes and between them.

use vrs_tables_gen::disk_mean::k_ring_bare;
use vrs_tables_gen::tables::TableId;

#[test]
fn k_ring_is_largest_on_the_axis_and_decreasing_in_zeta() {
    let (xa, za) = TableId::KRing.axes();
    let xs: Vec<f64> = xa.nodes().windows(2).flat_map(|w| [w[0], 0.5 * (w[0] + w[1])]).collect();
    let zs: Vec<f64> = za.nodes().windows(2).flat_map(|w| [w[0], 0.5 * (w[0] + w[1])]).collect();
    let mut prev_axis = f64::INFINITY;
    for &z in &zs {
        let axis = k_ring_bare(0.0, z).value;
        assert!(axis < prev_axis, "k_ring(0, ζ) not decreasing at ζ = {z}");
        prev_axis = axis;
        for &x in &xs[1..] {
            let k = k_ring_bare(x, z).value;
            assert!(k < axis, "k_ring({x}, {z}) = {k} ≥ k_ring(0, {z}) = {axis}");
        }
    }
}
