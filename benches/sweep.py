"""Throughput and costs of `smc-cosim sweep` (docs/SWEEPS.md has the results and the projection
built from them). Prints Markdown tables.

1. Throughput: 10^4 paper-scenario runs (20 s at 1 ms, 20,000 steps each; plant.a1 drawn
   within +-10 % so that no two are alike) through the command as a user runs it, with the
   default local cluster (one worker per core) and with one worker; the target is 10^4 runs
   in under 60 s end to end on 2 cores, >= 170 runs/s. Between them, the same runs in as many
   plain processes without Dask, at the same moment: what the machine itself gives then, since
   its cores do not always run two processes at full speed each.
2. A batch's cost inside a worker, without Dask: run_batch of 1 to 1,000 runs, of the paper
   run and of a one-step run, so that the fixed cost per batch, per run and per step part.
3. Dask's own cost per task, on a `dask scheduler` and two `dask worker` processes on
   127.0.0.1: the wall time per task of tasks that do nothing and of one-run batches, and the
   CPU time the scheduler and the client spend per task, which is what limits a large cluster.
4. The client's cost per row: a batch's record through pickle and into the table.

Run from the repository root as `python -m benches.sweep`."""

import hashlib
import json
import os
import pickle
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil
import pyarrow as pa
from distributed import Client, wait

from smc_cosim.locations import SCENARIO_FILE
from smc_cosim.sweep import batches, cluster, table
from smc_cosim.sweep.spec import parse

ROOT = Path(__file__).resolve().parents[1]
# what a process started here needs to import smc_cosim from this checkout
CHECKOUT = {**os.environ, "PYTHONPATH": str(ROOT)}

RUNS = 10_000
PAPER = """
base = "paper-with-observer"
runs = {runs}
seed = 1
{stop}
[draws]
plant.a1 = {{ uniform = [5.4, 6.6] }}
"""
REPEATS = 3
NOOP_TASKS = 4000
BATCHES = (1, 10, 100, 1000)


def command(spec: Path, results: Path, *options: str) -> dict:
    """The sweep as `python -m smc_cosim sweep`, its whole wall time beside the sweep.json it
    writes."""
    began = time.perf_counter()
    subprocess.run([sys.executable, "-m", "smc_cosim", "sweep", str(spec), "--results", str(results),
                    "--quiet", "--no-figures", *options], check=True, cwd=ROOT)
    summary = json.loads((results / "sweep.json").read_text())
    summary["command_seconds"] = time.perf_counter() - began
    return summary


# run with CHECKOUT as its environment
PLAIN = """
import hashlib, time
from smc_cosim.locations import SCENARIO_FILE
from smc_cosim.sweep import batches, cluster
from smc_cosim.sweep.spec import parse
data = cluster.CLOSED_LOOP.read_bytes()
digest = hashlib.sha256(data).hexdigest()
batches.install(digest, data, "plain")
plan = parse({spec!r}, "plain", cluster.CLOSED_LOOP, SCENARIO_FILE)
began = time.perf_counter()
batches.run_batch(0, plan.total, plan, digest)
print(time.perf_counter() - began)
batches.uninstall(digest, "plain")
"""


def plain(processes: int) -> float:
    """Runs per second of `processes` processes at once, each running RUNS / processes paper
    runs in one loop, without Dask."""
    code = PLAIN.format(spec=PAPER.format(runs=RUNS // processes, stop=""))
    started = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, env=CHECKOUT)
               for _ in range(processes)]
    seconds = [float(process.communicate()[0]) for process in started]
    return sum(RUNS // processes / each for each in seconds)


def throughput(scratch: Path) -> tuple[dict[int, list[dict]], dict[int, list[float]]]:
    spec = scratch / "paper.sweep.toml"
    spec.write_text(PAPER.format(runs=RUNS, stop=""))
    cores = os.cpu_count()
    measured: dict[int, list[dict]] = {1: [], cores: []}
    ceiling: dict[int, list[float]] = {1: [], cores: []}
    for repeat in range(REPEATS):
        # alternated, so that a busy spell of the machine falls on each alike
        measured[cores].append(command(spec, scratch / f"default-{repeat}"))
        ceiling[cores].append(plain(cores))
        measured[1].append(command(spec, scratch / f"one-{repeat}", "--workers", "1"))
        ceiling[1].append(plain(1))
    return measured, ceiling


def batch_costs() -> dict[str, dict[int, float]]:
    """Seconds per batch of n runs in this process, on the archive installed as a worker's."""
    data = cluster.CLOSED_LOOP.read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    batches.install(digest, data, "bench")
    costs: dict[str, dict[int, float]] = {}
    try:
        for name, stop in (("paper run, 20,000 steps", ""), ("one-step run", "stop = 0.001")):
            plan = parse(PAPER.format(runs=max(BATCHES), stop=stop), "bench", cluster.CLOSED_LOOP, SCENARIO_FILE)
            batches.run_batch(0, 1, plan, digest)
            costs[name] = {}
            for count in BATCHES:
                repeats = max(1, 2000 // count) if stop else max(1, 200 // count)
                began = time.perf_counter()
                for _ in range(repeats):
                    batches.run_batch(0, count, plan, digest)
                costs[name][count] = (time.perf_counter() - began) / repeats
    finally:
        batches.uninstall(digest, "bench")
    return costs


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def dask_costs(scratch: Path) -> dict[str, float]:
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    quiet = {"cwd": scratch, "env": CHECKOUT, "stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    scheduler = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                                  "--port", str(port), "--no-dashboard"], **quiet)
    workers = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address, "--host",
                                 "127.0.0.1", "--nthreads", "1", "--no-nanny", "--no-dashboard"], **quiet)
               for _ in range(2)]
    measured = {}
    try:
        with Client(address, timeout="60s") as client:
            client.wait_for_workers(2, timeout=60)
            scheduler_process = psutil.Process(scheduler.pid)

            def measure(name: str, submit, tasks: int) -> None:
                cpu = scheduler_process.cpu_times()
                client_cpu = time.process_time()
                began = time.perf_counter()
                submit()
                wall = time.perf_counter() - began
                after = scheduler_process.cpu_times()
                measured[f"{name}: wall per task, 2 workers"] = wall / tasks
                spent = after.user + after.system - cpu.user - cpu.system
                measured[f"{name}: scheduler CPU per task"] = spent / tasks
                measured[f"{name}: client CPU per task"] = (time.process_time() - client_cpu) / tasks

            def no_ops() -> None:
                wait(client.map(abs, range(NOOP_TASKS), pure=False))

            measure("no-op task", no_ops, NOOP_TASKS)
            plan = parse(PAPER.format(runs=2000, stop="stop = 0.001"), "bench", cluster.CLOSED_LOOP, SCENARIO_FILE)
            cluster.execute(plan, client, batch=100)
            measure("one-step run per task", lambda: cluster.execute(plan, client, batch=1), plan.total)
    finally:
        for process in [*workers, scheduler]:
            process.terminate()
            process.wait(timeout=30)
    return measured


def row_cost() -> float:
    """Client seconds per row: unpickling a worker's record of 200 runs and joining 50 of
    them into the sweep's table."""
    data = cluster.CLOSED_LOOP.read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    batches.install(digest, data, "bench")
    try:
        plan = parse(PAPER.format(runs=200, stop="stop = 0.001"), "bench", cluster.CLOSED_LOOP, SCENARIO_FILE)
        wire = pickle.dumps(batches.run_batch(0, 200, plan, digest))
    finally:
        batches.uninstall(digest, "bench")
    schema = table.schema(plan)
    began = time.perf_counter()
    for _ in range(20):
        pa.Table.from_batches([pickle.loads(wire) for _ in range(50)], schema=schema)
    return (time.perf_counter() - began) / (20 * 50 * 200)


def main() -> None:
    with tempfile.TemporaryDirectory() as directory:
        scratch = Path(directory)
        measured, ceiling = throughput(scratch)
        costs = batch_costs()
        tasks = dask_costs(scratch)
    per_row = row_cost()

    cores = os.cpu_count()
    print(f"## Throughput: {RUNS} paper-scenario runs, 20,000 steps each ({cores} cores)\n")
    print("| workers | sweep | runs/s (sweep) | whole command | runs/s (command) | cluster start "
          "| the same number of plain processes, right after |")
    print("|---|---|---|---|---|---|---|")
    rates, plain_rates = {}, {}
    for workers, summaries in measured.items():
        for summary, alone in zip(summaries, ceiling[workers], strict=True):
            print(f"| {summary['workers']} | {summary['sweep_seconds']:.2f} s | {summary['runs_per_second']:.0f} | "
                  f"{summary['command_seconds']:.2f} s | {RUNS / summary['command_seconds']:.0f} | "
                  f"{summary['cluster_seconds']:.2f} s | {alone:.0f} runs/s |")
        rates[workers] = statistics.median(s["runs_per_second"] for s in summaries)
        plain_rates[workers] = statistics.median(ceiling[workers])
    efficiency = rates[cores] / (cores * rates[1])
    print(f"\nMedian runs/s: {rates[1]:.0f} with 1 worker, {rates[cores]:.0f} with {cores}; scaling efficiency "
          f"{efficiency:.0%} ({plain_rates[cores] / (cores * plain_rates[1]):.0%} for plain processes: "
          f"{plain_rates[1]:.0f} and {plain_rates[cores]:.0f} runs/s). Target: 10^4 runs in < 60 s with the "
          f"default cluster, {'met' if max(s['command_seconds'] for s in measured[cores]) < 60 else 'NOT met'}.\n")

    print("## A batch inside a worker (no Dask)\n")
    print("| runs per batch | " + " | ".join(costs) + " |")
    print("|---|" + "---|" * len(costs))
    for count in BATCHES:
        print(f"| {count} | " + " | ".join(f"{costs[name][count] * 1e3:.3f} ms ({costs[name][count] / count * 1e6:.0f}"
                                           f" us per run)" for name in costs) + " |")
    paper, short = costs["paper run, 20,000 steps"], costs["one-step run"]
    per_run = (paper[1000] - paper[10]) / 990
    per_short = (short[1000] - short[10]) / 990
    fixed = short[1] - per_short
    print(f"\nPer paper run {per_run * 1e3:.3f} ms ({(per_run - per_short) / 19_999 * 1e9:.0f} ns per step); "
          f"per run outside the steps (reset, values, initialization, monitor) {per_short * 1e6:.0f} us; "
          f"fixed per batch {fixed * 1e6:.0f} us.\n")

    print("## Dask's cost per task (a scheduler and 2 workers on 127.0.0.1)\n")
    print("| measurement | value |")
    print("|---|---|")
    for name, value in tasks.items():
        print(f"| {name} | {value * 1e6:.0f} us |")
    print(f"| client: a run's row, unpickled and joined into the table | {per_row * 1e6:.2f} us |")
    print(json.dumps({"runs_per_second": rates, "plain_runs_per_second": plain_rates, "efficiency": efficiency,
                      "per_run": per_run, "per_run_outside_steps": per_short, "fixed_per_batch": fixed, "dask": tasks,
                      "client_per_row": per_row}))


if __name__ == "__main__":
    main()
