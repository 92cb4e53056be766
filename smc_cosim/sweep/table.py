"""The sweep's table, runs.parquet: one row per run in index order (run, grid_point,
replicate, status, message, base, every variable set in any run, stop, the metrics), built
from the workers' batches, and its columns read back as arrays for the summary and the
figures."""

from __future__ import annotations

import math

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from ..metrics import MONITOR_METRICS
from .spec import Plan

ARROW_TYPES = {"Real": pa.float64(), "Integer": pa.int64(), "Boolean": pa.bool_(), "Enumeration": pa.string()}


def schema(plan: Plan) -> pa.Schema:
    fields = [("run", pa.int64()), ("grid_point", pa.int64()), ("replicate", pa.int64()),
              ("status", pa.string()), ("message", pa.string())]
    if plan.bases[0][0] is not None:
        fields.append(("base", pa.string()))
    fields += [(name, ARROW_TYPES[variable.kind]) for name, variable in plan.columns().items()]
    fields.append(("stop", pa.float64()))
    fields += [(metric, pa.float64()) for metric in MONITOR_METRICS]
    return pa.schema(fields)


def record_batch(plan: Plan, outcomes: list[tuple[int, str | None, dict, float, list | None, str | None]]
                 ) -> pa.RecordBatch:
    """The rows of runs that went (index, base, values, stop, the metrics in MONITOR_METRICS'
    order or None, the FMU's message or None); a variable a run did not set has its start
    value."""
    columns = plan.columns()
    layout = schema(plan)
    rows: dict[str, list] = {name: [] for name in layout.names}
    for index, base, values, stop, metrics, message in outcomes:
        point, replicate = plan.split(index)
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
        for position, metric in enumerate(MONITOR_METRICS):
            rows[metric].append(None if metrics is None else metrics[position])
    return pa.RecordBatch.from_pydict(rows, schema=layout)


class Columns:
    """The columns that the summary and the figures read, as arrays: a million rows as Python
    dictionaries would take gigabytes."""

    def __init__(self, table: pa.Table):
        self.table = table
        self.ok = pc.equal(table["status"], "ok").to_numpy(zero_copy_only=False)
        self.points = table["grid_point"].to_numpy()
        self.metrics = {m: pc.fill_null(table[m], math.nan).to_numpy(zero_copy_only=False) for m in MONITOR_METRICS}

    def row(self, index: int) -> dict:
        return self.table.slice(index, 1).to_pylist()[0]

    def worst(self) -> dict | None:
        """The run with the largest e_rms among those that did not fail."""
        if not self.ok.any():
            return None
        return self.row(int(np.nanargmax(np.where(self.ok, self.metrics["e_rms"], -math.inf))))
