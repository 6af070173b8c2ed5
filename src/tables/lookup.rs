//! Bicubic Hermite lookup in the generated ring-vortex tables (MODEL.md §3.1).
//!
//! A table stores f, ∂f/∂a, ∂f/∂b and ∂²f/∂a∂b at the nodes of a piecewise-uniform grid
//! (four uniform segments per axis) as i16 with a power-of-two scale. The interpolant is C¹,
//! so the value and both slopes are continuous — the solvers use the slopes for Newton steps
//! and for ν_η, ν_μ.
//!
//! Outside the domain (a > a_max or b > b_max) the tabulated fields are dipole-like far
//! fields, homogeneous of degree −3: the lookup scales along the ray from the origin,
//! f(p) = t⁻³ f(p / t) with t = max(a / a_max, b / b_max), and reports that it left the domain.
//! Below b_min (never, for a validated core) the lookup clamps b and reports it.

use crate::support::limits::clamp;

/// One uniform piece of an axis.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Segment {
    /// First node of the piece.
    pub start: f32,
    /// Cell width.
    pub step: f32,
    /// 1 / step.
    pub inv_step: f32,
    /// Index of the piece's first cell on the whole axis.
    pub first_cell: usize,
    /// Number of cells.
    pub cells: usize,
}

/// Number of segments of every axis.
pub const SEGMENTS: usize = 4;

/// A piecewise-uniform table axis.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Axis {
    /// The pieces, in increasing order, each starting where the previous ends.
    pub segments: [Segment; SEGMENTS],
    /// First node.
    pub min: f32,
    /// Last node.
    pub max: f32,
    /// Number of nodes.
    pub nodes: usize,
}

/// A cell found on an axis: first node index, cell width and position t ∈ [0, 1] in it.
#[derive(Clone, Copy, Debug)]
struct Cell {
    index: usize,
    width: f32,
    t: f32,
}

impl Axis {
    /// Coordinate of node `i` (the last node for `i` past the end).
    pub fn node(&self, i: usize) -> f32 {
        let mut v = self.max;
        for s in self.segments.iter().rev() {
            if i >= s.first_cell && i <= s.first_cell + s.cells {
                v = s.start + s.step * (i - s.first_cell) as f32;
            }
        }
        v
    }

    /// Cell of `v`, which the caller has clamped to [min, max]. `SEGMENTS` comparisons.
    fn locate(&self, v: f32) -> Cell {
        // The last piece starting at or below v (the first otherwise): its index, then its
        // fields read once.
        let mut k = 0;
        for (j, s) in self.segments.iter().enumerate().skip(1) {
            if v >= s.start {
                k = j;
            }
        }
        let seg = self.segments[k.min(SEGMENTS - 1)];
        let u = (v - seg.start) * seg.inv_step;
        // u ≥ 0 (v ≥ seg.start), so truncation is the floor; `as` saturates (and maps NaN to
        // 0): no panic, index stays in the segment.
        let i = u as usize;
        let i = if i >= seg.cells { seg.cells - 1 } else { i };
        Cell { index: seg.first_cell + i, width: seg.step, t: u - i as f32 }
    }
}

/// Node data of a table (see the generated file for grids, errors and CRC).
#[derive(Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct HermiteTable {
    /// First axis (x for k_ring, ρ for the ring field), in rotor radii.
    pub a: Axis,
    /// Second axis: effective axial offset ζ = sqrt(z² + δ²), in rotor radii.
    pub b: Axis,
    /// f at the nodes (row-major, b fastest), scaled by `scale[0]`.
    pub f: &'static [i16],
    /// ∂f/∂a, scaled by `scale[1]`.
    pub fa: &'static [i16],
    /// ∂f/∂b, scaled by `scale[2]`.
    pub fb: &'static [i16],
    /// ∂²f/∂a∂b, scaled by `scale[3]`.
    pub fab: &'static [i16],
    /// Value of one least significant bit of each array.
    pub scale: [f32; 4],
    /// Smallest node value.
    pub min_value: f32,
    /// Largest node value.
    pub max_value: f32,
    /// Worst interpolation error of this table against the f64 function, measured by the
    /// generator on a 6 × 6 sub-grid of every cell.
    pub max_error: f32,
    /// CRC-32 (ISO-HDLC) of f, fa, fb, fab as little-endian bytes.
    pub crc32: u32,
}

/// A table value with its slopes.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Sample {
    /// f(a, b).
    pub value: f32,
    /// ∂f/∂a.
    pub d_a: f32,
    /// ∂f/∂b.
    pub d_b: f32,
    /// The point was outside the tabulated domain (far-field scaling or clamping used).
    pub outside: bool,
}

/// Cubic Hermite basis (h00, h10, h01, h11) and its derivatives in t.
fn basis(t: f32) -> ([f32; 4], [f32; 4]) {
    let t2 = t * t;
    let t3 = t2 * t;
    (
        [2.0 * t3 - 3.0 * t2 + 1.0, t3 - 2.0 * t2 + t, -2.0 * t3 + 3.0 * t2, t3 - t2],
        [6.0 * t2 - 6.0 * t, 3.0 * t2 - 4.0 * t + 1.0, -6.0 * t2 + 6.0 * t, 3.0 * t2 - 2.0 * t],
    )
}

fn node(arr: &[i16], k: usize, scale: f32) -> f32 {
    // `get` keeps the lookup free of panicking paths; indices are in range by construction.
    f32::from(arr.get(k).copied().unwrap_or(0)) * scale
}

/// The two nodes k, k + 1 of `arr` (adjacent in b), scaled (0 past the end: unreachable).
fn pair(arr: &[i16], k: usize, scale: f32) -> (f32, f32) {
    match arr.get(k..k + 2) {
        Some(&[p, q]) => (f32::from(p) * scale, f32::from(q) * scale),
        _ => (0.0, 0.0),
    }
}

impl HermiteTable {
    /// Interpolated value and slopes at (a, b) with a ≥ 0 inside [a.min, a.max] × [b.min, b.max]
    /// (clamped otherwise), in tensor-product form: for each of the cell's two a-columns the
    /// cubic in b of f and of ∂f/∂a (and their b-slopes), then the cubic in a of those.
    /// `SLOPES = false` skips the slope sums.
    fn interpolate<const SLOPES: bool>(&self, a: f32, b: f32) -> Sample {
        let ca = self.a.locate(clamp(a, self.a.min, self.a.max));
        let cb = self.b.locate(clamp(b, self.b.min, self.b.max));
        let (pa, qa) = basis(ca.t);
        let (pb, qb) = basis(cb.t);
        let [s0, s1, s2, s3] = self.scale;
        let (ha, hb) = (ca.width, cb.width);
        // b-weights: value at node j, slope at node j (× h), for the value and for d/db.
        let (wb0, wdb0, wb1, wdb1) = (pb[0], pb[1] * hb, pb[2], pb[3] * hb);
        let (ub0, udb0, ub1, udb1) = (qb[0], qb[1] * hb, qb[2], qb[3] * hb);
        let nb = self.b.nodes;
        // Per a-column: g = f(b), ga = ∂f/∂a(b), and with SLOPES their d/dt_b.
        let column = |i: usize| {
            let k = i * nb + cb.index;
            let (f0, f1) = pair(self.f, k, s0);
            let (a0, a1) = pair(self.fa, k, s1);
            let (b0, b1) = pair(self.fb, k, s2);
            let (c0, c1) = pair(self.fab, k, s3);
            let g = f0 * wb0 + b0 * wdb0 + f1 * wb1 + b1 * wdb1;
            let ga = a0 * wb0 + c0 * wdb0 + a1 * wb1 + c1 * wdb1;
            let (gb, gab) = if SLOPES {
                (f0 * ub0 + b0 * udb0 + f1 * ub1 + b1 * udb1, a0 * ub0 + c0 * udb0 + a1 * ub1 + c1 * udb1)
            } else {
                (0.0, 0.0)
            };
            (g, ga, gb, gab)
        };
        let (g0, ga0, gb0, gab0) = column(ca.index);
        let (g1, ga1, gb1, gab1) = column(ca.index + 1);
        let (wa0, wda0, wa1, wda1) = (pa[0], pa[1] * ha, pa[2], pa[3] * ha);
        let v = g0 * wa0 + ga0 * wda0 + g1 * wa1 + ga1 * wda1;
        if !SLOPES {
            return Sample { value: v, d_a: 0.0, d_b: 0.0, outside: false };
        }
        let (ua0, uda0, ua1, uda1) = (qa[0], qa[1] * ha, qa[2], qa[3] * ha);
        // d/dt on each axis, then / h: the slopes in physical units.
        let va = g0 * ua0 + ga0 * uda0 + g1 * ua1 + ga1 * uda1;
        let vb = gb0 * wa0 + gab0 * wda0 + gb1 * wa1 + gab1 * wda1;
        Sample { value: v, d_a: va / ha, d_b: vb / hb, outside: false }
    }

    /// Bounds (min f, max f, max |∂f/∂b|) over the cells that (a, b) can visit for a fixed and
    /// b ∈ [b_lo, b_hi]: the extreme node values of the a-cell's two columns over the rows of
    /// those b-cells. None when the range leaves the tabulated domain. (Node extremes; callers
    /// add a margin for the interpolant's overshoot between nodes.)
    pub fn node_bounds(&self, a: f32, b_lo: f32, b_hi: f32) -> Option<(f32, f32, f32)> {
        if !(a >= self.a.min && a <= self.a.max && b_hi <= self.b.max) {
            return None;
        }
        let i = self.a.locate(a).index;
        let j_lo = self.b.locate(clamp(b_lo, self.b.min, self.b.max)).index;
        let j_hi = self.b.locate(clamp(b_hi, self.b.min, self.b.max)).index + 1;
        let nb = self.b.nodes;
        let (mut f_min, mut f_max, mut fb_max) = (f32::INFINITY, f32::NEG_INFINITY, 0.0_f32);
        for j in 0..nb {
            if j < j_lo || j > j_hi {
                continue;
            }
            for k in [i * nb + j, (i + 1) * nb + j] {
                let f = node(self.f, k, self.scale[0]);
                let fb = libm::fabsf(node(self.fb, k, self.scale[2]));
                f_min = if f < f_min { f } else { f_min };
                f_max = if f > f_max { f } else { f_max };
                fb_max = if fb > fb_max { fb } else { fb_max };
            }
        }
        Some((f_min, f_max, fb_max))
    }

    /// f(a, b) and its slopes for a ≥ 0, b ≥ 0 (finite). Inside the domain: bicubic Hermite.
    /// Beyond a.max or b.max: far-field scaling f = t⁻³ f(a/t, b/t) along the ray from the
    /// origin, continuous with the table at the domain's edge. Below b.min: clamped.
    pub fn lookup(&self, a: f32, b: f32) -> Sample {
        self.lookup_with::<true>(a, b)
    }

    /// [`HermiteTable::lookup`] without the slopes (`d_a`, `d_b` are 0): for callers that need
    /// the value only.
    pub fn lookup_value(&self, a: f32, b: f32) -> Sample {
        self.lookup_with::<false>(a, b)
    }

    fn lookup_with<const SLOPES: bool>(&self, a: f32, b: f32) -> Sample {
        let ta = a / self.a.max;
        let tb = b / self.b.max;
        let inside = ta <= 1.0 && tb <= 1.0;
        // Face of the domain the ray leaves through; dt/da, dt/db (inside: the point itself).
        let (t, dt_da, dt_db) = if ta >= tb { (ta, 1.0 / self.a.max, 0.0) } else { (tb, 0.0, 1.0 / self.b.max) };
        let (u, v) = if inside { (a, b) } else { (a / t, b / t) };
        // One interpolation for both cases (one inlined copy).
        let g = self.interpolate::<SLOPES>(u, v);
        if inside {
            return Sample { outside: b < self.b.min, ..g };
        }
        let inv_t = 1.0 / t;
        let inv_t3 = inv_t * inv_t * inv_t;
        // u = a/t, v = b/t: du/da = 1/t − a dt/da / t², etc.
        let du_da = inv_t - u * inv_t * dt_da;
        let du_db = -u * inv_t * dt_db;
        let dv_da = -v * inv_t * dt_da;
        let dv_db = inv_t - v * inv_t * dt_db;
        let value = inv_t3 * g.value;
        Sample {
            value,
            d_a: inv_t3 * (g.d_a * du_da + g.d_b * dv_da) - 3.0 * value * inv_t * dt_da,
            d_b: inv_t3 * (g.d_a * du_db + g.d_b * dv_db) - 3.0 * value * inv_t * dt_db,
            outside: true,
        }
    }
}
