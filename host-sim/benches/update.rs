//! Desktop benchmarks (criterion): `Monitor::update` per input class of the canned profile
//! (staggered and every-sample tracking), one RVM solve and one tracked RVM step (the monitor's fixed-cost path), the cheapest possible monitor (momentum theory, no rings), and one k_ring
//! from the table against the same value computed directly in f32 (elliptic integrals by AGM
//! and a fixed Gauss–Legendre rule on the 1-D disk-mean integral) — the cost of doing the
//! steps without tables. `cargo bench -p host-sim`.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use vrs_canned as canned;
use vrs_monitor::inflow::models::Model;
use vrs_monitor::inflow::params::{RvmConfig, RvmConstants};
use vrs_monitor::inflow::rings::k_ring;
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::inflow::{FlightPoint, RootChoice};
use vrs_monitor::{BoundaryTables, Monitor, MonitorConfig, Tracking};

/// Complete elliptic integrals K, E by AGM in f32 (5 steps: f32 precision for m ≤ 0.999).
fn ellip_f32(m: f32) -> (f32, f32) {
    let (mut a, mut b) = (1.0f32, (1.0 - m).sqrt());
    let (mut sum, mut p) = (0.5 * m, 0.5f32);
    for _ in 0..5 {
        let c = 0.5 * (a - b);
        let an = 0.5 * (a + b);
        b = (a * b).sqrt();
        a = an;
        p *= 2.0;
        sum += p * c * c;
    }
    let k = std::f32::consts::FRAC_PI_2 / a;
    (k, k * (1.0 - sum))
}

/// (M4) axial velocity of the unit ring, f32.
fn field_f32(rho: f32, z: f32) -> f32 {
    let d2 = (1.0 + rho) * (1.0 + rho) + z * z;
    let (k, e) = ellip_f32(4.0 * rho / d2);
    let q2 = (1.0 - rho) * (1.0 - rho) + z * z;
    (k + (1.0 - rho * rho - z * z) / q2 * e) / (2.0 * std::f32::consts::PI * d2.sqrt())
}

/// 8-point Gauss–Legendre nodes and weights on [−1, 1].
const GL8: [(f32, f32); 8] = [
    (-0.960_289_9, 0.101_228_54),
    (-0.796_666_5, 0.222_381_03),
    (-0.525_532_4, 0.313_706_65),
    (-0.183_434_64, 0.362_683_8),
    (0.183_434_64, 0.362_683_8),
    (0.525_532_4, 0.313_706_65),
    (0.796_666_5, 0.222_381_03),
    (0.960_289_9, 0.101_228_54),
];

/// k_ring(x, z) with core δ computed directly in f32: the 1-D reduction of the disk mean,
/// 4 panels split at |1 − x| and 1, 8 Gauss points each (32 field evaluations).
pub fn k_ring_direct_f32(x: f32, z: f32, core: f32) -> f32 {
    let zeta = (z * z + core * core).sqrt();
    let lo = if x > 1.0 { x - 1.0 } else { 0.0 };
    let mut br = [lo, (1.0 - x).abs(), 1.0, x + 1.0];
    br.sort_by(|a, b| a.total_cmp(b));
    let angle = |rho: f32| {
        if x == 0.0 {
            return if rho < 1.0 { std::f32::consts::TAU } else { 0.0 };
        }
        let c = (1.0 - x * x - rho * rho) / (2.0 * x * rho);
        if c >= 1.0 {
            std::f32::consts::TAU
        } else if c <= -1.0 {
            0.0
        } else {
            2.0 * (std::f32::consts::PI - c.acos())
        }
    };
    let mut sum = 0.0;
    for w in br.windows(2).chain(std::iter::once(&[br[3], br[3]][..])) {
        let (a, b) = (w[0].max(lo), w[1]);
        if b <= a {
            continue;
        }
        let (h, m) = (0.5 * (b - a), 0.5 * (a + b));
        for (t, wt) in GL8 {
            let rho = m + h * t;
            sum += wt * h * field_f32(rho, zeta) * rho * angle(rho);
        }
    }
    sum / std::f32::consts::PI
}

fn benches(c: &mut Criterion) {
    let d = MonitorConfig::DAUPHIN;
    let tables = BoundaryTables::compute(&d.rotor, d.constants, d.ct_range()).expect("valid");
    let rvm = Monitor::new(d, &tables).expect("valid");
    let every = Monitor::new(MonitorConfig { tracking: Tracking::EverySample, ..d }, &tables).expect("valid");
    let mt = Monitor::with_comparison_model(d, Model::MomentumTheory).expect("valid");
    for (k, class) in canned::CLASSES.iter().enumerate() {
        let (_, dt, inputs) = canned::sample(k * canned::PER_CLASS + canned::PER_CLASS / 2);
        let mut m = rvm.clone();
        m.update(dt, &inputs);
        c.bench_function(&format!("update/rvm/{class}"), |b| b.iter(|| m.update(black_box(dt), black_box(&inputs))));
        let mut m = every.clone();
        m.update(dt, &inputs);
        c.bench_function(&format!("update/rvm_every_sample/{class}"), |b| {
            b.iter(|| m.update(black_box(dt), black_box(&inputs)))
        });
        let mut m = mt.clone();
        m.update(dt, &inputs);
        c.bench_function(&format!("update/momentum_theory/{class}"), |b| {
            b.iter(|| m.update(black_box(dt), black_box(&inputs)))
        });
    }
    let model =
        RingVortexModel::new(RvmConfig { constants: RvmConstants::CALIBRATED, rings: 2, blades: 4 }).expect("valid");
    let p = FlightPoint { eta: -0.9, mu_bar: 0.1, ct: 0.0068 };
    c.bench_function("rvm_solve/n2_vrs", |b| b.iter(|| model.solve(black_box(p), RootChoice::HoverSide)));
    // The monitor's fixed-cost step at the same point, continued from its root.
    let checked = p.check().expect("finite point");
    let (base, _, offset) = model.track_baseline(&checked, f32::NAN, f32::NAN);
    let root = model.solve(p, RootChoice::HoverSide).nu;
    c.bench_function("rvm_track/n2_vrs", |b| {
        b.iter(|| model.track(black_box(&checked), black_box(root), &base, &offset))
    });
    let core = RvmConstants::CALIBRATED.core_radius;
    c.bench_function("k_ring/table", |b| b.iter(|| k_ring(black_box(0.3), black_box(0.1), core)));
    c.bench_function("k_ring/direct_f32", |b| b.iter(|| k_ring_direct_f32(black_box(0.3), black_box(0.1), core)));
    // Accuracy of the direct f32 quadrature, for the record.
    let worst = (0..=20)
        .flat_map(|i| (0..=20).map(move |j| (0.1 * i as f32, 0.1 * j as f32)))
        .map(|(x, z)| (k_ring_direct_f32(x, z, core) - k_ring(x, z, core).value).abs())
        .fold(0.0f32, f32::max);
    eprintln!("direct f32 k_ring vs table: worst difference {worst:.2e} on x, z ∈ [0, 2]");
}

criterion_group! {
    name = group;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = benches
}
criterion_main!(group);
