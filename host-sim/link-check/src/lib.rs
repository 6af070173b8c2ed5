//! Entry points that firmware and ground tools would call, so the LTO'd object holds their whole
//! call graph. The panic handler calls a symbol that is defined nowhere: if any panicking path
//! survives optimisation, the object references `vrs_monitor_panic_path_is_reachable`.
//!
//! The default build is the firmware's: the monitor's façade only (vrs-monitor's default
//! features). `model-api` adds the layers' evaluation API (the RVM solve, momentum theory, the
//! table lookup, the boundary test), `ground-models` the comparison models and the
//! blade-element model; `.ci/check-link.sh` checks each.
#![no_std]

use vrs_monitor::{BoundaryTables, Inputs, Monitor, MonitorConfig, Outputs, Thrust, Tracking};

extern "C" {
    fn vrs_monitor_panic_path_is_reachable() -> !;
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // SAFETY: never defined; only its presence as an undefined symbol is inspected.
    unsafe { vrs_monitor_panic_path_is_reachable() }
}

/// The monitor as firmware builds it from its tables (either tracking), and a few updates.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub fn vrs_check_monitor(
    tables: &'static BoundaryTables,
    every_sample: bool,
    vx: f32,
    vz: f32,
    thrust: f32,
    rho: f32,
    omega: f32,
    dt: f32,
) -> u8 {
    let tracking = if every_sample { Tracking::EverySample } else { Tracking::Staggered };
    match Monitor::new(MonitorConfig { tracking, ..MonitorConfig::DAUPHIN }, tables) {
        Ok(mut m) => {
            let inputs = Inputs {
                vx_m_s: vx,
                vz_m_s: vz,
                thrust: Thrust::Newtons(thrust),
                density_kg_m3: rho,
                rotor_speed_rad_s: omega,
            };
            let mut level = 0;
            for _ in 0..4 {
                level = m.update(dt, &inputs).level as u8;
            }
            level
        }
        Err(_) => 255,
    }
}

/// `Monitor::update` alone, on a monitor configured elsewhere.
#[no_mangle]
pub fn vrs_check_update(m: &mut Monitor<'_>, dt: f32, inputs: &Inputs) -> Outputs {
    m.update(dt, inputs)
}

/// The tables computed from a configuration (the ground or host convenience).
#[no_mangle]
pub fn vrs_check_tables(lo: f32, hi: f32) -> u32 {
    let c = MonitorConfig::DAUPHIN;
    match BoundaryTables::compute(&c.rotor, c.constants, (lo, hi)) {
        Ok(t) => t.stored_crc32(),
        Err(_) => 0,
    }
}

/// The layers' evaluation API (feature `model-api`).
#[cfg(feature = "model-api")]
mod model_api {
    use vrs_monitor::inflow::momentum::{self, MassFlow};
    use vrs_monitor::inflow::params::RvmConfig;
    use vrs_monitor::inflow::rings::k_ring;
    use vrs_monitor::inflow::rvm::RingVortexModel;
    use vrs_monitor::inflow::{FlightPoint, RootChoice};
    use vrs_monitor::stability::boundary::RegionTable;

    /// RVM solve with a configuration validated at the call.
    #[no_mangle]
    pub extern "C" fn vrs_check_rvm(eta: f32, mu_bar: f32, ct: f32, prev: f32, rings: u8, blades: u8) -> f32 {
        match RingVortexModel::new(RvmConfig::paper(rings, blades)) {
            Ok(m) => {
                let choice = if prev > 0.0 { RootChoice::Near(prev) } else { RootChoice::HoverSide };
                let s = m.solve(FlightPoint { eta, mu_bar, ct }, choice);
                s.nu + s.nu_eta + s.nu_mu + f32::from(s.status.bits())
            }
            Err(_) => -1.0,
        }
    }

    /// Momentum theory and (P13).
    #[no_mangle]
    pub extern "C" fn vrs_check_momentum(eta: f32, mu_bar: f32, plain: bool) -> f32 {
        let s = momentum::solve(if plain { MassFlow::Plain } else { MassFlow::Augmented }, eta, mu_bar);
        s.nu + s.nu_eta
    }

    /// Table lookup with core.
    #[no_mangle]
    pub extern "C" fn vrs_check_k_ring(x: f32, z: f32, core: f32) -> f32 {
        let s = k_ring(x, z, core);
        s.value + s.d_a + s.d_b
    }

    /// The boundary test of a table.
    #[no_mangle]
    pub fn vrs_check_boundary(t: &RegionTable, mu_bar: f32, eta: f32) -> (bool, Option<f32>) {
        (t.contains(mu_bar, eta), t.mu_bar_to_leave(mu_bar, eta))
    }
}

/// The comparison models and the blade-element model (feature `ground-models`).
#[cfg(feature = "ground-models")]
mod ground_models {
    use vrs_monitor::inflow::models::{Johnson2005, Leishman, Model};
    use vrs_monitor::inflow::params::RvmConfig;
    use vrs_monitor::inflow::rvm::RingVortexModel;
    use vrs_monitor::inflow::InflowModel;
    use vrs_monitor::inflow::{FlightPoint, RootChoice};
    use vrs_monitor::{Inputs, Monitor, MonitorConfig, Thrust};

    fn model(which: u8, k: f32) -> Model {
        match which % 6 {
            0 => Model::MomentumTheory,
            1 => Model::Augmented,
            2 => Model::Johnson2005(Johnson2005 { kappa: k, f: k }),
            3 => Model::Leishman(Leishman { kappa: k }),
            4 => Model::Young,
            _ => Model::Johnson1980,
        }
    }

    /// A monitor on a comparison model chosen at run time (so every model's code is reachable).
    #[no_mangle]
    pub extern "C" fn vrs_check_monitor_comparison(
        which: u8,
        vx: f32,
        vz: f32,
        thrust: f32,
        rho: f32,
        omega: f32,
        dt: f32,
    ) -> u8 {
        match Monitor::with_comparison_model(MonitorConfig::DAUPHIN, model(which, vx)) {
            Ok(mut m) => {
                let inputs = Inputs {
                    vx_m_s: vx,
                    vz_m_s: vz,
                    thrust: Thrust::Newtons(thrust),
                    density_kg_m3: rho,
                    rotor_speed_rad_s: omega,
                };
                m.update(dt, &inputs).level as u8
            }
            Err(_) => 255,
        }
    }

    /// Every comparison model's solve, chosen at run time.
    #[no_mangle]
    pub extern "C" fn vrs_check_comparison(which: u8, eta: f32, mu_bar: f32, ct: f32, k: f32) -> f32 {
        match model(which, k).configure(0, 4) {
            Ok(m) => {
                let s = m.solve(FlightPoint { eta, mu_bar, ct }, RootChoice::HoverSide);
                s.nu + s.nu_eta + s.nu_mu
            }
            Err(_) => -1.0,
        }
    }

    /// The blade-element rotor's trim with rings (table T2).
    #[no_mangle]
    pub extern "C" fn vrs_check_bemt(ct: f32, mu_z: f32, mu: f32, taper: f32, three_state: bool) -> f32 {
        use vrs_monitor::bemt::{Airfoil, Blade, Inflow};
        let blade = Blade {
            rotor: vrs_monitor::Rotor::CASTLES_GRAY,
            taper_ratio: taper,
            root_cutout: 0.15,
            tip_loss: 0.97,
            airfoil: Airfoil::NACA0015,
            inflow: if three_state { Inflow::ThreeState } else { Inflow::Uniform },
        };
        match RingVortexModel::new(RvmConfig::paper(2, 3)) {
            Ok(m) => {
                let s = blade.trim_inclined(Some(&m), ct, mu_z, mu);
                s.theta_0 + s.cq + s.nu_radial[0]
            }
            Err(_) => -1.0,
        }
    }
}

/// Deliberate faults (feature `demo-faults` only): f64 arithmetic and a bounds-checked index.
#[cfg(feature = "demo-faults")]
#[no_mangle]
pub extern "C" fn vrs_check_demo_faults(i: usize, x: f32) -> f32 {
    let a = [1.0f32, 2.0, 3.0, 4.0];
    a[i] * (f64::from(x) * 1.1) as f32
}
