"""Stick-slip friction of the physical plant against an independent implementation written
from the plant's documentation page alone: scipy's DOP853 at 1e-12 with its own event
location (a root of its dense output), step by step under the same torque held over each
1 ms, where the archive locates its stops by Newton's method on its Dormand-Prince
solution. A 10 s run with three stuck phases, in co-simulation and in Model Exchange
(fmpy's CVode), both standards."""

import functools
import re

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.integrate import solve_ivp

from ..archives import archive

STEP = 1e-3
STOP = 10.0
# the physical model, stick-slip friction, mode 1 held (external law), no gravity so that
# the spring alone opposes the torque
VALUES = {"plant_model": 2, "friction_model": 2, "switching_law": 3, "g": 0.0}
# mode 1's defaults, from the archive's description
INERTIA, DI, D, DD, DELTA0, F_V, F_C, F_S = 1 / 6, 1 / 60, 2.0, 0.2, 0.2, 0.05, 0.1, 0.15
PHASE = re.compile(r"(stuck at|sliding \w+ from) t = ([-+0-9.e]+)")


def torque(time: np.ndarray) -> np.ndarray:
    return 0.3 * np.sin(time)


def held_torque():
    time = np.arange(round(STOP / STEP) + 1) * STEP
    rows = list(zip(np.repeat(time, 2)[1:], np.repeat(torque(time), 2)[:-1], strict=True))
    return np.array(rows, dtype=[("time", np.float64), ("u", np.float64)])


def independent() -> tuple[np.ndarray, list[tuple[str, float]]]:
    """The page's equations: tau = u - delta0 theta (g = 0); stuck while |tau| <= F_s, else
    sliding in direction s with (I + dI) theta'' = tau - (d + dd + F_v) theta' - F_c s, until
    theta' reaches 0, where the joint sticks if |tau| <= F_s and slides back otherwise."""
    steps = round(STOP / STEP)
    theta, omega, phase = 0.0, 0.0, "stuck"
    thetas, changes = [theta], []
    for k in range(steps):
        t, end = k * STEP, (k + 1) * STEP
        u = 0.3 * np.sin(t)
        while t < end:
            tau = u - DELTA0 * theta
            if omega == 0.0:
                decided = "stuck" if abs(tau) <= F_S else ("forwards" if tau > 0 else "backwards")
                if decided != phase:
                    phase = decided
                    changes.append((phase, t))
            if phase == "stuck":
                break
            s = 1.0 if phase == "forwards" else -1.0

            def slide(_, y, s=s, u=u):
                return [y[1], (u - DELTA0 * y[0] - (D + DD + F_V) * y[1] - F_C * s) / (INERTIA + DI)]

            def stop(_, y):
                return y[1]

            stop.terminal, stop.direction = True, -s
            run = solve_ivp(slide, (t, end), [theta, omega], method="DOP853", rtol=1e-12, atol=1e-14, events=stop)
            if run.status == 1:
                t = run.t_events[0][0]
                theta, omega = run.y_events[0][0][0], 0.0
            else:
                t, theta, omega = end, run.y[0, -1], run.y[1, -1]
        thetas.append(theta)
    return np.array(thetas), changes


@functools.cache
def reference():
    return independent()


def run(fmi: int, interface: str, **options):
    changes = []

    def logger(*arguments):
        match = PHASE.search(arguments[-1].decode())
        if match:
            kind = "stuck" if match.group(1) == "stuck at" else match.group(1).split()[1]
            changes.append((kind, float(match.group(2))))

    result = simulate_fmu(
        archive("SwitchedManipulator", fmi),
        fmi_type=interface,
        stop_time=STOP,
        output_interval=STEP,
        input=held_torque(),
        start_values=VALUES,
        output=["theta", "omega"],
        debug_logging=True,
        logger=logger,
        **options,
    )
    last = {}
    for i, t in enumerate(result["time"]):
        if abs(t / STEP - round(t / STEP)) < 1e-6:
            last[round(t / STEP)] = i
    return result[[last[k] for k in range(round(STOP / STEP) + 1)]], changes


def same_phases(ours, theirs, within):
    assert [kind for kind, _ in ours] == [kind for kind, _ in theirs]
    return max(abs(a - b) for (_, a), (_, b) in zip(ours, theirs, strict=True)) <= within


@pytest.mark.parametrize("fmi", [2, 3])
def test_co_simulation_sticks_and_breaks_away_where_an_independent_implementation_does(fmi):
    thetas, changes = reference()
    # three stuck phases, each ended by a breakaway
    assert [kind for kind, _ in changes].count("stuck") == 3
    result, ours = run(fmi, "CoSimulation", step_size=STEP)
    assert same_phases(ours, changes, within=1e-9), (ours, changes)
    assert np.max(np.abs(result["theta"] - thetas)) <= 1e-7


@pytest.mark.parametrize("fmi", [2, 3])
def test_model_exchange_sticks_and_breaks_away_at_its_event_indicators_zeros(fmi):
    thetas, changes = reference()
    # CVode locates the zeros of its own solution: the stops within its error of the
    # exact ones, the breakaways on the torque's steps exactly
    result, ours = run(fmi, "ModelExchange", solver="CVode", relative_tolerance=1e-10)
    assert same_phases(ours, changes, within=1e-6), (ours, changes)
    assert np.max(np.abs(result["theta"] - thetas)) <= 1e-7
    # stuck, theta' is 0 exactly
    stuck = [(a, b) for (kind, a), (_, b) in zip(changes, changes[1:], strict=False) if kind == "stuck"]
    for start, end in stuck:
        inside = (np.arange(len(result)) * STEP > start + STEP) & (np.arange(len(result)) * STEP < end - STEP)
        assert np.all(result["omega"][inside] == 0.0)
