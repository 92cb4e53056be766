"""The bit-identity matrix: the paper loop's theta and u at each of the 20,001 points of the
20 s scenario with observer, on every platform the archives ship a binary for that runs
here, compared bit for bit with linux64's.

A plain C host (tests/hosts/paper_loop.c) couples the plant and controller binaries through
either standard's entry points and prints the two signals in C's hexadecimal notation. It
runs natively on linux64, under wine for win64 and under qemu-user for aarch64-linux; the
Cortex-M7 and Cortex-M4F entries are the controller firmware in the loop (smc_cosim.pil).
darwin64 cannot run here; it is built from the same source with the same math library, the
`libm` crate, and like every other binary it imports no platform math routine
(test_the_binaries_call_no_platform_math_routine below): what it computes is IEEE arithmetic
in the order the source gives, as on the platforms that run here.

`python -m pytest tests/fmpy/importers/test_bit_identity.py -s` prints the matrix."""

import os
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

from smc_cosim import master, pil, scenarios

from ..archives import ARCHIVES, MODELS, ROOT, archive
from .conftest import tool

STEPS = 20000  # the paper's 20 s at h = 1 ms
SOURCE = ROOT / "tests" / "hosts" / "paper_loop.c"
FLAGS = ["-O2", "-std=c11", "-pedantic", "-Wall", "-Wextra", "-Werror"]
# what each platform's binary could call of its system's math library instead of libm's
PLATFORM_MATH = ("sin", "cos", "tan", "exp", "expm1", "log", "log1p", "pow", "tanh", "sinh", "cosh", "atan",
                 "atan2", "asin", "acos", "sincos", "cbrt", "hypot", "exp2", "log2", "log10")


def host_arguments(standard: str, libraries: dict[str, str]) -> list[str]:
    """The host's command line for FMI `standard` ("fmi2" or "fmi3"): the libraries, and the
    GUIDs or instantiation tokens and the value references from the archives' descriptions."""
    fmi = 3 if standard == "fmi3" else 2
    arguments = [standard]
    references = []
    for model in ("SwitchedManipulator", "SmcDoController"):
        description = read_model_description(str(archive(model, fmi)))
        arguments += [libraries[model], description.guid]
        variables = {v.name: v.valueReference for v in description.modelVariables}
        references += [str(variables[n]) for n in ("theta", "omega", "sigma", "u")]
    return arguments + references


def loop_of(completed: subprocess.CompletedProcess) -> np.ndarray:
    """The host's theta and u, one row per point."""
    assert completed.returncode == 0, completed.stderr[-3000:]
    assert completed.stderr == "", "the FMUs log nothing in the paper scenario"
    rows = np.array([[float.fromhex(x) for x in line.split()] for line in completed.stdout.splitlines()])
    assert rows.shape == (STEPS + 1, 2), f"{rows.shape} values, not {STEPS + 1} rows of theta and u"
    return rows


def report(entry: str, loop: np.ndarray, reference: np.ndarray, seconds: float) -> None:
    same = [int(np.sum(loop[:, i].view(np.uint64) == reference[:, i].view(np.uint64))) for i in range(2)]
    print(f"\n{entry}: theta {same[0]}/{STEPS + 1} and u {same[1]}/{STEPS + 1} points bit-identical "
          f"with linux64 ({seconds:.2f} s)")
    assert same == [STEPS + 1, STEPS + 1]


@pytest.fixture(scope="module")
def reference(binary, tmp_path_factory) -> np.ndarray:
    """linux64 through the FMI 2.0 entry points."""
    host = tmp_path_factory.mktemp("linux") / "paper_loop"
    subprocess.run(["cc", *FLAGS, "-o", str(host), str(SOURCE), "-ldl"], check=True)
    arguments = host_arguments("fmi2", {m: str(binary("linux64", m)) for m in MODELS})
    loop = loop_of(subprocess.run([str(host), *arguments], capture_output=True, text=True, timeout=60))
    # the run tracks the reference sin t: it is the scenario, not a host that printed zeros
    assert np.max(np.abs(loop[:, 0])) > 0.9
    return loop


def test_linux64_through_the_fmi3_entry_points_and_through_the_python_master(binary, reference, tmp_path):
    host = tmp_path / "paper_loop"
    subprocess.run(["cc", *FLAGS, "-o", str(host), str(SOURCE), "-ldl"], check=True)
    began = time.perf_counter()
    arguments = host_arguments("fmi3", {m: str(binary("linux64", m, 3)) for m in MODELS})
    fmi3 = loop_of(subprocess.run([str(host), *arguments], capture_output=True, text=True, timeout=60))
    report("linux64, FMI 3.0", fmi3, reference, time.perf_counter() - began)
    chosen = scenarios.load()["paper-with-observer"]
    began = time.perf_counter()
    run = master.run(dict(chosen.plant), dict(chosen.controller), step=chosen.step, stop=chosen.stop)
    report("linux64, FMI 2.0 through fmpy (smc_cosim.master)", np.column_stack([run["theta"], run["u"]]),
           reference, time.perf_counter() - began)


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


@pytest.mark.parametrize("standard", ["fmi2", "fmi3"])
def test_win64_under_wine(binary, wine, reference, tmp_path, standard):
    # the stand-in goes beside the host, where the loader looks before System32
    mingw = tool("x86_64-w64-mingw32-gcc", "x86_64-w64-mingw32-gcc-win32", package="gcc-mingw-w64-x86-64-win32")
    host = tmp_path / "windows" / "paper_loop.exe"
    host.parent.mkdir()
    subprocess.run([mingw, *FLAGS, "-o", str(host), str(SOURCE)], check=True)
    subprocess.run([mingw, *FLAGS, "-shared", "-o", str(host.parent / "bcryptprimitives.dll"),
                    str(ROOT / "tests" / "hosts" / "bcryptprimitives.c"), "-ladvapi32"], check=True)
    fmi = 3 if standard == "fmi3" else 2
    arguments = host_arguments(standard, {m: windows_path(binary("win64", m, fmi)) for m in MODELS})
    began = time.perf_counter()
    loop = loop_of(wine(f"paper_loop_{standard}", [windows_path(host), *arguments]))
    report(f"win64 under wine, FMI {fmi}.0", loop, reference, time.perf_counter() - began)


def test_aarch64_linux_under_qemu_user(binary, reference, tmp_path):
    """The FMI 3.0 archives' aarch64-linux binary through their standard's entry points."""
    gcc = tool("aarch64-linux-gnu-gcc", package="gcc-aarch64-linux-gnu")
    qemu = tool("qemu-aarch64", package="qemu-user")
    host = tmp_path / "paper_loop"
    subprocess.run([gcc, *FLAGS, "-o", str(host), str(SOURCE), "-ldl"], check=True)
    arguments = host_arguments("fmi3", {m: str(binary("aarch64-linux", m)) for m in MODELS})
    began = time.perf_counter()
    loop = loop_of(subprocess.run([qemu, "-L", "/usr/aarch64-linux-gnu", str(host), *arguments],
                                  capture_output=True, text=True, timeout=300))
    report("aarch64-linux under qemu-user, FMI 3.0", loop, reference, time.perf_counter() - began)


@pytest.mark.parametrize("core", ["m7", "m4f"])
def test_the_controller_firmware_in_the_loop(reference, core):
    elf = pil.image(core)
    if not elf.is_file():
        pytest.fail(f"{elf} is missing: scripts/lib.sh's build_firmware builds it")
    chosen = scenarios.load()["paper-with-observer"]
    began = time.perf_counter()
    run = pil.run(core, dict(chosen.plant), dict(chosen.controller), chosen.step, chosen.stop, elf=elf)
    name = {"m7": "Cortex-M7 (FPU f64)", "m4f": "Cortex-M4F (software f64)"}[core]
    report(f"{name} firmware in the loop under QEMU", np.column_stack([run.signals["theta"], run.signals["u"]]),
           reference, time.perf_counter() - began)


@pytest.mark.parametrize("platform", ["linux64", "aarch64-linux", "win64", "darwin64"])
@pytest.mark.parametrize("model", ARCHIVES)
def test_the_binaries_call_no_platform_math_routine(binary, platform, model):
    """The imports of each binary (both slices of the macOS one) hold none of the C
    library's transcendental functions: every one the models compute comes from the `libm`
    crate inside."""
    path = str(binary(platform, model))
    if platform == "win64":
        listing = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", path], capture_output=True, text=True,
                                 check=True).stdout
        imported = {line.split()[-1] for line in listing.splitlines() if line.startswith("\t") and line.split()}
    else:
        nm = tool("llvm-nm-22", package="llvm-22")
        table = ["--arch=all"] if platform == "darwin64" else ["--dynamic"]
        listing = subprocess.run([nm, "-u", *table, path], capture_output=True, text=True, check=True).stdout
        # Mach-O names carry a leading underscore; ELF ones a version after @
        imported = {line.split()[-1].split("@")[0].removeprefix("_" if platform == "darwin64" else "")
                    for line in listing.splitlines() if line.strip() and not line.endswith(":")}
    assert imported, "no import listed at all"
    assert not imported & set(PLATFORM_MATH), sorted(imported & set(PLATFORM_MATH))
