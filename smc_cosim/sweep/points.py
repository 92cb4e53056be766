"""A sweep's answer per grid point: for each point its coordinates, its runs and failures,
and the median, mean, 95th percentile and worst of each metric over its runs; and the best
point by one metric's median."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from ..metrics import MONITOR_METRICS
from .spec import Plan
from .table import Columns

STATISTICS = ("median", "mean", "p95", "max")
UNITS = {"e_rms": "rad", "e_abs_max": "rad", "u_variation_per_s": "N.m/s"}


def point_rows(plan: Plan, results: Columns) -> list[dict]:
    rows = []
    for point in range(plan.points):
        runs = results.points == point
        ok = runs & results.ok
        row = {"point": point, **plan.coordinates(point), "runs": int(runs.sum()), "failed": int((runs & ~ok).sum())}
        for metric in MONITOR_METRICS:
            values = results.metrics[metric][ok]
            found = (np.median(values), np.mean(values), np.percentile(values, 95), np.max(values)) if values.size \
                else (None,) * len(STATISTICS)
            row |= {f"{metric}_{s}": None if v is None else float(v) for s, v in zip(STATISTICS, found, strict=True)}
        rows.append(row)
    return rows


def best(rows: list[dict], metric: str) -> dict | None:
    """The point with the smallest median of `metric` among those without failed runs."""
    ranked = [row for row in rows if not row["failed"] and row[f"{metric}_median"] is not None]
    return min(ranked, key=lambda row: row[f"{metric}_median"]) if ranked else None


def coordinates_text(plan: Plan, row: dict) -> str:
    names = list(plan.coordinates(row["point"]))
    return ", ".join(f"{name} = {_short(row[name])}" for name in names) or "every run"


def summary_text(row: dict) -> str:
    """A point's runs and metrics in one line: the value of a single run, the median, 95th
    percentile and worst of several."""
    cells = []
    for metric in MONITOR_METRICS:
        median = row[f"{metric}_median"]
        if median is None:
            continue
        if row["runs"] - row["failed"] == 1:
            cells.append(f"{metric} {median:.4g} {UNITS[metric]}")
        else:
            cells.append(f"{metric} median {median:.4g}, 95 % {row[f'{metric}_p95']:.4g}, max "
                         f"{row[f'{metric}_max']:.4g} {UNITS[metric]}")
    failed = f", {row['failed']} failed" if row["failed"] else ""
    runs = f"{row['runs']} run{'s' if row['runs'] != 1 else ''}{failed}"
    return f"{runs}; {'; '.join(cells) or 'no run ended'}"


def _short(value) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def write(rows: list[dict], directory: Path) -> tuple[Path, Path]:
    """points.csv (every number, units in the header) and points.md (four digits)."""
    columns = list(rows[0])
    header = [f"{c} [{UNITS[m]}]" if (m := c.rsplit("_", 1)[0]) in UNITS and c.rsplit("_", 1)[1] in STATISTICS
              else c for c in columns]
    table = directory / "points.csv"
    with table.open("w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(header)
        writer.writerows([["" if row[c] is None else repr(row[c]) if isinstance(row[c], float) else row[c]
                           for c in columns] for row in rows])
    markdown = directory / "points.md"
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join("" if row[c] is None else _short(row[c]) for c in columns) + " |" for row in rows]
    markdown.write_text("\n".join(lines) + "\n")
    return table, markdown
