"""The binaries for each platform the archives ship, checked on this Linux machine:

- linux64: the .so runs on glibc 2.17 and later and needs no library beyond glibc and libgcc_s
  (the other tests and importers load this very binary);
- win64: the .dll exports exactly the functions of both standards and imports only DLLs
  that every Windows 10 has; a plain C host (tests/hosts/paper_loop.c) built with mingw runs
  the paper's scenario under wine with the two DLLs and agrees with the same host built with
  gcc on the two .so files;
- darwin64: a universal x86_64 + arm64 dylib, read with macho.py (beside this file):
  exports, linked dylibs, minimum macOS versions, and an ad-hoc code signature whose hashes
  are recomputed (arm64 macOS refuses to load unsigned code).

Every binary comes out of its archive in dist/ (binaries/<platform>/<model>.<extension>), and a
missing one fails its test: an archive without a platform's binary is not shippable."""

import os
import re
import shutil
import subprocess
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

from ..archives import ARCHIVES, MODELS, PLATFORMS, ROOT, archive
from . import macho
from .exports import EXPORTED_FUNCTIONS

# glibc 2.17 (CentOS 7, the manylinux2014 baseline) is the oldest the .so must load on; before
# 2.34 glibc split libdl, libpthread and librt from libc, so a build linked against 2.17
# may name them, and they are part of every glibc
OLDEST_GLIBC = (2, 17)
LINUX_LIBRARIES = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "ld-linux-x86-64.so.2",
                   "libdl.so.2", "libpthread.so.0", "librt.so.1"}

# The DLLs the Rust standard library's windows-gnu build imports, each one that every Windows
# 10 and later has in System32: kernel32 and ntdll, the synchronization API set (WaitOnAddress),
# bcryptprimitives (ProcessPrng, for the hash maps' keys), userenv (the home directory) and
# ws2_32 (std::net), linked whether used or not, and msvcrt, mingw's C runtime. Listed one by
# one so that a new import is a change to look at; what must never appear is a toolchain's
# own DLL (libgcc_s_seh-1.dll, libwinpthread-1.dll), which an FMU user would not have.
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "api-ms-win-core-synch-l1-2-0.dll",
                       "bcryptprimitives.dll", "userenv.dll", "ws2_32.dll", "msvcrt.dll"}

DARWIN_ARCHITECTURES = ("x86_64", "arm64")
# rustc's defaults for the two Apple targets, and the first macOS on Apple silicon
DARWIN_MINIMUM_OS = {"x86_64": "10.12", "arm64": "11.0"}
LIBSYSTEM = "/usr/lib/libSystem.B.dylib"

STEPS = 20000  # the paper's 20 s at h = 1 ms
# the two C runtimes' sin() differ in the last bits; theta must still agree far below any
# tolerance the paper's figures could show
THETA_TOLERANCE = 1e-9


def tool(*names: str, package: str) -> str:
    for name in names:
        found = shutil.which(name)  # an absolute path too, when it is executable
        if found:
            return found
    pytest.fail(f"none of {', '.join(names)} is installed: apt-get install {package}")


@pytest.fixture(scope="module")
def binary(tmp_path_factory):
    """binary(platform, model): the path of the model's binary for that platform, extracted
    once from its archive."""
    folder = tmp_path_factory.mktemp("binaries")
    found = {}

    def get(platform: str, model: str) -> Path:
        if (platform, model) not in found:
            member = f"binaries/{platform}/{model}.{PLATFORMS[platform]}"
            with zipfile.ZipFile(archive(model)) as zf:
                if member not in zf.namelist():
                    pytest.fail(f"{archive(model).name} ships no {member}")
                found[platform, model] = Path(zf.extract(member, folder))
        return found[platform, model]

    return get


def run(command, **options) -> str:
    return subprocess.run(command, capture_output=True, text=True, check=True, **options).stdout


# ---------------------------------------------------------------------------------------- linux64


@pytest.mark.parametrize("model", ARCHIVES)
def test_linux64_binary_loads_on_glibc_2_17_and_needs_only_glibc_and_libgcc(binary, model):
    path = binary("linux64", model)
    symbols = run(["objdump", "-T", str(path)])
    assert "GLIBC_PRIVATE" not in symbols, "glibc's private symbols change with every release"
    # one line per dynamic symbol: ... (GLIBC_2.x) name
    required = [(line.split()[-1], tuple(map(int, version.split("."))))
                for line in symbols.splitlines()
                for version in re.findall(r"\bGLIBC_(\d+(?:\.\d+)+)", line)]
    assert required, "the binary names no glibc symbol version at all: objdump -T read nothing"
    too_new = sorted(f"{name} (GLIBC_{'.'.join(map(str, version))})"
                     for name, version in required if version > OLDEST_GLIBC)
    assert not too_new, f"symbols newer than glibc 2.17: {', '.join(too_new)}"

    needed = set(re.findall(r"NEEDED\s+(\S+)", run(["objdump", "-p", str(path)])))
    assert "libc.so.6" in needed
    assert needed <= LINUX_LIBRARIES, f"needs {sorted(needed - LINUX_LIBRARIES)} beyond glibc and libgcc_s"


# ------------------------------------------------------------------------------------------ win64


def pe_exports_and_imports(path: Path) -> tuple[list[str], list[str]]:
    """The exported names and the imported DLLs, from mingw's objdump -p."""
    listing = run([tool("x86_64-w64-mingw32-objdump", package="binutils-mingw-w64-x86-64"), "-p", str(path)])
    imports = re.findall(r"^\s*DLL Name: (\S+)", listing, flags=re.M)
    table = re.search(r"^\[Ordinal/Name Pointer\] Table[^\n]*\n(.*?)(?:\n\s*\n|\Z)", listing, flags=re.M | re.S)
    exports = re.findall(r"^\s*\[\s*\d+\]\s+(\S+)\s*$", table.group(1), flags=re.M) if table else []
    return exports, imports


@pytest.mark.parametrize("model", ARCHIVES)
def test_win64_dll_exports_the_functions_of_both_standards_and_imports_only_windows_system_dlls(binary, model):
    exports, imports = pe_exports_and_imports(binary("win64", model))
    assert sorted(exports) == EXPORTED_FUNCTIONS
    assert imports, "objdump -p listed no import at all"
    lowered = {name.lower() for name in imports}
    assert lowered <= WINDOWS_SYSTEM_DLLS, f"imports {sorted(lowered - WINDOWS_SYSTEM_DLLS)}"


def parameters(model: str) -> tuple[str, dict[str, int]]:
    """The host's GUID argument and value references for one model, from its description."""
    description = read_model_description(str(archive(model)))
    return description.guid, {v.name: v.valueReference for v in description.modelVariables}


def host_arguments(libraries: dict[str, str]) -> list[str]:
    plant_guid, plant = parameters("SwitchedManipulator")
    controller_guid, controller = parameters("SmcDoController")
    names = ("theta", "omega", "sigma", "u")
    return [libraries["SwitchedManipulator"], plant_guid, libraries["SmcDoController"], controller_guid,
            *(str(plant[n]) for n in names), *(str(controller[n]) for n in names)]


def theta_of(stdout: str) -> np.ndarray:
    theta = np.array([float(line) for line in stdout.split()])
    assert theta.shape == (STEPS + 1,), f"{theta.shape[0]} values of theta, not {STEPS + 1}"
    return theta


@pytest.fixture(scope="module")
def wine(tmp_path_factory):
    """A function that runs a Windows command line under wine64 in a private prefix, made
    once here so that its ten seconds of set-up stay out of the timed run."""
    wine64 = tool("/usr/lib/wine/wine64", "wine64", package="wine64")
    wineserver = tool("/usr/lib/wine/wineserver", "wineserver", package="wine64")
    prefix = tmp_path_factory.mktemp("wineprefix")
    logs = tmp_path_factory.mktemp("winelogs")
    environment = {key: value for key, value in os.environ.items()
                   if key not in ("DISPLAY", "WAYLAND_DISPLAY")}  # no window is wanted, nor possible
    environment.update(
        WINEPREFIX=str(prefix),
        WINEARCH="win64",
        # wine's own diagnostics (fixme:, err:, warn:) would mix with the host's stderr
        WINEDEBUG="-all",
        # mscoree, mshtml: no .NET (wine-mono) or HTML (wine-gecko) installer at set-up;
        # winemenubuilder: no menu entries and file associations written into $HOME
        WINEDLLOVERRIDES="mscoree,mshtml=;winemenubuilder.exe=d",
    )

    def execute(name: str, command: list[str]) -> subprocess.CompletedProcess:
        # files, not pipes: wine's services inherit the standard streams and may outlive
        # the command, and a pipe would then wait for them
        out, err = logs / f"{name}.stdout", logs / f"{name}.stderr"
        with out.open("w") as stdout, err.open("w") as stderr:
            code = subprocess.run([wine64, *command], env=environment, stdin=subprocess.DEVNULL,
                                  stdout=stdout, stderr=stderr, timeout=120).returncode
        return subprocess.CompletedProcess(command, code, out.read_text(), err.read_text())

    try:
        # its output is the noise of a first start without a display, kept for a failure
        boot = execute("wineboot", ["wineboot", "--init"])
        assert boot.returncode == 0, boot.stderr[-3000:]
        yield execute
    finally:
        # end this prefix's server and any process of it still running, then the prefix
        subprocess.run([wineserver, "--kill"], env=environment, capture_output=True, timeout=60)
        shutil.rmtree(prefix, ignore_errors=True)


def windows_path(path: Path) -> str:
    # wine maps the Unix root to drive Z:
    return "Z:" + str(path.resolve()).replace("/", "\\")


def test_win64_dlls_under_wine_run_the_paper_scenario_as_the_linux64_binaries_do(binary, wine, tmp_path):
    source = ROOT / "tests" / "hosts" / "paper_loop.c"
    flags = ["-O2", "-std=c11", "-pedantic", "-Wall", "-Wextra", "-Werror"]

    linux_host = tmp_path / "paper_loop"
    subprocess.run(["cc", *flags, "-o", str(linux_host), str(source), "-ldl"], check=True)
    linux_arguments = host_arguments({m: str(binary("linux64", m)) for m in MODELS})
    began = time.perf_counter()
    linux = subprocess.run([str(linux_host), *linux_arguments], capture_output=True, text=True, timeout=60)
    linux_seconds = time.perf_counter() - began
    assert linux.returncode == 0, linux.stderr[-3000:]
    assert linux.stderr == "", "the FMUs log nothing in the paper scenario"

    # the stand-in goes beside the host, where the loader looks before System32
    mingw = tool("x86_64-w64-mingw32-gcc", "x86_64-w64-mingw32-gcc-win32", package="gcc-mingw-w64-x86-64-win32")
    windows_host = tmp_path / "windows" / "paper_loop.exe"
    windows_host.parent.mkdir()
    subprocess.run([mingw, *flags, "-o", str(windows_host), str(source)], check=True)
    subprocess.run([mingw, *flags, "-shared", "-o", str(windows_host.parent / "bcryptprimitives.dll"),
                    str(ROOT / "tests" / "hosts" / "bcryptprimitives.c"), "-ladvapi32"], check=True)
    windows_arguments = host_arguments({m: windows_path(binary("win64", m)) for m in MODELS})
    began = time.perf_counter()
    windows = wine("paper_loop", [windows_path(windows_host), *windows_arguments])
    wine_seconds = time.perf_counter() - began
    assert windows.returncode == 0, windows.stderr[-3000:]
    assert windows.stderr == "", "neither the FMUs nor wine may print anything"

    linux_theta, windows_theta = theta_of(linux.stdout), theta_of(windows.stdout)
    difference = float(np.max(np.abs(windows_theta - linux_theta)))
    print(f"\nwin64 under wine vs linux64: max |theta difference| = {difference:.3g} rad over "
          f"{STEPS + 1} points; host run {wine_seconds:.2f} s under wine, {linux_seconds:.3f} s on Linux")
    # the run tracks the reference sin t: it is the scenario, not a host that printed zeros
    assert np.max(np.abs(linux_theta)) > 0.9
    assert difference <= THETA_TOLERANCE


# --------------------------------------------------------------------------------------- darwin64


@pytest.fixture(scope="module")
def darwin(binary):
    """architecture -> slice, for each model's universal dylib."""
    return {model: macho.read_universal(binary("darwin64", model).read_bytes()) for model in ARCHIVES}


@pytest.mark.parametrize("model", ARCHIVES)
def test_darwin64_dylib_is_universal_with_exactly_an_x86_64_and_an_arm64_slice(binary, model):
    slices = macho.fat_slices(binary("darwin64", model).read_bytes())
    assert sorted(s.architecture for s in slices) == sorted(DARWIN_ARCHITECTURES)
    subtypes = {s.architecture: s.cpusubtype & ~macho.CPU_SUBTYPE_MASK for s in slices}
    # arm64, not arm64e (whose pointer authentication ABI third-party code cannot ship yet)
    assert subtypes["arm64"] == 0


@pytest.mark.parametrize("architecture", DARWIN_ARCHITECTURES)
@pytest.mark.parametrize("model", ARCHIVES)
def test_darwin64_slice_is_a_dylib_exporting_both_standards_and_linking_only_libsystem(darwin, model,
                                                                                        architecture):
    image = darwin[model][architecture]
    assert image.filetype == macho.MH_DYLIB
    expected = sorted("_" + name for name in EXPORTED_FUNCTIONS)
    # dyld resolves dlsym through the export trie; the symbol table is what nm shows
    assert sorted(image.trie_exports()) == expected
    assert sorted(image.symbol_table_exports()) == expected
    assert image.linked_dylibs() == [("LC_LOAD_DYLIB", LIBSYSTEM)]


@pytest.mark.parametrize("architecture", DARWIN_ARCHITECTURES)
@pytest.mark.parametrize("model", ARCHIVES)
def test_darwin64_slice_declares_its_minimum_macos(darwin, model, architecture):
    declared = darwin[model][architecture].minimum_os()
    assert len(declared) == 1, f"one minimum OS version, not {declared}"
    where, version = declared[0]
    assert where in ("LC_BUILD_VERSION", "LC_VERSION_MIN_MACOSX")
    assert version == DARWIN_MINIMUM_OS[architecture]


@pytest.mark.parametrize("model", ARCHIVES)
def test_darwin64_arm64_slice_carries_a_valid_ad_hoc_signature_and_no_slice_an_invalid_one(darwin, model):
    image = darwin[model]["arm64"]
    signature = image.code_signature()
    assert signature is not None, "arm64 macOS loads no unsigned code"
    assert any(d.hash_name == "sha256" for d in signature.code_directories)
    for directory in signature.code_directories:
        assert directory.flags & macho.CS_ADHOC, f"CodeDirectory in slot {directory.slot:#x} is not ad hoc"
    assert macho.signature_problems(image) == []
    # the check must catch a change: flip a byte that the signature covers
    changed = bytearray(image.data)
    changed[signature.offset // 2] ^= 0xFF
    assert macho.signature_problems(macho.read_slice(bytes(changed)))
    # x86_64 macOS loads unsigned code, but not code whose signature is broken
    other = darwin[model]["x86_64"]
    if other.code_signature() is not None:
        assert macho.signature_problems(other) == []


@pytest.mark.parametrize("model", ARCHIVES)
def test_darwin64_exports_agree_with_llvm_nm(binary, darwin, model):
    nm = tool("llvm-nm-22", "llvm-nm", package="llvm-22")
    for architecture in DARWIN_ARCHITECTURES:
        listing = run([nm, "--extern-only", "--defined-only", f"--arch={architecture}",
                       str(binary("darwin64", model))])
        names = {line.split()[-1] for line in listing.splitlines() if re.match(r"^[0-9a-f]+ [A-Z] ", line)}
        assert names == darwin[model][architecture].symbol_table_exports()
        assert len(names) == len(EXPORTED_FUNCTIONS)
