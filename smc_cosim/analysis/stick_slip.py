"""stick-slip: the physical plant with stick-slip friction (friction_model = stick_slip) alone,
in mode 1 without gravity, under the torque u = 0.3 sin t held over each 1 ms for 10 s: the
spring delta0 theta and the static friction F_s = 0.15 N.m hold the joint at the start and
three times more. The
figure shows theta, theta', the friction torque and the stuck phases; the table lists the
phases, from the plant's own log of its stops and breakaways."""

from __future__ import annotations

import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402

from ..locations import archive  # noqa: E402

STEP = 1e-3
STOP = 10.0
# Enumerations by item number, as fmpy sets them
VALUES = {"plant_model": 2, "friction_model": 2, "switching_law": 3, "g": 0.0}
PHASE = re.compile(r"(stuck at|sliding \w+ from) t = ([-+0-9.e]+)")


def torque_table() -> np.ndarray:
    """u_k = 0.3 sin(t_k) held over [t_k, t_k+1): each instant but the first twice."""
    time = np.arange(round(STOP / STEP) + 1) * STEP
    u = 0.3 * np.sin(time)
    rows = list(zip(np.repeat(time, 2)[1:], np.repeat(u, 2)[:-1], strict=True))
    return np.array(rows, dtype=[("time", np.float64), ("u", np.float64)])


def run() -> tuple[np.ndarray, list[tuple[str, float]], dict[str, float]]:
    """The co-simulation archive's run, the phases it logged, and mode 1's parameters."""
    phases = []

    def logger(*arguments):
        match = PHASE.search(arguments[-1].decode())
        if match:
            kind = "stuck" if match.group(1) == "stuck at" else match.group(1).split()[1]
            phases.append((kind, float(match.group(2))))

    result = simulate_fmu(
        archive("SwitchedManipulator"),
        fmi_type="CoSimulation",
        stop_time=STOP,
        step_size=STEP,
        output_interval=STEP,
        input=torque_table(),
        start_values=VALUES,
        output=["theta", "omega", "u", "der(omega)"],
        debug_logging=True,
        logger=logger,
    )
    starts = {
        v.name: float(v.start)
        for v in read_model_description(archive("SwitchedManipulator")).modelVariables
        if v.start is not None and v.type == "Real"
    }
    names = ("I1", "dI1", "d1", "dd1", "delta0_1", "F_v1", "F_c1", "F_s1")
    # the joint starts at rest, held: its first logged change is the first breakaway
    if phases and phases[0][0] != "stuck" and phases[0][1] > 0.0:
        phases.insert(0, ("stuck", 0.0))
    return result, phases, {name: starts[name] for name in names}


def stick_slip(output: Path) -> list[str]:
    result, phases, p = run()
    time, theta, omega, u = result["time"], result["theta"], result["omega"], result["u"]
    # what friction holds or takes: the torque left after inertia, damping and the spring
    inertia = p["I1"] + p["dI1"]
    friction = u - p["delta0_1"] * theta - (p["d1"] + p["dd1"]) * omega - inertia * result["der(omega)"]
    stuck = [
        (start, end)
        for (kind, start), (_, end) in zip(phases, [*phases[1:], ("", STOP)], strict=True)
        if kind == "stuck"
    ]
    figure, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    for axis in axes:
        for start, end in stuck:
            axis.axvspan(start, end, color="tab:orange", alpha=0.2, lw=0)
    axes[0].plot(time, theta, color="tab:blue")
    axes[0].set_ylabel("theta (rad)")
    axes[1].plot(time, omega, color="tab:blue")
    axes[1].set_ylabel("theta' (rad/s)")
    axes[2].plot(time, friction, color="tab:blue", label="friction torque")
    for bound in (p["F_s1"], -p["F_s1"]):
        axes[2].axhline(bound, color="tab:red", ls="--", lw=0.8)
    for bound in (p["F_c1"], -p["F_c1"]):
        axes[2].axhline(bound, color="tab:gray", ls=":", lw=0.8)
    axes[2].set_ylabel("friction (N.m)")
    axes[2].set_xlabel("t (s)")
    axes[0].set_title(
        "Stick-slip under u = 0.3 sin t: stuck phases shaded, "
        f"±F_s = {p['F_s1']:g} (dashed), ±F_c = {p['F_c1']:g} N.m (dotted)"
    )
    figure.tight_layout()
    figure.savefig(output / "stick_slip.png", dpi=110)
    plt.close(figure)
    lines = ["| phase | from t (s) | to t (s) |", "|---|---|---|"]
    for (kind, start), (_, end) in zip(phases, [*phases[1:], ("", STOP)], strict=True):
        lines.append(f"| {kind} | {start:.12g} | {end:.12g} |")
    return lines
