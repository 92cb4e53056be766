"""The paper's closed loop through the two archives with the fmpy master, against the
paper's claims and against an independent monolithic simulation (monolithic.py); and
ClosedLoop.fmu, both models in one archive, against the master's loop, in both standards.

The two standards are two sets of entry points into the same library, and the loops exchange
the same values at the same communication points, so the comparisons between them are bit
for bit: the bytes of every sample, which also tells -0.0 from 0.0."""

import numpy as np
import pytest

from smc_cosim import master
from smc_cosim.metrics import METRIC_KEYS, metrics, reference_metrics

from .. import runs
from ..runs import SCENARIOS, same_bits
from . import monolithic

CONTAINER = master.archive("ClosedLoop")


def switches(sigma: np.ndarray) -> int:
    return int(np.count_nonzero(np.diff(sigma)))


def test_every_scenario_is_named_versioned_and_runs_to_the_metrics_keys():
    assert {"paper-with-observer", "paper-without-observer", "mode-1-with-observer",
            "mode-1-without-observer", "random-dwell-with-observer"} <= set(SCENARIOS)
    for scenario in SCENARIOS.values():
        assert scenario.version >= 1 and scenario.description
    summary = metrics(runs.scenario("random-dwell-with-observer"))
    assert tuple(summary) == METRIC_KEYS
    sigma = runs.scenario("random-dwell-with-observer")["sigma"]
    assert np.count_nonzero(np.diff(sigma)) > 10, "the random law switches"


def test_without_switching_the_observer_holds_the_error_below_1e_minus_4_and_below_the_other():
    late = runs.scenario("mode-1-with-observer")["time"] >= 10.0
    with_observer = np.max(np.abs(runs.scenario("mode-1-with-observer")["e"][late]))
    without_observer = np.max(np.abs(runs.scenario("mode-1-without-observer")["e"][late]))
    assert with_observer < 1e-4
    assert with_observer < without_observer


@pytest.mark.parametrize("pair", [("paper-with-observer", "paper-without-observer"),
                                  ("mode-1-with-observer", "mode-1-without-observer")])
def test_the_observer_cuts_the_control_variation_below_a_fifth(pair):
    with_observer, without_observer = (metrics(runs.scenario(name))["u_total_variation_per_s"] for name in pair)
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
    result = runs.scenario(name)
    reference = monolithic.simulate(c, k_f, use_observer, switching)
    assert np.max(np.abs(result["theta"] - reference["theta"])) < 1e-6
    ours, theirs = metrics(result), monolithic.metrics(reference)
    for key, value in theirs.items():
        assert ours[key] == pytest.approx(value, rel=0.01), key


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
    assert np.array_equal(closed_loop_theta(values, 1e-3), runs.scenario(name)["theta"])


def test_a_long_communication_step_is_cut_into_fixed_steps_inside_the_closed_loop():
    # h = 10 ms is ten internal steps of 1 ms: the controller still samples every 1 ms
    theta = closed_loop_theta({}, 1e-2)
    assert np.max(np.abs(theta - runs.scenario("paper-with-observer")["theta"][::10])) < 1e-9


@pytest.mark.parametrize("name", ["paper-with-observer", "paper-without-observer", "random-dwell-with-observer"])
def test_the_tracking_measures_are_the_exact_ones_of_the_record_and_one_long_step_gives_them_too(name):
    result = runs.scenario(name)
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


@pytest.mark.parametrize("name", ["paper-with-observer", "random-dwell-with-observer"])
def test_a_clock_summed_step_by_step_gives_the_masters_tracking_measures(name):
    """The FMU Compliance Checker steps `t += h`, so its t = 2 is 1.99999999999989. The
    plant switches there and the controller's window opens there too: one same-instant
    tolerance for both, and the measures are those of the master's `t_k = k h`."""
    result = runs.scenario(name)
    scenario = SCENARIOS[name]
    loop = master.Slave(CONTAINER, "summed")
    try:
        loop.initialize(0.0, 20.0, {f"{component}.{variable}": value
                                    for component in ("plant", "controller")
                                    for variable, value in getattr(scenario, component).items()})
        t, h = 0.0, 1e-3
        for _ in range(20_000):
            loop.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
        assert t != 20.0, "the summed clock is off the grid, as the checker's is"
        for measure in ("e_rms", "e_abs_max", "u_variation_per_s"):
            assert loop.get(f"controller.{measure}") == pytest.approx(result[measure][-1], rel=1e-9), measure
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


@pytest.mark.parametrize(
    "name, expected_switches",
    [("paper-with-observer", 10), ("paper-without-observer", 10), ("random-dwell-with-observer", 31)],
)
def test_the_loop_through_fmu3slave_gives_the_fmi2_loops_theta_bit_for_bit(name, expected_switches):
    fmi2, fmi3 = runs.scenario(name, 2), runs.scenario(name, 3)
    assert (fmi2.settings["fmi_version"], fmi3.settings["fmi_version"]) == ("2.0", "3.0")
    assert fmi3.steps == 20_000 and fmi3.settings["step"] == 1e-3
    assert same_bits(fmi3["theta"], fmi2["theta"])
    assert fmi3.signals.keys() == fmi2.signals.keys()
    for signal in fmi2.signals:
        assert same_bits(fmi3[signal], fmi2[signal]), signal
    # the switching law reached the plant (through Int64 in FMI 3.0), and the loop tracks sin t
    assert switches(fmi3["sigma"]) == expected_switches
    assert np.max(np.abs(fmi3["e"][fmi3["time"] >= 10.0])) < 0.05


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
