"""The sweep's figures: the distribution of rms e over drawn runs, a heat map per metric over
a grid of two dimensions, and the worst run re-run with the fmpy master on the two archives,
its metrics checked against the sweep's."""

from __future__ import annotations

import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

from .. import figures, master  # noqa: E402
from ..metrics import MONITOR_METRICS, reference_metrics  # noqa: E402
from .spec import Plan, master_values  # noqa: E402
from .table import Columns  # noqa: E402

MONITOR_START = "controller.monitor_start"


def rerun(plan: Plan, row: dict, path: Path, title: str) -> dict:
    """Runs `row` again with the fmpy master on the two archives, checks that its metrics
    are the sweep's, and plots its trajectory."""
    plant, controller, step, stop = master_values(plan, row["run"])
    result = master.run(plant, controller, step=step, stop=stop)
    monitor_start = row.get(MONITOR_START)
    if monitor_start is None:
        monitor_start = plan.readable_start(MONITOR_START)
    ours = reference_metrics(result["time"], result["e"], result["u"], monitor_start)
    difference = max(abs(ours[m] - row[m]) / max(abs(ours[m]), 1e-300) for m in MONITOR_METRICS)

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
    return {"run": row["run"], "values": varying, "sweep": {m: row[m] for m in MONITOR_METRICS}, "master": ours,
            "max_relative_difference": difference}


def sweep_figures(plan: Plan, results: Columns, directory: Path, title: str) -> list[Path]:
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


# beyond this many grid points, one colour and one legend entry each would not tell them
# apart: a box per point instead
DISTRIBUTIONS_DRAWN = 6
# the most grid points whose boxes are each labelled; beyond, every k-th is
LABELLED_POINTS = 40


def _distribution(plan: Plan, results: Columns, path: Path, title: str) -> Path:
    e_rms = results.metrics["e_rms"]
    # a logarithmic axis has no place for 0, the metric of a window without samples
    shown = results.ok & (e_rms > 0)
    values = {int(point): e_rms[shown & (results.points == point)] for point in np.unique(results.points[shown])}
    if len(values) > DISTRIBUTIONS_DRAWN:
        return _boxes(plan, results, values, path, title)
    bins = np.geomspace(e_rms[shown].min(), e_rms[shown].max(), 60)
    figure, (histogram, cdf) = plt.subplots(1, 2, figsize=(10, 4.2), layout="constrained")
    for number, point in enumerate(sorted(values)):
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


def _short_label(plan: Plan, point: int) -> str:
    """A point's coordinates by their names without the component, where that leaves them
    apart (`c = 2.5, k_f = 0.5`)."""
    coordinates = plan.coordinates(point)
    short = [name.rsplit(".", 1)[-1] for name in coordinates]
    if len(set(short)) < len(short):
        return _point_label(plan, point)
    return ", ".join(f"{name} = {_short(value)}" for name, value in zip(short, coordinates.values(), strict=True))


def _boxes(plan: Plan, results: Columns, values: dict[int, np.ndarray], path: Path, title: str) -> Path:
    """rms e of each grid point's runs as a box (quartiles, median, whiskers at the 5th and 95th
    percentiles), the points in grid order, the best median marked."""
    points = sorted(values)
    figure, axes = plt.subplots(figsize=(min(22.0, 5.0 + 0.28 * len(points)), 5.6), layout="constrained")
    axes.boxplot([values[p] for p in points], positions=range(len(points)), whis=(5, 95), showfliers=False,
                 widths=0.6, medianprops={"color": "C3"})
    medians = [float(np.median(values[p])) for p in points]
    best = int(np.argmin(medians))
    axes.plot(best, medians[best], marker="*", markersize=12, color="C2", linestyle="none",
              label=f"best median: {_point_label(plan, points[best])}, {medians[best]:.3g} rad")
    every = max(1, -(-len(points) // LABELLED_POINTS))
    axes.set_xticks(range(0, len(points), every),
                    [_short_label(plan, p) for p in points[::every]], rotation=60, ha="right", fontsize=7)
    axes.set_yscale("log")
    axes.grid(True, axis="y", which="both", alpha=0.3)
    axes.set_ylabel(f"rms e over t >= {_window(plan)} (rad)")
    axes.legend(fontsize=8, loc="upper right")
    failed = int((~results.ok).sum())
    figure.suptitle(f"{title}: rms tracking error of {results.ok.size} runs ({failed} failed) at {len(points)} grid "
                    f"points, {plan.runs} runs each\nbox: quartiles and median; whiskers: 5th and 95th percentiles",
                    fontsize=10)
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def _heat_maps(plan: Plan, results: Columns, varying: list[tuple[str, tuple]], path: Path, title: str) -> Path:
    (y_name, y_values), (x_name, x_values) = varying
    cells = {metric: np.full((len(y_values), len(x_values)), np.nan) for metric in MONITOR_METRICS}
    for point in range(plan.points):
        coordinates = plan.coordinates(point)
        i, j = y_values.index(coordinates[y_name]), x_values.index(coordinates[x_name])
        runs = results.points == point
        if results.ok[runs].all():
            for metric in MONITOR_METRICS:
                cells[metric][i, j] = float(np.mean(results.metrics[metric][runs]))
    base = _base_cell(plan, y_name, y_values, x_name, x_values)
    names = {"e_rms": "rms e (rad)", "e_abs_max": "max |e| (rad)", "u_variation_per_s": "u variation (N.m/s)"}
    figure, axes = plt.subplots(1, len(MONITOR_METRICS), figsize=(5.2 * len(MONITOR_METRICS), 4.8),
                                layout="constrained")
    annotate = len(x_values) * len(y_values) <= 100
    for each, metric in zip(axes, MONITOR_METRICS, strict=True):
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
