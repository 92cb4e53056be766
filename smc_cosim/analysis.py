"""smc-cosim analyze dwell|pareto|physical|modes|all [--workers N] [--results DIR] [--seeds N]

Where the observer pays off: the paper's two designs (with the observer, c = 2.5, k_f = 0.25;
without it, c = 2.85, k_f = 5) run as sweeps of ClosedLoop.fmu (smc_cosim.sweep), from the
specifications in scenarios/analysis/, with the controller's tracking measures over t >= 2 s
as the metrics; and, where every signal is needed, as runs of the fmpy master on the two
archives (smc_cosim.master), measured as smc_cosim.metrics does, but for the chattering
index, which counts from t = 2 s here as in the sweeps (metrics' own is over the whole run).

- dwell: the rms error and the chattering index (total variation of u per second) against
  the dwell time, periodic (tau_D) and random (tau_a, 20 seeds per point), from 0.05 s to
  20 s; and the dwell time above which the observer design tracks better, if any.
- pareto: chattering against tracking over the switching gain k_f of the sign law and the
  boundary layer phi of the saturation law, both designs, in the paper's switched scenario;
  the configurations that no other beats on both.
- physical: the physical plant of eq. (1) (plant_model = physical: inertia, viscous and
  Coulomb friction, elasticity and gravity, with errors on I and d), in the paper's periodic
  switching (tau_D = 2 s, 20 s, h = 1 ms), under the paper's two designs and the Pareto
  front's best one (saturation law, k_f = 5, phi = 0.00464, with observer): the modes'
  parameters with units, tracking, chattering and the observer's estimate against the true
  lumped disturbance f of eq. (4) that the physics makes.
- modes: four modes under random switching at the average dwell time of the paper's
  Theorem 1, tau_a = tau_D / (N0 + 2) = 0.5 s with tau_D = 2 s and N0 = 2, both designs over
  --seeds switching signals (default 50), against the same at two modes: the median and
  quartiles of each metric, and whether every run visited every mode.

Each writes its runs (the sweeps' <spec>.parquet, modes' modes-runs.parquet), a figure and a
Markdown table into results/analysis/<analysis>/."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pyarrow as pa  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402
from distributed import Client, LocalCluster  # noqa: E402
from fmpy import read_model_description  # noqa: E402

from . import figures, master, scenarios  # noqa: E402
from .cli import Parser  # noqa: E402
from .locations import RESULTS, ROOT, SCENARIO_FILE  # noqa: E402
from .metrics import metrics  # noqa: E402
from .sweep import CLOSED_LOOP, SweepError, execute, reference_metrics  # noqa: E402
from .sweep_spec import SpecError, load  # noqa: E402

SPECS = ROOT / "scenarios" / "analysis"
# analysis -> the sweep specifications it runs; physical and modes run the fmpy master instead,
# for the signals a sweep does not keep (f and f_hat, sigma)
ANALYSES = {
    "dwell": ("dwell-periodic", "dwell-random"),
    "pareto": ("pareto-sign", "pareto-saturation"),
    "physical": (),
    "modes": (),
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


# --- the physical plant and more modes: runs of the fmpy master on the two archives ----------

# the window of every measure, as the controller's monitor_start and smc_cosim.metrics count it
SETTLE = 2.0
# the Pareto front's best tracking configuration (results/analysis/pareto/pareto.md, the grid
# point of scenarios/analysis/pareto-saturation.sweep.toml)
BEST = {"reaching_law": "saturation", "k_f": 5.0, "phi": 0.00464}
# design -> (the scenario of scenarios/paper.toml it starts from, the controller values it changes)
PHYSICAL_DESIGNS = {
    "paper-with-observer": ("paper-with-observer", {}),
    "paper-without-observer": ("paper-without-observer", {}),
    "best-saturation": ("paper-with-observer", BEST),
}
PHYSICAL_COLOURS = {**COLOURS, "best-saturation": "tab:green"}
# the physical parameters of one mode, named <stem><mode> (delta0_1, F_v2, ...), and the shared ones
PER_MODE = ("I", "dI", "d", "dd", "delta0_", "m", "l", "F_v", "F_c")
SHARED = ("g", "v_s", "rtol", "atol")
# the modes analysis: the chatter bound N0 of the paper's Theorem 1, the mode counts, the seeds
CHATTER_BOUND = 2
MODE_COUNTS = (2, 4)
SEEDS = 50


def measures(result: master.Result) -> dict[str, float | int | None]:
    """The tables' measures of one master run, smc_cosim.metrics' own, except the chattering
    index: the total variation of u per second over t >= 2 s, as the sweeps' monitor counts it
    (smc_cosim.sweep.reference_metrics), so that it compares with the dwell and Pareto tables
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


def design_label(controller: dict) -> str:
    """A design by the parameters in force: its law, gains and whether f_hat is fed back."""
    law = controller["reaching_law"]
    gains = f"c = {controller['c']:g}, k_f = {controller['k_f']:g}"
    if law in ("saturation", "tanh"):
        gains += f", phi = {controller['phi']:g}"
    return f"{'with' if controller['use_observer'] else 'without'} observer, {law} law, {gains}"


def short_label(name: str, controller: dict) -> str:
    """A physical design for the figure's legends: where it comes from, the observer, the law
    and its gains (c is in the table)."""
    law = controller["reaching_law"]
    gains = f"k_f = {controller['k_f']:g}" + (f", phi = {controller['phi']:g}" if law in ("saturation", "tanh") else "")
    origin = "paper" if not PHYSICAL_DESIGNS[name][1] else "Pareto best"
    return f"{origin}, {'with' if controller['use_observer'] else 'without'} observer ({law}, {gains})"


def physical_runs() -> dict[str, master.Result]:
    """The designs of PHYSICAL_DESIGNS on the physical plant, in their scenario's switching."""
    paper = scenarios.load(SCENARIO_FILE)
    runs = {}
    for name, (base, changes) in PHYSICAL_DESIGNS.items():
        scenario = paper[base]
        runs[name] = master.run({**scenario.plant, "plant_model": "physical"}, {**scenario.controller, **changes},
                                step=scenario.step, stop=scenario.stop)
    return runs


def parameter_table(result: master.Result) -> list[str]:
    """Modes 1 and 2 of the physical plant as the run had them in force, with the units and
    meanings of the plant archive's description, and what they make of the lumped a and b."""
    plant, controller = (result.settings["effective"][c] for c in ("plant", "controller"))
    described = {v.name: v for v in read_model_description(result.settings["archives"]["plant"]).modelVariables}

    def meaning(name: str) -> str:
        return re.sub(r",? of mode 1\b.*| \(.*", "", described[name].description)

    lines = ["| parameter | unit | mode 1 | mode 2 | meaning |", "|---|---|---|---|---|"]
    for stem in PER_MODE:
        name = f"{stem}1"
        lines.append(f"| {stem.rstrip('_')} | {described[name].unit} | {plant[name]:.6g} | {plant[f'{stem}2']:.6g} "
                     f"| {meaning(name)} |")
    a_unit, b_unit = described["a1"].unit, described["b1"].unit
    rows = (
        ("a = 1/I", a_unit, lambda i: 1 / plant[f"I{i}"], "the lumped input gain the nominal I makes"),
        ("controller's a_i", a_unit, lambda i: controller[f"a{i}"], "the nominal a the controller uses"),
        ("b = d/I", b_unit, lambda i: plant[f"d{i}"] / plant[f"I{i}"], "the lumped damping the nominal d, I make"),
        ("controller's b_i", b_unit, lambda i: controller[f"b{i}"], "the nominal b the controller uses"),
        ("I / (m l^2)", "-", lambda i: plant[f"I{i}"] / (plant[f"m{i}"] * plant[f"l{i}"] ** 2),
         "4/3: a uniform rod of length 2 l about its end"),
    )
    for label, unit, value, what in rows:
        lines.append(f"| {label} | {unit} | {value(1):.6g} | {value(2):.6g} | {what} |")
    lines += ["", "| shared parameter | unit | value | meaning |", "|---|---|---|---|"]
    for name in SHARED:
        lines.append(f"| {name} | {described[name].unit or '-'} | {plant[name]:.6g} | {meaning(name)} |")
    return lines


def physical(output: Path) -> list[str]:
    runs = physical_runs()
    found = {name: measures(result) for name, result in runs.items()}
    physical_figure(runs, found, output / "physical_plant.png")
    first = runs["paper-with-observer"]
    plant = first.settings["effective"]["plant"]
    lines = [f"The physical plant of eq. (1) (plant_model = {plant['plant_model']}), periodic switching with "
             f"tau_D = {plant['tau_D']:g} s, {first.stop:g} s at h = {first.settings['step']:g} s, the two "
             f"archives on the fmpy master (FMI {first.settings['fmi_version']}, {first.settings['coupling']}). "
             "Its f is the lumped disturbance of eq. (4) that the physics makes, "
             "f = (dI theta'' + dd theta' + delta0 theta + m l g cos theta + f_c) / I.", "",
             "Modes 1 and 2, as the runs had them in force:", "", *parameter_table(first), "",
             "Per design, measures over t >= 2 s unless said (f_hat is computed in every design, fed back only "
             "with the observer; the sliding condition of eq. (12) is k_f > |f - f_hat fed back|):", "",
             "| design | rms e (rad) | max abs(e), t >= 10 s (rad) | u variation /s (N.m/s) "
             "| rms (f_hat - f) (rad/s2) | share of time k_f <= abs(f - f_hat fed back) "
             "| max abs(u), whole run (N.m) |",
             "|---|---|---|---|---|---|---|"]
    for name, result in runs.items():
        m = found[name]
        lines.append(f"| {design_label(result.settings['effective']['controller'])} | {m['e_rms']:.3g} | "
                     f"{m['e_abs_max_after_10s']:.3g} | {m['u_variation_per_s']:.3g} | {m['f_error_rms']:.3g} | "
                     f"{m['sliding_failing']:.3g} | {m['u_abs_max']:.3g} |")
    f = first["f"][first["time"] >= SETTLE]
    lines += ["", f"The true f of the paper's observer design ranges over {f.min():.3g} to {f.max():.3g} rad/s2 "
                  "for t >= 2 s (gravity alone gives 3 g / (4 l) cos theta, up to "
                  f"{3 * plant['g'] / (4 * plant['l1']):.3g} rad/s2)."]
    return lines


def physical_figure(runs: dict[str, master.Result], found: dict, path: Path) -> None:
    names = list(runs)
    observed = [name for name in names if runs[name].settings["effective"]["controller"]["use_observer"]]
    labels = {name: short_label(name, result.settings["effective"]["controller"]) for name, result in runs.items()}
    first = runs[names[0]]
    t = first["time"]
    rows = 3 + len(observed)
    figure, axes = plt.subplots(rows, 1, figsize=(12, 2.3 * rows + 0.8), sharex=True, layout="constrained",
                                gridspec_kw={"height_ratios": [1.2] + [1] * (rows - 2) + [1.3]})
    # the switching does not depend on the controller: one run's modes shade every panel
    spans = figures._mode_spans(t, first["sigma"])
    for each in axes:
        shading = figures._shade(each, spans)
        each.grid(True, alpha=0.3)
        each.set_xlim(t[0], t[-1])
    tracking = axes[0]
    tracking.plot(t, first["r"], color="0.65", linewidth=2.5, label="r = sin t")
    for name in names:
        tracking.plot(t, runs[name]["theta"], color=PHYSICAL_COLOURS[name], linewidth=1.0,
                      label=rf"$\theta$, {labels[name]}")
    tracking.set_ylabel(r"$\theta$, r (rad)")
    for each, name in zip(axes[1:1 + len(observed)], observed, strict=True):
        result = runs[name]
        each.plot(t, result["f"], color="0.65", linewidth=2.5, label="true f of eq. (4), from the physics")
        each.plot(t, result["f_hat"], color=PHYSICAL_COLOURS[name], linewidth=0.9, label=r"$\hat f$ (observer)")
        each.set_ylabel("f, $\\hat f$ (rad/s$^2$)")
        each.set_title(f"{labels[name]}: rms($\\hat f$ - f), t >= 2 s = {found[name]['f_error_rms']:.3g} rad/s$^2$",
                       fontsize=figures.SMALL, loc="left")
    control = axes[-2]
    for name in names:
        control.plot(t, runs[name]["u"], color=PHYSICAL_COLOURS[name], linewidth=0.7,
                     label=f"{labels[name]}\n{found[name]['u_variation_per_s']:.3g} N.m/s")
    control.set_ylabel("u (N·m)")
    control.set_title("control input; legend: its total variation per second, t >= 2 s", fontsize=figures.SMALL,
                      loc="left")
    error = axes[-1]
    floors = []
    for name in names:
        magnitude = np.abs(runs[name]["e"])
        floors.append(figures._log_floor(magnitude))
        error.semilogy(t, np.where(magnitude > 0, magnitude, np.nan), color=PHYSICAL_COLOURS[name], linewidth=0.8,
                       label=f"{labels[name]}\nrms e = {found[name]['e_rms']:.3g} rad")
    error.set_ylim(bottom=min(floors))
    error.set_ylabel("|e| (rad), log")
    error.set_title("tracking error; legend: rms e over t >= 2 s", fontsize=figures.SMALL, loc="left")
    error.set_xlabel("t (s)")
    for index, each in enumerate(axes):
        handles = each.get_legend_handles_labels()[0] + (shading if index == 0 else [])
        each.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.005, 1.0), fontsize=figures.SMALL,
                    frameon=False)
    figure.suptitle("The physical plant of eq. (1) under the paper's periodic switching (tau_D = 2 s): "
                    "tracking, the observer's estimate of the true f, u and |e|")
    figure.savefig(path, dpi=110)
    plt.close(figure)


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


def main(arguments: list[str]) -> None:
    command = Parser(prog="smc-cosim analyze", description=__doc__,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    command.add_argument("analysis", choices=(*ANALYSES, "all"))
    command.add_argument("--workers", type=int, metavar="N", help="worker processes (default: one per core)")
    command.add_argument("--results", type=Path, metavar="DIR", help="default results/analysis/")
    command.add_argument("--seeds", type=int, default=SEEDS, metavar="N",
                         help=f"switching signals per design and mode count in modes (default {SEEDS})")
    args = command.parse_args(arguments)
    if args.seeds < 1:
        command.error(f"--seeds {args.seeds}: give at least 1")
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
                if analysis == "physical":
                    lines = physical(output)
                elif analysis == "modes":
                    lines = modes(client, output, args.seeds)
                else:
                    tables = run_specs(ANALYSES[analysis], client, output)
                    lines = (dwell if analysis == "dwell" else pareto)(tables, output)
                (output / f"{analysis}.md").write_text("\n".join(lines) + "\n")
                print(f"{output}:\n" + "\n".join(lines))
    except (SpecError, SweepError) as error:
        raise SystemExit(f"smc-cosim analyze: {error}") from None
    finally:
        cluster.close()
