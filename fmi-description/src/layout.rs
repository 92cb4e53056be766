//! Where a crate of FMUs keeps what makes its models: read from its `Cargo.toml`, so that the
//! build script, the packager and the conformance host find the same files.
//!
//! ```toml
//! [package.metadata.fmu]
//! descriptions = "modelDescription"  # <Model>.xml, and <Model>.toml for a composition
//! glue = "src/models"                # <model_in_snake_case>.rs, and its .facts.toml
//! pages = "docs/models"              # <Model>.html, and the optional <Model>.use.html
//! reference = "..."                  # the work the models implement, cited on each page
//! ```
//!
//! Every key is optional; the values above but `reference` are the defaults.

use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A crate of FMUs: its package, its library and its models' files.
#[derive(Clone, Debug)]
pub struct Layout {
    pub root: PathBuf,
    pub package: String,
    pub version: String,
    /// The library's name, as its binary is named (`libsmc_fmu.so` for `smc_fmu`).
    pub library: String,
    pub descriptions: PathBuf,
    pub glue: PathBuf,
    pub pages: PathBuf,
    pub reference: Option<String>,
}

#[derive(Deserialize)]
struct Manifest {
    package: Package,
    lib: Option<Library>,
}

#[derive(Deserialize)]
struct Package {
    name: String,
    version: String,
    metadata: Option<Metadata>,
}

#[derive(Deserialize)]
struct Library {
    name: Option<String>,
}

#[derive(Deserialize)]
struct Metadata {
    fmu: Option<Settings>,
}

#[derive(Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct Settings {
    descriptions: Option<PathBuf>,
    glue: Option<PathBuf>,
    pages: Option<PathBuf>,
    reference: Option<String>,
}

impl Layout {
    /// The layout of the crate whose `Cargo.toml` is in `root`.
    pub fn of_crate(root: &Path) -> Result<Layout, String> {
        let path = root.join("Cargo.toml");
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let manifest: Manifest =
            toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        let settings = manifest
            .package
            .metadata
            .and_then(|m| m.fmu)
            .unwrap_or_default();
        let library = manifest
            .lib
            .and_then(|l| l.name)
            .unwrap_or_else(|| manifest.package.name.replace('-', "_"));
        let within = |path: Option<PathBuf>, default: &str| {
            root.join(path.unwrap_or_else(|| PathBuf::from(default)))
        };
        Ok(Layout {
            root: root.to_path_buf(),
            package: manifest.package.name,
            version: manifest.package.version,
            library,
            descriptions: within(settings.descriptions, "modelDescription"),
            glue: within(settings.glue, "src/models"),
            pages: within(settings.pages, "docs/models"),
            reference: settings.reference,
        })
    }

    /// The models: every description in [`Layout::descriptions`], in name order.
    pub fn models(&self) -> Result<Vec<String>, String> {
        let directory = &self.descriptions;
        let mut models: Vec<String> = std::fs::read_dir(directory)
            .map_err(|e| format!("{}: {e}", directory.display()))?
            .filter_map(|entry| entry.ok().map(|e| e.path()))
            .filter(|path| path.extension().is_some_and(|ext| ext == "xml"))
            .filter_map(|path| path.file_stem()?.to_str().map(str::to_owned))
            .collect();
        models.sort();
        if models.is_empty() {
            return Err(format!("{}: no model descriptions", directory.display()));
        }
        Ok(models)
    }

    pub fn description(&self, model: &str) -> PathBuf {
        self.descriptions.join(format!("{model}.xml"))
    }

    /// The model's glue, `<glue>/<model_in_snake_case>.rs`.
    pub fn glue_file(&self, model: &str) -> PathBuf {
        self.glue.join(format!("{}.rs", module_name(model)))
    }

    /// What the model's conformance tests need that its description cannot say, beside its
    /// glue: `<glue>/<model_in_snake_case>.facts.toml`.
    pub fn facts_file(&self, model: &str) -> PathBuf {
        self.glue.join(format!("{}.facts.toml", module_name(model)))
    }

    /// One of the model's hand-written pages: `<pages>/<Model>.<extension>`.
    pub fn page(&self, model: &str, extension: &str) -> PathBuf {
        self.pages.join(format!("{model}.{extension}"))
    }
}

/// `SwitchedManipulator` -> `switched_manipulator`, the glue module of a model.
pub fn module_name(model: &str) -> String {
    let mut name = String::new();
    for (i, c) in model.chars().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            name.push('_');
        }
        name.push(c.to_ascii_lowercase());
    }
    name
}
