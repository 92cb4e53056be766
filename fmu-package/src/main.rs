//! The one writer of a crate's archives (`dist/` for this workspace's own crate):
//!
//! - `fmu-package [--crate DIR] [--out DIR] [--platform NAME ...]` builds the crate's library
//!   in release mode for each platform (default all: `linux64`, `aarch64-linux`, `win64`,
//!   `darwin64`, `wasm32-wasip2`; see
//!   `platforms.rs`) and writes two archives for every model description of the crate (see
//!   `fmi_description::Layout`; default `DIR` is `dist/` of the crate):
//!   - `DIR/<modelIdentifier>.fmu`, FMI 2.0: `modelDescription.xml` (the committed file, byte
//!     for byte) and the library as `binaries/<linux64|win64|darwin64>/<modelIdentifier>.<so|
//!     dll|dylib>` (universal on macOS);
//!   - `DIR/fmi3/<modelIdentifier>.fmu`, FMI 3.0: `modelDescription.xml` derived from the
//!     committed one (`fmi_description::fmi3_description`) and the same library as
//!     `binaries/<x86_64-linux|x86_64-windows>/<modelIdentifier>.<so|dll>` and
//!     `binaries/<x86_64-darwin|aarch64-darwin>/<modelIdentifier>.dylib` (one architecture
//!     each), and the fmi-ls-wasm component as `binaries/wasm32-wasip2/<modelIdentifier>.wasm`
//!     with that layered standard's manifest, `extra/org.modelica.fmi-ls-wasm/manifest.xml`;
//!
//!   each with `documentation/index.html` generated from its own model description and the
//!   model's hand-written pages (see `documentation/`), and for every composition its SSP,
//!   `DIR/<model>.ssp` (see `ssp.rs`). The library exports the functions of both FMI
//!   versions, so that the two archives share one binary.
//! - `fmu-package compose [--crate DIR]` writes the description of each composition (its
//!   topology `<model>.toml`) from those of its components.
//! - `fmu-package ssp [--crate DIR] [--dist DIR] [--out FILE] [--set COMPONENT.NAME=VALUE ...]`
//!   writes the SSP of the crate's composition again from the archives in `--dist` (default
//!   `dist/`), to `FILE` (default `<dist>/<model>.ssp`), with each `--set` start value in the
//!   component's parameter set instead of the topology's defaults.
//!
//! The crate is this workspace's root crate unless `--crate` names another.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

mod composition;
mod documentation;
mod platforms;
mod ssp;

use fmi_description::{Layout, Topology};
use platforms::Platform;

const USAGE: &str = "usage: fmu-package [--crate DIR] [--out DIR] \
                     [--platform linux64|aarch64-linux|win64|darwin64|wasm32-wasip2 ...] | fmu-package compose [--crate DIR] \
                     | fmu-package ssp [--crate DIR] [--dist DIR] [--out FILE] \
                     [--set COMPONENT.NAME=VALUE ...]";

fn main() -> ExitCode {
    match run() {
        Ok(written) => {
            for path in written {
                println!("wrote {}", path.display());
            }
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("fmu-package: {message}");
            ExitCode::FAILURE
        }
    }
}

/// What the command line asks for.
enum Job {
    Package,
    Compose,
    Ssp,
}

fn run() -> Result<Vec<PathBuf>, String> {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .ok_or("no workspace root")?
        .to_path_buf();
    let mut args = std::env::args().skip(1).peekable();
    let job = match args.peek().map(String::as_str) {
        Some("compose") => Job::Compose,
        Some("ssp") => Job::Ssp,
        _ => Job::Package,
    };
    if !matches!(job, Job::Package) {
        args.next();
    }
    let mut crate_root = workspace.clone();
    let (mut out, mut dist) = (None, None);
    let mut platforms = Vec::new();
    let mut settings = Vec::new();
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or(format!("{arg} needs a value; {USAGE}"));
        match (arg.as_str(), &job) {
            ("--help" | "-h", _) => {
                println!("{USAGE}");
                return Ok(Vec::new());
            }
            ("--crate", _) => crate_root = PathBuf::from(value()?),
            ("--out", Job::Package | Job::Ssp) => out = Some(PathBuf::from(value()?)),
            ("--platform", Job::Package) => platforms.push(Platform::from_name(&value()?)?),
            ("--dist", Job::Ssp) => dist = Some(PathBuf::from(value()?)),
            ("--set", Job::Ssp) => settings.push(value()?),
            _ => return Err(format!("unknown argument {arg}; {USAGE}")),
        }
    }
    let layout = Layout::of_crate(&crate_root)?;
    match job {
        Job::Compose => write_compositions(&layout),
        Job::Ssp => {
            let dist = dist.unwrap_or_else(|| layout.root.join("dist"));
            rewrite_ssp(&layout, &dist, out, &settings)
        }
        Job::Package => {
            if platforms.is_empty() {
                platforms = platforms::ALL.to_vec();
            }
            let out = out.unwrap_or_else(|| layout.root.join("dist"));
            package(&layout, &workspace, &platforms, &out)
        }
    }
}

/// Every composition's description, written from its topology.
fn write_compositions(layout: &Layout) -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    for model in layout.models()? {
        if Topology::of(&layout.descriptions, &model).is_none() {
            continue;
        }
        let xml = composition::compose(&layout.descriptions, &model)?;
        let target = layout.description(&model);
        std::fs::write(&target, xml).map_err(|e| format!("{}: {e}", target.display()))?;
        written.push(target);
    }
    Ok(written)
}

/// A library binary and where it goes in an archive: `binaries/<folder>/<id>.<extension>`.
struct Binary {
    folder: &'static str,
    extension: &'static str,
    bytes: Vec<u8>,
}

fn package(
    layout: &Layout,
    workspace: &Path,
    platforms: &[Platform],
    out: &Path,
) -> Result<Vec<PathBuf>, String> {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace.join("target"));
    let read = |path: &Path| std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()));
    let mut fmi2_binaries = Vec::new();
    let mut fmi3_binaries = Vec::new();
    for library in platforms::build(platforms, layout, &target)? {
        let extension = library.platform.extension();
        if let Some(fmi2) = &library.fmi2 {
            fmi2_binaries.push(Binary {
                folder: library.platform.folder(),
                extension,
                bytes: read(fmi2)?,
            });
        }
        for (folder, path) in &library.fmi3 {
            fmi3_binaries.push(Binary {
                folder,
                extension,
                bytes: read(path)?,
            });
        }
    }
    let fmi3_out = out.join("fmi3");
    std::fs::create_dir_all(&fmi3_out).map_err(|e| format!("{}: {e}", fmi3_out.display()))?;
    let mut written = Vec::new();
    for model in layout.models()? {
        let description = layout.description(&model);
        let in_file = |e: String| format!("{}: {e}", description.display());
        let fmi2_xml = std::fs::read_to_string(&description).map_err(|e| in_file(e.to_string()))?;
        let fmi3_xml = fmi_description::fmi3_description(&fmi2_xml).map_err(in_file)?;
        for (directory, xml, binaries) in [
            (out, &fmi2_xml, &fmi2_binaries),
            (fmi3_out.as_path(), &fmi3_xml, &fmi3_binaries),
        ] {
            let page = documentation::ModelPage::from_xml(xml, layout).map_err(in_file)?;
            let archive = directory.join(format!("{}.fmu", page.identifier));
            write_archive(&archive, xml, binaries, &page)?;
            written.push(archive);
        }
    }
    written.extend(write_ssps(layout, out, None, &[])?);
    Ok(written)
}

/// The SSP of every composition, from the FMI 2.0 archives in `dist`; `target` replaces the
/// default path `<dist>/<model>.ssp`, and `settings` (`component.name=value`) the topology's
/// default parameter sets.
fn write_ssps(
    layout: &Layout,
    dist: &Path,
    target: Option<PathBuf>,
    settings: &[String],
) -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    for model in layout.models()? {
        let Some(topology) = Topology::of(&layout.descriptions, &model) else {
            continue;
        };
        let topology = topology?;
        let descriptions = topology
            .components
            .iter()
            .map(|c| {
                let path = layout.description(&c.model);
                let xml = std::fs::read_to_string(&path)
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                fmi_description::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let archives: Vec<PathBuf> = topology
            .components
            .iter()
            .map(|c| dist.join(format!("{}.fmu", c.model)))
            .collect();
        let components: Vec<ssp::Component> = topology
            .components
            .iter()
            .zip(&descriptions)
            .zip(&archives)
            .map(|((c, description), archive)| ssp::Component {
                name: &c.name,
                description,
                archive,
            })
            .collect();
        let parameters = if settings.is_empty() {
            ssp::default_parameters(&topology)
        } else {
            parsed_settings(settings)?
        };
        let path = target
            .clone()
            .unwrap_or_else(|| dist.join(format!("{model}.ssp")));
        ssp::write(&path, &topology, &components, &parameters)?;
        written.push(path);
    }
    Ok(written)
}

fn rewrite_ssp(
    layout: &Layout,
    dist: &Path,
    out: Option<PathBuf>,
    settings: &[String],
) -> Result<Vec<PathBuf>, String> {
    let written = write_ssps(layout, dist, out, settings)?;
    if written.is_empty() {
        return Err(format!(
            "{} has no composition, so no SSP",
            layout.root.display()
        ));
    }
    Ok(written)
}

/// `component.name=value` settings, by component; the value's type is the variable's, which
/// the SSP writer checks.
fn parsed_settings(settings: &[String]) -> Result<ssp::Parameters, String> {
    let mut parameters = ssp::Parameters::new();
    for setting in settings {
        let invalid = || format!("--set {setting}: expected COMPONENT.NAME=VALUE");
        let (target, value) = setting.split_once('=').ok_or_else(invalid)?;
        let (component, name) = target.split_once('.').ok_or_else(invalid)?;
        if component.is_empty() || name.is_empty() || value.is_empty() {
            return Err(invalid());
        }
        parameters
            .entry(component.to_owned())
            .or_default()
            .push((name.to_owned(), toml::Value::String(value.to_owned())));
    }
    Ok(parameters)
}

const WASM_FOLDER: &str = "wasm32-wasip2";
const WASM_MANIFEST_PATH: &str = "extra/org.modelica.fmi-ls-wasm/manifest.xml";
/// The manifest the fmi-ls-wasm draft requires beside its binary, in the form of FMI 3.0's
/// layered-standard manifests (`fmi3LayeredStandardManifest.xsd`), with the names the draft
/// gives; the draft, at the commit `fmi-cosim/wit/README.md` pins, numbers no version, so
/// this is its example's.
const WASM_MANIFEST: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiLayeredStandardManifest
    xmlns:fmi-ls="http://fmi-standard.org/fmi-ls-manifest"
    fmi-ls:fmi-ls-name="org.modelica.fmi-ls-wasm"
    fmi-ls:fmi-ls-version="0.1.0"
    fmi-ls:fmi-ls-description="FMI Layered Standard for WebAssembly"/>
"#;

fn write_archive(
    archive: &Path,
    xml: &str,
    binaries: &[Binary],
    page: &documentation::ModelPage,
) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", archive.display());
    let file = std::fs::File::create(archive).map_err(|e| fail(&e))?;
    let mut zip = ZipWriter::new(file);
    // a fixed timestamp and file order make the archive a function of its inputs alone
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let html = page.html();
    let mut entries: Vec<(String, &[u8])> = vec![("modelDescription.xml".into(), xml.as_bytes())];
    for binary in binaries {
        entries.push((
            format!(
                "binaries/{}/{}.{}",
                binary.folder, page.identifier, binary.extension
            ),
            &binary.bytes,
        ));
    }
    entries.push(("documentation/index.html".into(), html.as_bytes()));
    if binaries.iter().any(|b| b.folder == WASM_FOLDER) {
        entries.push((WASM_MANIFEST_PATH.into(), WASM_MANIFEST.as_bytes()));
    }
    for (name, bytes) in entries.iter() {
        let permissions = if name.starts_with("binaries/") {
            0o755
        } else {
            0o644
        };
        zip.start_file(name.as_str(), options.unix_permissions(permissions))
            .map_err(|e| fail(&e))?;
        zip.write_all(bytes).map_err(|e| fail(&e))?;
    }
    zip.finish().map_err(|e| fail(&e))?;
    Ok(())
}
