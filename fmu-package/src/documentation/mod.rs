//! `documentation/index.html` of an archive. Every table, list, name and number on it that
//! states the interface is generated from the archive's own model description (FMI 2.0 or
//! 3.0, read by `fmi-description`), so that it can never disagree with the interface it
//! documents. Around those, the model's hand-written account of what it computes comes from
//! the crate's pages (see `fmi_description::Layout`, `docs/models/` here):
//!
//! - `<model>.html`: the model's equations and semantics, shown on its own page and, under the
//!   component's name, on the page of every composition that contains it;
//! - `<model>.use.html` (optional): how to use the archive on its own, shown on its page only.
//!
//! A composition (its topology, `<model>.toml`, see `composition.rs`) also gets its
//! components, connections and internal step from that file.
//!
//! In a fragment, `{{name}}` is a variable of the model, `{{name=value}}` a value of it (an
//! Enumeration's item by name, shown with its number), `{{start name}}` its start value and
//! `{{fmpy name=value ...}}` the fmpy command line that sets them. Each is checked against the
//! description it names, so that a renamed variable or item fails the packaging instead of
//! leaving a page that is wrong. A composition's own fragment places the generated account of
//! its components and connections with `{{composition}}`.

use fmi_description::{Description, FmiVersion, Kind, Layout, Topology};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::Path;

pub struct ModelPage {
    pub identifier: String,
    name: String,
    description: String,
    fmi_version: String,
    /// `co-simulation`, or `co-simulation and Model Exchange`.
    interfaces: &'static str,
    /// What the description's identity is called in its FMI version, and its value.
    identity: (&'static str, String),
    experiment: String,
    capabilities: [(&'static str, bool); 3],
    variables: Vec<[String; 9]>,
    enumerations: Vec<Enumeration>,
    categories: Vec<[String; 2]>,
    interface: Interface,
    /// The crate's package and version, and the work its models implement.
    project: (String, String),
    reference: Option<String>,
    /// The model's own sections, generated and hand-written, ready to insert.
    account: String,
}

struct Enumeration {
    name: String,
    description: String,
    /// name, value, description
    items: Vec<[String; 3]>,
}

/// What a fragment may refer to: the variables of a description, in order, with what it takes
/// to check a value for them.
struct Interface {
    identifier: String,
    /// The default experiment's step, which fmpy needs as its output interval.
    step_size: Option<String>,
    variables: Vec<Variable>,
    /// type name -> (item name, item value)
    items: HashMap<String, Vec<(String, String)>>,
}

struct Variable {
    name: String,
    causality: String,
    /// The element's own name: Real, Float64, Integer, Int32, Boolean, Enumeration, ...
    type_name: String,
    declared_type: Option<String>,
    unit: String,
    start: Option<String>,
    min: Option<String>,
    max: Option<String>,
}

impl Interface {
    fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

struct Component {
    name: String,
    model: String,
    interface: Interface,
}

/// The parsed parts of one description.
struct Parsed {
    page: ModelPage,
    fmi3: bool,
}

fn read(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

impl ModelPage {
    /// The page of the model that `xml` describes, a model of the crate `layout` lays out
    /// (its package, its pages, and for a composition its topology and its components'
    /// descriptions).
    pub fn from_xml(xml: &str, layout: &Layout) -> Result<ModelPage, String> {
        let Parsed { mut page, fmi3 } = parse(xml)?;
        page.project = (layout.package.clone(), layout.version.clone());
        page.reference = layout.reference.clone();
        let mut account = String::new();
        if let Some(topology) = Topology::of(&layout.descriptions, &page.identifier) {
            let topology = topology?;
            let components = topology
                .components
                .iter()
                .map(|spec| {
                    let fmi2 = read(&layout.description(&spec.model))?;
                    let xml = if fmi3 {
                        fmi_description::fmi3_description(&fmi2)?
                    } else {
                        fmi2
                    };
                    Ok(Component {
                        name: spec.name.clone(),
                        model: spec.model.clone(),
                        interface: parse(&xml)?.page.interface,
                    })
                })
                .collect::<Result<Vec<_>, String>>()?;
            let generated = composition(&page.interface, &topology, &components)?;
            let scope = Scope {
                names: &page.interface,
                prefix: None,
                page: &page.interface,
                composition: Some(&generated),
            };
            let own = fragment(layout, &scope, "html")?;
            if !own.contains(&generated) {
                return Err(format!(
                    "{}.html: no {{{{composition}}}}, where the generated composition goes",
                    page.identifier
                ));
            }
            account.push_str(&own);
            for component in &components {
                let _ = write!(
                    account,
                    "<h2>Component <code>{name}</code>: {model}</h2>\n<p>The model {model} of \
                     this project, its variables here as <code>{name}.</code><i>name</i>. The \
                     inputs that connections feed are set inside this FMU (see Connections); \
                     the others are inputs of {identifier}. Its communication points are the \
                     internal steps of {identifier}.</p>\n",
                    name = escape(&component.name),
                    model = escape(&component.model),
                    identifier = escape(&page.identifier),
                );
                let embedded = fragment(
                    layout,
                    &Scope {
                        names: &component.interface,
                        prefix: Some(&component.name),
                        page: &page.interface,
                        composition: None,
                    },
                    "html",
                )?;
                account.push_str(&demoted(&embedded));
            }
        } else {
            let scope = Scope {
                names: &page.interface,
                prefix: None,
                page: &page.interface,
                composition: None,
            };
            account.push_str(&fragment(layout, &scope, "html")?);
            if layout.page(&page.identifier, "use.html").is_file() {
                account.push_str(&fragment(layout, &scope, "use.html")?);
            }
        }
        page.account = account;
        Ok(page)
    }

    pub fn html(&self) -> String {
        let mut body = String::new();
        body.push_str(&self.account);
        self.write_interface(&mut body);
        let _ = write!(
            body,
            "<h2>Source and reference</h2>\n<p>This FMU is part of the project {project}, \
             version {version}, which builds {identifier} and its other models from one \
             library, as FMI 2.0 and FMI 3.0 archives. The project's README, in \
             its source, has the rest: how to build and test the archives, the importers it is \
             tested with, and its numerical and error semantics.</p>\n",
            project = escape(&self.project.0),
            version = escape(&self.project.1),
            identifier = escape(&self.identifier),
        );
        if let Some(reference) = &self.reference {
            let _ = writeln!(
                body,
                "<p id=\"reference\">The models implement <cite>{}</cite>; equation numbers \
                 on this page are its.</p>",
                escape(reference)
            );
        }
        let (body, contents) = numbered_sections(&body);
        format!(
            r#"<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"/><title>{name}</title>
<style>
body{{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;line-height:1.45}}
td,th{{border:1px solid #ccc;padding:.2em .5em;vertical-align:top;text-align:left}}
table{{border-collapse:collapse;margin:.5em 0}}
code{{background:#f3f3f3;padding:0 .15em}}
p.eq{{font-family:serif;font-size:1.1em;margin:.6em 2em}}
p.eq span.n{{float:right;font-family:sans-serif;font-size:.9em}}
nav li{{margin:0}}
</style>
</head>
<body>
<h1>{name}</h1>
<p>{description}</p>
<p>FMI {version} {interfaces}, model identifier <code>{identifier}</code>, {identity_name} <code>{identity}</code>; {project} {project_version}.</p>
<nav><p>Contents:</p><ul>
{contents}</ul></nav>
{body}</body>
</html>
"#,
            name = escape(&self.name),
            description = escape(&self.description),
            version = escape(&self.fmi_version),
            interfaces = self.interfaces,
            identifier = escape(&self.identifier),
            identity_name = self.identity.0,
            identity = escape(&self.identity.1),
            project = escape(&self.project.0),
            project_version = escape(&self.project.1),
        )
    }

    /// The sections generated from the description alone.
    fn write_interface(&self, html: &mut String) {
        html.push_str("<h2>Experiment and capabilities</h2>\n");
        if !self.experiment.is_empty() {
            let _ = writeln!(
                html,
                "<p>Default experiment: {}.</p>",
                escape(&self.experiment)
            );
        }
        html.push_str("<h3>Capabilities</h3>\n<table id=\"capabilities\">\n");
        for &(capability, supported) in &self.capabilities {
            table_row(html, &[capability, if supported { "yes" } else { "no" }]);
        }
        html.push_str(
            "</table>\n<h2>Variables</h2>\n<p>A start value given to a tool as text is a \
             decimal number for a Real, a whole number for an Integer and for an Enumeration \
             (the value of one of its items, see Enumerations), and <code>true</code> or \
             <code>false</code> for a Boolean.</p>\n<table id=\"variables\">\n<tr><th>name</th>\
             <th>value reference</th><th>causality</th><th>variability</th><th>type</th>\
             <th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n",
        );
        for cells in &self.variables {
            let _ = write!(html, "<tr id=\"variable-{}\">", escape(&cells[0]));
            table_cells(html, cells);
        }
        html.push_str("</table>\n");
        if !self.enumerations.is_empty() {
            html.push_str(
                "<h2>Enumerations</h2>\n<p>An Enumeration variable is set and read as the \
                 value of one of its type's items: the number in the tables below, not the \
                 item's name.",
            );
            html.push_str(if self.fmi_version.starts_with('3') {
                " In FMI 3.0 an Enumeration is an Int64: set it with <code>fmi3SetInt64</code> \
                 and read it with <code>fmi3GetInt64</code> (fmpy: <code>setInt64</code>); \
                 <code>fmi3SetInt32</code> on it is refused with a message that says so."
            } else {
                " In FMI 2.0 it is an Integer: <code>fmi2SetInteger</code> and \
                 <code>fmi2GetInteger</code>."
            });
            if let Some(example) = self.enumeration_example() {
                html.push_str(&example);
            }
            html.push_str("</p>\n");
        }
        for enumeration in &self.enumerations {
            let users: Vec<String> = self
                .interface
                .variables
                .iter()
                .filter(|v| v.declared_type.as_deref() == Some(enumeration.name.as_str()))
                .map(|v| link(&v.name))
                .collect();
            let _ = write!(
                html,
                "<h3>{name}</h3>\n<p>{}.{}</p>\n<table id=\"enumeration-{name}\">\n\
                 <tr><th>item</th><th>value</th><th>description</th></tr>\n",
                escape(enumeration.description.trim_end_matches('.')),
                if users.is_empty() {
                    String::new()
                } else {
                    format!(" The type of {}.", users.join(", "))
                },
                name = escape(&enumeration.name),
            );
            for item in &enumeration.items {
                table_row(html, item);
            }
            html.push_str("</table>\n");
        }
        html.push_str(
            "<h2>Log categories</h2>\n<table id=\"log-categories\">\n\
             <tr><th>category</th><th>description</th></tr>\n",
        );
        for category in &self.categories {
            table_row(html, category);
        }
        html.push_str("</table>\n");
    }

    /// An fmpy command that sets the first Enumeration parameter to an item other than its
    /// start, and what fmpy says to the item's name.
    fn enumeration_example(&self) -> Option<String> {
        let variable = self.interface.variables.iter().find(|v| {
            v.type_name == "Enumeration" && matches!(v.causality.as_str(), "parameter" | "input")
        })?;
        let items = self
            .interface
            .items
            .get(variable.declared_type.as_deref()?)?;
        let (item, value) = items
            .iter()
            .find(|(_, value)| Some(value) != variable.start.as_ref())
            .or(items.first())?;
        let command = |value: &str| {
            escape(&format!(
                "fmpy simulate {}.fmu --start-values {} {value}",
                self.identifier, variable.name
            ))
        };
        Some(format!(
            " For instance <code>{}</code> selects <code>{}</code>, while <code>{}</code> \
             stops fmpy with <code>ValueError: invalid literal for int() with base 10: \
             &#39;{}&#39;</code>.",
            command(value),
            escape(item),
            command(item),
            escape(item),
        ))
    }
}

fn parse(xml: &str) -> Result<Parsed, String> {
    let description = fmi_description::parse(xml)?;
    let version = description.fmi_version;
    let fmi3 = version == FmiVersion::Fmi3;
    let capabilities = &description.co_simulation;
    let capabilities = [
        (
            "variable communication step size",
            capabilities.can_handle_variable_communication_step_size,
        ),
        (
            "getting and setting the FMU state",
            capabilities.can_get_and_set_fmu_state,
        ),
        (
            "serializing the FMU state",
            capabilities.can_serialize_fmu_state,
        ),
    ];
    let experiment = description
        .default_experiment
        .as_ref()
        .map(|e| {
            e.present()
                .iter()
                .map(|(name, value)| format!("{name} = {value}"))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .unwrap_or_default();
    let variables = description
        .variables
        .iter()
        .map(|v| variable_row(&description, v))
        .collect();
    let interface_variables = description
        .variables
        .iter()
        .map(|v| Variable {
            name: v.name.clone(),
            causality: v.causality.text().to_owned(),
            type_name: v.kind.name(version).to_owned(),
            declared_type: v.declared_type.clone(),
            unit: description.unit(v).unwrap_or_default().to_owned(),
            start: v.start.clone(),
            min: description.min(v).map(str::to_owned),
            max: description.max(v).map(str::to_owned),
        })
        .collect();
    let enumeration_types = || {
        description
            .types
            .iter()
            .filter(|t| t.kind == Kind::Enumeration)
    };
    let items = enumeration_types()
        .map(|t| {
            let items = t
                .items
                .iter()
                .map(|item| (item.name.clone(), item.value.to_string()))
                .collect();
            (t.name.clone(), items)
        })
        .collect();
    let enumerations = enumeration_types()
        .map(|t| Enumeration {
            name: t.name.clone(),
            description: t.description.clone().unwrap_or_default(),
            items: t
                .items
                .iter()
                .map(|item| {
                    [
                        item.name.clone(),
                        item.value.to_string(),
                        item.description.clone().unwrap_or_default(),
                    ]
                })
                .collect(),
        })
        .collect();
    let categories = description
        .log_categories
        .iter()
        .map(|c| [c.name.clone(), c.description.clone().unwrap_or_default()])
        .collect();
    let identity = if fmi3 {
        ("instantiation token", description.token.clone())
    } else {
        ("GUID", description.token.clone())
    };
    let identifier = description.co_simulation.model_identifier.clone();
    let interface = Interface {
        identifier: identifier.clone(),
        step_size: description
            .default_experiment
            .as_ref()
            .and_then(|e| e.step_size.clone()),
        variables: interface_variables,
        items,
    };
    Ok(Parsed {
        page: ModelPage {
            identifier,
            name: description.model_name.clone(),
            description: description.description.clone().unwrap_or_default(),
            fmi_version: version.text().to_owned(),
            interfaces: if description.model_exchange.is_some() {
                "co-simulation and Model Exchange"
            } else {
                "co-simulation"
            },
            identity,
            experiment,
            capabilities,
            variables,
            enumerations,
            categories,
            interface,
            project: (String::new(), String::new()),
            reference: None,
            account: String::new(),
        },
        fmi3,
    })
}

/// name, value reference, causality, variability, type, unit, start, range, description
fn variable_row(description: &Description, v: &fmi_description::Variable) -> [String; 9] {
    let version = description.fmi_version;
    let type_name = v.kind.name(version);
    let shown_type = match &v.declared_type {
        Some(declared) => format!("{type_name} ({declared})"),
        None => type_name.to_owned(),
    };
    let start = v.start.clone().unwrap_or_default();
    let start_item = description
        .items(v)
        .iter()
        .find(|item| item.value.to_string() == start)
        .map(|item| item.name.clone());
    let start = match start_item {
        Some(item) => format!("{start} ({item})"),
        None => start,
    };
    let range = match (description.min(v), description.max(v)) {
        (Some(min), Some(max)) => format!("{min} to {max}"),
        (Some(min), None) => format!(">= {min}"),
        (None, Some(max)) => format!("<= {max}"),
        (None, None) => String::new(),
    };
    [
        v.name.clone(),
        v.value_reference.to_string(),
        v.causality.text().to_owned(),
        v.variability(version).text().to_owned(),
        shown_type,
        description.unit(v).unwrap_or_default().to_owned(),
        start,
        range,
        v.description.clone().unwrap_or_default(),
    ]
}

/// The generated account of a composition: its components, its connections, the inputs left
/// to the importer and the internal step.
fn composition(
    page: &Interface,
    topology: &Topology,
    components: &[Component],
) -> Result<String, String> {
    let mut html = String::new();
    let names: Vec<String> = components
        .iter()
        .map(|c| format!("<code>{}</code>", escape(&c.name)))
        .collect();
    let _ = write!(
        html,
        "<h2>Composition</h2>\n<p>{identifier} holds {count} models in one instance, each \
         with a state of its own, coupled inside the FMU:</p>\n<table id=\"components\">\n\
         <tr><th>component</th><th>model</th><th>its variables here</th></tr>\n",
        identifier = escape(&page.identifier),
        count = components.len(),
    );
    for component in components {
        let _ = writeln!(
            html,
            "<tr><td>{name}</td><td>{}</td><td><code>{name}.</code><i>name</i></td></tr>",
            escape(&component.model),
            name = escape(&component.name),
        );
    }
    // an output of the first component shows how names are formed
    let example = components
        .iter()
        .flat_map(|c| {
            c.interface
                .variables
                .iter()
                .filter(|v| v.causality == "output")
                .map(move |v| (c, v))
        })
        .next()
        .map(|(c, v)| {
            format!(
                " (<code>{}</code> of <code>{}</code> is {})",
                escape(&v.name),
                escape(&c.name),
                link(&format!("{}.{}", c.name, v.name))
            )
        })
        .unwrap_or_default();
    let _ = write!(
        html,
        "</table>\n<p>Every output and parameter of a component is a variable of {identifier} \
         under the component's name, a dot and its own name{example}. At every internal step \
         the components compute their outputs in the order {order}, and each connection \
         hands its output's value to its input as soon as the output is computed.</p>\n\
         <h3>Connections</h3>\n<p>These inputs are set inside the FMU and are not variables \
         of {identifier}:</p>\n<table id=\"connections\">\n\
         <tr><th>output</th><th>input</th><th>type</th><th>unit</th></tr>\n",
        identifier = escape(&page.identifier),
        order = names.join(", then "),
    );
    let end = |qualified: &str| -> Result<&Variable, String> {
        let (component, name) = qualified
            .split_once('.')
            .ok_or_else(|| format!("connection end {qualified} is not <component>.<name>"))?;
        components
            .iter()
            .find(|c| c.name == component)
            .and_then(|c| c.interface.variable(name))
            .ok_or_else(|| format!("connection end {qualified} names no component variable"))
    };
    for [output, input] in &topology.connections {
        let (from, to) = (end(output)?, end(input)?);
        let both = |a: &str, b: &str| {
            if a == b {
                a.to_owned()
            } else {
                format!("{a} to {b}")
            }
        };
        table_row(
            &mut html,
            &[
                output.as_str(),
                input,
                &both(&from.type_name, &to.type_name),
                &both(&from.unit, &to.unit),
            ],
        );
    }
    html.push_str("</table>\n");
    let open: Vec<String> = page
        .variables
        .iter()
        .filter(|v| v.causality == "input")
        .map(|v| link(&v.name))
        .collect();
    if !open.is_empty() {
        let _ = writeln!(
            html,
            "<p>The components' inputs that no connection feeds are inputs of {}: {}.</p>",
            escape(&page.identifier),
            open.join(", ")
        );
    }
    let fixed_step = page
        .variable("fixed_step")
        .ok_or("a composition without its fixed_step parameter")?;
    let _ = writeln!(
        html,
        "<p>The internal steps are at most {} long, by default {:?} s (see Stepping).</p>",
        link(&fixed_step.name),
        topology.fixed_step
    );
    Ok(html)
}

/// The fragment `<model>.<extension>` of the model `scope` names, its placeholders resolved.
fn fragment(layout: &Layout, scope: &Scope, extension: &str) -> Result<String, String> {
    let identifier = &scope.names.identifier;
    let path = layout.page(identifier, extension);
    let text =
        read(&path).map_err(|e| format!("{e}: the hand-written documentation of {identifier}"))?;
    let mut html = String::new();
    let mut rest = text.as_str();
    while let Some(start) = rest.find("{{") {
        html.push_str(&rest[..start]);
        let after = &rest[start + 2..];
        let end = after
            .find("}}")
            .ok_or_else(|| format!("{}: a {{{{ without its }}}}", path.display()))?;
        let placeholder = scope
            .resolve(after[..end].trim())
            .map_err(|e| format!("{}: {e}", path.display()))?;
        html.push_str(&placeholder);
        rest = &after[end + 2..];
    }
    html.push_str(rest);
    Ok(html)
}

/// What a fragment's names mean: the variables of `names`, prefixed with `prefix` on the page
/// of a composition, `page`.
struct Scope<'a> {
    names: &'a Interface,
    prefix: Option<&'a str>,
    page: &'a Interface,
    /// The generated account of the composition, which its own fragment places.
    composition: Option<&'a str>,
}

impl Scope<'_> {
    fn resolve(&self, placeholder: &str) -> Result<String, String> {
        if let Some(composition) = self.composition.filter(|_| placeholder == "composition") {
            return Ok(composition.to_owned());
        }
        if let Some(settings) = placeholder
            .strip_prefix("fmpy")
            .filter(|rest| rest.is_empty() || rest.starts_with(' '))
        {
            let mut command = format!("fmpy simulate {}.fmu", self.page.identifier);
            if let Some(step) = &self.page.step_size {
                let _ = write!(command, " --output-interval {step}");
            }
            if !settings.trim().is_empty() {
                command.push_str(" --start-values");
            }
            for setting in settings.split_whitespace() {
                let (name, value, _) = self.setting(setting)?;
                let settable = self
                    .page
                    .variable(&name)
                    .is_some_and(|v| matches!(v.causality.as_str(), "parameter" | "input"));
                if !settable {
                    return Err(format!(
                        "{name} is not a parameter or input of {}",
                        self.page.identifier
                    ));
                }
                let _ = write!(command, " {name} {value}");
            }
            return Ok(format!("<code>{}</code>", escape(&command)));
        }
        let setting = match placeholder.strip_prefix("start ") {
            Some(name) => {
                let variable = self.variable(name.trim())?;
                let start = variable
                    .start
                    .as_ref()
                    .ok_or_else(|| format!("{name} has no start value"))?;
                match self.item_of(variable, |(_, value)| value == start) {
                    Some((item, _)) => Some(format!("{}={item}", variable.name)),
                    None => Some(format!("{}={start}", variable.name)),
                }
            }
            None => placeholder.contains('=').then(|| placeholder.to_owned()),
        };
        if let Some(setting) = setting {
            let (name, value, item) = self.setting(&setting)?;
            let shown = format!("<code>{} = {}</code>", escape(&name), escape(&value));
            return Ok(match item {
                Some(item) => format!("{shown} (<code>{}</code>)", escape(&item)),
                None => shown,
            });
        }
        let variable = self.variable(placeholder)?;
        let name = self.qualified(&variable.name);
        Ok(if self.page.variable(&name).is_some() {
            link(&name)
        } else {
            // a component's input that a connection feeds
            format!(
                "<a href=\"#connections\"><code>{}</code></a>",
                escape(&name)
            )
        })
    }

    fn variable(&self, name: &str) -> Result<&Variable, String> {
        self.names
            .variable(name)
            .ok_or_else(|| format!("{name} is not a variable of {}", self.names.identifier))
    }

    /// The first item of an Enumeration variable's type that `matches`.
    fn item_of(
        &self,
        variable: &Variable,
        matches: impl Fn(&&(String, String)) -> bool,
    ) -> Option<&(String, String)> {
        let items = self.names.items.get(variable.declared_type.as_deref()?)?;
        items.iter().find(matches)
    }

    fn qualified(&self, name: &str) -> String {
        match self.prefix {
            Some(prefix) => format!("{prefix}.{name}"),
            None => name.to_owned(),
        }
    }

    /// `name=value`, checked against the variable's type: its qualified name, the value as a
    /// tool takes it, and an Enumeration's item name.
    fn setting(&self, setting: &str) -> Result<(String, String, Option<String>), String> {
        let (name, value) = setting
            .split_once('=')
            .ok_or_else(|| format!("{setting} is not name=value"))?;
        let variable = self.variable(name.trim())?;
        let value = value.trim();
        let invalid = |why: &str| format!("{name}={value}: {why}");
        let within = |number: f64| {
            let bound = |b: &Option<String>| b.as_deref().and_then(|b| b.parse::<f64>().ok());
            bound(&variable.min).is_none_or(|min| number >= min)
                && bound(&variable.max).is_none_or(|max| number <= max)
        };
        let qualified = self.qualified(&variable.name);
        match variable.type_name.as_str() {
            "Enumeration" => {
                let (item, number) = self
                    .item_of(variable, |(item, _)| item == value)
                    .ok_or_else(|| invalid("not an item of the variable's type"))?;
                Ok((qualified, number.clone(), Some(item.clone())))
            }
            "Boolean" if matches!(value, "true" | "false") => {
                Ok((qualified, value.to_owned(), None))
            }
            "Boolean" => Err(invalid("a Boolean is true or false")),
            "Real" | "Float64" | "Float32" => match value.parse::<f64>() {
                Ok(number) if number.is_finite() && within(number) => {
                    Ok((qualified, value.to_owned(), None))
                }
                _ => Err(invalid("not a finite number within the variable's range")),
            },
            _ => match value.parse::<i64>() {
                Ok(number) if within(number as f64) => Ok((qualified, value.to_owned(), None)),
                _ => Err(invalid("not a whole number within the variable's range")),
            },
        }
    }
}

/// Every heading one level down, for a fragment shown under a heading of its own.
fn demoted(html: &str) -> String {
    let mut html = html.to_owned();
    for level in (2..=5).rev() {
        html = html
            .replace(&format!("<h{level}"), &format!("<h{}", level + 1))
            .replace(&format!("</h{level}>"), &format!("</h{}>", level + 1));
    }
    html
}

/// The body with an id on every `<h2>`, and the list of links to them.
fn numbered_sections(body: &str) -> (String, String) {
    let mut numbered = String::new();
    let mut contents = String::new();
    let mut pieces = body.split("<h2>");
    numbered.push_str(pieces.next().unwrap_or_default());
    for (number, piece) in pieces.enumerate() {
        let number = number + 1;
        let title = piece.split("</h2>").next().unwrap_or_default();
        let _ = writeln!(
            contents,
            "<li><a href=\"#section-{number}\">{title}</a></li>"
        );
        let _ = write!(numbered, "<h2 id=\"section-{number}\">{piece}");
    }
    (numbered, contents)
}

fn link(name: &str) -> String {
    format!(
        "<a href=\"#variable-{name}\"><code>{name}</code></a>",
        name = escape(name)
    )
}

fn table_row(html: &mut String, cells: &[impl AsRef<str>]) {
    html.push_str("<tr>");
    table_cells(html, cells);
}

fn table_cells(html: &mut String, cells: &[impl AsRef<str>]) {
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
mod tests;
