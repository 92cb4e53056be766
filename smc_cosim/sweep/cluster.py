"""The sweep on Dask distributed, from the client: the cluster to run on, the worker plugin
that carries the archive, and the tasks, batches of consecutive runs, gathered into one
table in run order.

The archive reaches the workers through a Dask worker plugin holding its bytes (or, shared,
its path, which every worker must be able to read at that path): the scheduler keeps the
plugin and hands it to every worker, including those that join or replace one later, and
each worker process installs it once (smc_cosim.sweep.batches); the plugin's teardown frees
it. A worker whose file differs from the client's refuses the sweep rather than run another
archive. `client.upload_file` would put an .fmu on sys.path, and scattering the bytes would
not reach a worker that replaces a lost one."""

from __future__ import annotations

import hashlib
import math
import os
import re
import time as clock
import uuid
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import pyarrow as pa
from distributed import Client, LocalCluster, as_completed
from distributed.diagnostics.plugin import WorkerPlugin

from ..locations import archive
from .batches import install, run_batch, uninstall
from .spec import Plan
from .table import schema

CLOSED_LOOP = archive("ClosedLoop")
# about half a second of closed-loop steps per task at ~110 ns each: Dask's ~2 ms per task
# stays a fraction of a percent of the work
TASK_STEPS = 4_000_000
# the scheduler spends about 1 ms of CPU per task (docs/SWEEPS.md): with W workers a task must
# last 2 W ms for it to stay half idle, about 20,000 steps per worker
STEPS_PER_WORKER = 20_000
# tasks per worker at least, so that the last ones even out the workers' finishing times
TASKS_PER_WORKER = 4


class SweepError(RuntimeError):
    """A sweep the cluster cannot run; the message is one line."""


def cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


@contextmanager
def connected(scheduler: str | None = None, workers: int | None = None) -> Iterator[Client]:
    """A client of the cluster at `scheduler`, or of a local cluster of `workers` processes of
    one thread each (LocalCluster's own count without it), closed with its cluster on exit."""
    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout="20s")
        except OSError as error:
            raise SweepError(f"cannot reach the scheduler at {scheduler}: {error}") from None
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=":0")
        client = Client(cluster)
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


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
        install(self.digest, data, self.name)

    def teardown(self, worker) -> None:
        uninstall(self.digest, self.name)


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


def missing_module(error: BaseException) -> bool:
    """Whether a worker failed to import a module: Dask hands a plugin's ImportError back as
    a plain Exception that carries its text."""
    return isinstance(error, ImportError) or "ModuleNotFoundError" in str(error) or "No module named" in str(error)


def not_installed(error: BaseException) -> str:
    found = re.search(r"No module named '[^']+'", str(error))
    return (f"a worker cannot import what the sweep needs ({found.group(0) if found else error}): every worker "
            "needs the same smc-cosim package installed, with its sweep extra (pip install '<checkout>[sweep]')")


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
    except Exception as error:
        if missing_module(error):
            raise SweepError(not_installed(error)) from None
        if isinstance(error, (OSError, RuntimeError)):
            raise SweepError(f"a worker cannot load the archive: {error}") from None
        raise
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
    except BaseException as error:
        client.cancel([future for future in futures if future is not None])
        if missing_module(error):
            raise SweepError(not_installed(error)) from None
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
