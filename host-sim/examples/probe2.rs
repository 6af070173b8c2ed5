use vrs_monitor::params::RvmConfig;
use vrs_monitor::rvm::{FlightPoint, RingVortexModel, RootChoice};
fn main() {
    for n in [2u8, 3] {
        let m = RingVortexModel::new(RvmConfig::paper(n, 4)).unwrap();
        let mut best = (f32::INFINITY, 0.0);
        let mut prev = f32::NAN;
        for i in 0..=3500 {
            let eta = 0.5 - 0.001 * i as f32;
            let s = m.solve(
                FlightPoint { eta, mu_bar: 0.0, ct: 0.006 },
                if prev.is_nan() { RootChoice::HoverSide } else { RootChoice::Near(prev) },
            );
            prev = s.nu;
            if 1.0 + s.nu_eta < best.0 {
                best = (1.0 + s.nu_eta, eta);
            }
        }
        println!("N={n}: min 1+nu_eta = {:.4} at eta {:.3}", best.0, best.1);
    }
}
