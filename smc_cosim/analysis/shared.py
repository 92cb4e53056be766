"""What the analyses share: the paper's two designs, the specifications of the analyses that
run as sweeps of ClosedLoop.fmu (scenarios/analysis/), their runs, and the tables' measures of
a run of the fmpy master on the two archives."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
from distributed import Client

from .. import master
from ..locations import ROOT, SCENARIO_FILE
from ..metrics import metrics, reference_metrics
from ..progress import ProgressBar
from ..sweep.cluster import CLOSED_LOOP, SweepError, execute
from ..sweep.spec import load

SPECS = ROOT / "scenarios" / "analysis"
DESIGNS = {"paper-with-observer": "with observer", "paper-without-observer": "without observer"}
COLOURS = {"paper-with-observer": "tab:blue", "paper-without-observer": "tab:orange"}
# the window of every measure, as the controller's monitor_start and smc_cosim.metrics count it
SETTLE = 2.0


def run_specs(names: tuple[str, ...], client: Client, output: Path) -> dict[str, dict[str, np.ndarray]]:
    """Each specification's runs, as columns, also written as <output>/<name>.parquet."""
    tables = {}
    for name in names:
        plan = load(SPECS / f"{name}.sweep.toml", CLOSED_LOOP, SCENARIO_FILE)
        with ProgressBar(plan.total, name) as bar:
            table, _ = execute(plan, client, progress=bar.update)
        pq.write_table(table, output / f"{name}.parquet")
        failed = [m for m, s in zip(table.column("message").to_pylist(), table.column("status").to_pylist(),
                                     strict=True) if s != "ok"]
        if failed:
            raise SweepError(f"{name}: {len(failed)} runs failed, the first with: {failed[0]}")
        tables[name] = {column: np.array(table.column(column).to_pylist()) for column in table.column_names}
    return tables


def measures(result: master.Result) -> dict[str, float | int | None]:
    """The tables' measures of one master run, smc_cosim.metrics' own, except the chattering
    index: the total variation of u per second over t >= 2 s, as the sweeps' monitor counts it
    (smc_cosim.metrics.reference_metrics), so that it compares with the dwell and Pareto tables
    (metrics' u_total_variation_per_s is over the whole run)."""
    found = metrics(result)
    chattering = reference_metrics(result["time"], result["e"], result["u"], SETTLE)["u_variation_per_s"]
    return {
        "e_rms": found["rms_e_after_2s"],
        "e_abs_max_after_10s": found["max_abs_e_after_10s"],
        "u_variation_per_s": chattering,
        "f_error_rms": found["rms_f_error_after_2s"],
        "sliding_failing": found["sliding_condition_failing_after_2s"],
        "u_abs_max": found["max_abs_u"],
        "switches": found["switches"],
    }


