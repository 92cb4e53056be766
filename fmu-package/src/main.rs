//! `fmu-package [--out DIR] [--platform NAME ...]`: builds the FMU library in release mode for
//! each platform (default all: `linux64`, `win64`, `darwin64`; see `platforms.rs`) and writes
//! two archives for every `modelDescription/*.xml` (default `DIR` is `dist/`):
//!
//! - `DIR/<modelIdentifier>.fmu`, FMI 2.0: `modelDescription.xml` (the committed file, byte for
//!   byte) and the library as `binaries/<linux64|win64|darwin64>/<modelIdentifier>.<so|dll|dylib>`
//!   (universal on macOS);
//! - `DIR/fmi3/<modelIdentifier>.fmu`, FMI 3.0: `modelDescription.xml` derived from the committed
//!   one (`fmi_description::fmi3_description`) and the same library as
//!   `binaries/<x86_64-linux|x86_64-windows>/<modelIdentifier>.<so|dll>` and
//!   `binaries/<x86_64-darwin|aarch64-darwin>/<modelIdentifier>.dylib` (one architecture each);
//!
//! each with `documentation/index.html` generated from its own model description and the
//! model's hand-written account in `fmu-package/doc/` (see `documentation.rs`). The library
//! exports the functions of both FMI versions, so that the two archives share one binary.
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

const USAGE: &str = "usage: fmu-package [--out DIR] [--platform linux64|win64|darwin64 ...] \
                     (writes DIR/<model>.fmu and DIR/fmi3/<model>.fmu) | fmu-package compose";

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
    let read = |path: &Path| std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()));
    let mut fmi2_binaries = Vec::new();
    let mut fmi3_binaries = Vec::new();
    for library in platforms::build(&platforms, &root, &target)? {
        let extension = library.platform.extension();
        fmi2_binaries.push(Binary {
            folder: library.platform.folder(),
            extension,
            bytes: read(&library.fmi2)?,
        });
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
    let mut archives = Vec::new();
    for description in files_with_extension(&root.join("modelDescription"), "xml")? {
        let in_file = |e: String| format!("{}: {e}", description.display());
        let fmi2_xml = std::fs::read_to_string(&description).map_err(|e| in_file(e.to_string()))?;
        let fmi3_xml = fmi_description::fmi3_description(&fmi2_xml).map_err(in_file)?;
        for (directory, xml, binaries) in [
            (&out, &fmi2_xml, &fmi2_binaries),
            (&fmi3_out, &fmi3_xml, &fmi3_binaries),
        ] {
            let model = documentation::ModelPage::from_xml(xml, &root).map_err(in_file)?;
            let archive = directory.join(format!("{}.fmu", model.identifier));
            write_archive(&archive, xml, binaries, &model)?;
            archives.push(archive);
        }
    }
    Ok(archives)
}

/// A library binary and where it goes in an archive: `binaries/<folder>/<id>.<extension>`.
struct Binary {
    folder: &'static str,
    extension: &'static str,
    bytes: Vec<u8>,
}

fn write_archive(
    archive: &Path,
    xml: &str,
    binaries: &[Binary],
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
    for binary in binaries {
        entries.push((
            format!(
                "binaries/{}/{}.{}",
                binary.folder, model.identifier, binary.extension
            ),
            &binary.bytes,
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
