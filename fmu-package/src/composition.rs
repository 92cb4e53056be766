//! The description of a composition (`<descriptions>/<model>.xml`), composed from its
//! topology (`<model>.toml`) and the descriptions of the components it names, so that its
//! interface follows theirs.
//!
//! Every output and parameter of each component appears as `<component>.<name>`; inputs that
//! no connection feeds become inputs of the composition; it adds its own `fixed_step`. The
//! `dependencies` of each output and initial unknown are those of the component, with every
//! connected input replaced by the dependencies of the output that feeds it.
//!
//! When every component offers Model Exchange, so does the composition: the components'
//! continuous states are its states, with their derivatives as `der(<component>.<state>)`.
//! A derivative depends on what the component's does, a connected input replaced by the
//! dependencies of a continuous output that feeds it; a discrete output (a sampled
//! controller's) changes only at events, so in Continuous-Time Mode nothing passes through
//! it. The components' event indicators are the composition's, as
//! `<component>.<indicator>`.

use fmi_description::model::{Attributes, DefaultExperiment, Unknown};
use fmi_description::{Causality, Description, FmiVersion, Kind, Topology, Variability, Variable};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;

/// A variable of a component, by component position and position in its description.
type Port = (usize, usize);

/// The text of `<model>.xml` for the topology in `<model>.toml`, read from `directory`.
pub fn compose(directory: &Path, model: &str) -> Result<String, String> {
    let topology = Topology::of(directory, model)
        .ok_or_else(|| format!("{model} has no topology, {model}.toml"))??;
    let components: Vec<Description> = topology
        .components
        .iter()
        .map(|c| {
            let path = directory.join(format!("{}.xml", c.model));
            let xml =
                std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            fmi_description::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))
        })
        .collect::<Result<_, String>>()?;
    let composer = Composer::new(&topology, &components)?;
    let description = composer.description()?;
    let origin = format!(
        "Composed by the packager (fmu-package compose) from {model}.toml and the components' \
         descriptions. Do not edit."
    );
    let xml = fmi_description::write(&description, &origin);
    let guid = fmi_description::interface_guid(&xml).ok_or("no guid attribute")?;
    Ok(xml.replacen("guid=\"\"", &format!("guid=\"{guid}\""), 1))
}

struct Composer<'a> {
    topology: &'a Topology,
    components: &'a [Description],
    /// input port -> the output port that feeds it
    feeds: HashMap<Port, Port>,
    /// component port -> position in the composed variables
    exposed: BTreeMap<Port, usize>,
}

/// The two variables the composition has of its own, before the components'.
const OWN: usize = 2;

impl<'a> Composer<'a> {
    fn new(topology: &'a Topology, components: &'a [Description]) -> Result<Self, String> {
        let port = |qualified: &str, causality: Causality| -> Result<Port, String> {
            let (component, name) = qualified
                .split_once('.')
                .ok_or_else(|| format!("connection end {qualified} is not <component>.<name>"))?;
            let position = topology
                .components
                .iter()
                .position(|c| c.name == component)
                .ok_or_else(|| format!("connection end {qualified}: no component {component}"))?;
            let index = components[position]
                .position(name)
                .ok_or_else(|| format!("connection end {qualified}: no variable {name}"))?;
            let found = components[position].variables[index].causality;
            if found != causality {
                return Err(format!(
                    "connection end {qualified} is an {}, not an {}",
                    found.text(),
                    causality.text()
                ));
            }
            Ok((position, index))
        };
        let mut feeds = HashMap::new();
        for [output, input] in &topology.connections {
            let input_port = port(input, Causality::Input)?;
            if feeds
                .insert(input_port, port(output, Causality::Output)?)
                .is_some()
            {
                return Err(format!("{input} is fed by two connections"));
            }
        }
        let mut exposed = BTreeMap::new();
        for (position, component) in components.iter().enumerate() {
            for (index, variable) in component.variables.iter().enumerate() {
                let port = (position, index);
                let shown = match variable.causality {
                    Causality::Output | Causality::Parameter => true,
                    Causality::Input => !feeds.contains_key(&port),
                    _ => false,
                };
                if shown {
                    exposed.insert(port, OWN + exposed.len());
                }
            }
        }
        Ok(Composer {
            topology,
            components,
            feeds,
            exposed,
        })
    }

    fn name(&self, port: Port) -> String {
        format!(
            "{}.{}",
            self.topology.components[port.0].name, self.components[port.0].variables[port.1].name
        )
    }

    /// The composed positions that `port`'s value depends on, following connections
    /// upstream; `initial` for the initial unknowns, else the outputs.
    fn dependencies(
        &self,
        port: Port,
        initial: bool,
        visiting: &mut Vec<Port>,
    ) -> Result<Vec<usize>, String> {
        let component = &self.components[port.0];
        let list = if initial {
            &component.initial_unknowns
        } else {
            &component.outputs
        };
        let unknown = list.iter().find(|u| u.variable == port.1).ok_or_else(|| {
            format!(
                "{} is not listed in its description's ModelStructure",
                self.name(port)
            )
        })?;
        let own = unknown.dependencies.as_ref().ok_or_else(|| {
            format!(
                "{} has no dependencies attribute; a composition needs them declared",
                self.name(port)
            )
        })?;
        if visiting.contains(&port) {
            return Err(format!(
                "the connections form an algebraic loop through {}",
                self.name(port)
            ));
        }
        visiting.push(port);
        let mut found = Vec::new();
        for &dependency in own {
            let upstream = (port.0, dependency);
            match self.feeds.get(&upstream) {
                Some(&source) => found.extend(self.dependencies(source, initial, visiting)?),
                None => found.push(*self.exposed.get(&upstream).ok_or_else(|| {
                    format!(
                        "dependency {} of {} is not exposed",
                        self.name(upstream),
                        self.name(port)
                    )
                })?),
            }
        }
        visiting.pop();
        found.sort_unstable();
        found.dedup();
        Ok(found)
    }

    fn description(&self) -> Result<Description, String> {
        let first = self
            .components
            .first()
            .ok_or_else(|| format!("{}.toml names no component", self.topology.model))?;
        let mut variables = vec![
            Variable {
                name: "time".into(),
                value_reference: 0,
                description: Some("Simulation time".into()),
                causality: Causality::Independent,
                stated_variability: Some(Variability::Continuous),
                initial: None,
                can_handle_multiple_set_per_time_instant: None,
                kind: Kind::Real,
                declared_type: None,
                attributes: Attributes {
                    unit: Some("s".into()),
                    ..Attributes::default()
                },
                start: None,
                derivative: None,
                reinit: None,
            },
            Variable {
                name: "fixed_step".into(),
                value_reference: 1,
                description: Some(
                    "Longest internal step (fixed_step > 0): a communication step h is done in \
                     ceil(h / fixed_step) equal steps, each a Gauss-Seidel exchange followed by \
                     a step of the components"
                        .into(),
                ),
                causality: Causality::Parameter,
                stated_variability: Some(Variability::Fixed),
                initial: Some(fmi_description::model::Initial::Exact),
                can_handle_multiple_set_per_time_instant: None,
                kind: Kind::Real,
                declared_type: None,
                // `> 0`, as Modelica states it: min is Modelica.Constants.small
                attributes: Attributes {
                    unit: Some("s".into()),
                    min: Some("1e-60".into()),
                    ..Attributes::default()
                },
                start: Some(format!("{:?}", self.topology.fixed_step)),
                derivative: None,
                reinit: None,
            },
        ];
        for (&port, &position) in &self.exposed {
            let mut variable = self.components[port.0].variables[port.1].clone();
            variable.name = self.name(port);
            variable.value_reference = position as u32;
            variable.derivative = None;
            variables.push(variable);
        }
        let unknowns = |initial: bool| -> Result<Vec<Unknown>, String> {
            let mut list = Vec::new();
            for (&port, &position) in &self.exposed {
                let component = &self.components[port.0];
                let declared = if initial {
                    &component.initial_unknowns
                } else {
                    &component.outputs
                };
                let is_output = component.variables[port.1].causality == Causality::Output;
                if !is_output || !declared.iter().any(|u| u.variable == port.1) {
                    continue;
                }
                list.push(Unknown {
                    variable: position,
                    dependencies: Some(self.dependencies(port, initial, &mut Vec::new())?),
                    dependencies_kind: None,
                });
            }
            Ok(list)
        };
        let model_exchange = self.model_exchange();
        let mut derivatives = Vec::new();
        let mut initial_unknowns = unknowns(true)?;
        let mut event_indicators = 0;
        if model_exchange.is_some() {
            for (port, state) in self.derivative_ports() {
                let position = variables.len();
                let mut variable = self.components[port.0].variables[port.1].clone();
                variable.name = format!(
                    "der({}.{})",
                    self.topology.components[port.0].name,
                    self.components[port.0].variables[state].name
                );
                variable.value_reference = position as u32;
                variable.derivative = Some(self.exposed[&(port.0, state)]);
                variables.push(variable);
                derivatives.push(Unknown {
                    variable: position,
                    dependencies: Some(self.derivative_dependencies(port)?),
                    dependencies_kind: None,
                });
                initial_unknowns.push(Unknown {
                    variable: position,
                    dependencies: Some(self.dependencies(port, true, &mut Vec::new())?),
                    dependencies_kind: None,
                });
            }
            // the components' event indicators, under their qualified names
            for (index, component) in self.components.iter().enumerate() {
                for indicator in component.event_indicator_variables()? {
                    let position = variables.len();
                    let mut variable = component.variables[indicator].clone();
                    variable.name = self.name((index, indicator));
                    variable.value_reference = position as u32;
                    variables.push(variable);
                    event_indicators += 1;
                }
            }
        }
        let experiment = first.default_experiment.clone().unwrap_or_default();
        let mut co_simulation = first.co_simulation.clone();
        co_simulation.model_identifier = self.topology.model.clone();
        Ok(Description {
            fmi_version: FmiVersion::Fmi2,
            model_name: self.topology.model.clone(),
            token: String::new(),
            description: Some(self.topology.description.clone()),
            author: first.author.clone(),
            version: first.version.clone(),
            copyright: None,
            license: None,
            generation_tool: Some("fmu-package compose".into()),
            generation_date_and_time: None,
            variable_naming_convention: Some("structured".into()),
            number_of_event_indicators: Some(event_indicators.to_string()),
            model_exchange,
            co_simulation,
            units: self.union(|d| &d.units, |u| &u.name, "UnitDefinitions")?,
            types: self.union(|d| &d.types, |t| &t.name, "TypeDefinitions")?,
            log_categories: first.log_categories.clone(),
            default_experiment: Some(DefaultExperiment {
                start_time: experiment.start_time.or(Some("0".into())),
                stop_time: experiment.stop_time.or(Some("0".into())),
                tolerance: None,
                step_size: Some(format!("{:?}", self.topology.fixed_step)),
            }),
            variables,
            outputs: unknowns(false)?,
            derivatives,
            initial_unknowns,
            event_indicators: Vec::new(),
        })
    }

    /// The first component's Model Exchange capabilities, for the composition's identifier,
    /// if every component offers Model Exchange.
    fn model_exchange(&self) -> Option<fmi_description::model::ModelExchange> {
        if self.components.iter().any(|c| c.model_exchange.is_none()) {
            return None;
        }
        let mut model_exchange = self.components[0].model_exchange.clone()?;
        model_exchange.model_identifier = self.topology.model.clone();
        Some(model_exchange)
    }

    /// Each component's derivatives, in component order, with the state each is of.
    fn derivative_ports(&self) -> Vec<(Port, usize)> {
        let mut ports = Vec::new();
        for (position, component) in self.components.iter().enumerate() {
            for unknown in &component.derivatives {
                if let Some(state) = component.variables[unknown.variable].derivative {
                    ports.push(((position, unknown.variable), state));
                }
            }
        }
        ports
    }

    /// What a derivative depends on in Continuous-Time Mode (see the module).
    fn derivative_dependencies(&self, port: Port) -> Result<Vec<usize>, String> {
        let component = &self.components[port.0];
        let unknown = component
            .derivatives
            .iter()
            .find(|u| u.variable == port.1)
            .and_then(|u| u.dependencies.as_ref())
            .ok_or_else(|| format!("{} declares no dependencies", self.name(port)))?;
        let mut found = Vec::new();
        for &dependency in unknown {
            let upstream = (port.0, dependency);
            match self.feeds.get(&upstream) {
                Some(&source) => {
                    let feeding = &self.components[source.0].variables[source.1];
                    if feeding.variability(FmiVersion::Fmi2) == Variability::Continuous {
                        found.extend(self.dependencies(source, false, &mut Vec::new())?);
                    }
                }
                None => found.push(*self.exposed.get(&upstream).ok_or_else(|| {
                    format!(
                        "dependency {} of {} is not exposed",
                        self.name(upstream),
                        self.name(port)
                    )
                })?),
            }
        }
        found.sort_unstable();
        found.dedup();
        Ok(found)
    }

    /// Every component's definitions of one kind, each name once; the components must define
    /// a name alike.
    fn union<T: Clone + PartialEq>(
        &self,
        of: impl Fn(&Description) -> &Vec<T>,
        name: impl Fn(&T) -> &String,
        section: &str,
    ) -> Result<Vec<T>, String> {
        let mut union: Vec<T> = Vec::new();
        for entry in self.components.iter().flat_map(|d| of(d).iter()) {
            match union.iter().find(|seen| name(seen) == name(entry)) {
                Some(seen) if seen != entry => {
                    return Err(format!(
                        "{section}: the components define {} differently",
                        name(entry)
                    ))
                }
                Some(_) => {}
                None => union.push(entry.clone()),
            }
        }
        Ok(union)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn directory() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap()
            .join("modelDescription")
    }

    #[test]
    fn the_committed_closed_loop_description_is_the_composition_of_its_components() {
        let composed = compose(&directory(), "ClosedLoop").unwrap();
        let committed = std::fs::read_to_string(directory().join("ClosedLoop.xml")).unwrap();
        assert!(
            composed == committed,
            "modelDescription/ClosedLoop.xml is stale: run `cargo run -p fmu-package -- compose`"
        );
    }

    #[test]
    fn a_connected_input_passes_on_the_dependencies_of_the_output_that_feeds_it() {
        let xml = compose(&directory(), "ClosedLoop").unwrap();
        let description = fmi_description::parse(&xml).unwrap();
        let position = |name: &str| description.position(name).unwrap();
        let output_dependencies = |name: &str| {
            let index = position(name);
            description
                .outputs
                .iter()
                .find(|u| u.variable == index)
                .and_then(|u| u.dependencies.clone())
                .unwrap()
        };
        // u reads sigma, which follows mode_in under the external law; theta, omega need none
        let u = output_dependencies("controller.u");
        assert!(u.contains(&position("plant.mode_in")));
        assert!(u.contains(&position("controller.r")));
        assert!(output_dependencies("plant.theta").is_empty());
        // the connected inputs are not the loop's
        assert!(description.variable("controller.theta").is_none());
        assert!(description.variable("plant.u").is_none());
    }
}
