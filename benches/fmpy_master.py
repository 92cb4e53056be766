"""Timings of the Python side on the paper scenario (20 s at h = 1 ms, 20,000 steps): the
fmpy master (smc_cosim), and fmpy's simulate_fmu on the container dist/ClosedLoop.fmu, in
process and as the `fmpy simulate` command. Medians of several runs. Prints a table."""

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from fmpy import simulate_fmu  # noqa: E402

from smc_cosim import master  # noqa: E402

RUNS = 5


def median_seconds(run):
    samples = []
    for _ in range(RUNS):
        began = time.perf_counter()
        run()
        samples.append(time.perf_counter() - began)
    return statistics.median(samples)


def main():
    loops = []

    def paper():
        loops.append(master.run({"switching_law": "periodic"}, {}).wall_seconds)

    whole = median_seconds(paper)
    container = ROOT / "dist" / "ClosedLoop.fmu"
    in_process = median_seconds(lambda: simulate_fmu(str(container), output_interval=1e-3))
    fmpy = Path(sys.executable).parent / "fmpy"
    with tempfile.TemporaryDirectory() as scratch:
        output = str(Path(scratch) / "out.csv")
        command = median_seconds(
            lambda: subprocess.run(
                [str(fmpy), "simulate", str(container), "--output-interval", "0.001", "--output-file", output],
                check=True, capture_output=True,
            )
        )
    print("| measurement | value |")
    print("|---|---|")
    print(f"| fmpy master, paper scenario: the coupling loop | {statistics.median(loops):.3f} s, "
          f"{statistics.median(loops) / 20_000 * 1e6:.1f} us per step |")
    print(f"| fmpy master, paper scenario: with loading and initialization | {whole:.3f} s |")
    print(f"| simulate_fmu on dist/ClosedLoop.fmu, in process | {in_process:.3f} s |")
    print(f"| `fmpy simulate dist/ClosedLoop.fmu` command, with Python's start | {command:.3f} s |")


if __name__ == "__main__":
    main()
