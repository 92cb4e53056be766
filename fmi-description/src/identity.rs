//! The identity of a description: the GUID of an FMI 2.0 one and the instantiation token of
//! an FMI 3.0 one, each derived from the description's own text, so that any change of the
//! interface (a variable, a unit, a start value, a description) changes them and an importer
//! holding an old archive's description is refused by the new binary.

use sha2::{Digest, Sha256};

/// The byte range of the value of the first `name="..."` in `xml`.
fn value_range(xml: &str, name: &str) -> Option<std::ops::Range<usize>> {
    let opening = format!("{name}=\"");
    let start = xml.find(&opening)? + opening.len();
    let end = start + xml[start..].find('"')?;
    Some(start..end)
}

fn without_value(xml: &str, name: &str) -> Option<String> {
    let range = value_range(xml, name)?;
    Some(format!("{}{}", &xml[..range.start], &xml[range.end..]))
}

/// The first 128 bits of the SHA-256 of `text`, in the braced 8-4-4-4-12 form of a GUID.
fn braced_digest(text: &str) -> String {
    let digest = Sha256::digest(text.as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The text with the value of the root element's `guid` attribute removed.
pub fn without_guid(xml: &str) -> Option<String> {
    without_value(xml, "guid")
}

/// The GUID an FMI 2.0 description must carry: the first 128 bits of the SHA-256 of the
/// description with its GUID blanked, written in the usual 8-4-4-4-12 braced form.
pub fn interface_guid(xml: &str) -> Option<String> {
    Some(braced_digest(&without_guid(xml)?))
}

/// The GUID an FMI 2.0 description currently states.
pub fn stated_guid(xml: &str) -> Option<&str> {
    value_range(xml, "guid").map(|range| &xml[range])
}

/// The instantiation token an FMI 3.0 description must carry, derived as the GUID is: the
/// first 128 bits of the SHA-256 of the description with the value of its
/// `instantiationToken` attribute blanked, in the braced 8-4-4-4-12 form.
pub fn instantiation_token(fmi3_xml: &str) -> Option<String> {
    Some(braced_digest(&without_value(
        fmi3_xml,
        "instantiationToken",
    )?))
}

/// The instantiation token an FMI 3.0 description currently states.
pub fn stated_token(fmi3_xml: &str) -> Option<&str> {
    value_range(fmi3_xml, "instantiationToken").map(|range| &fmi3_xml[range])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_stated_value_is_left_out_of_the_digest() {
        let a = r#"<m guid="{x}" name="a"/>"#;
        let b = r#"<m guid="{y}" name="a"/>"#;
        let c = r#"<m guid="{x}" name="b"/>"#;
        assert_eq!(stated_guid(a), Some("{x}"));
        assert_eq!(without_guid(a).unwrap(), r#"<m guid="" name="a"/>"#);
        assert_eq!(interface_guid(a), interface_guid(b));
        assert_ne!(interface_guid(a), interface_guid(c));
        assert_eq!(interface_guid("<m/>"), None);
    }

    #[test]
    fn the_digest_is_the_first_half_of_the_sha256_in_guid_form() {
        let token = instantiation_token(r#"instantiationToken="""#).unwrap();
        let expected = Sha256::digest(br#"instantiationToken="""#);
        let hex: String = expected[..16].iter().map(|b| format!("{b:02x}")).collect();
        assert_eq!(token.len(), 38);
        assert_eq!(token.replace(['{', '}', '-'], ""), hex);
        assert_eq!(
            token.match_indices('-').map(|(i, _)| i).collect::<Vec<_>>(),
            [9, 14, 19, 24]
        );
        assert_eq!(
            stated_token(r#"<m instantiationToken="{t}"/>"#),
            Some("{t}")
        );
    }
}
