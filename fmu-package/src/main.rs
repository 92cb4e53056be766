//! `fmu-package [--out DIR]`: builds the FMU library in release mode and writes
//! `DIR/<modelIdentifier>.fmu` (default `dist/`) for every `modelDescription/*.xml`, each with
//! `modelDescription.xml` (the committed file, byte for byte), the library as
//! `binaries/linux64/<modelIdentifier>.so`, and `documentation/index.html` generated from
//! the model description.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

mod composition;
mod documentation;

const USAGE: &str = "usage: fmu-package [--out DIR] | fmu-package compose";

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
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--out" => out = PathBuf::from(args.next().ok_or("--out needs a directory")?),
            "compose" => return write_compositions(&root),
            other => return Err(format!("unknown argument {other}; {USAGE}")),
        }
    }
    let platform = platform_folder()?;
    let library = build_library(&root)?;
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let descriptions = files_with_extension(&root.join("modelDescription"), "xml")?;
    let binary = std::fs::read(&library).map_err(|e| format!("{}: {e}", library.display()))?;
    let mut archives = Vec::new();
    for description in descriptions {
        let xml = std::fs::read_to_string(&description)
            .map_err(|e| format!("{}: {e}", description.display()))?;
        let model = documentation::ModelPage::from_xml(&xml)
            .map_err(|e| format!("{}: {e}", description.display()))?;
        let archive = out.join(format!("{}.fmu", model.identifier));
        write_archive(&archive, &xml, &binary, platform, &model)?;
        archives.push(archive);
    }
    Ok(archives)
}

fn platform_folder() -> Result<&'static str, String> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok("linux64"),
        (os, arch) => Err(format!("packaging for {os}/{arch} is not supported")),
    }
}

/// Runs `cargo build --release` for the library and returns the path of the `.so`.
fn build_library(root: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "--package", "smc-fmu", "--lib"])
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build of the FMU library failed ({status})"));
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let library = target.join("release").join("libsmc_fmu.so");
    if library.is_file() {
        Ok(library)
    } else {
        Err(format!("{} was not built", library.display()))
    }
}

fn write_archive(
    archive: &Path,
    xml: &str,
    binary: &[u8],
    platform: &str,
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
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (
            format!("binaries/{platform}/{}.so", model.identifier),
            binary,
        ),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    for (name, bytes) in entries.iter() {
        let permissions = if name.ends_with(".so") { 0o755 } else { 0o644 };
        zip.start_file(name.as_str(), options.unix_permissions(permissions))
            .map_err(|e| fail(&e))?;
        zip.write_all(bytes).map_err(|e| fail(&e))?;
    }
    zip.finish().map_err(|e| fail(&e))?;
    Ok(())
}
