"""smc-cosim analyze dwell|pareto|all [--workers N] [--results DIR]

Where the observer pays off: the paper's two designs (with the observer, c = 2.5, k_f = 0.25;
without it, c = 2.85, k_f = 5) run as sweeps of ClosedLoop.fmu (smc_cosim.sweep), from the
specifications in scenarios/analysis/, with the controller's tracking measures over t >= 2 s
as the metrics.

- dwell: the rms error and the chattering index (total variation of u per second) against
  the dwell time, periodic (tau_D) and random (tau_a, 20 seeds per point), from 0.05 s to
  20 s; and the dwell time above which the observer design tracks better, if any.
- pareto: chattering against tracking over the switching gain k_f of the sign law and the
  boundary layer phi of the saturation law, both designs, in the paper's switched scenario;
  the configurations that no other beats on both.

Each writes its sweeps' runs.parquet, a figure and a Markdown table into
results/analysis/<analysis>/."""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402
from distributed import Client, LocalCluster  # noqa: E402

from .cli import Parser  # noqa: E402
from .locations import RESULTS, ROOT, SCENARIO_FILE  # noqa: E402
from .sweep import CLOSED_LOOP, SweepError, execute  # noqa: E402
from .sweep_spec import SpecError, load  # noqa: E402

SPECS = ROOT / "scenarios" / "analysis"
ANALYSES = {
    "dwell": ("dwell-periodic", "dwell-random"),
    "pareto": ("pareto-sign", "pareto-saturation"),
}
DESIGNS = {"paper-with-observer": "with observer", "paper-without-observer": "without observer"}
COLOURS = {"paper-with-observer": "tab:blue", "paper-without-observer": "tab:orange"}
# rms e (rad) below which a configuration counts as tracking at all
TRACKING = 0.05


def run_specs(names: tuple[str, ...], client: Client, output: Path) -> dict[str, dict[str, np.ndarray]]:
    """Each specification's runs, as columns, also written as <output>/<name>.parquet."""
    tables = {}
    for name in names:
        plan = load(SPECS / f"{name}.sweep.toml", CLOSED_LOOP, SCENARIO_FILE)
        table, _ = execute(plan, client)
        pq.write_table(table, output / f"{name}.parquet")
        failed = [m for m, s in zip(table.column("message").to_pylist(), table.column("status").to_pylist(),
                                     strict=True) if s != "ok"]
        if failed:
            raise SweepError(f"{name}: {len(failed)} runs failed, the first with: {failed[0]}")
        tables[name] = {column: np.array(table.column(column).to_pylist()) for column in table.column_names}
    return tables


def by_design(columns: dict[str, np.ndarray], parameter: str) -> dict[str, tuple[np.ndarray, dict]]:
    """Per design: the parameter's grid and, per metric, the values at each grid point
    (one row per replicate)."""
    designs = {}
    for base in DESIGNS:
        mine = columns["base"] == base
        grid = np.unique(columns[parameter][mine])
        values = {}
        for metric in ("e_rms", "u_variation_per_s"):
            values[metric] = np.array([columns[metric][mine & (columns[parameter] == x)] for x in grid]).T
        designs[base] = (grid, values)
    return designs


def crossover(designs: dict) -> float | None:
    """The smallest grid value from which on the observer design's median rms error stays
    below the other's; None if there is none on the grid."""
    grid, with_observer = designs["paper-with-observer"]
    _, without = designs["paper-without-observer"]
    better = np.median(with_observer["e_rms"], axis=0) < np.median(without["e_rms"], axis=0)
    if not better[-1]:
        return None
    first = len(better) - np.argmin(better[::-1]) if not better.all() else 0
    return float(grid[first])


def dwell(tables: dict, output: Path) -> list[str]:
    figure, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    lines = ["| switching | design | rms e at 0.05 s | at 2 s | at 20 s "
             "| u variation /s at 0.05 s | at 2 s | at 20 s |",
             "|---|---|---|---|---|---|---|---|"]
    found = {}
    for column, (name, parameter, label) in enumerate((("dwell-periodic", "plant.tau_D", "periodic switching"),
                                                        ("dwell-random", "plant.tau_a", "random switching"))):
        designs = by_design(tables[name], parameter)
        found[label] = crossover(designs)
        for row, metric in enumerate(("e_rms", "u_variation_per_s")):
            plot = axes[row][column]
            for base, (grid, values) in designs.items():
                median = np.median(values[metric], axis=0)
                plot.loglog(grid, median, marker="o", markersize=3, color=COLOURS[base], label=DESIGNS[base])
                if values[metric].shape[0] > 1:
                    low, high = np.percentile(values[metric], [10, 90], axis=0)
                    plot.fill_between(grid, low, high, color=COLOURS[base], alpha=0.2, linewidth=0)
            plot.axvline(2.0, color="0.5", linestyle=":", linewidth=1)
            plot.grid(True, which="both", alpha=0.3)
        axes[0][column].set_title(label + (": median and 10-90 % of 20 seeds" if column else ""), fontsize=10)
        axes[1][column].set_xlabel(f"{parameter.split('.')[1]} (s)")
        for base, (grid, values) in designs.items():
            at = [np.median(values[m][:, np.argmin(np.abs(grid - x))]) for m in ("e_rms", "u_variation_per_s")
                  for x in (0.05, 2.0, 20.0)]
            lines.append(f"| {label} | {DESIGNS[base]} | " + " | ".join(f"{v:.3g}" for v in at) + " |")
    axes[0][0].set_ylabel("rms e, t >= 2 s (rad)")
    axes[1][0].set_ylabel("total variation of u (N.m/s)")
    axes[0][0].legend(fontsize=8)
    figure.suptitle("Tracking and chattering of the paper's two designs against the dwell time "
                    "(dotted: the paper's 2 s)")
    figure.tight_layout()
    figure.savefig(output / "dwell.png", dpi=110)
    plt.close(figure)
    for label, value in found.items():
        lines.append("")
        lines.append(f"{label}: the design with the observer tracks better from "
                     + (f"{value:g} s on" if value is not None else "no dwell time on the grid (0.05 to 20 s)"))
    return lines


def pareto(tables: dict, output: Path) -> list[str]:
    points = []
    for name, law in (("pareto-sign", "sign"), ("pareto-saturation", "saturation")):
        columns = tables[name]
        for k in range(len(columns["run"])):
            phi = float(columns["controller.phi"][k]) if law == "saturation" else None
            points.append({"design": str(columns["base"][k]), "law": law, "k_f": float(columns["controller.k_f"][k]),
                           "phi": phi, "e_rms": float(columns["e_rms"][k]),
                           "u_variation_per_s": float(columns["u_variation_per_s"][k])})
    for point in points:
        point["front"] = not any(
            other["e_rms"] <= point["e_rms"] and other["u_variation_per_s"] <= point["u_variation_per_s"]
            and (other["e_rms"] < point["e_rms"] or other["u_variation_per_s"] < point["u_variation_per_s"])
            for other in points)
    figure, axes = plt.subplots(figsize=(8.5, 6))
    markers = {"sign": "o", "saturation": "s"}
    for design in DESIGNS:
        for law in markers:
            mine = [p for p in points if p["design"] == design and p["law"] == law]
            axes.scatter([p["u_variation_per_s"] for p in mine], [p["e_rms"] for p in mine], s=18,
                         marker=markers[law], color=COLOURS[design], alpha=0.6,
                         label=f"{DESIGNS[design]}, {law} law")
    front = sorted((p for p in points if p["front"]), key=lambda p: p["u_variation_per_s"])
    axes.plot([p["u_variation_per_s"] for p in front], [p["e_rms"] for p in front], color="k", linewidth=1,
              label="not beaten on both (Pareto front)")
    for design, k_f in (("paper-with-observer", 0.25), ("paper-without-observer", 5.0)):
        paper = next(p for p in points if p["design"] == design and p["law"] == "sign" and p["k_f"] == k_f)
        axes.annotate(f"paper, {DESIGNS[design]}", (paper["u_variation_per_s"], paper["e_rms"]), fontsize=8,
                      xytext=(6, 6), textcoords="offset points")
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("chattering: total variation of u per second, t >= 2 s (N.m/s)")
    axes.set_ylabel("tracking: rms e, t >= 2 s (rad)")
    axes.set_title("Chattering against tracking, the paper's switched scenario (tau_D = 2 s)\n"
                   "u's smooth part alone varies by about 1.25 N.m/s", fontsize=10)
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(output / "pareto.png", dpi=110)
    plt.close(figure)
    # the front's far end is runs that do not track at all: the table keeps those that do
    tracking = [p for p in front if p["e_rms"] <= TRACKING]
    lines = [f"The front, {len(front)} configurations, of which these {len(tracking)} keep rms e within "
             f"{TRACKING} rad:", "",
             "| design | law | k_f | phi | rms e (rad) | u variation /s |", "|---|---|---|---|---|---|"]
    for p in sorted(tracking, key=lambda p: p["e_rms"]):
        phi = "-" if p["phi"] is None else f"{p['phi']:g}"
        lines.append(f"| {DESIGNS[p['design']]} | {p['law']} | {p['k_f']:g} | {phi} | {p['e_rms']:.3g} | "
                     f"{p['u_variation_per_s']:.3g} |")
    for design, k_f in (("paper-with-observer", 0.25), ("paper-without-observer", 5.0)):
        paper = next(p for p in points if p["design"] == design and p["law"] == "sign" and p["k_f"] == k_f)
        beaten = sum(p["e_rms"] < paper["e_rms"] and p["u_variation_per_s"] < paper["u_variation_per_s"]
                     for p in points)
        lines += ["", f"The paper's design {DESIGNS[design]} (sign law, k_f = {k_f:g}): rms e "
                      f"{paper['e_rms']:.3g} rad at {paper['u_variation_per_s']:.3g} N.m/s; {beaten} of the "
                      f"{len(points)} configurations beat it on both"]
    return lines


def main(arguments: list[str]) -> None:
    command = Parser(prog="smc-cosim analyze", description=__doc__,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    command.add_argument("analysis", choices=(*ANALYSES, "all"))
    command.add_argument("--workers", type=int, metavar="N", help="worker processes (default: one per core)")
    command.add_argument("--results", type=Path, metavar="DIR", help="default results/analysis/")
    args = command.parse_args(arguments)
    if not CLOSED_LOOP.is_file():
        command.error(f"{CLOSED_LOOP} is missing: build the archives with scripts/main.sh")
    chosen = list(ANALYSES) if args.analysis == "all" else [args.analysis]
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=":0")
    try:
        with Client(cluster) as client:
            for analysis in chosen:
                output = (args.results or RESULTS / "analysis") / analysis
                output.mkdir(parents=True, exist_ok=True)
                tables = run_specs(ANALYSES[analysis], client, output)
                lines = (dwell if analysis == "dwell" else pareto)(tables, output)
                (output / f"{analysis}.md").write_text("\n".join(lines) + "\n")
                print(f"{output}:\n" + "\n".join(lines))
    except (SpecError, SweepError) as error:
        raise SystemExit(f"smc-cosim analyze: {error}") from None
    finally:
        cluster.close()
