"""What the runner writes: per run metrics.json, scenario.json, timeseries.csv (read back bit
for bit) and the figures, under a name that its overrides make, and results/comparison/ of
every run."""

import json
import subprocess
import sys

import numpy as np

from smc_cosim import master
from smc_cosim.metrics import METRIC_KEYS, metrics
from smc_cosim.outputs import read_time_series, write_time_series

from ..archives import ROOT
from ..runs import SCENARIOS


def test_the_runner_writes_metrics_time_series_figures_and_a_summary_of_every_run(tmp_path):
    def runner(*arguments):
        subprocess.run([sys.executable, "-m", "smc_cosim", "--results", str(tmp_path), *arguments],
                       check=True, capture_output=True, cwd=ROOT)

    runner("--scenario", "mode-1-with-observer", "--stop", "1", "--set", "controller.k_f=0.5")
    # the overrides name the run, which leaves the scenario's own results alone
    name = "mode-1-with-observer+controller.k_f=0.5+stop=1.0"
    written = tmp_path / name
    summary = json.loads((written / "metrics.json").read_text())
    assert tuple(summary) == METRIC_KEYS
    settings = json.loads((written / "scenario.json").read_text())
    assert (settings["scenario"], settings["version"]) == ("mode-1-with-observer", 1)
    assert settings["overrides"] == {"controller.k_f": 0.5, "stop": 1.0}
    assert settings["effective"]["controller"]["k_f"] == 0.5
    for figure in ("switching_signal", "tracking", "tracking_error", "control_input", "disturbance_estimate"):
        assert (written / f"{figure}.png").stat().st_size > 1000
    # the time series reads back to the run's own doubles, and holds every signal
    scenario = SCENARIOS["mode-1-with-observer"]
    again = master.run(scenario.plant, {**scenario.controller, "k_f": 0.5}, stop=1.0)
    series = read_time_series(written / "timeseries.csv")
    assert series.keys() == again.signals.keys()
    for signal, values in again.signals.items():
        assert np.array_equal(series[signal], values), signal
    assert metrics(again) | {"wall_seconds": None} == summary | {"wall_seconds": None}
    # a later run of another scenario keeps the first in the comparison
    runner("--scenario", "mode-1-without-observer", "--stop", "1")
    table = (tmp_path / "comparison" / "summary.md").read_text()
    assert f"| {name} |" in table and "| mode-1-without-observer+stop=1.0 |" in table


def test_the_time_series_names_its_units_and_writes_whole_numbers_as_such(tmp_path):
    result = master.run(stop=0.01)
    path = tmp_path / "timeseries.csv"
    write_time_series(result, path)
    header, first = path.read_text().splitlines()[:2]
    columns = header.split(",")
    assert columns[:3] == ["time [s]", "theta [rad]", "omega [rad/s]"]
    assert "u [N.m]" in columns and "u_variation_per_s [N.m/s]" in columns
    # sigma (Integer) and u_saturated (Boolean) carry no unit and are written as integers
    row = dict(zip(columns, first.split(","), strict=True))
    assert (row["sigma"], row["u_saturated"]) == ("1", "0")
    series = read_time_series(path)
    assert np.array_equal(series["theta"], result["theta"]) and np.array_equal(series["sigma"], result["sigma"])


def test_plot_redraws_a_runs_figures_from_its_files(tmp_path):
    subprocess.run([sys.executable, "-m", "smc_cosim", "--results", str(tmp_path), "--scenario",
                    "paper-with-observer", "--stop", "1"], check=True, capture_output=True, cwd=ROOT)
    run = tmp_path / "paper-with-observer+stop=1.0"
    figures = sorted(run.glob("*.png"))
    for figure in figures:
        figure.unlink()
    (tmp_path / "comparison" / "summary.md").unlink()
    redrawn = subprocess.run([sys.executable, "-m", "smc_cosim", "plot", str(tmp_path)], capture_output=True,
                             text=True, cwd=ROOT)
    assert redrawn.returncode == 0, redrawn.stderr
    assert sorted(run.glob("*.png")) == figures and all(f.stat().st_size > 1000 for f in figures)
    assert "| paper-with-observer+stop=1.0 |" in (tmp_path / "comparison" / "summary.md").read_text()
    missing = subprocess.run([sys.executable, "-m", "smc_cosim", "plot", str(tmp_path / "none")],
                             capture_output=True, text=True, cwd=ROOT)
    assert missing.returncode == 2 and len(missing.stderr.strip().splitlines()) == 1
