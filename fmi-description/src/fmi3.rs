//! The FMI 3.0 description of a model, derived from its FMI 2.0 one.
//!
//! - The root keeps its attributes, with `fmiVersion="3.0"` and `instantiationToken` for
//!   `guid`; `numberOfEventIndicators` becomes one `EventIndicator` per indicator in
//!   `ModelStructure`, naming its variable (see `Description::event_indicator_variables`).
//! - `CoSimulation` states every FMI 3.0 capability: those FMI 2.0 has under their FMI 3.0
//!   names, and `false` for the ones FMI 3.0 adds (adjoint derivatives, event mode, early
//!   return, intermediate update). `canInterpolateInputs`, `canRunAsynchronuously` and
//!   `canNotUseMemoryManagementFunctions` name functions and callbacks FMI 3.0 no longer has.
//! - `UnitDefinitions`, `LogCategories` and `DefaultExperiment` mean the same in both versions
//!   and are kept.
//! - A type definition becomes the FMI 3.0 type of its kind (`Real` -> `Float64Type`,
//!   `Integer` -> `Int32Type`, `Boolean` -> `BooleanType`, `Enumeration` ->
//!   `EnumerationType` with the same items).
//! - A variable becomes one element, `Real` -> `Float64`, `Integer` -> `Int32` (FMI 2.0's
//!   Integer is 32 bits), `Boolean` and `Enumeration` keeping their names, with the attributes
//!   of both, but for the `unit` of a Real: it moves to a `Float64Type` named after the unit,
//!   which the variable declares as its type. Both forms are FMI 3.0; this one is the
//!   Reference FMUs', and the one importers that accept only the attributes of their own
//!   schema read (the `fmi` crate 0.8 refuses a `unit` on a `Float64` variable).
//! - References between variables (`derivative`, the unknowns of `ModelStructure` and their
//!   `dependencies`) are the same variables, written as value references. An absent
//!   `dependencies` (depends on every known) stays absent, an empty one stays empty.
//!
//! `ModelExchange` keeps its flags under their FMI 3.0 names (`completedIntegratorStepNotNeeded`
//! becomes its opposite, `needsCompletedIntegratorStep`).
//!
//! What the parser does not know (source files, vendor annotations, String
//! variables, an attribute outside its subset) is refused there, so that the FMI 3.0 archive
//! never silently describes less than the FMI 2.0 one.

use crate::model::{Attributes, Description, FmiVersion, Kind, SimpleType};

const ORIGIN: &str = "Derived by fmu-package from the FMI 2.0 description of this model: edit \
                      that one, not this.";

/// The FMI 3.0 `modelDescription.xml` of the model that `fmi2_xml` describes,
/// with its instantiation token filled in (see [`crate::instantiation_token`]). The same input
/// gives the same bytes.
pub fn fmi3_description(fmi2_xml: &str) -> Result<String, String> {
    let fmi2 = crate::parse::parse(fmi2_xml)?;
    if fmi2.fmi_version != FmiVersion::Fmi2 {
        return Err("not an FMI 2.0 model description".into());
    }
    let xml = crate::write::write(&derived(fmi2)?, ORIGIN);
    let token =
        crate::identity::instantiation_token(&xml).ok_or("no instantiationToken written")?;
    Ok(xml.replacen(
        "instantiationToken=\"\"",
        &format!("instantiationToken=\"{token}\""),
        1,
    ))
}

/// The FMI 3.0 description of the same interface, its token left blank.
fn derived(mut description: Description) -> Result<Description, String> {
    description.event_indicators = description.event_indicator_variables()?;
    description.fmi_version = FmiVersion::Fmi3;
    description.token = String::new();
    description.number_of_event_indicators = None;
    // the units of the Real variables that state one and no declared type, in name order
    let mut units: Vec<String> = description
        .variables
        .iter()
        .filter(|v| v.kind == Kind::Real && v.declared_type.is_none())
        .filter_map(|v| v.attributes.unit.clone())
        .collect();
    units.sort_unstable();
    units.dedup();
    if let Some(clash) = description.types.iter().find(|t| units.contains(&t.name)) {
        return Err(format!("the type {} has the name of a unit", clash.name));
    }
    let unit_types = units.iter().map(|unit| SimpleType {
        name: unit.clone(),
        description: None,
        kind: Kind::Real,
        attributes: Attributes {
            unit: Some(unit.clone()),
            ..Attributes::default()
        },
        items: Vec::new(),
    });
    description.types = unit_types.chain(description.types).collect();
    for variable in &mut description.variables {
        if variable.kind == Kind::Real && variable.declared_type.is_none() {
            variable.declared_type = variable.attributes.unit.take();
        }
    }
    Ok(description)
}
