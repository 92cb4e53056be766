"""The binaries for each platform the archives ship, checked on this Linux machine:

- linux64: the .so runs on glibc 2.17 and later and needs no library beyond glibc and libgcc_s
  (the other tests and importers load this very binary);
- aarch64-linux (FMI 3.0 archives only): the same glibc floor and libraries, for 64-bit Arm;
- win64: the .dll exports exactly the functions of both standards and imports only DLLs
  that every Windows 10 has (test_bit_identity.py runs it under wine);
- darwin64: a universal x86_64 + arm64 dylib, read with macho.py (beside this file):
  exports, linked dylibs, minimum macOS versions, and an ad-hoc code signature whose hashes
  are recomputed (arm64 macOS refuses to load unsigned code).

Every binary comes out of its archive in dist/ (binaries/<platform>/<model>.<extension>; the
`binary` fixture of conftest.py), and a missing one fails its test: an archive without a
platform's binary is not shippable."""

import re
import subprocess
from pathlib import Path

import pytest

from ..archives import ARCHIVES
from . import macho
from .conftest import tool
from .exports import EXPORTED_FUNCTIONS

# glibc 2.17 (CentOS 7, the manylinux2014 baseline) is the oldest the .so must load on; before
# 2.34 glibc split libdl, libpthread and librt from libc, so a build linked against 2.17
# may name them, and they are part of every glibc
OLDEST_GLIBC = (2, 17)
LINUX_LIBRARIES = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "libdl.so.2", "libpthread.so.0", "librt.so.1"}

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



def run(command, **options) -> str:
    return subprocess.run(command, capture_output=True, text=True, check=True, **options).stdout


# ---------------------------------------------------------------------------------------- linux64


# each Linux platform's objdump and dynamic loader
LINUX = {
    "linux64": ("objdump", "ld-linux-x86-64.so.2"),
    "aarch64-linux": ("aarch64-linux-gnu-objdump", "ld-linux-aarch64.so.1"),
}


@pytest.mark.parametrize("platform", LINUX)
@pytest.mark.parametrize("model", ARCHIVES)
def test_linux_binary_loads_on_glibc_2_17_and_needs_only_glibc_and_libgcc(binary, model, platform):
    path = binary(platform, model)
    objdump, loader = LINUX[platform]
    objdump = tool(objdump, package="binutils-aarch64-linux-gnu") if platform != "linux64" else objdump
    symbols = run([objdump, "-T", str(path)])
    assert "GLIBC_PRIVATE" not in symbols, "glibc's private symbols change with every release"
    # one line per dynamic symbol: ... (GLIBC_2.x) name
    required = [(line.split()[-1], tuple(map(int, version.split("."))))
                for line in symbols.splitlines()
                for version in re.findall(r"\bGLIBC_(\d+(?:\.\d+)+)", line)]
    assert required, "the binary names no glibc symbol version at all: objdump -T read nothing"
    too_new = sorted(f"{name} (GLIBC_{'.'.join(map(str, version))})"
                     for name, version in required if version > OLDEST_GLIBC)
    assert not too_new, f"symbols newer than glibc 2.17: {', '.join(too_new)}"

    needed = set(re.findall(r"NEEDED\s+(\S+)", run([objdump, "-p", str(path)])))
    assert "libc.so.6" in needed
    allowed = LINUX_LIBRARIES | {loader}
    assert needed <= allowed, f"needs {sorted(needed - allowed)} beyond glibc and libgcc_s"
    # the defined global symbols: the functions of both standards, nothing else
    exported = sorted(line.split()[-1] for line in symbols.splitlines() if " g " in line and "*UND*" not in line)
    assert exported == EXPORTED_FUNCTIONS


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
