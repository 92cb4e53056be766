"""fmi-sim (the fmi crate's command-line simulator, tests/fmpy/fmi_sim.py) on the FMI 3.0
archives of dist/fmi3/, against the FMI 2.0 archives of the same names.

Its model-description schema (fmi-schema 0.8.0) has no Enumeration variables and drops them
without a word, so `--init-values switching_law=...` names no variable; the first test pins
that, so that it fails when fmi-sim changes, and the switching law is set through
`switching_law_code`, the Int32 twin of the Enumeration. (The same schema refuses a `unit`
on a Float64 variable, which FMI 3.0 allows; our descriptions state units through a
Float64Type named after the unit, as the Reference FMUs do, and fmi-sim runs the archives as
packaged.)

fmi-sim's FMI 3.0 loop (sim/fmi3/cs.rs) steps from t_k = k h to t_(k+1) = (k + 1) h, that is
by (k + 1) h - k h, where its FMI 2.0 loop (sim/fmi2/cs.rs) steps by h: the two runs do not
make the same calls, and part by that rounding (3.5e-12 rad in the closed loop's theta). The
FMI 2.0 run that makes the same calls is the FMI 2.0 archive in fmpy's FMU2Slave stepped as
fmi-sim's FMI 3.0 loop steps, and that one agrees bit for bit; fmi-sim's own FMI 2.0 run to
1e-9, as fmpy.simulate_fmu does in test_fmi_sim.py."""

from __future__ import annotations

import os
import subprocess
from dataclasses import dataclass
from pathlib import Path

import fmi_sim
import numpy as np
import pytest
from conftest import DIST, archive
from test_fmi_sim import fmpy_with_fmi_sims_calls

STOP = 20.0
H = 1e-3
STEPS = round(STOP / H)
# fmi-sim's FMI 3.0 run against its FMI 2.0 run, whose steps are h, not (k + 1) h - k h
FMI2_RUN_TOLERANCE = 1e-9
MODELS = ("SwitchedManipulator", "SmcDoController", "ClosedLoop")
# the module that fmi-sim's log record of an FMU's fmi3 logger callback carries
FMI3_LOG_MODULE = "fmu"

# name: (model, start values set by --init-values, inputs held constant from a CSV input file),
# the cases of test_fmi_sim.py with the switching law through its Int32 twin
CASES = {
    "plant-defaults": ("SwitchedManipulator", {}, {}),
    "plant-u-as-start-value": ("SwitchedManipulator", {"u": 0.7}, {}),
    "plant-random-law-code": ("SwitchedManipulator", {"switching_law_code": 2}, {"u": 0.7}),
    # the physical plant and four modes, through the Integer twins of the Enumerations
    "plant-physical-code": ("SwitchedManipulator", {"plant_model_code": 2}, {"u": 0.7}),
    "plant-four-modes-random": ("SwitchedManipulator", {"n_modes": 4, "switching_law_code": 2}, {"u": 0.7}),
    "plant-external-law-code": ("SwitchedManipulator", {"switching_law_code": 3}, {"u": 0.7, "mode_in": 2}),
    "controller-defaults": ("SmcDoController", {}, {}),
    "controller-internal-reference": ("SmcDoController", {}, {"theta": 0.25, "omega": 0.5}),
    "controller-external-reference": (
        "SmcDoController",
        {"internal_reference": False, "use_observer": False},
        {"theta": 0.2, "omega": 0.7, "sigma": 2, "r": 0.3, "r_dot": 0.9, "r_ddot": -0.4},
    ),
    "closed-loop-defaults": ("ClosedLoop", {}, {}),
    "closed-loop-without-observer": (
        "ClosedLoop",
        {"controller.c": 2.85, "controller.k_f": 5.0, "controller.use_observer": False},
        {},
    ),
}


def fmi3_archive(model: str) -> Path:
    path = DIST / "fmi3" / f"{model}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-package` first")
    return path


def run_fmi_sim(fmu: Path, workdir: Path, *arguments: str) -> subprocess.CompletedProcess:
    """fmi-sim on `fmu` for 1 s, whatever it answers."""
    command = [str(fmi_sim.binary()), "--model", str(fmu), "-o", str(workdir / "result.csv")]
    command += ["co-simulation", "--output-interval", "0.001", "-s", "0", "-f", "1", *arguments]
    environment = dict(os.environ, RUST_LOG="info", RUST_BACKTRACE="0")
    return subprocess.run(command, capture_output=True, text=True, env=environment, timeout=60)


def test_fmi_sim_knows_no_enumeration_variable(tmp_path):
    path = fmi3_archive("SwitchedManipulator")
    run = run_fmi_sim(path, tmp_path, "--init-values", "switching_law=2")
    assert run.returncode == 1
    assert "Invalid variable name: switching_law." in run.stderr, run.stderr
    # its Int32 twin is there
    assert run_fmi_sim(path, tmp_path, "--init-values", "switching_law_code=2").returncode == 0


@dataclass
class Case:
    model: str
    start_values: dict
    inputs: dict
    run: fmi_sim.Run


@pytest.fixture(scope="module", params=list(CASES))
def case(request, tmp_path_factory) -> Case:
    """One fmi-sim run per case, shared by the tests that check it."""
    model, start_values, inputs = CASES[request.param]
    workdir = tmp_path_factory.mktemp(request.param)
    run = fmi_sim.simulate(fmi3_archive(model), workdir, start_values, inputs, STOP, H)
    return Case(model, start_values, inputs, run)


def fmi2_with_fmi_sims_fmi3_calls(model: str, start_values: dict, inputs: dict) -> dict[str, np.ndarray]:
    """The FMI 2.0 archive in fmpy's FMU2Slave, called as fmi-sim 0.7 calls an FMI 3.0 one:
    as test_fmi_sim.py calls it, but stepping by (k + 1) h - k h."""
    return fmpy_with_fmi_sims_calls(model, start_values, inputs, step_of=lambda k: (k + 1) * H - k * H)


def test_fmi_sim_prints_no_warning_or_error(case):
    assert case.run.problems() == [], "\n".join(case.run.log)
    # the FMU's own log, through the fmi3 logger callback, says which standard it was entered by
    fmu_log = [line for line in case.run.log if f" [{FMI3_LOG_MODULE}] " in line]
    assert any(" instantiated " in line and "through FMI 3.0" in line for line in fmu_log), "\n".join(case.run.log)


def test_fmi_sim_agrees_bit_for_bit_with_the_fmi2_archive_making_the_same_calls(case):
    expected = fmi2_with_fmi_sims_fmi3_calls(case.model, case.start_values, case.inputs)
    assert set(case.run.columns) == set(expected)
    for name, column in expected.items():
        ours = case.run.columns[name]
        assert ours.shape == column.shape and ours.tobytes() == column.tobytes(), name


def test_fmi_sim_agrees_with_its_own_fmi2_run(case, tmp_path):
    fmi2 = fmi_sim.simulate(archive(case.model), tmp_path, case.start_values, case.inputs, STOP, H)
    assert set(case.run.columns) == set(fmi2.columns)
    for name, theirs in fmi2.columns.items():
        ours = case.run.columns[name]
        assert ours.shape == theirs.shape == (STEPS + 1,), name
        if name.endswith("sigma"):
            # the mode must not switch a step apart
            np.testing.assert_array_equal(ours, theirs, err_msg=name)
        else:
            assert np.max(np.abs(ours - theirs)) < FMI2_RUN_TOLERANCE, name
