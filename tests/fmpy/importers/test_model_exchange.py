"""The archives' Model Exchange interface in the two prebuilt C importers that take it: the
Reference FMUs' fmusim (`--interface-type me`, its CVode and its Euler) and the FMU
Compliance Checker (`-k me`, its explicit Euler), each against the same importer's
co-simulation run of the same archive. They run the plant alone, under its disturbance
and, in fmusim, a constant torque. (fmpy's Model Exchange runs are in
physics/test_model_exchange.py.)"""

import subprocess
from pathlib import Path

import numpy as np
import pytest

from smc_cosim.locations import ROOT

from ..archives import archive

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


def fmucheck(interface: str, folder: Path) -> tuple[np.ndarray, str]:
    """The FMI 2.0 plant alone for 20 s at the checker's step 1e-4 s, 2,000 output points."""
    result = folder / f"{interface}.csv"
    output = run(
        [
            FMUCHECK,
            "-k",
            interface,
            "-h",
            1e-4,
            "-s",
            20,
            "-n",
            2000,
            "-o",
            result,
            "-t",
            folder,
            archive("SwitchedManipulator"),
        ],
        folder,
    )
    return np.genfromtxt(result, delimiter=",", names=True), output


def test_the_compliance_checker_runs_the_plant_as_model_exchange_without_a_warning(tmp_path):
    exchanged, output = fmucheck("me", tmp_path)
    reference, _ = fmucheck("cs", tmp_path)
    assert "Testing of ME requested but not an ME FMU" not in output
    assert "0 Warning(s)\n\t0 Error(s)" in output.replace("\r", ""), output
    assert "[WARNING]" not in output and "[ERROR]" not in output, output
    assert len(exchanged) == len(reference) == 2001
    # its explicit Euler at 1e-4 s: measured 2.9e-5 rad from its co-simulation run
    assert np.max(np.abs(exchanged["theta"] - reference["theta"])) <= 1e-4
    assert np.array_equal(exchanged["sigma"], reference["sigma"])
