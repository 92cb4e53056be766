"""Plants of 1 to 8 modes through the closed loop, with ClosedLoop.fmu on fmpy and with the
master on the two archives: the periodic law cycles 1, 2, ..., n at multiples of tau_D; the
controller applies the nominal a_i, b_i of the active mode; the random law never re-enters
the mode it leaves, visits the modes about uniformly and keeps the average-dwell bound; two
modes need no draw, so they alternate as the two-mode law did; one mode never switches; and
modes beyond n_modes are refused where they are set or at initialization.

The random law's dwell times are exponential, so two switches can fall into one 1 ms step and
a record sampled at the communication points can miss one: the switching instants and the
modes entered are read from the plant's "switched to mode" log lines instead."""

import functools
import re

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2True
from scipy.stats import chisquare

from smc_cosim import master

from ..archives import archive

H = 1e-3
SWITCH = re.compile(r"switched to mode (\d+) at t = (\S+) ")
RANDOM = {"switching_law": 2, "tau_a": 0.5, "N0": 2}
TAU_D = 0.5


def both(n_modes: int, **plant) -> tuple[dict, dict]:
    """The plant's and the controller's values for `n_modes` modes."""
    return {"n_modes": n_modes, **plant}, {"n_modes": n_modes}


def in_the_loop(plant: dict, controller: dict) -> dict:
    """The same values as ClosedLoop.fmu names them."""
    return {**{f"plant.{k}": v for k, v in plant.items()}, **{f"controller.{k}": v for k, v in controller.items()}}


def switches(lines) -> tuple[np.ndarray, np.ndarray]:
    """The modes entered and the switching instants of the log lines, in order."""
    found = [SWITCH.search(message) for _, message in lines]
    return (np.array([int(f.group(1)) for f in found if f], dtype=int),
            np.array([float(f.group(2)) for f in found if f]))


@functools.cache
def periodic(n_modes: int) -> master.Result:
    return master.run(*both(n_modes, tau_D=TAU_D))


def closed_loop_record(values: dict, stop: float = 20.0) -> dict:
    """ClosedLoop.fmu stepped at t_k = k h, as the master steps the two archives."""
    loop = master.Slave(archive("ClosedLoop"), "closed_loop")
    reals = ("plant.theta", "controller.e", "controller.u")
    record = {name: [] for name in (*reals, "plant.sigma")}
    try:
        loop.initialize(0.0, stop, values)
        references, sigma = [loop.vr(name) for name in reals], [loop.vr("plant.sigma")]
        steps = round(stop / H)
        for k in range(steps + 1):
            for name, value in zip(reals, loop.fmu.getReal(references), strict=True):
                record[name].append(value)
            record["plant.sigma"].append(loop.fmu.getInteger(sigma)[0])
            if k < steps:
                loop.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    finally:
        loop.free()
    return {name: np.array(values, dtype=float) for name, values in record.items()}


def closed_loop_switches(values: dict, stop: float, chunk: float) -> tuple[np.ndarray, np.ndarray, dict]:
    """ClosedLoop.fmu over [0, stop] in communication steps of `chunk` (each many internal
    steps): the modes entered, the switching instants, and sigma and the tracking measures
    at the end of every step."""
    lines = []
    loop = master.Slave(archive("ClosedLoop"), "closed_loop", logger=lambda *line: lines.append(line))
    sampled = {"time": [], "sigma": []}
    try:
        loop.initialize(0.0, stop, values)
        for k in range(round(stop / chunk)):
            loop.fmu.doStep(currentCommunicationPoint=k * chunk, communicationStepSize=chunk)
            sampled["time"].append((k + 1) * chunk)
            sampled["sigma"].append(loop.get("plant.sigma"))
        for measure in ("e_rms", "e_abs_max", "u_variation_per_s"):
            sampled[measure] = loop.get(f"controller.{measure}")
    finally:
        loop.free()
    return (*switches(lines), sampled)


def mode_in_force(entered: np.ndarray, instants: np.ndarray, t: np.ndarray, first: int = 1) -> np.ndarray:
    """The mode in force at each t > 0 of the switches (entered, instants), from `first`."""
    sequence = np.concatenate([[first], entered])
    return sequence[np.searchsorted(instants, t, side="right")]


@functools.cache
def controller_defaults() -> dict:
    description = read_model_description(str(archive("SmcDoController")))
    return {v.name: v.start for v in description.modelVariables if v.causality == "parameter"}


@pytest.mark.parametrize("n_modes", [3, 8])
def test_periodic_switching_cycles_through_every_mode_at_the_multiples_of_tau_d(n_modes):
    result = periodic(n_modes)
    k = np.arange(result.steps + 1)
    # tau_D = 0.5 s is 500 steps: 40 dwells over 20 s, each of the modes 1, 2, ..., n in turn
    assert np.array_equal(result["sigma"], (k // round(TAU_D / H)) % n_modes + 1)
    assert set(result["sigma"]) == set(range(1, n_modes + 1))
    # ClosedLoop.fmu runs the master's loop on the two archives bit for bit
    loop = closed_loop_record(in_the_loop(*both(n_modes, tau_D=TAU_D)))
    assert np.array_equal(loop["plant.sigma"], result["sigma"])
    assert np.array_equal(loop["plant.theta"], result["theta"])
    assert np.array_equal(loop["controller.e"], result["e"])
    # the loop tracks through all the modes: measured max |e| after 2 s 0.117 (3 modes), 0.109
    # (8 modes); e_rms 0.022 and 0.038
    for measure in ("e_rms", "e_abs_max", "u_variation_per_s"):
        assert np.all(np.isfinite(result[measure])), measure
    late = result["time"] >= 2.0
    assert np.max(np.abs(result["e"][late])) == result["e_abs_max"][-1] < 0.2
    assert result["e_rms"][-1] < 0.06


@pytest.mark.parametrize("n_modes", [3, 8])
def test_a_switching_instant_inside_a_long_step_is_k_tau_d_exactly(n_modes):
    # tau_D = 0.3 s is not on the grid of the loop's 1 ms internal steps, and one
    # communication step spans the whole run
    tau_d, stop = 0.3, 20.0
    entered, instants, sampled = closed_loop_switches(in_the_loop(*both(n_modes, tau_D=tau_d)), stop, stop)
    count = np.arange(1, int(stop / tau_d) + 1)
    assert np.array_equal(instants, count * tau_d)
    assert np.array_equal(entered, count % n_modes + 1)
    assert sampled["sigma"][-1] == entered[-1]
    assert np.isfinite(sampled["e_rms"]) and sampled["e_abs_max"] < 0.2


@pytest.mark.parametrize("n_modes", [3, 8])
def test_the_controller_applies_the_nominal_a_and_b_of_the_active_mode(n_modes):
    result = periodic(n_modes)
    p = controller_defaults()
    a = np.array([float(p[f"a{i}"]) for i in range(1, n_modes + 1)])
    b = np.array([float(p[f"b{i}"]) for i in range(1, n_modes + 1)])
    # the nominal models differ from mode to mode
    assert len(set(a)) == n_modes
    c, k_f = float(p["c"]), float(p["k_f"])
    amplitude, frequency, phase = (float(p[name]) for name in ("r_amplitude", "r_frequency", "r_phase"))
    r_ddot = -amplitude * frequency**2 * np.sin(frequency * result["time"] + phase)

    def law(mode_index):
        """u = (c e' + r'' + b_i theta' + f_hat + k_f sgn(s)) / a_i of the modes given."""
        numerator = (c * result["e_dot"] + r_ddot + b[mode_index] * result["omega"] + result["f_hat"]
                     + k_f * np.sign(result["s"]))
        return numerator / a[mode_index]

    active = result["sigma"].astype(int) - 1
    # measured: 8.9e-16 (3 modes) and 1.8e-15 (8 modes), on |u| up to 2.6 and 3.9
    assert np.max(np.abs(result["u"] - law(active))) < 1e-12
    # the law with the next mode's a and b is another torque in every mode (measured: at
    # least 0.15 and 0.32 apart): the check tells the modes apart
    assert np.min([np.max(np.abs(result["u"][active == i] - law((active + 1) % n_modes)[active == i]))
                   for i in range(n_modes)]) > 1e-2


@pytest.mark.parametrize("n_modes", [3, 8])
def test_a_wrong_nominal_a3_in_the_controller_acts_from_the_first_entry_into_mode_3_on(n_modes):
    matched = periodic(n_modes)
    a3 = float(controller_defaults()["a3"])
    plant, controller = both(n_modes, tau_D=TAU_D)
    wrong = master.run(plant, {**controller, "a3": a3 / 2})
    first = int(np.argmax(matched["sigma"] == 3))
    assert first == 2 * round(TAU_D / H)
    # nothing differs while modes 1 and 2 are active
    for signal in ("theta", "omega", "u", "e", "f_hat"):
        assert np.array_equal(wrong[signal][:first], matched[signal][:first]), signal
    # at the first point of mode 3 the state is the same and u is divided by the wrong a3
    assert wrong["u"][first] * (a3 / 2) == pytest.approx(matched["u"][first] * a3, rel=1e-12)
    assert wrong["u"][first] != matched["u"][first]
    # in mode 3 the wrong gain costs tracking: measured max |e| 0.048 -> 0.385 (3 modes) and
    # 0.037 -> 0.326 (8 modes)
    in_mode_3 = (matched["sigma"] == 3) & (matched["time"] >= 2.0)
    assert np.max(np.abs(wrong["e"][in_mode_3])) > 3 * np.max(np.abs(matched["e"][in_mode_3]))


@functools.cache
def random_eight_modes(stop: float = 200.0, chunk: float = 1.0):
    return closed_loop_switches(in_the_loop(*both(8, **RANDOM)), stop, chunk)


def test_random_switching_of_8_modes_enters_another_mode_each_time_and_visits_all_about_uniformly():
    entered, instants, sampled = random_eight_modes()
    sequence = np.concatenate([[1], entered])
    # about 1 / tau_a switches per second, fewer where the bucket delays one (measured 337)
    assert 200.0 / RANDOM["tau_a"] / 2 < len(entered) <= 200.0 / RANDOM["tau_a"] + RANDOM["N0"]
    assert np.all(sequence[1:] != sequence[:-1])
    assert set(entered) == set(range(1, 9))
    # uniform among the 8 modes and, from each, among the 7 others (measured p = 0.91 and 0.75)
    assert chisquare(np.bincount(entered, minlength=9)[1:]).pvalue > 0.01
    assert chisquare(np.bincount((sequence[1:] - sequence[:-1]) % 8, minlength=8)[1:]).pvalue > 0.01
    # the sampled sigma is the mode the log says is in force
    assert np.array_equal(sampled["sigma"], mode_in_force(entered, instants, np.array(sampled["time"])))
    assert np.isfinite(sampled["e_rms"]) and sampled["e_abs_max"] < 0.3


def test_random_switching_of_8_modes_keeps_the_average_dwell_bound_on_every_interval():
    _, instants, _ = random_eight_modes()
    tau_a, n0 = RANDOM["tau_a"], RANDOM["N0"]
    # N(t0, t) on [s_i, s_j] is j - i + 1: the worst intervals start and end at switches
    i, j = np.triu_indices(len(instants))
    excess = (j - i + 1) - (n0 + (instants[j] - instants[i]) / tau_a)
    # the token bucket holds the bound with equality where it delays a switch (measured 0.0)
    assert excess.max() <= 1e-9
    # dwells shorter than the 1 ms step happen: the log, not the record, has to be read
    assert np.diff(instants).min() < H


def test_random_switching_of_8_modes_is_the_same_through_the_two_archives():
    lines = []
    plant, controller = both(8, **RANDOM)
    result = master.run(plant, controller, logger=lambda *line: lines.append(line))
    entered, instants = switches(lines)
    sequence = np.concatenate([[1], entered])
    assert len(entered) > 20 and np.all(sequence[1:] != sequence[:-1])
    # the plant archive switches as the plant inside ClosedLoop.fmu does over its first 20 s
    loop_entered, loop_instants, _ = random_eight_modes()
    within = loop_instants <= 20.0
    assert np.array_equal(entered, loop_entered[within])
    assert np.array_equal(instants, loop_instants[within])
    # the record of a point holds the mode in force after that point's step ends
    assert np.array_equal(result["sigma"][1:], mode_in_force(entered, instants, result["time"][1:]))
    loop = closed_loop_record(in_the_loop(plant, controller))
    assert np.array_equal(loop["plant.sigma"], result["sigma"])
    assert np.array_equal(loop["plant.theta"], result["theta"])


def test_two_random_modes_need_no_draw_and_the_instants_do_not_depend_on_n_modes():
    runs = {n: closed_loop_switches(in_the_loop(*both(n, **RANDOM)), 200.0, 200.0) for n in (2, 3, 8)}
    entered, instants, _ = runs[2]
    # from mode 1: 2, 1, 2, 1, ... the one outcome of a draw among the other modes
    assert len(entered) > 100
    assert np.array_equal(entered, np.arange(1, len(entered) + 1) % 2 + 1)
    # the dwell times are a stream of their own: the mode count changes which modes are
    # entered, never when, so two modes give the two-mode law's instants
    for n in (3, 8):
        assert np.array_equal(runs[n][1], instants), n
        assert not np.array_equal(runs[n][0], entered), n
    # the default is two modes
    default_entered, default_instants, _ = closed_loop_switches(in_the_loop(RANDOM, {}), 200.0, 200.0)
    assert np.array_equal(default_entered, entered) and np.array_equal(default_instants, instants)


@pytest.mark.parametrize("law", [{"switching_law": 1, "tau_D": TAU_D}, {**RANDOM}], ids=["periodic", "random"])
def test_one_mode_never_switches(law):
    lines = []
    result = master.run(*both(1, **law), logger=lambda *line: lines.append(line))
    assert np.all(result["sigma"] == 1)
    assert switches(lines)[0].size == 0
    # with another mode count the same law does switch
    assert np.count_nonzero(np.diff(master.run(*both(3, **law), stop=5.0)["sigma"])) > 3
    _, instants, sampled = closed_loop_switches(in_the_loop(*both(1, **law)), 200.0, 200.0)
    assert instants.size == 0 and sampled["sigma"] == [1]


def logged(model: str) -> tuple[master.Slave, list]:
    """An instance of `model`, and the list its log lines go to."""
    lines = []
    slave = master.Slave(archive(model), "refusing", logger=lambda *line: lines.append(line))
    return slave, lines


def errors(lines) -> list[str]:
    return [message for category, message in lines if category == "logStatusError"]


def initialization_errors(model: str, values: dict) -> list[str]:
    """The error lines of an instance of `model` whose fmi2ExitInitializationMode refuses
    `values` (it must)."""
    slave, lines = logged(model)
    try:
        with pytest.raises(FMICallException) as failure:
            slave.initialize(0.0, 1.0, values)
    finally:
        slave.free(terminate=False)
    assert failure.value.function == "fmi2ExitInitializationMode"
    return errors(lines)


def test_the_closed_loop_refuses_a_controller_with_fewer_modes_than_the_plant():
    refused = initialization_errors("ClosedLoop", {"plant.n_modes": 3, "controller.n_modes": 2})
    assert any("controller.n_modes = 2 is invalid: the plant has plant.n_modes = 3 modes" in message
               for message in refused), refused
    # more nominal models than the plant uses is fine, and the ones beyond its modes unused
    loop = closed_loop_record(in_the_loop({"n_modes": 3, "tau_D": TAU_D}, {"n_modes": 8}), stop=2.0)
    assert set(loop["plant.sigma"]) == {1, 2, 3}
    assert np.array_equal(loop["controller.u"], periodic(3)["u"][:len(loop["controller.u"])])


def test_the_controller_refuses_sigma_beyond_n_modes_after_initialization_and_keeps_its_value():
    slave, lines = logged("SmcDoController")
    try:
        slave.initialize(0.0, 1.0, {"n_modes": 2, "sigma": 2, "theta": 0.1, "omega": 0.2})
        before = slave.get("u")
        with pytest.raises(FMICallException) as failure:
            slave.set("sigma", 3)
        assert failure.value.function == "fmi2SetInteger"
        assert any("sigma = 3 is not a mode in use: n_modes = 2" in message for message in errors(lines)), lines
        assert slave.get("sigma") == 2
        assert slave.get("u") == before
        # the instance goes on: it steps, and a mode in use is taken
        assert slave.fmu.fmi2DoStep(slave.fmu.component, 0.0, H, fmi2True) == 0
        stepped = slave.get("u")
        slave.set("sigma", 1)
        assert slave.get("u") != stepped
    finally:
        slave.free()


def test_the_controller_refuses_a_sigma_start_beyond_n_modes_at_initialization():
    refused = initialization_errors("SmcDoController", {"n_modes": 2, "sigma": 3})
    assert any("sigma = 3 is not a mode in use" in message for message in refused), refused


@pytest.mark.parametrize("model, prefix", [("SwitchedManipulator", ""), ("ClosedLoop", "plant.")])
def test_the_plant_refuses_mode_in_beyond_n_modes_under_the_external_law(model, prefix):
    slave, lines = logged(model)
    values = {f"{prefix}n_modes": 4, f"{prefix}switching_law": 3}
    if prefix:
        values["controller.n_modes"] = 4
    try:
        slave.initialize(0.0, 1.0, values)
        assert slave.get(f"{prefix}sigma") == 1
        with pytest.raises(FMICallException) as failure:
            slave.set(f"{prefix}mode_in", 5)
        assert failure.value.function == "fmi2SetInteger"
        assert any(f"{prefix}mode_in = 5 is not a mode in use: {prefix}n_modes = 4 allows 1 to 4" in message
                   for message in errors(lines)), lines
        assert slave.get(f"{prefix}mode_in") == 1 and slave.get(f"{prefix}sigma") == 1
        slave.set(f"{prefix}mode_in", 4)
        assert slave.get(f"{prefix}sigma") == 4
        assert slave.fmu.fmi2DoStep(slave.fmu.component, 0.0, H, fmi2True) == 0
        assert slave.get(f"{prefix}sigma") == 4
    finally:
        slave.free()


@pytest.mark.parametrize("values, name", [
    ({"n_modes": 2, "mode_start": 3}, "mode_start"),
    ({"n_modes": 2, "switching_law": 3, "mode_in": 3}, "mode_in"),
])
def test_a_first_mode_beyond_n_modes_fails_initialization(values, name):
    refused = initialization_errors("SwitchedManipulator", values)
    assert any(f"{name} = 3 is not a mode in use: n_modes = 2" in message for message in refused), refused
    # with three modes it is the mode the plant starts in
    slave, _ = logged("SwitchedManipulator")
    try:
        slave.initialize(0.0, 1.0, {**values, "n_modes": 3})
        assert slave.get("sigma") == 3
    finally:
        slave.free()


@pytest.mark.parametrize("count", [0, 9])
@pytest.mark.parametrize("model, name", [
    ("SwitchedManipulator", "n_modes"),
    ("SmcDoController", "n_modes"),
    ("ClosedLoop", "plant.n_modes"),
    ("ClosedLoop", "controller.n_modes"),
])
def test_n_modes_outside_1_to_8_is_refused_when_set(model, name, count):
    slave, lines = logged(model)
    try:
        with pytest.raises(FMICallException) as failure:
            slave.set(name, count)
        assert failure.value.function == "fmi2SetInteger"
        assert any(f"{name} = {count} is outside its declared range [1, 8]" in message
                   for message in errors(lines)), lines
        # the value kept is the default, which initializes
        slave.initialize(0.0, 1.0, {})
        assert slave.get(name) == 2
    finally:
        slave.free()
