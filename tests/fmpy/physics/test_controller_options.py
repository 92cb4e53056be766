"""The controller's options of issue 11 (reaching laws, actuator limits, observer start and
per-mode observers) through the two archives with the fmpy master, against the independent
monolithic simulation (monolithic.py) written from the issue's semantics: the paper's loop
over 20 s at h = 1 ms with periodic switching, tau_D = 2 s."""

import functools

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException

from smc_cosim import master

from . import monolithic

STEP, STOP = 1e-3, 20.0
PLANT = {"switching_law": "periodic", "tau_D": 2.0}
NO_DISTURBANCE = {"f_offset1": 0.0, "f_offset2": 0.0, "f_amplitude1": 0.0, "f_amplitude2": 0.0}
WITH_OBSERVER = {"c": 2.5, "k_f": 0.25, "use_observer": True}
WITHOUT_OBSERVER = {"c": 2.85, "k_f": 5.0, "use_observer": False}
NO_LIMIT = monolithic.NO_LIMIT
# every new parameter at its start value, as the issue declares them
DEFAULTS = {
    "reaching_law": "sign", "phi": 0.05, "q": 0.0, "st_alpha": 1.5, "st_beta": 1.1,
    "u_min": -NO_LIMIT, "u_max": NO_LIMIT, "du_max": NO_LIMIT,
    "observer_init": "zero", "observer_mode": "single",
}

# theta to 1e-9 rad at every point. u = (c e' + r'' + b_i omega + f_hat + R(s)) / a_i: an error
# d in omega moves u by about b_i d / a_i ~ 2 d, and f_hat (gain k1 = 1200 on e' - x_hat) moves
# it by its own error / a_i; the bound on u is the same 1e-9 in N.m, on f_hat 1e-8 rad/s2.
THETA_TOLERANCE = 1e-9
U_TOLERANCE = 1e-9
F_HAT_TOLERANCE = 1e-8


def items(values: dict) -> tuple:
    return tuple(sorted(values.items()))


@functools.cache
def _cosimulation(controller: tuple, plant: tuple) -> master.Result:
    return master.run({**PLANT, **dict(plant)}, dict(controller), step=STEP, stop=STOP)


def cosimulation(controller: dict, plant: dict | None = None) -> master.Result:
    return _cosimulation(items(controller), items(plant or {}))


@functools.cache
def _reference(controller: tuple, plant: tuple) -> dict:
    options = dict(controller)
    gains = [options.pop(name) for name in ("c", "k_f", "use_observer")]
    plant = dict(plant)
    disturbance = {
        "f_offset": tuple(plant.get(f"f_offset{i}", monolithic.F_OFFSET[i - 1]) for i in (1, 2)),
        "f_amplitude": tuple(plant.get(f"f_amplitude{i}", monolithic.F_AMPLITUDE[i - 1]) for i in (1, 2)),
    }
    return monolithic.simulate(*gains, True, h=STEP, stop=STOP, tau_d=PLANT["tau_D"], **options, **disturbance)


def reference(controller: dict, plant: dict | None = None) -> dict:
    return _reference(items(controller), items(plant or {}))


def largest_differences(result, expected) -> dict:
    return {name: float(np.max(np.abs(result[name] - expected[name]))) for name in ("theta", "u", "f_hat", "x_hat")}


def assert_agrees(result, expected) -> dict:
    differences = largest_differences(result, expected)
    assert np.array_equal(result["sigma"], expected["sigma"])
    assert differences["theta"] < THETA_TOLERANCE, differences
    assert differences["u"] < U_TOLERANCE, differences
    assert differences["f_hat"] < F_HAT_TOLERANCE, differences
    return differences


def limiter_outputs(controller: dict, plant: dict | None = None) -> master.Result:
    """The same run through fmpy's own accessors (the master's plain path), which must give
    the fast path's numbers bit for bit."""
    plain = master.run({**PLANT, **(plant or {})}, controller, step=STEP, stop=STOP, fast=False)
    fast = cosimulation(controller, plant)
    assert plain.signals.keys() == fast.signals.keys()
    for signal in fast.signals:
        assert np.array_equal(plain[signal], fast[signal]), signal
    return plain


def test_the_options_are_declared_as_the_issue_says():
    declared = {v.name: v for v in read_model_description(str(master.archive("SmcDoController"))).modelVariables}
    for name, value in DEFAULTS.items():
        variable = declared[name]
        assert variable.causality == "parameter", name
        if isinstance(value, str):
            names = {int(item.value): item.name for item in variable.declaredType.items}
            assert names[int(variable.start)] == value, name
            assert variable.variability == "fixed", name
        else:
            assert float(variable.start) == value, name
            assert variable.variability == "tunable", name
    for name, names in (("reaching_law", monolithic.REACHING_LAWS), ("observer_init", monolithic.OBSERVER_INITS),
                        ("observer_mode", monolithic.OBSERVER_MODES)):
        declared_items = [(item.name, int(item.value)) for item in declared[name].declaredType.items]
        assert declared_items == [(item, value) for value, item in enumerate(names, start=1)], name
    assert declared["u_demand"].causality == declared["u_saturated"].causality == "output"
    assert declared["u_saturated"].type == "Boolean"


@pytest.mark.parametrize("gains", [WITH_OBSERVER, WITHOUT_OBSERVER], ids=["with-observer", "without-observer"])
def test_every_new_parameter_at_its_default_changes_nothing(gains):
    plain, explicit = cosimulation(gains), cosimulation({**gains, **DEFAULTS})
    for name in ("theta", "u", "f_hat", "x_hat"):
        assert np.array_equal(plain[name], explicit[name]), name
    outputs = limiter_outputs({**gains, **DEFAULTS})
    assert np.array_equal(outputs["u_demand"], outputs["u"])
    assert not outputs["u_saturated"].any()
    # the independent simulation too: its defaults are today's loop, bit for bit
    expected = reference(gains)
    explicit_reference = reference({**gains, **DEFAULTS})
    for name in monolithic.RECORDED:
        assert np.array_equal(expected[name], explicit_reference[name]), name
    assert np.array_equal(expected["u_demand"], expected["u"]) and not expected["u_saturated"].any()
    assert_agrees(plain, expected)


@pytest.mark.parametrize(
    "values",
    [{"phi": 0.0}, {"phi": 0.0, "reaching_law": "sign"}, {"q": -1.0}, {"st_alpha": -0.1}, {"st_beta": -0.1},
     {"u_min": 1.0, "u_max": 0.0}, {"du_max": 0.0}],
    ids=lambda values: ",".join(f"{name}={value}" for name, value in values.items()),
)
def test_an_invalid_option_is_refused_at_initialization(values):
    # phi > 0 is checked whatever the law
    with pytest.raises(FMICallException, match="fmi2ExitInitializationMode failed"):
        master.run(PLANT, {**WITH_OBSERVER, **values}, stop=0.01)


REACHING_LAWS = {
    "saturation": {"reaching_law": "saturation", "phi": 0.05},
    "tanh": {"reaching_law": "tanh", "phi": 0.05},
    "exponential": {"reaching_law": "exponential", "q": 5.0},
    "super_twisting": {"reaching_law": "super_twisting", "st_alpha": 1.5, "st_beta": 1.1},
}


@pytest.mark.parametrize("law", REACHING_LAWS)
def test_each_reaching_law_agrees_with_the_independent_simulation(law):
    controller = {**WITH_OBSERVER, **REACHING_LAWS[law]}
    result = cosimulation(controller)
    assert_agrees(result, reference(controller))
    # the option is in force: the loop is not the sign law's
    assert np.max(np.abs(result["u"] - cosimulation(WITH_OBSERVER)["u"])) > 1e-3


def test_a_range_limit_of_2_nm_without_observer_agrees_and_saturates_for_seconds():
    controller = {**WITHOUT_OBSERVER, "u_min": -2.0, "u_max": 2.0}
    result, expected = cosimulation(controller), reference(controller)
    assert_agrees(result, expected)
    outputs = limiter_outputs(controller)
    assert np.max(np.abs(result["u"])) == 2.0
    assert np.max(np.abs(outputs["u_demand"])) > 2.5
    assert np.max(np.abs(outputs["u_demand"] - expected["u_demand"])) < U_TOLERANCE
    assert np.array_equal(outputs["u_saturated"], outputs["u"] != outputs["u_demand"])
    assert np.array_equal(outputs["u_saturated"], expected["u_saturated"])
    assert np.count_nonzero(outputs["u_saturated"]) * STEP > 5.0
    # where it saturates, u is at a bound
    assert np.all(np.abs(outputs["u"][outputs["u_saturated"] == 1.0]) == 2.0)


def test_a_rate_limit_that_binds_agrees_and_holds_the_rate():
    du_max = 50.0
    controller = {**WITH_OBSERVER, "du_max": du_max}
    result, expected = cosimulation(controller), reference(controller)
    assert_agrees(result, expected)
    outputs = limiter_outputs(controller)
    assert np.max(np.abs(outputs["u_demand"] - expected["u_demand"])) < U_TOLERANCE
    assert np.max(np.abs(np.diff(result["u"]))) <= du_max * STEP * (1 + 1e-9)
    assert np.array_equal(outputs["u_saturated"], outputs["u"] != outputs["u_demand"])
    assert np.count_nonzero(outputs["u_saturated"]) * STEP > 3.0
    # the first step has no previous one: no limit there
    assert outputs["u"][0] == outputs["u_demand"][0]


@pytest.mark.parametrize("init", monolithic.OBSERVER_INITS)
def test_both_observer_starts_agree_with_the_independent_simulation(init):
    controller = {**WITH_OBSERVER, "observer_init": init}
    for plant in ({}, NO_DISTURBANCE):
        result, expected = cosimulation(controller, plant), reference(controller, plant)
        assert_agrees(result, expected)
        # from the first step on (t_0 is the next test's)
        assert np.max(np.abs(result["x_hat"][1:] - expected["x_hat"][1:])) < THETA_TOLERANCE


@pytest.mark.parametrize("init", monolithic.OBSERVER_INITS)
def test_x_hat_shows_the_observers_state_which_a_measured_start_sets_at_the_first_step(init):
    # at t_0 the output is x_hat_start = 0 either way; a measured start propagates from
    # e'(t_0) = r'(0) - omega(0) = 1, so x_hat(t_1) is near 1, not near 0
    controller = {**WITH_OBSERVER, "observer_init": init}
    result, expected = cosimulation(controller), reference(controller)
    assert result["x_hat"][0] == expected["x_hat"][0] == 0.0
    assert abs(result["x_hat"][1] - expected["x_hat"][1]) < 1e-12
    if init == "measured":
        assert abs(result["x_hat"][1] - 1.0) < 0.01
    else:
        assert result["x_hat"][1] < 0.5


def test_the_measured_observer_start_removes_the_start_up_peak_of_f_hat():
    # without disturbance f_hat's true value is 0: started at x_hat = 0 against e'(0) = 1,
    # the observer reads the innovation as a disturbance of several rad/s2
    start_up = cosimulation(WITH_OBSERVER)["time"] <= 0.1
    peak = {
        init: np.max(np.abs(cosimulation({**WITH_OBSERVER, "observer_init": init}, NO_DISTURBANCE)["f_hat"][start_up]))
        for init in monolithic.OBSERVER_INITS
    }
    assert peak["zero"] > 1.0
    assert peak["measured"] < peak["zero"] / 100


def test_per_mode_observers_agree_and_resume_the_held_estimate_after_a_switch():
    controller = {**WITH_OBSERVER, "observer_mode": "per_mode"}
    result, expected = cosimulation(controller), reference(controller)
    assert_agrees(result, expected)
    assert np.max(np.abs(result["x_hat"] - expected["x_hat"])) < THETA_TOLERANCE
    single = cosimulation(WITH_OBSERVER)
    switches = np.flatnonzero(np.diff(result["sigma"])) + 1
    # t = 2, 4, ..., 20 s: mode 2 from t = 2, back to mode 1 at 4, ..., at 20 s mode 1 again
    assert np.array_equal(switches, np.arange(1, 11) * 2000)
    left = {}  # mode -> the step at which the loop left it
    for k in switches:
        entered, previous = result["sigma"][k], result["sigma"][k - 1]
        left[previous] = k
        if entered not in left:
            # mode 2 never ran: its observer starts at f_hat_start
            assert entered == 2 and result["f_hat"][k] == 0.0
            continue
        # the estimate the law uses right after the switch is the one the mode's observer
        # had when the loop left it: propagated over the last step in that mode
        held = expected["f_hat_running"][left[entered]]
        assert expected["f_hat"][k] == held
        assert abs(result["f_hat"][k] - held) < F_HAT_TOLERANCE
        # one observer step from the last estimate shown in that mode, far from the other mode's
        assert abs(result["f_hat"][k] - result["f_hat"][left[entered] - 1]) < 1e-3
        assert abs(result["f_hat"][k] - single["f_hat"][k]) > 0.3
        # x_hat carries over (e' is continuous)
        assert abs(result["x_hat"][k] - result["x_hat"][k - 1]) < 0.01



CLOSED_LOOP = master.ROOT / "dist" / "ClosedLoop.fmu"


@pytest.mark.parametrize(
    "options",
    [{**REACHING_LAWS["super_twisting"], "u_min": -2.0, "u_max": 2.0, "du_max": 50.0},
     {"observer_init": "measured", "observer_mode": "per_mode", "reaching_law": "saturation"}],
    ids=["super-twisting-limited", "measured-per-mode-saturation"],
)
def test_the_closed_loop_fmu_takes_the_options_as_controller_variables(options):
    # ClosedLoop.fmu couples the two models inside as the master couples the two archives
    controller = {**WITH_OBSERVER, **options}
    slave = master.Slave(CLOSED_LOOP, "closed_loop")
    values = {**{f"plant.{name}": value for name, value in PLANT.items()},
              **{f"controller.{name}": value for name, value in controller.items()}}
    steps = int(round(STOP / STEP))
    outputs = [slave.vr(name) for name in ("plant.theta", "controller.u", "controller.u_demand")]
    record = np.empty((steps + 1, 3))
    try:
        slave.initialize(0.0, STOP, values)
        record[0] = slave.fmu.getReal(outputs)
        for k in range(steps):
            slave.fmu.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
            record[k + 1] = slave.fmu.getReal(outputs)
    finally:
        slave.free()
    result = cosimulation(controller)
    assert np.array_equal(record[:, 0], result["theta"])
    assert np.array_equal(record[:, 1], result["u"])
    assert np.max(np.abs(record[:, 2] - reference(controller)["u_demand"])) < U_TOLERANCE
    if "u_max" in options:
        assert np.count_nonzero(record[:, 1] != record[:, 2]) > 0
