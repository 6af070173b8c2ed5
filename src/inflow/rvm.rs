//! The ring vortex model with uniform inflow (MODEL.md §3): the self-consistent induced
//! velocity (M3) ν = ν0(η, μ̄) + k_Γ (ν + δ) Σ k_ring(x_m, z_m), ν0 from (P13), δ the strength
//! offset of (M9) (0 with the paper's constants), solved by a bounded, bracketed Newton
//! iteration, with ν_η = ∂ν/∂η and ν_μ = ∂ν/∂μ̄ of the root.
//!
//! Root bracket: every k_ring lies in [k_min, k_max] and ν = (ν0 + k_Γ δ S)/(1 − k_Γ S) rises
//! with S = Σ k_ring, so ν lies between its values at S = N k_min and S = N k_max and
//! F(ν) = ν − ν0 − k_Γ (ν + δ) S(ν) changes sign across that bracket. The root is
//! unique when F' > 0 on the whole bracket; a cheap sufficient test (slope bounds of the
//! table) proves that at most points. Where it fails, F is sampled at [`SCAN_INTERVALS`] + 1
//! points, and every sub-interval that could hide a pair of roots (F' not proven positive on it
//! and |F(a)| + |F(b)| ≤ max |F'| (b − a) there) is sampled again [`REFINE`] times finer; more than one
//! sign change, or a pair that still cannot be excluded, sets [`Status::ROOT_NOT_UNIQUE`], and
//! [`RootChoice`] picks the root among the sign changes found.

use crate::inflow::momentum::{self, MassFlow, MomentumSolution};
use crate::inflow::params::{ParamError, RvmConfig};
use crate::inflow::rings::{k_ring, ring_position, ring_spacing, ring_spacing_from_root, vertical_convection};
use crate::inflow::MAX_RINGS;
use crate::inflow::{
    CheckedPoint, FlightPoint, InflowModel, InflowSolution, InflowState, Iterations, Ring, RootChoice, TRACK_TOLERANCE,
};
use crate::support::limits;
use crate::support::solver::bracketed_newton;
use crate::tables::generated::K_RING;
use crate::Status;

/// Iteration bound of the ring Newton solver (proven not reached on a dense grid by the tests).
pub const MAX_ITERATIONS: u8 = 16;
/// Relative step size at which the ring solver stops.
pub const TOLERANCE: f32 = 1.0e-6;
/// Largest residual |F(ν)| / ν0 of (M3) accepted from the full solver: a returned ν with a
/// larger one is flagged [`Status::NOT_CONVERGED`]. A converged Newton step leaves
/// |F| ≤ F' · 1e-6 ν; f32 rounding in F = ν − ν0 − k_Γ (ν + δ) S adds a few 1e-7 ν; 1e-5 leaves a
/// factor of ten above both.
pub const RESIDUAL_TOLERANCE: f32 = 1.0e-5;
/// Sub-intervals of the uniqueness scan.
pub const SCAN_INTERVALS: usize = 16;
/// Parts a suspect sub-interval of the scan (one that could hide a pair of roots) is split into.
pub const REFINE: usize = 8;
/// Margin added to the table's bounds on k_ring when bracketing (covers interpolation
/// overshoot between nodes; only widens the bracket).
const K_BOUND_MARGIN: f32 = 0.01;
/// Safety factor on the node maximum of |∂k/∂ζ| in the uniqueness test.
const SLOPE_BOUND_FACTOR: f32 = 1.25;

/// Rows (b-nodes) of the k_ring table.
const FB_ROWS: usize = K_RING.b.nodes;

/// The largest |∂k/∂ζ| code of each row of the k_ring table over its columns, computed by the
/// compiler from the generated table.
const FB_ROW_MAX: [u16; FB_ROWS] = {
    let mut m = [0u16; FB_ROWS];
    let mut k = 0;
    while k < K_RING.fb.len() {
        let v = K_RING.fb[k].unsigned_abs();
        if v > m[k % FB_ROWS] {
            m[k % FB_ROWS] = v;
        }
        k += 1;
    }
    m
};

/// (M9) δ = p (ν0(η, 0) − ν0(η, μ̄)), the part of the ring strength Γ / (k_Γ R V_h) = ν + δ
/// that the in-plane flow does not dilute, with ∂δ/∂η and ∂δ/∂μ̄. Zero for p = 0 ((P8)).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StrengthOffset {
    /// δ.
    pub delta: f32,
    /// ∂δ/∂η.
    pub d_eta: f32,
    /// ∂δ/∂μ̄.
    pub d_mu: f32,
}

/// The sum over rings S = Σ k_ring(x_m, z_m) and its partial derivatives, at one ν.
#[derive(Clone, Copy, Debug, Default)]
struct RingSum {
    sum: f32,
    /// ∂S/∂ν (through z_m).
    d_nu: f32,
    /// ∂S/∂η (through z_m, ν fixed).
    d_eta: f32,
    /// ∂S/∂μ̄ (through x_m).
    d_mu: f32,
    outside: bool,
    rings: [Ring; MAX_RINGS],
    /// The η and μ̄ it was evaluated at.
    eta: f32,
    mu: f32,
}

/// The memory that makes repeated tracking steps of one ring count converge, fixed-cost:
/// the start of the previous step and, once F of (M3) has changed sign between two starts, the
/// far end of the bracket that holds the root. A step confined to a bracket takes Newton's
/// iterate only inside it and at most half the previous step long, else the bracket's midpoint
/// (the safeguard of Press et al.'s `rtsafe`), so steps at a held point cannot alternate
/// between two values. The bracket is dropped when the steps settle, and when they have closed
/// in on its end without settling (the root moved past it, the inputs having changed).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StepGuard {
    /// Start of the previous step (NaN: none).
    prev_start: f32,
    /// The bracket's far end (NaN: none); F there has the sign opposite to F at the start.
    far: f32,
    /// Steps taken inside a bracket since the last settled step.
    bracketed_steps: u8,
    /// The last step was a Newton step below [`TRACK_TOLERANCE`] · ν.
    settled: bool,
}

impl StepGuard {
    /// No memory: the first step, or a stateless one.
    pub const NONE: StepGuard = StepGuard { prev_start: f32::NAN, far: f32::NAN, bracketed_steps: 0, settled: false };

    /// Bracketed steps without settling after which [`Status::NOT_CONVERGED`] is raised: a
    /// bracket at a held point halves at least every second step, so 32 steps take one
    /// wider than the root's whole range below the tolerance.
    pub const MAX_BRACKETED_STEPS: u8 = 32;

    /// Whether the last step settled (a Newton step below [`TRACK_TOLERANCE`] · ν).
    pub fn settled(&self) -> bool {
        self.settled
    }

    /// One step from `x` with F(x) = `f`, F'(x) = `f_nu`, inside the root's bracket [`lo`,
    /// `hi`]: the next iterate and the guard for the step after.
    fn step(&self, x: f32, f: f32, f_nu: f32, lo: f32, hi: f32) -> (f32, StepGuard) {
        use crate::support::math::{max, min};
        // The previous step went from its start toward −sign F there; F(x) with the sign of
        // that step has changed sign, and the root lies between the two starts.
        let last = x - self.prev_start;
        let far = if last * f > 0.0 { self.prev_start } else { self.far };
        // The root is below x where F(x) > 0 (F rises through it); a far end on that side
        // confines the step (NaN compares false: none).
        let below = f > 0.0;
        let bracketed = if below { far < x } else { far > x };
        let (lo, hi) = if below { (lo, x) } else { (x, hi) };
        let (a, b) = match (below, bracketed) {
            (true, true) => (max(lo, far), hi),
            (false, true) => (lo, min(hi, far)),
            _ => (lo, hi),
        };
        let newton = if f_nu > 0.0 { x - f / f_nu } else { f32::NAN };
        let step = libm::fabsf(newton - x);
        // Settled: a Newton step toward the root below the tolerance (whatever the bracket).
        let settled = (newton >= lo) & (newton <= hi) & (step <= TRACK_TOLERANCE * newton);
        let slow = bracketed & (step > 0.5 * libm::fabsf(last));
        let take_newton = settled | ((newton >= a) & (newton <= b) & !slow);
        let nu = if take_newton { newton } else { 0.5 * (a + b) };
        // Drop the bracket once settled, or once the iterate has closed in on its far end.
        let keep = bracketed & !settled & (libm::fabsf(far - nu) > TRACK_TOLERANCE * nu);
        let next = StepGuard {
            prev_start: x,
            far: if keep { far } else { f32::NAN },
            bracketed_steps: if settled { 0 } else { self.bracketed_steps.saturating_add(u8::from(bracketed)) },
            settled,
        };
        (nu, next)
    }
}

/// A ring sum S = Σ k_ring being added up ring by ring ([`RingVortexModel::add_ring`]), with
/// ∂S/∂ν, ∂S/∂η, ∂S/∂μ̄ and whether a ring left the tabulated domain.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PartialSum {
    /// S.
    pub sum: f32,
    /// ∂S/∂ν.
    pub d_nu: f32,
    /// ∂S/∂η.
    pub d_eta: f32,
    /// ∂S/∂μ̄.
    pub d_mu: f32,
    /// A ring lay outside the table.
    pub outside: bool,
}

/// The ring vortex model, configured and validated.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RingVortexModel {
    config: RvmConfig,
    conv_slope: f32,
    k_min: f32,
    k_max: f32,
    kz_max: f32,
}

impl RingVortexModel {
    /// Validates `config` (see [`RvmConfig::validate`]) and precomputes the bounds the solver
    /// uses.
    pub fn new(config: RvmConfig) -> Result<RingVortexModel, ParamError> {
        config.validate()?;
        let core = config.constants.core_radius;
        // Largest node |∂k/∂ζ| over the rows a ring can reach (ζ ≥ core: from the cell that
        // contains the core upwards); the fallback where a ring leaves the table.
        // The rows are those from the first whose next node lies above the core (the b-nodes
        // increase); the largest |code| of each row is found at compile time, and with a
        // positive scale it gives the largest |∂k/∂ζ| (rounding is monotonic).
        let nb = K_RING.b.nodes;
        let first = (0..nb).find(|&j| j + 1 >= nb || K_RING.b.node(j + 1) > core).unwrap_or(nb);
        let largest = FB_ROW_MAX.get(first..).unwrap_or(&[]).iter().fold(0, |m, &r| if r > m { r } else { m });
        let kz_max = f32::from(largest) * libm::fabsf(K_RING.scale[2]);
        Ok(RingVortexModel {
            config,
            conv_slope: config.constants.conv_slope(),
            k_min: K_RING.min_value - K_BOUND_MARGIN,
            k_max: k_ring(0.0, 0.0, core).value + K_BOUND_MARGIN,
            kz_max: kz_max * SLOPE_BOUND_FACTOR,
        })
    }

    /// The same constants and blades with `rings` rings: validated again (the loop gain
    /// depends on N), the table bounds reused (they depend on the core only).
    pub fn with_rings(&self, rings: u8) -> Result<RingVortexModel, ParamError> {
        let config = RvmConfig { rings, ..self.config };
        config.validate()?;
        Ok(RingVortexModel { config, ..*self })
    }

    /// The configuration.
    pub fn config(&self) -> &RvmConfig {
        &self.config
    }

    /// S and ∂S/∂ν; with `FULL` also ∂S/∂η, ∂S/∂μ̄, the domain flag and the rings (the Newton
    /// iterations need only the first two).
    fn ring_sum<const FULL: bool>(&self, nu: f32, eta: f32, mu: f32, spacing: f32) -> RingSum {
        let n = usize::from(self.config.rings);
        let core = self.config.constants.core_radius;
        let (age, transport) = (self.config.constants.in_plane_age_offset, self.config.constants.in_plane_transport);
        let mut out = RingSum { eta, mu, ..RingSum::default() };
        let nu_ver = vertical_convection(nu, eta, self.conv_slope);
        let (drift, spacing_x) = (transport * mu, transport * spacing);
        for m in 1..=MAX_RINGS {
            if m > n {
                break;
            }
            let (x, z) = ring_position(m, spacing, drift, nu_ver, age);
            let k = k_ring(x, z, core);
            let dz = spacing * m as f32; // ∂z_m/∂ν; ∂z_m/∂η = conv_slope · dz
            let dx = spacing_x * (m as f32 - age); // ∂x_m/∂μ̄ (M11)
            out.sum += k.value;
            out.d_nu += k.d_b * dz;
            if FULL {
                out.d_eta += k.d_b * dz * self.conv_slope;
                out.d_mu += k.d_a * dx;
                out.outside |= k.outside;
                if let Some(r) = out.rings.get_mut(m - 1) {
                    *r = Ring { x, z, k_ring: k.value };
                }
            }
        }
        out
    }

    /// Adds ring `m`'s term of the ring sum at ν = `x` and `point` to `acc` (S, ∂S/∂ν, ∂S/∂η,
    /// ∂S/∂μ̄ and the domain flag, as [`RingVortexModel::track`] sums them): the unit of work
    /// of a caller that spreads one tracking step over several samples.
    pub fn add_ring(&self, acc: &mut PartialSum, m: usize, x: f32, point: &CheckedPoint, spacing: f32) {
        let c = &self.config.constants;
        let (core, age, transport) = (c.core_radius, c.in_plane_age_offset, c.in_plane_transport);
        let nu_ver = vertical_convection(x, point.eta(), self.conv_slope);
        let (px, z) = ring_position(m, spacing, transport * point.mu_bar(), nu_ver, age);
        let k = k_ring(px, z, core);
        let dz = spacing * m as f32;
        let dx = transport * spacing * (m as f32 - age);
        acc.sum += k.value;
        acc.d_nu += k.d_b * dz;
        acc.d_eta += k.d_b * dz * self.conv_slope;
        acc.d_mu += k.d_a * dx;
        acc.outside |= k.outside;
    }

    /// The ring spacing s of (M1) at C_T = `ct` for this rotor and constants.
    pub fn spacing(&self, ct: f32) -> f32 {
        ring_spacing(ct, self.config.blades, self.config.constants.spacing_factor)
    }

    /// [`RingVortexModel::spacing`] from sqrt(C_T / 2).
    pub fn spacing_from_root(&self, root_half_ct: f32) -> f32 {
        ring_spacing_from_root(root_half_ct, self.config.blades, self.config.constants.spacing_factor)
    }

    /// Where a tracking step with `rings` rings starts: `prev_nu` (NaN: ν0) clamped into the
    /// root's bracket for the baseline `base` and offset `offset`.
    pub fn step_start(&self, rings: u8, prev_nu: f32, base: &MomentumSolution, offset: &StrengthOffset) -> f32 {
        let (lo, hi) = self.bracket_for(rings, base.nu, offset.delta);
        limits::clamp(if prev_nu.is_finite() { prev_nu } else { base.nu }, lo, hi)
    }

    /// The tracking step of [`RingVortexModel::track`] with `rings` rings from `x`, given the
    /// ring sum `acc` at `x` (summed by [`RingVortexModel::add_ring`] over rings 1 ..= `rings`,
    /// at `point`) and the baseline and offset at `point` (the rings are not returned), confined
    /// by `guard`, the memory of this count's earlier steps; returns the guard for the next
    /// step. [`Status::NOT_CONVERGED`] when the steps have been confined to a bracket for more
    /// than [`StepGuard::MAX_BRACKETED_STEPS`] steps without settling.
    #[allow(clippy::too_many_arguments)]
    pub fn finish_step(
        &self,
        rings: u8,
        x: f32,
        acc: &PartialSum,
        point: &CheckedPoint,
        base: &MomentumSolution,
        offset: &StrengthOffset,
        guard: &StepGuard,
    ) -> (InflowState, StepGuard) {
        let status = point.status() | base.status;
        let s = RingSum {
            sum: acc.sum,
            d_nu: acc.d_nu,
            d_eta: acc.d_eta,
            d_mu: acc.d_mu,
            outside: acc.outside,
            rings: [Ring::default(); MAX_RINGS],
            eta: point.eta(),
            mu: point.mu_bar(),
        };
        let (nu, f_nu, next) = self.newton_step(rings, x, &s, base, offset, guard);
        let (nu_eta, nu_mu) = self.slopes(x, f_nu, &s, base, offset);
        let status = status
            .with_if(Status::TRACKING, !next.settled())
            .with_if(Status::NOT_CONVERGED, next.bracketed_steps > StepGuard::MAX_BRACKETED_STEPS)
            .with_if(Status::TABLE_DOMAIN_LEFT, s.outside);
        (InflowState { eta: s.eta, mu_bar: s.mu, nu, nu_eta, nu_mu, status }, next)
    }

    /// The safeguarded Newton step of (M3) with `rings` rings from `x`, ring sum `s` at `x`,
    /// confined by `guard` (see [`StepGuard`]): (ν after the step, F'(x), the next guard).
    fn newton_step(
        &self,
        rings: u8,
        x: f32,
        s: &RingSum,
        base: &MomentumSolution,
        offset: &StrengthOffset,
        guard: &StepGuard,
    ) -> (f32, f32, StepGuard) {
        let kg = self.config.constants.k_gamma;
        let (nu0, delta) = (base.nu, offset.delta);
        let (lo, hi) = self.bracket_for(rings, nu0, delta);
        let f = x * (1.0 - kg * s.sum) - nu0 - kg * delta * s.sum;
        let f_nu = 1.0 - kg * s.sum - kg * (x + delta) * s.d_nu;
        let (nu, next) = guard.step(x, f, f_nu, lo, hi);
        (nu, f_nu, next)
    }

    /// One safeguarded Newton step of (M3) with `rings` rings from `x`, ring sum `s` at `x`.
    fn step_from(
        &self,
        rings: u8,
        x: f32,
        s: &RingSum,
        base: &MomentumSolution,
        offset: &StrengthOffset,
        status: Status,
    ) -> InflowSolution {
        let (nu, f_nu, next) = self.newton_step(rings, x, s, base, offset, &StepGuard::NONE);
        let iterations = Iterations { momentum: base.iterations, rings: 1, scanned: false };
        let status = status.with_if(Status::TRACKING, !next.settled());
        let mut out = self.with_slopes(nu, x, f_nu, s, base, offset, iterations, status);
        out.ring_count = rings;
        out
    }

    /// F(ν) = ν (1 − k_Γ S(ν)) − ν0 − k_Γ δ S(ν) (M3 with M9) and F'(ν) (with `FULL`, the
    /// whole ring sum too).
    #[allow(clippy::too_many_arguments)]
    fn residual<const FULL: bool>(
        &self,
        nu: f32,
        nu0: f32,
        delta: f32,
        eta: f32,
        mu: f32,
        spacing: f32,
    ) -> (f32, f32, RingSum) {
        let kg = self.config.constants.k_gamma;
        let s = self.ring_sum::<FULL>(nu, eta, mu, spacing);
        (nu * (1.0 - kg * s.sum) - nu0 - kg * delta * s.sum, 1.0 - kg * s.sum - kg * (nu + delta) * s.d_nu, s)
    }

    /// (M9) δ and its slopes from the (P13) baseline at (η, μ̄) and at (η, 0).
    pub fn strength_offset(&self, p13: &MomentumSolution, p13_axial: &MomentumSolution) -> StrengthOffset {
        let p = self.config.constants.axial_strength;
        StrengthOffset {
            delta: p * (p13_axial.nu - p13.nu),
            d_eta: p * (p13_axial.nu_eta - p13.nu_eta),
            d_mu: -p * p13.nu_mu,
        }
    }

    /// The root's bracket: ν = (ν0 + k_Γ δ S) / (1 − k_Γ S) rises with S (ν0 + δ > 0), so the
    /// table's bounds on S give it.
    fn bracket(&self, nu0: f32, delta: f32) -> (f32, f32) {
        self.bracket_for(self.config.rings, nu0, delta)
    }

    /// [`RingVortexModel::bracket`] for `rings` rings.
    fn bracket_for(&self, rings: u8, nu0: f32, delta: f32) -> (f32, f32) {
        let kg = self.config.constants.k_gamma;
        let n = f32::from(rings);
        let at = |k: f32| (nu0 + kg * delta * n * k) / (1.0 - kg * n * k);
        (at(self.k_min), at(self.k_max))
    }

    /// Solves (M3) at `point`. Never panics; non-finite inputs give NaN outputs flagged
    /// [`Status::INPUT_NOT_FINITE`], out-of-range inputs are clamped and flagged.
    pub fn solve(&self, point: FlightPoint, choice: RootChoice) -> InflowSolution {
        InflowModel::solve(self, point, choice)
    }

    /// Solves (M3) at a checked point.
    pub fn solve_checked(&self, point: &CheckedPoint, choice: RootChoice) -> InflowSolution {
        let base = momentum::solve_checked(MassFlow::Augmented, point.eta(), point.mu_bar());
        let axial = momentum::solve_checked(MassFlow::Augmented, point.eta(), 0.0);
        self.solve_with_baseline(point, choice, &base, &self.strength_offset(&base, &axial))
    }

    /// [`RingVortexModel::solve_checked`] with the baseline and the strength offset already
    /// computed by the caller, who solves several ring counts at one point: `base` is normally
    /// (P13) at the point's (η, μ̄) (the blade-element model passes its own baseline) and
    /// `offset` [`RingVortexModel::strength_offset`] of the (P13) solutions at (η, μ̄) and
    /// (η, 0). An unusable `base` gives NaN outputs.
    pub fn solve_with_baseline(
        &self,
        point: &CheckedPoint,
        choice: RootChoice,
        base: &MomentumSolution,
        offset: &StrengthOffset,
    ) -> InflowSolution {
        let choice = match choice {
            RootChoice::Near(p) | RootChoice::StableNear(p) if !p.is_finite() => RootChoice::HoverSide,
            c => c,
        };
        if base.status.is_unusable() {
            return InflowSolution::unusable(self.config.rings);
        }
        let (eta, mu, ct) = (point.eta(), point.mu_bar(), point.ct());
        let mut status = point.status() | base.status;
        let (nu0, delta) = (base.nu, offset.delta);
        let spacing = ring_spacing(ct, self.config.blades, self.config.constants.spacing_factor);
        let kg = self.config.constants.k_gamma;

        // Bracket and uniqueness.
        let (mut lo, mut hi) = self.bracket(nu0, delta);
        // F' = 1 − k_Γ S − k_Γ (ν + δ) S' bounded from below over the bracket: positive means
        // unique.
        let (s_min, s_max, slope) = self.ring_bounds(lo, hi, eta, mu, spacing);
        let min_slope = 1.0 - kg * s_max.max(0.0) - kg * (hi + delta).max(0.0) * slope;
        // |F'| at most 1 + k_Γ max |S| + k_Γ (ν + |δ|) max |S'| over the bracket.
        let slope_bound =
            1.0 + kg * libm::fabsf(s_min).max(libm::fabsf(s_max)) + kg * (libm::fabsf(hi) + libm::fabsf(delta)) * slope;
        let mut scanned = false;
        // F rises through the root on the proven-unique bracket; a root the scan picks may be
        // a falling crossing (the middle one of three), solved as the root of −F.
        let mut sign = 1.0_f32;
        if min_slope <= 0.0 {
            scanned = true;
            let found = self.scan(lo, hi, nu0, delta, eta, mu, spacing, choice, slope_bound);
            lo = found.lo;
            hi = found.hi;
            sign = if found.rising { 1.0 } else { -1.0 };
            status = status.with_if(Status::ROOT_NOT_UNIQUE, found.roots > 1 || found.unresolved);
        }

        // Bracketed Newton from the choice's start point.
        let start = match choice {
            RootChoice::Near(prev) | RootChoice::StableNear(prev) => prev,
            RootChoice::HoverSide => nu0,
        };
        let root = bracketed_newton(
            |nu| {
                let (f, df, _) = self.residual::<false>(nu, nu0, delta, eta, mu, spacing);
                (sign * f, sign * df)
            },
            start,
            lo,
            hi,
            MAX_ITERATIONS,
            TOLERANCE,
        );
        let (nu, iterations) = (root.x, root.iterations);
        let (f, f_nu, s) = self.residual::<true>(nu, nu0, delta, eta, mu, spacing);
        // Whatever the iteration did, a value that does not solve (M3) is flagged.
        let converged = root.converged && libm::fabsf(f) <= RESIDUAL_TOLERANCE * nu0;
        status = status.with_if(Status::NOT_CONVERGED, !converged);

        let iterations = Iterations { momentum: base.iterations, rings: iterations, scanned };
        self.with_slopes(nu, nu, f_nu, &s, base, offset, iterations, status)
    }

    /// The baselines of the fixed-cost path at `point`: (P13) at (η, μ̄) and at (η, 0), each
    /// continued from its previous root by [`momentum::track`] (NaN: none), and the (M9)
    /// offset they give. The first carries the flags of both (pass it to
    /// [`RingVortexModel::track`] with the offset); the second is returned so that its root can
    /// be continued at the next sample.
    pub fn track_baseline(
        &self,
        point: &CheckedPoint,
        prev_nu0: f32,
        prev_axial: f32,
    ) -> (MomentumSolution, MomentumSolution, StrengthOffset) {
        let base = momentum::track_checked::<{ momentum::TRACK_STEPS }>(
            MassFlow::Augmented,
            point.eta(),
            point.mu_bar(),
            prev_nu0,
        );
        let axial =
            momentum::track_checked::<{ momentum::TRACK_STEPS }>(MassFlow::Augmented, point.eta(), 0.0, prev_axial);
        let offset = self.strength_offset(&base, &axial);
        (MomentumSolution { status: base.status | axial.status, ..base }, axial, offset)
    }

    /// (M3) at `point` continued from `prev_nu`, the root at a nearby earlier point (NaN: none;
    /// then from ν0), by one safeguarded Newton step — the monitor's fixed-cost path: one ring
    /// sum with slopes (N table lookups), no uniqueness test, no scan. The residual and its
    /// slopes are evaluated once, at the start point x = `prev_nu` clamped into the root's
    /// bracket; ν is the iterate after the step, ν_η and ν_μ and the rings are those at x
    /// (they agree with [`RingVortexModel::solve`]'s once the step is below
    /// [`TRACK_TOLERANCE`] · ν; until then [`Status::TRACKING`] is set). Following the
    /// previous root keeps the branch the rotor is on, as [`RootChoice::Near`] does; where
    /// that branch ends (a fold) the steps move to the remaining root.
    /// `base` must be (P13) solved or tracked at the same point, `offset`
    /// [`RingVortexModel::strength_offset`] of it and of the same at (η, 0)
    /// ([`RingVortexModel::track_baseline`] gives both); the flags of `base` carry over. Never
    /// panics; an unusable `base` gives NaN outputs.
    pub fn track(
        &self,
        point: &CheckedPoint,
        prev_nu: f32,
        base: &MomentumSolution,
        offset: &StrengthOffset,
    ) -> InflowSolution {
        let status = point.status() | base.status;
        if status.is_unusable() {
            return InflowSolution::unusable(self.config.rings);
        }
        let spacing = self.spacing(point.ct());
        let x = self.step_start(self.config.rings, prev_nu, base, offset);
        let s = self.ring_sum::<true>(x, point.eta(), point.mu_bar(), spacing);
        self.step_from(self.config.rings, x, &s, base, offset, status)
    }

    /// The solution with root (or latest iterate) `nu`, its slopes ν_η, ν_μ from the implicit
    /// derivatives of F(ν, η, μ̄) = ν − ν0(η, μ̄) − k_Γ (ν + δ(η, μ̄)) S = 0 evaluated at `x`
    /// (F'(x) = `f_nu`, ring sum `s`), and the rings at `x`.
    #[allow(clippy::too_many_arguments)]
    fn with_slopes(
        &self,
        nu: f32,
        x: f32,
        f_nu: f32,
        s: &RingSum,
        base: &MomentumSolution,
        offset: &StrengthOffset,
        iterations: Iterations,
        status: Status,
    ) -> InflowSolution {
        let kg = self.config.constants.k_gamma;
        let (nu_eta, nu_mu) = self.slopes(x, f_nu, s, base, offset);
        InflowSolution {
            eta: s.eta,
            mu_bar: s.mu,
            nu,
            nu0: base.nu,
            strength: kg * (nu + offset.delta),
            eta_plus_nu: s.eta + nu,
            nu_eta,
            nu_mu,
            rings: s.rings,
            ring_count: self.config.rings,
            iterations,
            status: status.with_if(Status::TABLE_DOMAIN_LEFT, s.outside),
        }
    }

    /// ν_η and ν_μ from the implicit derivatives of F(ν, η, μ̄) = ν − ν0(η, μ̄) − k_Γ (ν + δ(η, μ̄)) S
    /// = 0 at `x` (F'(x) = `f_nu`, ring sum `s`).
    fn slopes(&self, x: f32, f_nu: f32, s: &RingSum, base: &MomentumSolution, offset: &StrengthOffset) -> (f32, f32) {
        let kg = self.config.constants.k_gamma;
        let f_nu = if libm::fabsf(f_nu) < 1e-6 { 1e-6 } else { f_nu };
        let g = x + offset.delta;
        let f_eta = -kg * g * s.d_eta - kg * s.sum * offset.d_eta - base.nu_eta;
        let f_mu = -kg * g * s.d_mu - kg * s.sum * offset.d_mu - base.nu_mu;
        (-f_eta / f_nu, -f_mu / f_nu)
    }

    /// Bounds over ν ∈ [lo, hi] of S = Σ k_ring (min, max) and of Σ |∂k/∂ν| = Σ |∂k/∂z| s m:
    /// for each ring, the table cells it can visit (x_m is fixed, z_m sweeps
    /// [(lo + cη) s m, (hi + cη) s m]; |∂k/∂z| ≤ |∂k/∂ζ|), with margins for the interpolant
    /// between nodes; the whole-table bounds where a ring leaves the table.
    fn ring_bounds(&self, lo: f32, hi: f32, eta: f32, mu: f32, spacing: f32) -> (f32, f32, f32) {
        let n = usize::from(self.config.rings);
        let core = self.config.constants.core_radius;
        let (mut s_min, mut s_max, mut slope) = (0.0_f32, 0.0_f32, 0.0_f32);
        for m in 1..=MAX_RINGS {
            if m > n {
                break;
            }
            let d = spacing * m as f32;
            let (za, zb) = ((lo + self.conv_slope * eta) * d, (hi + self.conv_slope * eta) * d);
            let (abs_lo, abs_hi) = if za <= 0.0 && zb >= 0.0 {
                (0.0, libm::fabsf(za).max(libm::fabsf(zb)))
            } else {
                (libm::fabsf(za).min(libm::fabsf(zb)), libm::fabsf(za).max(libm::fabsf(zb)))
            };
            let zeta = |z: f32| crate::support::math::sqrt(z * z + core * core);
            let (k_lo, k_hi, kz) = match K_RING.node_bounds(mu * d, zeta(abs_lo), zeta(abs_hi)) {
                Some((f0, f1, fb)) => {
                    (f0 - K_BOUND_MARGIN, f1 + K_BOUND_MARGIN, fb * SLOPE_BOUND_FACTOR + K_BOUND_MARGIN)
                }
                None => (self.k_min, self.k_max, self.kz_max),
            };
            s_min += k_lo;
            s_max += k_hi;
            slope += kz * d;
        }
        (s_min, s_max, slope)
    }

    /// Whether F may have two roots on [a, b] without changing sign there (F(a) = `fa`, F(b) =
    /// `fb` of one sign): not if F' > 0 throughout (the table's bounds on S and ∂S/∂ν over
    /// [a, b]), nor if |F(a)| + |F(b)| > L (b − a) with L the bound on |F'| there (F cannot
    /// reach zero and come back in between). `slope_bound` is L over the whole bracket, tried
    /// first.
    #[allow(clippy::too_many_arguments)]
    fn may_hide_pair(
        &self,
        (a, b, fa, fb): (f32, f32, f32, f32),
        delta: f32,
        eta: f32,
        mu: f32,
        spacing: f32,
        slope_bound: f32,
    ) -> bool {
        let sum = libm::fabsf(fa) + libm::fabsf(fb);
        if sum > slope_bound * (b - a) {
            return false;
        }
        let kg = self.config.constants.k_gamma;
        let (s_min, s_max, slope) = self.ring_bounds(a, b, eta, mu, spacing);
        let reach = libm::fabsf(b) + libm::fabsf(delta);
        let min_slope = 1.0 - kg * s_max.max(0.0) - kg * reach * slope;
        let local = 1.0 + kg * libm::fabsf(s_min).max(libm::fabsf(s_max)) + kg * reach * slope;
        min_slope <= 0.0 && sum <= local * (b - a)
    }

    /// Samples F on the bracket and returns the sub-bracket of the chosen root, the number of
    /// roots seen, whether F rises through the chosen one, and whether a pair of roots could not
    /// be excluded. A sub-interval [a, b] without a sign change is suspect of a pair unless
    /// [`RingVortexModel::may_hide_pair`] excludes one; a suspect is split into [`REFINE`]
    /// parts and sampled again, where a pair shows as two sign changes, and a part still
    /// suspect counts as unresolved (a pair closer than (b − a) / [`REFINE`] is not excluded):
    /// no pair is missed, and [`Status::ROOT_NOT_UNIQUE`] may also mean "not excluded".
    #[allow(clippy::too_many_arguments)]
    fn scan(
        &self,
        lo: f32,
        hi: f32,
        nu0: f32,
        delta: f32,
        eta: f32,
        mu: f32,
        spacing: f32,
        choice: RootChoice,
        slope_bound: f32,
    ) -> Scan {
        let f = |nu: f32| self.residual::<false>(nu, nu0, delta, eta, mu, spacing).0;
        let mut out = Scan { lo, hi, roots: 0, rising: true, unresolved: false, best_dist: f32::INFINITY };
        let hides = |a, b, fa, fb| self.may_hide_pair((a, b, fa, fb), delta, eta, mu, spacing, slope_bound);
        let h = (hi - lo) / SCAN_INTERVALS as f32;
        let (mut a, mut fa) = (lo, f(lo));
        for i in 1..=SCAN_INTERVALS {
            let b = if i == SCAN_INTERVALS { hi } else { lo + h * i as f32 };
            let fb = f(b);
            if (fa <= 0.0) != (fb <= 0.0) {
                out.consider(a, b, fa, fb, choice);
            } else if hides(a, b, fa, fb) {
                // Sampled again, finer: a pair shows as two sign changes.
                let h = (b - a) / REFINE as f32;
                let (mut x, mut fx) = (a, fa);
                for j in 1..=REFINE {
                    let y = if j == REFINE { b } else { a + h * j as f32 };
                    let fy = if j == REFINE { fb } else { f(y) };
                    if (fx <= 0.0) != (fy <= 0.0) {
                        out.consider(x, y, fx, fy, choice);
                    } else {
                        out.unresolved |= hides(x, y, fx, fy);
                    }
                    (x, fx) = (y, fy);
                }
            }
            (a, fa) = (b, fb);
        }
        if out.roots == 0 {
            // No sign change at all (F does not cross zero within the scan's resolution): the
            // whole bracket, as before the scan.
            (out.lo, out.hi) = (lo, hi);
        }
        out
    }
}

/// What [`RingVortexModel::scan`] found.
#[derive(Clone, Copy, Debug)]
struct Scan {
    /// The chosen root's sub-bracket.
    lo: f32,
    hi: f32,
    /// Sign changes seen.
    roots: u8,
    /// F rises through the chosen root.
    rising: bool,
    /// A pair of roots could not be excluded somewhere.
    unresolved: bool,
    /// Distance of the chosen sub-bracket by the root choice's measure.
    best_dist: f32,
}

impl Scan {
    /// A sign change of F on [a, b] (F(a) = `fa`, F(b) = `fb`): counted, and chosen if the root
    /// choice prefers it — `HoverSide` the highest, `Near(p)` the one whose root, estimated by
    /// the secant through (a, F(a)) and (b, F(b)), lies nearest p; `StableNear(p)` likewise
    /// among the roots where F rises.
    fn consider(&mut self, a: f32, b: f32, fa: f32, fb: f32, choice: RootChoice) {
        self.roots = self.roots.saturating_add(1);
        let near = |p: f32| {
            let root = a + (b - a) * fa / (fa - fb);
            libm::fabsf(if root.is_finite() { root } else { 0.5 * (a + b) } - p)
        };
        let dist = match choice {
            RootChoice::HoverSide => -a,
            RootChoice::Near(p) => near(p),
            RootChoice::StableNear(p) if fa <= 0.0 => near(p),
            RootChoice::StableNear(_) => f32::INFINITY,
        };
        if dist <= self.best_dist {
            (self.lo, self.hi, self.rising, self.best_dist) = (a, b, fa <= 0.0, dist);
        }
    }
}

impl InflowModel for RingVortexModel {
    fn solve_checked(&self, point: &CheckedPoint, choice: RootChoice) -> InflowSolution {
        RingVortexModel::solve_checked(self, point, choice)
    }

    fn ring_count(&self) -> u8 {
        self.config.rings
    }
}
