//! `documentation/index.html` of an archive, generated from the archive's own model
//! description (FMI 2.0 or 3.0) and nothing else, so that the page can never disagree with the
//! interface it documents.

use roxmltree::Node;
use std::collections::HashMap;
use std::fmt::Write as _;

pub struct ModelPage {
    pub identifier: String,
    name: String,
    description: String,
    fmi_version: String,
    /// What the description's identity is called in its FMI version, and its value.
    identity: (&'static str, String),
    experiment: String,
    capabilities: [(&'static str, bool); 3],
    variables: Vec<[String; 9]>,
    enumerations: Vec<Enumeration>,
    categories: Vec<[String; 2]>,
}

struct Enumeration {
    name: String,
    description: String,
    /// name, value, description
    items: Vec<[String; 3]>,
}

/// A type definition: its name, its description and the element that holds its attributes
/// and items (FMI 2.0 nests that element in a `SimpleType`, FMI 3.0 does not).
struct TypeDefinition<'a, 'input> {
    name: &'a str,
    description: &'a str,
    kind: Node<'a, 'input>,
}

impl TypeDefinition<'_, '_> {
    fn is_enumeration(&self) -> bool {
        matches!(
            self.kind.tag_name().name(),
            "Enumeration" | "EnumerationType"
        )
    }
}

impl ModelPage {
    pub fn from_xml(xml: &str) -> Result<ModelPage, String> {
        let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
        let root = doc.root_element();
        let attr = |name: &str| root.attribute(name).unwrap_or_default().to_owned();
        let fmi_version = attr("fmiVersion");
        let fmi3 = fmi_version.starts_with("3.");
        let section = |name: &str| root.children().find(|n| n.has_tag_name(name));
        let co_simulation = section("CoSimulation").ok_or("no CoSimulation")?;
        let identifier = co_simulation
            .attribute("modelIdentifier")
            .ok_or("no CoSimulation/@modelIdentifier")?
            .to_owned();
        // (what it is, FMI 2.0 attribute, FMI 3.0 attribute)
        let capabilities = [
            (
                "variable communication step size",
                "canHandleVariableCommunicationStepSize",
                "canHandleVariableCommunicationStepSize",
            ),
            (
                "getting and setting the FMU state",
                "canGetAndSetFMUstate",
                "canGetAndSetFMUState",
            ),
            (
                "serializing the FMU state",
                "canSerializeFMUstate",
                "canSerializeFMUState",
            ),
        ]
        .map(|(capability, fmi2_name, fmi3_name)| {
            let name = if fmi3 { fmi3_name } else { fmi2_name };
            let value = co_simulation.attribute(name);
            (capability, matches!(value, Some("true" | "1")))
        });
        let experiment = section("DefaultExperiment")
            .map(|n| {
                n.attributes()
                    .map(|a| format!("{} = {}", a.name(), a.value()))
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .unwrap_or_default();
        let types: Vec<TypeDefinition> = section("TypeDefinitions")
            .map(|definitions| {
                definitions
                    .children()
                    .filter(Node::is_element)
                    .map(|definition| TypeDefinition {
                        name: definition.attribute("name").unwrap_or_default(),
                        description: definition.attribute("description").unwrap_or_default(),
                        kind: if fmi3 {
                            Some(definition)
                        } else {
                            definition.children().find(Node::is_element)
                        }
                        .unwrap_or(definition),
                    })
                    .collect()
            })
            .unwrap_or_default();
        let declared: HashMap<&str, &TypeDefinition> = types.iter().map(|t| (t.name, t)).collect();
        let variables = section("ModelVariables")
            .ok_or("no ModelVariables")?
            .children()
            .filter(Node::is_element)
            .map(|variable| {
                // FMI 2.0 puts the type's attributes on a child of the ScalarVariable
                let typed = if fmi3 {
                    Some(variable)
                } else {
                    variable.children().find(Node::is_element)
                }
                .ok_or_else(|| format!("variable {:?} has no type", variable.attribute("name")))?;
                Ok(variable_row(variable, typed, &declared))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let enumerations = types
            .iter()
            .filter(|t| t.is_enumeration())
            .map(|t| Enumeration {
                name: t.name.to_owned(),
                description: t.description.to_owned(),
                items: t
                    .kind
                    .children()
                    .filter(|n| n.has_tag_name("Item"))
                    .map(|item| {
                        ["name", "value", "description"]
                            .map(|a| item.attribute(a).unwrap_or_default().to_owned())
                    })
                    .collect(),
            })
            .collect();
        let categories = section("LogCategories")
            .map(|list| {
                list.children()
                    .filter(|n| n.has_tag_name("Category"))
                    .map(|c| {
                        ["name", "description"]
                            .map(|a| c.attribute(a).unwrap_or_default().to_owned())
                    })
                    .collect()
            })
            .unwrap_or_default();
        let identity = if fmi3 {
            ("instantiation token", attr("instantiationToken"))
        } else {
            ("GUID", attr("guid"))
        };
        Ok(ModelPage {
            identifier,
            name: attr("modelName"),
            description: attr("description"),
            fmi_version,
            identity,
            experiment,
            capabilities,
            variables,
            enumerations,
            categories,
        })
    }

    pub fn html(&self) -> String {
        let mut variables = String::new();
        for cells in &self.variables {
            table_row(&mut variables, cells);
        }
        let mut capabilities = String::new();
        for &(capability, supported) in &self.capabilities {
            table_row(
                &mut capabilities,
                &[capability, if supported { "yes" } else { "no" }],
            );
        }
        let mut enumerations = String::new();
        if !self.enumerations.is_empty() {
            enumerations.push_str(
                "<h2>Enumerations</h2>\n<p>An enumeration variable is set and read as the value \
                 of one of its type's items, the number in the table (for instance in \
                 <code>fmpy simulate --start-values NAME VALUE</code>).</p>\n",
            );
        }
        for enumeration in &self.enumerations {
            let _ = write!(
                enumerations,
                "<h3>{name}</h3>\n<p>{}</p>\n<table id=\"enumeration-{name}\">\n\
                 <tr><th>item</th><th>value</th><th>description</th></tr>\n",
                escape(&enumeration.description),
                name = escape(&enumeration.name),
            );
            for item in &enumeration.items {
                table_row(&mut enumerations, item);
            }
            enumerations.push_str("</table>\n");
        }
        let mut categories = String::new();
        for category in &self.categories {
            table_row(&mut categories, category);
        }
        let experiment = if self.experiment.is_empty() {
            String::new()
        } else {
            format!("<p>Default experiment: {}.</p>\n", escape(&self.experiment))
        };
        format!(
            r#"<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><title>{name}</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}td,th{{border:1px solid #ccc;padding:.2em .5em}}table{{border-collapse:collapse}}</style>
</head>
<body>
<h1>{name}</h1>
<p>{description}</p>
<p>FMI {version} co-simulation, model identifier <code>{identifier}</code>, {identity_name} <code>{identity}</code>.</p>
{experiment}<h2>Capabilities</h2>
<table id="capabilities">
{capabilities}</table>
<h2>Variables</h2>
<table id="variables">
<tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>
{variables}</table>
{enumerations}<h2>Log categories</h2>
<table id="log-categories">
<tr><th>category</th><th>description</th></tr>
{categories}</table>
</body>
</html>
"#,
            name = escape(&self.name),
            description = escape(&self.description),
            version = escape(&self.fmi_version),
            identifier = escape(&self.identifier),
            identity_name = self.identity.0,
            identity = escape(&self.identity.1),
        )
    }
}

/// name, value reference, causality, variability, type, unit, start, range, description
fn variable_row(
    variable: Node,
    typed: Node,
    declared: &HashMap<&str, &TypeDefinition>,
) -> [String; 9] {
    let of = |name: &str| variable.attribute(name).unwrap_or_default().to_owned();
    let declared_type = typed.attribute("declaredType");
    let definition = declared_type.and_then(|name| declared.get(name));
    // a variable's own unit and bounds take precedence over its declared type's
    let inherited = |name: &str| {
        typed
            .attribute(name)
            .or_else(|| definition.and_then(|d| d.kind.attribute(name)))
    };
    let type_name = typed.tag_name().name();
    let variability = variable.attribute("variability").unwrap_or(
        if matches!(type_name, "Real" | "Float64" | "Float32") {
            "continuous"
        } else {
            "discrete"
        },
    );
    let shown_type = match declared_type {
        Some(declared_type) => format!("{type_name} ({declared_type})"),
        None => type_name.to_owned(),
    };
    let start = typed.attribute("start").unwrap_or_default();
    let start_item = definition
        .filter(|d| d.is_enumeration())
        .and_then(|d| {
            d.kind
                .children()
                .find(|item| item.has_tag_name("Item") && item.attribute("value") == Some(start))
        })
        .and_then(|item| item.attribute("name"));
    let start = match start_item {
        Some(item) => format!("{start} ({item})"),
        None => start.to_owned(),
    };
    let range = match (inherited("min"), inherited("max")) {
        (Some(min), Some(max)) => format!("{min} to {max}"),
        (Some(min), None) => format!(">= {min}"),
        (None, Some(max)) => format!("<= {max}"),
        (None, None) => String::new(),
    };
    [
        of("name"),
        of("valueReference"),
        variable
            .attribute("causality")
            .unwrap_or("local")
            .to_owned(),
        variability.to_owned(),
        shown_type,
        inherited("unit").unwrap_or_default().to_owned(),
        start,
        range,
        of("description"),
    ]
}

fn table_row(html: &mut String, cells: &[impl AsRef<str>]) {
    html.push_str("<tr>");
    for cell in cells {
        let _ = write!(html, "<td>{}</td>", escape(cell.as_ref()));
    }
    html.push_str("</tr>\n");
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&#39;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn descriptions() -> Vec<String> {
        let directory = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
        ["SwitchedManipulator", "SmcDoController", "ClosedLoop"]
            .iter()
            .map(|model| std::fs::read_to_string(directory.join(format!("{model}.xml"))).unwrap())
            .collect()
    }

    /// The first cell of every row of the table with the given id.
    fn first_cells(html: &str, id: &str) -> Vec<String> {
        let start = html.find(&format!("<table id=\"{id}\">")).unwrap();
        let table = &html[start..start + html[start..].find("</table>").unwrap()];
        table
            .split("<tr><td>")
            .skip(1)
            .map(|row| row[..row.find("</td>").unwrap()].to_owned())
            .collect()
    }

    #[test]
    fn each_page_lists_exactly_its_own_variables_in_both_fmi_versions() {
        for fmi2 in descriptions() {
            let fmi3 = fmi_description::fmi3_description(&fmi2).unwrap();
            for xml in [&fmi2, &fmi3] {
                let page = ModelPage::from_xml(xml).unwrap().html();
                let doc = roxmltree::Document::parse(xml).unwrap();
                let names: Vec<String> = doc
                    .descendants()
                    .find(|n| n.has_tag_name("ModelVariables"))
                    .unwrap()
                    .children()
                    .filter(Node::is_element)
                    .map(|v| escape(v.attribute("name").unwrap()))
                    .collect();
                assert_eq!(first_cells(&page, "variables"), names);
                let version = doc.root_element().attribute("fmiVersion").unwrap();
                assert!(page.contains(&format!("FMI {version} co-simulation")));
            }
        }
    }

    #[test]
    fn enumeration_items_are_listed_with_their_values_and_start_values_named() {
        let fmi2 = &descriptions()[0];
        for xml in [
            fmi2.clone(),
            fmi_description::fmi3_description(fmi2).unwrap(),
        ] {
            let page = ModelPage::from_xml(&xml).unwrap().html();
            let doc = roxmltree::Document::parse(&xml).unwrap();
            for item in doc.descendants().filter(|n| n.has_tag_name("Item")) {
                let row = format!(
                    "<tr><td>{}</td><td>{}</td>",
                    escape(item.attribute("name").unwrap()),
                    escape(item.attribute("value").unwrap())
                );
                assert!(page.contains(&row), "{row}");
            }
            let enumeration = doc
                .descendants()
                .find(|n| n.has_tag_name("Enumeration") && n.attribute("start").is_some())
                .unwrap();
            let start = enumeration.attribute("start").unwrap();
            assert!(page.contains(&format!("<td>{start} (")));
        }
    }

    #[test]
    fn capabilities_and_log_categories_come_from_the_description() {
        let fmi2 = &descriptions()[1];
        let fmi3 = fmi_description::fmi3_description(fmi2).unwrap();
        let page = |xml: &str| ModelPage::from_xml(xml).unwrap().html();
        assert!(page(fmi2).contains("<tr><td>serializing the FMU state</td><td>yes</td></tr>"));
        assert!(page(&fmi3).contains("<tr><td>serializing the FMU state</td><td>yes</td></tr>"));
        let without = fmi3.replace(
            "canSerializeFMUState=\"true\"",
            "canSerializeFMUState=\"false\"",
        );
        assert!(page(&without).contains("<tr><td>serializing the FMU state</td><td>no</td></tr>"));
        let doc = roxmltree::Document::parse(fmi2).unwrap();
        let categories: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("Category"))
            .map(|c| c.attribute("name").unwrap().to_owned())
            .collect();
        assert_eq!(first_cells(&page(fmi2), "log-categories"), categories);
    }

    #[test]
    fn text_from_the_description_is_escaped() {
        let fmi2 = &descriptions()[0];
        let hostile = fmi2.replacen(
            "description=\"Joint angle\"",
            "description=\"&lt;script&gt;x&lt;/script&gt; &amp; &quot;\"",
            1,
        );
        assert_ne!(&hostile, fmi2);
        let page = ModelPage::from_xml(&hostile).unwrap().html();
        assert!(!page.contains("<script>"));
        assert!(page.contains("&lt;script&gt;x&lt;/script&gt; &amp; &quot;"));
    }
}
