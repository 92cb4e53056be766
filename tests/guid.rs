//! The GUID is a function of the interface: the committed descriptions carry the right one,
//! the binary answers to it, and any change of the description changes it.

#[path = "../src/interface_guid.rs"]
mod interface_guid;

use interface_guid::{interface_guid, stated_guid};

fn description(model: &str) -> String {
    let path = format!(
        "{}/modelDescription/{model}.xml",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn committed_descriptions_carry_their_derived_guid_and_the_binary_answers_to_it() {
    for model in smc_fmu::models::MODELS {
        let xml = description(model.identifier);
        let derived = interface_guid(&xml).unwrap();
        assert_eq!(stated_guid(&xml), Some(derived.as_str()));
        assert_eq!(model.guid, derived);
    }
}

#[test]
fn any_change_of_the_interface_changes_the_guid() {
    let xml = description("SmcDoController");
    let original = interface_guid(&xml).unwrap();
    let changes = [
        // a start value
        xml.replacen("start=\"2.5\"", "start=\"2.6\"", 1),
        // a variable's causality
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
