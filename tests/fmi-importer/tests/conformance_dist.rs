//! The FMI layer's conformance suite on the packaged archives of `dist/` (FMI 2.0) and
//! `dist/fmi3/` (FMI 3.0): the release binary they carry, and their own descriptions. The
//! facts come from the source, beside each model's glue.

use fmi_conformance::Subject;
use fmi_description::Layout;
use std::path::{Path, PathBuf};

fn subject() -> Subject {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let layout = Layout::of_crate(&root).expect("the workspace's crate");
    let dist = root.join("dist");
    let pairs: Vec<(PathBuf, PathBuf)> = layout
        .models()
        .expect("its models")
        .iter()
        .map(|model| {
            let file = format!("{model}.fmu");
            (dist.join(&file), dist.join("fmi3").join(&file))
        })
        .collect();
    for (fmi2, _) in &pairs {
        assert!(
            fmi2.is_file(),
            "{} is missing: run `cargo run --release -p fmu-package` first",
            fmi2.display()
        );
    }
    Subject::of_archives(&pairs, Some(&layout)).expect("the archives")
}

fmi_conformance::conformance_tests!(subject());
