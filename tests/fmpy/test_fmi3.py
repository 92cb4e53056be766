"""The FMI 3.0 archives of dist/fmi3/ in the loops the FMI 2.0 ones run: the fmpy master
through FMU3Slave, fmpy's container of the two FMI 3.0 archives, dist/fmi3/ClosedLoop.fmu under
fmpy.simulate_fmu, and the FMU state through FMI 3.0's get, serialize, deserialize and set.

The two standards are two sets of entry points into the same library, and the loops exchange
the same values at the same communication points, so the comparisons are bit for bit: the
bytes of every sample, which also tells -0.0 from 0.0."""

import functools
import json
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.util import read_csv
from fmpy.validation import validate_fmu

from smc_cosim import container, master, scenarios

SCENARIOS = scenarios.load()
FMPY = Path(sys.executable).parent / "fmpy"
WITHOUT_OBSERVER = {"controller.c": 2.85, "controller.k_f": 5.0, "controller.use_observer": False}


@functools.cache
def run(name: str, fmi: int) -> master.Result:
    scenario = SCENARIOS[name]
    return master.run(scenario.plant, scenario.controller, step=scenario.step, stop=scenario.stop, fmi=fmi)


def same_bits(ours: np.ndarray, theirs: np.ndarray) -> bool:
    ours, theirs = np.asarray(ours), np.asarray(theirs)
    return ours.dtype == theirs.dtype and ours.shape == theirs.shape and ours.tobytes() == theirs.tobytes()


def switches(sigma: np.ndarray) -> int:
    return int(np.count_nonzero(np.diff(sigma)))


def test_the_master_opens_each_archive_in_the_standard_it_declares():
    for fmi, slave_class, getter in ((2, FMU2Slave, "fmi2GetReal"), (3, FMU3Slave, "fmi3GetFloat64")):
        path = master.archive("SwitchedManipulator", fmi)
        assert read_model_description(str(path)).fmiVersion == f"{fmi}.0"
        slave = master.Slave(path, "plant")
        try:
            assert type(slave.fmu) is slave_class
            assert slave.c_function_name("Get", "theta") == getter
        finally:
            slave.free()


def test_fmi3_sets_an_enumeration_through_int64_which_the_fmu_refuses_as_int32():
    slave = master.Slave(master.archive("SwitchedManipulator", 3), "plant")
    try:
        law = slave.vr("switching_law")
        slave.set("switching_law", "random")
        assert slave.fmu.getInt64([law]) == [2]
        with pytest.raises(FMICallException, match="fmi3SetInt32"):
            slave.fmu.setInt32([law], [1])
    finally:
        slave.free(terminate=False)


@pytest.mark.parametrize(
    "name, expected_switches",
    [("paper-with-observer", 10), ("paper-without-observer", 10), ("random-dwell-with-observer", 31)],
)
def test_the_loop_through_fmu3slave_gives_the_fmi2_loops_theta_bit_for_bit(name, expected_switches):
    fmi2, fmi3 = run(name, 2), run(name, 3)
    assert (fmi2.settings["fmi_version"], fmi3.settings["fmi_version"]) == ("2.0", "3.0")
    assert fmi3.steps == 20_000 and fmi3.settings["step"] == 1e-3
    assert same_bits(fmi3["theta"], fmi2["theta"])
    assert fmi3.signals.keys() == fmi2.signals.keys()
    for signal in fmi2.signals:
        assert same_bits(fmi3[signal], fmi2[signal]), signal
    # the switching law reached the plant (through Int64 in FMI 3.0), and the loop tracks sin t
    assert switches(fmi3["sigma"]) == expected_switches
    assert np.max(np.abs(fmi3["e"][fmi3["time"] >= 10.0])) < 0.05


def test_a_failed_fmi3_step_is_the_error_the_caller_sees():
    # k1 h beyond what the observer can propagate, as for FMI 2.0 in test_closed_loop.py
    with pytest.raises(FMICallException, match="fmi3DoStep failed with status 3") as failure:
        master.run(controller_values={"k1": 1e30}, stop=0.01, fmi=3)
    assert failure.value.function == "fmi3DoStep"


def fmpy_simulate(archive: Path, output: Path, *start_values: str) -> np.ndarray:
    """`fmpy simulate` from the command line, every communication point at 1 ms."""
    command = [str(FMPY), "simulate", str(archive), "--stop-time", "20",
               "--output-interval", "0.001", "--output-file", str(output)]
    if start_values:
        command += ["--start-values", *start_values]
    subprocess.run(command, check=True, capture_output=True)
    return read_csv(str(output))


@pytest.fixture(scope="module")
def fmi3_container(tmp_path_factory) -> Path:
    return container.build(tmp_path_factory.mktemp("container") / "FmpyContainer.fmu", fmi=3)


def test_fmpys_container_of_the_fmi3_archives_is_a_valid_fmi3_fmu_of_fmi3_components(fmi3_container):
    description = read_model_description(str(fmi3_container))
    assert description.fmiVersion == "3.0"
    assert validate_fmu(str(fmi3_container)) == []
    with zipfile.ZipFile(fmi3_container) as archive:
        configuration = json.loads(archive.read("resources/container.json"))
        assert "binaries/x86_64-linux/container_fmu.so" in archive.namelist()
    assert [c["fmiMajorVersion"] for c in configuration["components"]] == ["3", "3"]
    # the plant's switching law, an FMI 3.0 Enumeration, goes through the container as Int64
    types = {v.name: v.type for v in description.modelVariables}
    assert (types["time"], types["plant.switching_law"], types["plant.sigma"]) == ("Float64", "Int64", "Int32")


@pytest.mark.parametrize(
    "name, start_values",
    [
        ("paper-with-observer", ()),
        ("paper-without-observer",
         ("controller.c", "2.85", "controller.k_f", "5", "controller.use_observer", "false")),
    ],
)
def test_fmpys_container_of_the_fmi3_archives_runs_the_fmi3_masters_loop_bit_for_bit(
        fmi3_container, tmp_path, name, start_values):
    # The container moves its connections in the master's order (plant outputs to the
    # controller, then u to the plant) after each fixed step of 1 ms, and steps its components
    # at its own clock, which is start + n h (its components' call log shows
    # currentCommunicationPoint = 0.999 at n = 999, where a running sum reaches
    # 0.9990000000000008): the master's t_k = k h. fmpy's own running sum only chooses when to
    # ask for the next 1 ms, so no sample differs, and the CSV (Python's repr) keeps every bit.
    result = fmpy_simulate(fmi3_container, tmp_path / "container.csv", *start_values)
    loop = run(name, 3)
    assert len(result) == len(loop["time"]) == 20_001
    assert same_bits(result["plant.theta"], loop["theta"])
    for outer, signal in (("plant.omega", "omega"), ("plant.f", "f"), ("controller.u", "u"),
                          ("controller.e", "e"), ("controller.s", "s"), ("controller.f_hat", "f_hat")):
        assert same_bits(result[outer], loop[signal]), outer
    assert np.array_equal(result["plant.sigma"], loop["sigma"])


@pytest.mark.parametrize(
    "name, start_values",
    [
        ("paper-with-observer", {}),
        ("paper-without-observer", WITHOUT_OBSERVER),
        ("random-dwell-with-observer", {"plant.switching_law": 2}),
    ],
)
def test_the_fmi3_closed_loop_under_simulate_fmu_gives_the_fmi2_ones_results_bit_for_bit(name, start_values):
    results = {
        fmi: simulate_fmu(str(master.archive("ClosedLoop", fmi)), stop_time=20.0, output_interval=1e-3,
                          start_values=dict(start_values))
        for fmi in (2, 3)
    }
    assert results[3].dtype.names == results[2].dtype.names
    assert "plant.theta" in results[3].dtype.names and len(results[3]) == 20_001
    for column in results[2].dtype.names:
        assert same_bits(results[3][column], results[2][column]), column
    # the start values took effect: the run is the scenario's (fmpy sums t += h where the
    # master multiplies, hence no more than the rounding of the sampled reference)
    assert np.max(np.abs(results[3]["plant.theta"] - run(name, 2)["theta"])) < 1e-9


def theta_and_sigma_over(slave: master.Slave, first: int, last: int, step: float) -> np.ndarray:
    """Steps from t_first to t_last, as the master steps, recording theta and sigma after each."""
    theta, sigma = slave.vr("plant.theta"), slave.vr("plant.sigma")
    record = []
    for k in range(first, last):
        # False: the state is set back to an earlier time below
        slave.fmu.doStep(k * step, step, noSetFMUStatePriorToCurrentPoint=False)
        record.append((slave.fmu.getFloat64([theta])[0], slave.fmu.getInt32([sigma])[0]))
    return np.array(record)


def test_an_fmi3_fmu_state_serialized_and_restored_reruns_the_uninterrupted_steps_bit_for_bit():
    path = master.archive("ClosedLoop", 3)
    # the random law: the state carries the switching signal's draws and token bucket too
    values, step, split, end = {"plant.switching_law": "random"}, 1e-3, 5_000, 10_000
    uninterrupted = master.Slave(path, "uninterrupted")
    restored = master.Slave(path, "restored")
    try:
        for slave in (uninterrupted, restored):
            slave.initialize(0.0, end * step, values)
        theta_and_sigma_over(uninterrupted, 0, split, step)
        at_split = uninterrupted.get("plant.theta")
        state = uninterrupted.fmu.getFMUState()
        serialized = uninterrupted.fmu.serializeFMUState(state)
        uninterrupted.fmu.freeFMUState(state)
        expected = theta_and_sigma_over(uninterrupted, split, end, step)
        assert switches(expected[:, 1]) > 0, "the rerun crosses switching instants"

        # into another instance, which is still at t = 0
        assert restored.get("plant.theta") == 0.0 != at_split
        state = restored.fmu.deserializeFMUState(serialized)
        assert restored.fmu.serializeFMUState(state) == serialized
        restored.fmu.setFMUState(state)
        restored.fmu.freeFMUState(state)
        assert restored.get("plant.theta") == at_split
        assert same_bits(theta_and_sigma_over(restored, split, end, step), expected)

        # and back in time in the instance it came from
        state = uninterrupted.fmu.deserializeFMUState(serialized)
        uninterrupted.fmu.setFMUState(state)
        uninterrupted.fmu.freeFMUState(state)
        assert same_bits(theta_and_sigma_over(uninterrupted, split, end, step), expected)
    finally:
        uninterrupted.free()
        restored.free()


def test_the_runner_takes_fmi_3_and_checks_its_metrics_against_the_fmi2_runs(tmp_path):
    def runner(fmi, results, *extra):
        return subprocess.run(
            [sys.executable, "-m", "smc_cosim", "--scenario", "paper-with-observer", "--stop", "2",
             "--fmi", str(fmi), "--results", str(results), *extra],
            capture_output=True, text=True, cwd=master.ROOT,
        )

    from smc_cosim.cli import RESULTS, default_results

    assert (default_results(2), default_results(3)) == (RESULTS, RESULTS / "fmi3")
    assert runner(2, tmp_path / "fmi2").returncode == 0
    same = runner(3, tmp_path / "fmi3", "--expect-metrics", str(tmp_path / "fmi2"))
    assert same.returncode == 0, same.stderr
    name = "paper-with-observer+stop=2.0"
    settings = json.loads((tmp_path / "fmi3" / name / "scenario.json").read_text())
    assert settings["fmi_version"] == "3.0"
    # a metric that differs is named
    written = tmp_path / "fmi2" / name / "metrics.json"
    metrics = json.loads(written.read_text())
    written.write_text(json.dumps({**metrics, "u_total_variation_per_s": 1.0}))
    other = runner(3, tmp_path / "other", "--expect-metrics", str(tmp_path / "fmi2"))
    assert other.returncode != 0
    assert f"{name}: u_total_variation_per_s = " in other.stderr
