//! The VRS boundary (MODEL.md §4): for a ring count, the region of the (μ̄, η) plane where the
//! quasi-steady heave eigenvalue Z_w of (M7) is positive, found by a bounded search and stored
//! in a fixed-size table.
//!
//! Search (all loops of constant length):
//! 1. At a given μ̄, η is scanned from [`ETA_TOP`] (climb) down to [`ETA_BOTTOM`] in
//!    [`ETA_SCAN_STEPS`] steps, continuing the inflow root from one step to the next as a
//!    descending rotor would ([`RootChoice::StableNear`]: on its branch, and past the fold where
//!    the branch ends, on the remaining stable root). The first stable → unstable change is the
//!    entry, the next unstable → stable change the exit; each is refined by
//!    [`BISECTION_STEPS`] bisections (η accuracy (top − bottom) / steps / 2^steps ≈ 1.2e-5).
//!    Only the first unstable interval below hover is kept.
//! 2. The region's extent in μ̄: a scan μ̄ = 0, 0.1, …, [`MU_BAR_SCAN_MAX`] of the minimum over
//!    η of the stability indicator (scan, then golden-section refinement), then bisection of
//!    that minimum's sign for the μ̄ where the region closes.
//! 3. [`BOUNDARY_NODES`] nodes in μ̄ ∈ [0, closes_at], at the fractions [`NODE_FRACTIONS`]
//!    (dense toward μ̄ = 0 and toward the closing point), hold (η_entry, η_exit) as [`Eta`]
//!    fixed point; between nodes the boundary is interpolated linearly. At the last node the
//!    region has shrunk to the point where it closes. An unstable interval narrower than the
//!    η step is found on either side of the indicator's minimum.

use crate::inflow::InflowModel;
use crate::inflow::{FlightPoint, RootChoice};
use crate::stability::heave_factors;

/// Nodes in μ̄ of each boundary table.
pub const BOUNDARY_NODES: usize = 12;

/// Where a table's nodes sit, as fractions of its μ̄ range: F(x) = x^(3/2) (5 − 3x) / 2 at
/// x = i/(N − 1), the regularised incomplete beta function I_x(3/2, 2). The nodes crowd toward
/// μ̄ = 0, where the exit edge bends from its flat start (the boundary is even in μ̄) into its
/// slope, and toward the closing point, where the edges turn vertical; uniform nodes cut both
/// corners by up to 0.05 in η. Of the beta family this one holds the interpolation error
/// lowest over the rotors of tests/table_accuracy.rs (errors: docs/model-and-calibration.md,
/// "Boundary tables").
pub const NODE_FRACTIONS: [f32; BOUNDARY_NODES] = node_fractions();

/// Evaluated at compile time only (it initialises [`NODE_FRACTIONS`]): the f64 here is the
/// compiler's, no double-precision code reaches the firmware (CI's link check).
const fn node_fractions() -> [f32; BOUNDARY_NODES] {
    let mut f = [0.0f32; BOUNDARY_NODES];
    let mut i = 1;
    while i < BOUNDARY_NODES - 1 {
        let x = i as f64 / (BOUNDARY_NODES - 1) as f64;
        f[i] = (x * const_sqrt(x) * (5.0 - 3.0 * x) / 2.0) as f32;
        i += 1;
    }
    f[BOUNDARY_NODES - 1] = 1.0;
    f
}

/// √x for x ∈ (0, 1] by Newton's method from 1 (converged to f64 rounding in 8 steps).
const fn const_sqrt(x: f64) -> f64 {
    let mut r = 1.0;
    let mut k = 0;
    while k < 8 {
        r = 0.5 * (r + x / r);
        k += 1;
    }
    r
}

/// 1 / (NODE_FRACTIONS[i + 1] − NODE_FRACTIONS[i]).
const INVERSE_WIDTHS: [f32; BOUNDARY_NODES - 1] = {
    let mut w = [0.0f32; BOUNDARY_NODES - 1];
    let mut i = 0;
    while i < BOUNDARY_NODES - 1 {
        w[i] = 1.0 / (NODE_FRACTIONS[i + 1] - NODE_FRACTIONS[i]);
        i += 1;
    }
    w
};
/// Top of the η scan (climb), V_z / V_h.
pub const ETA_TOP: f32 = 0.5;
/// Bottom of the η scan (fast descent).
pub const ETA_BOTTOM: f32 = -3.0;
/// Scan steps in η (0.05 each).
pub const ETA_SCAN_STEPS: usize = 70;
/// Bisections refining each sign change (and each μ̄ closure).
pub const BISECTION_STEPS: usize = 12;
/// Largest μ̄ searched; a region still open there is reported as not closing.
pub const MU_BAR_SCAN_MAX: f32 = 3.0;
/// Coarse μ̄ scan steps (0.1 each).
pub const MU_BAR_SCAN_STEPS: usize = 30;
/// Golden-section steps refining the minimum of the indicator over η.
const GOLDEN_STEPS: usize = 12;

/// The stability indicator g = (1 + ν_η) / D: heave is unstable (Z_w > 0) exactly where g < 0
/// (M7). Returns (g, ν) so that callers can continue the root.
fn indicator<M: InflowModel>(model: &M, sigma_a: f32, ct: f32, eta: f32, mu_bar: f32, prev_nu: f32) -> (f32, f32) {
    let choice = RootChoice::StableNear(prev_nu);
    let s = model.solve(FlightPoint { eta, mu_bar, ct }, choice);
    let (a, d) = heave_factors(sigma_a, ct, &s);
    (a / d, s.nu)
}

/// The unstable interval at one μ̄, and the minimum of the indicator over η.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Crossing {
    /// η where heave becomes unstable going down from [`ETA_TOP`] (= ETA_TOP if already
    /// unstable there); NaN when there is no unstable interval.
    pub eta_entry: f32,
    /// η where it becomes stable again (= ETA_BOTTOM if still unstable there); NaN if none.
    pub eta_exit: f32,
    /// Smallest indicator (1 + ν_η)/D over η, and where.
    pub min_indicator: f32,
    /// η of that minimum.
    pub eta_at_min: f32,
}

impl Crossing {
    /// Whether heave is unstable anywhere at this μ̄.
    pub fn has_region(&self) -> bool {
        self.min_indicator < 0.0
    }
}

/// Scans η at one μ̄ (see the module docs).
pub fn crossing<M: InflowModel>(model: &M, sigma_a: f32, ct: f32, mu_bar: f32) -> Crossing {
    let h = (ETA_TOP - ETA_BOTTOM) / ETA_SCAN_STEPS as f32;
    let (mut g_prev, mut nu_prev) = indicator(model, sigma_a, ct, ETA_TOP, mu_bar, f32::NAN);
    let mut entry = if g_prev < 0.0 { ETA_TOP } else { f32::NAN };
    let mut exit = f32::NAN;
    let (mut g_min, mut eta_min, mut nu_at_min) = (g_prev, ETA_TOP, nu_prev);
    for i in 1..=ETA_SCAN_STEPS {
        let eta = ETA_TOP - h * i as f32;
        let (g, nu) = indicator(model, sigma_a, ct, eta, mu_bar, nu_prev);
        if entry.is_nan() && g_prev >= 0.0 && g < 0.0 {
            entry = bisect(model, sigma_a, ct, mu_bar, eta + h, eta, nu_prev);
        } else if !entry.is_nan() && exit.is_nan() && g_prev < 0.0 && g >= 0.0 {
            exit = bisect(model, sigma_a, ct, mu_bar, eta + h, eta, nu_prev);
        }
        if g < g_min {
            g_min = g;
            eta_min = eta;
            nu_at_min = nu;
        }
        g_prev = g;
        nu_prev = nu;
    }
    if !entry.is_nan() && exit.is_nan() {
        exit = ETA_BOTTOM;
    }
    // Golden-section refinement of the minimum in [eta_min − h, eta_min + h].
    let (mut a, mut b) = (eta_min - h, eta_min + h);
    const R: f32 = 0.618_034;
    for _ in 0..GOLDEN_STEPS {
        let c = b - R * (b - a);
        let d = a + R * (b - a);
        let gc = indicator(model, sigma_a, ct, c, mu_bar, nu_at_min).0;
        let gd = indicator(model, sigma_a, ct, d, mu_bar, nu_at_min).0;
        if gc < gd {
            b = d;
        } else {
            a = c;
        }
    }
    let mid = 0.5 * (a + b);
    let (g_mid, nu_mid) = indicator(model, sigma_a, ct, mid, mu_bar, nu_at_min);
    if g_mid < g_min {
        g_min = g_mid;
        eta_min = mid;
        nu_at_min = nu_mid;
    }
    // An unstable interval narrower than the scan step lies between two stable samples (near
    // the closing point): its edges are on either side of the minimum, within a step of it.
    if g_min < 0.0 && entry.is_nan() {
        entry = bisect(model, sigma_a, ct, mu_bar, eta_min, eta_min + h, nu_at_min);
        exit = bisect(model, sigma_a, ct, mu_bar, eta_min, eta_min - h, nu_at_min);
    }
    Crossing { eta_entry: entry, eta_exit: exit, min_indicator: g_min, eta_at_min: eta_min }
}

/// Bisection of the indicator's sign change between η = `from` and `to`.
fn bisect<M: InflowModel>(model: &M, sigma_a: f32, ct: f32, mu_bar: f32, from: f32, to: f32, nu_hint: f32) -> f32 {
    let (g_from, nu_from) = indicator(model, sigma_a, ct, from, mu_bar, nu_hint);
    let s_from = g_from < 0.0;
    // The root is continued from the `from` end as the bracket closes in: each midpoint on that
    // side of the change passes its root on, so the branch the scan followed stays the one
    // bisected (a fold inside the step does not make a midpoint pick another root).
    let (mut a, mut b, mut nu_a) = (from, to, nu_from);
    for _ in 0..BISECTION_STEPS {
        let m = 0.5 * (a + b);
        let (g, nu) = indicator(model, sigma_a, ct, m, mu_bar, nu_a);
        if (g < 0.0) == s_from {
            (a, nu_a) = (m, nu);
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The fixed-point type of a table node's η: three integer bits (sign included) and thirteen
/// fraction bits in 16 bits, η ∈ [−4, 4) to [`ETA_UNIT`] = 1/8192 (1.2e-4, far inside the
/// tables' 0.01 budget; the search's range is [`ETA_BOTTOM`], [`ETA_TOP`]). The ground tables
/// store the same codes (its bits).
pub type Eta = fixed::types::I3F13;

/// The resolution of [`Eta`].
pub const ETA_UNIT: f32 = 1.0 / 8192.0;
const _: () = assert!(Eta::FRAC_NBITS == 13, "ETA_UNIT is 2^-13");

/// How an η is rounded to its code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Round {
    Nearest,
    Up,
    Down,
}

/// η (finite, inside the search's range) as its code: to nearest, or to the code at or above
/// (`Up`) or at or below (`Down`) it (saturating at the type's ends).
pub(crate) fn eta_code(eta: f32, round: Round) -> Eta {
    let x = eta / ETA_UNIT;
    let t = x as i16; // toward zero, saturating
    Eta::from_bits(match round {
        Round::Nearest => (if x < 0.0 { x - 0.5 } else { x + 0.5 }) as i16,
        Round::Up => t.saturating_add(i16::from(f32::from(t) < x)),
        Round::Down => t.saturating_sub(i16::from(f32::from(t) > x)),
    })
}

/// The η of a code (one conversion: the bits to f32, times 2^-13).
pub(crate) fn eta_of(code: Eta) -> f32 {
    f32::from(code.to_bits()) * ETA_UNIT
}

/// The boundary of one unstable region, as a table over μ̄: (η_entry, η_exit) at
/// [`BOUNDARY_NODES`] nodes placed at [`NODE_FRACTIONS`] of its μ̄ range, each η an [`Eta`]
/// (the monitor holds two tables blended at the sample's C_T: 112 bytes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegionTable {
    /// μ̄ of the last node: where the region closes, or [`MU_BAR_SCAN_MAX`] if it does not.
    pub mu_bar_max: f32,
    /// Whether the region closes at `mu_bar_max` (false: still open at the end of the scan).
    pub closes: bool,
    /// No unstable point was found at all.
    pub empty: bool,
    /// η_entry (nearer hover) at the nodes.
    pub(crate) entry: [Eta; BOUNDARY_NODES],
    /// η_exit (faster descent) at the nodes.
    pub(crate) exit: [Eta; BOUNDARY_NODES],
}

#[cfg(feature = "defmt")]
impl defmt::Format for RegionTable {
    fn format(&self, f: defmt::Formatter) {
        defmt::write!(
            f,
            "RegionTable {{ mu_bar_max: {}, closes: {}, empty: {}, nodes: {} }}",
            self.mu_bar_max,
            self.closes,
            self.empty,
            self.nodes()
        );
    }
}

impl RegionTable {
    /// A table with no region.
    pub const EMPTY: RegionTable = RegionTable {
        mu_bar_max: 0.0,
        closes: true,
        empty: true,
        entry: [Eta::ZERO; BOUNDARY_NODES],
        exit: [Eta::ZERO; BOUNDARY_NODES],
    };

    /// A table from its node values (η_entry, η_exit), each rounded to the nearest code.
    pub fn from_nodes(mu_bar_max: f32, closes: bool, nodes: &[(f32, f32); BOUNDARY_NODES]) -> RegionTable {
        let mut t = RegionTable { mu_bar_max, closes, empty: false, ..RegionTable::EMPTY };
        for (i, (e, x)) in nodes.iter().enumerate() {
            t.set(i, *e, *x, Round::Nearest, Round::Nearest);
        }
        t
    }

    /// Sets node `i` (ignored past the last).
    fn set(&mut self, i: usize, entry: f32, exit: f32, up: Round, down: Round) {
        if let (Some(e), Some(x)) = (self.entry.get_mut(i), self.exit.get_mut(i)) {
            (*e, *x) = (eta_code(entry, up), eta_code(exit, down));
        }
    }

    /// (η_entry, η_exit) at node `i` (the last node for a larger `i`).
    pub fn node(&self, i: usize) -> (f32, f32) {
        let i = i.min(BOUNDARY_NODES - 1);
        (eta_of(self.entry[i]), eta_of(self.exit[i]))
    }

    /// (η_entry, η_exit) at every node.
    pub fn nodes(&self) -> [(f32, f32); BOUNDARY_NODES] {
        core::array::from_fn(|i| self.node(i))
    }

    /// Computes the table for `model` (σa = solidity × lift slope, C_T nominal).
    pub fn compute<M: InflowModel>(model: &M, sigma_a: f32, ct: f32) -> RegionTable {
        // Extent in μ̄.
        let step = MU_BAR_SCAN_MAX / MU_BAR_SCAN_STEPS as f32;
        let mut last_with = -1i32;
        let mut first_without_after = -1i32;
        for j in 0..=MU_BAR_SCAN_STEPS {
            let has = crossing(model, sigma_a, ct, step * j as f32).has_region();
            if has {
                last_with = j as i32;
                first_without_after = -1;
            } else if last_with >= 0 && first_without_after < 0 {
                first_without_after = j as i32;
            }
        }
        if last_with < 0 {
            return RegionTable::EMPTY;
        }
        let (mu_bar_max, closes) = if first_without_after < 0 {
            (MU_BAR_SCAN_MAX, false)
        } else {
            let (mut a, mut b) = (step * last_with as f32, step * first_without_after as f32);
            for _ in 0..BISECTION_STEPS {
                let m = 0.5 * (a + b);
                if crossing(model, sigma_a, ct, m).has_region() {
                    a = m;
                } else {
                    b = m;
                }
            }
            (0.5 * (a + b), true)
        };
        let mut t = RegionTable { mu_bar_max, closes, empty: false, ..RegionTable::EMPTY };
        for i in 0..BOUNDARY_NODES {
            let c = crossing(model, sigma_a, ct, t.node_mu_bar(i));
            let (entry, exit) = if c.has_region() && !c.eta_entry.is_nan() && !(closes && i == BOUNDARY_NODES - 1) {
                (c.eta_entry, c.eta_exit)
            } else {
                (c.eta_at_min, c.eta_at_min) // degenerate: the region's closing point
            };
            t.set(i, entry, exit, Round::Nearest, Round::Nearest);
        }
        t
    }

    /// μ̄ of node `i` (the last node for a larger `i`).
    pub fn node_mu_bar(&self, i: usize) -> f32 {
        self.mu_bar_max * NODE_FRACTIONS[i.min(BOUNDARY_NODES - 1)]
    }

    /// The number of nodes k ≥ 1 with NODE_FRACTIONS[k] ≤ `u` (NaN: 0), by a binary search:
    /// fixed cost. Node interval [i, i + 1] holding `u` is min(this, N − 2).
    fn nodes_at_or_below(u: f32) -> usize {
        // Over NODE_FRACTIONS[1 ..= N − 1] (11 values): four halving steps from 8.
        let mut n = 0;
        let mut step = 8;
        while step > 0 {
            if n + step < BOUNDARY_NODES && NODE_FRACTIONS.get(n + step).is_some_and(|f| *f <= u) {
                n += step;
            }
            step /= 2;
        }
        n
    }

    /// The fraction of the μ̄ range at |μ̄| (clamped to [0, 1]; NaN → NaN).
    fn fraction(&self, mu: f32) -> f32 {
        fraction_of(self.mu_bar_max, mu)
    }

    /// The node values interpolated linearly at the fraction `u` whose node count is `n`
    /// ([`RegionTable::nodes_at_or_below`]). Fixed cost.
    fn lerp_at(&self, u: f32, n: usize) -> (f32, f32) {
        lerp_nodes(u, n, |k| (self.entry[k], self.exit[k]))
    }

    /// The node values interpolated linearly at |μ̄| (clamped to the last node; NaN → NaN).
    fn lerp(&self, mu: f32) -> (f32, f32) {
        let u = self.fraction(mu);
        self.lerp_at(u, Self::nodes_at_or_below(u))
    }

    /// The node values at μ̄ (degenerate, entry = exit, at a closing point), or None past the
    /// last node of a closing table or in an empty one; an open table's last interval goes on
    /// beyond its end. Configuration time only (out of line: one copy in a firmware image).
    #[inline(never)]
    fn span(&self, mu_bar: f32) -> Option<(f32, f32)> {
        let past_end = self.closes && mu_bar > self.mu_bar_max;
        (!self.empty && !past_end).then(|| self.lerp(mu_bar))
    }

    /// Widens this table so that it contains `inner`'s region at each of its nodes: the μ̄
    /// range becomes the larger of the two (an open table stays open), and each node's
    /// interval the hull of both, rounded outward to its codes (so the containment is exact).
    /// The monitor's Caution table encloses its Warning table this way (Warning ⊆ Caution by
    /// construction; between nodes the monitor unites the two).
    #[inline(never)]
    pub fn enclose(&mut self, inner: &RegionTable) {
        if inner.empty {
            return;
        }
        let old = *self;
        let closes = old.closes && inner.closes;
        let mu_bar_max = if closes { old.mu_bar_max.max(inner.mu_bar_max) } else { MU_BAR_SCAN_MAX };
        *self = RegionTable { mu_bar_max, closes, empty: false, ..RegionTable::EMPTY };
        for (i, fraction) in NODE_FRACTIONS.iter().enumerate() {
            let mu = mu_bar_max * fraction;
            // On an unchanged range the own nodes are taken as they are (no re-interpolation).
            let same_range = mu_bar_max == old.mu_bar_max && closes == old.closes;
            let own = if same_range && !old.empty { Some(old.node(i)) } else { old.span(mu) };
            let (e, x) = match (own, inner.span(mu)) {
                (Some((e1, x1)), Some((e2, x2))) => (e1.max(e2), x1.min(x2)),
                (Some(a), None) | (None, Some(a)) => a,
                // Past both closures (rounding at the last node): the last closing point.
                (None, None) => {
                    let t = if inner.mu_bar_max >= old.mu_bar_max { inner } else { &old };
                    t.lerp(t.mu_bar_max)
                }
            };
            self.set(i, e, x, Round::Up, Round::Down);
        }
    }

    /// (η_entry, η_exit) at μ̄ by linear interpolation, or None where there is no region.
    /// Fixed cost: the interpolation runs whatever μ̄ is, then the result is selected.
    pub fn interval(&self, mu_bar: f32) -> Option<(f32, f32)> {
        let mu = libm::fabsf(mu_bar);
        self.interval_at(mu, self.fraction(mu), Self::nodes_at_or_below(self.fraction(mu)))
    }

    /// [`RegionTable::interval`] with the fraction and node count of |μ̄| = `mu` given.
    fn interval_at(&self, mu: f32, u: f32, n: usize) -> Option<(f32, f32)> {
        interval_between(self.lerp_at(u, n), (self.mu_bar_max, self.closes, self.empty), mu)
    }

    /// Whether (μ̄, η) lies inside a region stored elsewhere than in a table: its μ̄ range,
    /// whether it closes and whether it is empty, and its node codes (η_entry, η_exit) at node
    /// `k` from `node` (the boundary tables' words). The lookup of [`RegionTable::contains`]
    /// without the copy into a table. Fixed cost.
    #[inline(always)]
    pub(crate) fn contains_stored(
        scalars: (f32, bool, bool),
        node: impl Fn(usize) -> (Eta, Eta),
        mu_bar: f32,
        eta: f32,
    ) -> bool {
        let mu = libm::fabsf(mu_bar);
        let u = fraction_of(scalars.0, mu);
        let interval = interval_between(lerp_nodes(u, Self::nodes_at_or_below(u), node), scalars, mu);
        matches!(interval, Some((entry, exit)) if eta < entry && eta > exit)
    }

    /// Whether (μ̄, η) lies inside the region (η_exit < η < η_entry).
    pub fn contains(&self, mu_bar: f32, eta: f32) -> bool {
        matches!(self.interval(mu_bar), Some((entry, exit)) if eta < entry && eta > exit)
    }

    /// Smallest μ̄ ≥ `mu_bar` at which η is outside the region (the forward speed that takes
    /// the rotor out at constant η); `mu_bar` itself when outside; None inside a region still
    /// open at the table's end. See [`RegionTable::position`].
    pub fn mu_bar_to_leave(&self, mu_bar: f32, eta: f32) -> Option<f32> {
        self.position(mu_bar, eta).mu_bar_to_leave
    }

    /// Where (μ̄, η) is relative to the region, from one interval lookup: the interval at μ̄,
    /// whether the point is inside, and the μ̄ at which it leaves at constant η. The last is
    /// exact for the piecewise-linear table: the first node past μ̄ where a margin
    /// η_entry − η or η − η_exit is ≤ 0 ends the segment the rotor leaves in, and the zero of
    /// that margin's linear interpolant in it is the answer. Inside a region that does not close
    /// within the table and is not left before its end there is no answer (None). Fixed cost:
    /// every node is visited (its codes compared with η's as integers) and the tail runs
    /// whether or not the point is inside. Out of line: one copy for both thresholds, so the
    /// update's own body stays small enough to be compiled as one (measured: the cheaper and
    /// shallower layout on the Cortex-M4F, host-sim/figures/TARGET.md).
    #[inline(never)]
    pub fn position(&self, mu_bar: f32, eta: f32) -> RegionPosition {
        let mu = libm::fabsf(mu_bar);
        let u = self.fraction(mu);
        let below = Self::nodes_at_or_below(u);
        let interval = self.interval_at(mu, u, below);
        let at_mu = interval.unwrap_or((eta, eta));
        let inside = interval.is_some() & (eta < at_mu.0) & (eta > at_mu.1);
        // η in code units: a node's entry code e is above η iff e ≥ ⌊η / unit⌋ + 1 = `lo`, its
        // exit code x below iff x ≤ ⌈η / unit⌉ − 1 = `hi` (both clamped beyond the codes'
        // range; NaN η: no node strictly around it).
        const BEYOND: i32 = 1 << 16;
        let q = eta / ETA_UNIT;
        let t = (q as i32).clamp(-BEYOND, BEYOND); // toward zero, saturating; NaN → 0
        let lo = if q.is_nan() { BEYOND } else { t - i32::from((t as f32) > q) + 1 };
        let hi = if q.is_nan() { -BEYOND } else { t + i32::from((t as f32) < q) - 1 };
        // First node k ≥ 1 past μ̄ (fraction above u) not strictly inside (none: the region
        // reaches the table's end): the nodes not inside as a bit mask, masked to those past μ̄,
        // its lowest bit. The same work at every point.
        let first = below + 1;
        let mut outside = 0u32;
        for k in 1..BOUNDARY_NODES {
            let (e, x) = (i32::from(self.entry[k].to_bits()), i32::from(self.exit[k].to_bits()));
            // Negative (sign bit set) iff e < lo or x > hi: the node does not hold η inside.
            outside |= (((e - lo) | (hi - x)) as u32 >> 31) << k;
        }
        let past = outside & (u32::MAX << first.min(BOUNDARY_NODES));
        let k = if past == 0 { BOUNDARY_NODES } else { past.trailing_zeros() as usize };
        let found = k < BOUNDARY_NODES;
        // k ∈ [1, N − 1]; `node` clamps (it keeps the path free of panics).
        let k = if found { k } else { BOUNDARY_NODES - 1 };
        let m1 = self.node_mu_bar(k);
        let node_before = self.node_mu_bar(k.saturating_sub(1));
        // Margins at the segment's start m0 (positive when inside, by the choice of k) and at m1.
        let (m0, (entry0, exit0)) =
            if node_before > mu { (node_before, self.node(k.saturating_sub(1))) } else { (mu, at_mu) };
        let (entry1, exit1) = self.node(k);
        let (g1a, g1b) = (entry0 - eta, entry1 - eta);
        let (g2a, g2b) = (eta - exit0, eta - exit1);
        let zero = |ga: f32, gb: f32| if gb <= 0.0 && ga > gb { m0 + (m1 - m0) * ga / (ga - gb) } else { m1 };
        let z = crate::support::math::min(zero(g1a, g1b), zero(g2a, g2b));
        let leave = if !found {
            // Left at the last node if the region closes there; never if it is open.
            self.closes.then_some(self.mu_bar_max)
        } else if z < m0 {
            Some(m0)
        } else {
            Some(z)
        };
        RegionPosition { interval, inside, mu_bar_to_leave: if inside { leave } else { Some(mu) } }
    }
}

/// The fraction of a μ̄ range ending at `mu_bar_max` at |μ̄| = `mu` (clamped to [0, 1];
/// NaN → NaN; an empty range → 0).
#[inline(always)]
fn fraction_of(mu_bar_max: f32, mu: f32) -> f32 {
    let u = if mu_bar_max > 0.0 { mu / mu_bar_max } else { 0.0 };
    if u > 1.0 {
        1.0
    } else {
        u
    }
}

/// The node codes (η_entry, η_exit) from `node`, interpolated linearly at the fraction `u`
/// whose node count is `n` ([`RegionTable::nodes_at_or_below`]). Fixed cost.
#[inline(always)]
fn lerp_nodes(u: f32, n: usize, node: impl Fn(usize) -> (Eta, Eta)) -> (f32, f32) {
    let i = n.min(BOUNDARY_NODES - 2);
    let f = (u - NODE_FRACTIONS[i]) * INVERSE_WIDTHS[i];
    let ((e0, x0), (e1, x1)) = (node(i), node(i + 1));
    let lerp = |p: Eta, q: Eta| {
        let (p, q) = (f32::from(p.to_bits()), f32::from(q.to_bits()));
        (p + (q - p) * f) * ETA_UNIT
    };
    (lerp(e0, e1), lerp(x0, x1))
}

/// The interpolated (η_entry, η_exit) at |μ̄| = `mu` if a region of these scalars (μ̄ range,
/// closes, empty) exists there (past the closing point of a closing region: none).
#[inline(always)]
fn interval_between(
    (entry, exit): (f32, f32),
    (mu_bar_max, closes, empty): (f32, bool, bool),
    mu: f32,
) -> Option<(f32, f32)> {
    // Non-short-circuit `&`: the same work whatever the operands.
    let exists = !empty & mu.is_finite() & !(closes & (mu >= mu_bar_max));
    (exists & (entry > exit)).then_some((entry, exit))
}

/// A point's place relative to a [`RegionTable`] ([`RegionTable::position`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RegionPosition {
    /// (η_entry, η_exit) at the point's μ̄, None where there is no region.
    pub interval: Option<(f32, f32)>,
    /// η_exit < η < η_entry.
    pub inside: bool,
    /// Smallest μ̄ ≥ the point's at which η is outside (the point's μ̄ when outside); None
    /// inside a region that is still open at the table's end.
    pub mu_bar_to_leave: Option<f32>,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The const evaluation against the closed form in f64 (std's square root): equal to f32
    /// rounding (one unit in the last place, 1.2e-7), ascending, from 0 to 1.
    #[test]
    fn node_fractions_are_the_incomplete_beta() {
        for (i, f) in NODE_FRACTIONS.iter().enumerate() {
            let x = i as f64 / (BOUNDARY_NODES - 1) as f64;
            let exact = x.powf(1.5) * (5.0 - 3.0 * x) / 2.0;
            assert!((f64::from(*f) - exact).abs() <= 1.2e-7, "node {i}: {f} against {exact}");
        }
        assert!(NODE_FRACTIONS.windows(2).all(|w| w[0] < w[1]));
        assert_eq!((NODE_FRACTIONS[0], NODE_FRACTIONS[BOUNDARY_NODES - 1]), (0.0, 1.0));
    }
}
