//! What a model's conformance tests need to know that its description cannot say: a file
//! beside the model's glue, `<model_in_snake_case>.facts.toml`. Every key is optional; a
//! group that needs a fact the file does not give skips, saying which.
//!
//! ```toml
//! # set in Step Mode, these make the next step of 1 s fail numerically
//! overflow = { u = 1e308 }
//! # set before initialization, these make a short run show what the model does (switch
//! # modes, saturate), for the groups that read its log
//! exercise = { tau_D = 0.05 }
//! # the model's steps allocate no memory once it runs
//! allocation_free = true
//! # parameter values that initialization refuses although their declarations admit them,
//! # each alone, the message naming it (the declared ranges are tried without being listed)
//! invalid = [{ a1 = 0.0 }]
//! # values refused only together, the message containing `named`
//! invalid_together = [{ set = { u_min = 1.0, u_max = 0.5 }, named = "u_min = 1.0" }]
//! # an input value within its declared range that the model refuses once it runs
//! refused_inputs = [{ input = "mode_in", value = 3, named = "is not a mode in use" }]
//! ```

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// Settings: variable names and the values they take, as numbers (see
/// [`Instance::set_number`](crate::Instance::set_number)).
pub type Settings = Vec<(String, f64)>;

/// A setting refused with a message that contains `named`.
#[derive(Clone, Debug)]
pub struct Refusal {
    pub set: Settings,
    pub named: String,
}

#[derive(Clone, Debug, Default)]
pub struct Facts {
    pub overflow: Settings,
    pub exercise: Settings,
    pub allocation_free: bool,
    pub invalid: Vec<Refusal>,
    pub refused_inputs: Vec<Refusal>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    overflow: BTreeMap<String, toml::Value>,
    #[serde(default)]
    exercise: BTreeMap<String, toml::Value>,
    #[serde(default)]
    allocation_free: bool,
    #[serde(default)]
    invalid: Vec<BTreeMap<String, toml::Value>>,
    #[serde(default)]
    invalid_together: Vec<Together>,
    #[serde(default)]
    refused_inputs: Vec<RefusedInput>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Together {
    set: BTreeMap<String, toml::Value>,
    named: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RefusedInput {
    input: String,
    value: toml::Value,
    named: String,
}

fn number(name: &str, value: &toml::Value) -> Result<f64, String> {
    match value {
        toml::Value::Float(number) => Ok(*number),
        toml::Value::Integer(number) => Ok(*number as f64),
        toml::Value::Boolean(flag) => Ok(f64::from(u8::from(*flag))),
        other => Err(format!(
            "{name}: a {} is not a number or a Boolean",
            other.type_str()
        )),
    }
}

fn settings(table: &BTreeMap<String, toml::Value>) -> Result<Settings, String> {
    table
        .iter()
        .map(|(name, value)| Ok((name.clone(), number(name, value)?)))
        .collect()
}

impl Facts {
    /// The facts in `path`, or none if there is no such file.
    pub fn read(path: &Path) -> Result<Facts, String> {
        let Ok(text) = std::fs::read_to_string(path) else {
            return Ok(Facts::default());
        };
        let shown = |e: String| format!("{}: {e}", path.display());
        let file: File = toml::from_str(&text).map_err(|e| shown(e.to_string()))?;
        let mut invalid = Vec::new();
        for table in &file.invalid {
            let set = settings(table).map_err(shown)?;
            let [(name, value)] = set.as_slice() else {
                return Err(shown(
                    "each entry of invalid sets one value; use invalid_together".into(),
                ));
            };
            let named = format!("{name} = {value:?}");
            invalid.push(Refusal { set, named });
        }
        for together in &file.invalid_together {
            invalid.push(Refusal {
                set: settings(&together.set).map_err(shown)?,
                named: together.named.clone(),
            });
        }
        let refused_inputs = file
            .refused_inputs
            .iter()
            .map(|refused| {
                Ok(Refusal {
                    set: vec![(
                        refused.input.clone(),
                        number(&refused.input, &refused.value)?,
                    )],
                    named: refused.named.clone(),
                })
            })
            .collect::<Result<_, String>>()
            .map_err(shown)?;
        Ok(Facts {
            overflow: settings(&file.overflow).map_err(shown)?,
            exercise: settings(&file.exercise).map_err(shown)?,
            allocation_free: file.allocation_free,
            invalid,
            refused_inputs,
        })
    }
}
