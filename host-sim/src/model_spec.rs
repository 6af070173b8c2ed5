//! Model names on host-sim's command line: `mt`, `augmented`, `rvm` (= `rvm-calibrated`),
//! `rvm-paper`, `rvm-calibrated`, `rvm:FILE.toml`, `johnson2005`, `leishman`, `young`,
//! `johnson1980`.

use crate::presets;
use vrs_monitor::inflow::models::{AnyModel, ComparisonModel};
use vrs_monitor::monitor::MonitorModel;

/// All names accepted by `--models all`.
pub const ALL: [&str; 8] =
    ["mt", "augmented", "rvm-paper", "rvm-calibrated", "johnson2005", "leishman", "young", "johnson1980"];

/// A parsed model name.
#[derive(Clone, Debug)]
pub enum ModelSpec {
    Rvm(presets::ModelPreset),
    Comparison(ComparisonModel),
}

impl ModelSpec {
    /// Parses a model name (see the module docs).
    pub fn parse(name: &str) -> Result<ModelSpec, String> {
        Ok(match name {
            "mt" => ModelSpec::Comparison(ComparisonModel::MomentumTheory),
            "augmented" => ModelSpec::Comparison(ComparisonModel::Augmented),
            "johnson2005" => ModelSpec::Comparison(ComparisonModel::Johnson2005 { kappa: 1.0, f: 1.0 }),
            // Leishman's κ = 1.15 (MODEL.md §7).
            "leishman" => ModelSpec::Comparison(ComparisonModel::Leishman { kappa: 1.15 }),
            "young" => ModelSpec::Comparison(ComparisonModel::Young),
            "johnson1980" => ModelSpec::Comparison(ComparisonModel::Johnson1980),
            "rvm" | "rvm-calibrated" => ModelSpec::Rvm(presets::model("calibrated")?),
            "rvm-paper" => ModelSpec::Rvm(presets::model("paper")?),
            other => match other.strip_prefix("rvm:") {
                Some(path) => ModelSpec::Rvm(presets::model(path)?),
                None => {
                    return Err(format!("unknown model `{other}` (accepted: {}, rvm, rvm:FILE.toml)", ALL.join(", ")))
                }
            },
        })
    }

    /// Parses a comma-separated list (`all` for every model).
    pub fn parse_list(names: &[String]) -> Result<Vec<(String, ModelSpec)>, String> {
        let names: Vec<String> =
            if names.iter().any(|n| n == "all") { ALL.iter().map(|s| s.to_string()).collect() } else { names.to_vec() };
        names.iter().map(|n| ModelSpec::parse(n).map(|m| (n.clone(), m))).collect()
    }

    /// The model with `rings` rings (RVM) on a rotor of `blades` blades.
    pub fn build(&self, rings: u8, blades: u8) -> Result<AnyModel, String> {
        match self {
            ModelSpec::Rvm(p) => p.model(rings, blades).map(AnyModel::Rvm),
            ModelSpec::Comparison(c) => Ok(AnyModel::Comparison(*c)),
        }
    }

    /// The monitor's model choice.
    pub fn monitor_model(&self) -> MonitorModel {
        match self {
            ModelSpec::Rvm(p) => MonitorModel::Rvm(p.constants),
            ModelSpec::Comparison(c) => MonitorModel::Comparison(*c),
        }
    }
}
