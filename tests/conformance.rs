//! The FMI layer's conformance suite (`fmi-conformance`) on this crate's binary and its three
//! models: every hostile, C-ABI, fuzz, allocation, thread and log-line group, through both
//! standards. What the descriptions cannot say is in `src/models/*.facts.toml`.

fmi_conformance::conformance_tests!(fmi_conformance::Subject::of_crate(
    env!("CARGO_MANIFEST_DIR").as_ref()
)
.expect("the crate's binary and descriptions"));
