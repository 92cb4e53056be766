"""The physical plant of eq. (1) (plant_model = physical) against an independent integration
of the same equation with scipy's solve_ivp, alone under a prescribed torque and inside the
closed loop on the torque the controller recorded; against the case with a closed form (no
gravity, no friction, no stiffness, no errors: the lumped model of eq. (3) with f = 0); its
output f against eq. (4) computed here; the checks of its parameters; and FMI 3.0 against
FMI 2.0. The lumped model stays the default.

The archive holds u over each communication step and integrates eq. (1) to the step's end;
the reference does the same with one solve_ivp call per step, so that the jumps of u at the
communication points are never smeared by an integrator stepping across them. The physical
parameters are the archive's own start values, read from its description."""

import functools
import math
import re

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from scipy.integrate import solve_ivp

from smc_cosim import master

from ..archives import archive

H, STOP = 1e-3, 20.0
STEPS = round(STOP / H)
TIME = np.arange(STEPS + 1) * H
# a rich torque, held over each step: with its offset it swings the link over the top more
# than once (so that m l g cos(theta) goes through all its values) and reverses it a few
# times (so that the Coulomb friction's tanh changes sign)
TORQUE = 4.0 * np.sin(0.7 * TIME) + 2.0 * np.sin(2.3 * TIME + 0.4) + np.sin(7.1 * TIME) + 1.5
PHYSICAL = {"plant_model": 2}
LUMPED = {"plant_model": 1}
MODES = (1, 2)


@functools.cache
def defaults(fmi: int = 2) -> dict:
    """The start value of every parameter of the plant archive."""
    description = read_model_description(str(master.archive("SwitchedManipulator", fmi)))
    return {v.name: float(v.start) for v in description.modelVariables
            if v.causality == "parameter" and v.start is not None and v.type in ("Real", "Float64")}


def link(mode: int, values: dict) -> dict:
    """Eq. (1)'s coefficients of `mode`: `values` where they set them, the archive's defaults
    otherwise."""
    def value(name):
        return values.get(name, defaults()[name])

    names = {"I": f"I{mode}", "dI": f"dI{mode}", "d": f"d{mode}", "dd": f"dd{mode}", "delta0": f"delta0_{mode}",
             "m": f"m{mode}", "l": f"l{mode}", "F_v": f"F_v{mode}", "F_c": f"F_c{mode}", "g": "g", "v_s": "v_s"}
    return {symbol: value(name) for symbol, name in names.items()}


def links_of(sigma: np.ndarray, values: dict) -> dict:
    """Each coefficient as an array over the points, of the mode active at each."""
    per_mode = {mode: link(mode, values) for mode in np.unique(sigma).astype(int)}
    return {symbol: np.array([per_mode[int(mode)][symbol] for mode in sigma]) for symbol in per_mode[int(sigma[0])]}


def load(p: dict, theta, omega):
    """Every torque of eq. (1) but u and inertia's, on the left side: damping, stiffness,
    gravity and the friction F_v theta' + F_c tanh(theta' / v_s)."""
    cos, tanh = (math.cos, math.tanh) if np.isscalar(theta) else (np.cos, np.tanh)
    return ((p["d"] + p["dd"]) * omega + p["delta0"] * theta + p["m"] * p["l"] * p["g"] * cos(theta)
            + p["F_v"] * omega + p["F_c"] * tanh(omega / p["v_s"]))


def acceleration(p: dict, theta, omega, u):
    return (u - load(p, theta, omega)) / (p["I"] + p["dI"])


def eq_4(p: dict, theta, omega, u):
    """f of eq. (4) with the true theta'', term by term."""
    friction = p["F_v"] * omega + p["F_c"] * np.tanh(omega / p["v_s"])
    return (p["dI"] * acceleration(p, theta, omega, u) + p["dd"] * omega + p["delta0"] * theta
            + p["m"] * p["l"] * p["g"] * np.cos(theta) + friction) / p["I"]


def periodic_modes(tau_d: float = 2.0, n_modes: int = 2) -> np.ndarray:
    """The mode in force over the step from each point under the periodic law from mode 1:
    switches at t = k tau_D, which the 1 ms grid holds."""
    per_dwell = round(tau_d / H)
    return (np.arange(STEPS + 1) // per_dwell) % n_modes + 1


def reference(u: np.ndarray, modes: np.ndarray, values: dict) -> np.ndarray:
    """(theta, omega) at every point by solve_ivp, one call per step with u[k] and the
    coefficients of modes[k] held over [t_k, t_k + h], from rest at theta = 0."""
    coefficients = {mode: link(mode, values) for mode in MODES}

    def rhs(t, y, torque, p):
        return [y[1], acceleration(p, y[0], y[1], torque)]

    states = np.empty((STEPS + 1, 2))
    states[0] = y = np.zeros(2)
    for k in range(STEPS):
        solution = solve_ivp(rhs, (k * H, (k + 1) * H), y, method="DOP853", rtol=1e-12, atol=1e-12,
                             args=(float(u[k]), coefficients[int(modes[k])]))
        assert solution.success, solution.message
        states[k + 1] = y = solution.y[:, -1]
    return states


def drive(values: dict, u: np.ndarray = TORQUE, fmi: int = 2) -> dict:
    """The plant archive alone, u[k] set at each point before its outputs are read (f
    depends on it), then stepped over [t_k, t_k + h]."""
    path = archive("SwitchedManipulator", fmi)
    plant = master.Slave(path, "plant")
    names = ("theta", "omega", "f")
    record = {name: np.empty(STEPS + 1) for name in (*names, "sigma")}
    try:
        plant.initialize(0.0, STOP, values)
        real, integer = plant.accessor("u")[0], plant.accessor("sigma")[0]
        set_real, get_real = getattr(plant.fmu, "set" + real), getattr(plant.fmu, "get" + real)
        get_integer = getattr(plant.fmu, "get" + integer)
        torque, outputs, sigma = [plant.vr("u")], [plant.vr(name) for name in names], [plant.vr("sigma")]
        for k in range(STEPS + 1):
            set_real(torque, [float(u[k])])
            for name, value in zip(names, get_real(outputs), strict=True):
                record[name][k] = value
            record["sigma"][k] = get_integer(sigma)[0]
            if k < STEPS:
                plant.fmu.doStep(k * H, H)
    finally:
        plant.free()
    return record


@functools.cache
def alone() -> dict:
    return drive(PHYSICAL)


@functools.cache
def loop() -> master.Result:
    return master.run(PHYSICAL)


def bare() -> tuple[dict, dict]:
    """The physical plant without gravity, friction, stiffness and errors, and the lumped
    plant that is its closed form: a_i = 1/I_i, b_i = d_i/I_i, f = 0."""
    physical, lumped = {**PHYSICAL, "g": 0.0}, dict(LUMPED)
    for i in MODES:
        physical.update({f"dI{i}": 0.0, f"dd{i}": 0.0, f"delta0_{i}": 0.0, f"F_v{i}": 0.0, f"F_c{i}": 0.0})
        inertia, damping = defaults()[f"I{i}"], defaults()[f"d{i}"]
        lumped.update({f"a{i}": 1.0 / inertia, f"b{i}": damping / inertia, f"f_offset{i}": 0.0, f"f_amplitude{i}": 0.0})
    return physical, lumped


def test_the_plant_alone_under_a_rich_torque_follows_solve_ivp_within_1e_minus_6_rad_over_20_s():
    record = alone()
    modes = periodic_modes()
    # the periodic law with tau_D = 2 goes through both modes, switching on the grid
    assert np.array_equal(record["sigma"], modes)
    assert set(modes) == set(MODES)
    # the torque swings the link through more than a turn and reverses it
    assert np.ptp(record["theta"]) > 2 * np.pi
    assert np.count_nonzero(np.diff(np.sign(record["omega"]))) >= 4
    expected = reference(TORQUE, modes, {})
    # measured: 1.2e-11 rad and 9.3e-12 rad/s
    assert np.max(np.abs(record["theta"] - expected[:, 0])) < 1e-6
    assert np.max(np.abs(record["omega"] - expected[:, 1])) < 1e-6


def test_the_closed_loop_on_the_physical_plant_follows_solve_ivp_on_its_recorded_torque():
    result = loop()
    modes = periodic_modes()
    assert np.array_equal(result["sigma"], modes)
    # the torque is the controller's: it varies at every point
    assert np.count_nonzero(np.diff(result["u"])) > STEPS // 2
    expected = reference(result["u"], modes, {})
    # measured: 1.4e-12 rad and 1.1e-11 rad/s
    assert np.max(np.abs(result["theta"] - expected[:, 0])) < 1e-6
    assert np.max(np.abs(result["omega"] - expected[:, 1])) < 1e-6


@pytest.mark.parametrize("source", ["alone", "loop"])
def test_f_is_eq_4_of_the_recorded_state_and_torque(source):
    record = alone() if source == "alone" else loop()
    u = TORQUE if source == "alone" else record["u"]
    p = links_of(record["sigma"], {})
    expected = eq_4(p, record["theta"], record["omega"], u)
    # measured: 1.8e-14 alone and 1.1e-14 in the loop, on |f| up to 30
    assert np.max(np.abs(record["f"] - expected)) < 1e-9
    # the same f in eq. (3)'s terms: a u - b theta' - theta'' with the nominal a = 1/I, b = d/I
    nominal = u / p["I"] - p["d"] / p["I"] * record["omega"] - acceleration(p, record["theta"], record["omega"], u)
    assert np.max(np.abs(record["f"] - nominal)) < 1e-9
    # f depends on u: with the torque of the point, not of the one before
    assert np.max(np.abs(record["f"][1:] - eq_4(p, record["theta"], record["omega"], np.roll(u, 1))[1:])) > 1e-3


def test_without_gravity_friction_stiffness_and_errors_the_physical_plant_is_the_lumped_closed_form():
    physical_values, lumped_values = bare()
    physical, lumped = drive(physical_values), drive(lumped_values)
    assert np.array_equal(physical["sigma"], periodic_modes())
    assert np.array_equal(lumped["sigma"], periodic_modes())
    assert np.ptp(lumped["theta"]) > 2 * np.pi
    # measured: 1.5e-13 rad and 8.6e-14 rad/s between the physical plant integrated to
    # rtol = 1e-10 and the lumped model's closed form, over 18.7 rad
    assert np.max(np.abs(physical["theta"] - lumped["theta"])) < 1e-11
    assert np.max(np.abs(physical["omega"] - lumped["omega"])) < 1e-11
    # nothing is left of eq. (4): f = 0
    assert np.max(np.abs(physical["f"])) < 1e-12


def test_without_gravity_friction_stiffness_and_errors_the_closed_loop_runs_the_lumped_closed_form():
    physical_values, lumped_values = bare()
    physical, lumped = master.run(physical_values), master.run(lumped_values)
    # measured: 2.1e-14 rad, and u within 4.3e-14
    assert np.max(np.abs(physical["theta"] - lumped["theta"])) < 1e-11
    assert np.max(np.abs(physical["u"] - lumped["u"])) < 1e-9
    assert np.max(np.abs(physical["f"])) < 1e-12
    assert np.array_equal(physical["sigma"], lumped["sigma"])


def test_the_default_plant_is_the_lumped_model_bit_for_bit():
    default, lumped = master.run(), master.run(LUMPED)
    assert default.settings["effective"]["plant"]["plant_model"] == "lumped"
    assert default.signals.keys() == lumped.signals.keys()
    for signal in default.signals:
        assert np.array_equal(default[signal], lumped[signal]), signal
    # and the physical model is another plant
    assert np.max(np.abs(loop()["theta"] - default["theta"])) > 0.1


def initialization(values: dict) -> tuple[FMICallException | None, list[str]]:
    """Initializes the plant archive alone with `values` and takes one step: the failure, if
    any, and the error lines it logged."""
    lines = []
    plant = master.Slave(archive("SwitchedManipulator"), "plant", logger=lambda *line: lines.append(line))
    failure = None
    try:
        plant.initialize(0.0, 1.0, values)
        plant.fmu.doStep(0.0, H)
    except FMICallException as error:
        failure = error
    finally:
        plant.free(terminate=failure is None)
    return failure, [message for category, message in lines if category == "logStatusError"]


BAD = [
    ("I1", lambda: {"I1": 0.0}),
    # the true inertia I1 + dI1 is 0
    ("dI1", lambda: {"dI1": -defaults()["I1"]}),
    ("l2", lambda: {"l2": 0.0}),
    ("v_s", lambda: {"v_s": 0.0}),
    ("rtol", lambda: {"rtol": 0.0}),
    ("atol", lambda: {"atol": 0.0}),
]


@pytest.mark.parametrize("name, values", BAD, ids=[name for name, _ in BAD])
def test_a_bad_physical_parameter_fails_initialization_naming_it_and_is_ignored_by_the_lumped_model(name, values):
    failure, errors = initialization({**PHYSICAL, **values()})
    assert failure is not None and failure.function == "fmi2ExitInitializationMode"
    assert any(re.search(rf"(?<!\w){name} = \S+ is invalid", message) for message in errors), errors
    # only what is in force is checked: the lumped model has no use for it
    failure, errors = initialization({**LUMPED, **values()})
    assert failure is None and errors == []


def test_only_the_modes_in_use_are_checked():
    # mode 3 is not in use with the default n_modes = 2
    failure, errors = initialization({**PHYSICAL, "I3": 0.0, "l3": 0.0})
    assert failure is None and errors == []
    failure, errors = initialization({**PHYSICAL, "I3": 0.0, "n_modes": 3})
    assert failure is not None and any(message.find("I3 = 0.0 is invalid") >= 0 for message in errors), errors


def test_the_fmi3_plant_gives_the_fmi2_numbers_bit_for_bit_alone_and_in_the_loop():
    # the two standards' descriptions declare the same defaults
    assert defaults(3) == defaults(2)
    fmi3 = drive(PHYSICAL, fmi=3)
    for signal, values in alone().items():
        assert np.array_equal(fmi3[signal], values), signal
    fmi2, fmi3 = loop(), master.run(PHYSICAL, fmi=3)
    assert fmi3.settings["fmi_version"].startswith("3") and fmi2.settings["fmi_version"].startswith("2")
    assert fmi3.signals.keys() == fmi2.signals.keys()
    for signal in fmi2.signals:
        assert np.array_equal(fmi3[signal], fmi2[signal]), signal
