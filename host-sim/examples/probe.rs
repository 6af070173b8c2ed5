use vrs_monitor::boundary::{crossing, RegionTable};
use vrs_monitor::params::{RvmConfig, RvmConstants};
use vrs_monitor::rvm::RingVortexModel;
fn main() {
    let a: Vec<f32> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let c = RvmConstants { k_gamma: a[0], nu_peak: a[1], eta_peak: a[2], core_radius: a[3], spacing_factor: a[4] };
    let sigma_a = 0.083 * 5.73;
    let ct = 0.00675;
    for n in [2u8, 3] {
        let m = match RingVortexModel::new(RvmConfig { constants: c, rings: n, blades: 4 }) {
            Ok(m) => m,
            Err(e) => {
                println!("{e}");
                return;
            }
        };
        let x = crossing(&m, sigma_a, ct, 0.0);
        let t = std::time::Instant::now();
        let tab = RegionTable::compute(&m, sigma_a, ct);
        println!(
            "N={n} mu=0: entry {:.3} exit {:.3} min {:.3} at {:.3}; closes {} at {:.3} (empty {}) [{:?}]",
            x.eta_entry,
            x.eta_exit,
            x.min_indicator,
            x.eta_at_min,
            tab.closes,
            tab.mu_bar_max,
            tab.empty,
            t.elapsed()
        );
    }
}
