//! The FMI layer's conformance suite on the first-order lag: the same groups as any model's,
//! on a model the layer was not written for.

fmi_conformance::conformance_tests!(fmi_conformance::Subject::of_crate(
    env!("CARGO_MANIFEST_DIR").as_ref()
)
.expect("the lag's binary and description"));
