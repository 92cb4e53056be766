//! `modelDescription/ClosedLoop.xml`, composed from `modelDescription/ClosedLoop.toml` and the
//! descriptions of the components it names, so that the loop's interface follows theirs.
//!
//! Every output and parameter of each component appears as `<component>.<name>`; inputs that
//! no connection feeds become inputs of the loop; the loop adds its own `fixed_step`. The
//! `dependencies` of each output and initial unknown are those of the component, with every
//! connected input replaced by the dependencies of the output that feeds it.

use serde::Deserialize;
use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;
use std::path::Path;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Topology {
    model: String,
    description: String,
    fixed_step: f64,
    connections: Vec<[String; 2]>,
    components: Vec<ComponentSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ComponentSpec {
    name: String,
    model: String,
}

/// One variable of a component description, as the composition needs it.
struct ComponentVariable {
    name: String,
    causality: String,
    /// The ScalarVariable's attributes other than name, valueReference and causality.
    attributes: Vec<(String, String)>,
    type_name: String,
    type_attributes: Vec<(String, String)>,
}

struct Component {
    name: String,
    /// ModelVariables in order; index i is the description's index i + 1.
    variables: Vec<ComponentVariable>,
    outputs: HashMap<usize, Vec<usize>>,
    initial_unknowns: HashMap<usize, Vec<usize>>,
}

/// The text of `<model>.xml` for the topology in `<model>.toml`, read from `directory`.
pub fn compose(directory: &Path, model: &str) -> Result<String, String> {
    let read = |file: String| {
        let path = directory.join(&file);
        std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))
    };
    let topology: Topology = toml::from_str(&read(format!("{model}.toml"))?)
        .map_err(|e| format!("{model}.toml: {e}"))?;
    if topology.model != model {
        return Err(format!("{model}.toml names the model {}", topology.model));
    }
    if !(topology.fixed_step > 0.0 && topology.fixed_step.is_finite()) {
        return Err(format!("{model}.toml: fixed_step must be finite and > 0"));
    }
    let texts: Vec<String> = topology
        .components
        .iter()
        .map(|c| read(format!("{}.xml", c.model)))
        .collect::<Result<_, _>>()?;
    let documents: Vec<roxmltree::Document> = texts
        .iter()
        .zip(&topology.components)
        .map(|(text, c)| {
            roxmltree::Document::parse(text).map_err(|e| format!("{}.xml: {e}", c.model))
        })
        .collect::<Result<_, _>>()?;
    let components: Vec<Component> = documents
        .iter()
        .zip(&topology.components)
        .map(|(doc, spec)| read_component(spec, doc))
        .collect::<Result<_, _>>()?;
    let first = documents
        .first()
        .ok_or_else(|| format!("{model}.toml names no component"))?
        .root_element();
    Composer::new(&topology, &components)?.write(first, &documents)
}

fn read_component(spec: &ComponentSpec, doc: &roxmltree::Document) -> Result<Component, String> {
    let root = doc.root_element();
    let variables = root
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .map(|scalar| {
            let typed = scalar
                .children()
                .find(|n| n.is_element())
                .ok_or_else(|| format!("{}: a ScalarVariable has no type", spec.model))?;
            let pairs = |node: roxmltree::Node, skip: &[&str]| {
                node.attributes()
                    .filter(|a| !skip.contains(&a.name()))
                    .map(|a| (a.name().to_owned(), a.value().to_owned()))
                    .collect::<Vec<_>>()
            };
            Ok(ComponentVariable {
                name: scalar.attribute("name").unwrap_or_default().to_owned(),
                causality: scalar.attribute("causality").unwrap_or("local").to_owned(),
                attributes: pairs(scalar, &["name", "valueReference", "causality"]),
                type_name: typed.tag_name().name().to_owned(),
                type_attributes: pairs(typed, &[]),
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let unknowns = |list: &str| -> Result<HashMap<usize, Vec<usize>>, String> {
        let mut found = HashMap::new();
        for unknown in root
            .descendants()
            .filter(|n| n.has_tag_name(list))
            .flat_map(|n| n.children().filter(|c| c.has_tag_name("Unknown")))
        {
            let parse = |text: &str| {
                text.parse::<usize>()
                    .map_err(|_| format!("{}: {list}: index {text}", spec.model))
            };
            let index = parse(unknown.attribute("index").unwrap_or_default())?;
            let Some(dependencies) = unknown.attribute("dependencies") else {
                return Err(format!(
                    "{}: {list}: unknown {index} has no dependencies attribute; a composition \
                     needs them declared",
                    spec.model
                ));
            };
            let dependencies = dependencies
                .split_whitespace()
                .map(parse)
                .collect::<Result<_, _>>()?;
            found.insert(index, dependencies);
        }
        Ok(found)
    };
    Ok(Component {
        name: spec.name.clone(),
        variables,
        outputs: unknowns("Outputs")?,
        initial_unknowns: unknowns("InitialUnknowns")?,
    })
}

/// A variable of a component, by component position and 1-based index.
type Port = (usize, usize);

struct Composer<'a> {
    topology: &'a Topology,
    components: &'a [Component],
    /// input port -> the output port that feeds it
    feeds: HashMap<Port, Port>,
    /// component port -> index in the composed ModelVariables
    exposed: BTreeMap<Port, usize>,
}

impl<'a> Composer<'a> {
    fn new(topology: &'a Topology, components: &'a [Component]) -> Result<Self, String> {
        let port = |qualified: &str, causality: &str| -> Result<Port, String> {
            let (component, name) = qualified
                .split_once('.')
                .ok_or_else(|| format!("connection end {qualified} is not <component>.<name>"))?;
            let position = components
                .iter()
                .position(|c| c.name == component)
                .ok_or_else(|| format!("connection end {qualified}: no component {component}"))?;
            let index = components[position]
                .variables
                .iter()
                .position(|v| v.name == name)
                .ok_or_else(|| format!("connection end {qualified}: no variable {name}"))?;
            let found = &components[position].variables[index].causality;
            if found != causality {
                return Err(format!(
                    "connection end {qualified} is an {found}, not an {causality}"
                ));
            }
            Ok((position, index + 1))
        };
        let mut feeds = HashMap::new();
        for [output, input] in &topology.connections {
            let input_port = port(input, "input")?;
            if feeds.insert(input_port, port(output, "output")?).is_some() {
                return Err(format!("{input} is fed by two connections"));
            }
        }
        // time is 1 and fixed_step 2; the components' variables follow in order
        let mut exposed = BTreeMap::new();
        let mut next = 3;
        for (position, component) in components.iter().enumerate() {
            for (index, variable) in component.variables.iter().enumerate() {
                let port = (position, index + 1);
                let shown = match variable.causality.as_str() {
                    "output" | "parameter" => true,
                    "input" => !feeds.contains_key(&port),
                    _ => false,
                };
                if shown {
                    exposed.insert(port, next);
                    next += 1;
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

    /// The composed indices that `port`'s value depends on, following connections upstream.
    fn dependencies(
        &self,
        port: Port,
        initial: bool,
        visiting: &mut Vec<Port>,
    ) -> Result<Vec<usize>, String> {
        let component = &self.components[port.0];
        let table = if initial {
            &component.initial_unknowns
        } else {
            &component.outputs
        };
        let own = table.get(&port.1).ok_or_else(|| {
            format!(
                "{}.{} is not listed in its description's ModelStructure",
                component.name,
                component.variables[port.1 - 1].name
            )
        })?;
        if visiting.contains(&port) {
            return Err(format!(
                "the connections form an algebraic loop through {}.{}",
                component.name,
                component.variables[port.1 - 1].name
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
                        "{}: dependency {dependency} of {} is not exposed",
                        component.name,
                        component.variables[port.1 - 1].name
                    )
                })?),
            }
        }
        visiting.pop();
        found.sort_unstable();
        found.dedup();
        Ok(found)
    }

    fn write(
        &self,
        first: roxmltree::Node,
        documents: &[roxmltree::Document],
    ) -> Result<String, String> {
        let topology = self.topology;
        let mut xml = String::new();
        let root_attribute = |name: &str| first.attribute(name).unwrap_or_default();
        let _ = write!(
            xml,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
             <!-- Composed by the packager (fmu-package compose) from {model}.toml and the \
             components' descriptions. Do not edit. -->\n\
             <fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{model}\"\n  \
             guid=\"\"\n  description=\"{description}\"\n  author=\"{author}\"\n  \
             version=\"{version}\"\n  generationTool=\"smc-fmu fmu-package compose\"\n  \
             variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"0\">\n\n",
            model = topology.model,
            description = escape(&topology.description),
            author = escape(root_attribute("author")),
            version = escape(root_attribute("version")),
        );
        let co_simulation = first
            .children()
            .find(|n| n.has_tag_name("CoSimulation"))
            .ok_or("the first component has no CoSimulation element")?;
        xml.push_str("  <CoSimulation\n");
        for attribute in co_simulation.attributes() {
            let value = match attribute.name() {
                "modelIdentifier" => topology.model.as_str(),
                _ => attribute.value(),
            };
            let _ = writeln!(xml, "    {}=\"{}\"", attribute.name(), escape(value));
        }
        xml.truncate(xml.trim_end().len());
        xml.push_str("/>\n\n");
        self.write_unions(&mut xml, documents)?;
        let categories = first
            .children()
            .find(|n| n.has_tag_name("LogCategories"))
            .ok_or("the first component has no LogCategories")?;
        xml.push_str("  <LogCategories>\n");
        for category in categories.children().filter(|n| n.is_element()) {
            let _ = writeln!(
                xml,
                "    <Category name=\"{}\" description=\"{}\"/>",
                escape(category.attribute("name").unwrap_or_default()),
                escape(category.attribute("description").unwrap_or_default())
            );
        }
        xml.push_str("  </LogCategories>\n\n");
        let experiment = first
            .children()
            .find(|n| n.has_tag_name("DefaultExperiment"));
        let bound = |name: &str| experiment.and_then(|e| e.attribute(name)).unwrap_or("0");
        let _ = writeln!(
            xml,
            "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{:?}\"/>\n",
            escape(bound("startTime")),
            escape(bound("stopTime")),
            topology.fixed_step
        );
        self.write_variables(&mut xml);
        self.write_structure(&mut xml)?;
        xml.push_str("</fmiModelDescription>\n");
        let guid = fmi_description::interface_guid(&xml).ok_or("no guid attribute")?;
        Ok(xml.replacen("guid=\"\"", &format!("guid=\"{guid}\""), 1))
    }

    /// UnitDefinitions and TypeDefinitions: every component's, each name once.
    fn write_unions(
        &self,
        xml: &mut String,
        documents: &[roxmltree::Document],
    ) -> Result<(), String> {
        for section in ["UnitDefinitions", "TypeDefinitions"] {
            let mut seen: BTreeMap<String, String> = BTreeMap::new();
            let mut order = Vec::new();
            for (doc, text) in documents.iter().map(|d| (d, d.input_text())) {
                let Some(node) = doc
                    .root_element()
                    .children()
                    .find(|n| n.has_tag_name(section))
                else {
                    continue;
                };
                for entry in node.children().filter(|n| n.is_element()) {
                    let name = entry.attribute("name").unwrap_or_default().to_owned();
                    let source = text[entry.range()].to_owned();
                    match seen.get(&name) {
                        Some(previous) if *previous != source => {
                            return Err(format!(
                                "{section}: the components define {name} differently"
                            ))
                        }
                        Some(_) => {}
                        None => {
                            seen.insert(name.clone(), source);
                            order.push(name);
                        }
                    }
                }
            }
            if !order.is_empty() {
                let _ = writeln!(xml, "  <{section}>");
                for name in order {
                    let _ = writeln!(xml, "    {}", seen[&name]);
                }
                let _ = writeln!(xml, "  </{section}>\n");
            }
        }
        Ok(())
    }

    fn write_variables(&self, xml: &mut String) {
        xml.push_str("  <ModelVariables>\n");
        xml.push_str(
            "    <!-- index 1 -->\n    <ScalarVariable name=\"time\" valueReference=\"0\" \
             causality=\"independent\" variability=\"continuous\" description=\"Simulation \
             time\">\n      <Real unit=\"s\"/>\n    </ScalarVariable>\n",
        );
        let _ = write!(
            xml,
            "    <!-- index 2 -->\n    <ScalarVariable name=\"fixed_step\" valueReference=\"1\" \
             causality=\"parameter\" variability=\"fixed\" initial=\"exact\" \
             description=\"Longest internal step (fixed_step &gt; 0): a communication step h is \
             done in ceil(h / fixed_step) equal steps, each a Gauss-Seidel exchange followed by \
             a step of both components\">\n      <Real unit=\"s\" start=\"{:?}\"/>\n    \
             </ScalarVariable>\n",
            self.topology.fixed_step
        );
        for (&(position, index), &composed) in &self.exposed {
            let component = &self.components[position];
            let variable = &component.variables[index - 1];
            let _ = write!(
                xml,
                "    <!-- index {composed} -->\n    <ScalarVariable name=\"{}.{}\" \
                 valueReference=\"{}\" causality=\"{}\"",
                component.name,
                variable.name,
                composed - 1,
                variable.causality
            );
            for (name, value) in &variable.attributes {
                let _ = write!(xml, " {name}=\"{}\"", escape(value));
            }
            let _ = write!(xml, ">\n      <{}", variable.type_name);
            for (name, value) in &variable.type_attributes {
                let _ = write!(xml, " {name}=\"{}\"", escape(value));
            }
            xml.push_str("/>\n    </ScalarVariable>\n");
        }
        xml.push_str("  </ModelVariables>\n\n");
    }

    fn write_structure(&self, xml: &mut String) -> Result<(), String> {
        xml.push_str("  <ModelStructure>\n");
        for (list, initial) in [("Outputs", false), ("InitialUnknowns", true)] {
            let _ = writeln!(xml, "    <{list}>");
            for (&port, &composed) in &self.exposed {
                let component = &self.components[port.0];
                let table = if initial {
                    &component.initial_unknowns
                } else {
                    &component.outputs
                };
                let is_output = component.variables[port.1 - 1].causality == "output";
                if !is_output || !table.contains_key(&port.1) {
                    continue;
                }
                let dependencies = self.dependencies(port, initial, &mut Vec::new())?;
                let list: Vec<String> = dependencies.iter().map(usize::to_string).collect();
                let _ = writeln!(
                    xml,
                    "      <Unknown index=\"{composed}\" dependencies=\"{}\"/>",
                    list.join(" ")
                );
            }
            let _ = writeln!(xml, "    </{list}>");
        }
        xml.push_str("  </ModelStructure>\n\n");
        Ok(())
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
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
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let index_of = |name: &str| {
            doc.descendants()
                .filter(|n| n.has_tag_name("ScalarVariable"))
                .position(|n| n.attribute("name") == Some(name))
                .map(|i| (i + 1).to_string())
                .unwrap()
        };
        let output_dependencies = |name: &str| {
            let index = index_of(name);
            doc.descendants()
                .filter(|n| n.has_tag_name("Outputs"))
                .flat_map(|n| n.children().filter(|c| c.has_tag_name("Unknown")))
                .find(|u| u.attribute("index") == Some(index.as_str()))
                .and_then(|u| u.attribute("dependencies"))
                .unwrap()
                .to_owned()
        };
        // u reads sigma, which follows mode_in under the external law; theta, omega need none
        let u = output_dependencies("controller.u");
        assert!(u.split(' ').any(|d| d == index_of("plant.mode_in")));
        assert!(u.split(' ').any(|d| d == index_of("controller.r")));
        assert_eq!(output_dependencies("plant.theta"), "");
        // the connected inputs are not the loop's
        assert!(!xml.contains("name=\"controller.theta\""));
        assert!(!xml.contains("name=\"plant.u\""));
    }
}
