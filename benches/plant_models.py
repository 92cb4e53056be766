"""The cost of the physical plant of eq. (1) against the lumped one of eq. (3): the paper's
closed loop as ClosedLoop.fmu in one 20 s fmi2DoStep (20,000 internal steps of 1 ms), with
plant_model lumped and physical run alternately, so that the machine's load falls on both
alike, and the ratio of each pair. The physical model's time is ode_solvers' Dormand-Prince
integration at the default tolerances (rtol 1e-10, atol 1e-12). Prints a table.

Run from the repository root as `python -m benches.plant_models`."""

import statistics
import time

from smc_cosim.master import Slave, archive

PAIRS = 9
STEPS = 20_000
MODELS = {"lumped": {}, "physical": {"plant.plant_model": 2}}


def one_run(values: dict) -> float:
    """Seconds of the one 20 s step."""
    slave = Slave(archive("ClosedLoop", 2), "bench")
    try:
        slave.initialize(0.0, 20.0, values)
        began = time.perf_counter()
        slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=20.0)
        return time.perf_counter() - began
    finally:
        slave.free()


def main() -> None:
    times: dict[str, list[float]] = {name: [] for name in MODELS}
    for _ in range(PAIRS):
        for name, values in MODELS.items():
            times[name].append(one_run(values))
    ratios = [p / lumped for lumped, p in zip(times["lumped"], times["physical"], strict=True)]
    print("| measurement | value |")
    print("|---|---|")
    for name, runs in times.items():
        median = statistics.median(runs)
        print(f"| paper loop, {name} plant, ClosedLoop.fmu in one step (median of {PAIRS}) "
              f"| {median * 1e3:.2f} ms, {median / STEPS * 1e9:.0f} ns per step |")
    print(f"| ratio physical / lumped, median of {PAIRS} interleaved pairs (range) "
          f"| {statistics.median(ratios):.2f} ({min(ratios):.2f} to {max(ratios):.2f}) |")


if __name__ == "__main__":
    main()
