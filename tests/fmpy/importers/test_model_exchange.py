"""The archives' Model Exchange interface in the two prebuilt C importers that take it: the
Reference FMUs' fmusim (`--interface-type me`, its CVode and its Euler) and the FMU
Compliance Checker (`-k me`, its explicit Euler). The plant alone (under its disturbance
and, in fmusim, a constant torque) is held to the same importer's co-simulation run of the
archive, `ClosedLoop.fmu` to the fmpy master's loop of the two co-simulation archives, the
controller alone runs clean. (fmpy's Model Exchange runs are in
physics/test_model_exchange.py.)"""

import subprocess
from pathlib import Path

import numpy as np
import pytest

from smc_cosim.locations import ROOT

from .. import runs
from ..archives import ARCHIVES, archive

TOOLS = ROOT.parent / "shared" / "tools"
FMUSIM = TOOLS / "fmusim" / "bin" / "fmusim"
FMUCHECK = TOOLS / "fmucheck" / "bin" / "fmuCheck.linux64"
STEP = 1e-3


def run(command: list, cwd: Path) -> str:
    done = subprocess.run([str(c) for c in command], capture_output=True, text=True, cwd=cwd, timeout=300)
    output = done.stdout + done.stderr
    assert done.returncode == 0, output
    return output


def fmusim(fmi: int, interface: str, folder: Path, *options: str) -> np.ndarray:
    """The plant alone for 20 s under u = 2 N.m, at every millisecond."""
    result = folder / f"{interface}-{'-'.join(options) or 'default'}.csv"
    output = run(
        [
            FMUSIM,
            "--interface-type",
            interface,
            *options,
            "--output-interval",
            STEP,
            "--stop-time",
            20,
            "--start-value",
            "u",
            2,
            "--output-variable",
            "theta",
            "--output-variable",
            "sigma",
            "--output-file",
            result,
            "--log-level",
            "warning",
            archive("SwitchedManipulator", fmi),
        ],
        folder,
    )
    assert "error" not in output.lower(), output
    rows = np.genfromtxt(result, delimiter=",", names=True)
    # an event repeats its instant: the row after it is the one on the grid
    last = {round(t / STEP): i for i, t in enumerate(rows["time"])}
    return rows[[last[k] for k in range(round(20 / STEP) + 1)]]


@pytest.mark.parametrize(
    "solver, bound",
    # measured: 3.6e-9 rad under CVode at 1e-10; 1.4e-4 rad under Euler at its step
    [("cvode", 1e-8), ("euler", 3e-4)],
)
@pytest.mark.parametrize("fmi", [2, 3])
def test_fmusim_runs_the_plant_as_model_exchange_like_its_co_simulation(tmp_path, fmi, solver, bound):
    reference = fmusim(fmi, "cs", tmp_path)
    exchanged = fmusim(fmi, "me", tmp_path, "--solver", solver, "--tolerance", "1e-10")
    assert np.max(np.abs(exchanged["theta"] - reference["theta"])) <= bound
    assert np.array_equal(exchanged["sigma"], reference["sigma"])


def fmucheck(interface: str, folder: Path, model: str = "SwitchedManipulator") -> tuple[np.ndarray, str]:
    """The FMI 2.0 archive alone for 20 s at the checker's step 1e-4 s, 2,000 output
    points; what the checker printed, which must report no warning and no error."""
    result = folder / f"{model}-{interface}.csv"
    command = [FMUCHECK, "-k", interface, "-h", 1e-4, "-s", 20, "-n", 2000, "-o", result, "-t", folder]
    output = run([*command, archive(model)], folder)
    assert "Testing of ME requested but not an ME FMU" not in output
    assert "0 Warning(s)\n\t0 Error(s)" in output.replace("\r", ""), output
    assert "[WARNING]" not in output and "[ERROR]" not in output, output
    return np.genfromtxt(result, delimiter=",", names=True), output


def test_the_compliance_checker_runs_the_plant_as_model_exchange_without_a_warning(tmp_path):
    exchanged, _ = fmucheck("me", tmp_path)
    reference, _ = fmucheck("cs", tmp_path)
    assert len(exchanged) == len(reference) == 2001
    # its explicit Euler at 1e-4 s: measured 2.9e-5 rad from its co-simulation run
    assert np.max(np.abs(exchanged["theta"] - reference["theta"])) <= 1e-4
    assert np.array_equal(exchanged["sigma"], reference["sigma"])


@pytest.mark.parametrize("model", ARCHIVES)
def test_the_compliance_checker_runs_every_archive_as_model_exchange_without_a_warning(tmp_path, model):
    exchanged, _ = fmucheck("me", tmp_path, model)
    assert len(exchanged) == 2001
    if model == "ClosedLoop":
        # its Euler at 1e-4 s against the master's loop at 1e-3 s, between whose samples
        # theta is interpolated (numpy drops the dot of plant.theta): measured 1.6e-4 rad
        loop = runs.loop()
        master = np.interp(exchanged["time"], loop["time"], loop["theta"])
        assert np.max(np.abs(exchanged["planttheta"] - master)) <= 5e-4


def fmusim_loop(fmi: int, interface: str, folder: Path, *options: str) -> np.ndarray:
    """ClosedLoop.fmu for 20 s, theta at every millisecond (the output interval may be finer)."""
    result = folder / f"loop-{interface}-{'-'.join(options) or 'default'}.csv"
    run(
        [
            FMUSIM,
            "--interface-type",
            interface,
            *options,
            "--stop-time",
            20,
            "--output-variable",
            "plant.theta",
            "--output-file",
            result,
            "--log-level",
            "warning",
            archive("ClosedLoop", fmi),
        ],
        folder,
    )
    rows = np.genfromtxt(result, delimiter=",", names=True)
    on_the_grid = {}
    for i, t in enumerate(rows["time"]):
        if abs(t / STEP - round(t / STEP)) < 1e-6:
            on_the_grid[round(t / STEP)] = i
    # fmusim's Model Exchange loop ends an output interval short of the stop time
    return rows["planttheta"][[on_the_grid[k] for k in range(max(on_the_grid) + 1)]]


@pytest.mark.parametrize(
    "solver, bound",
    # measured: 2.9e-10 rad under CVode at 1e-12; 1.6e-4 rad under Euler at 1e-4 s
    [("cvode", 1e-8), ("euler", 5e-4)],
)
@pytest.mark.parametrize("fmi", [2, 3])
def test_fmusim_runs_the_closed_loop_as_model_exchange_like_the_master(tmp_path, fmi, solver, bound):
    exchanged = fmusim_loop(
        fmi, "me", tmp_path, "--solver", solver, "--tolerance", "1e-12", "--output-interval", "1e-4"
    )
    master = runs.theta()
    assert len(exchanged) >= 20000
    assert np.max(np.abs(exchanged - master[: len(exchanged)])) <= bound
