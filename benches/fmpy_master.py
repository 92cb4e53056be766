"""Timings of the Python side on the paper scenario (20 s at h = 1 ms, 20,000 steps): the
fmpy master (smc_cosim) with our controller and with the PythonFMU peer
(dist/peer/SmcDoControllerPeer.fmu, same plant, results checked equal to 1e-9), run
alternately so that the machine's load falls on both alike, and fmpy's simulate_fmu on the
container dist/ClosedLoop.fmu, in process and as the `fmpy simulate` command. Medians of
several runs. Prints a table.

With target/closed_loop.json from `cargo bench --bench closed_loop` (scripts/bench.sh runs it
first), it also gives the share of the master's loop spent inside our FMUs: their natively
measured cost per step against the loop's.

Run from the repository root as `python -m benches.fmpy_master`."""

import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from fmpy import simulate_fmu

from smc_cosim import master

ROOT = Path(__file__).resolve().parents[1]
RUNS = 7
STEPS = 20_000
PEER = ROOT / "dist" / "peer" / "SmcDoControllerPeer.fmu"
NATIVE = ROOT / "target" / "closed_loop.json"


def timed(run):
    """Wall seconds of the whole call, and the result."""
    began = time.perf_counter()
    result = run()
    return time.perf_counter() - began, result


def paper(controller_fmu: Path | None = None):
    """The paper's scenario, with our controller unless another archive is given."""
    return master.run({"switching_law": "periodic"}, {}, controller_fmu=controller_fmu)


def main():
    ours, theirs = {"whole": [], "loop": []}, {"whole": [], "loop": []}
    agreement = None
    for _ in range(RUNS):
        whole, result = timed(paper)
        ours["whole"].append(whole)
        ours["loop"].append(result.wall_seconds)
        if PEER.is_file():
            whole, peer_result = timed(lambda: paper(PEER))
            theirs["whole"].append(whole)
            theirs["loop"].append(peer_result.wall_seconds)
            agreement = max(abs(a - b) for a, b in zip(result["theta"], peer_result["theta"], strict=True))
            assert agreement < 1e-9, f"the peer computes another run: theta differs by {agreement}"
    loop, whole = statistics.median(ours["loop"]), statistics.median(ours["whole"])

    container = ROOT / "dist" / "ClosedLoop.fmu"
    in_process = statistics.median(
        timed(lambda: simulate_fmu(str(container), output_interval=1e-3))[0] for _ in range(RUNS)
    )
    fmpy = Path(sys.executable).parent / "fmpy"
    with tempfile.TemporaryDirectory() as scratch:
        output = str(Path(scratch) / "out.csv")
        command = [str(fmpy), "simulate", str(container), "--output-interval", "0.001", "--output-file", output]
        from_the_shell = statistics.median(
            timed(lambda: subprocess.run(command, check=True, capture_output=True))[0] for _ in range(RUNS)
        )

    print("| measurement | value |")
    print("|---|---|")
    print(f"| fmpy master, paper scenario: the coupling loop | {loop:.3f} s, {loop / STEPS * 1e6:.1f} us per step |")
    print(f"| fmpy master, paper scenario: with loading and initialization | {whole:.3f} s |")
    if NATIVE.is_file():
        native = json.loads(NATIVE.read_text())["fmi_ns_per_step"] * 1e-9
        print(f"| share of the loop inside our FMUs (natively {native * 1e9:.0f} ns per step) | "
              f"{native * STEPS / loop:.1%}; the rest is Python and ctypes |")
    if theirs["loop"]:
        peer_loop, peer_whole = statistics.median(theirs["loop"]), statistics.median(theirs["whole"])
        print(f"| the same with the PythonFMU peer as controller: the coupling loop | {peer_loop:.3f} s |")
        print(f"| the same with the peer, with loading and initialization | {peer_whole:.3f} s |")
        print(f"| end to end, peer / ours (with loading) | {peer_whole / whole:.2f} |")
        print(f"| coupling loop, peer / ours | {peer_loop / loop:.2f} |")
        print(f"| theta, ours against the peer, over the run | {agreement:.1e} rad |")
    print(f"| simulate_fmu on dist/ClosedLoop.fmu, in process | {in_process:.3f} s |")
    print(f"| `fmpy simulate dist/ClosedLoop.fmu` command, with Python's start | {from_the_shell:.3f} s |")


if __name__ == "__main__":
    main()
