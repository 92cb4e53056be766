"""SwitchedManipulator as Model Exchange, in the importer's own solver: fmpy's CVode and
Euler against the co-simulation plant driven by the same torque, held over each 1 ms step
as co-simulation holds it (the paper loop's u, recorded by the master). The switching
instants are time events: periodic ones land on k tau_D, random ones on the co-simulation
plant's own instants (both read from the plant's log)."""

import functools
import re

import numpy as np
import pytest
from fmpy import simulate_fmu

from .. import runs
from ..archives import archive

STEP = 1e-3
# the Enumerations' items, which fmpy sets by value
PLANT_MODELS = {"lumped": 1, "physical": 2}
RANDOM = 2
SWITCHED = re.compile(r"switched to mode (\d+) at t = ([-+0-9.e]+)")


@functools.cache
def held_torque() -> np.ndarray:
    """The paper loop's u as an fmpy input table that holds each u_k over [t_k, t_k+1): each
    instant but the first twice, the value jumping between the two rows."""
    loop = runs.scenario("paper-with-observer")
    time, torque = loop["time"], loop["u"]
    rows = list(zip(np.repeat(time, 2)[1:], np.repeat(torque, 2)[:-1], strict=True))
    return np.array(rows, dtype=[("time", np.float64), ("u", np.float64)])


def simulate(
    fmi: int,
    interface: str,
    start_values: dict,
    switches: list | None = None,
    stop=20.0,
    held=True,
    interval=STEP,
    **options,
):
    """The plant under the held torque (or, not `held`, under its start value) until `stop`;
    the switching instants it logs go to `switches`."""

    def logger(*arguments):
        match = SWITCHED.search(arguments[-1].decode())
        if match and switches is not None:
            switches.append(float(match.group(2)))

    return simulate_fmu(
        archive("SwitchedManipulator", fmi),
        fmi_type=interface,
        stop_time=stop,
        output_interval=interval,
        input=held_torque() if held else None,
        output=["theta", "omega", "sigma"],
        start_values=start_values,
        debug_logging=switches is not None,
        logger=logger if switches is not None else None,
        **options,
    )


def on_the_grid(result) -> np.ndarray:
    """The rows at t_k = k h, the last one where an event repeats an instant (a finer
    output interval's other rows left out)."""
    last = {}
    for i, t in enumerate(result["time"]):
        if abs(t / STEP - round(t / STEP)) < 1e-6:
            last[round(t / STEP)] = i
    return result[[last[k] for k in range(round(result["time"][-1] / STEP) + 1)]]


@functools.cache
def co_simulation(fmi: int, plant_model: str):
    return simulate(fmi, "CoSimulation", {"plant_model": PLANT_MODELS[plant_model]}, step_size=STEP)


# At rtol = 1e-11: 4.7e-9 rad (lumped) and 6.2e-9 (physical); at 1e-12, 7.6e-10 and 6.1e-10.
# At 1e-10, 4.1e-8 and 7.0e-8: fmpy's CVode applies the input table only in its root function
# (fmpy.sundials.CVodeSolver.g, not f), so a root check of the plant's event indicator
# beyond the current millisecond hands the next u to the steps still inside it.
@pytest.mark.parametrize("plant_model, rtol", [("lumped", 1e-11), ("physical", 1e-11)])
@pytest.mark.parametrize("fmi", [2, 3])
def test_the_plant_under_cvode_matches_the_co_simulation_plant(fmi, plant_model, rtol):
    reference = co_simulation(fmi, plant_model)
    values = {"plant_model": PLANT_MODELS[plant_model]}
    exchanged = on_the_grid(simulate(fmi, "ModelExchange", values, solver="CVode", relative_tolerance=rtol))
    assert np.max(np.abs(exchanged["theta"] - reference["theta"])) <= 1e-8
    assert np.max(np.abs(exchanged["omega"] - reference["omega"])) <= 1e-6
    assert np.array_equal(exchanged["sigma"], reference["sigma"])


@pytest.mark.parametrize("fmi", [2, 3])
def test_the_periodic_switches_are_time_events_at_k_tau_d(fmi):
    switches = []
    result = simulate(fmi, "ModelExchange", {}, switches, held=False, solver="CVode", relative_tolerance=1e-10)
    assert switches == [2.0 * k for k in range(1, 11)]
    # the event's two rows: the old mode before, the new one after, at the same instant
    for instant in switches:
        rows = result[result["time"] == instant]
        assert len(rows) == 2 and rows["sigma"][0] != rows["sigma"][1]


@pytest.mark.parametrize("fmi", [2, 3])
def test_the_random_laws_instants_are_the_co_simulation_ones(fmi):
    values = {"switching_law": RANDOM, "tau_a": 0.5, "seed": 7}
    in_co_simulation, in_model_exchange = [], []
    simulate(fmi, "CoSimulation", values, in_co_simulation, held=False, step_size=STEP)
    simulate(fmi, "ModelExchange", values, in_model_exchange, held=False, solver="CVode", relative_tolerance=1e-10)
    assert len(in_co_simulation) > 10
    assert in_model_exchange == in_co_simulation


@pytest.mark.parametrize("fmi", [2, 3])
def test_the_plant_under_fmpys_euler_stays_within_its_first_order_error(fmi):
    reference = co_simulation(fmi, "lumped")
    # fmpy's Euler steps by the output interval; 6 s, three switches, its loop is Python's
    values = {"plant_model": PLANT_MODELS["lumped"]}
    exchanged = simulate(fmi, "ModelExchange", values, stop=6.0, interval=1e-4, solver="Euler", step_size=1e-4)
    exchanged = on_the_grid(exchanged)
    reference = reference[: len(exchanged)]
    bound = EULER_BOUNDS["plant"]
    assert np.max(np.abs(exchanged["theta"] - reference["theta"])) <= bound
    assert np.array_equal(exchanged["sigma"], reference["sigma"])


# forward Euler's global error at 1e-4 s, measured from co-simulation: the plant under the
# held torque 1.0e-5 rad over 6 s; the closed loop 1.6e-4 rad with the observer, 9.1e-5
# without, over 20 s
EULER_BOUNDS = {"plant": 1e-4, "with observer": 5e-4, "without observer": 5e-4}
WITHOUT_OBSERVER = {"controller.use_observer": False, "controller.c": 2.85, "controller.k_f": 5.0}
DESIGNS = {"with observer": {}, "without observer": WITHOUT_OBSERVER}


def closed_loop(fmi: int, interface: str, design: str, interval=STEP, **options):
    return simulate_fmu(
        archive("ClosedLoop", fmi),
        fmi_type=interface,
        stop_time=20.0,
        output_interval=interval,
        start_values=DESIGNS[design],
        output=["plant.theta", "plant.sigma", "controller.u"],
        **options,
    )


@functools.cache
def closed_loop_co_simulated(fmi: int, design: str):
    return closed_loop(fmi, "CoSimulation", design, step_size=STEP)


# At rtol = 1e-10 the loop with the observer stays within 6.8e-7 rad, but without it the
# switching term k_f sgn(s) flips at other samples from t = 6.5 s on, CVode's error large
# enough to change the sign of s: 1.1e-5 rad. At 1e-12 no sample differs (3.0e-10 and 1.2e-8
# rad).
@pytest.mark.parametrize("design", DESIGNS)
@pytest.mark.parametrize("fmi", [2, 3])
def test_the_closed_loop_under_cvode_matches_the_co_simulation_loop(fmi, design):
    reference = closed_loop_co_simulated(fmi, design)
    exchanged = on_the_grid(closed_loop(fmi, "ModelExchange", design, solver="CVode", relative_tolerance=1e-12))
    assert np.max(np.abs(exchanged["plant.theta"] - reference["plant.theta"])) <= 1e-6
    assert np.array_equal(exchanged["plant.sigma"], reference["plant.sigma"])
    # the controller's samples saw the same plant: the same u at every one
    assert np.max(np.abs(exchanged["controller.u"] - reference["controller.u"])) <= 1e-6


@pytest.mark.parametrize("design", DESIGNS)
@pytest.mark.parametrize("fmi", [2, 3])
def test_the_closed_loop_under_fmpys_euler_stays_within_its_first_order_error(fmi, design):
    reference = closed_loop_co_simulated(fmi, design)
    exchanged = closed_loop(
        fmi, "ModelExchange", design, interval=1e-4, solver="Euler", step_size=1e-4, record_events=False
    )
    exchanged = on_the_grid(exchanged)
    assert np.max(np.abs(exchanged["plant.theta"] - reference["plant.theta"])) <= EULER_BOUNDS[design]
