"""dwell: the rms error and the chattering index (total variation of u per second) of the
paper's two designs against the dwell time, periodic (tau_D) and random (tau_a, 20 seeds per
point), from 0.05 s to 20 s; and the dwell time above which the observer design tracks
better, if any."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .shared import COLOURS, DESIGNS  # noqa: E402

# the sweeps it runs, of scenarios/analysis/
SPECS = ("dwell-periodic", "dwell-random")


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


