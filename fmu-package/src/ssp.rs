//! The SSP 1.0 system of a composition (`<out>/<model>.ssp`): its component archives and the
//! connections of its topology, for the engines that run an SSP (libcosim, ecos, OMSimulator,
//! fmpy's SSP runner).
//!
//! Start values that differ from the FMUs' travel inside the SSP as one parameter set per
//! component (`resources/<component>.ssv`, set name [`PARAMETER_SET`]), which is how a user of
//! libcosim sets them from the SSP file alone: libcosim applies each component's first
//! parameter binding, ecos the set named at init. The topology's `[ssp.parameters]` holds the
//! default set; `fmu-package ssp --set` writes variants. Enumerations cannot travel this way
//! (libcosim aborts on an `ssv:Enumeration`): a variable `<name>` of that type is refused with
//! its Integer twin `<name>_code`, where the model has one, named instead.

use fmi_description::{Causality, Description, Kind, Topology};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The name of every component's parameter set, the name an ecos user passes to init().
pub const PARAMETER_SET: &str = "initialValues";

/// OMSimulator reads its settings from its own vendor annotation; this namespace and the
/// element names below are what OMSimulator 3.0 writes when its API exports an SSP.
const OMS_NAMESPACE: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

/// A component of the system: its name in the topology, its description, its archive.
pub struct Component<'a> {
    pub name: &'a str,
    pub description: &'a Description,
    pub archive: &'a Path,
}

/// Start values per component: component name -> [(variable name, value as TOML gives it)].
pub type Parameters = BTreeMap<String, Vec<(String, toml::Value)>>;

/// The topology's default parameter sets.
pub fn default_parameters(topology: &Topology) -> Parameters {
    topology
        .ssp
        .parameters
        .iter()
        .map(|(component, values)| {
            let values = values
                .iter()
                .map(|(name, value)| (name.clone(), value.clone()))
                .collect();
            (component.clone(), values)
        })
        .collect()
}

fn escape(text: &str) -> String {
    fmi_description::escape(text)
}

fn oms_annotation(content: &str, indent: &str) -> String {
    format!(
        "{indent}<ssd:Annotations>\n{indent} <ssc:Annotation type=\"org.openmodelica\">\n\
         {indent}  <oms:Annotations>\n{indent}   {content}\n{indent}  </oms:Annotations>\n\
         {indent} </ssc:Annotation>\n{indent}</ssd:Annotations>\n"
    )
}

/// The connector type of a variable, as `ssc:` spells it.
fn connector_type(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Real",
        Kind::Integer => "Integer",
        Kind::Boolean => "Boolean",
        Kind::Enumeration => "Enumeration",
    }
}

/// The system structure (`SystemStructure.ssd`).
fn system_structure(
    topology: &Topology,
    components: &[Component],
    parameters: &Parameters,
) -> Result<String, String> {
    let mut elements = String::new();
    for component in components {
        let _ = writeln!(
            elements,
            "    <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" \
             source=\"resources/{}\">\n     <ssd:Connectors>",
            escape(component.name),
            escape(&archive_name(component)),
        );
        for [output, input] in &topology.connections {
            for (end, kind) in [(output, "output"), (input, "input")] {
                let (name, variable) = end.split_once('.').ok_or("a connection end")?;
                if name != component.name {
                    continue;
                }
                let declared = component.description.variable(variable).ok_or_else(|| {
                    format!("{end}: {} has no variable {variable}", component.name)
                })?;
                let _ = writeln!(
                    elements,
                    "      <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{}/></ssd:Connector>",
                    escape(variable),
                    connector_type(declared.kind)
                );
            }
        }
        elements.push_str("     </ssd:Connectors>\n");
        if parameters
            .get(component.name)
            .is_some_and(|p| !p.is_empty())
        {
            let _ = writeln!(
                elements,
                "     <ssd:ParameterBindings>\n      <ssd:ParameterBinding \
                 source=\"resources/{}.ssv\"/>\n     </ssd:ParameterBindings>",
                escape(component.name)
            );
        }
        elements.push_str("    </ssd:Component>\n");
    }
    let mut connections = String::new();
    for [output, input] in &topology.connections {
        let (source, from) = output.split_once('.').ok_or("a connection end")?;
        let (target, to) = input.split_once('.').ok_or("a connection end")?;
        let _ = writeln!(
            connections,
            "    <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" \
             endConnector=\"{}\"/>",
            escape(source),
            escape(from),
            escape(target),
            escape(to)
        );
    }
    // OMSimulator: without a master in the system's annotation it cannot create the system
    // ("[NewSystem] internal error"); oms-ma is its fixed-step master, which exchanges the
    // values at each communication point in dependency order (Gauss-Seidel for a loop)
    let master = oms_annotation(
        &format!(
            "<oms:SimulationInformation><oms:FixedStepMaster description=\"oms-ma\" \
             stepSize=\"{:?}\"/></oms:SimulationInformation>",
            topology.fixed_step
        ),
        "  ",
    );
    // OMSimulator warns "Wrong/deprecated content detected" for a DefaultExperiment without
    // its annotation, and reads a missing attribute there as empty or 0 (no result file), so
    // all three are given: its own default result file and buffer, and loggingInterval 0,
    // which writes every communication point (an interval equal to the step would drop
    // points, its clock being a running sum of the step)
    let results = oms_annotation(
        &format!(
            "<oms:SimulationInformation resultFile=\"{}_res.mat\" loggingInterval=\"0\" \
             bufferSize=\"10\"/>",
            escape(&topology.model)
        ),
        "  ",
    );
    let first = components.first().ok_or("a system without components")?;
    let experiment = first
        .description
        .default_experiment
        .clone()
        .unwrap_or_default();
    let models: Vec<&str> = topology
        .components
        .iter()
        .map(|c| c.model.as_str())
        .collect();
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <ssd:SystemStructureDescription version=\"1.0\" name=\"{model}\"\n  \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n  \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n  \
         xmlns:oms=\"{OMS_NAMESPACE}\">\n \
         <ssd:System name=\"{model}\" description=\"{description}\">\n  <ssd:Elements>\n\
         {elements}  </ssd:Elements>\n  <ssd:Connections>\n{connections}  </ssd:Connections>\n\
         {master} </ssd:System>\n \
         <ssd:DefaultExperiment startTime=\"{start}\" stopTime=\"{stop}\">\n{results} \
         </ssd:DefaultExperiment>\n</ssd:SystemStructureDescription>\n",
        model = escape(&topology.model),
        description = escape(&format!("{} in closed loop", models.join(" and "))),
        start = escape(experiment.start_time.as_deref().unwrap_or("0")),
        stop = escape(experiment.stop_time.as_deref().unwrap_or("1")),
    ))
}

fn archive_name(component: &Component) -> String {
    format!(
        "{}.fmu",
        component.description.co_simulation.model_identifier
    )
}

/// A value for the `.ssv`, typed as the component declares the variable.
fn typed_value(
    component: &Component,
    name: &str,
    value: &toml::Value,
) -> Result<(String, String), String> {
    let qualified = format!("{}.{name}", component.name);
    let variable = component
        .description
        .variable(name)
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
        .ok_or_else(|| format!("{} has no parameter or input {name}", component.name))?;
    let number = |value: &toml::Value| match value {
        toml::Value::Integer(n) => Some(*n as f64),
        toml::Value::Float(x) => Some(*x),
        toml::Value::String(text) => text.parse().ok(),
        _ => None,
    };
    let wrong = || format!("{qualified} = {value:?}: not a value of its type");
    match variable.kind {
        Kind::Enumeration => {
            let twin = format!("{name}_code");
            let hint = match component.description.variable(&twin) {
                Some(_) => format!(" (use {twin})"),
                None => String::new(),
            };
            Err(format!(
                "{qualified} is an Enumeration; SSP engines here read no such value{hint}"
            ))
        }
        Kind::Boolean => {
            let flag = match value {
                toml::Value::Boolean(flag) => *flag,
                toml::Value::Integer(n) => *n != 0,
                toml::Value::String(text) => match text.to_ascii_lowercase().as_str() {
                    "true" | "1" => true,
                    "false" | "0" => false,
                    _ => return Err(wrong()),
                },
                _ => return Err(wrong()),
            };
            Ok(("Boolean".into(), flag.to_string()))
        }
        Kind::Integer => {
            let whole =
                number(value).filter(|x| x.fract() == 0.0 && x.abs() <= f64::from(i32::MAX));
            let whole = whole.ok_or_else(wrong)?;
            Ok(("Integer".into(), format!("{}", whole as i64)))
        }
        Kind::Real => {
            let real = number(value).filter(|x| x.is_finite()).ok_or_else(wrong)?;
            Ok(("Real".into(), format!("{real:?}")))
        }
    }
}

/// The `.ssv` of one component.
fn parameter_values(
    component: &Component,
    values: &[(String, toml::Value)],
) -> Result<String, String> {
    let mut lines = String::new();
    for (name, value) in values {
        let (kind, text) = typed_value(component, name, value)?;
        let _ = writeln!(
            lines,
            "  <ssv:Parameter name=\"{}\"><ssv:{kind} value=\"{}\"/></ssv:Parameter>",
            escape(name),
            escape(&text)
        );
    }
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <ssv:ParameterSet version=\"1.0\" name=\"{PARAMETER_SET}\"\n  \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\">\n \
         <ssv:Parameters>\n{lines} </ssv:Parameters>\n</ssv:ParameterSet>\n"
    ))
}

/// Writes the SSP to `path`: the system structure, a parameter set per component that has
/// start values in `parameters`, and the component archives.
pub fn write(
    path: &Path,
    topology: &Topology,
    components: &[Component],
    parameters: &Parameters,
) -> Result<(), String> {
    if let Some(unknown) = parameters
        .keys()
        .find(|name| !components.iter().any(|c| c.name == name.as_str()))
    {
        let names: Vec<&str> = components.iter().map(|c| c.name).collect();
        return Err(format!(
            "no component {unknown}; the components are {}",
            names.join(", ")
        ));
    }
    let mut entries: Vec<(String, Vec<u8>)> = vec![(
        "SystemStructure.ssd".into(),
        system_structure(topology, components, parameters)?.into_bytes(),
    )];
    for component in components {
        if let Some(values) = parameters.get(component.name).filter(|v| !v.is_empty()) {
            entries.push((
                format!("resources/{}.ssv", component.name),
                parameter_values(component, values)?.into_bytes(),
            ));
        }
    }
    for component in components {
        let bytes = std::fs::read(component.archive)
            .map_err(|e| format!("{}: {e}", component.archive.display()))?;
        entries.push((format!("resources/{}", archive_name(component)), bytes));
    }
    let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|e| fail(&e))?;
    }
    let file = std::fs::File::create(path).map_err(|e| fail(&e))?;
    let mut zip = ZipWriter::new(file);
    // a fixed timestamp and file order make the archive a function of its inputs alone
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    for (name, bytes) in entries {
        zip.start_file(name, options).map_err(|e| fail(&e))?;
        zip.write_all(&bytes).map_err(|e| fail(&e))?;
    }
    zip.finish().map_err(|e| fail(&e))?;
    Ok(())
}
