"""fmi-sim (the fmi crate's command-line simulator, tests/fmpy/runners/fmi_sim.py) on each
archive alone, of both standards, against fmpy, and on dist/ClosedLoop.fmu against the
Gauss-Seidel master.

fmi-sim's FMI 2.0 loop (sim/fmi2/cs.rs) steps from t_k = k h by exactly h; its FMI 3.0 loop
(sim/fmi3/cs.rs) and fmpy.simulate_fmu step from the same t_k to t_(k+1) = (k + 1) h, that
is by (k + 1) h - k h, which is h give or take an ulp of t. The models integrate over the
step they are given, so runs that step differently part by that rounding: up to 7.8e-13 in
the plant's theta and 2.2e-10 in the controller's f_hat, whose observer (gains 1200 and 250)
is the most sensitive to it (3.5e-12 rad in the closed loop's theta). Hence the references:
the FMI 2.0 archive in fmpy making fmi-sim's own calls, stepped as fmi-sim's loop of that
standard steps, which must agree bit for bit; fmpy.simulate_fmu against the FMI 2.0 runs and
fmi-sim's own FMI 2.0 run against the FMI 3.0 ones, to 1e-9.

fmi-sim's FMI 3.0 model-description schema (fmi-schema 0.8.0) has no Enumeration variables
and drops them without a word, so `--init-values switching_law=...` names no variable there;
a test pins that, so that it fails when fmi-sim changes, and the FMI 3.0 cases set the
switching law through `switching_law_code`, the Int32 twin of the Enumeration. (The same
schema refuses a `unit` on a Float64 variable, which FMI 3.0 allows; our descriptions state
units through a Float64Type named after the unit, as the Reference FMUs do, and fmi-sim runs
the archives as packaged.)"""

from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import dataclass

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from .. import runs
from ..archives import archive
from ..runners import fmi_sim

STOP = 20.0
H = 1e-3
STEPS = round(STOP / H)
# fmi-sim's FMI 2.0 runs against fmpy.simulate_fmu, its FMI 3.0 runs against its FMI 2.0 runs:
# steps of h against steps of (k + 1) h - k h (see the module's text)
SIMULATE_FMU_TOLERANCE = 1e-9
FMI2_RUN_TOLERANCE = 1e-9
# FMI version -> the step fmi-sim's loop of that standard takes from t_k
FMI_SIM_STEPS = {2: lambda k: H, 3: lambda k: (k + 1) * H - k * H}

# name: (model, start values set by --init-values, inputs held constant from a CSV input file,
# the standards of the archives it runs); the FMI 3.0 runs set the switching law through its
# Int32 twin, the Enumeration being unknown to fmi-sim there
CASES = {
    "plant-defaults": ("SwitchedManipulator", {}, {}, (2, 3)),
    # an input's start value, never overwritten as no input file is given
    "plant-u-as-start-value": ("SwitchedManipulator", {"u": 0.7}, {}, (2, 3)),
    "plant-random-law": ("SwitchedManipulator", {"switching_law": 2}, {"u": 0.7}, (2,)),
    "plant-random-law-code": ("SwitchedManipulator", {"switching_law_code": 2}, {"u": 0.7}, (2, 3)),
    # the physical plant and four modes, through the Integer twins of the Enumerations
    "plant-physical-code": ("SwitchedManipulator", {"plant_model_code": 2}, {"u": 0.7}, (2, 3)),
    "plant-four-modes-random": ("SwitchedManipulator", {"n_modes": 4, "switching_law_code": 2}, {"u": 0.7}, (2, 3)),
    "plant-external-law": ("SwitchedManipulator", {"switching_law": 3}, {"u": 0.7, "mode_in": 2}, (2,)),
    "plant-external-law-code": ("SwitchedManipulator", {"switching_law_code": 3}, {"u": 0.7, "mode_in": 2}, (3,)),
    "controller-defaults": ("SmcDoController", {}, {}, (2, 3)),
    "controller-internal-reference": ("SmcDoController", {}, {"theta": 0.25, "omega": 0.5}, (2, 3)),
    "controller-external-reference": (
        "SmcDoController",
        {"internal_reference": False, "use_observer": False},
        {"theta": 0.2, "omega": 0.7, "sigma": 2, "r": 0.3, "r_dot": 0.9, "r_ddot": -0.4},
        (2, 3),
    ),
    # (through FMI 2.0, ClosedLoop.fmu is held to the master instead: the last test)
    "closed-loop-defaults": ("ClosedLoop", {}, {}, (3,)),
    "closed-loop-without-observer": (
        "ClosedLoop",
        {"controller.c": 2.85, "controller.k_f": 5.0, "controller.use_observer": False},
        {},
        (3,),
    ),
}


def cases(*standards: int):
    """The FMI version and the name of each case that runs in `standards`, as parameters."""
    return [
        pytest.param(fmi, name, id=f"fmi{fmi}-{name}")
        for name, (*_, runs_in) in CASES.items()
        for fmi in standards
        if fmi in runs_in
    ]


@dataclass
class Case:
    fmi: int
    model: str
    start_values: dict
    inputs: dict
    run: fmi_sim.Run


@pytest.fixture(scope="module")
def case_of(tmp_path_factory):
    """case_of(fmi, name): one fmi-sim run per case and standard, shared by the tests that
    check it."""
    made: dict[tuple[int, str], Case] = {}

    def case(fmi: int, name: str) -> Case:
        if (fmi, name) not in made:
            model, start_values, inputs, _ = CASES[name]
            workdir = tmp_path_factory.mktemp(f"fmi{fmi}-{name}")
            run = fmi_sim.simulate(archive(model, fmi), workdir, start_values, inputs, STOP, H)
            made[fmi, name] = Case(fmi, model, start_values, inputs, run)
        return made[fmi, name]

    return case


def fmpy_with_fmi_sims_calls(model: str, start_values: dict, inputs: dict, step_of) -> dict[str, np.ndarray]:
    """The FMI 2.0 archive in fmpy's FMU2Slave, called as fmi-sim 0.7 calls an archive: start
    values and inputs before fmi2SetupExperiment, the inputs again before each fmi2DoStep(k h,
    step_of(k)), the outputs read at the start and after each step."""
    path = str(archive(model))
    description = read_model_description(path)
    variables = {v.name: v for v in description.modelVariables}
    outputs = [v for v in description.modelVariables if v.causality == "output"]
    unzipped = extract(path)
    slave = FMU2Slave(
        guid=description.guid,
        unzipDirectory=unzipped,
        modelIdentifier=description.coSimulation.modelIdentifier,
        instanceName="fmpy",
    )

    def set_values(values: dict) -> None:
        for name, value in values.items():
            variable = variables[name]
            setter = {"Real": slave.setReal, "Boolean": slave.setBoolean}.get(variable.type, slave.setInteger)
            setter([variable.valueReference], [value])

    def read_outputs() -> list[float]:
        return [
            {"Real": slave.getReal, "Boolean": slave.getBoolean}.get(v.type, slave.getInteger)([v.valueReference])[0]
            for v in outputs
        ]

    slave.instantiate()
    try:
        set_values(start_values)
        set_values(inputs)
        slave.setupExperiment(startTime=0.0, stopTime=STOP)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        rows = [read_outputs()]
        for k in range(STEPS):
            set_values(inputs)
            slave.doStep(currentCommunicationPoint=k * H, communicationStepSize=step_of(k))
            rows.append(read_outputs())
        slave.terminate()
    finally:
        slave.freeInstance()  # unloads the library too
        shutil.rmtree(unzipped, ignore_errors=True)
    values = np.array(rows, dtype=float)
    return {"time": np.arange(STEPS + 1) * H, **{v.name: values[:, i] for i, v in enumerate(outputs)}}


def constant_input_table(inputs: dict) -> np.ndarray | None:
    """The inputs as fmpy's structured input table, constant over [0, STOP]."""
    if not inputs:
        return None
    dtype = [("time", np.float64)] + [
        (name, np.int32 if isinstance(value, int) else np.float64) for name, value in inputs.items()
    ]
    return np.array([(0.0, *inputs.values()), (STOP, *inputs.values())], dtype=dtype)


def run_fmi_sim(fmu, workdir, *arguments: str) -> subprocess.CompletedProcess:
    """fmi-sim on `fmu` for 1 s, whatever it answers."""
    command = [str(fmi_sim.binary()), "--model", str(fmu), "-o", str(workdir / "result.csv")]
    command += ["co-simulation", "--output-interval", "0.001", "-s", "0", "-f", "1", *arguments]
    environment = dict(os.environ, RUST_LOG="info", RUST_BACKTRACE="0")
    return subprocess.run(command, capture_output=True, text=True, env=environment, timeout=60)


def test_fmi_sim_knows_no_fmi3_enumeration_variable(tmp_path):
    path = archive("SwitchedManipulator", 3)
    run = run_fmi_sim(path, tmp_path, "--init-values", "switching_law=2")
    assert run.returncode == 1
    assert "Invalid variable name: switching_law." in run.stderr, run.stderr
    # its Int32 twin is there
    assert run_fmi_sim(path, tmp_path, "--init-values", "switching_law_code=2").returncode == 0


@pytest.mark.parametrize("fmi, name", cases(2, 3))
def test_fmi_sim_prints_no_warning_or_error(case_of, fmi, name):
    case = case_of(fmi, name)
    assert case.run.problems() == [], "\n".join(case.run.log)
    # the FMU's own log reaches fmi-sim's stderr, so a warning of ours would be seen there;
    # through FMI 3.0 it says which standard it was entered by
    entered = "" if case.fmi == 2 else "through FMI 3.0"
    assert any(" instantiated " in line and entered in line for line in case.run.fmu_log(case.fmi)), "\n".join(
        case.run.log
    )


@pytest.mark.parametrize("fmi, name", cases(2, 3))
def test_fmi_sim_agrees_bit_for_bit_with_the_fmi2_archive_making_the_same_calls(case_of, fmi, name):
    case = case_of(fmi, name)
    expected = fmpy_with_fmi_sims_calls(case.model, case.start_values, case.inputs, FMI_SIM_STEPS[case.fmi])
    assert set(case.run.columns) == set(expected)
    for name, column in expected.items():
        ours = case.run.columns[name]
        if case.fmi == 2:
            np.testing.assert_array_equal(ours, column, err_msg=name)
        else:
            assert ours.shape == column.shape and ours.tobytes() == column.tobytes(), name


@pytest.mark.parametrize("fmi, name", cases(2))
def test_fmi_sim_agrees_with_fmpy_simulate_fmu(case_of, fmi, name):
    case = case_of(fmi, name)
    result = simulate_fmu(
        str(archive(case.model)),
        step_size=H,
        output_interval=H,
        stop_time=STOP,
        start_values=case.start_values,
        input=constant_input_table(case.inputs),
    )
    assert set(case.run.columns) == set(result.dtype.names)
    assert len(result) == STEPS + 1
    for name in result.dtype.names:
        ours, theirs = case.run.columns[name], result[name].astype(float)
        if result.dtype[name].kind == "i":
            # an Integer output (the plant's mode) must not switch a step apart
            np.testing.assert_array_equal(ours, theirs, err_msg=name)
        else:
            assert np.max(np.abs(ours - theirs)) < SIMULATE_FMU_TOLERANCE, name


@pytest.mark.parametrize("fmi, name", cases(3))
def test_fmi_sim_agrees_with_its_own_fmi2_run(case_of, fmi, name, tmp_path):
    case = case_of(fmi, name)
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


# (fmpy's container of the two archives, tests/fmpy/runners/container.py, is refused by
# fmi-sim 0.7: `unknown field "canHandleMultipleSetPerTimeInstant"`, an attribute fmpy writes
# on outputs)
def test_fmi_sim_runs_the_closed_loop_fmu_as_the_gauss_seidel_master(tmp_path):
    run = fmi_sim.simulate(archive("ClosedLoop"), tmp_path, stop=STOP, interval=H)
    assert run.problems() == [], "\n".join(run.log)
    expected = runs.loop("gauss-seidel")
    assert len(run.columns["plant.theta"]) == STEPS + 1
    assert np.max(np.abs(run.columns["plant.theta"] - expected["theta"])) < 1e-9
    # every other output too: plant.omega is the master's omega, controller.u its u, ...
    # (with no limit set, u_demand is u and u_saturated false)
    unlimited = {"u_demand": "u"}
    for name, column in run.columns.items():
        signal = name.split(".")[-1]
        if signal == "u_saturated":
            assert not column.any(), name
            continue
        reference = expected[unlimited.get(signal, signal)]
        assert np.max(np.abs(column - reference)) < 1e-9, name


@pytest.mark.parametrize("fmi", [2, 3])
def test_fmi_sim_runs_the_closed_loop_as_model_exchange(tmp_path, fmi):
    # fmi-sim's forward Euler steps by the output interval: 1e-4 s, against the master's
    # loop at 1e-3 s on the millisecond grid (measured 1.6e-4 rad, as fmpy's and fmusim's
    # Euler)
    run = fmi_sim.simulate(archive("ClosedLoop", fmi), tmp_path, stop=STOP, interval=1e-4, interface="model-exchange")
    assert run.problems() == [], "\n".join(run.log)
    time, theta = run.columns["time"], run.columns["plant.theta"]
    on_the_grid = {}
    for i, t in enumerate(time):
        if abs(t / H - round(t / H)) < 1e-6:
            on_the_grid[round(t / H)] = i
    master = runs.loop("gauss-seidel")["theta"]
    steps = max(on_the_grid)
    assert steps >= STEPS - 1
    exchanged = theta[[on_the_grid[k] for k in range(steps + 1)]]
    assert np.max(np.abs(exchanged - master[: steps + 1])) <= 5e-4
