"""On the workers: the archive that the sweep's worker plugin (smc_cosim.sweep.cluster)
installs in each worker process, and the batches of runs on it.

Each worker process extracts an archive once, into a temporary directory named by its
SHA-256, and keeps one master.Slave per thread there, reset between runs: each run is
fmi2Reset, the values, set-up and initialization, and one fmi2DoStep over the whole run, after
which the monitor's outputs are the run's metrics. A restored FMU state would not do: every
run sets fixed parameters, which only an instance before initialization accepts."""

from __future__ import annotations

import io
import shutil
import tempfile
import threading
import zipfile
from pathlib import Path

import pyarrow as pa
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException

from ..master import Slave
from ..metrics import MONITOR_METRICS
from .spec import Plan
from .table import record_batch

# what a run reads after its step, in MONITOR_METRICS' order
MONITOR = list(MONITOR_METRICS.values())
# digest -> the archive of that SHA-256 extracted in this process
_ARCHIVES: dict[str, _Archive] = {}
_ARCHIVES_LOCK = threading.Lock()


class _Archive:
    """One archive extracted in this process, with one instance per thread that runs it, kept
    while any sweep's plugin holds it."""

    def __init__(self, digest: str, data: bytes):
        self.digest = digest
        self.holders: set[str] = set()
        self.directory = Path(tempfile.mkdtemp(prefix=f"smc-sweep-{digest[:12]}-"))
        with zipfile.ZipFile(io.BytesIO(data)) as file:
            file.extractall(self.directory)
        known = {v.name for v in read_model_description(str(self.directory)).modelVariables}
        missing = [name for name in MONITOR if name not in known]
        if missing:
            shutil.rmtree(self.directory, ignore_errors=True)
            raise RuntimeError(f"the archive has no {', '.join(missing)}: rebuild it with scripts/main.sh")
        self.local = threading.local()
        self.instances: list[_Instance] = []

    def instance(self) -> _Instance:
        instance = getattr(self.local, "instance", None)
        if instance is None:
            instance = self.local.instance = _Instance(self.directory)
            with _ARCHIVES_LOCK:
                self.instances.append(instance)
        return instance

    def free(self) -> None:
        for instance in self.instances:
            instance.free()
        self.instances.clear()
        shutil.rmtree(self.directory, ignore_errors=True)


class _Instance:
    """This thread's slave of the archive; the log lines of its current run are the message
    of a failed one."""

    def __init__(self, directory: Path):
        self.lines: list[str] = []
        self.slave = Slave(directory, f"sweep-{threading.get_ident()}",
                           logger=lambda category, message: self.lines.append(message))
        self._quiet()
        # a plugin's teardown frees the instance from another thread, never during a run
        self.lock = threading.Lock()
        self.freed = False

    def _quiet(self) -> None:
        # errors are logged whatever the categories; the events of every run would only cost
        self.slave.fmu.setDebugLogging(False, [])

    def run(self, values: dict, stop: float) -> tuple[list[float] | None, str | None]:
        """The monitor's metrics after a run of `stop` seconds from t = 0 with `values`, or
        the FMU's message when it refused."""
        with self.lock:
            if self.freed:
                raise RuntimeError("the sweep's archive was unloaded from this worker during the sweep")
            self.lines.clear()
            slave = self.slave
            try:
                if slave.initialized:
                    slave.reset()
                slave.initialize(0.0, stop, values, grouped=True)
                slave.do_step(0.0, stop)
                return slave.get_values(MONITOR), None
            except FMICallException as error:
                message = " | ".join(self.lines) or str(error)
                slave.renew()
                self._quiet()
                return None, message

    def free(self) -> None:
        with self.lock:
            self.freed = True
            self.slave.free(terminate=False)


def install(digest: str, data: bytes, holder: str) -> None:
    """Extracts the archive of `digest` in this process, unless it is already, for `holder`."""
    with _ARCHIVES_LOCK:
        if digest not in _ARCHIVES:
            _ARCHIVES[digest] = _Archive(digest, data)
        _ARCHIVES[digest].holders.add(holder)


def uninstall(digest: str, holder: str) -> None:
    """Frees the archive of `digest` once its last holder lets it go."""
    with _ARCHIVES_LOCK:
        loaded = _ARCHIVES.get(digest)
        if loaded is None:
            return
        loaded.holders.discard(holder)
        if loaded.holders:
            return
        del _ARCHIVES[digest]
    loaded.free()


def run_batch(first: int, count: int, plan: Plan, digest: str) -> pa.RecordBatch:
    """Runs first .. first + count - 1 of `plan` on this worker's instance of the archive."""
    loaded = _ARCHIVES.get(digest)
    if loaded is None:
        raise RuntimeError(f"archive {digest[:16]} is not on this worker: its plugin did not run")
    instance = loaded.instance()
    outcomes = []
    for index in range(first, first + count):
        base, values, _, stop = plan.run(index)
        metrics, message = instance.run(values, stop)
        outcomes.append((index, base, values, stop, metrics, message))
    return record_batch(plan, outcomes)
