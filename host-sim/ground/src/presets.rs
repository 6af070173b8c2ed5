//! Rotor and model presets: built-in names or user TOML files, validated with errors that
//! name the field and its accepted range.

use serde::Deserialize;
use std::path::Path;
use vrs_monitor::inflow::params::RvmConfig;
use vrs_monitor::inflow::rvm::RingVortexModel;
use vrs_monitor::{MonitorConfig, OperatingRange, Rotor, RvmConstants, G};

/// The shipped calibrated preset (written by `host-sim calibrate`).
pub const CALIBRATED_TOML: &str = include_str!("../../presets/calibrated.toml");
/// The model without (M9) and (M10), (P8) strength and (M1) sweep, calibrated to the same targets
/// (for comparison figures).
pub const CALIBRATED_P8_M1_TOML: &str = include_str!("../../presets/calibrated-p8-m1.toml");

/// A rotor with the nominal flight condition the boundary is computed for.
#[derive(Clone, Debug)]
pub struct RotorPreset {
    pub name: String,
    pub rotor: Rotor,
    /// Nominal mass, kg.
    pub mass_kg: f32,
    /// Nominal air density, kg/m³.
    pub density_kg_m3: f32,
}

impl RotorPreset {
    /// Nominal thrust (weight), N.
    pub fn thrust_n(&self) -> f32 {
        self.mass_kg * G
    }
    /// Nominal C_T.
    pub fn ct(&self) -> f32 {
        self.rotor.thrust_coefficient(self.thrust_n(), self.density_kg_m3, self.rotor.rotor_speed_rad_s)
    }
    /// Nominal V_h, m/s.
    pub fn v_h_m_s(&self) -> f32 {
        self.rotor.hover_induced_velocity_m_s(self.thrust_n(), self.density_kg_m3)
    }
    /// σ a.
    pub fn sigma_a(&self) -> f32 {
        self.rotor.solidity * self.rotor.lift_slope_per_rad
    }

    /// The operating envelope the boundary tables cover: the Dauphin's
    /// (`MonitorConfig::DAUPHIN`, 2000–5500 kg about its 3500 kg), with the mass range scaled
    /// to this rotor's nominal mass.
    pub fn operating(&self) -> OperatingRange {
        let d = MonitorConfig::DAUPHIN;
        let scale = self.mass_kg / d.nominal_mass_kg;
        OperatingRange { mass_kg: (d.operating.mass_kg.0 * scale, d.operating.mass_kg.1 * scale), ..d.operating }
    }

    /// The monitor's configuration for this rotor and `constants` (the Dauphin's hysteresis,
    /// filter and tracking).
    pub fn monitor_config(&self, constants: RvmConstants) -> MonitorConfig {
        MonitorConfig {
            rotor: self.rotor,
            constants,
            nominal_mass_kg: self.mass_kg,
            nominal_density_kg_m3: self.density_kg_m3,
            operating: self.operating(),
            ..MonitorConfig::DAUPHIN
        }
    }
}

/// A rotor file (TOML). Angles in degrees for readability.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RotorFile {
    name: Option<String>,
    radius_m: f32,
    blades: u8,
    solidity: f32,
    lift_slope_per_rad: f32,
    twist_deg: f32,
    rotor_speed_rad_s: f32,
    mass_kg: f32,
    density_kg_m3: f32,
}

/// A rotor file (TOML) that names a JSBSim definition, with the nominal condition given
/// separately (each overrides what the JSBSim files give).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JsbsimRotorFile {
    name: Option<String>,
    /// An FGRotor or aircraft file, relative to this file.
    jsbsim: String,
    mass_kg: Option<f32>,
    density_kg_m3: Option<f32>,
}

/// ISA sea-level density, kg/m³: the nominal density of a JSBSim rotor unless given.
pub const ISA_SEA_LEVEL_DENSITY_KG_M3: f32 = 1.225;

/// A JSBSim FGRotor or aircraft file as a rotor preset (the mapping of [`crate::jsbsim`]): the
/// mass from the aircraft (the file itself, or the aircraft JSBSim's layout shows using the
/// rotor) unless `mass_kg` is given, the density ISA sea level unless given.
pub fn jsbsim_rotor(path: &Path, mass_kg: Option<f32>, density_kg_m3: Option<f32>) -> Result<RotorPreset, String> {
    let d = crate::jsbsim::read_definition(path)?;
    let mass_kg = match (mass_kg, d.aircraft()) {
        (Some(m), _) => m,
        (None, Some(a)) => a.mass_kg as f32,
        (None, None) => {
            return Err(format!(
                "JSBSim rotor {}: a rotor file has no mass, and no aircraft file of JSBSim's layout \
                 (AIRCRAFT/Engines/{}.xml named by a thruster of AIRCRAFT/*.xml) uses it: give the aircraft file \
                 instead, or a rotor TOML file with jsbsim = \"{}\" and mass_kg",
                path.display(),
                path.file_stem().map(|s| s.to_string_lossy()).unwrap_or_default(),
                path.display()
            ))
        }
    };
    let name = d.aircraft().map(|a| a.name.clone()).unwrap_or_else(|| d.rotor().name.clone());
    Ok(RotorPreset {
        name,
        rotor: d.rotor().rotor,
        mass_kg,
        density_kg_m3: density_kg_m3.unwrap_or(ISA_SEA_LEVEL_DENSITY_KG_M3),
    })
}

fn is_xml(spec: &str) -> bool {
    Path::new(spec).extension().is_some_and(|x| x.eq_ignore_ascii_case("xml"))
}

/// `dauphin`, `castles-gray`, a rotor TOML file, or a JSBSim FGRotor or aircraft file (`.xml`,
/// [`jsbsim_rotor`]).
pub fn rotor(spec: &str) -> Result<RotorPreset, String> {
    let p = match spec {
        // MODEL.md §8: 3500 kg, sea level; Ω = 36.65 rad/s (350 rpm) is an assumption.
        "dauphin" => {
            RotorPreset { name: "dauphin".into(), rotor: Rotor::DAUPHIN, mass_kg: 3500.0, density_kg_m3: 1.225 }
        }
        // Wind-tunnel model at 1200 rpm; "mass" is the thrust for C_T = 0.004 (a mid-range run).
        "castles-gray" => {
            let r = Rotor::CASTLES_GRAY;
            let tip = r.rotor_speed_rad_s * r.radius_m;
            let thrust = 0.004 * 1.225 * r.disk_area_m2() * tip * tip;
            RotorPreset { name: "castles-gray".into(), rotor: r, mass_kg: thrust / G, density_kg_m3: 1.225 }
        }
        path if is_xml(path) => jsbsim_rotor(Path::new(path), None, None)?,
        path => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("cannot read rotor file {path}: {e} (or use dauphin, castles-gray)"))?;
            let table: toml::Table = toml::from_str(&text).map_err(|e| format!("rotor file {path}: {e}"))?;
            if table.contains_key("jsbsim") {
                let f: JsbsimRotorFile = toml::from_str(&text).map_err(|e| format!("rotor file {path}: {e}"))?;
                let xml = Path::new(path).parent().unwrap_or(Path::new(".")).join(&f.jsbsim);
                let mut p =
                    jsbsim_rotor(&xml, f.mass_kg, f.density_kg_m3).map_err(|e| format!("rotor file {path}: {e}"))?;
                if let Some(n) = f.name {
                    p.name = n;
                }
                return checked(p);
            }
            let f: RotorFile = toml::from_str(&text).map_err(|e| format!("rotor file {path}: {e}"))?;
            let name = f.name.unwrap_or_else(|| {
                Path::new(path).file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default()
            });
            RotorPreset {
                name,
                rotor: Rotor {
                    radius_m: f.radius_m,
                    blades: f.blades,
                    solidity: f.solidity,
                    lift_slope_per_rad: f.lift_slope_per_rad,
                    twist_rad: f.twist_deg.to_radians(),
                    rotor_speed_rad_s: f.rotor_speed_rad_s,
                },
                mass_kg: f.mass_kg,
                density_kg_m3: f.density_kg_m3,
            }
        }
    };
    checked(p)
}

/// `p` with its rotor, mass and density validated.
fn checked(p: RotorPreset) -> Result<RotorPreset, String> {
    p.rotor.validate().map_err(|e| format!("rotor {}: {e}", p.name))?;
    for (field, v, lo, hi) in [("mass_kg", p.mass_kg, 0.01, 1.0e5), ("density_kg_m3", p.density_kg_m3, 0.3, 1.5)] {
        if !(v.is_finite() && v >= lo && v <= hi) {
            return Err(format!("rotor {}: {field} = {v} is outside the accepted range [{lo}, {hi}]", p.name));
        }
    }
    Ok(p)
}

/// A model-constants file (TOML), as written by `host-sim calibrate`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)] // the constants are read through RvmConstants; these fields check the keys
struct ModelFile {
    name: Option<String>,
    k_gamma: f32,
    nu_peak: f32,
    eta_peak: f32,
    core_radius: f32,
    spacing_factor: f32,
    /// (M9); absent in files written before it existed (then 0, the paper's (P8)).
    axial_strength: Option<f32>,
    /// (M10); absent in older files (then 0, the paper's (M1)).
    in_plane_age_offset: Option<f32>,
    /// (M11); absent in older files (then 1, the paper's (M1)).
    in_plane_transport: Option<f32>,
    /// Free-form provenance (the calibration's targets and residuals).
    #[allow(dead_code)]
    calibration: Option<toml::Value>,
}

/// Model constants with a name.
#[derive(Clone, Debug)]
pub struct ModelPreset {
    pub name: String,
    pub constants: RvmConstants,
}

impl ModelPreset {
    /// The validated model with `rings` rings on a rotor of `blades` blades.
    pub fn model(&self, rings: u8, blades: u8) -> Result<RingVortexModel, String> {
        RingVortexModel::new(RvmConfig { constants: self.constants, rings, blades })
            .map_err(|e| format!("preset {}: {e}", self.name))
    }
}

/// Parses a model-constants TOML text. The constants deserialise straight into the crate's
/// `RvmConstants` (its `serde` feature), as firmware tooling would load them; `ModelFile`
/// adds the strict check for unknown keys and the optional name and provenance.
pub fn parse_model(name: &str, text: &str) -> Result<ModelPreset, String> {
    let f: ModelFile = toml::from_str(text).map_err(|e| format!("model preset {name}: {e}"))?;
    let constants: RvmConstants = toml::from_str(text).map_err(|e| format!("model preset {name}: {e}"))?;
    if let Some(n) = &f.name {
        crate::names::label(n).map_err(|e| format!("model preset {name}: name: {e}"))?;
    }
    let p = ModelPreset { name: f.name.unwrap_or_else(|| name.to_string()), constants };
    p.model(2, 4)?; // validates every constant
    Ok(p)
}

/// `paper`, `calibrated`, or a TOML file.
pub fn model(spec: &str) -> Result<ModelPreset, String> {
    match spec {
        "paper" => Ok(ModelPreset { name: "paper".into(), constants: RvmConstants::PAPER }),
        "calibrated" => parse_model("calibrated", CALIBRATED_TOML),
        "calibrated-p8-m1" => parse_model("calibrated-p8-m1", CALIBRATED_P8_M1_TOML),
        path => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("cannot read model preset {path}: {e} (or use paper, calibrated)"))?;
            parse_model(path, &text)
        }
    }
}
