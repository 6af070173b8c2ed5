//! The two tables the crate ships (MODEL.md §3.1): their grids, their f64 node data, their
//! quantisation to i16 and the error of the interpolated, quantised table.

use crate::disk_mean::{k_ring_bare, MODEL_MD_K_RING_VALUES, PAPER_CORE_RADIUS};
use crate::grid::{Axis, HermiteTable};
use crate::ring_field::ring_axial_velocity;

/// Smallest effective axial offset ζ = sqrt(z² + δ²) the tables cover; the crate accepts core
/// radii δ/R ≥ this value.
pub const ZETA_MIN: f64 = 0.05;
/// Step of the central differences that give the node derivatives (f64); their truncation
/// error is ~h²·f''' ≈ 1e-8 · f''' and the rounding error ~1e-13/h² ≈ 1e-5 for the mixed one.
const DERIV_STEP: f64 = 1e-4;

/// Which table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TableId {
    /// T1 = k_ring_bare(x, ζ): disk mean of the unit ring's normal velocity (M2).
    KRing,
    /// T2 = w(ρ, ζ)·R/Γ: the unit ring's axial velocity at a point (M4).
    RingField,
}

impl TableId {
    pub const ALL: [TableId; 2] = [TableId::KRing, TableId::RingField];

    /// Rust identifier prefix in the generated file.
    pub fn ident(self) -> &'static str {
        match self {
            TableId::KRing => "K_RING",
            TableId::RingField => "RING_FIELD",
        }
    }

    /// Grid: first axis (x or ρ) and second axis (ζ). Sized so that the worst interpolation
    /// error of the quantised table over a 6 × 6 sub-grid of every cell is below 1e-3 with
    /// margin (see `TableReport`).
    pub fn axes(self) -> (Axis, Axis) {
        match self {
            TableId::KRing => (
                Axis::new("x", &[0.0, 0.3, 1.7, 2.3, 5.0], &[6, 16, 10, 7]),
                Axis::new("zeta", &[ZETA_MIN, 0.15, 0.5, 1.5, 5.0], &[6, 6, 4, 5]),
            ),
            TableId::RingField => (
                Axis::new("rho", &[0.0, 0.8, 1.2, 2.5, 5.0], &[8, 44, 12, 6]),
                Axis::new("zeta", &[ZETA_MIN, 0.12, 0.4, 1.5, 5.0], &[14, 12, 8, 6]),
            ),
        }
    }

    /// The exact (f64) function the table stores.
    pub fn exact(self, a: f64, zeta: f64) -> f64 {
        match self {
            TableId::KRing => k_ring_bare(a.abs(), zeta).value,
            TableId::RingField => ring_axial_velocity(a.abs(), zeta),
        }
    }

    /// Golden points (first axis, ζ) shipped with the table for the crate's tests. For T1
    /// these are MODEL.md §3.1's reference points with the paper's core (ζ = sqrt(z² + δ²)).
    pub fn golden_points(self) -> Vec<(f64, f64)> {
        let d = PAPER_CORE_RADIUS;
        match self {
            TableId::KRing => MODEL_MD_K_RING_VALUES.iter().map(|&(x, z, _)| (x, (z * z + d * d).sqrt())).collect(),
            TableId::RingField => vec![(0.0, d), (0.5, 0.3), (1.0, d), (1.2, 0.2), (3.0, 1.0)],
        }
    }

    /// Value and derivatives (f, f_a, f_ζ, f_aζ) at a node by central differences in f64.
    pub fn node(self, a: f64, zeta: f64) -> [f64; 4] {
        let h = DERIV_STEP;
        let f = |a: f64, z: f64| self.exact(a, z);
        [
            f(a, zeta),
            (f(a + h, zeta) - f(a - h, zeta)) / (2.0 * h),
            (f(a, zeta + h) - f(a, zeta - h)) / (2.0 * h),
            (f(a + h, zeta + h) - f(a - h, zeta + h) - f(a + h, zeta - h) + f(a - h, zeta - h)) / (4.0 * h * h),
        ]
    }
}

/// One array quantised to i16 with a power-of-two scale: value = bits · 2^(−frac_bits).
#[derive(Clone, Debug, PartialEq)]
pub struct Quantised {
    pub bits: Vec<i16>,
    pub frac_bits: i32,
}

impl Quantised {
    /// Largest fraction-bit count whose range holds every value (round to nearest).
    pub fn new(values: &[f64]) -> Quantised {
        let max = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let mut frac_bits = 15;
        while frac_bits > -16 && (max * 2f64.powi(frac_bits)).round() > i16::MAX as f64 {
            frac_bits -= 1;
        }
        let scale = 2f64.powi(frac_bits);
        let bits = values.iter().map(|v| (v * scale).round() as i16).collect();
        Quantised { bits, frac_bits }
    }

    pub fn decode(&self) -> Vec<f64> {
        let s = 2f64.powi(-self.frac_bits);
        self.bits.iter().map(|&b| b as f64 * s).collect()
    }
}

/// A generated table: node data quantised, plus its measured error.
#[derive(Clone, Debug)]
pub struct GeneratedTable {
    pub id: TableId,
    pub exact_nodes: HermiteTable,
    pub f: Quantised,
    pub fa: Quantised,
    pub fb: Quantised,
    pub fab: Quantised,
    pub report: TableReport,
    /// (first axis, ζ, exact value) at the golden points.
    pub golden: Vec<(f64, f64, f64)>,
}

/// Measured accuracy of a table.
#[derive(Clone, Copy, Debug)]
pub struct TableReport {
    /// Worst |interpolated quantised table − exact| over the check grid, and where.
    pub max_error: f64,
    pub max_error_at: (f64, f64),
    /// The same with unquantised (f64) node data: the part due to interpolation alone.
    pub max_error_unquantised: f64,
    pub check_points: usize,
    /// Worst quadrature error estimate over the nodes (T1) — zero for closed-form tables.
    pub max_quadrature_error: f64,
    pub min_value: f64,
    pub max_value: f64,
}

/// Sub-grid per cell used to measure the interpolation error.
const CHECK_SUBDIVISIONS: usize = 6;

impl GeneratedTable {
    pub fn generate(id: TableId) -> GeneratedTable {
        let (a, b) = id.axes();
        let exact_nodes = HermiteTable::build(a, b, |x, z| id.node(x, z));
        let f = Quantised::new(&exact_nodes.f);
        let fa = Quantised::new(&exact_nodes.fa);
        let fb = Quantised::new(&exact_nodes.fb);
        let fab = Quantised::new(&exact_nodes.fab);
        let quantised =
            HermiteTable { f: f.decode(), fa: fa.decode(), fb: fb.decode(), fab: fab.decode(), ..exact_nodes.clone() };
        let report = measure(id, &exact_nodes, &quantised);
        let golden = id.golden_points().into_iter().map(|(x, z)| (x, z, id.exact(x, z))).collect();
        GeneratedTable { id, exact_nodes, f, fa, fb, fab, report, golden }
    }

    /// Bytes of node data (four i16 arrays).
    pub fn data_bytes(&self) -> usize {
        4 * 2 * self.f.bits.len()
    }

    /// CRC-32 (ISO-HDLC) over the four arrays' little-endian bytes, in the order f, fa, fb, fab.
    pub fn crc32(&self) -> u32 {
        crc32_of(&[&self.f.bits, &self.fa.bits, &self.fb.bits, &self.fab.bits])
    }
}

/// CRC-32 (ISO-HDLC, the zlib one) over i16 arrays as little-endian bytes.
pub fn crc32_of(arrays: &[&[i16]]) -> u32 {
    let crc = crc::Crc::<u32>::new(&crc::CRC_32_ISO_HDLC);
    let mut digest = crc.digest();
    for a in arrays {
        for v in a.iter() {
            digest.update(&v.to_le_bytes());
        }
    }
    digest.finalize()
}

fn measure(id: TableId, exact_nodes: &HermiteTable, quantised: &HermiteTable) -> TableReport {
    let an = exact_nodes.a.nodes();
    let bn = exact_nodes.b.nodes();
    let mut points = Vec::new();
    for i in 0..an.len() - 1 {
        for j in 0..bn.len() - 1 {
            for u in 0..=CHECK_SUBDIVISIONS {
                for v in 0..=CHECK_SUBDIVISIONS {
                    let s = CHECK_SUBDIVISIONS as f64;
                    points
                        .push((an[i] + (an[i + 1] - an[i]) * u as f64 / s, bn[j] + (bn[j + 1] - bn[j]) * v as f64 / s));
                }
            }
        }
    }
    let errors: Vec<(f64, f64)> = parallel_map(&points, |&(x, z)| {
        let e = id.exact(x, z);
        ((quantised.eval(x, z) - e).abs(), (exact_nodes.eval(x, z) - e).abs())
    });
    let mut max_error = 0.0;
    let mut max_error_at = (0.0, 0.0);
    let mut max_error_unquantised: f64 = 0.0;
    for (p, &(eq, eu)) in points.iter().zip(&errors) {
        if eq > max_error {
            max_error = eq;
            max_error_at = *p;
        }
        max_error_unquantised = max_error_unquantised.max(eu);
    }
    let max_quadrature_error = match id {
        TableId::KRing => {
            parallel_map(&an.iter().flat_map(|&x| bn.iter().map(move |&z| (x, z))).collect::<Vec<_>>(), |&(x, z)| {
                k_ring_bare(x, z).error_estimate
            })
            .into_iter()
            .fold(0.0, f64::max)
        }
        TableId::RingField => 0.0,
    };
    TableReport {
        max_error,
        max_error_at,
        max_error_unquantised,
        check_points: points.len(),
        max_quadrature_error,
        min_value: exact_nodes.f.iter().cloned().fold(f64::INFINITY, f64::min),
        max_value: exact_nodes.f.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
    }
}

/// Maps `f` over `items` on all cores (rayon's work-stealing pool; order kept).
pub fn parallel_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync + Send) -> Vec<R> {
    use rayon::prelude::*;
    items.par_iter().map(f).collect()
}
