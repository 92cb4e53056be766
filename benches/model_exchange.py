"""ClosedLoop.fmu as Model Exchange under fmpy against the same archive in co-simulation: the
wall time of `simulate_fmu` for the paper's 20 s (medians of several runs, alternated so
that the machine's load falls on both alike) and the largest |delta theta| from the
co-simulation run, for CVode at two tolerances and Euler at 1e-4 s, with and without the
observer. Prints a table.

Run from the repository root as `python -m benches.model_exchange` (after the packager)."""

import statistics
import time
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

ROOT = Path(__file__).resolve().parents[1]
ARCHIVE = ROOT / "dist" / "ClosedLoop.fmu"
RUNS = 3
STEP = 1e-3
DESIGNS = {
    "with observer": {},
    "without observer": {"controller.use_observer": False, "controller.c": 2.85, "controller.k_f": 5.0},
}
INTERFACES = {
    "co-simulation, h = 1 ms": {"fmi_type": "CoSimulation", "step_size": STEP, "output_interval": STEP},
    "Model Exchange, CVode rtol 1e-10": {"fmi_type": "ModelExchange", "solver": "CVode", "relative_tolerance": 1e-10},
    "Model Exchange, CVode rtol 1e-12": {"fmi_type": "ModelExchange", "solver": "CVode", "relative_tolerance": 1e-12},
    "Model Exchange, Euler 1e-4 s": {
        "fmi_type": "ModelExchange",
        "solver": "Euler",
        "step_size": 1e-4,
        "output_interval": 1e-4,
        "record_events": False,
    },
}


def run(design: str, options: dict) -> tuple[float, np.ndarray]:
    """Wall seconds and theta at every millisecond (the last row at an instant an event
    repeats)."""
    options = {"output_interval": STEP, **options}
    began = time.perf_counter()
    result = simulate_fmu(ARCHIVE, stop_time=20.0, start_values=DESIGNS[design], output=["plant.theta"], **options)
    seconds = time.perf_counter() - began
    last = {}
    for i, t in enumerate(result["time"]):
        if abs(t / STEP - round(t / STEP)) < 1e-6:
            last[round(t / STEP)] = i
    return seconds, result["plant.theta"][[last[k] for k in range(20_001)]]


def main() -> None:
    print("| design | run | seconds (median) | / co-simulation | max abs delta theta |")
    print("|---|---|---|---|---|")
    for design in DESIGNS:
        seconds = {name: [] for name in INTERFACES}
        theta = {}
        for _ in range(RUNS):
            for name, options in INTERFACES.items():
                wall, theta[name] = run(design, options)
                seconds[name].append(wall)
        reference = theta["co-simulation, h = 1 ms"]
        base = statistics.median(seconds["co-simulation, h = 1 ms"])
        for name in INTERFACES:
            median = statistics.median(seconds[name])
            error = np.max(np.abs(theta[name] - reference))
            print(f"| {design} | {name} | {median:.2f} | {median / base:.1f} | {error:.2g} rad |")


if __name__ == "__main__":
    main()
