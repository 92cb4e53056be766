//! The FMI 3.0 descriptions derived from the committed FMI 2.0 ones describe the same
//! interface: each is checked against its source, fact by fact.

use fmi_description::{
    fmi3_description, instantiation_token, interface_guid, stated_guid, stated_token,
};
use roxmltree::{Document, Node};
use std::path::PathBuf;

const MODELS: [&str; 3] = ["SwitchedManipulator", "SmcDoController", "ClosedLoop"];

fn committed(model: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription")
        .join(format!("{model}.xml"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn fmi2_variables<'a, 'i>(doc: &'a Document<'i>) -> Vec<Node<'a, 'i>> {
    doc.descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .collect()
}

fn fmi3_variables<'a, 'i>(doc: &'a Document<'i>) -> Vec<Node<'a, 'i>> {
    doc.descendants()
        .find(|n| n.has_tag_name("ModelVariables"))
        .unwrap()
        .children()
        .filter(Node::is_element)
        .collect()
}

fn fmi3_type(fmi2: &str) -> &'static str {
    match fmi2 {
        "Real" => "Float64",
        "Integer" => "Int32",
        "Boolean" => "Boolean",
        "Enumeration" => "Enumeration",
        other => panic!("no FMI 3.0 type for {other}"),
    }
}

/// (attribute name, value) of a node, sorted, for comparing attribute sets.
fn attributes(node: Node) -> Vec<(String, String)> {
    let mut found: Vec<_> = node
        .attributes()
        .map(|a| (a.name().to_owned(), a.value().to_owned()))
        .collect();
    found.sort();
    found
}

#[test]
fn every_variable_appears_once_with_its_type_value_reference_and_attributes() {
    for model in MODELS {
        let fmi2_text = committed(model);
        let fmi3_text = fmi3_description(&fmi2_text).unwrap();
        let fmi2 = Document::parse(&fmi2_text).unwrap();
        let fmi3 = Document::parse(&fmi3_text).unwrap();
        let derived = fmi3_variables(&fmi3);
        let sources = fmi2_variables(&fmi2);
        assert_eq!(derived.len(), sources.len(), "{model}");
        for scalar in sources {
            let name = scalar.attribute("name").unwrap();
            let matching: Vec<_> = derived
                .iter()
                .filter(|v| v.attribute("name") == Some(name))
                .collect();
            assert_eq!(matching.len(), 1, "{model}: {name}");
            let variable = matching[0];
            let typed = scalar.children().find(Node::is_element).unwrap();
            assert_eq!(
                variable.tag_name().name(),
                fmi3_type(typed.tag_name().name()),
                "{model}: {name}"
            );
            // the ScalarVariable's attributes and its type element's, on one element, with
            // a Real's unit as the Float64Type of that name
            // and `derivative` naming the state by its value reference, not its 1-based index
            let mut expected = attributes(scalar);
            let own_unit = typed.has_tag_name("Real") && typed.attribute("declaredType").is_none();
            let value_reference_of = |index: &str| {
                let index: usize = index.parse().unwrap();
                let state = fmi2_variables(&fmi2)[index - 1];
                state.attribute("valueReference").unwrap().to_owned()
            };
            expected.extend(attributes(typed).into_iter().map(|(key, value)| {
                if own_unit && key == "unit" {
                    ("declaredType".to_owned(), value)
                } else if key == "derivative" {
                    (key, value_reference_of(&value))
                } else {
                    (key, value)
                }
            }));
            expected.sort();
            assert_eq!(attributes(*variable), expected, "{model}: {name}");
            if let (true, Some(unit)) = (own_unit, typed.attribute("unit")) {
                let declared = fmi3
                    .descendants()
                    .find(|n| n.has_tag_name("Float64Type") && n.attribute("name") == Some(unit))
                    .unwrap_or_else(|| panic!("{model}: no Float64Type {unit}"));
                assert_eq!(declared.attribute("unit"), Some(unit));
            }
            if scalar.attribute("causality") == Some("independent") {
                assert_eq!(variable.tag_name().name(), "Float64");
                assert_eq!(variable.attribute("start"), None);
            }
        }
    }
}

#[test]
fn every_unknown_and_dependency_index_becomes_the_value_reference_of_that_variable() {
    for model in MODELS {
        let fmi2_text = committed(model);
        let fmi3_text = fmi3_description(&fmi2_text).unwrap();
        let fmi2 = Document::parse(&fmi2_text).unwrap();
        let fmi3 = Document::parse(&fmi3_text).unwrap();
        let sources = fmi2_variables(&fmi2);
        let reference_of = |index: &str| {
            let index: usize = index.parse().unwrap();
            sources[index - 1].attribute("valueReference").unwrap()
        };
        for (fmi2_list, fmi3_element) in
            [("Outputs", "Output"), ("InitialUnknowns", "InitialUnknown")]
        {
            let unknowns: Vec<Node> = fmi2
                .descendants()
                .filter(|n| n.has_tag_name(fmi2_list))
                .flat_map(|n| n.children().filter(|c| c.has_tag_name("Unknown")))
                .collect();
            let derived: Vec<Node> = fmi3
                .descendants()
                .filter(|n| n.has_tag_name(fmi3_element))
                .collect();
            assert!(!unknowns.is_empty(), "{model}: no {fmi2_list}");
            assert_eq!(unknowns.len(), derived.len(), "{model}: {fmi2_list}");
            for (unknown, element) in unknowns.iter().zip(&derived) {
                let index = unknown.attribute("index").unwrap();
                assert_eq!(
                    element.attribute("valueReference"),
                    Some(reference_of(index)),
                    "{model}: {fmi2_list} {index}"
                );
                let mapped = unknown.attribute("dependencies").map(|list| {
                    list.split_whitespace()
                        .map(reference_of)
                        .collect::<Vec<_>>()
                        .join(" ")
                });
                assert_eq!(
                    element.attribute("dependencies").map(str::to_owned),
                    mapped,
                    "{model}: {fmi2_list} {index}"
                );
                assert_eq!(
                    element.attribute("dependenciesKind"),
                    unknown.attribute("dependenciesKind"),
                    "{model}: {fmi2_list} {index}"
                );
            }
        }
    }
}

#[test]
fn the_stated_token_is_the_derived_one_and_the_derivation_is_deterministic() {
    for model in MODELS {
        let fmi2 = committed(model);
        assert_eq!(
            stated_guid(&fmi2),
            interface_guid(&fmi2).as_deref(),
            "{model}"
        );
        let first = fmi3_description(&fmi2).unwrap();
        let second = fmi3_description(&fmi2).unwrap();
        assert_eq!(first.as_bytes(), second.as_bytes(), "{model}");
        let token = stated_token(&first).unwrap();
        assert_eq!(
            Some(token.to_owned()),
            instantiation_token(&first),
            "{model}"
        );
        assert_ne!(Some(token), stated_guid(&fmi2), "{model}");
    }
}

#[test]
fn the_token_follows_the_interface_but_not_the_fmi2_guid() {
    let fmi2 = committed("SwitchedManipulator");
    let token = |text: &str| {
        stated_token(&fmi3_description(text).unwrap())
            .unwrap()
            .to_owned()
    };
    let other_guid = fmi2.replacen(stated_guid(&fmi2).unwrap(), "{other}", 1);
    assert_eq!(token(&fmi2), token(&other_guid));
    let other_start = fmi2.replacen("start=\"0.3\"", "start=\"0.4\"", 1);
    assert_ne!(other_start, fmi2);
    assert_ne!(token(&fmi2), token(&other_start));
}

#[test]
fn the_root_and_co_simulation_carry_over_under_fmi3_names() {
    for model in MODELS {
        let fmi2_text = committed(model);
        let fmi3_text = fmi3_description(&fmi2_text).unwrap();
        let fmi2 = Document::parse(&fmi2_text).unwrap();
        let fmi3 = Document::parse(&fmi3_text).unwrap();
        let (root2, root3) = (fmi2.root_element(), fmi3.root_element());
        assert_eq!(root3.attribute("fmiVersion"), Some("3.0"));
        assert_eq!(root3.attribute("guid"), None);
        assert_eq!(root3.attribute("numberOfEventIndicators"), None);
        for name in [
            "modelName",
            "description",
            "author",
            "version",
            "generationTool",
            "variableNamingConvention",
        ] {
            assert_eq!(
                root3.attribute(name),
                root2.attribute(name),
                "{model}: {name}"
            );
        }
        let cs2 = fmi2
            .descendants()
            .find(|n| n.has_tag_name("CoSimulation"))
            .unwrap();
        let cs3 = fmi3
            .descendants()
            .find(|n| n.has_tag_name("CoSimulation"))
            .unwrap();
        for (fmi3_name, fmi2_name) in [
            ("modelIdentifier", "modelIdentifier"),
            ("needsExecutionTool", "needsExecutionTool"),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                "canBeInstantiatedOnlyOncePerProcess",
            ),
            ("canGetAndSetFMUState", "canGetAndSetFMUstate"),
            ("canSerializeFMUState", "canSerializeFMUstate"),
            (
                "providesDirectionalDerivatives",
                "providesDirectionalDerivative",
            ),
            (
                "canHandleVariableCommunicationStepSize",
                "canHandleVariableCommunicationStepSize",
            ),
            ("maxOutputDerivativeOrder", "maxOutputDerivativeOrder"),
        ] {
            assert_eq!(
                cs3.attribute(fmi3_name),
                cs2.attribute(fmi2_name),
                "{model}: {fmi3_name}"
            );
        }
        for fmi2_only in [
            "canInterpolateInputs",
            "canRunAsynchronuously",
            "canNotUseMemoryManagementFunctions",
        ] {
            assert_eq!(cs3.attribute(fmi2_only), None, "{model}: {fmi2_only}");
        }
        for fmi3_only in [
            "providesAdjointDerivatives",
            "hasEventMode",
            "mightReturnEarlyFromDoStep",
            "canReturnEarlyAfterIntermediateUpdate",
            "providesIntermediateUpdate",
        ] {
            assert_eq!(
                cs3.attribute(fmi3_only),
                Some("false"),
                "{model}: {fmi3_only}"
            );
        }
        for name in ["UnitDefinitions", "LogCategories", "DefaultExperiment"] {
            let children = |doc: &'_ Document| {
                doc.descendants().find(|n| n.has_tag_name(name)).map(|n| {
                    n.descendants()
                        .filter(Node::is_element)
                        .map(|e| (e.tag_name().name().to_owned(), attributes(e)))
                        .collect::<Vec<_>>()
                })
            };
            assert_eq!(children(&fmi3), children(&fmi2), "{model}: {name}");
        }
        assert!(!fmi3_text.contains("<!-- index"), "{model}");
        assert!(
            fmi3_text.contains("from the FMI 2.0 description"),
            "{model}"
        );
    }
}

#[test]
fn enumeration_types_keep_their_items() {
    for model in MODELS {
        let fmi2_text = committed(model);
        let fmi3_text = fmi3_description(&fmi2_text).unwrap();
        let fmi2 = Document::parse(&fmi2_text).unwrap();
        let fmi3 = Document::parse(&fmi3_text).unwrap();
        let simple_types: Vec<Node> = fmi2
            .descendants()
            .filter(|n| n.has_tag_name("SimpleType"))
            .collect();
        // the types the FMI 2.0 description declares, apart from those of the units
        let derived: Vec<Node> = fmi3
            .descendants()
            .find(|n| n.has_tag_name("TypeDefinitions"))
            .map(|n| {
                n.children()
                    .filter(Node::is_element)
                    .filter(|t| t.attribute("name") != t.attribute("unit"))
                    .collect()
            })
            .unwrap_or_default();
        assert_eq!(simple_types.len(), derived.len(), "{model}");
        for (simple, fmi3_type) in simple_types.iter().zip(&derived) {
            let kind = simple.children().find(Node::is_element).unwrap();
            let expected = match kind.tag_name().name() {
                "Enumeration" => "EnumerationType",
                "Real" => "Float64Type",
                other => panic!("{model}: a {other} type"),
            };
            assert_eq!(fmi3_type.tag_name().name(), expected);
            assert_eq!(fmi3_type.attribute("name"), simple.attribute("name"));
            let items = |node: Node| -> Vec<_> {
                node.children()
                    .filter(|n| n.has_tag_name("Item"))
                    .map(attributes)
                    .collect()
            };
            assert_eq!(items(*fmi3_type), items(kind), "{model}");
        }
    }
}

/// A minimal FMI 2.0 description with the ModelStructure `structure`.
fn minimal(variables: &str, structure: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{{g}}">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="10" causality="independent"><Real/></ScalarVariable>
    <ScalarVariable name="x" valueReference="20" causality="input"><Real start="0"/></ScalarVariable>
    {variables}
  </ModelVariables>
  <ModelStructure>{structure}</ModelStructure>
</fmiModelDescription>
"#
    )
}

#[test]
fn an_absent_dependencies_attribute_stays_absent_and_an_empty_one_empty() {
    let variables = r#"<ScalarVariable name="y" valueReference="30" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="z" valueReference="40" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="w" valueReference="50" causality="output"><Real/></ScalarVariable>"#;
    let structure = r#"<Outputs><Unknown index="3"/><Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies="2" dependenciesKind="constant"/></Outputs>"#;
    let fmi3 = fmi3_description(&minimal(variables, structure)).unwrap();
    let doc = Document::parse(&fmi3).unwrap();
    let outputs: Vec<Vec<(String, String)>> = doc
        .descendants()
        .filter(|n| n.has_tag_name("Output"))
        .map(attributes)
        .collect();
    let pairs = |list: &[(&str, &str)]| -> Vec<(String, String)> {
        list.iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect()
    };
    assert_eq!(
        outputs,
        [
            pairs(&[("valueReference", "30")]),
            pairs(&[("dependencies", ""), ("valueReference", "40")]),
            pairs(&[
                ("dependencies", "20"),
                ("dependenciesKind", "constant"),
                ("valueReference", "50")
            ]),
        ]
    );
}

#[test]
fn what_fmi3_cannot_say_the_same_way_is_refused() {
    let shared = r#"<ScalarVariable name="n" valueReference="20" causality="parameter" variability="fixed"><Integer start="1"/></ScalarVariable>"#;
    let error = fmi3_description(&minimal(shared, "")).unwrap_err();
    assert!(error.contains("value reference 20"), "{error}");
    let text = r#"<ScalarVariable name="s" valueReference="30" causality="parameter" variability="fixed"><String start="a"/></ScalarVariable>"#;
    assert!(fmi3_description(&minimal(text, "")).is_err());
    let unknown_attribute = minimal("", "").replace("<Real/>", r#"<Real vendorThing="1"/>"#);
    assert!(fmi3_description(&unknown_attribute)
        .unwrap_err()
        .contains("vendorThing"));
    let out_of_range = minimal(
        "",
        r#"<InitialUnknowns><Unknown index="9"/></InitialUnknowns>"#,
    );
    assert!(fmi3_description(&out_of_range)
        .unwrap_err()
        .contains("index 9"));
}

#[test]
fn a_derivative_index_becomes_a_value_reference() {
    let variables = r#"<ScalarVariable name="der(x)" valueReference="30" causality="local"><Real derivative="2"/></ScalarVariable>"#;
    let fmi3 = fmi3_description(&minimal(variables, "")).unwrap();
    let doc = Document::parse(&fmi3).unwrap();
    let derivative = doc
        .descendants()
        .find(|n| n.attribute("name") == Some("der(x)"))
        .unwrap();
    assert_eq!(derivative.attribute("derivative"), Some("20"));
}
