//! The platforms every archive carries, and how a crate's one library is built for each from
//! this x86_64 Linux machine with packages from Debian, PyPI and the crate registry only
//! (`scripts/lib.sh` installs them):
//!
//! - `linux64`: cargo-zigbuild (PyPI, with zig from the `ziglang` wheel) against glibc 2.17;
//! - `aarch64-linux`: the same against the same glibc, with the standard library built from
//!   source by Debian's `rustc-web`. FMI 3.0 only: FMI 2.0 names no folder for 64-bit Arm
//!   Linux, so its archives do not carry it;
//! - `win64`: Debian's `rustc-web` with `-Zbuild-std` from `rust-web-src`, linked by MinGW-w64;
//! - `darwin64`: the same compiler for x86_64 (macOS 10.12) and arm64 (macOS 11.0), linked by
//!   the toolchain's `rust-lld` against the `libSystem.tbd` stub of the `ziglang` wheel, and
//!   joined by `llvm-lipo` into one universal binary for FMI 2.0, whose one `darwin64` folder
//!   must serve both architectures. FMI 3.0 has a folder per architecture
//!   (`x86_64-darwin`, `aarch64-darwin`), and gets the thin slices as they come out of the
//!   linker, each with nothing of the other architecture.
//! - `wasm32-wasip2` (FMI 3.0 only, the fmi-ls-wasm layered standard): the same compiler
//!   for `wasm32-unknown-unknown`, with the crate's `fmi-cosim/fmi-ls-wasm` feature, made
//!   into a WebAssembly component by `jco new` (npm `@bytecodealliance/jco`, pinned in
//!   `web/package-lock.json`; see [`component`]). The folder is the
//!   draft's; the component imports nothing but the FMI interfaces, so it needs no WASI at
//!   all: any component host can run it, and a browser once jco has transpiled it.
//!
//! The standard library for Windows and macOS is not in this toolchain, and no other toolchain
//! can be fetched here: Debian ships its sources, so it is built with the crate.

use fmi_description::Layout;
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Aarch64Linux,
    Win64,
    Darwin64,
    Wasm32,
}

pub const ALL: [Platform; 5] = [
    Platform::Linux64,
    Platform::Aarch64Linux,
    Platform::Win64,
    Platform::Darwin64,
    Platform::Wasm32,
];

/// The core module's target: WASI would add imports the draft's worlds do not list.
const WASM_TRIPLE: &str = "wasm32-unknown-unknown";

/// Debian's `rustc-web`: 1.96, whose `rust-web-src` builds std for the other systems.
const DEBIAN_RUSTC: &str = "/usr/bin/rustc";
const MINGW_LINKER: &str = "x86_64-w64-mingw32-gcc-win32";
const LLVM_LIPO: &str = "llvm-lipo-22";
/// Oldest glibc the Linux binary may need: RHEL 7 and CentOS 7, most clusters' floor.
pub const GLIBC_FLOOR: &str = "2.17";
/// Oldest macOS of the x86_64 slice: rustc's own default for it, the floor of Rust's std.
const MACOS_FLOOR: &str = "10.12";
/// Variables of the caller's that would replace the per-target settings below.
const FOREIGN_SETTINGS: [&str; 8] = [
    "RUSTFLAGS",
    "CARGO_ENCODED_RUSTFLAGS",
    "CARGO_BUILD_RUSTFLAGS",
    "CARGO_BUILD_TARGET",
    "RUSTC_WRAPPER",
    "MACOSX_DEPLOYMENT_TARGET",
    "SDKROOT",
    "RUSTC",
];

impl Platform {
    pub fn from_name(name: &str) -> Result<Platform, String> {
        ALL.into_iter().find(|p| p.folder() == name).ok_or_else(|| {
            let names: Vec<&str> = ALL.iter().map(|p| p.folder()).collect();
            format!(
                "unknown platform {name}; the platforms are {}",
                names.join(", ")
            )
        })
    }

    /// The platform's name on the command line: its folder under `binaries/` in FMI 2.0
    /// (section 2.4), or in FMI 3.0 for a platform FMI 2.0 does not name.
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Aarch64Linux => "aarch64-linux",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
            Platform::Wasm32 => "wasm32-wasip2",
        }
    }

    pub fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => "so",
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
            Platform::Wasm32 => "wasm",
        }
    }

    /// The FMI 3.0 folder under `binaries/`, the platform tuple `<architecture>-<system>`, of
    /// a target triple the platforms are built for.
    fn fmi3_folder(triple: &str) -> &'static str {
        match triple {
            "x86_64-unknown-linux-gnu" => "x86_64-linux",
            "aarch64-unknown-linux-gnu" => "aarch64-linux",
            "x86_64-pc-windows-gnu" => "x86_64-windows",
            "x86_64-apple-darwin" => "x86_64-darwin",
            "aarch64-apple-darwin" => "aarch64-darwin",
            WASM_TRIPLE => "wasm32-wasip2",
            other => unreachable!("no FMI 3.0 folder for {other}"),
        }
    }

    /// The targets of this platform whose standard library is built from source in one
    /// shared cargo run (aarch64-linux builds its own with cargo-zigbuild's glibc floor).
    fn std_from_source_targets(self) -> &'static [&'static str] {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux | Platform::Wasm32 => &[],
            Platform::Win64 => &["x86_64-pc-windows-gnu"],
            Platform::Darwin64 => &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        }
    }
}

/// The library built for one platform.
pub struct Built {
    pub platform: Platform,
    /// The binary of `binaries/<platform folder>` (FMI 2.0), if FMI 2.0 names the platform.
    pub fmi2: Option<PathBuf>,
    /// The FMI 3.0 folder under `binaries/` and its binary, for each architecture.
    pub fmi3: Vec<(&'static str, PathBuf)>,
}

/// Builds the library of the crate `layout` lays out for each of `platforms`, in their order.
/// The targets that build std from source share one cargo run, so that its host-side work
/// is done once and the targets' builds fill both cores between them.
pub fn build(platforms: &[Platform], layout: &Layout, target: &Path) -> Result<Vec<Built>, String> {
    let target = target.join("platforms");
    let library = &layout.library;
    let dylib = format!("lib{library}.dylib");
    let triples: Vec<&str> = platforms
        .iter()
        .flat_map(|p| p.std_from_source_targets().iter().copied())
        .collect();
    let from_source = target.join("std-from-source");
    if !triples.is_empty() {
        let mut command = cargo(layout, "build", &triples, &from_source);
        command
            .env("RUSTC", DEBIAN_RUSTC)
            // -Zbuild-std is unstable; the stable compiler accepts it with this switch
            .env("RUSTC_BOOTSTRAP", "1")
            .arg("-Zbuild-std=std,panic_unwind")
            .env("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER", MINGW_LINKER);
        if platforms.contains(&Platform::Darwin64) {
            let linker = rust_lld()?;
            command
                .env("SDKROOT", macos_sdk(&target)?)
                // the oldest x86_64 macOS; rustc raises it to 11.0, the first macOS on
                // Apple silicon, for arm64
                .env("MACOSX_DEPLOYMENT_TARGET", MACOS_FLOOR);
            for triple in Platform::Darwin64.std_from_source_targets() {
                let variable = format!(
                    "CARGO_TARGET_{}",
                    triple.to_ascii_uppercase().replace('-', "_")
                );
                command.env(format!("{variable}_LINKER"), &linker).env(
                    format!("{variable}_RUSTFLAGS"),
                    format!(
                        "-C linker-flavor=ld64.lld -C link-args=-install_name \
                         -C link-args=@rpath/{dylib}"
                    ),
                );
            }
        }
        run(&mut command, &triples.join(", "))?;
    }
    let mut built_libraries = Vec::new();
    for &platform in platforms {
        let one = |triple: &str, library: PathBuf| Built {
            platform,
            fmi2: Some(library.clone()),
            fmi3: vec![(Platform::fmi3_folder(triple), library)],
        };
        let library_of_platform = match platform {
            Platform::Linux64 => {
                let triple = "x86_64-unknown-linux-gnu";
                one(triple, zigbuild(layout, &target, platform, triple, false)?)
            }
            Platform::Aarch64Linux => {
                let triple = "aarch64-unknown-linux-gnu";
                Built {
                    platform,
                    fmi2: None,
                    fmi3: vec![(
                        Platform::fmi3_folder(triple),
                        zigbuild(layout, &target, platform, triple, true)?,
                    )],
                }
            }
            Platform::Win64 => {
                let triple = "x86_64-pc-windows-gnu";
                one(
                    triple,
                    built(&from_source, triple, &format!("{library}.dll"))?,
                )
            }
            Platform::Darwin64 => {
                let slices = platform
                    .std_from_source_targets()
                    .iter()
                    .map(|&triple| {
                        built(&from_source, triple, &dylib)
                            .map(|slice| (Platform::fmi3_folder(triple), slice))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                let universal = target.join(&dylib);
                let mut lipo = Command::new(LLVM_LIPO);
                lipo.arg("-create")
                    .arg("-output")
                    .arg(&universal)
                    .args(slices.iter().map(|(_, slice)| slice));
                run(&mut lipo, "darwin64 (llvm-lipo)")?;
                Built {
                    platform,
                    fmi2: Some(universal),
                    fmi3: slices,
                }
            }
            Platform::Wasm32 => Built {
                platform,
                fmi2: None,
                fmi3: vec![(
                    Platform::fmi3_folder(WASM_TRIPLE),
                    component(layout, &target)?,
                )],
            },
        };
        built_libraries.push(library_of_platform);
    }
    Ok(built_libraries)
}

/// The library for a Linux `triple` by cargo-zigbuild against glibc `GLIBC_FLOOR`, in
/// `target/<platform folder>`; `std_from_source` builds the standard library with Debian's
/// compiler, for a target the installed toolchain has none for.
fn zigbuild(
    layout: &Layout,
    target: &Path,
    platform: Platform,
    triple: &str,
    std_from_source: bool,
) -> Result<PathBuf, String> {
    let folder = target.join(platform.folder());
    let mut command = cargo(
        layout,
        "zigbuild",
        &[&format!("{triple}.{GLIBC_FLOOR}")],
        &folder,
    );
    if std_from_source {
        command
            .env("RUSTC", DEBIAN_RUSTC)
            .env("RUSTC_BOOTSTRAP", "1")
            .arg("-Zbuild-std=std,panic_unwind");
    }
    run(
        &mut command,
        &format!("{} (cargo zigbuild)", platform.folder()),
    )?;
    built(&folder, triple, &format!("lib{}.so", layout.library))
}

/// The fmi-ls-wasm component: the crate's library built as a core WebAssembly module with
/// the component's bindings (the `fmi-ls-wasm` feature of `fmi-cosim`), which carry the
/// component's type in a custom section; `jco new` wraps the module in a component of that
/// type. It is `wasm-tools component new` compiled to WebAssembly, installed with the page's
/// npm packages in seconds, where the same code as a crate would add minutes to every build
/// of this packager.
///
/// WebAssembly has no unwinding here, so the library is built to abort: a panic traps the
/// component, and the host's runtime reports the trap.
fn component(layout: &Layout, target: &Path) -> Result<PathBuf, String> {
    let folder = target.join(Platform::Wasm32.folder());
    let mut command = cargo(layout, "build", &[WASM_TRIPLE], &folder);
    command
        .env("RUSTC", DEBIAN_RUSTC)
        .env("RUSTC_BOOTSTRAP", "1")
        .arg("-Zbuild-std=std,panic_abort")
        .args(["--features", "fmi-cosim/fmi-ls-wasm"])
        .args(["--config", "profile.release.panic=\"abort\""]);
    run(&mut command, "wasm32-wasip2 (the fmi-ls-wasm component)")?;
    let module = built(&folder, WASM_TRIPLE, &format!("{}.wasm", layout.library))?;
    let path = folder.join(format!("{}.component.wasm", layout.library));
    let jco = jco()?;
    let mut new = Command::new(&jco);
    new.arg("new").arg(&module).arg("--output").arg(&path);
    run(&mut new, &format!("wasm32-wasip2 ({} new)", jco.display()))?;
    Ok(path)
}

/// `FMU_PACKAGE_JCO`, or the jco of this workspace's `web/node_modules` (`npm ci` in `web/`;
/// `scripts/lib.sh` runs it).
fn jco() -> Result<PathBuf, String> {
    if let Some(path) = std::env::var_os("FMU_PACKAGE_JCO") {
        return Ok(PathBuf::from(path));
    }
    let installed = Path::new(env!("CARGO_MANIFEST_DIR")).join("../web/node_modules/.bin/jco");
    if installed.is_file() {
        Ok(installed)
    } else {
        Err(format!(
            "the wasm32-wasip2 platform needs jco: {} is missing (run `npm ci` in web/, or name \
             a jco in FMU_PACKAGE_JCO)",
            installed.display()
        ))
    }
}

fn cargo(layout: &Layout, subcommand: &str, triples: &[&str], target: &Path) -> Command {
    let mut command = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    command.current_dir(&layout.root);
    for variable in FOREIGN_SETTINGS {
        command.env_remove(variable);
    }
    command.args([
        subcommand,
        "--release",
        "--package",
        &layout.package,
        "--lib",
    ]);
    for triple in triples {
        command.args(["--target", triple]);
    }
    command.arg("--target-dir").arg(target);
    command
}

fn run(command: &mut Command, what: &str) -> Result<(), String> {
    let status = command
        .status()
        .map_err(|e| format!("{what}: cannot run {:?}: {e}", command.get_program()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what}: the build failed ({status})"))
    }
}

fn built(target: &Path, triple: &str, file: &str) -> Result<PathBuf, String> {
    let path = target.join(triple).join("release").join(file);
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!("{} was not built", path.display()))
    }
}

/// The `rust-lld` beside this toolchain's compiler: an Apple linker that honours the list of
/// exported symbols and signs arm64 code ad hoc, as macOS requires on Apple silicon.
fn rust_lld() -> Result<PathBuf, String> {
    let output = Command::new("rustc")
        .env_remove("RUSTC")
        .args(["--print", "sysroot"])
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    let sysroot = String::from_utf8_lossy(&output.stdout).trim().to_owned();
    let lld = Path::new(&sysroot).join("lib/rustlib/x86_64-unknown-linux-gnu/bin/rust-lld");
    if lld.is_file() {
        Ok(lld)
    } else {
        Err(format!("no rust-lld at {}", lld.display()))
    }
}

/// A minimal macOS SDK under `target`: the `libSystem.tbd` stub of the `ziglang` wheel, less
/// the `arm64e.x1` targets that lld does not know, and the `libc`/`libm` names rustc links.
fn macos_sdk(target: &Path) -> Result<PathBuf, String> {
    let output = Command::new("python3")
        .args([
            "-c",
            "import os, ziglang; print(os.path.join(os.path.dirname(ziglang.__file__), 'lib', 'libc', 'darwin'))",
        ])
        .output()
        .map_err(|e| format!("cannot run python3: {e}"))?;
    if !output.status.success() {
        return Err("the ziglang package is not installed (scripts/lib.sh installs it)".into());
    }
    let darwin = PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    let stub = std::fs::read_to_string(darwin.join("libSystem.tbd"))
        .map_err(|e| format!("{}/libSystem.tbd: {e}", darwin.display()))?;
    let sdk = target.join("MacOSX.sdk");
    let lib = sdk.join("usr").join("lib");
    std::fs::create_dir_all(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    let write = |name: &str, text: &str| {
        std::fs::write(lib.join(name), text).map_err(|e| format!("{name}: {e}"))
    };
    let kept = without_arm64e_x1(&stub);
    for name in ["libSystem.tbd", "libc.tbd", "libm.tbd"] {
        write(name, &kept)?;
    }
    std::fs::copy(
        darwin.join("SDKSettings.json"),
        sdk.join("SDKSettings.json"),
    )
    .map_err(|e| format!("SDKSettings.json: {e}"))?;
    Ok(sdk)
}

/// The stub's target lists without the `arm64e.x1-*` entries.
fn without_arm64e_x1(stub: &str) -> String {
    let mut kept = String::with_capacity(stub.len());
    let mut rest = stub;
    while let Some(start) = rest.find('[') {
        let end = start + rest[start..].find(']').unwrap_or(rest.len() - start);
        kept.push_str(&rest[..=start]);
        let entries: Vec<&str> = rest[start + 1..end]
            .split(',')
            .filter(|entry| !entry.trim().starts_with("arm64e.x1-"))
            .collect();
        kept.push_str(&entries.join(","));
        rest = &rest[end..];
    }
    kept.push_str(rest);
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stub_loses_only_the_arm64e_x1_targets() {
        let stub = "targets: [ x86_64-macos, arm64e.x1-macos, arm64-macos,\n  arm64e.x1-maccatalyst ]\nx: [ a ]\n";
        assert_eq!(
            without_arm64e_x1(stub),
            "targets: [ x86_64-macos, arm64-macos]\nx: [ a ]\n"
        );
    }
}
