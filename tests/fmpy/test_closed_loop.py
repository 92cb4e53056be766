"""The paper's closed loop through the two archives with the fmpy master, against the
paper's claims and against an independent monolithic simulation (monolithic.py)."""

import functools

import monolithic
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from smc_cosim import master, scenarios
from smc_cosim.metrics import METRIC_KEYS, metrics

SCENARIOS = scenarios.load()


@functools.cache
def run(name):
    scenario = SCENARIOS[name]
    return master.run(scenario.plant, scenario.controller, step=scenario.step, stop=scenario.stop)


def test_every_scenario_is_named_versioned_and_runs_to_the_metrics_keys():
    assert {"paper-with-observer", "paper-without-observer", "mode-1-with-observer",
            "mode-1-without-observer", "random-dwell-with-observer"} <= set(SCENARIOS)
    for scenario in SCENARIOS.values():
        assert scenario.version >= 1 and scenario.description
    summary = metrics(run("random-dwell-with-observer"))
    assert tuple(summary) == METRIC_KEYS
    sigma = run("random-dwell-with-observer")["sigma"]
    assert np.count_nonzero(np.diff(sigma)) > 10, "the random law switches"


def test_without_switching_the_observer_holds_the_error_below_1e_minus_4_and_below_the_other():
    late = run("mode-1-with-observer")["time"] >= 10.0
    with_observer = np.max(np.abs(run("mode-1-with-observer")["e"][late]))
    without_observer = np.max(np.abs(run("mode-1-without-observer")["e"][late]))
    assert with_observer < 1e-4
    assert with_observer < without_observer


@pytest.mark.parametrize("pair", [("paper-with-observer", "paper-without-observer"),
                                  ("mode-1-with-observer", "mode-1-without-observer")])
def test_the_observer_cuts_the_control_variation_below_a_fifth(pair):
    with_observer, without_observer = (metrics(run(name))["u_total_variation_per_s"] for name in pair)
    assert with_observer < without_observer / 5


@pytest.mark.parametrize(
    "name, c, k_f, use_observer, switching",
    [
        ("paper-with-observer", 2.5, 0.25, True, True),
        ("paper-without-observer", 2.85, 5.0, False, True),
        ("mode-1-with-observer", 2.5, 0.25, True, False),
    ],
)
def test_co_simulation_agrees_with_an_independent_monolithic_simulation(name, c, k_f, use_observer, switching):
    result = run(name)
    reference = monolithic.simulate(c, k_f, use_observer, switching)
    assert np.max(np.abs(result["theta"] - reference["theta"])) < 1e-6
    ours, theirs = metrics(result), monolithic.metrics(reference)
    for key, value in theirs.items():
        assert ours[key] == pytest.approx(value, rel=0.01), key


def test_master_rejects_a_run_that_is_not_a_whole_number_of_steps():
    with pytest.raises(ValueError, match="whole number of steps"):
        master.run(step=0.3, stop=1.0)


def test_master_reports_the_users_mistake_not_a_follow_up_error():
    with pytest.raises(KeyError, match="no variable 'tau_d'"):
        master.run(plant_values={"tau_d": 3.0}, stop=0.01)
    with pytest.raises(ValueError, match="the items are periodic, random, external"):
        master.run(plant_values={"switching_law": "sometimes"}, stop=0.01)

    # k1 h beyond what the observer can propagate: the first step fails, and that failure,
    # not the refused fmi2Terminate of an instance in state Error, reaches the caller
    with pytest.raises(FMICallException, match="fmi2DoStep failed with status 3") as failure:
        master.run(controller_values={"k1": 1e30}, stop=0.01)
    assert failure.value.function == "fmi2DoStep"


CONTAINER = master.ROOT / "dist" / "ClosedLoop.fmu"


def simulate_container_from_the_command_line(tmp_path, *start_values):
    """`fmpy simulate dist/ClosedLoop.fmu` exactly as a user's CI would run it."""
    import subprocess
    import sys
    from pathlib import Path

    from fmpy.util import read_csv

    output = tmp_path / "closed_loop.csv"
    fmpy = Path(sys.executable).parent / "fmpy"
    # fmpy writes a Boolean output as False/True, which its own read_csv cannot read back
    command = [str(fmpy), "simulate", str(CONTAINER), "--output-interval", "0.001",
               "--output-variables", "plant.theta", "plant.sigma", "--output-file", str(output)]
    if start_values:
        command += ["--start-values", *start_values]
    subprocess.run(command, check=True, capture_output=True)
    return read_csv(str(output))


def test_closed_loop_archive_validates():
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(CONTAINER)) == []


@pytest.mark.parametrize(
    "name, start_values",
    [
        ("paper-with-observer", ()),
        ("paper-without-observer",
         ("controller.c", "2.85", "controller.k_f", "5", "controller.use_observer", "false")),
    ],
)
def test_fmpy_simulate_on_the_closed_loop_gives_the_python_masters_theta(tmp_path, name, start_values):
    # fmpy simulate sums its communication points (t += h) where the master multiplies
    # (t_k = k h): the sampled references differ in the last bits, hence the tolerance
    container = simulate_container_from_the_command_line(tmp_path, *start_values)
    result = run(name)
    assert len(container) == len(result["time"])
    assert np.max(np.abs(container["plant.theta"] - result["theta"])) < 1e-9
    assert np.array_equal(container["plant.sigma"], result["sigma"])


def closed_loop_theta(values: dict, step: float, stop: float = 20.0) -> np.ndarray:
    """ClosedLoop.fmu stepped at t_k = k step, as the master steps the two archives."""
    slave = master.Slave(CONTAINER, "closed_loop")
    try:
        slave.initialize(0.0, stop, values)
        theta = [slave.fmu.getReal([slave.vr("plant.theta")])[0]]
        for k in range(int(round(stop / step))):
            slave.fmu.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
            theta.append(slave.fmu.getReal([slave.vr("plant.theta")])[0])
    finally:
        slave.free()
    return np.array(theta)


@pytest.mark.parametrize(
    "name, values",
    [
        ("paper-with-observer", {}),
        ("paper-without-observer", {"controller.c": 2.85, "controller.k_f": 5.0, "controller.use_observer": False}),
        ("random-dwell-with-observer", {"plant.switching_law": "random"}),
    ],
)
def test_the_closed_loop_fmu_runs_the_masters_loop_bit_for_bit(name, values):
    # one archive holding both models, coupled inside as the master couples the two
    assert np.array_equal(closed_loop_theta(values, 1e-3), run(name)["theta"])


def test_a_long_communication_step_is_cut_into_fixed_steps_inside_the_closed_loop():
    # h = 10 ms is ten internal steps of 1 ms: the controller still samples every 1 ms
    theta = closed_loop_theta({}, 1e-2)
    assert np.max(np.abs(theta - run("paper-with-observer")["theta"][::10])) < 1e-9


def test_fmpys_own_container_of_the_two_archives_runs_the_masters_loop(tmp_path):
    # fmpy's container applies its connections in order at the same communication point
    # (plant outputs to the controller, then u to the plant) and steps both: the master's order
    from fmpy import simulate_fmu

    from smc_cosim import container

    archive = container.build(tmp_path / "FmpyContainer.fmu")
    result = simulate_fmu(str(archive), stop_time=20.0, output_interval=1e-3)
    assert np.max(np.abs(result["plant.theta"] - run("paper-with-observer")["theta"])) < 1e-9


def test_the_runner_writes_metrics_time_series_figures_and_a_summary_of_every_run(tmp_path):
    import json
    import subprocess
    import sys

    from smc_cosim.cli import read_time_series

    def runner(*arguments):
        subprocess.run([sys.executable, "-m", "smc_cosim", "--results", str(tmp_path), *arguments],
                       check=True, capture_output=True, cwd=master.ROOT)

    runner("--scenario", "mode-1-with-observer", "--stop", "1", "--set", "controller.k_f=0.5")
    # the overrides name the run, which leaves the scenario's own results alone
    name = "mode-1-with-observer+controller.k_f=0.5+stop=1.0"
    written = tmp_path / name
    summary = json.loads((written / "metrics.json").read_text())
    assert tuple(summary) == METRIC_KEYS
    settings = json.loads((written / "scenario.json").read_text())
    assert (settings["scenario"], settings["version"]) == ("mode-1-with-observer", 1)
    assert settings["overrides"] == {"controller.k_f": 0.5, "stop": 1.0}
    assert settings["effective"]["controller"]["k_f"] == 0.5
    for figure in ("switching_signal", "tracking", "tracking_error", "control_input", "disturbance_estimate"):
        assert (written / f"{figure}.png").stat().st_size > 1000
    # the time series reads back to the run's own doubles, and holds every signal
    scenario = SCENARIOS["mode-1-with-observer"]
    again = master.run(scenario.plant, {**scenario.controller, "k_f": 0.5}, stop=1.0)
    series = read_time_series(written / "timeseries.csv")
    assert series.keys() == again.signals.keys()
    for signal, values in again.signals.items():
        assert np.array_equal(series[signal], values), signal
    assert metrics(again) | {"wall_seconds": None} == summary | {"wall_seconds": None}
    # a later run of another scenario keeps the first in the comparison
    runner("--scenario", "mode-1-without-observer", "--stop", "1")
    table = (tmp_path / "comparison" / "summary.md").read_text()
    assert f"| {name} |" in table and "| mode-1-without-observer+stop=1.0 |" in table


def test_a_run_leaves_no_extracted_archive_behind_whether_it_succeeds_or_is_refused(tmp_path, monkeypatch):
    import re
    import tempfile
    import zipfile

    extracted = tmp_path / "extracted"
    extracted.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(extracted))
    master.run(stop=0.01)
    assert not any(extracted.iterdir())
    with pytest.raises(FMICallException):
        master.run(controller_values={"c": -1.0}, stop=0.01)
    assert not any(extracted.iterdir())
    # an archive whose library refuses to instantiate it: its GUID is not the binary's
    plant = master.archive("SwitchedManipulator")
    stranger = tmp_path / "SwitchedManipulator.fmu"
    with zipfile.ZipFile(plant) as source, zipfile.ZipFile(stranger, "w") as target:
        for item in source.infolist():
            data = source.read(item)
            if item.filename == "modelDescription.xml":
                data = re.sub(rb'guid="[^"]*"', b'guid="{00000000-0000-0000-0000-000000000000}"', data)
            target.writestr(item, data)
    with pytest.raises(Exception, match="instantiate"):
        master.run(stop=0.01, plant_fmu=stranger)
    assert not any(extracted.iterdir())


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize("coupling", master.COUPLINGS)
def test_the_plain_fmpy_path_gives_the_fast_paths_numbers_bit_for_bit(fmi, coupling):
    values = ({"switching_law": "random", "tau_a": 0.5, "seed": 3}, {"u_max": 1.0})
    fast = master.run(*values, stop=4.0, coupling=coupling, fmi=fmi)
    plain = master.run(*values, stop=4.0, coupling=coupling, fmi=fmi, fast=False)
    assert plain.signals.keys() == fast.signals.keys()
    for signal in fast.signals:
        assert np.array_equal(plain[signal], fast[signal]), signal
    assert np.count_nonzero(np.diff(fast["sigma"])) > 3 and fast["u_saturated"].any()


@pytest.mark.parametrize("name", ["paper-with-observer", "paper-without-observer", "random-dwell-with-observer"])
def test_the_tracking_measures_are_the_exact_ones_of_the_record_and_one_long_step_gives_them_too(name):
    result = run(name)
    from smc_cosim.sweep import reference_metrics

    exact = reference_metrics(result["time"], result["e"], result["u"], monitor_start=2.0)
    for measure, value in exact.items():
        assert result[measure][-1] == pytest.approx(value, rel=1e-15, abs=0), measure
        # before the settle time nothing is counted
        assert result[measure][result["time"] < 2.0].max() == 0.0
    scenario = SCENARIOS[name]
    loop = master.Slave(CONTAINER, "one_step")
    try:
        loop.initialize(0.0, 20.0, {f"{component}.{variable}": value
                                    for component in ("plant", "controller")
                                    for variable, value in getattr(scenario, component).items()})
        loop.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=20.0)
        for measure in exact:
            assert loop.get(f"controller.{measure}") == result[measure][-1], measure
        assert loop.get("plant.theta") == result["theta"][-1]
    finally:
        loop.free()


@pytest.mark.parametrize("coupling", master.COUPLINGS)
@pytest.mark.parametrize("plant_values", [{}, {"plant_model": 2}], ids=["lumped", "physical"])
def test_the_record_holds_the_torque_the_plant_was_driven_with(coupling, plant_values):
    """The plant archive alone, driven by the recorded u, retraces the recorded theta bit for
    bit: what the record shows as u is what went along the connection, in both couplings
    (Jacobi's u of the previous measurements), although the physical plant's f is read
    again after u is set."""
    result = master.run(plant_values, {}, stop=2.0, coupling=coupling)
    plant = master.Slave(master.archive("SwitchedManipulator", 2), "replay")
    try:
        plant.initialize(0.0, 2.0, plant_values)
        theta, f = [plant.get("theta")], [plant.get("f")]
        for k, u in enumerate(result["u"][:-1]):
            plant.set("u", float(u))
            f[-1] = plant.get("f")
            plant.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
            theta.append(plant.get("theta"))
            f.append(plant.get("f"))
    finally:
        plant.free()
    assert np.array_equal(np.array(theta), result["theta"])
    # f of a point is that of the point's u, but for the last point, whose u went nowhere
    assert np.array_equal(np.array(f[:-1]), result["f"][:-1])
