//! What the suite runs on: one exported binary and the models it exports, each with its FMI
//! 2.0 and FMI 3.0 descriptions and its facts. From a crate (the binary its tests built, the
//! descriptions in its source) or from archives (the binary and descriptions they carry).

use crate::binary::Binary;
use crate::facts::Facts;
use crate::host::Host;
use crate::model::Model;
use fmi_description::{Description, Layout};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A binary and its models.
pub struct Subject {
    pub binary: Arc<Binary>,
    pub models: Vec<Model>,
}

/// The binary `cargo test` built for the crate whose tests are running: the test executable
/// lives in `target/<profile>/deps`, and the library in that folder or its parent.
fn built_library(library: &str) -> Result<PathBuf, String> {
    let executable = std::env::current_exe().map_err(|e| e.to_string())?;
    let deps = executable
        .parent()
        .ok_or("no folder of the test executable")?;
    let file = format!(
        "{}{library}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    [deps.join(&file), deps.join("..").join(&file)]
        .into_iter()
        .find(|path| path.is_file())
        .ok_or_else(|| {
            format!(
                "{file} is not beside {}: the crate's [lib] needs crate-type \"cdylib\"",
                executable.display()
            )
        })
}

impl Subject {
    /// The crate at `root`: the binary its tests built, its models' descriptions (the FMI 3.0
    /// ones derived as the packager derives them) and their facts beside their glue.
    pub fn of_crate(root: &Path) -> Result<Subject, String> {
        let layout = Layout::of_crate(root)?;
        let binary = Binary::load(&built_library(&layout.library)?)?;
        let mut models = Vec::new();
        for model in layout.models()? {
            let path = layout.description(&model);
            let shown = |e: String| format!("{}: {e}", path.display());
            let fmi2_xml = std::fs::read_to_string(&path).map_err(|e| shown(e.to_string()))?;
            let fmi3_xml = fmi_description::fmi3_description(&fmi2_xml).map_err(shown)?;
            models.push(Model::new(
                fmi_description::parse(&fmi2_xml).map_err(shown)?,
                fmi_description::parse(&fmi3_xml).map_err(shown)?,
                Facts::read(&layout.facts_file(&model))?,
            )?);
        }
        Ok(Subject {
            binary: Arc::new(binary),
            models,
        })
    }

    /// The models of the archive pairs `(FMI 2.0 archive, FMI 3.0 archive)`, whose binaries
    /// for this platform must be one and the same; the facts are read from `layout`, where
    /// there is one.
    pub fn of_archives(
        pairs: &[(PathBuf, PathBuf)],
        layout: Option<&Layout>,
    ) -> Result<Subject, String> {
        let mut binary: Option<Vec<u8>> = None;
        let mut models = Vec::new();
        for (fmi2_archive, fmi3_archive) in pairs {
            let (fmi2, fmi2_binary) = unpack(fmi2_archive, "linux64")?;
            let (fmi3, fmi3_binary) = unpack(fmi3_archive, "x86_64-linux")?;
            for bytes in [fmi2_binary, fmi3_binary] {
                match &binary {
                    None => binary = Some(bytes),
                    Some(first) if *first == bytes => {}
                    Some(_) => {
                        return Err(format!(
                            "{} and {} carry different binaries; a subject is one binary",
                            fmi2_archive.display(),
                            fmi3_archive.display()
                        ))
                    }
                }
            }
            let facts = match layout {
                Some(layout) => {
                    Facts::read(&layout.facts_file(&fmi2.co_simulation.model_identifier))?
                }
                None => Facts::default(),
            };
            models.push(Model::new(fmi2, fmi3, facts)?);
        }
        let bytes = binary.ok_or("no archives")?;
        // a folder of its own: a binary that is loaded must not be overwritten
        let scratch = std::env::temp_dir().join(format!(
            "fmi-conformance-{}-{:x}",
            std::process::id(),
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_nanos())
                .unwrap_or_default()
        ));
        std::fs::create_dir_all(&scratch).map_err(|e| format!("{}: {e}", scratch.display()))?;
        let path = scratch.join(format!("library{}", std::env::consts::DLL_SUFFIX));
        let loaded = std::fs::write(&path, bytes)
            .map_err(|e| format!("{}: {e}", path.display()))
            .and_then(|()| Binary::load(&path));
        // a loaded library stays mapped when its file goes
        let _ = std::fs::remove_dir_all(&scratch);
        Ok(Subject {
            binary: Arc::new(loaded?),
            models,
        })
    }

    /// A host of this subject's binary, with a log of its own.
    pub fn host(&self) -> Host {
        Host::new(self.binary.clone())
    }

    pub fn model(&self, identifier: &str) -> &Model {
        self.models
            .iter()
            .find(|m| m.identifier == identifier)
            .unwrap_or_else(|| panic!("the subject has no model {identifier}"))
    }
}

/// The description and the binary of this platform in an archive.
fn unpack(archive: &Path, platform: &str) -> Result<(Description, Vec<u8>), String> {
    let shown = |e: &dyn std::fmt::Display| format!("{}: {e}", archive.display());
    let file = std::fs::File::open(archive).map_err(|e| shown(&e))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| shown(&e))?;
    let mut entry = |name: &str| -> Result<Vec<u8>, String> {
        let mut bytes = Vec::new();
        zip.by_name(name)
            .map_err(|e| shown(&format!("{name}: {e}")))?
            .read_to_end(&mut bytes)
            .map_err(|e| shown(&e))?;
        Ok(bytes)
    };
    let xml = String::from_utf8(entry("modelDescription.xml")?).map_err(|e| shown(&e))?;
    let description = fmi_description::parse(&xml).map_err(|e| shown(&e))?;
    let identifier = &description.co_simulation.model_identifier;
    let binary = entry(&format!(
        "binaries/{platform}/{identifier}{}",
        std::env::consts::DLL_SUFFIX
    ))?;
    Ok((description, binary))
}
