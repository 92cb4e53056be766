//! The FMI layer's conformance suite on the example model's archives, the first-order lag
//! that `scripts/test.sh` packages into `target/examples/` with
//! `cargo run --release -p fmu-package -- --crate fmi-cosim/tests/first-order-lag --out
//! target/examples --platform linux64`.

use fmi_conformance::Subject;
use fmi_description::Layout;
use std::path::Path;

fn subject() -> Subject {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let layout = Layout::of_crate(&root.join("fmi-cosim/tests/first-order-lag"))
        .expect("the example's crate");
    let examples = root.join("target/examples");
    let fmi2 = examples.join("FirstOrderLag.fmu");
    assert!(
        fmi2.is_file(),
        "{} is missing: package the example first (see this file's comment)",
        fmi2.display()
    );
    let pair = (fmi2, examples.join("fmi3/FirstOrderLag.fmu"));
    Subject::of_archives(&[pair], Some(&layout)).expect("the archives")
}

fmi_conformance::conformance_tests!(subject());
