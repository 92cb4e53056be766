"""smc-cosim sweep SPEC [--scheduler tcp://HOST:PORT] [--workers N] [--batch N]
[--results DIR] [--archive FMU] [--shared-archive] [--quiet] [--no-figures] [--allow-failures]
smc-cosim sweep --list

SPEC is a specification file, or the name of a bundled one (`gain-grid`, `gain-grid-random`, `monte-carlo`;
`--list` shows them and where they are, to copy and edit).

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
package/test_sweep.py). A restored FMU state would not do: every run sets fixed parameters, which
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
import json
import sys
import time as clock
from pathlib import Path

import numpy as np

from ..locations import RESULTS, ROOT, SCENARIO_FILE, archive
from ..metrics import MONITOR_METRICS
from ..progress import ProgressBar
from ..values import Parser, positive_count

# the sweeps this package carries (scenarios/*.sweep.toml), by name
BUNDLED = ROOT / "scenarios"
# the exit status of a sweep with failed runs (usage errors exit with 2)
RUNS_FAILED = 3
EXTRA = "the sweep extra: pip install '<checkout or sdist>[sweep]' (dask, distributed, pyarrow, tqdm)"


def bundled() -> dict[str, Path]:
    found = {path.name.removesuffix(".sweep.toml"): path for path in BUNDLED.glob("*.sweep.toml")}
    return dict(sorted(found.items()))


def specification(text: str) -> Path:
    """A specification file, or a bundled specification's name."""
    path = Path(text)
    if path.is_file():
        return path
    found = bundled().get(text.removesuffix(".sweep.toml"))
    if found is None:
        names = ", ".join(bundled())
        raise argparse.ArgumentTypeError(f"{text!r} is neither a file nor a bundled sweep ({names}; "
                                         "smc-cosim sweep --list shows where they are)")
    return found


def listing() -> str:
    """Each bundled sweep: its name, the first sentence of its opening comment and its path."""
    lines = []
    for name, path in bundled().items():
        comment = []
        for line in path.read_text().splitlines():
            if not line.startswith("#"):
                break
            comment.append(line.lstrip("#").strip())
        first = " ".join(comment).split(": ")[0].split(". ")[0].rstrip(".")
        lines.append(f"{name}: {first}\n    {path}")
    return "\n".join(lines)


def parser() -> Parser:
    command = Parser(prog="smc-cosim sweep", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    command.add_argument("spec", type=specification, nargs="?", metavar="SPEC",
                         help="the sweep's specification file, or a bundled one's name")
    command.add_argument("--list", action="store_true", help="the bundled specifications, and where they are")
    command.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                         help="run on this Dask cluster (default: a LocalCluster of --workers processes)")
    command.add_argument("--workers", type=positive_count, metavar="N",
                         help="worker processes of the local cluster (default: one per core)")
    command.add_argument("--batch", type=positive_count, metavar="N",
                         help="runs per task (default: the spec's, or 4 million steps per task, 20,000 per worker "
                              "on large clusters, and at least 4 tasks per worker)")
    command.add_argument("--results", type=Path, metavar="DIR",
                         help="where runs.parquet, sweep.json and the figures go "
                              "(default results/sweeps/<spec name>/)")
    command.add_argument("--archive", type=Path, default=archive("ClosedLoop"), metavar="FMU",
                         help="the closed-loop archive (default: the built dist/ClosedLoop.fmu)")
    command.add_argument("--shared-archive", action="store_true",
                         help="the workers read --archive at its path instead of receiving its bytes "
                              "(a file system every worker mounts at the same place)")
    command.add_argument("--scenario-file", type=Path, default=SCENARIO_FILE, metavar="TOML",
                         help="where base scenarios are defined (default scenarios/paper.toml)")
    command.add_argument("--quiet", action="store_true", help="no progress bar and no summary")
    command.add_argument("--no-figures", action="store_true",
                         help="only runs.parquet and sweep.json: no figures, no re-run of the worst run")
    command.add_argument("--rank-by", choices=MONITOR_METRICS, default="e_rms",
                         help="the metric whose median names the best grid point (default e_rms)")
    command.add_argument("--allow-failures", action="store_true",
                         help=f"exit 0 when runs failed (default: exit {RUNS_FAILED}, after writing the results)")
    return command


def main(arguments: list[str]) -> None:
    command = parser()
    args = command.parse_args(arguments)
    if args.list:
        print(listing())
        return
    if args.spec is None:
        command.error("give a specification file or a bundled sweep's name (smc-cosim sweep --list)")
    try:
        import pyarrow.parquet as pq

        from . import points
        from .cluster import SweepError, connected, cores, execute
        from .figures import rerun, sweep_figures
        from .spec import SpecError, load
        from .table import Columns
    except ImportError as error:
        command.exit(2, f"smc-cosim sweep: needs {EXTRA}; {error}\n")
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
    try:
        with connected(args.scheduler, args.workers or cores()) as client:
            started = clock.perf_counter() - began
            with ProgressBar(plan.total, quiet=args.quiet) as bar:
                table, timing = execute(plan, client, args.archive, batch=args.batch, shared=args.shared_archive,
                                        progress=bar.update)
    except SweepError as error:
        raise SystemExit(f"smc-cosim sweep: {error}") from None

    pq.write_table(table, output / "runs.parquet")
    results = Columns(table)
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
    rows = points.point_rows(plan, results)
    points.write(rows, output)
    chosen = points.best(rows, args.rank_by)
    summary["best_point"] = None if chosen is None else {"by": f"median {args.rank_by}", **chosen}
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
        # per grid point: every point of a small grid, the best few of a large one
        ranked = sorted(rows, key=lambda row: (row["failed"] > 0, row[f"{args.rank_by}_median"] is None,
                                               row[f"{args.rank_by}_median"] or 0.0))
        shown = ranked if len(rows) <= 10 else ranked[:5]
        if len(rows) > 1:
            which = ("each grid point" if len(shown) == len(rows)
                     else f"the best {len(shown)} of {len(rows)} grid points")
            print(f"  {which} by median {args.rank_by} (all in {output / 'points.md'}):")
        for row in shown:
            print(f"  {points.coordinates_text(plan, row)}: {points.summary_text(row)}")
        if chosen is not None and len(rows) > 1:
            print(f"  best by median {args.rank_by}: {points.coordinates_text(plan, chosen)}")
        if summary["failed"]:
            first = results.row(int(np.argmin(results.ok)))
            print(f"  first failure, run {first['run']}: {first['message']}")
        if "worst_run" in summary:
            worst = summary["worst_run"]
            print(f"  worst run {worst['run']} (largest e_rms) re-run with the fmpy master: metrics within "
                  f"{worst['max_relative_difference']:.1e} relative")
        print(f"  {output / 'runs.parquet'}")
    if summary["failed"] and not args.allow_failures:
        first = results.row(int(np.argmin(results.ok)))
        print(f"smc-cosim sweep: {summary['failed']} of {plan.total} runs failed (the first, run {first['run']}: "
              f"{first['message']}); the results are in {output}; --allow-failures accepts failed runs",
              file=sys.stderr)
        raise SystemExit(RUNS_FAILED)
