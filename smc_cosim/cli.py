"""smc-cosim [--scenario NAME ...] [--step H] [--stop T] [--set fmu.name=value ...] [--fmi 2|3]
[--plant FMU] [--controller FMU] [--results DIR]
smc-cosim sweep SPEC.toml [...]   (see `smc-cosim sweep --help`)
smc-cosim analyze dwell|pareto|physical|modes|all   (see `smc-cosim analyze --help`)

Runs the scenarios of scenarios/paper.toml (all by default) through the built archives and
writes, per run, results/<run>/metrics.json, scenario.json, timeseries.csv and figures, then
rebuilds results/comparison/ from every run found in results/. A run with overrides
(`--set plant.tau_D=3`, `--step`, `--stop`) is named after them (`<scenario>+plant.tau_D=3`),
so it never overwrites the scenario's own results. `--fmi 3` runs the FMI 3.0 archives of
dist/fmi3/ instead, into results/fmi3/ unless --results says otherwise."""

from __future__ import annotations

import argparse
import csv
import difflib
import json
import math
import sys
import zipfile
from pathlib import Path

import numpy as np
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.model_description import ModelDescription

from . import figures, master, scenarios
from .locations import RESULTS, archive
from .metrics import metrics
from .topology import COMPONENTS, CONNECTIONS

COMPARISON = "comparison"


def default_results(fmi: int) -> Path:
    return RESULTS if fmi == 2 else RESULTS / f"fmi{fmi}"


class Parser(argparse.ArgumentParser):
    """A usage error is one line naming the argument, and exit status 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")


def parse_override(text: str) -> tuple[str, str, str]:
    """`fmu.name=value`, unchecked: the value is checked against the variable's type once the
    archives are known."""
    target, _, value = text.partition("=")
    fmu, _, name = target.partition(".")
    if fmu not in COMPONENTS or not name or not value:
        raise argparse.ArgumentTypeError(
            f"{text!r}: expected {' or '.join(f'{c}.NAME=VALUE' for c in COMPONENTS)}")
    return fmu, name, value


def positive_seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text!r} must be positive and finite")
    return value


BOOLEANS = {"true": True, "1": True, "false": False, "0": False}


def typed(variable, text: str, argument: str):
    """`text` as a value of `variable`'s type: Reals finite numbers, Integers whole numbers
    in the declared range, Booleans true/false/1/0 in any case, Enumerations an item's name
    or value. What else the FMU refuses (c > 0, ...) it says itself."""
    kind = variable.type
    if kind in ("Real", "Float64"):
        try:
            value = float(text)
        except ValueError:
            raise ValueError(f"{argument}: {text!r} is not a number") from None
        if not math.isfinite(value):
            raise ValueError(f"{argument}: {text!r} is not a finite number")
        return value
    if kind == "Boolean":
        if text.lower() not in BOOLEANS:
            raise ValueError(f"{argument}: {text!r} is not a Boolean: give true, false, 1 or 0")
        return BOOLEANS[text.lower()]
    if kind == "Enumeration":
        # by item name, whichever way it was given, so that one run has one name
        items = {item.name: int(item.value) for item in variable.declaredType.items}
        names = {value: name for name, value in items.items()}
        if text in items:
            return text
        number = _whole(text)
        if number in names:
            return names[number]
        listed = ", ".join(f"{name} ({value})" for name, value in items.items())
        raise ValueError(f"{argument}: {text!r} is not an item; the items are {listed}")
    value = _whole(text)
    if value is None:
        raise ValueError(f"{argument}: {text!r} is not a whole number")
    # an undeclared bound is the C type's: a wider value would wrap on its way in
    low = int(variable.min) if variable.min is not None else INT32[0]
    high = int(variable.max) if variable.max is not None else INT32[1]
    if not low <= value <= high:
        raise ValueError(f"{argument}: {value} is outside the range [{low}, {high}]")
    return value


# fmi2Integer and fmi3Int32, the Integers these archives declare
INT32 = (-(2**31), 2**31 - 1)


def _whole(text: str) -> int | None:
    try:
        return int(text)
    except ValueError:
        return None


def checked_overrides(
    overrides: list[tuple[str, str, str]], descriptions: dict[str, ModelDescription]
) -> list[tuple[str, str, object]]:
    """Each override with its value typed by the archive's description; an unknown name is
    refused with the names close to it."""
    variables = {
        fmu: {v.name: v for v in description.modelVariables} for fmu, description in descriptions.items()
    }
    connected = {(target, input_) for _, _, target, input_ in CONNECTIONS}
    settable = {
        fmu: [n for n, v in known.items() if v.causality == "parameter"
              or (v.causality == "input" and (fmu, n) not in connected)]
        for fmu, known in variables.items()
    }
    checked = []
    for fmu, name, text in overrides:
        argument = f"--set {fmu}.{name}"
        if (fmu, name) in connected:
            raise ValueError(f"{argument}: {fmu}.{name} is fed by a connection of the loop, which would "
                             "overwrite it at every step")
        if name not in settable[fmu]:
            close = difflib.get_close_matches(name, settable[fmu])
            hint = f"; close names: {', '.join(f'{fmu}.{c}' for c in close)}" if close else ""
            raise ValueError(f"{argument}: {fmu} has no parameter or unconnected input {name!r}{hint}")
        checked.append((fmu, name, typed(variables[fmu][name], text, argument)))
    return checked


# beyond this a run would not end in a day; it also keeps stop / step a finite number
MOST_STEPS = 10**9


def whole_steps(step: float, stop: float, name: str, blamed: str) -> None:
    """Refuses a run that is not a whole number of steps, naming the argument (or the
    scenario file) that set the value to blame."""
    steps = stop / step
    if not steps <= MOST_STEPS:
        raise ValueError(f"{blamed}: {name} would take {steps:.3g} steps of {step!r} s to {stop!r} s; "
                         f"at most {MOST_STEPS:.0e}")
    whole = round(steps)
    if whole < 1 or abs(whole * step - stop) > 1e-9 * max(1.0, stop):
        raise ValueError(f"{blamed}: {name} runs to {stop!r} s, not a whole number of steps of {step!r} s")


def existing_file(text: str) -> Path:
    path = Path(text)
    if not path.is_file():
        raise argparse.ArgumentTypeError(f"{text!r} is not a file")
    return path


def fmu_file(text: str) -> Path:
    """An FMI archive: a zip file with a model description."""
    path = existing_file(text)
    try:
        with zipfile.ZipFile(path) as archive_:
            archive_.getinfo("modelDescription.xml")
    except (zipfile.BadZipFile, KeyError):
        raise argparse.ArgumentTypeError(f"{text!r} is not an FMU: no zip with a modelDescription.xml") from None
    return path


def parser() -> Parser:
    parser = Parser(prog="smc-cosim", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", action="append", metavar="NAME",
                        help="a scenario name (repeatable; default: every one)")
    parser.add_argument("--scenario-file", type=existing_file, default=scenarios.SCENARIO_FILE, metavar="TOML",
                        help="the scenario definitions (default: the paper's, scenarios/paper.toml)")
    parser.add_argument("--step", type=positive_seconds, metavar="H",
                        help="communication step in s, for every scenario")
    parser.add_argument("--stop", type=positive_seconds, metavar="T", help="stop time in s, for every scenario")
    parser.add_argument("--set", type=parse_override, action="append", default=[], dest="overrides",
                        metavar="FMU.NAME=VALUE",
                        help="a parameter or unconnected input of plant or controller, for every "
                             "scenario run; Booleans take true/false/1/0, Enumerations item names "
                             "or numbers (repeatable)")
    parser.add_argument("--fmi", type=int, choices=master.FMI_VERSIONS, default=2,
                        help="the FMI version of the built archives to run (default 2)")
    for component, model in COMPONENTS.items():
        parser.add_argument(f"--{component}", type=fmu_file, metavar="FMU",
                            help=f"the {component} archive (default: the built {model}.fmu of --fmi)")
    parser.add_argument("--results", type=Path, metavar="DIR",
                        help="where each run's folder and comparison/ go (default results/, for "
                             "--fmi 3 results/fmi3/; installed: ./results)")
    parser.add_argument("--expect-metrics", type=Path, metavar="DIR",
                        help="fail unless the metrics, but the wall time, equal DIR/<run>/metrics.json")
    return parser


def run_name(scenario: str, overrides: dict[str, object]) -> str:
    """The scenario's name, followed by each override: the run's folder and its label."""
    return "+".join([scenario, *(f"{name}={_text(value)}" for name, value in overrides.items())])


def _text(value) -> str:
    return str(value).lower() if isinstance(value, bool) else str(value)


def main(arguments: list[str] | None = None) -> None:
    arguments = sys.argv[1:] if arguments is None else arguments
    if arguments[:1] in (["sweep"], ["analyze"]):
        try:
            from . import analysis, sweep
        except ImportError as error:
            raise SystemExit(f"smc-cosim {arguments[0]}: needs the package's sweep extra "
                             f"(pip install 'smc-cosim[sweep]'): {error}") from None
        return (sweep if arguments[0] == "sweep" else analysis).main(arguments[1:])
    command = parser()
    args = command.parse_args(arguments)
    output = args.results or default_results(args.fmi)
    archives = {c: getattr(args, c) or archive(model, args.fmi) for c, model in COMPONENTS.items()}

    try:
        defined = scenarios.load(args.scenario_file)
    except (ValueError, TypeError) as error:  # tomllib.TOMLDecodeError is a ValueError
        command.error(f"--scenario-file {args.scenario_file}: {error}")
    chosen = args.scenario or list(defined)
    unknown = [name for name in chosen if name not in defined]
    if unknown:
        command.error(f"--scenario: unknown {', '.join(unknown)}; defined: {', '.join(defined)}")
    missing = [str(path) for path in archives.values() if not path.is_file()]
    if missing:
        command.error(f"{', '.join(missing)} missing: build the archives with scripts/main.sh, "
                      "or give them with --plant and --controller")
    descriptions = {c: read_model_description(str(path)) for c, path in archives.items()}
    if len({description.fmiVersion for description in descriptions.values()}) > 1:
        command.error("--plant, --controller: the archives must speak one FMI version; these are "
                      + ", ".join(f"{c} FMI {d.fmiVersion}" for c, d in descriptions.items()))
    try:
        overrides = checked_overrides(args.overrides, descriptions)
        timing = {}
        for name in chosen:
            step = defined[name].step if args.step is None else args.step
            stop = defined[name].stop if args.stop is None else args.stop
            blamed = "--step" if args.step is not None else "--stop" if args.stop is not None else "--scenario-file"
            whole_steps(step, stop, name, blamed)
            timing[name] = step, stop
    except ValueError as error:
        command.error(str(error))
    # what names a run: the overrides, sorted, and archives other than the built ones
    overridden = dict(sorted((f"{fmu}.{variable}", value) for fmu, variable, value in overrides))
    overridden |= {setting: getattr(args, setting) for setting in ("step", "stop") if getattr(args, setting)}
    overridden |= {c: getattr(args, c).name for c in COMPONENTS if getattr(args, c)}

    results = {}
    for name in chosen:
        scenario = defined[name]
        values = {"plant": dict(scenario.plant), "controller": dict(scenario.controller)}
        for fmu, variable, value in overrides:
            values[fmu][variable] = value
        label = run_name(name, overridden)
        errors = ErrorLines()
        step, stop = timing[name]
        try:
            result = master.run(values["plant"], values["controller"], step=step, stop=stop,
                                plant_fmu=archives["plant"], controller_fmu=archives["controller"], logger=errors)
        except FMICallException:
            blamed = "--set" if overrides else "--scenario-file"
            command.error(f"{blamed}: the FMUs refused the run {label}: {errors.last()}")
        except master.RunRefused as refusal:
            blamed = "--set" if overrides else "--scenario-file"
            command.error(f"{blamed}: the run {label} cannot go: {refusal}")
        directory = output / label
        directory.mkdir(parents=True, exist_ok=True)
        summary = metrics(result)
        (directory / "metrics.json").write_text(json.dumps(summary, indent=2) + "\n")
        # an altered scenario is not the paper's figure any more
        paper_figures = {} if overridden else scenario.paper_figures
        recorded = {"name": label, "scenario": name, "version": scenario.version, "overrides": overridden,
                    "paper_figures": paper_figures, **result.settings}
        (directory / "scenario.json").write_text(json.dumps(recorded, indent=2) + "\n")
        write_time_series(result, directory / "timeseries.csv")
        figures.scenario_figures(result, label, directory, paper_figures)
        results[label] = result
        print(f"{label} (v{scenario.version}): " + ", ".join(f"{k} = {v}" for k, v in summary.items()))
    rebuild_comparison(output, list(defined))
    if args.expect_metrics:
        differing = differing_metrics(results, args.expect_metrics)
        if differing:
            raise SystemExit(f"metrics differ from {args.expect_metrics}:\n" + "\n".join(differing))
        print(f"every metric but the wall time equals {args.expect_metrics}'s")


class ErrorLines:
    """The FMUs' error lines of one run, for the one line a refused run exits with."""

    def __init__(self):
        self.lines: list[str] = []

    def __call__(self, category: str, message: str) -> None:
        if category == "logStatusError":
            self.lines.append(message)

    def last(self) -> str:
        return self.lines[-1] if self.lines else "no message"


def write_time_series(result: master.Result, path: Path) -> None:
    """Every recorded signal, one row per communication point, each number in the shortest
    form that reads back to the same double."""
    names = list(result.signals)
    with path.open("w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(names)
        writer.writerows(zip(*(map(repr, result[name].tolist()) for name in names), strict=True))


def read_time_series(path: Path, names: tuple[str, ...] | None = None) -> dict[str, np.ndarray]:
    with path.open(newline="") as file:
        header = next(csv.reader(file))
    columns = [header.index(name) for name in names] if names else list(range(len(header)))
    table = np.loadtxt(path, delimiter=",", skiprows=1, usecols=columns, ndmin=2)
    return {header[c]: table[:, i] for i, c in enumerate(columns)}


def rebuild_comparison(output: Path, order: list[str]) -> None:
    """results/comparison/ from every run folder in `output`, the scenario file's ones first
    in its order, so that running one scenario never drops the others from it."""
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
    figures.compare_errors(errors, comparison / "tracking_errors_log.png")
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
