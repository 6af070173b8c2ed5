//! `host-sim kring`: k_ring(x, z) of (M2) with the core (M5), from the crate's table and from
//! the f64 quadrature.

use clap::Args as ClapArgs;
use serde::Serialize;
use vrs_monitor::inflow::params::RvmConstants;
use vrs_monitor::inflow::rings::k_ring;
use vrs_tables_gen::reference;

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// In-plane offset of the ring centre, x / R (−10 to 10).
    #[arg(long, value_parser = crate::flags::in_range(-10.0f32, 10.0))]
    pub x: f32,
    /// Axial offset of the ring, z / R (positive below the disk; −10 to 10).
    #[arg(long, value_parser = crate::flags::in_range(-10.0f32, 10.0))]
    pub z: f32,
    /// Core radius δ / R (M5; 0.05 to 1); default: the paper's 0.1034.
    #[arg(long, default_value_t = RvmConstants::PAPER.core_radius, value_parser = crate::flags::in_range(0.05f32, 1.0))]
    pub core: f32,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct Out {
    x: f32,
    z: f32,
    core_radius: f32,
    k_ring: f32,
    dk_dx: f32,
    dk_dz: f32,
    outside_table: bool,
    k_ring_reference: f64,
}

pub fn run(a: &Args) -> Result<(), String> {
    if !(a.x.is_finite() && a.z.is_finite()) {
        return Err(format!("--x and --z must be finite numbers (got x = {}, z = {})", a.x, a.z));
    }
    let range = vrs_monitor::inflow::params::range::CORE_RADIUS;
    if !(a.core >= range.0 && a.core <= range.1) {
        return Err(format!("--core = {} is outside the accepted range [{}, {}]", a.core, range.0, range.1));
    }
    let s = k_ring(a.x, a.z, a.core);
    let out = Out {
        x: a.x,
        z: a.z,
        core_radius: a.core,
        k_ring: s.value,
        dk_dx: s.d_a,
        dk_dz: s.d_b,
        outside_table: s.outside,
        k_ring_reference: reference::k_ring(f64::from(a.x), f64::from(a.z), f64::from(a.core)),
    };
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
    } else {
        println!(
            "k_ring({}, {}) with core {} = {:.6} (f64 reference {:.6}, difference {:.2e}){}",
            out.x,
            out.z,
            out.core_radius,
            out.k_ring,
            out.k_ring_reference,
            f64::from(out.k_ring) - out.k_ring_reference,
            if out.outside_table { "; outside the table: far-field scaling" } else { "" }
        );
        println!("  dk/dx = {:.5}, dk/dz = {:.5}", out.dk_dx, out.dk_dz);
    }
    Ok(())
}
