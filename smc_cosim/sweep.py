"""smc-cosim sweep SPEC.toml [--scheduler tcp://HOST:PORT] [--workers N] [--batch N]
[--results DIR] [--archive FMU] [--shared-archive] [--quiet] [--no-figures]

Monte-Carlo and parameter sweeps of the closed loop on Dask distributed: thousands of runs of
dist/ClosedLoop.fmu, on an embedded LocalCluster (one worker process per core) or on the
cluster at --scheduler.

The specification (TOML; scenarios/*.sweep.toml are examples):

    base = "paper-with-observer"       # a scenario of scenarios/paper.toml, or a list of them
    runs = 1000                        # runs at each grid point (default 1)
    seed = 1                           # the master seed (default 0)
    batch = 200                        # runs per task (optional; --batch wins)
    stop = 20.0                        # optional: the base scenario's otherwise
    step = 1e-3                        # optional: ClosedLoop's fixed_step, the controller's sample time
    scenario_file = "paper.toml"       # optional, relative to the specification

    [set]                              # fixed values, over the base scenario's
    plant.switching_law = "random"
    [grid]                             # every combination, the first entry varying slowest
    controller.k_f = [0.25, 0.5, 1.0]
    [draws]                            # one value per run from each law
    plant.a1 = { uniform = [5.4, 6.6] }
    plant.tau_a = { log_uniform = [0.2, 2.0] }
    plant.b1 = { normal = [12.0, 0.6] }
    plant.N0 = { integers = [1, 4] }   # both ends included
    plant.seed = { seed = true }       # a whole number in [0, 2^31 - 1]

Names are ClosedLoop's, `plant.<name>` and `controller.<name>` (quoted or not: TOML reads the
unquoted dotted key as nested tables, which are flattened back), any parameter or input;
values are typed and checked by its description as `smc-cosim --set` does (Enumerations by
item name or number), and a name may be in one of [set], [grid] and [draws] only. A list of
base scenarios is the grid's first dimension, "base".

How they combine: the sweep has (grid points) x runs runs. Run i is at grid point i // runs,
replicate i % runs; its draws come from numpy's default_rng([seed, replicate, s]) where s is
derived from the variable's name, one generator per variable. So every run's values follow
from the master seed and its index alone, whatever the batch size and the workers, and the
replicates of one index see the same random plants and switching signals at every grid point
(common random numbers: differences between grid points are the gains', not the draws').

Each run is one ClosedLoop instance taken through fmi2Reset, the values, set-up and
initialization, and one fmi2DoStep over the whole run; the archive steps internally at
fixed_step and its monitor outputs (`controller.e_rms`, `controller.e_abs_max`,
`controller.u_variation_per_s`, over the controller samples t_k >= `controller.monitor_start`)
are the run's metrics. `reference_metrics` computes the same three from the fmpy master's
record (two archives, Gauss-Seidel), which they equal to 1e-12 relative (tests/fmpy/
test_sweep.py). A restored FMU state would not do: every run sets fixed parameters, which
only an instance before initialization accepts.

Tasks are batches of consecutive runs. The archive reaches the workers through a Dask worker
plugin holding its bytes (or, with --shared-archive, its path, which every worker must be able
to read at that path): the scheduler keeps the plugin and hands it to every worker, including
those that join or replace one later, and each worker process extracts it once into a
temporary directory named by its SHA-256 and keeps one instance per thread there; the plugin's
teardown frees them and removes the directory. A worker whose file differs from the client's
refuses the sweep rather than run another archive. `client.upload_file` would put an .fmu on
sys.path, and scattering the bytes would not reach a worker that replaces a lost one.

A run whose FMU refuses a value, its initialization or its step is a row with status "failed"
and the FMU's error lines; that instance is freed and another instantiated for the next run.
Results: DIR/runs.parquet, one row per run in index order (run, grid_point, replicate,
status, message, base, every variable set in any run, stop, the metrics), DIR/sweep.json
(the specification, timings, the worst run checked against the master) and the figures.
"""

from __future__ import annotations

import argparse
import hashlib
import io
import json
import math
import os
import shutil
import sys
import tempfile
import textwrap
import threading
import time as clock
import uuid
import zipfile
from collections.abc import Callable
from pathlib import Path

import numpy as np

try:
    import pyarrow as pa
    import pyarrow.parquet as pq
    from distributed import Client, LocalCluster, as_completed
    from distributed.diagnostics.plugin import WorkerPlugin
except ImportError as missing:
    raise ImportError(f"smc-cosim sweep needs {missing.name}: install the package with its sweep extra, "
                      "pip install 'smc-cosim[sweep]'") from missing

from .cli import Parser
from .locations import RESULTS, SCENARIO_FILE, archive
from .sweep_spec import FIXED_STEP, Plan, SpecError, load

__all__ = [
    "METRICS", "ArchivePlugin", "SweepError", "default_batch", "execute", "main", "reference_metrics", "run_batch",
]

# metric -> the monitor output that computes it
METRICS = {
    "e_rms": "controller.e_rms",
    "e_abs_max": "controller.e_abs_max",
    "u_variation_per_s": "controller.u_variation_per_s",
}
MONITOR_START = "controller.monitor_start"
CLOSED_LOOP = archive("ClosedLoop")
# about half a second of closed-loop steps per task at ~110 ns each: Dask's ~2 ms per task
# stays a fraction of a percent of the work
TASK_STEPS = 4_000_000
# the scheduler spends about 1 ms of CPU per task (docs/SWEEPS.md): with W workers a task must
# last 2 W ms for it to stay half idle, about 20,000 steps per worker
STEPS_PER_WORKER = 20_000
# tasks per worker at least, so that the last ones even out the workers' finishing times
TASKS_PER_WORKER = 4


def reference_metrics(time: np.ndarray, e: np.ndarray, u: np.ndarray, monitor_start: float) -> dict[str, float]:
    """The monitor's metrics from a recorded run, exactly summed: over the samples
    t_k >= monitor_start, rms and maximum |e|, and the total variation of u between
    consecutive samples of that window per second after monitor_start (0 without samples)."""
    window = np.asarray(time) >= monitor_start
    e, u = np.asarray(e)[window], np.asarray(u)[window]
    elapsed = float(time[-1]) - monitor_start
    return {
        "e_rms": math.sqrt(math.fsum(x * x for x in e.tolist()) / e.size) if e.size else 0.0,
        "e_abs_max": float(np.max(np.abs(e))) if e.size else 0.0,
        "u_variation_per_s": math.fsum(np.abs(np.diff(u)).tolist()) / elapsed if elapsed > 0 else 0.0,
    }


# --- on the workers -------------------------------------------------------------------------

_ARCHIVES: dict[str, _Archive] = {}
_ARCHIVES_LOCK = threading.Lock()


class _Archive:
    """One archive extracted in this process, with one instance per thread that runs it, kept
    while any sweep's plugin holds it."""

    def __init__(self, digest: str, data: bytes):
        from fmpy import read_model_description

        self.digest = digest
        self.holders: set[str] = set()
        self.directory = Path(tempfile.mkdtemp(prefix=f"smc-sweep-{digest[:12]}-"))
        with zipfile.ZipFile(io.BytesIO(data)) as file:
            file.extractall(self.directory)
        self.description = read_model_description(str(self.directory / "modelDescription.xml"))
        self.references = {v.name: v.valueReference for v in self.description.modelVariables}
        missing = [name for name in METRICS.values() if name not in self.references]
        if missing:
            shutil.rmtree(self.directory, ignore_errors=True)
            raise RuntimeError(f"the archive has no {', '.join(missing)}: rebuild it with scripts/main.sh")
        self.local = threading.local()
        self.runners: list[_Runner] = []

    def runner(self) -> _Runner:
        runner = getattr(self.local, "runner", None)
        if runner is None:
            runner = self.local.runner = _Runner(self)
            with _ARCHIVES_LOCK:
                self.runners.append(runner)
        return runner

    def free(self) -> None:
        for runner in self.runners:
            runner.free()
        self.runners.clear()
        shutil.rmtree(self.directory, ignore_errors=True)


class _Runner:
    """An instance of the archive, reset between runs; the log lines of its current run are
    the message of a failed one."""

    def __init__(self, archive: _Archive):
        from fmpy.fmi2 import FMU2Slave

        self.fmu = FMU2Slave(
            guid=archive.description.guid,
            unzipDirectory=str(archive.directory),
            modelIdentifier=archive.description.coSimulation.modelIdentifier,
            instanceName=f"sweep-{threading.get_ident()}",
        )
        self.monitor = [archive.references[name] for name in METRICS.values()]
        self.lines: list[str] = []
        # a plugin's teardown frees the instance from another thread, never during a run
        self.lock = threading.Lock()
        self.freed = False
        self._instantiate()

    def _instantiate(self) -> None:
        from .master import Fmi2

        Fmi2.instantiate(self.fmu, lambda category, message: self.lines.append(message))
        # errors are logged whatever the categories; the events of every run would only cost
        self.fmu.setDebugLogging(False, [])
        self.fresh = True

    def run(self, settings: list[tuple[str, list[int], list]], stop: float) -> tuple[list[float] | None, str | None]:
        """The monitor's metrics after a run of `stop` seconds from t = 0 with `settings`
        (setter suffix, references, values), or the FMU's message when it refused."""
        from fmpy.fmi1 import FMICallException

        with self.lock:
            if self.freed:
                raise RuntimeError("the sweep's archive was unloaded from this worker during the sweep")
            self.lines.clear()
            fmu = self.fmu
            try:
                if not self.fresh:
                    fmu.reset()
                self.fresh = False
                fmu.setupExperiment(startTime=0.0, stopTime=stop)
                for suffix, references, values in settings:
                    getattr(fmu, "set" + suffix)(references, values)
                fmu.enterInitializationMode()
                fmu.exitInitializationMode()
                fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=stop)
                return fmu.getReal(self.monitor), None
            except FMICallException as error:
                message = " | ".join(self.lines) or str(error)
                # an instance in state Error takes little but fmi2FreeInstance
                fmu.fmi2FreeInstance(fmu.component)
                self._instantiate()
                return None, message

    def free(self) -> None:
        with self.lock:
            self.freed = True
            self.fmu.fmi2FreeInstance(self.fmu.component)
            self.fmu.freeLibrary()


def _install(digest: str, data: bytes, holder: str) -> None:
    with _ARCHIVES_LOCK:
        if digest not in _ARCHIVES:
            _ARCHIVES[digest] = _Archive(digest, data)
        _ARCHIVES[digest].holders.add(holder)


def _uninstall(digest: str, holder: str) -> None:
    with _ARCHIVES_LOCK:
        loaded = _ARCHIVES.get(digest)
        if loaded is None:
            return
        loaded.holders.discard(holder)
        if loaded.holders:
            return
        del _ARCHIVES[digest]
    loaded.free()


class ArchivePlugin(WorkerPlugin):
    """Carries the archive to every worker, present and future: its bytes, or the path at
    which every worker reads the same file. One per sweep; sweeps of one archive at once share
    its extraction on a worker."""

    def __init__(self, digest: str, data: bytes | None = None, path: str | None = None):
        self.name = f"smc-sweep-{uuid.uuid4().hex}"
        self.digest, self.data, self.path = digest, data, path

    def setup(self, worker) -> None:
        data = self.data if self.data is not None else Path(self.path).read_bytes()
        if hashlib.sha256(data).hexdigest() != self.digest:
            raise RuntimeError(f"{self.path} on worker {worker.address} is not the client's archive")
        _install(self.digest, data, self.name)

    def teardown(self, worker) -> None:
        _uninstall(self.digest, self.name)


def _settings(plan: Plan, values: dict) -> list[tuple[str, list[int], list]]:
    """The values grouped into one setter call per type."""
    groups: dict[str, tuple[list[int], list]] = {}
    for name, value in values.items():
        variable = plan.variables[name]
        suffix = {"Real": "Real", "Boolean": "Boolean"}.get(variable.kind, "Integer")
        references, converted = groups.setdefault(suffix, ([], []))
        references.append(variable.reference)
        converted.append(variable.fmi_value(value))
    return [(suffix, references, converted) for suffix, (references, converted) in groups.items()]


def run_batch(first: int, count: int, plan: Plan, digest: str) -> pa.RecordBatch:
    """Runs first .. first + count - 1 of `plan` on this worker's instance of the archive."""
    loaded = _ARCHIVES.get(digest)
    if loaded is None:
        raise RuntimeError(f"archive {digest[:16]} is not on this worker: its plugin did not run")
    runner = loaded.runner()
    columns = plan.columns()
    layout = schema(plan)
    rows: dict[str, list] = {name: [] for name in layout.names}
    for index in range(first, first + count):
        base, values, _, stop = plan.run(index)
        point, replicate = plan.split(index)
        metrics, message = runner.run(_settings(plan, values), stop)
        rows["run"].append(index)
        rows["grid_point"].append(point)
        rows["replicate"].append(replicate)
        rows["status"].append("ok" if message is None else "failed")
        rows["message"].append(message)
        if "base" in rows:
            rows["base"].append(base)
        for name in columns:
            rows[name].append(values[name] if name in values else plan.readable_start(name))
        rows["stop"].append(stop)
        for position, metric in enumerate(METRICS):
            rows[metric].append(None if metrics is None else metrics[position])
    return pa.RecordBatch.from_pydict(rows, schema=layout)


def schema(plan: Plan) -> pa.Schema:
    types = {"Real": pa.float64(), "Integer": pa.int64(), "Boolean": pa.bool_(), "Enumeration": pa.string()}
    fields = [("run", pa.int64()), ("grid_point", pa.int64()), ("replicate", pa.int64()),
              ("status", pa.string()), ("message", pa.string())]
    if plan.bases[0][0] is not None:
        fields.append(("base", pa.string()))
    fields += [(name, types[variable.kind]) for name, variable in plan.columns().items()]
    fields.append(("stop", pa.float64()))
    fields += [(metric, pa.float64()) for metric in METRICS]
    return pa.schema(fields)


# --- on the client --------------------------------------------------------------------------


def default_batch(plan: Plan, workers: int) -> int:
    """Runs per task: TASK_STEPS steps, and fewer where the sweep is too small to give every
    worker TASKS_PER_WORKER tasks; but never so few that the scheduler is the limit
    (STEPS_PER_WORKER per worker and task), down to one task per worker."""
    steps = max(round(stop / step) for _, _, step, stop in plan.bases)
    workers = max(1, workers)
    floor = math.ceil(STEPS_PER_WORKER * workers / steps)
    balanced = math.ceil(plan.total / (TASKS_PER_WORKER * workers))
    one_each = math.ceil(plan.total / workers)
    return max(1, min(max(math.ceil(TASK_STEPS / steps), floor), max(balanced, min(floor, one_each))))


def execute(
    plan: Plan,
    client: Client,
    fmu: Path = CLOSED_LOOP,
    *,
    batch: int | None = None,
    shared: bool = False,
    progress: Callable[[int], None] | None = None,
) -> tuple[pa.Table, dict]:
    """Every run of `plan` on the client's cluster, as one table in run order, and what the
    sweep took: workers, batch, tasks, seconds. `progress` is told each batch's runs as it
    arrives."""
    data = fmu.read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    plugin = ArchivePlugin(digest, path=str(fmu.resolve())) if shared else ArchivePlugin(digest, data=data)
    workers = sum(client.nthreads().values())
    batch = batch or plan.batch or default_batch(plan, workers)
    firsts = list(range(0, plan.total, batch))
    counts = [min(batch, plan.total - first) for first in firsts]
    began = clock.perf_counter()
    try:
        client.register_plugin(plugin)
    except (OSError, RuntimeError) as error:
        raise SweepError(f"a worker cannot load the archive: {error}") from None
    futures = []
    try:
        [shared_plan] = client.scatter([plan], broadcast=True, hash=False)
        futures = client.map(run_batch, firsts, counts, plan=shared_plan, digest=digest,
                             key=[f"{plugin.name}-{n}" for n in range(len(firsts))], pure=False)
        order = {future.key: n for n, future in enumerate(futures)}
        batches: list[pa.RecordBatch | None] = [None] * len(futures)
        for future, result in as_completed(futures, with_results=True):
            n = order[future.key]
            batches[n] = result
            # what the client holds, the workers may forget
            futures[n] = None
            if progress is not None:
                progress(result.num_rows)
        del shared_plan
    except BaseException:
        client.cancel([future for future in futures if future is not None])
        raise
    finally:
        client.unregister_worker_plugin(plugin.name)
    seconds = clock.perf_counter() - began
    table = pa.Table.from_batches(batches, schema=schema(plan))
    if table.column("run").to_pylist() != list(range(plan.total)):
        raise RuntimeError("the sweep's rows are not every run exactly once")
    table = table.replace_schema_metadata({"spec": plan.text, "seed": str(plan.seed), "archive_sha256": digest})
    return table, {"archive_sha256": digest, "workers": workers, "batch": batch, "tasks": len(firsts),
                   "sweep_seconds": seconds, "runs_per_second": plan.total / seconds}


class SweepError(RuntimeError):
    """A sweep the cluster cannot run; the message is one line."""


def positive(text: str) -> int:
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number >= 1")
    return int(text)


def parser() -> Parser:
    command = Parser(prog="smc-cosim sweep", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    command.add_argument("spec", type=Path, metavar="SPEC.toml", help="the sweep's specification")
    command.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                         help="run on this Dask cluster (default: a LocalCluster of --workers processes)")
    command.add_argument("--workers", type=positive, metavar="N",
                         help="worker processes of the local cluster (default: one per core)")
    command.add_argument("--batch", type=positive, metavar="N",
                         help="runs per task (default: the spec's, or 4 million steps per task, 20,000 per worker "
                              "on large clusters, and at least 4 tasks per worker)")
    command.add_argument("--results", type=Path, metavar="DIR",
                         help="where runs.parquet, sweep.json and the figures go "
                              "(default results/sweeps/<spec name>/)")
    command.add_argument("--archive", type=Path, default=CLOSED_LOOP, metavar="FMU",
                         help="the closed-loop archive (default: the built dist/ClosedLoop.fmu)")
    command.add_argument("--shared-archive", action="store_true",
                         help="the workers read --archive at its path instead of receiving its bytes "
                              "(a file system every worker mounts at the same place)")
    command.add_argument("--scenario-file", type=Path, default=SCENARIO_FILE, metavar="TOML",
                         help="where base scenarios are defined (default scenarios/paper.toml)")
    command.add_argument("--quiet", action="store_true", help="no progress bar and no summary")
    command.add_argument("--no-figures", action="store_true",
                         help="only runs.parquet and sweep.json: no figures, no re-run of the worst run")
    return command


def main(arguments: list[str]) -> None:
    command = parser()
    args = command.parse_args(arguments)
    if not args.archive.is_file():
        command.error(f"--archive {args.archive}: missing; build it with scripts/main.sh")
    if args.workers and args.scheduler:
        command.error("--workers sizes the local cluster; a cluster at --scheduler has its own workers")
    try:
        plan = load(args.spec, args.archive, args.scenario_file)
    except SpecError as error:
        command.error(str(error))
    stem = args.spec.name.removesuffix(".toml").removesuffix(".sweep")
    output = args.results or RESULTS / "sweeps" / stem
    output.mkdir(parents=True, exist_ok=True)

    began = clock.perf_counter()
    if args.scheduler:
        cluster = None
        try:
            client = Client(args.scheduler, timeout="20s")
        except OSError as error:
            raise SystemExit(f"smc-cosim sweep: cannot reach the scheduler at {args.scheduler}: {error}") from None
    else:
        cluster = LocalCluster(n_workers=args.workers or _cores(), threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=":0")
        client = Client(cluster)
    started = clock.perf_counter() - began
    try:
        with _progress_bar(plan.total, args.quiet) as bar:
            table, timing = execute(plan, client, args.archive, batch=args.batch, shared=args.shared_archive,
                                    progress=bar.update)
    except SweepError as error:
        raise SystemExit(f"smc-cosim sweep: {error}") from None
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

    pq.write_table(table, output / "runs.parquet")
    results = _Columns(table)
    summary = {
        "spec": plan.source,
        "runs": plan.total,
        "failed": int((~results.ok).sum()),
        "grid": {name: list(values) for name, values in plan.grid},
        "runs_per_point": plan.runs,
        "seed": plan.seed,
        "archive": str(args.archive),
        "scheduler": args.scheduler or "local",
        "cluster_seconds": started,
        **timing,
        "total_seconds": clock.perf_counter() - began,
    }
    if not args.no_figures:
        summary["figures"] = [path.name for path in sweep_figures(plan, results, output, stem)]
        worst = results.worst()
        if worst is not None:
            summary["worst_run"] = rerun(plan, worst, output / "worst_run.png", stem)
            summary["figures"].append("worst_run.png")
    (output / "sweep.json").write_text(json.dumps(summary, indent=2) + "\n")
    if not args.quiet:
        print(f"{plan.total} runs ({summary['failed']} failed) in {timing['sweep_seconds']:.2f} s on "
              f"{timing['workers']} workers, {timing['runs_per_second']:.0f} runs/s, {timing['tasks']} tasks "
              f"of {timing['batch']}; the cluster took {started:.2f} s to start")
        for metric in METRICS:
            values = results.metrics[metric][results.ok]
            if values.size:
                print(f"  {metric}: median {np.median(values):.4g}, 95% {np.percentile(values, 95):.4g}, "
                      f"max {values.max():.4g}")
        if summary["failed"]:
            first = results.row(int(np.argmin(results.ok)))
            print(f"  first failure, run {first['run']}: {first['message']}")
        if "worst_run" in summary:
            worst = summary["worst_run"]
            print(f"  worst run {worst['run']} (largest e_rms) re-run with the fmpy master: metrics within "
                  f"{worst['max_relative_difference']:.1e} relative")
        print(f"  {output / 'runs.parquet'}")


class _Columns:
    """The columns that the summary and the figures read, as arrays: a million rows as Python
    dictionaries would take gigabytes."""

    def __init__(self, table: pa.Table):
        import pyarrow.compute as pc

        self.table = table
        self.ok = pc.equal(table["status"], "ok").to_numpy(zero_copy_only=False)
        self.points = table["grid_point"].to_numpy()
        self.metrics = {m: pc.fill_null(table[m], math.nan).to_numpy(zero_copy_only=False) for m in METRICS}

    def row(self, index: int) -> dict:
        return self.table.slice(index, 1).to_pylist()[0]

    def worst(self) -> dict | None:
        """The run with the largest e_rms among those that did not fail."""
        if not self.ok.any():
            return None
        return self.row(int(np.nanargmax(np.where(self.ok, self.metrics["e_rms"], -math.inf))))


def _cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


class _progress_bar:
    """tqdm's bar on a terminal, nothing elsewhere or with --quiet."""

    def __init__(self, total: int, quiet: bool):
        self.bar = None
        if not quiet and sys.stderr.isatty():
            from tqdm import tqdm

            self.bar = tqdm(total=total, unit="run", smoothing=0.1)

    def update(self, runs: int) -> None:
        if self.bar is not None:
            self.bar.update(runs)

    def __enter__(self):
        return self

    def __exit__(self, *exception):
        if self.bar is not None:
            self.bar.close()


# --- figures --------------------------------------------------------------------------------


def master_values(plan: Plan, index: int) -> tuple[dict, dict, float, float]:
    """Run `index`'s values as the fmpy master takes them: one dictionary per component."""
    _, values, step, stop = plan.run(index)
    components: dict[str, dict] = {"plant": {}, "controller": {}}
    for name, value in values.items():
        if name != FIXED_STEP:
            component, _, variable = name.partition(".")
            components[component][variable] = value
    return components["plant"], components["controller"], step, stop


def rerun(plan: Plan, row: dict, path: Path, title: str) -> dict:
    """Runs `row` again with the fmpy master on the two archives, checks that its metrics
    are the sweep's, and plots its trajectory."""
    from . import figures, master

    plant, controller, step, stop = master_values(plan, row["run"])
    result = master.run(plant, controller, step=step, stop=stop)
    monitor_start = row.get(MONITOR_START)
    if monitor_start is None:
        monitor_start = plan.readable_start(MONITOR_START)
    ours = reference_metrics(result["time"], result["e"], result["u"], monitor_start)
    difference = max(abs(ours[m] - row[m]) / max(abs(ours[m]), 1e-300) for m in METRICS)

    varying = {name: row[name] for name, _ in plan.grid} | {draw.name: row[draw.name] for draw in plan.draws}
    heading = f"{title}: the worst run, {row['run']} (largest rms e over t >= {monitor_start:g} s)"
    subtitle = textwrap.fill(", ".join(f"{name} = {_short(value)}" for name, value in varying.items()), 110)
    figure, (error, control, angle), shading = figures._time_figure(result, heading, subtitle, 3, [1.2, 1, 1])
    t = result["time"]
    error.plot(t, result["e"], linewidth=0.8, color="C3", label=r"$e = r - \theta$")
    error.axvline(monitor_start, color="0.3", linewidth=0.8, linestyle="--", label="monitor start")
    error.set_ylabel("e (rad)")
    error.text(0.99, 0.95, f"rms e = {row['e_rms']:.4g} rad, max |e| = {row['e_abs_max']:.4g} rad",
               transform=error.transAxes, ha="right", va="top", fontsize=figures.SMALL)
    control.plot(t, result["u"], linewidth=0.5, color="C0", alpha=0.7, label="u")
    control.set_ylabel("u (N·m)")
    control.text(0.99, 0.95, f"u variation = {row['u_variation_per_s']:.4g} per s", transform=control.transAxes,
                 ha="right", va="top", fontsize=figures.SMALL)
    angle.plot(t, result["r"], linewidth=2.0, color="0.65", label="r")
    angle.plot(t, result["theta"], linewidth=0.9, color="C2", label=r"$\theta$")
    angle.set_ylabel(r"$\theta$, r (rad)")
    handles = [h for axes in (error, control, angle) for h in axes.get_legend_handles_labels()[0]]
    figures._save(figure, path, handles + shading)
    return {"run": row["run"], "values": varying, "sweep": {m: row[m] for m in METRICS}, "master": ours,
            "max_relative_difference": difference}


def sweep_figures(plan: Plan, results: _Columns, directory: Path, title: str) -> list[Path]:
    """The distribution of rms e when runs are drawn (for the first ten grid points), a heat
    map per metric over a grid of two dimensions."""
    written = []
    if plan.draws and plan.runs > 1 and results.ok.any():
        written.append(_distribution(plan, results, directory / "rms_e_distribution.png", title))
    varying = [(name, values) for name, values in plan.grid if len(values) > 1]
    if len(varying) == 2:
        written.append(_heat_maps(plan, results, varying, directory / "heat_map.png", title))
    return written


def _short(value) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def _window(plan: Plan) -> str:
    """Where the metrics' window starts, as the figures say it."""
    starts = {values.get(MONITOR_START, plan.readable_start(MONITOR_START)) for _, values, _, _ in plan.bases}
    if MONITOR_START in plan.fixed:
        starts = {plan.fixed[MONITOR_START]}
    if MONITOR_START in dict(plan.grid) or MONITOR_START in {d.name for d in plan.draws} or len(starts) > 1:
        return MONITOR_START
    return f"{starts.pop():g} s"


def _point_label(plan: Plan, point: int) -> str:
    coordinates = plan.coordinates(point)
    return ", ".join(f"{name} = {_short(value)}" for name, value in coordinates.items()) or "every run"


def _distribution(plan: Plan, results: _Columns, path: Path, title: str) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    e_rms = results.metrics["e_rms"]
    # a logarithmic axis has no place for 0, the metric of a window without samples
    shown = results.ok & (e_rms > 0)
    values = {int(point): e_rms[shown & (results.points == point)] for point in np.unique(results.points[shown])}
    bins = np.geomspace(e_rms[shown].min(), e_rms[shown].max(), 60)
    figure, (histogram, cdf) = plt.subplots(1, 2, figsize=(10, 4.2), layout="constrained")
    for number, point in enumerate(sorted(values)[:10]):
        sample = np.sort(values[point])
        colour = f"C{number}"
        label = (f"{_point_label(plan, point)}\nmedian {np.median(sample):.3g}, "
                 f"95 % {np.percentile(sample, 95):.3g}, max {sample[-1]:.3g} rad ({sample.size} runs)")
        histogram.hist(sample, bins=bins, histtype="stepfilled", alpha=0.35, color=colour)
        histogram.hist(sample, bins=bins, histtype="step", color=colour, linewidth=1.0)
        cdf.step(sample, np.arange(1, sample.size + 1) / sample.size, where="post", color=colour, label=label)
    for axes in (histogram, cdf):
        axes.set_xscale("log")
        axes.grid(True, which="both", alpha=0.3)
        axes.set_xlabel(f"rms e over t >= {_window(plan)} (rad)")
    histogram.set_ylabel("runs per bin")
    cdf.set_ylabel("share of runs with rms e at most x")
    cdf.set_ylim(0, 1.02)
    cdf.legend(fontsize=7, loc="lower right")
    failed = int((~results.ok).sum())
    drawn = ", ".join(f"{d.name} ~ {d.law}{list(d.parameters) if d.parameters else ''}" for d in plan.draws)
    figure.suptitle(f"{title}: rms tracking error of {results.ok.size} runs ({failed} failed)\n"
                    + textwrap.fill(drawn, 110), fontsize=10)
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def _heat_maps(plan: Plan, results: _Columns, varying: list[tuple[str, tuple]], path: Path, title: str) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    (y_name, y_values), (x_name, x_values) = varying
    cells = {metric: np.full((len(y_values), len(x_values)), np.nan) for metric in METRICS}
    for point in range(plan.points):
        coordinates = plan.coordinates(point)
        i, j = y_values.index(coordinates[y_name]), x_values.index(coordinates[x_name])
        runs = results.points == point
        if results.ok[runs].all():
            for metric in METRICS:
                cells[metric][i, j] = float(np.mean(results.metrics[metric][runs]))
    base = _base_cell(plan, y_name, y_values, x_name, x_values)
    names = {"e_rms": "rms e (rad)", "e_abs_max": "max |e| (rad)", "u_variation_per_s": "u variation (1/s)"}
    figure, axes = plt.subplots(1, len(METRICS), figsize=(5.2 * len(METRICS), 4.8), layout="constrained")
    annotate = len(x_values) * len(y_values) <= 100
    for each, metric in zip(axes, METRICS, strict=True):
        grid = cells[metric]
        positive = grid[np.isfinite(grid) & (grid > 0)]
        norm = LogNorm(positive.min(), positive.max()) if positive.size else None
        each.set_facecolor("0.8")
        image = each.imshow(grid, origin="lower", aspect="auto", cmap="viridis", norm=norm)
        figure.colorbar(image, ax=each, shrink=0.9)
        each.set_xticks(range(len(x_values)), [_short(v) for v in x_values], rotation=45, fontsize=7)
        each.set_yticks(range(len(y_values)), [_short(v) for v in y_values], fontsize=7)
        each.set_xlabel(x_name)
        each.set_ylabel(y_name)
        mean = " (mean of each point's runs)" if plan.runs > 1 else ""
        each.set_title(names[metric] + mean, fontsize=9)
        if base is not None:
            each.plot(base[1], base[0], marker="x", markersize=9, markeredgewidth=2, color="red")
        for i in range(len(y_values)):
            for j in range(len(x_values)):
                if not np.isfinite(grid[i, j]):
                    each.text(j, i, "failed", ha="center", va="center", fontsize=6, color="0.2")
                elif annotate:
                    light = norm is not None and norm(grid[i, j]) < 0.6
                    each.text(j, i, f"{grid[i, j]:.2g}", ha="center", va="center", fontsize=6,
                              color="white" if light else "black")
    failed = int((~results.ok).sum())
    figure.suptitle(f"{title}: {results.ok.size} runs over {y_name} x {x_name}"
                    + (f", {failed} failed (gray: a point with a failed run)" if failed else "")
                    + ("; x: the base scenario's values" if base is not None else ""))
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def _base_cell(plan: Plan, y_name: str, y_values: tuple, x_name: str, x_values: tuple) -> tuple[int, int] | None:
    """The cell of a single base scenario's own values, where the grid has them."""
    if len(plan.bases) != 1 or "base" in (y_name, x_name):
        return None
    values = plan.bases[0][1] | plan.fixed
    y, x = (values.get(name, plan.readable_start(name)) for name in (y_name, x_name))
    return (y_values.index(y), x_values.index(x)) if y in y_values and x in x_values else None
