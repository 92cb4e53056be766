"""Timings of the Python side on the paper scenario (20 s at h = 1 ms, 20,000 steps): the
fmpy master (smc_cosim) with our controller and with the PythonFMU peer
(dist/peer/SmcDoControllerPeer.fmu, same plant, results checked equal to 1e-9), and fmpy's
simulate_fmu on the container dist/ClosedLoop.fmu, in process and as the `fmpy simulate`
command. Medians of several runs. Prints a table."""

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
    peer = ROOT / "dist" / "peer" / "SmcDoControllerPeer.fmu"
    peer_loops = []

    def with_peer():
        peer_loops.append(master.run({"switching_law": "periodic"}, {}, controller_fmu=peer).wall_seconds)

    peer_whole = median_seconds(with_peer) if peer.is_file() else None
    if peer_whole is not None:
        ours = master.run({"switching_law": "periodic"}, {})
        theirs = master.run({"switching_law": "periodic"}, {}, controller_fmu=peer)
        agreement = max(abs(a - b) for a, b in zip(ours["theta"], theirs["theta"]))
        assert agreement < 1e-9, f"the peer computes another run: theta differs by {agreement}"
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
    if peer_whole is not None:
        loop, peer_loop = statistics.median(loops), statistics.median(peer_loops)
        print(f"| the same with the PythonFMU peer as controller: the coupling loop | {peer_loop:.3f} s |")
        print(f"| the same with the peer, with loading and initialization | {peer_whole:.3f} s |")
        print(f"| end to end, peer / ours (with loading) | {peer_whole / whole:.2f} |")
        print(f"| coupling loop, peer / ours | {peer_loop / loop:.2f} |")
        print(f"| theta, ours against the peer, over the run | {agreement:.1e} rad |")
    print(f"| simulate_fmu on dist/ClosedLoop.fmu, in process | {in_process:.3f} s |")
    print(f"| `fmpy simulate dist/ClosedLoop.fmu` command, with Python's start | {command:.3f} s |")


if __name__ == "__main__":
    main()
