//! `fmu-package [--out DIR] [--platform NAME ...]`: builds the FMU library in release mode for
//! each platform (default all: `linux64`, `win64`, `darwin64`; see `platforms.rs`) and writes
//! `DIR/<modelIdentifier>.fmu` (default `dist/`) for every `modelDescription/*.xml`, each with
//! `modelDescription.xml` (the committed file, byte for byte), the library as
//! `binaries/<platform>/<modelIdentifier>.<so|dll|dylib>`, and `documentation/index.html`
//! generated from the model description.
//!
//! `fmu-package compose` writes the description of each composition
//! (`modelDescription/<model>.toml`) from those of its components.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

mod composition;
mod documentation;
mod platforms;

use platforms::Platform;

const USAGE: &str =
    "usage: fmu-package [--out DIR] [--platform linux64|win64|darwin64 ...] | fmu-package compose";

/// Every `modelDescription/<model>.toml` is a composition of other models; its description
/// `<model>.xml` is written from it.
fn write_compositions(root: &Path) -> Result<Vec<PathBuf>, String> {
    let directory = root.join("modelDescription");
    let mut written = Vec::new();
    for path in files_with_extension(&directory, "toml")? {
        let model = path
            .file_stem()
            .and_then(|s| s.to_str())
            .ok_or_else(|| format!("{}: not a model name", path.display()))?;
        let xml = composition::compose(&directory, model)?;
        let target = directory.join(format!("{model}.xml"));
        std::fs::write(&target, xml).map_err(|e| format!("{}: {e}", target.display()))?;
        written.push(target);
    }
    Ok(written)
}

fn files_with_extension(directory: &Path, extension: &str) -> Result<Vec<PathBuf>, String> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(directory)
        .map_err(|e| format!("{}: {e}", directory.display()))?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|path| path.extension().is_some_and(|ext| ext == extension))
        .collect();
    files.sort();
    Ok(files)
}

fn main() -> ExitCode {
    match run() {
        Ok(archives) => {
            for archive in archives {
                println!("wrote {}", archive.display());
            }
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("fmu-package: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<Vec<PathBuf>, String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .ok_or("no workspace root")?
        .to_path_buf();
    let mut args = std::env::args().skip(1);
    let mut out = root.join("dist");
    let mut platforms = Vec::new();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--out" => out = PathBuf::from(args.next().ok_or("--out needs a directory")?),
            "--platform" => platforms.push(Platform::from_name(
                &args.next().ok_or("--platform needs a name")?,
            )?),
            "compose" => return write_compositions(&root),
            other => return Err(format!("unknown argument {other}; {USAGE}")),
        }
    }
    if platforms.is_empty() {
        platforms = platforms::ALL.to_vec();
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let mut binaries = Vec::new();
    for (platform, library) in platforms::build(&platforms, &root, &target)? {
        let bytes = std::fs::read(&library).map_err(|e| format!("{}: {e}", library.display()))?;
        binaries.push((platform, bytes));
    }
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut archives = Vec::new();
    for description in files_with_extension(&root.join("modelDescription"), "xml")? {
        let xml = std::fs::read_to_string(&description)
            .map_err(|e| format!("{}: {e}", description.display()))?;
        let model = documentation::ModelPage::from_xml(&xml)
            .map_err(|e| format!("{}: {e}", description.display()))?;
        let archive = out.join(format!("{}.fmu", model.identifier));
        write_archive(&archive, &xml, &binaries, &model)?;
        archives.push(archive);
    }
    Ok(archives)
}

fn write_archive(
    archive: &Path,
    xml: &str,
    binaries: &[(Platform, Vec<u8>)],
    model: &documentation::ModelPage,
) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", archive.display());
    let file = std::fs::File::create(archive).map_err(|e| fail(&e))?;
    let mut zip = ZipWriter::new(file);
    // a fixed timestamp and file order make the archive a function of its inputs alone
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let html = model.html();
    let mut entries: Vec<(String, &[u8])> = vec![("modelDescription.xml".into(), xml.as_bytes())];
    for (platform, bytes) in binaries {
        entries.push((
            format!(
                "binaries/{}/{}.{}",
                platform.folder(),
                model.identifier,
                platform.extension()
            ),
            bytes,
        ));
    }
    entries.push(("documentation/index.html".into(), html.as_bytes()));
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
