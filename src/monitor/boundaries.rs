//! The monitor's boundary tables (MODEL.md §4): the Warning (N = 2) and Caution (N = 3)
//! regions, either computed at start-up for the nominal C_T ([`crate::Monitor::new`]) or
//! generated on the ground across the configuration's C_T range ([`BoundaryTables`],
//! [`crate::Monitor::from_tables`]), which the monitor interpolates at each sample's C_T so
//! that the verdict follows weight, altitude and load factor.

use crate::inflow::params::{ParamError, RvmConfig, RvmConstants};
use crate::inflow::rvm::RingVortexModel;
use crate::monitor::outputs::Criteria;
use crate::rotor::Rotor;
use crate::stability::boundary::{RegionTable, BOUNDARY_NODES};
use crate::support::crc::Crc32;

/// Stages of [`BoundaryTables::blend_stage`].
pub const BLEND_STAGES: u8 = 5;

/// C_T nodes of ground-generated tables, uniform in sqrt(C_T) (the ring spacing's variable,
/// (M1)) between the range's ends.
pub const CT_NODES: usize = 8;

/// The Warning and Caution tables at [`CT_NODES`] thrust coefficients, for one rotor and one
/// set of RVM constants, with the CRC-32 of all the rest ([`BoundaryTables::checksum`]).
/// Written by `host-sim boundary --emit rust|c`; compiled into firmware as a constant.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[repr(C)]
pub struct BoundaryTables {
    /// The rotor the tables are for.
    pub rotor: Rotor,
    /// The RVM constants they are for.
    pub constants: RvmConstants,
    /// C_T at the nodes, ascending.
    pub ct: [f32; CT_NODES],
    /// Warning (N = 2) table at each node.
    pub warning: [RegionTable; CT_NODES],
    /// Caution (N = 3) table at each node, enclosing the Warning table.
    pub caution: [RegionTable; CT_NODES],
    /// CRC-32 of every field above ([`BoundaryTables::checksum`]).
    pub crc32: u32,
}

/// Why ground-generated tables were refused.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum TablesError {
    /// The stored CRC-32 is not that of the contents (corrupted or edited tables).
    Crc {
        /// Stored.
        stored: u32,
        /// Computed from the contents.
        computed: u32,
    },
    /// The tables are for another rotor.
    RotorMismatch,
    /// The tables are for other model constants (or the configuration's model is not the RVM).
    ModelMismatch,
    /// The tables' C_T span [`lo`, `hi`] does not cover the configuration's C_T range
    /// [`need_lo`, `need_hi`].
    CtRange {
        /// Tables' lowest C_T.
        lo: f32,
        /// Tables' highest C_T.
        hi: f32,
        /// Configuration's lowest C_T.
        need_lo: f32,
        /// Configuration's highest C_T.
        need_hi: f32,
    },
    /// C_T nodes not finite and ascending, or a table's numbers not finite.
    Malformed,
}

impl core::fmt::Display for TablesError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            TablesError::Crc { stored, computed } => {
                write!(f, "boundary tables: CRC-32 {stored:#010x} stored, {computed:#010x} computed (corrupted)")
            }
            TablesError::RotorMismatch => f.write_str("boundary tables: generated for another rotor"),
            TablesError::ModelMismatch => f.write_str("boundary tables: generated for other model constants"),
            TablesError::CtRange { lo, hi, need_lo, need_hi } => write!(
                f,
                "boundary tables: C_T span [{lo}, {hi}] does not cover the configuration's [{need_lo}, {need_hi}]"
            ),
            TablesError::Malformed => f.write_str("boundary tables: C_T nodes not ascending or values not finite"),
        }
    }
}

impl BoundaryTables {
    /// Computes the tables for `rotor` and `constants` at [`CT_NODES`] C_T uniform in sqrt(C_T) over
    /// [`ct_lo`, `ct_hi`] (ground use: about 10^4 inflow solves per node), with their CRC.
    pub fn compute(rotor: &Rotor, constants: RvmConstants, (ct_lo, ct_hi): (f32, f32)) -> Result<Self, ParamError> {
        let model = |rings| RingVortexModel::new(RvmConfig { constants, rings, blades: rotor.blades });
        let (m2, m3) = (model(2)?, model(3)?);
        let sigma_a = rotor.disk().sigma_a;
        let mut t = BoundaryTables {
            rotor: *rotor,
            constants,
            ct: [0.0; CT_NODES],
            warning: [RegionTable::EMPTY; CT_NODES],
            caution: [RegionTable::EMPTY; CT_NODES],
            crc32: 0,
        };
        let (s_lo, s_hi) = (crate::support::math::sqrt(ct_lo), crate::support::math::sqrt(ct_hi));
        for k in 0..CT_NODES {
            let s = s_lo + (s_hi - s_lo) * k as f32 / (CT_NODES - 1) as f32;
            let ct = if k == 0 {
                ct_lo
            } else if k == CT_NODES - 1 {
                ct_hi
            } else {
                s * s
            };
            let warning = RegionTable::compute(&m2, sigma_a, ct);
            let mut caution = RegionTable::compute(&m3, sigma_a, ct);
            caution.enclose(&warning);
            (t.ct[k], t.warning[k], t.caution[k]) = (ct, warning, caution);
        }
        t.crc32 = t.checksum();
        Ok(t)
    }

    /// Every field but the CRC, as little-endian bytes in declaration order (rotor, constants,
    /// C_T nodes, Warning then Caution tables, each table as μ̄_max, closes, empty, η_entry,
    /// η_exit), fed to `f`: what [`BoundaryTables::checksum`] covers.
    pub fn for_each_byte(&self, mut f: impl FnMut(&[u8])) {
        let r = &self.rotor;
        for v in [r.radius_m, r.solidity, r.lift_slope_per_rad, r.twist_rad, r.rotor_speed_rad_s] {
            f(&v.to_le_bytes());
        }
        f(&[r.blades]);
        let c = &self.constants;
        for v in
            [c.k_gamma, c.nu_peak, c.eta_peak, c.core_radius, c.spacing_factor, c.axial_strength, c.in_plane_age_offset]
        {
            f(&v.to_le_bytes());
        }
        for v in self.ct {
            f(&v.to_le_bytes());
        }
        for t in self.warning.iter().chain(self.caution.iter()) {
            f(&t.mu_bar_max.to_le_bytes());
            f(&[u8::from(t.closes), u8::from(t.empty)]);
            for v in t.eta_entry.iter().chain(t.eta_exit.iter()) {
                f(&v.to_le_bytes());
            }
        }
    }

    /// CRC-32 (IEEE) of [`BoundaryTables::for_each_byte`].
    pub fn checksum(&self) -> u32 {
        let mut crc = Crc32::new();
        self.for_each_byte(|b| crc.update(b));
        crc.finish()
    }

    /// Checks the CRC and the contents' form, and that the tables are for `rotor` and
    /// `constants` and cover C_T ∈ [`ct_lo`, `ct_hi`].
    pub fn check(
        &self,
        rotor: &Rotor,
        constants: &RvmConstants,
        (ct_lo, ct_hi): (f32, f32),
    ) -> Result<(), TablesError> {
        let computed = self.checksum();
        if computed != self.crc32 {
            return Err(TablesError::Crc { stored: self.crc32, computed });
        }
        let finite = |t: &RegionTable| {
            t.mu_bar_max.is_finite() && t.eta_entry.iter().chain(t.eta_exit.iter()).all(|v| v.is_finite())
        };
        let ascending = self.ct.windows(2).all(|w| w[0] < w[1]) && self.ct.iter().all(|c| c.is_finite() && *c > 0.0);
        if !ascending || !self.warning.iter().chain(self.caution.iter()).all(finite) {
            return Err(TablesError::Malformed);
        }
        if self.rotor != *rotor {
            return Err(TablesError::RotorMismatch);
        }
        if self.constants != *constants {
            return Err(TablesError::ModelMismatch);
        }
        let (lo, hi) = (self.ct[0], self.ct[CT_NODES - 1]);
        if lo > ct_lo || hi < ct_hi {
            return Err(TablesError::CtRange { lo, hi, need_lo: ct_lo, need_hi: ct_hi });
        }
        Ok(())
    }

    /// Whether `ct` lies outside the tables' span.
    pub fn outside(&self, ct: f32) -> bool {
        !(ct >= self.ct[0] && ct <= self.ct[CT_NODES - 1])
    }

    /// The node interval around `ct` (the last node ≤ `ct`; 0 below the span, NaN → 0) and the
    /// fraction across it, clamped to [0, 1].
    fn interval(&self, ct: f32) -> (usize, f32) {
        let mut i = 0;
        for k in 1..CT_NODES - 1 {
            if self.ct[k] <= ct {
                i = k;
            }
        }
        let a = self.ct.get(i).copied().unwrap_or(f32::NAN);
        let b = self.ct.get(i + 1).copied().unwrap_or(a);
        let f = crate::support::limits::clamp((ct - a) / (b - a), 0.0, 1.0);
        (i, if f.is_nan() { 0.0 } else { f })
    }

    /// One of the [`BLEND_STAGES`] stages of [`BoundaryTables::at`] at `ct`, written into
    /// `current`: stage 0 the Warning η_entry nodes, 1 its η_exit, 2 and 3 the Caution's, 4 the
    /// ranges and flags. The monitor runs one stage per sample, so the boundary follows C_T
    /// with a lag of up to two cycles and each sample does the same work. Fixed cost.
    pub fn blend_stage(&self, ct: f32, stage: u8, current: &mut Criteria<RegionTable>) {
        let (i, f) = self.interval(ct);
        let pick = |t: &[RegionTable; CT_NODES]| (t[i], t[(i + 1).min(CT_NODES - 1)]);
        let ((pw, qw), (pc, qc)) = (pick(&self.warning), pick(&self.caution));
        let lerp = |p: &RegionTable, q: &RegionTable, a: &[f32; BOUNDARY_NODES], b: &[f32; BOUNDARY_NODES]| {
            let nearer = if f < 0.5 { a } else { b };
            let blended: [f32; BOUNDARY_NODES] = core::array::from_fn(|n| a[n] + (b[n] - a[n]) * f);
            if p.empty || q.empty {
                *nearer
            } else {
                blended
            }
        };
        let scalars = |p: &RegionTable, q: &RegionTable, into: &mut RegionTable| {
            let nearer = if f < 0.5 { p } else { q };
            if p.empty || q.empty {
                (into.mu_bar_max, into.closes, into.empty) = (nearer.mu_bar_max, nearer.closes, nearer.empty);
            } else {
                into.mu_bar_max = p.mu_bar_max + (q.mu_bar_max - p.mu_bar_max) * f;
                (into.closes, into.empty) = (p.closes && q.closes, false);
            }
        };
        match stage {
            0 => current.warning.eta_entry = lerp(&pw, &qw, &pw.eta_entry, &qw.eta_entry),
            1 => current.warning.eta_exit = lerp(&pw, &qw, &pw.eta_exit, &qw.eta_exit),
            2 => current.caution.eta_entry = lerp(&pc, &qc, &pc.eta_entry, &qc.eta_entry),
            3 => current.caution.eta_exit = lerp(&pc, &qc, &pc.eta_exit, &qc.eta_exit),
            _ => {
                scalars(&pw, &qw, &mut current.warning);
                scalars(&pc, &qc, &mut current.caution);
            }
        }
    }

    /// The Warning and Caution tables at `ct`, interpolated linearly in C_T between the two
    /// nodes around it, node by node (each table's nodes sit at the same fractions of its μ̄
    /// range, so the blend moves the closing point too); clamped to the end nodes outside the
    /// span (the second value says so). A region empty at either node is taken from the nearer
    /// node.
    pub fn at(&self, ct: f32) -> (Criteria<RegionTable>, bool) {
        let mut t = Criteria { warning: RegionTable::EMPTY, caution: RegionTable::EMPTY };
        for stage in 0..BLEND_STAGES {
            self.blend_stage(ct, stage, &mut t);
        }
        (t, self.outside(ct))
    }
}
