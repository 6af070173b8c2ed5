//! `host-sim profile`: synthetic descent profiles in the replay format (`time_s, vx_m_s,
//! vz_m_s, mass_kg, density_kg_m3, rotor_speed_rad_s`), optionally with seeded Gaussian noise on
//! the velocities.
//!
//! - `constant-vx`: the Dauphin test technique — constant V_x (given as V_x/V_h), a hover or
//!   level hold, then a steady ramp of the descent rate.
//! - `steep-approach`: constant descent rate while decelerating from cruise to hover.
//! - `segmented-approach` (noise abatement): a steep segment at constant speed, then a shallow
//!   decelerating segment to hover.
//! - `contract`: the descent every interface of the monitor is checked on (`vrs_canned::contract`:
//!   a descent into the VRS and out with every kind of unusable sample, 50 Hz, the Dauphin; the
//!   rate, noise and rotor options do not apply), with a measured thrust or the weight.

use crate::flags::in_range;
use crate::presets::{self, RotorPreset};
use clap::{Args as ClapArgs, Subcommand};
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use std::io::Write;
use std::path::PathBuf;

#[derive(ClapArgs, Debug)]
pub struct Args {
    #[command(subcommand)]
    pub kind: Kind,
    /// Output CSV (default and `-`: standard output).
    #[arg(short = 'o', long, global = true)]
    pub output: Option<PathBuf>,
    /// Rotor preset (V_h, mass, density, rotor speed).
    #[arg(long, default_value = "dauphin", global = true)]
    pub rotor: String,
    /// Sample rate, Hz (1 to 1000).
    #[arg(long, default_value_t = 20.0, global = true, value_parser = in_range(1.0, 1000.0))]
    pub rate_hz: f64,
    /// Standard deviation of Gaussian noise added to V_x and V_z, m/s (0: none; 0 to 20).
    #[arg(long, default_value_t = 0.0, global = true, value_parser = in_range(0.0, 20.0))]
    pub noise_m_s: f64,
    /// Seed of the noise (any unsigned 64-bit integer).
    #[arg(long, default_value_t = 1, global = true)]
    pub seed: u64,
}

#[derive(Subcommand, Debug, Clone)]
pub enum Kind {
    /// Constant V_x, then a descent-rate ramp (the Dauphin test technique).
    ConstantVx {
        /// V_x / V_h (the Dauphin tests: 0, 0.23, 0.69, 0.92, 1.16, 1.85; accepted 0 to 5).
        #[arg(long, value_parser = in_range(0.0, 5.0))]
        vx_over_vh: f64,
        /// Hold before the ramp, s (0 to 600).
        #[arg(long, default_value_t = 5.0, value_parser = in_range(0.0, 600.0))]
        hold_s: f64,
        /// Rate of increase of the descent rate, m/s² (0.01 to 10).
        #[arg(long, default_value_t = 0.3, value_parser = in_range(0.01, 10.0))]
        ramp_m_s2: f64,
        /// Largest descent rate, m/s (then held for 5 s; 0.1 to 100).
        #[arg(long, default_value_t = 25.0, value_parser = in_range(0.1, 100.0))]
        max_descent_m_s: f64,
    },
    /// Constant descent rate while decelerating to hover.
    SteepApproach {
        /// Initial forward speed, m/s (0 to 100).
        #[arg(long, default_value_t = 25.0, value_parser = in_range(0.0, 100.0))]
        start_speed_m_s: f64,
        /// Descent rate, m/s (0 to 100).
        #[arg(long, default_value_t = 4.0, value_parser = in_range(0.0, 100.0))]
        descent_m_s: f64,
        /// Deceleration, m/s² (0.01 to 10).
        #[arg(long, default_value_t = 0.5, value_parser = in_range(0.01, 10.0))]
        decel_m_s2: f64,
    },
    /// A steep segment at constant speed, then a shallow decelerating one to hover.
    SegmentedApproach {
        /// Forward speed of the steep segment, m/s (0 to 100).
        #[arg(long, default_value_t = 30.0, value_parser = in_range(0.0, 100.0))]
        speed_m_s: f64,
        /// Glide angle of the first segment, degrees (0 to 89).
        #[arg(long, default_value_t = 9.0, value_parser = in_range(0.0, 89.0))]
        steep_deg: f64,
        /// Duration of the steep segment, s (0 to 600).
        #[arg(long, default_value_t = 40.0, value_parser = in_range(0.0, 600.0))]
        steep_s: f64,
        /// Glide angle of the second segment, degrees (0 to 89).
        #[arg(long, default_value_t = 4.0, value_parser = in_range(0.0, 89.0))]
        shallow_deg: f64,
        /// Deceleration of the second segment, m/s² (0.01 to 10).
        #[arg(long, default_value_t = 0.4, value_parser = in_range(0.01, 10.0))]
        decel_m_s2: f64,
    },
    /// The interfaces' contract descent: into the VRS and out, with every kind of unusable
    /// sample (the values written exactly: shortest round-trip, NaN and inf as such).
    Contract {
        /// The thrust given: `measured` (a thrust_n column) or `weight` (mass_kg, load_factor).
        #[arg(long, value_enum, default_value = "measured")]
        thrust: ContractThrustArg,
    },
}

/// `profile contract --thrust`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ContractThrustArg {
    Measured,
    Weight,
}

/// Writes a contract descent (`vrs_canned::contract`) in the replay format, every value in its
/// shortest round-trip form.
pub fn write_contract(w: &mut dyn Write, thrust: ContractThrustArg) -> Result<(), String> {
    use vrs_canned::ContractThrust;
    let which = match thrust {
        ContractThrustArg::Measured => ContractThrust::Measured,
        ContractThrustArg::Weight => ContractThrust::Weight,
    };
    let mut c = csv::Writer::from_writer(w);
    let thrust_columns: &[&str] = match which {
        ContractThrust::Measured => &["thrust_n"],
        ContractThrust::Weight => &["mass_kg", "load_factor"],
    };
    let header: Vec<&str> = ["time_s", "vx_m_s", "vz_m_s"]
        .into_iter()
        .chain(thrust_columns.iter().copied())
        .chain(["density_kg_m3", "rotor_speed_rad_s"])
        .collect();
    c.write_record(&header).map_err(|e| e.to_string())?;
    for i in 0..vrs_canned::CONTRACT_LEN {
        let (t, x) = vrs_canned::contract(which, i);
        let (_, thrust_n, mass, load) = x.thrust.to_source();
        let mut row = vec![t.to_string(), x.vx_m_s.to_string(), x.vz_m_s.to_string()];
        match which {
            ContractThrust::Measured => row.push(thrust_n.to_string()),
            ContractThrust::Weight => row.extend([mass.to_string(), load.to_string()]),
        }
        row.extend([x.density_kg_m3.to_string(), x.rotor_speed_rad_s.to_string()]);
        c.write_record(&row).map_err(|e| e.to_string())?;
    }
    c.flush().map_err(|e| e.to_string())
}

/// (t, V_x, V_z) samples of a profile, without noise.
pub fn samples(kind: &Kind, v_h: f64, rate_hz: f64) -> Samples {
    let dt = 1.0 / rate_hz;
    let duration = match *kind {
        Kind::Contract { .. } => vrs_canned::CONTRACT_LEN as f64 * vrs_canned::CONTRACT_DT_S,
        Kind::ConstantVx { hold_s, ramp_m_s2, max_descent_m_s, .. } => hold_s + max_descent_m_s / ramp_m_s2 + 5.0,
        Kind::SteepApproach { start_speed_m_s, decel_m_s2, .. } => start_speed_m_s / decel_m_s2 + 10.0,
        Kind::SegmentedApproach { speed_m_s, steep_s, decel_m_s2, .. } => steep_s + speed_m_s / decel_m_s2 + 10.0,
    };
    Samples { kind: kind.clone(), v_h, dt, k: 0, n: (duration / dt).round() as u64 + 1 }
}

/// The rows of a profile, computed one at a time (constant memory).
pub struct Samples {
    kind: Kind,
    v_h: f64,
    dt: f64,
    k: u64,
    n: u64,
}

impl Samples {
    /// Rows in the profile.
    pub fn len(&self) -> u64 {
        self.n
    }

    /// No rows at all.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
}

impl Iterator for Samples {
    type Item = (f64, f64, f64);
    fn next(&mut self) -> Option<(f64, f64, f64)> {
        if self.k >= self.n {
            return None;
        }
        let t = self.k as f64 * self.dt;
        self.k += 1;
        Some(match self.kind {
            Kind::ConstantVx { vx_over_vh, hold_s, ramp_m_s2, max_descent_m_s } => {
                let descent = ((t - hold_s).max(0.0) * ramp_m_s2).min(max_descent_m_s);
                (t, vx_over_vh * self.v_h, -descent)
            }
            Kind::SteepApproach { start_speed_m_s, descent_m_s, decel_m_s2 } => {
                let t_end = start_speed_m_s / decel_m_s2;
                let v = (start_speed_m_s - decel_m_s2 * t).max(0.0);
                // Level-off over the last 5 s of the deceleration.
                let vz = -descent_m_s * ((t_end + 5.0 - t) / 5.0).clamp(0.0, 1.0);
                (t, v, vz)
            }
            Kind::SegmentedApproach { speed_m_s, steep_deg, steep_s, shallow_deg, decel_m_s2 } => {
                let (v, gamma) = if t < steep_s {
                    (speed_m_s, steep_deg)
                } else {
                    ((speed_m_s - decel_m_s2 * (t - steep_s)).max(0.0), shallow_deg)
                };
                let g = gamma.to_radians();
                (t, v * g.cos(), -v * g.sin())
            }
            // Written by `write_contract`, not through these rows.
            Kind::Contract { .. } => (t, 0.0, 0.0),
        })
    }
}

/// Most rows a profile may have (a stated limit: 10 M rows is about 250 MB of CSV).
pub const MAX_ROWS: u64 = 10_000_000;

/// Writes a profile in the replay format.
pub fn write(w: &mut dyn Write, rows: Samples, rotor: &RotorPreset, noise_m_s: f64, seed: u64) -> Result<(), String> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let normal = Normal::new(0.0, noise_m_s.max(0.0)).map_err(|e| e.to_string())?;
    let mut c = csv::Writer::from_writer(w);
    c.write_record(["time_s", "vx_m_s", "vz_m_s", "mass_kg", "density_kg_m3", "rotor_speed_rad_s"])
        .map_err(|e| e.to_string())?;
    for (t, vx, vz) in rows {
        let (nx, nz) = if noise_m_s > 0.0 { (normal.sample(&mut rng), normal.sample(&mut rng)) } else { (0.0, 0.0) };
        c.write_record([
            format!("{t:.4}"),
            format!("{:.4}", vx + nx),
            format!("{:.4}", vz + nz),
            format!("{}", rotor.mass_kg),
            format!("{}", rotor.density_kg_m3),
            format!("{}", rotor.rotor.rotor_speed_rad_s),
        ])
        .map_err(|e| e.to_string())?;
    }
    c.flush().map_err(|e| e.to_string())
}

pub fn run(a: &Args) -> Result<(), String> {
    if let Kind::Contract { thrust } = a.kind {
        return match a.output.as_ref().filter(|p| p.as_os_str() != "-") {
            Some(p) => {
                let mut f = std::io::BufWriter::new(
                    std::fs::File::create(p).map_err(|e| format!("cannot create {}: {e}", p.display()))?,
                );
                write_contract(&mut f, thrust)?;
                eprintln!("wrote {} rows to {}", vrs_canned::CONTRACT_LEN, p.display());
                Ok(())
            }
            None => write_contract(&mut std::io::stdout().lock(), thrust),
        };
    }
    let rotor = presets::rotor(&a.rotor)?;
    let rows = samples(&a.kind, f64::from(rotor.v_h_m_s()), a.rate_hz);
    let n = rows.len();
    if n > MAX_ROWS {
        return Err(format!(
            "the profile would have {n} rows, more than the limit of {MAX_ROWS}: lower --rate-hz or the durations"
        ));
    }
    match a.output.as_ref().filter(|p| p.as_os_str() != "-") {
        Some(p) => {
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(p).map_err(|e| format!("cannot create {}: {e}", p.display()))?,
            );
            eprintln!("profile: writing {n} rows to {}", p.display());
            write(&mut f, rows, &rotor, a.noise_m_s, a.seed)?;
            eprintln!("wrote {n} rows to {}", p.display());
        }
        None => write(&mut std::io::stdout().lock(), rows, &rotor, a.noise_m_s, a.seed)?,
    }
    Ok(())
}
