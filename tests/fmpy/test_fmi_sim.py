"""fmi-sim (the fmi crate's command-line simulator, tests/fmpy/fmi_sim.py) on each archive
alone against fmpy, and on dist/ClosedLoop.fmu against the Gauss-Seidel master.

fmi-sim steps from t_k = k h by exactly h. fmpy.simulate_fmu steps from the same t_k to
t_(k+1) = (k + 1) h, that is by (k + 1) h - k h, which is h give or take an ulp of t. The
models integrate over the step they are given, so the two runs part by that rounding: up to
7.8e-13 in the plant's theta and 2.2e-10 in the controller's f_hat, whose observer (gains 1200
and 250) is the most sensitive to it. Hence two references: fmpy making fmi-sim's own calls,
which must agree bit for bit, and fmpy.simulate_fmu, to 1e-9."""

from __future__ import annotations

import shutil
from dataclasses import dataclass

import fmi_sim
import numpy as np
import pytest
from conftest import DIST, archive
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from smc_cosim import master

STOP = 20.0
H = 1e-3
STEPS = round(STOP / H)
# fmi-sim against fmpy.simulate_fmu, whose step is (k + 1) h - k h (see the module's text)
SIMULATE_FMU_TOLERANCE = 1e-9

# name: (model, start values set by --init-values, inputs held constant from a CSV input file)
CASES = {
    "plant-defaults": ("SwitchedManipulator", {}, {}),
    # an input's start value, never overwritten as no input file is given
    "plant-u-as-start-value": ("SwitchedManipulator", {"u": 0.7}, {}),
    "plant-random-law": ("SwitchedManipulator", {"switching_law": 2}, {"u": 0.7}),
    "plant-random-law-code": ("SwitchedManipulator", {"switching_law_code": 2}, {"u": 0.7}),
    # the physical plant and four modes, through the Integer twins of the Enumerations
    "plant-physical-code": ("SwitchedManipulator", {"plant_model_code": 2}, {"u": 0.7}),
    "plant-four-modes-random": ("SwitchedManipulator", {"n_modes": 4, "switching_law_code": 2}, {"u": 0.7}),
    "plant-external-law": ("SwitchedManipulator", {"switching_law": 3}, {"u": 0.7, "mode_in": 2}),
    "controller-defaults": ("SmcDoController", {}, {}),
    "controller-internal-reference": ("SmcDoController", {}, {"theta": 0.25, "omega": 0.5}),
    "controller-external-reference": (
        "SmcDoController",
        {"internal_reference": False, "use_observer": False},
        {"theta": 0.2, "omega": 0.7, "sigma": 2, "r": 0.3, "r_dot": 0.9, "r_ddot": -0.4},
    ),
}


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
    run = fmi_sim.simulate(archive(model), tmp_path_factory.mktemp(request.param), start_values, inputs, STOP, H)
    return Case(model, start_values, inputs, run)


def fmpy_with_fmi_sims_calls(model: str, start_values: dict, inputs: dict,
                             step_of=lambda k: H) -> dict[str, np.ndarray]:
    """The archive in fmpy's FMU2Slave, called as fmi-sim 0.7 calls it: start values and
    inputs before fmi2SetupExperiment, the inputs again before each fmi2DoStep(k h,
    step_of(k)), the outputs read at the start and after each step. Its FMI 2.0 loop steps by
    h; test_fmi_sim_fmi3.py passes the steps of its FMI 3.0 loop."""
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


def test_fmi_sim_prints_no_warning_or_error(case):
    assert case.run.problems() == [], "\n".join(case.run.log)
    # the FMU's own log reaches fmi-sim's stderr, so a warning of ours would be seen there
    assert any(" instantiated " in line for line in case.run.fmu_log()), "\n".join(case.run.log)


def test_fmi_sim_agrees_bit_for_bit_with_fmpy_making_the_same_calls(case):
    expected = fmpy_with_fmi_sims_calls(case.model, case.start_values, case.inputs)
    assert set(case.run.columns) == set(expected)
    for name, column in expected.items():
        np.testing.assert_array_equal(case.run.columns[name], column, err_msg=name)


def test_fmi_sim_agrees_with_fmpy_simulate_fmu(case):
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


CLOSED_LOOP = DIST / "ClosedLoop.fmu"


# (fmpy's container of the two archives, smc_cosim.container, is refused by fmi-sim 0.7:
# `unknown field "canHandleMultipleSetPerTimeInstant"`, an attribute fmpy writes on outputs)
def test_fmi_sim_runs_the_closed_loop_fmu_as_the_gauss_seidel_master(tmp_path):
    run = fmi_sim.simulate(CLOSED_LOOP, tmp_path, stop=STOP, interval=H)
    assert run.problems() == [], "\n".join(run.log)
    expected = master.run({"switching_law": "periodic"}, {})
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
