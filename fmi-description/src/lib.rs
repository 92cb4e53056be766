//! The model descriptions of the FMUs, and what is derived from them: the one parser of a
//! description ([`parse`], FMI 2.0 and 3.0, into [`Description`]) and of a composition's
//! topology ([`Topology`]), which the build script's bindings, the FMI 3.0 derivation, the
//! composition, the documentation and the conformance host all read through.
//!
//! The GUID of an FMI 2.0 description and the instantiation token of an FMI 3.0 one are
//! derived from the description's own text, so that any change of the interface (a variable,
//! a unit, a start value, a description) changes them and an importer holding an old
//! archive's description is refused by the new binary.
//!
//! The committed FMI 2.0 descriptions are the one source of the interface: the FMI 3.0
//! description of each model is derived from its FMI 2.0 one by [`fmi3_description`], and a
//! crate's build script generates the models' Rust bindings with [`bindings`].

pub mod bindings;
mod fmi3;
mod identity;
mod layout;
pub mod model;
mod parse;
mod topology;
mod write;

pub use fmi3::fmi3_description;
pub use identity::{instantiation_token, interface_guid, stated_guid, stated_token, without_guid};
pub use layout::{module_name, Layout};
pub use model::{Causality, Description, FmiVersion, Kind, Variability, Variable};
pub use parse::parse;
pub use topology::Topology;
pub use write::{escape, write};
