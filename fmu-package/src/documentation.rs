//! `documentation/index.html` of an archive, generated from its model description so that
//! the variable table can never disagree with the interface.

pub struct ModelPage {
    pub identifier: String,
    name: String,
    description: String,
    guid: String,
    experiment: String,
    variables: Vec<[String; 8]>,
}

impl ModelPage {
    pub fn from_xml(xml: &str) -> Result<ModelPage, String> {
        let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
        let root = doc.root_element();
        let attr = |name: &str| root.attribute(name).unwrap_or_default().to_owned();
        let identifier = root
            .descendants()
            .find(|n| n.has_tag_name("CoSimulation"))
            .and_then(|n| n.attribute("modelIdentifier"))
            .ok_or("no CoSimulation/@modelIdentifier")?
            .to_owned();
        let experiment = root
            .descendants()
            .find(|n| n.has_tag_name("DefaultExperiment"))
            .map(|n| {
                n.attributes()
                    .map(|a| format!("{} = {}", a.name(), a.value()))
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .unwrap_or_default();
        let variables = root
            .descendants()
            .filter(|n| n.has_tag_name("ScalarVariable"))
            .map(|v| {
                let of = |name: &str| v.attribute(name).unwrap_or_default().to_owned();
                let typed = v.children().find(|n| n.is_element());
                let type_attr = |name: &str| {
                    typed
                        .and_then(|t| t.attribute(name))
                        .unwrap_or_default()
                        .to_owned()
                };
                let type_name = typed
                    .map(|t| match t.attribute("declaredType") {
                        Some(declared) => format!("{} ({declared})", t.tag_name().name()),
                        None => t.tag_name().name().to_owned(),
                    })
                    .unwrap_or_default();
                [
                    of("name"),
                    of("valueReference"),
                    type_name,
                    of("causality"),
                    of("variability"),
                    type_attr("start"),
                    type_attr("unit"),
                    of("description"),
                ]
            })
            .collect();
        Ok(ModelPage {
            identifier,
            name: attr("modelName"),
            description: attr("description"),
            guid: attr("guid"),
            experiment,
            variables,
        })
    }

    pub fn html(&self) -> String {
        let rows: String = self
            .variables
            .iter()
            .map(|cells| {
                let cells: String = cells
                    .iter()
                    .map(|c| format!("<td>{}</td>", escape(c)))
                    .collect();
                format!("<tr>{cells}</tr>\n")
            })
            .collect();
        format!(
            r#"<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><title>{name}</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}td,th{{border:1px solid #ccc;padding:.2em .5em}}table{{border-collapse:collapse}}</style>
</head>
<body>
<h1>{name}</h1>
<p>{description}</p>
<p>FMI 2.0 co-simulation, GUID <code>{guid}</code>. Default experiment: {experiment}.</p>
<h2>Semantics</h2>
<ul>
<li>Communication points are the master's; inputs are held over each step (no input interpolation).</li>
<li>The plant integrates its linear modes in closed form and lands on every switching instant inside a step.</li>
<li>The controller computes <code>u</code> from its inputs at the communication point (direct feedthrough) and propagates the disturbance observer exactly over the step with <code>u</code> and its inputs held.</li>
<li>Invalid parameters are refused at <code>fmi2ExitInitializationMode</code> with <code>fmi2Error</code> and a log line naming the parameter; non-finite inputs are refused when set and the previous value is kept.</li>
<li>Variable step sizes, <code>fmi2GetFMUstate</code>/<code>fmi2SetFMUstate</code> and FMU state serialization are supported.</li>
</ul>
<h2>Variables</h2>
<table>
<tr><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>variability</th><th>start</th><th>unit</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
            name = escape(&self.name),
            description = escape(&self.description),
            guid = escape(&self.guid),
            experiment = escape(&self.experiment),
        )
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
