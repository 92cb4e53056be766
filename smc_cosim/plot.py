"""smc-cosim plot RESULTS [RESULTS ...]

Redraws the figures of saved runs from their files alone: for a run folder (one holding
timeseries.csv and scenario.json, as the run command writes them) its five figures; for a
results folder every run folder in it, then its comparison/. Nothing is simulated again."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from . import figures, master
from .outputs import COMPARISON, read_time_series, rebuild_comparison
from .values import Parser


def is_run(folder: Path) -> bool:
    return (folder / "timeseries.csv").is_file() and (folder / "scenario.json").is_file()


def redraw(folder: Path) -> list[Path]:
    """The run's figures from its timeseries.csv and scenario.json."""
    recorded = json.loads((folder / "scenario.json").read_text())
    signals = read_time_series(folder / "timeseries.csv")
    result = master.Result(signals, len(signals["time"]) - 1, recorded["stop"], 0.0, recorded)
    return figures.scenario_figures(result, recorded["name"], folder, recorded.get("paper_figures") or {})


def main(arguments: list[str]) -> None:
    command = Parser(prog="smc-cosim plot", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    command.add_argument("folders", type=Path, nargs="+", metavar="RESULTS",
                         help="a run folder, or a results folder of run folders")
    args = command.parse_args(arguments)
    for folder in args.folders:
        if is_run(folder):
            runs, results = [folder], None
        elif folder.is_dir():
            runs = sorted(f for f in folder.iterdir() if f.name != COMPARISON and is_run(f))
            results = folder
        else:
            command.error(f"{folder} is not a folder")
        if not runs:
            command.error(f"{folder} holds no run (a folder with timeseries.csv and scenario.json)")
        for run in runs:
            drawn = redraw(run)
            print(f"{run}: {len(drawn)} figures")
        if results is not None:
            order = [json.loads((run / "scenario.json").read_text())["scenario"] for run in runs]
            rebuild_comparison(results, order, tuple(run.name for run in runs))
            print(f"{results / COMPARISON}: rebuilt")
