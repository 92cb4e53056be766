//! A composition's topology, `modelDescription/<model>.toml`: its components and the
//! connections between them. The packager composes the composition's description from it
//! and the components' descriptions; the build script routes the composed variables and the
//! connections with it; the documentation shows it.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Topology {
    /// The composition's model identifier, the file's name.
    pub model: String,
    pub description: String,
    /// The longest internal step, the composed `fixed_step` parameter's start value.
    pub fixed_step: f64,
    /// `[output, input]` pairs of `<component>.<variable>` names.
    pub connections: Vec<[String; 2]>,
    /// In the order in which they compute their outputs.
    pub components: Vec<Component>,
    /// How the composition's SSP carries start values.
    #[serde(default)]
    pub ssp: Ssp,
}

/// The composition's SSP: the start values each component's parameter set holds by default.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ssp {
    /// component name -> variable name -> start value
    #[serde(default)]
    pub parameters: BTreeMap<String, BTreeMap<String, toml::Value>>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Component {
    pub name: String,
    pub model: String,
}

impl Topology {
    /// The topology of `model` in `directory`, if it is a composition (has a `.toml` there).
    pub fn of(directory: &Path, model: &str) -> Option<Result<Topology, String>> {
        let path = directory.join(format!("{model}.toml"));
        if !path.is_file() {
            return None;
        }
        Some(Topology::read(&path, model))
    }

    fn read(path: &Path, model: &str) -> Result<Topology, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let topology: Topology =
            toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        if topology.model != model {
            return Err(format!(
                "{} names the model {}",
                path.display(),
                topology.model
            ));
        }
        if !(topology.fixed_step > 0.0 && topology.fixed_step.is_finite()) {
            return Err(format!(
                "{}: fixed_step must be finite and > 0",
                path.display()
            ));
        }
        Ok(topology)
    }

    /// The model of the component called `name`.
    pub fn model_of(&self, name: &str) -> Option<&str> {
        self.components
            .iter()
            .find(|c| c.name == name)
            .map(|c| c.model.as_str())
    }
}
