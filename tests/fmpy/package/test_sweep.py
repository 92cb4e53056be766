"""`smc-cosim sweep`: specifications and their errors, every run's values from the master seed
and its index, the monitor's metrics against the fmpy master's record, failed runs, and real
Dask processes: a scheduler and two workers on 127.0.0.1 giving the same rows as one local
worker whatever the batch size, and a sweep that loses a worker midway and still has every run
exactly once."""

import csv
import hashlib
import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pyarrow.parquet as pq
import pytest
from distributed import Client

from smc_cosim import master
from smc_cosim.metrics import MONITOR_METRICS, reference_metrics
from smc_cosim.scenarios import SCENARIO_FILE
from smc_cosim.sweep import cli
from smc_cosim.sweep.cluster import ArchivePlugin, default_batch, execute
from smc_cosim.sweep.spec import SpecError, load, master_values, parse

from ..archives import ROOT, archive

CLOSED_LOOP = ROOT / "dist" / "ClosedLoop.fmu"

# both bases, random switching, every law, a grid that includes a refused value; 2 s runs
MIXED = """
base = ["paper-with-observer", "paper-without-observer"]
runs = 12
seed = 7
stop = 2.0

[set]
plant.switching_law = "random"

[grid]
controller.monitor_start = [0.5, 1.0]

[draws]
plant.a1 = { normal = [4.0, 3.0] }
plant.b1 = { uniform = [10.8, 13.2] }
plant.tau_a = { log_uniform = [0.1, 1.0] }
plant.N0 = { integers = [1, 3] }
plant.seed = { seed = true }
"""


def plan_of(text: str, directory: Path = ROOT / "scenarios"):
    return parse(text, "test.sweep.toml", archive("ClosedLoop"), SCENARIO_FILE, directory)


def write(directory: Path, text: str) -> Path:
    path = directory / "test.sweep.toml"
    path.write_text(text)
    return path


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class Cluster:
    """A `dask scheduler` and `dask worker` processes on 127.0.0.1, without nannies, so that
    killing a worker's pid loses that worker."""

    def __init__(self, directory: Path, workers: int, package: bool = True):
        """`package`: whether the processes can import smc_cosim (the checkout on their path)."""
        self.directory = directory
        self.address = f"tcp://127.0.0.1:{free_port()}"
        environment = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
        if package:
            environment["PYTHONPATH"] = str(ROOT)
        common = {"cwd": directory, "env": environment, "stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
        port = self.address.rsplit(":", 1)[1]
        self.scheduler = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host",
                                           "127.0.0.1", "--port", port, "--no-dashboard"], **common)
        self.workers = [
            subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", self.address, "--host",
                              "127.0.0.1", "--nthreads", "1", "--no-nanny", "--no-dashboard",
                              "--local-directory", str(directory / f"worker-{n}")], **common)
            for n in range(workers)
        ]
        with Client(self.address, timeout="60s") as client:
            client.wait_for_workers(workers, timeout=60)

    def stop(self) -> None:
        # the workers first: a worker whose scheduler is gone waits to reconnect before it
        # ends, so stopping both at once costs that wait
        for group in (self.workers, [self.scheduler]):
            for process in group:
                if process.poll() is None:
                    process.terminate()
            for process in group:
                try:
                    process.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    started = Cluster(tmp_path_factory.mktemp("cluster"), 2)
    yield started
    started.stop()


def test_a_worker_without_the_package_is_named_in_one_line(tmp_path, capsys):
    (tmp_path / "bare").mkdir()
    bare = Cluster(tmp_path / "bare", 1, package=False)
    try:
        spec = write(tmp_path, 'base = "paper-with-observer"\nstop = 0.01\n')
        with pytest.raises(SystemExit) as exit_:
            cli.main([str(spec), "--scheduler", bare.address, "--quiet", "--no-figures",
                      "--results", str(tmp_path / "out")])
    finally:
        bare.stop()
    message = str(exit_.value.code)
    assert message.startswith("smc-cosim sweep: a worker cannot import what the sweep needs (No module named "
                              "'smc_cosim')"), message
    assert "every worker needs the same smc-cosim package installed" in message and "\n" not in message


def rows(directory: Path) -> list[dict]:
    return pq.read_table(directory / "runs.parquet").to_pylist()


def test_the_example_specifications_are_valid_and_as_large_as_documented():
    monte_carlo = load(ROOT / "scenarios" / "monte-carlo.sweep.toml", CLOSED_LOOP, SCENARIO_FILE)
    assert monte_carlo.total == 20_000 and monte_carlo.runs == 10_000
    assert dict(monte_carlo.grid)["base"] == ("paper-with-observer", "paper-without-observer")
    assert {d.name for d in monte_carlo.draws} == {"plant.tau_a", "plant.seed", "plant.a1", "plant.a2",
                                                   "plant.b1", "plant.b2"}
    grid = load(ROOT / "scenarios" / "gain-grid.sweep.toml", CLOSED_LOOP, SCENARIO_FILE)
    assert [name for name, _ in grid.grid] == ["controller.c", "controller.k_f"] and grid.total == 144


def test_every_runs_values_follow_from_the_master_seed_and_its_index_alone():
    plan = plan_of(MIXED)
    assert plan.total == 2 * 2 * 12
    forwards = [plan.run(i) for i in range(plan.total)]
    assert [plan.run(i) for i in reversed(range(plan.total))] == forwards[::-1]
    assert plan_of(MIXED).run(37) == forwards[37]
    # the draws of a variable do not depend on the others, nor on their order
    reordered = MIXED.replace('plant.seed = { seed = true }\n', '').replace(
        '[draws]\n', '[draws]\nplant.seed = { seed = true }\n')
    assert [plan_of(reordered).run(i) for i in range(plan.total)] == forwards
    fewer = plan_of(MIXED.replace('plant.b1 = { uniform = [10.8, 13.2] }\n', ''))
    assert [fewer.run(i)[1]["plant.a1"] for i in range(plan.total)] == [r[1]["plant.a1"] for r in forwards]
    # another master seed draws other values
    other = plan_of(MIXED.replace("seed = 7", "seed = 8"))
    assert all(other.run(i)[1]["plant.a1"] != forwards[i][1]["plant.a1"] for i in range(plan.total))

    # the first grid entry varies slowest; replicate r draws the same values at every point
    for index, (base, values, step, stop) in enumerate(forwards):
        point, replicate = divmod(index, 12)
        assert base == plan.bases[point // 2][0]
        assert values["controller.monitor_start"] == (0.5, 1.0)[point % 2]
        assert values["plant.switching_law"] == "random" and values["fixed_step"] == step == 1e-3 and stop == 2.0
        assert {k: values[k] for k in ("plant.a1", "plant.seed")} == \
            {k: forwards[replicate][1][k] for k in ("plant.a1", "plant.seed")}
        assert 1 <= values["plant.N0"] <= 3 and 0 <= values["plant.seed"] < 2**31
        assert 0.1 <= values["plant.tau_a"] <= 1.0 and 10.8 <= values["plant.b1"] <= 13.2
    assert forwards[0][1]["controller.c"] == 2.5 and forwards[24][1]["controller.c"] == 2.85
    assert len({r[1]["plant.seed"] for r in forwards[:12]}) == 12


@pytest.mark.parametrize("text, message", [
    ("runs = 0", "runs: 0 is not a whole number >= 1"),
    ("colour = 1", "unknown keys colour"),
    ("[grid]\ncontroller.k_ff = [1.0]", "no parameter or input 'controller.k_ff'; close names: controller.k_f"),
    ("[grid]\ncontroller.k_f = []", "grid controller.k_f: give a non-empty list"),
    ("[grid]\ncontroller.k_f = [1.0, 1]", "a value is listed twice"),
    ("[set]\ncontroller.use_observer = \"maybe\"", "is not a Boolean"),
    ("[set]\nplant.switching_law = \"sometimes\"", "the items are periodic (1), random (2), external (3)"),
    ("[set]\nplant.N0 = 2.5", "not a whole number"),
    ("[set]\nfixed_step = 0.01", "set the step with `step`"),
    ("[set]\ncontroller.e = 1.0", "no parameter or input 'controller.e'"),
    ("[draws]\nplant.a1 = { gamma = [1, 2] }", "give one law as { law = parameters }"),
    ("[draws]\nplant.a1 = { uniform = [2, 1] }", "uniform needs low < high"),
    ("[draws]\nplant.a1 = { log_uniform = [0, 1] }", "log_uniform needs 0 < low"),
    ("[draws]\nplant.a1 = { normal = [6, -1] }", "the standard deviation -1 is negative"),
    ("[draws]\nplant.a1 = { uniform = [1, \"2\"] }", "uniform takes two finite numbers"),
    ("[draws]\nplant.a1 = { seed = true }", "Real variables take uniform, normal, log_uniform, not seed"),
    ("[draws]\nplant.seed = { uniform = [0, 9] }", "Integer variables take integers, seed, not uniform"),
    ("[draws]\nplant.N0 = { integers = [0, 3] }", "[0, 3] is outside the declared range [1, None]"),
    ("[draws]\ncontroller.use_observer = { seed = true }", "Boolean variables take no draws; use [grid]"),
    ("[set]\nplant.a1 = 6.0\n[grid]\nplant.a1 = [6.0, 7.0]", "plant.a1 is in both [set] and [grid]"),
    ("base = \"paper\"", "has no scenario 'paper'"),
    ("stop = 1.0\nstep = 0.3", "step 0.3 does not divide stop 1.0"),
])
def test_a_specification_that_cannot_run_exits_2_with_one_line(tmp_path, capsys, text, message):
    with pytest.raises(SystemExit) as exit_:
        cli.main([str(write(tmp_path, text)), "--results", str(tmp_path / "out")])
    assert exit_.value.code == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and message in error, error
    assert error.startswith(f"smc-cosim sweep: error: {tmp_path / 'test.sweep.toml'}: ")
    with pytest.raises(SpecError):
        plan_of(text)


def test_a_command_line_error_exits_2(tmp_path, capsys):
    spec = write(tmp_path, "")
    for arguments, message in (([str(spec), "--batch", "0"], "--batch: '0' is not a whole number >= 1"),
                               ([str(spec), "--archive", str(tmp_path / "none.fmu")], "--archive"),
                               ([str(tmp_path / "missing.toml")],
                                "missing.toml' is neither a file nor a bundled sweep")):
        with pytest.raises(SystemExit) as exit_:
            cli.main(arguments)
        assert exit_.value.code == 2
        assert message in capsys.readouterr().err


def test_metrics_equal_the_fmpy_masters_to_1e_minus_12(cluster, tmp_path):
    """Every reaching law, both bases, windows from the first sample to past the stop time: the
    monitor's sums against exact sums over the master's record of the two archives."""
    text = """
base = ["paper-with-observer", "paper-without-observer"]
runs = 2
seed = 11
stop = 3.0
[set]
plant.switching_law = "random"
[grid]
controller.reaching_law = ["sign", "saturation", "super_twisting"]
controller.monitor_start = [0.0, 1.2345, 3.0, 4.0]
[draws]
plant.a2 = { uniform = [7.2, 8.8] }
plant.tau_a = { log_uniform = [0.1, 1.0] }
plant.seed = { seed = true }
"""
    plan = plan_of(text)
    with Client(cluster.address) as client:
        table, _ = execute(plan, client, batch=5)
    checked = 0
    for row in table.to_pylist():
        assert row["status"] == "ok", row["message"]
        plant, controller, step, stop = master_values(plan, row["run"])
        result = master.run(plant, controller, step=step, stop=stop)
        expected = reference_metrics(result["time"], result["e"], result["u"], row["controller.monitor_start"])
        for metric in MONITOR_METRICS:
            assert row[metric] == pytest.approx(expected[metric], rel=1e-12, abs=0.0), (row["run"], metric)
        if row["controller.monitor_start"] > stop:
            assert [row[m] for m in MONITOR_METRICS] == [0.0, 0.0, 0.0]
        checked += 1
    assert checked == plan.total == 2 * 3 * 4 * 2


def test_a_refused_value_fails_its_run_with_the_fmus_message_and_the_sweep_goes_on(cluster, tmp_path):
    text = """
base = "paper-with-observer"
stop = 1.0
[grid]
plant.a1 = [-1.0, 6.0, 7.0]
controller.k1 = [1200.0, 1e30]
"""
    spec = write(tmp_path, text)
    with pytest.raises(SystemExit) as exit_:
        cli.main([str(spec), "--scheduler", cluster.address, "--batch", "6", "--results", str(tmp_path / "out"),
                  "--quiet", "--no-figures"])
    # the results are written, and the status says that runs failed
    assert exit_.value.code == cli.RUNS_FAILED
    table = rows(tmp_path / "out")
    assert [row["status"] for row in table] == ["failed", "failed", "ok", "failed", "ok", "failed"]
    assert "plant.a1 = -1.0 is invalid: the input gain must be > 0" in table[0]["message"]
    assert table[3]["message"].startswith("fmi2DoStep: ") and "the observer cannot be propagated" in table[3]["message"]
    assert all(row["e_rms"] is None for row in table if row["status"] == "failed")
    # the instance after a failure runs as a fresh one
    alone = reference_metrics(*_record(plant={"a1": 6.0}, stop=1.0), 2.0)
    assert table[2]["e_rms"] == pytest.approx(alone["e_rms"], rel=1e-12, abs=0.0)


def _record(plant: dict, stop: float):
    result = master.run({"switching_law": "periodic", "tau_D": 2.0, **plant},
                        {"c": 2.5, "k_f": 0.25, "k1": 1200.0, "k2": 250.0, "use_observer": True}, stop=stop)
    return result["time"], result["e"], result["u"]


def test_two_workers_at_the_scheduler_give_one_local_workers_rows(cluster, tmp_path, capsys):
    spec = write(tmp_path, MIXED)
    remote, local = tmp_path / "remote", tmp_path / "local"
    allowed = ["--no-figures", "--allow-failures"]
    cli.main([str(spec), "--scheduler", cluster.address, "--batch", "5", "--results", str(remote), *allowed])
    cli.main([str(spec), "--workers", "1", "--batch", "17", "--results", str(local), "--quiet", *allowed])
    # the workers read the client's file where it is, rather than receive its bytes
    cli.main([str(spec), "--scheduler", cluster.address, "--shared-archive", "--results", str(tmp_path / "shared"),
              "--quiet", *allowed])
    output = capsys.readouterr()
    # not on a terminal: no progress bar
    assert "run/s]" not in output.err and "48 runs" in output.out
    ours, theirs = rows(remote), rows(local)
    assert ours == theirs == rows(tmp_path / "shared")
    assert [row["run"] for row in ours] == list(range(48))
    failed = [row for row in ours if row["status"] == "failed"]
    assert failed and all("invalid" in row["message"] and row["plant.a1"] <= 0 for row in failed)
    assert {row["plant.a1"] > 0 for row in ours if row["status"] == "ok"} == {True}
    table = pq.read_table(remote / "runs.parquet")
    assert table.schema.metadata[b"spec"].decode() == MIXED
    assert table.column_names[:6] == ["run", "grid_point", "replicate", "status", "message", "base"]
    summary = json.loads((remote / "sweep.json").read_text())
    assert summary["workers"] == 2 and summary["batch"] == 5 and summary["tasks"] == 10


def test_a_worker_refuses_a_shared_path_that_holds_another_file(tmp_path):
    other = tmp_path / "ClosedLoop.fmu"
    other.write_bytes(CLOSED_LOOP.read_bytes() + b"\0")
    plugin = ArchivePlugin(hashlib.sha256(CLOSED_LOOP.read_bytes()).hexdigest(), path=str(other))
    with pytest.raises(RuntimeError, match="on worker tcp://127.0.0.1:1 is not the client's archive"):
        plugin.setup(SimpleNamespace(address="tcp://127.0.0.1:1"))


def test_figures_and_the_worst_run_rerun_with_the_master(cluster, tmp_path):
    text = """
base = "paper-with-observer"
runs = 6
seed = 3
stop = 4.0
[grid]
controller.c = [2.0, 2.5]
controller.k_f = [0.25, 0.5, 1.0]
[draws]
plant.b2 = { uniform = [13.5, 16.5] }
"""
    output = tmp_path / "out"
    cli.main([str(write(tmp_path, text)), "--scheduler", cluster.address, "--results", str(output), "--quiet"])
    summary = json.loads((output / "sweep.json").read_text())
    assert summary["figures"] == ["rms_e_distribution.png", "heat_map.png", "worst_run.png"]
    for name in summary["figures"]:
        assert (output / name).stat().st_size > 20_000
    worst = summary["worst_run"]
    assert worst["run"] == max(rows(output), key=lambda row: row["e_rms"])["run"]
    assert worst["max_relative_difference"] <= 1e-12


def test_a_sweep_that_loses_a_worker_midway_still_has_every_run_exactly_once(tmp_path, cluster):
    text = MIXED.replace("runs = 12", "runs = 100").replace("stop = 2.0", "stop = 20.0")
    plan = plan_of(text)
    lossy = Cluster(tmp_path, 2)
    try:
        with Client(lossy.address) as client:
            victim = lossy.workers[1]
            arrived = []

            def kill_after_the_first_batch(runs: int) -> None:
                arrived.append(runs)
                if len(arrived) == 1:
                    os.kill(victim.pid, signal.SIGKILL)
                    victim.wait(timeout=10)

            table, timing = execute(plan, client, batch=8, progress=kill_after_the_first_batch)
            assert victim.returncode == -signal.SIGKILL
            assert len(arrived) == timing["tasks"] == 50 and sum(arrived) == plan.total
            deadline = time.monotonic() + 10
            while len(client.nthreads()) != 1 and time.monotonic() < deadline:
                time.sleep(0.1)
            assert len(client.nthreads()) == 1
    finally:
        lossy.stop()
    assert table.column("run").to_pylist() == list(range(plan.total))
    with Client(cluster.address) as client:
        again, _ = execute(plan, client, batch=64)
    assert table.equals(again)


@pytest.mark.parametrize("runs, stop, workers, batch", [
    (10_000, 20.0, 2, 200),          # 4 million steps per task
    (100, 20.0, 2, 13),              # every worker gets 4 tasks
    (1_000_000, 20.0, 1000, 1000),   # 20,000 steps per worker and task: the scheduler stays half idle
    (2_000, 20.0, 1000, 2),          # ... down to one task per worker
    (10, 0.001, 1, 10),
])
def test_the_default_batch(runs, stop, workers, batch):
    plan = plan_of(f"base = 'paper-with-observer'\nruns = {runs}\nstop = {stop}")
    assert default_batch(plan, workers) == batch


def test_each_grid_point_gets_its_statistics_and_the_best_point_is_named(tmp_path, capsys):
    text = """
base = "random-dwell-with-observer"
runs = 3
stop = 2.5
[grid]
controller.c = [2.0, 2.5]
controller.k_f = [0.1, 0.25, 0.5, 1.0]
[draws]
plant.seed = { seed = true }
"""
    spec = write(tmp_path, text)
    cli.main([str(spec), "--workers", "1", "--results", str(tmp_path / "out"), "--rank-by", "e_abs_max"])
    printed = capsys.readouterr().out
    table = rows(tmp_path / "out")
    with (tmp_path / "out" / "points.csv").open() as file:
        points = list(csv.DictReader(file))
    assert len(points) == 8
    assert "e_rms_median [rad]" in points[0] and "u_variation_per_s_p95 [N.m/s]" in points[0]
    for point in points:
        mine = [row for row in table if row["grid_point"] == int(point["point"])]
        assert int(point["runs"]) == len(mine) == 3 and point["failed"] == "0"
        for metric, unit in (("e_rms", "rad"), ("e_abs_max", "rad"), ("u_variation_per_s", "N.m/s")):
            values = np.array([row[metric] for row in mine])
            assert float(point[f"{metric}_median [{unit}]"]) == np.median(values)
            assert float(point[f"{metric}_mean [{unit}]"]) == np.mean(values)
            assert float(point[f"{metric}_p95 [{unit}]"]) == np.percentile(values, 95)
            assert float(point[f"{metric}_max [{unit}]"]) == values.max()
    best = min(points, key=lambda p: float(p["e_abs_max_median [rad]"]))
    summary = json.loads((tmp_path / "out" / "sweep.json").read_text())
    assert summary["best_point"]["point"] == int(best["point"]) and summary["best_point"]["by"] == "median e_abs_max"
    assert (f"best by median e_abs_max: controller.c = {float(best['controller.c']):g}, "
            f"controller.k_f = {float(best['controller.k_f']):g}") in printed
    assert "each grid point by median e_abs_max" in printed
    # eight points with draws: a box each, not eight overlapping histograms
    assert (tmp_path / "out" / "rms_e_distribution.png").stat().st_size > 10_000
