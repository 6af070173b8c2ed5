//! Piecewise-uniform table axes and the bicubic Hermite scheme shared (in f64 here, in f32
//! in the crate) by every generated table.
//!
//! An axis is a list of uniform segments; nodes are the segment ends and the points between.
//! Lookup in the crate needs no search: `SEGMENTS` comparisons, then one multiply.

/// Segments of every axis (the crate's lookup loop runs exactly this many comparisons).
pub const SEGMENTS: usize = 4;

/// One uniform piece of an axis: from `start`, `cells` cells of width `step`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub start: f64,
    pub step: f64,
    pub cells: usize,
}

impl Segment {
    pub fn end(&self) -> f64 {
        self.start + self.step * self.cells as f64
    }
}

/// A piecewise-uniform axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    pub name: &'static str,
    pub segments: Vec<Segment>,
}

impl Axis {
    /// Builds an axis from breakpoints and cell counts per piece (exactly `SEGMENTS` pieces).
    pub fn new(name: &'static str, breaks: &[f64], cells: &[usize]) -> Axis {
        assert_eq!(breaks.len(), cells.len() + 1);
        assert_eq!(cells.len(), SEGMENTS);
        let segments = cells
            .iter()
            .enumerate()
            .map(|(i, &n)| Segment { start: breaks[i], step: (breaks[i + 1] - breaks[i]) / n as f64, cells: n })
            .collect();
        Axis { name, segments }
    }

    pub fn min(&self) -> f64 {
        self.segments[0].start
    }

    pub fn max(&self) -> f64 {
        self.segments.last().map(Segment::end).unwrap_or(0.0)
    }

    /// Node coordinates, in order (segment ends shared).
    pub fn nodes(&self) -> Vec<f64> {
        let mut v = vec![self.min()];
        for s in &self.segments {
            for i in 1..=s.cells {
                v.push(s.start + s.step * i as f64);
            }
        }
        v
    }

    pub fn len(&self) -> usize {
        1 + self.segments.iter().map(|s| s.cells).sum::<usize>()
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    /// Cell index (first node), cell width and fractional position of `v` (clamped to the axis).
    pub fn locate(&self, v: f64) -> (usize, f64, f64) {
        let v = v.clamp(self.min(), self.max());
        let mut offset = 0;
        for (k, s) in self.segments.iter().enumerate() {
            if v < s.end() || k + 1 == self.segments.len() {
                let t = (v - s.start) / s.step;
                let i = (t.floor() as usize).min(s.cells - 1);
                return (offset + i, s.step, t - i as f64);
            }
            offset += s.cells;
        }
        unreachable!()
    }
}

/// Node data of a bicubic Hermite table: value and the derivatives ∂/∂a, ∂/∂b, ∂²/∂a∂b,
/// row-major with the second axis fastest.
#[derive(Clone, Debug, PartialEq)]
pub struct HermiteTable {
    pub a: Axis,
    pub b: Axis,
    pub f: Vec<f64>,
    pub fa: Vec<f64>,
    pub fb: Vec<f64>,
    pub fab: Vec<f64>,
}

/// Cubic Hermite basis at t ∈ [0, 1]: (h00, h10, h01, h11).
pub fn hermite_basis(t: f64) -> [f64; 4] {
    let t2 = t * t;
    let t3 = t2 * t;
    [2.0 * t3 - 3.0 * t2 + 1.0, t3 - 2.0 * t2 + t, -2.0 * t3 + 3.0 * t2, t3 - t2]
}

impl HermiteTable {
    /// Tabulates `node(a, b)` = (f, f_a, f_b, f_ab) on the grid (in parallel).
    pub fn build(a: Axis, b: Axis, node: impl Fn(f64, f64) -> [f64; 4] + Sync) -> HermiteTable {
        let points: Vec<(f64, f64)> =
            a.nodes().into_iter().flat_map(|x| b.nodes().into_iter().map(move |z| (x, z))).collect();
        let rows = crate::tables::parallel_map(&points, |&(x, z)| node(x, z));
        HermiteTable {
            a,
            b,
            f: rows.iter().map(|r| r[0]).collect(),
            fa: rows.iter().map(|r| r[1]).collect(),
            fb: rows.iter().map(|r| r[2]).collect(),
            fab: rows.iter().map(|r| r[3]).collect(),
        }
    }

    /// Bicubic Hermite interpolation at (va, vb), clamped to the domain.
    pub fn eval(&self, va: f64, vb: f64) -> f64 {
        let (i, ha, ta) = self.a.locate(va);
        let (j, hb, tb) = self.b.locate(vb);
        let ba = hermite_basis(ta);
        let bb = hermite_basis(tb);
        let nb = self.b.len();
        let mut sum = 0.0;
        for (di, (pa, da)) in [(ba[0], ba[1]), (ba[2], ba[3])].into_iter().enumerate() {
            for (dj, (pb, db)) in [(bb[0], bb[1]), (bb[2], bb[3])].into_iter().enumerate() {
                let k = (i + di) * nb + j + dj;
                sum += self.f[k] * pa * pb
                    + self.fa[k] * ha * da * pb
                    + self.fb[k] * hb * pa * db
                    + self.fab[k] * ha * hb * da * db;
            }
        }
        sum
    }
}
