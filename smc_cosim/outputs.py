"""The files the run command writes and reads back: a run's time series (timeseries.csv),
results/comparison/ rebuilt from every run folder, and the metrics of a results folder
compared with a run's (`--expect-metrics`)."""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import numpy as np

from . import figures, master
from .metrics import metrics

COMPARISON = "comparison"


def write_time_series(result: master.Result, path: Path) -> None:
    """Every recorded signal, one row per communication point, headed `name [unit]` where the
    variable declares a unit; Reals in the shortest form that reads back to the same double,
    Integers, Enumerations and Booleans as whole numbers."""
    names = list(result.signals)
    header = [f"{name} [{result.units[name]}]" if name in result.units else name for name in names]

    def column(name: str):
        values = result[name].tolist()
        return (str(int(v)) for v in values) if name in result.whole else map(repr, values)

    with path.open("w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(header)
        writer.writerows(zip(*(column(name) for name in names), strict=True))


def read_time_series(path: Path, names: tuple[str, ...] | None = None) -> dict[str, np.ndarray]:
    """The columns of a time series by name (the header's units left off), as floats."""
    with path.open(newline="") as file:
        header = [re.sub(r" \[.*\]$", "", cell) for cell in next(csv.reader(file))]
    columns = [header.index(name) for name in names] if names else list(range(len(header)))
    table = np.loadtxt(path, delimiter=",", skiprows=1, usecols=columns, ndmin=2)
    return {header[c]: table[:, i] for i, c in enumerate(columns)}


def rebuild_comparison(output: Path, order: list[str], current: tuple[str, ...] = ()) -> None:
    """results/comparison/ from the run folders in `output`: summary.md lists every one, the
    scenario file's first in its order, so that running one scenario never drops the others
    from it; the figure holds the scenario file's own runs and the `current` ones (those the
    command made), so that it does not pile up every variant ever run."""
    runs = {}
    for folder in sorted(output.iterdir()):
        if folder.name != COMPARISON and (folder / "metrics.json").is_file() and (folder / "timeseries.csv").is_file():
            runs[folder.name] = folder
    ranked = sorted(runs, key=lambda name: (order.index(name) if name in order else len(order), name))
    summaries = {name: json.loads((runs[name] / "metrics.json").read_text()) for name in ranked}
    errors = {}
    for name in ranked:
        series = read_time_series(runs[name] / "timeseries.csv", ("time", "e"))
        errors[name] = master.Result(series, summaries[name]["steps"], float(series["time"][-1]),
                                     summaries[name]["wall_seconds"])
    comparison = output / COMPARISON
    comparison.mkdir(parents=True, exist_ok=True)
    shown = {name: errors[name] for name in ranked if name in order or name in current}
    figures.compare_errors(shown or errors, comparison / "tracking_errors_log.png")
    (comparison / "summary.md").write_text(summary_table(summaries))


def differing_metrics(results: dict, directory: Path) -> list[str]:
    """One line per metric of `results` that differs from the one written in directory
    (json keeps every float exactly), leaving out the wall time, which no two runs share."""
    lines = []
    for name, result in results.items():
        written = directory / name / "metrics.json"
        if not written.is_file():
            lines.append(f"{name}: {written} is missing")
            continue
        ours, theirs = metrics(result), json.loads(written.read_text())
        for key in ours.keys() - {"wall_seconds"}:
            if ours[key] != theirs.get(key):
                lines.append(f"{name}: {key} = {ours[key]!r}, {directory} has {theirs.get(key)!r}")
    return sorted(lines)


def summary_table(summaries: dict[str, dict]) -> str:
    """The metrics of every run, as a Markdown table."""
    columns = [
        ("rms e, t>=2", "rms_e_after_2s", "{:.3g}"),
        ("max abs e, t>=2", "max_abs_e_after_2s", "{:.3g}"),
        ("max abs e, t>=10", "max_abs_e_after_10s", "{:.3g}"),
        ("u variation /s, whole run", "u_total_variation_per_s", "{:.4g}"),
        ("max abs u", "max_abs_u", "{:.3g}"),
        ("rms (f - f_hat), t>=2", "rms_f_error_after_2s", "{:.3g}"),
        ("k_f <= abs(f - f_hat used), share of t>=2", "sliding_condition_failing_after_2s", "{:.1%}"),
        ("switches", "switches", "{}"),
        ("wall s", "wall_seconds", "{:.2f}"),
    ]
    lines = [
        "| run | " + " | ".join(title for title, _, _ in columns) + " |",
        "|---|" + "---|" * len(columns),
    ]
    for name, values in summaries.items():
        cells = ["-" if values.get(key) is None else style.format(values[key]) for _, key, style in columns]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
