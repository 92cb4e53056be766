//! The GUID is a function of the interface: the committed descriptions carry the right one,
//! the binary answers to it and to the FMI 3.0 token derived beside it, and any change of the
//! description changes it.

mod subject;

use fmi_conformance::Standard;
use fmi_description::{interface_guid, stated_guid};

fn description(model: &str) -> String {
    let path = format!(
        "{}/modelDescription/{model}.xml",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn committed_descriptions_carry_their_derived_guid_and_the_binary_answers_to_it() {
    let host = subject::subject().host();
    for model in &subject::subject().models {
        let xml = description(&model.identifier);
        let derived = interface_guid(&xml).unwrap();
        assert_eq!(stated_guid(&xml), Some(derived.as_str()));
        assert_eq!(model.guid(), derived);
        for standard in Standard::BOTH {
            let token = model.token(standard);
            let instance = host.instantiate_raw(standard, Some("guid"), token, false);
            assert!(
                !instance.is_null(),
                "{} through {standard:?}",
                model.identifier
            );
            host.free_raw(standard, instance);
        }
    }
}

#[test]
fn every_description_declares_the_categories_the_fmi_layer_logs_under() {
    let logged: Vec<&str> = fmi_cosim::Category::ALL.iter().map(|c| c.name()).collect();
    for model in &subject::subject().models {
        let declared: Vec<&str> = model
            .fmi2
            .log_categories
            .iter()
            .map(|c| c.name.as_str())
            .collect();
        assert_eq!(declared, logged, "{}", model.identifier);
    }
}

#[test]
fn any_change_of_the_interface_changes_the_guid() {
    let xml = description("SmcDoController");
    let original = interface_guid(&xml).unwrap();
    let changes = [
        // a start value
        xml.replacen("start=\"2.5\"", "start=\"2.6\"", 1),
        // a variable's variability
        xml.replacen("variability=\"tunable\"", "variability=\"fixed\"", 1),
        // a new variable
        xml.replacen(
            "</ModelVariables>",
            "<ScalarVariable name=\"extra\" valueReference=\"99\" causality=\"parameter\" \
             variability=\"fixed\" initial=\"exact\"><Real start=\"0\"/></ScalarVariable>\n\
             </ModelVariables>",
            1,
        ),
        // a unit
        xml.replacen("unit=\"N.m\"/>", "unit=\"rad\"/>", 1),
    ];
    for changed in changes {
        assert_ne!(changed, xml, "the edit must apply");
        assert_ne!(interface_guid(&changed).unwrap(), original);
    }
    // the GUID itself is not part of what it hashes
    let regenerated = xml.replace(stated_guid(&xml).unwrap(), "{anything}");
    assert_eq!(interface_guid(&regenerated).unwrap(), original);
}
