"""modes: four modes under random switching at the average dwell time of the paper's
Theorem 1, tau_a = tau_D / (N0 + 2) = 0.5 s with tau_D = 2 s and N0 = 2, both designs over
--seeds switching signals (default 50), against the same at two modes: the median and
quartiles of each metric, and whether every run visited every mode. Runs of the fmpy master
on the Dask workers, for the signal a sweep does not keep (sigma)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pyarrow as pa  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402
from distributed import Client, as_completed  # noqa: E402

from .. import figures, master, scenarios  # noqa: E402
from ..locations import SCENARIO_FILE  # noqa: E402
from ..progress import ProgressBar  # noqa: E402
from .shared import COLOURS, DESIGNS, measures  # noqa: E402

# the chatter bound N0 of the paper's Theorem 1, the mode counts, the seeds per design and count
CHATTER_BOUND = 2
MODE_COUNTS = (2, 4)
SEEDS = 50


def dwell_excess(times: np.ndarray, tau_a: float) -> float:
    """The largest N(t0, t) - (t - t0) / tau_a over the closed intervals [t0, t] of a run with
    switches at `times` (0 without switches): the average-dwell-time class with chatter bound
    N0 is where it stays <= N0. For switches i <= j it is (j - i + 1) - (s_j - s_i) / tau_a."""
    if len(times) == 0:
        return 0.0
    g = np.arange(len(times)) - np.asarray(times) / tau_a
    return float(np.max(g - np.minimum.accumulate(g)) + 1.0)


def switch_times(result: master.Result) -> np.ndarray:
    """The communication points at which the recorded mode differs from the one before."""
    return result["time"][1:][np.diff(result["sigma"]) != 0]


def random_values(base: str, n_modes: int, seed: int, tau_a: float) -> tuple[dict, dict, float, float]:
    """Plant and controller values, step and stop of `base` under random switching."""
    scenario = scenarios.load(SCENARIO_FILE)[base]
    plant = {**scenario.plant, "switching_law": "random", "tau_a": tau_a, "N0": CHATTER_BOUND, "seed": seed,
             "n_modes": n_modes}
    plant.pop("tau_D", None)
    return plant, {**scenario.controller, "n_modes": n_modes}, scenario.step, scenario.stop


def modes_run(base: str, n_modes: int, seed: int, tau_a: float) -> dict:
    """One run of the modes analysis, on a worker: its measures, the modes it visited and how
    close its switching came to the average-dwell-time bound."""
    plant, controller, step, stop = random_values(base, n_modes, seed, tau_a)
    result = master.run(plant, controller, step=step, stop=stop)
    return {"base": base, "n_modes": n_modes, "seed": seed, **measures(result),
            "modes_visited": int(np.unique(result["sigma"]).size),
            "dwell_excess": dwell_excess(switch_times(result), tau_a)}


def average_dwell() -> tuple[float, float]:
    """The paper's tau_D (its switched scenario's dwell time) and Theorem 1's tau_a = tau_D / (N0 + 2)."""
    tau_d = float(scenarios.load(SCENARIO_FILE)["paper-with-observer"].plant["tau_D"])
    return tau_d, tau_d / (CHATTER_BOUND + 2)


def quartiles(values) -> str:
    low, median, high = np.percentile(np.asarray(values, dtype=float), [25, 50, 75])
    return f"{median:.3g} [{low:.3g}, {high:.3g}]"


def modes(client: Client, output: Path, seeds: int = SEEDS) -> list[str]:
    tau_d, tau_a = average_dwell()
    jobs = [(base, n, seed) for n in MODE_COUNTS for base in DESIGNS for seed in range(1, seeds + 1)]
    futures = client.map(modes_run, *zip(*jobs, strict=True), tau_a=tau_a)
    with ProgressBar(len(futures), "modes") as bar:
        for _ in as_completed(futures):
            bar.update(1)
    rows = client.gather(futures)
    pq.write_table(pa.Table.from_pylist(rows), output / "modes-runs.parquet")
    groups = {(n, base): [row for row in rows if row["n_modes"] == n and row["base"] == base]
              for n in MODE_COUNTS for base in DESIGNS}
    many = max(MODE_COUNTS)
    example = {}
    for base in DESIGNS:
        plant, controller, step, stop = random_values(base, many, 1, tau_a)
        example[base] = master.run(plant, controller, step=step, stop=stop)
    modes_figure(example, groups, tau_a, output / "modes.png")
    effective, nominal = (example["paper-with-observer"].settings["effective"][c] for c in ("plant", "controller"))
    lines = [f"Random switching at the average dwell time of the paper's Theorem 1, tau_a = tau_D / (N0 + 2) = "
             f"{tau_d:g} / ({CHATTER_BOUND} + 2) = {tau_a:g} s, with its tau_D = {tau_d:g} s and chatter bound "
             f"N0 = {CHATTER_BOUND}: the plant's law keeps N(t0, t) <= N0 + (t - t0) / tau_a on every interval "
             "and switches to a mode drawn uniformly among the others. Plant seeds 1 to "
             f"{seeds} for each design and mode count (the same switching signals for both designs), 20 s at "
             "h = 1 ms on the fmpy master; the controller's n_modes equals the plant's. Each cell: median "
             "[lower quartile, upper quartile] over the seeds; measures over t >= 2 s unless said.", "",
             "| modes | design | rms e (rad) | max abs(e), t >= 10 s (rad) | u variation /s (N.m/s) | switches "
             "| runs that visited every mode |", "|---|---|---|---|---|---|---|"]
    for (n, base), mine in groups.items():
        visited = sum(row["modes_visited"] == n for row in mine)
        lines.append(f"| {n} | {DESIGNS[base]} | {quartiles([r['e_rms'] for r in mine])} | "
                     f"{quartiles([r['e_abs_max_after_10s'] for r in mine])} | "
                     f"{quartiles([r['u_variation_per_s'] for r in mine])} | "
                     f"{quartiles([r['switches'] for r in mine])} | {visited} of {len(mine)} |")
    four = [row for row in rows if row["n_modes"] == many]
    excess = max(row["dwell_excess"] for row in rows)
    lines += ["", f"Of the {len(four)} runs with {many} modes, {sum(r['modes_visited'] == many for r in four)} "
                  f"visited all {many} (the fewest modes any visited: {min(r['modes_visited'] for r in four)}). "
                  f"The largest N(t0, t) - (t - t0) / tau_a over every interval of every run: "
                  f"{excess:.3g}, {'at most' if excess <= CHATTER_BOUND + 1e-9 else 'above'} N0 = {CHATTER_BOUND}, "
                  "as the average-dwell-time class requires.", "",
              f"The lumped modes of the {many}-mode runs (the archives' defaults):", "",
              "| mode | a (rad/(N.m.s2)) | b (1/s) | f_offset (rad/s2) | f_amplitude (rad/s2) "
              "| controller's nominal a, b |", "|---|---|---|---|---|---|"]
    for i in range(1, many + 1):
        lines.append(f"| {i} | {effective[f'a{i}']:g} | {effective[f'b{i}']:g} | {effective[f'f_offset{i}']:g} | "
                     f"{effective[f'f_amplitude{i}']:g} | {nominal[f'a{i}']:g}, {nominal[f'b{i}']:g} |")
    return lines


def modes_figure(example: dict[str, master.Result], groups: dict, tau_a: float, path: Path) -> None:
    figure = plt.figure(figsize=(13, 7.5), layout="constrained")
    grid = figure.add_gridspec(2, 2, width_ratios=[1.6, 1])
    switching = figure.add_subplot(grid[0, 0])
    error = figure.add_subplot(grid[1, 0], sharex=switching)
    first = next(iter(example.values()))
    t = first["time"]
    spans = figures._mode_spans(t, first["sigma"])
    for each in (switching, error):
        shading = figures._shade(each, spans)
        each.grid(True, alpha=0.3)
        each.set_xlim(t[0], t[-1])
    modes = np.unique(first["sigma"]).astype(int)
    switching.step(t, first["sigma"], where="post", color="k", linewidth=0.9)
    switching.set_yticks(modes)
    switching.set_ylim(modes.min() - 0.3, modes.max() + 0.3)
    switching.set_ylabel(r"mode $\sigma$")
    switching.set_title(f"example: seed 1, {len(modes)} modes, tau_a = {tau_a:g} s, N0 = {CHATTER_BOUND}, "
                        f"{np.count_nonzero(np.diff(first['sigma']))} switches", fontsize=9, loc="left")
    floors = []
    for base, result in example.items():
        magnitude = np.abs(result["e"])
        floors.append(figures._log_floor(magnitude))
        error.semilogy(t, np.where(magnitude > 0, magnitude, np.nan), color=COLOURS[base], linewidth=0.8,
                       label=DESIGNS[base])
    error.set_ylim(bottom=min(floors))
    error.set_ylabel("|e| (rad), log")
    error.set_xlabel("t (s)")
    error.legend(handles=error.get_legend_handles_labels()[0] + shading, fontsize=8, ncols=3,
                 loc="upper center", bbox_to_anchor=(0.5, -0.15), frameon=False)
    for row, (metric, label) in enumerate((("e_rms", "rms e, t >= 2 s (rad)"),
                                           ("u_variation_per_s", "total variation of u, t >= 2 s (N.m/s)"))):
        axes = figure.add_subplot(grid[row, 1])
        keys = list(groups)
        data = [[r[metric] for r in groups[key]] for key in keys]
        boxes = axes.boxplot(data, positions=range(len(keys)), widths=0.5, patch_artist=True, showfliers=False,
                             medianprops={"color": "k"})
        rng = np.random.default_rng(0)
        for position, ((_, base), values) in enumerate(zip(keys, data, strict=True)):
            boxes["boxes"][position].set(facecolor=COLOURS[base], alpha=0.35)
            axes.scatter(position + rng.uniform(-0.15, 0.15, len(values)), values, s=6, color=COLOURS[base])
        axes.set_xticks(range(len(keys)), [f"{n} modes\n{DESIGNS[base]}" for n, base in keys], fontsize=8)
        axes.set_yscale("log")
        axes.set_ylabel(label)
        axes.grid(True, which="both", axis="y", alpha=0.3)
        if row == 0:
            axes.set_title(f"{len(data[0])} seeds each: box = quartiles, line = median,\n"
                           "whiskers = 1.5 IQR, dots = every run", fontsize=8)
    figure.suptitle(f"Random switching at the paper's average dwell time tau_a = tau_D / (N0 + 2) = {tau_a:g} s: "
                    "four modes against two")
    figure.savefig(path, dpi=110)
    plt.close(figure)
