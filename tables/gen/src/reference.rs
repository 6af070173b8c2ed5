//! f64 reference of the uniform-inflow ring vortex model (MODEL.md §2–3), evaluated directly:
//! k_ring by quadrature of the elliptic-integral field, roots by scanning and bracketing.
//! Slow and independent of the crate's tables and solvers; used to measure the crate's error.

use crate::disk_mean::PAPER_CORE_RADIUS;

/// Constant of (P13).
pub const AUGMENTATION: f64 = 2.72;

/// Model configuration (f64 mirror of the crate's `RvmConfig`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceConfig {
    pub k_gamma: f64,
    pub nu_peak: f64,
    pub eta_peak: f64,
    pub core_radius: f64,
    pub rings: usize,
    pub blades: usize,
    pub spacing_factor: f64,
    /// p of (M9): Γ = k_Γ R V_h (ν + p (ν0(η, 0) − ν0(η, μ̄))).
    pub axial_strength: f64,
    /// a of (M10): x_m = k_x μ̄ s (m − a).
    pub in_plane_age_offset: f64,
    /// k_x of (M11), the rings' in-plane transport factor (1: the free stream).
    pub in_plane_transport: f64,
}

impl ReferenceConfig {
    /// The paper's constants (MODEL.md §3).
    pub fn paper(rings: usize, blades: usize) -> ReferenceConfig {
        ReferenceConfig {
            k_gamma: 0.13335,
            nu_peak: 2.5,
            eta_peak: -1.5,
            core_radius: PAPER_CORE_RADIUS,
            rings,
            blades,
            spacing_factor: 1.0,
            axial_strength: 0.0,
            in_plane_age_offset: 0.0,
            in_plane_transport: 1.0,
        }
    }
}

/// Root of a continuous g on [a, b] with g(a) ≤ 0 ≤ g(b) (Illinois false position, then
/// bisection fallback), to `tol` absolute.
pub fn bracketed_root(g: impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> f64 {
    let mut ga = g(a);
    let mut gb = g(b);
    if ga == 0.0 {
        return a;
    }
    if gb == 0.0 {
        return b;
    }
    let mut side: i32 = 0;
    for _ in 0..200 {
        let c = if (b - a) > 1e-3 * (1.0 + a.abs()) && side.abs() < 3 {
            (a * gb - b * ga) / (gb - ga)
        } else {
            0.5 * (a + b)
        };
        let c = if c > a && c < b { c } else { 0.5 * (a + b) };
        let gc = g(c);
        if gc == 0.0 || (b - a) < tol {
            return c;
        }
        if (gc < 0.0) == (ga < 0.0) {
            a = c;
            ga = gc;
            if side == -1 {
                gb *= 0.5;
            }
            side = if side < 0 { side - 1 } else { -1 };
        } else {
            b = c;
            gb = gc;
            if side == 1 {
                ga *= 0.5;
            }
            side = if side > 0 { side + 1 } else { 1 };
        }
    }
    0.5 * (a + b)
}

/// (P13) (or (P1) when `augmented` is false) h(ν) = ν²((ν+η)² + c) − 1: all positive roots,
/// ascending, found by a 4000-point scan of (0, min(ν_hel, 1/sqrt(c))] and bracketing.
pub fn momentum_roots(eta: f64, mu: f64, augmented: bool) -> Vec<f64> {
    let a = if augmented { eta / (AUGMENTATION * (1.0 + mu * mu)) } else { 0.0 };
    let c = a * a + mu * mu;
    let h = |nu: f64| nu * nu * ((nu + eta) * (nu + eta) + c) - 1.0;
    let mut hi = (-eta + (eta * eta + 4.0).sqrt()) / 2.0;
    if c > 0.0 {
        hi = hi.min(1.0 / c.sqrt());
    }
    let hi = hi * (1.0 + 1e-12) + 1e-300;
    scan_roots(h, 0.0, hi, 4000)
}

/// Every sign change of g on [a, b] over `n` equal sub-intervals, each refined to 1e-14.
pub fn scan_roots(g: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> Vec<f64> {
    let mut roots = Vec::new();
    let mut x0 = a;
    let mut g0 = g(a);
    for i in 1..=n {
        let x1 = a + (b - a) * i as f64 / n as f64;
        let g1 = g(x1);
        if g1 == 0.0 {
            roots.push(x1);
        } else if (g0 < 0.0 && g1 > 0.0) || (g0 > 0.0 && g1 < 0.0) {
            let r = if g0 < 0.0 { bracketed_root(&g, x0, x1, 1e-14) } else { bracketed_root(|x| -g(x), x0, x1, 1e-14) };
            roots.push(r);
        }
        x0 = x1;
        g0 = g1;
    }
    roots
}

/// (P13) ν0(η, μ̄): its unique positive root (MODEL.md §2; the largest, should there be more).
pub fn p13(eta: f64, mu: f64) -> f64 {
    *momentum_roots(eta, mu, true).last().unwrap_or(&f64::NAN)
}

/// (M6) in f64: C_T = (σ a / 2) [θ_0 (1/3 + μ²/2) + θ_tw (1/4 + μ²/4) − λ/2] for σa, twist
/// θ_tw and root collective θ_0 (rad), advance ratio μ and inflow ratio λ = (V_z + V_i)/(Ω R).
/// The reference of the crate's `Rotor::thrust_coefficient_at_collective`, and the thrust of
/// host-sim's heave simulation, whose integrator needs f64 (f32 thrust on a 35 kN rotor
/// rounds by about 2 mN: with it a hover trim drifts by 5.6e-6 m/s in 60 s, against the
/// 1e-6 the simulation tests allow).
pub fn thrust_coefficient_at_collective(sigma_a: f64, twist: f64, theta0: f64, mu: f64, lambda: f64) -> f64 {
    0.5 * sigma_a * (theta0 * (1.0 / 3.0 + 0.5 * mu * mu) + twist * (0.25 + 0.25 * mu * mu) - 0.5 * lambda)
}

/// (M1) ring spacing per unit convection speed, rotor radii.
pub fn ring_spacing(ct: f64, blades: usize, factor: f64) -> f64 {
    (ct / 2.0).sqrt() * 2.0 * std::f64::consts::PI / blades as f64 * factor
}

/// Quadrature error target of the reference's k_ring (far below the crate's 1e-3 budget).
const K_RING_TOLERANCE: f64 = 1e-11;

/// k_ring(x, z) with core δ: for a coaxial ring (x = 0, every ring in axial flight) Maxwell's
/// closed form ([`crate::coaxial`], independent of the tables' quadrature), else by quadrature.
pub fn k_ring(x: f64, z: f64, core: f64) -> f64 {
    let zeta = (z * z + core * core).sqrt();
    if x == 0.0 {
        crate::coaxial::k_ring_coaxial(zeta)
    } else {
        crate::disk_mean::k_ring_bare_tol(x, zeta, K_RING_TOLERANCE).value
    }
}

/// Result of the reference RVM at one point.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceSolution {
    pub nu0: f64,
    /// Every root of (M3) found (ascending); the hover-side root is the last.
    pub roots: Vec<f64>,
    /// The hover-side (largest) root.
    pub nu: f64,
    /// (x, z, k_ring) of each ring at `nu`.
    pub rings: Vec<(f64, f64, f64)>,
}

/// Sub-intervals of the reference's root scan.
pub const REFERENCE_SCAN: usize = 64;

impl ReferenceConfig {
    /// S(ν) = Σ k_ring(x_m, z_m).
    pub fn ring_sum(&self, nu: f64, eta: f64, mu: f64, ct: f64) -> f64 {
        self.rings_at(nu, eta, mu, ct).iter().map(|r| r.2).sum()
    }

    /// (x_m, z_m, k_ring) for m = 1..N at ν (M1 with M10, M11, P6).
    pub fn rings_at(&self, nu: f64, eta: f64, mu: f64, ct: f64) -> Vec<(f64, f64, f64)> {
        let s = ring_spacing(ct, self.blades, self.spacing_factor);
        let nu_ver = nu - self.nu_peak / self.eta_peak * eta;
        (1..=self.rings)
            .map(|m| {
                let x = self.in_plane_transport * mu * s * (m as f64 - self.in_plane_age_offset);
                let z = nu_ver * s * m as f64;
                (x, z, k_ring(x, z, self.core_radius))
            })
            .collect()
    }

    /// (M9) δ = p (ν0(η, 0) − ν0(η, μ̄)).
    pub fn strength_offset(&self, eta: f64, mu: f64) -> f64 {
        if self.axial_strength == 0.0 {
            return 0.0;
        }
        self.axial_strength * (p13(eta, 0.0) - p13(eta, mu))
    }

    /// (M3) with (M9) at (η, μ̄, C_T): all roots of F(ν) = ν − ν0 − k_Γ (ν + δ) S(ν) on the
    /// bracket, by a [`REFERENCE_SCAN`]-interval scan and false position.
    pub fn solve(&self, eta: f64, mu: f64, ct: f64) -> ReferenceSolution {
        let nu0 = p13(eta, mu);
        let delta = self.strength_offset(eta, mu);
        if self.rings == 0 || self.k_gamma == 0.0 {
            return ReferenceSolution { nu0, roots: vec![nu0], nu: nu0, rings: self.rings_at(nu0, eta, mu, ct) };
        }
        let n = self.rings as f64;
        let k_max = k_ring(0.0, 0.0, self.core_radius) + 1e-9;
        let k_min = -0.2;
        let at = |k: f64| (nu0 + self.k_gamma * delta * n * k) / (1.0 - self.k_gamma * n * k);
        let (lo, hi) = (at(k_min), at(k_max));
        let f = |nu: f64| nu - nu0 - self.k_gamma * (nu + delta) * self.ring_sum(nu, eta, mu, ct);
        let roots = scan_roots(f, lo, hi, REFERENCE_SCAN);
        let nu = *roots.last().unwrap_or(&f64::NAN);
        ReferenceSolution { nu0, rings: self.rings_at(nu, eta, mu, ct), roots, nu }
    }
}
