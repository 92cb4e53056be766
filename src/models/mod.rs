//! The FMUs this binary implements. The packager copies the one library into each archive
//! under the model's identifier; `fmi2Instantiate` picks the model by the GUID it is given.
//! Adding a model means a glue module, its name in [`AnyInstance`] and a line in [`MODELS`];
//! the FMI layer is untouched.

mod closed_loop;
mod smc_do_controller;
mod switched_manipulator;

pub use closed_loop::ClosedLoop;
pub use smc_do_controller::{
    Integer as ControllerInteger, Real as ControllerReal, SmcDoController,
};
pub use switched_manipulator::{Integer as PlantInteger, Real as PlantReal, SwitchedManipulator};

use crate::fmi::{Instance, Logger, Model};

crate::slave_enum! {
    /// An instance of any model of this binary; what the FFI layer holds behind a component.
    pub enum AnyInstance { SwitchedManipulator, SmcDoController, ClosedLoop }
}

pub struct ModelEntry {
    pub identifier: &'static str,
    pub guid: &'static str,
    pub log_categories: &'static [&'static str],
    pub create: fn(Logger, bool) -> AnyInstance,
}

const fn entry<M: Model>() -> ModelEntry
where
    Instance<M>: Into<AnyInstance>,
{
    ModelEntry {
        identifier: M::MODEL_IDENTIFIER,
        guid: M::GUID,
        log_categories: M::LOG_CATEGORIES,
        create: create::<M>,
    }
}

fn create<M: Model>(logger: Logger, logging_on: bool) -> AnyInstance
where
    Instance<M>: Into<AnyInstance>,
{
    Instance::<M>::new(logger, logging_on).into()
}

pub const MODELS: &[ModelEntry] = &[
    entry::<SwitchedManipulator>(),
    entry::<SmcDoController>(),
    entry::<ClosedLoop>(),
];

pub fn by_guid(guid: &str) -> Option<&'static ModelEntry> {
    MODELS.iter().find(|m| m.guid == guid)
}

pub fn describe_all() -> String {
    let names: Vec<String> = MODELS
        .iter()
        .map(|m| format!("{} {}", m.identifier, m.guid))
        .collect();
    names.join(", ")
}

/// `x = value` unless it satisfies `ok`, for parameter checks that name what is wrong.
fn require(name: &str, value: f64, ok: bool, rule: &str) -> Result<(), String> {
    if ok {
        Ok(())
    } else {
        Err(format!("{name} = {value:?} is invalid: {rule}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::Category;

    #[test]
    fn every_model_declares_the_categories_the_fmi_layer_logs_under() {
        let logged: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
        for model in MODELS {
            assert_eq!(
                model.log_categories,
                logged.as_slice(),
                "{}",
                model.identifier
            );
        }
    }

    #[test]
    fn guids_differ_between_models() {
        assert_ne!(MODELS[0].guid, MODELS[1].guid);
        assert!(by_guid(MODELS[1].guid).is_some_and(|m| m.identifier == "SmcDoController"));
        assert!(by_guid("{not-a-guid}").is_none());
    }
}
