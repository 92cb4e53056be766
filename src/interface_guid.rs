//! The GUID of a model description is derived from the description itself, so that any change
//! of the interface (a variable, a unit, a start value, a description) changes the GUID and an
//! importer holding an old archive's GUID is refused by the new binary.
//!
//! This file is shared by `build.rs` (which refuses to build with a stale GUID) and the tests.

use sha2::{Digest, Sha256};

/// The text with the value of the root element's `guid` attribute removed.
pub fn without_guid(xml: &str) -> Option<String> {
    let start = xml.find("guid=\"")? + "guid=\"".len();
    let end = start + xml[start..].find('"')?;
    Some(format!("{}{}", &xml[..start], &xml[end..]))
}

/// The GUID the model description must carry: the first 128 bits of the SHA-256 of the
/// description with its GUID blanked, written in the usual 8-4-4-4-12 braced form.
pub fn interface_guid(xml: &str) -> Option<String> {
    let digest = Sha256::digest(without_guid(xml)?.as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    Some(format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    ))
}

/// The GUID the description currently states.
pub fn stated_guid(xml: &str) -> Option<&str> {
    let start = xml.find("guid=\"")? + "guid=\"".len();
    let end = start + xml[start..].find('"')?;
    Some(&xml[start..end])
}
