//! Model names on host-sim's command line: `mt`, `augmented`, `rvm` (= `rvm-calibrated`),
//! `rvm-paper`, `rvm-calibrated`, `rvm:FILE.toml`, `johnson2005`, `leishman`, `young`,
//! `johnson1980`. The models are the crate's one model choice, [`Model`]; `--models all` is
//! [`Model::ALL`] under these names.

use crate::presets;
use vrs_monitor::inflow::models::{ConfiguredModel, Model};
use vrs_monitor::inflow::params::RvmConstants;

/// The command-line name of one of [`Model::ALL`] (an RVM with other constants has none).
pub fn name(model: &Model) -> Option<&'static str> {
    Some(match model {
        Model::Rvm(c) if *c == RvmConstants::PAPER => "rvm-paper",
        Model::Rvm(c) if *c == RvmConstants::CALIBRATED => "rvm-calibrated",
        Model::Rvm(_) => return None,
        Model::MomentumTheory => "mt",
        Model::Augmented => "augmented",
        Model::Johnson2005(_) => "johnson2005",
        Model::Leishman(_) => "leishman",
        Model::Young => "young",
        Model::Johnson1980 => "johnson1980",
    })
}

/// A parsed model name: the model, and for the RVM the preset its constants came from.
#[derive(Clone, Debug)]
pub struct ModelSpec {
    pub model: Model,
    pub preset: Option<String>,
}

impl ModelSpec {
    /// The RVM with a preset's constants.
    pub fn rvm(p: &presets::ModelPreset) -> ModelSpec {
        ModelSpec { model: Model::Rvm(p.constants), preset: Some(p.name.clone()) }
    }

    /// Parses a model name (see the module docs).
    pub fn parse(name: &str) -> Result<ModelSpec, String> {
        let preset = match name {
            "rvm" | "rvm-calibrated" => Some("calibrated"),
            "rvm-paper" => Some("paper"),
            other => other.strip_prefix("rvm:"),
        };
        if let Some(p) = preset {
            return Ok(ModelSpec::rvm(&presets::model(p)?));
        }
        match Model::ALL.iter().find(|m| self::name(m) == Some(name)) {
            Some(m) => Ok(ModelSpec { model: *m, preset: None }),
            None => {
                let all: Vec<&str> = Model::ALL.iter().filter_map(self::name).collect();
                Err(format!("unknown model `{name}` (accepted: {}, rvm, rvm:FILE.toml)", all.join(", ")))
            }
        }
    }

    /// Parses a comma-separated list (`all` for every model).
    pub fn parse_list(names: &[String]) -> Result<Vec<(String, ModelSpec)>, String> {
        let names: Vec<String> = if names.iter().any(|n| n == "all") {
            Model::ALL.iter().filter_map(name).map(String::from).collect()
        } else {
            names.to_vec()
        };
        names.iter().map(|n| ModelSpec::parse(n).map(|m| (n.clone(), m))).collect()
    }

    /// The model with `rings` rings (RVM) on a rotor of `blades` blades.
    pub fn build(&self, rings: u8, blades: u8) -> Result<ConfiguredModel, String> {
        self.model.configure(rings, blades).map_err(|e| match &self.preset {
            Some(p) => format!("preset {p}: {e}"),
            None => e.to_string(),
        })
    }
}
