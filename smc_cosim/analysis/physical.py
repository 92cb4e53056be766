"""physical: the physical plant of eq. (1) (plant_model = physical: inertia, viscous and
Coulomb friction, elasticity and gravity, with errors on I and d), in the paper's periodic
switching (tau_D = 2 s, 20 s, h = 1 ms), under the paper's two designs and the Pareto front's
best one (saturation law, k_f = 5, phi = 0.00464, with observer): the modes' parameters with
units, tracking, chattering and the observer's estimate against the true lumped disturbance f
of eq. (4) that the physics makes. Runs of the fmpy master, for the signals a sweep does not
keep (f and f_hat)."""

from __future__ import annotations

import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description  # noqa: E402

from .. import figures, master, scenarios  # noqa: E402
from ..locations import SCENARIO_FILE  # noqa: E402
from .shared import COLOURS, SETTLE, measures  # noqa: E402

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
