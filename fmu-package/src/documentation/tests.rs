use super::*;
use roxmltree::Node;

const MODELS: [&str; 3] = ["SwitchedManipulator", "SmcDoController", "ClosedLoop"];

fn layout() -> Layout {
    Layout::of_crate(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))).unwrap()
}

fn description(model: &str) -> String {
    read(&layout().description(model)).unwrap()
}

fn page(xml: &str) -> String {
    ModelPage::from_xml(xml, &layout()).unwrap().html()
}

/// (model, description, page) for every model in both FMI versions.
fn pages() -> Vec<(&'static str, String, String)> {
    MODELS
        .iter()
        .flat_map(|&model| {
            let fmi2 = description(model);
            let fmi3 = fmi_description::fmi3_description(&fmi2).unwrap();
            [fmi2, fmi3].map(|xml| (model, page(&xml), xml))
        })
        .map(|(model, page, xml)| (model, xml, page))
        .collect()
}

/// The given column of every row of the table with the given id, header rows left out.
fn column(html: &str, id: &str, index: usize) -> Vec<String> {
    let start = html.find(&format!("<table id=\"{id}\">")).unwrap();
    let table = &html[start..start + html[start..].find("</table>").unwrap()];
    table
        .split("<tr")
        .skip(1)
        .filter(|row| row.contains("<td>"))
        .map(|row| {
            let cell = row.split("<td>").nth(index + 1).unwrap();
            cell[..cell.find("</td>").unwrap()].to_owned()
        })
        .collect()
}

#[test]
fn each_page_lists_exactly_its_own_variables_in_both_fmi_versions() {
    for (_, xml, page) in pages() {
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let names: Vec<String> = doc
            .descendants()
            .find(|n| n.has_tag_name("ModelVariables"))
            .unwrap()
            .children()
            .filter(Node::is_element)
            .map(|v| escape(v.attribute("name").unwrap()))
            .collect();
        assert_eq!(column(&page, "variables", 0), names);
        for name in &names {
            assert!(page.contains(&format!("<tr id=\"variable-{name}\"><td>{name}</td>")));
        }
        let version = doc.root_element().attribute("fmiVersion").unwrap();
        assert!(page.contains(&format!("FMI {version} co-simulation")));
    }
}

#[test]
fn enumeration_items_are_listed_with_their_values_and_start_values_named() {
    for (_, xml, page) in pages() {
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
fn the_enumerations_section_says_that_tools_take_the_item_number_with_an_example() {
    for (model, _, page) in pages() {
        let (variable, number, item) = match model {
            "SwitchedManipulator" => ("switching_law", 2, "random"),
            "SmcDoController" => ("reaching_law", 2, "saturation"),
            _ => ("plant.switching_law", 2, "random"),
        };
        let command = format!("fmpy simulate {model}.fmu --start-values {variable}");
        assert!(
            page.contains(&format!(
                "<code>{command} {number}</code> selects <code>{item}</code>"
            )),
            "{model}"
        );
        assert!(page.contains(&format!(
            "<code>{command} {item}</code> stops fmpy with <code>ValueError: invalid \
             literal for int() with base 10: &#39;{item}&#39;</code>"
        )));
    }
}

#[test]
fn each_page_has_its_own_account_and_no_other_models() {
    let observer = "<p class=\"eq\"><i>f̂</i>′ = <i>k</i><sub>1</sub> <i>x̃</i>";
    let plant = "<p class=\"eq\">θ″ = −<i>b</i><sub>σ(<i>t</i>)</sub> θ′";
    let controller_use = "With a plant of one mode";
    let plant_use = "Using it with a controller";
    for (model, _, page) in pages() {
        let has = |text: &str| page.contains(text);
        match model {
            "SmcDoController" => {
                assert!(has(observer) && has("Disturbance observer") && has("(11)"));
                assert!(has(controller_use) && has("u_min") && has("observer_init"));
                assert!(!has(plant) && !has("Switching laws") && !has(plant_use));
                assert!(!has("Composition"));
            }
            "SwitchedManipulator" => {
                assert!(has(plant) && has("Switching laws") && has(plant_use));
                assert!(!has(observer) && !has("Disturbance observer"));
                assert!(!has(controller_use) && !has("Composition"));
            }
            _ => {
                assert!(has(observer) && has(plant) && has("Composition"));
                assert!(has("<h3>Disturbance observer</h3>") && has("<h3>Switching laws</h3>"));
                // the components' own usage is about their archives alone
                assert!(!has(controller_use) && !has(plant_use));
                // names in the components' accounts are the loop's
                assert!(has("<a href=\"#variable-controller.u_min\">"));
                assert!(has(
                    "<a href=\"#connections\"><code>controller.sigma</code></a>"
                ));
                assert!(!has("<code>u_min</code>"));
            }
        }
        // another model's description would show the page was not written from its own
        for other in MODELS.iter().filter(|&&other| other != model) {
            let xml = description(other);
            let doc = roxmltree::Document::parse(&xml).unwrap();
            let text = doc.root_element().attribute("description").unwrap();
            assert!(
                !page.contains(&escape(text)),
                "{model} shows {other}'s description"
            );
        }
    }
}

#[test]
fn the_closed_loop_page_shows_the_composition_of_its_topology() {
    let topology = Topology::of(&layout().descriptions, "ClosedLoop")
        .unwrap()
        .unwrap();
    for (_, _, page) in pages().into_iter().filter(|(m, _, _)| *m == "ClosedLoop") {
        let outputs: Vec<String> = topology.connections.iter().map(|c| c[0].clone()).collect();
        let inputs: Vec<String> = topology.connections.iter().map(|c| c[1].clone()).collect();
        assert_eq!(column(&page, "connections", 0), outputs);
        assert_eq!(column(&page, "connections", 1), inputs);
        assert!(outputs.contains(&"plant.theta".to_owned()));
        assert!(inputs.contains(&"plant.u".to_owned()));
        let names: Vec<String> = topology.components.iter().map(|c| c.name.clone()).collect();
        let models: Vec<String> = topology
            .components
            .iter()
            .map(|c| c.model.clone())
            .collect();
        assert_eq!(column(&page, "components", 0), names);
        assert_eq!(column(&page, "components", 1), models);
        for component in &topology.components {
            assert!(page.contains(&format!(
                "\">Component <code>{}</code>: {}</h2>",
                component.name, component.model
            )));
        }
        assert!(page.contains(&format!(
            "long, by default {:?} s (see Stepping)",
            topology.fixed_step
        )));
        let start = column(&page, "variables", 6);
        let names = column(&page, "variables", 0);
        let fixed_step = names.iter().position(|n| n == "fixed_step").unwrap();
        assert_eq!(
            start[fixed_step].parse::<f64>().unwrap(),
            topology.fixed_step
        );
        // the inputs that no connection feeds are named as the loop's
        assert!(page.contains("are inputs of ClosedLoop: <a href=\"#variable-plant.mode_in\">"));
    }
}

#[test]
fn pages_are_well_formed_standalone_and_link_only_within_themselves() {
    for (model, _, page) in pages() {
        let options = roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        };
        let doc = roxmltree::Document::parse_with_options(&page, options)
            .unwrap_or_else(|e| panic!("{model}: the page is not well-formed: {e}"));
        assert!(!page.contains("{{") && !page.contains("}}"), "{model}");
        assert!(!page.contains("src=") && !page.contains("url(") && !page.contains("://"));
        let ids: Vec<&str> = doc
            .descendants()
            .filter_map(|n| n.attribute("id"))
            .collect();
        let mut unique = ids.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), ids.len(), "{model}: an id is given twice");
        for target in doc.descendants().filter_map(|n| n.attribute("href")) {
            let id = target
                .strip_prefix('#')
                .unwrap_or_else(|| panic!("{target}"));
            assert!(ids.contains(&id), "{model}: no {target}");
        }
    }
}

#[test]
fn every_page_names_the_project_with_its_version_and_the_paper() {
    let layout = layout();
    assert_eq!(layout.package, "smc-fmu");
    let paper = layout.reference.clone().unwrap();
    assert!(paper.starts_with("Sliding Mode Switching Control"));
    for (model, _, page) in pages() {
        let project = format!(
            "part of the project {}, version {}",
            layout.package, layout.version
        );
        assert!(page.contains(&project), "{model}");
        assert!(page.contains(&format!("<cite>{paper}</cite>")), "{model}");
    }
}

fn interface(model: &str) -> Interface {
    parse(&description(model)).unwrap().page.interface
}

#[test]
fn placeholders_are_checked_against_the_description() {
    let plant = interface("SwitchedManipulator");
    let scope = Scope {
        names: &plant,
        prefix: None,
        page: &plant,
        composition: None,
    };
    let resolve = |text: &str| scope.resolve(text);
    assert_eq!(
        resolve("tau_D").unwrap(),
        "<a href=\"#variable-tau_D\"><code>tau_D</code></a>"
    );
    assert_eq!(
        resolve("switching_law=random").unwrap(),
        "<code>switching_law = 2</code> (<code>random</code>)"
    );
    assert_eq!(
        resolve("start mode_in").unwrap(),
        "<code>mode_in = 1</code>"
    );
    assert_eq!(
        resolve("start switching_law").unwrap(),
        "<code>switching_law = 1</code> (<code>periodic</code>)"
    );
    assert_eq!(
        resolve("fmpy switching_law=external tau_a=0.25").unwrap(),
        "<code>fmpy simulate SwitchedManipulator.fmu --output-interval 0.001 \
         --start-values switching_law 3 tau_a 0.25</code>"
    );
    for wrong in [
        "no_such_variable",
        "switching_law=sometimes",
        "switching_law=2",
        "N0=0",
        "N0=1.5",
        "tau_D=inf",
        "fmpy theta=1",
        "start theta",
    ] {
        assert!(resolve(wrong).is_err(), "{wrong}");
    }
    let controller = interface("SmcDoController");
    let closed_loop = interface("ClosedLoop");
    let embedded = Scope {
        names: &controller,
        prefix: Some("controller"),
        page: &closed_loop,
        composition: None,
    };
    assert_eq!(
        embedded.resolve("k_f").unwrap(),
        "<a href=\"#variable-controller.k_f\"><code>controller.k_f</code></a>"
    );
    assert_eq!(
        embedded.resolve("theta").unwrap(),
        "<a href=\"#connections\"><code>controller.theta</code></a>"
    );
    assert_eq!(
        embedded.resolve("use_observer=false").unwrap(),
        "<code>controller.use_observer = false</code>"
    );
    assert!(embedded.resolve("use_observer=0").is_err());
    // a connected input cannot be set from outside the loop
    assert!(embedded.resolve("fmpy theta=0").is_err());
}

/// The pages call the defaults the paper's scenario with the observer (its section 4).
#[test]
fn the_closed_loops_start_values_are_the_papers_scenario() {
    let closed_loop = interface("ClosedLoop");
    let start = |name: &str| {
        let variable = closed_loop.variable(name).unwrap();
        variable.start.clone().unwrap()
    };
    let paper = [
        ("plant.a1", 6.0),
        ("plant.a2", 8.0),
        ("plant.b1", 12.0),
        ("plant.b2", 15.0),
        ("plant.f_offset1", 3.0),
        ("plant.f_amplitude1", 0.3),
        ("plant.f_offset2", 2.0),
        ("plant.f_amplitude2", 0.2),
        ("plant.f_frequency", 1.0),
        ("plant.tau_D", 2.0),
        ("plant.tau_a", 2.0 / (2.0 + 2.0)),
        ("plant.N0", 2.0),
        ("controller.a1", 6.0),
        ("controller.a2", 8.0),
        ("controller.b1", 12.0),
        ("controller.b2", 15.0),
        ("controller.c", 2.5),
        ("controller.k_f", 0.25),
        ("controller.k1", 1200.0),
        ("controller.k2", 250.0),
        ("controller.r_amplitude", 1.0),
        ("controller.r_frequency", 1.0),
        ("controller.r_phase", 0.0),
        ("controller.x_hat_start", 0.0),
        ("fixed_step", 1e-3),
    ];
    for (name, value) in paper {
        assert_eq!(start(name).parse::<f64>().unwrap(), value, "{name}");
    }
    let items = |name: &str| {
        &closed_loop.items[closed_loop
            .variable(name)
            .unwrap()
            .declared_type
            .as_ref()
            .unwrap()]
    };
    for (name, item) in [
        ("plant.switching_law", "periodic"),
        ("controller.reaching_law", "sign"),
        ("controller.observer_init", "zero"),
        ("controller.observer_mode", "single"),
    ] {
        let value = &items(name).iter().find(|(i, _)| i == item).unwrap().1;
        assert_eq!(&start(name), value, "{name}");
    }
    assert_eq!(start("controller.use_observer"), "true");
    assert_eq!(start("controller.internal_reference"), "true");
    assert_eq!(start("plant.mode_in"), "1");
}

#[test]
fn capabilities_and_log_categories_come_from_the_description() {
    let fmi2 = &description("SmcDoController");
    let fmi3 = fmi_description::fmi3_description(fmi2).unwrap();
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
    assert_eq!(column(&page(fmi2), "log-categories", 0), categories);
}

#[test]
fn text_from_the_description_is_escaped() {
    let fmi2 = &description("SwitchedManipulator");
    let hostile = fmi2.replacen(
        "description=\"Joint angle\"",
        "description=\"&lt;script&gt;x&lt;/script&gt; &amp; &quot;\"",
        1,
    );
    assert_ne!(&hostile, fmi2);
    let page = page(&hostile);
    assert!(!page.contains("<script>"));
    assert!(page.contains("&lt;script&gt;x&lt;/script&gt; &amp; &quot;"));
}
