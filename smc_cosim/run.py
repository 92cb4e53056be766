"""smc-cosim [--scenario NAME ...] [--step H] [--stop T] [--set fmu.name=value ...] [--fmi 2|3]
[--plant FMU] [--controller FMU] [--results DIR]
smc-cosim sweep SPEC.toml [...]   (see `smc-cosim sweep --help`)
smc-cosim analyze dwell|pareto|physical|modes|all   (see `smc-cosim analyze --help`)
smc-cosim plot RESULTS   (redraws saved runs' figures)
smc-cosim pil --core m7|m4f [...]   (the controller firmware in the loop under QEMU)

Runs the scenarios of scenarios/paper.toml (all by default) through the built archives and
writes, per run, results/<run>/metrics.json, scenario.json, timeseries.csv and figures, then
rebuilds results/comparison/ from every run found in results/. A run with overrides
(`--set plant.tau_D=3`, `--step`, `--stop`) is named after them (`<scenario>+plant.tau_D=3`),
so it never overwrites the scenario's own results. `--fmi 3` runs the FMI 3.0 archives of
dist/fmi3/ instead, into results/fmi3/ unless --results says otherwise."""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path
from typing import NoReturn

from fmpy import read_model_description
from fmpy.fmi1 import FMICallException

from . import __version__, figures, master, scenarios
from .locations import RESULTS, archive
from .metrics import metrics
from .outputs import differing_metrics, rebuild_comparison, write_time_series
from .topology import COMPONENTS
from .values import (
    Parser,
    as_text,
    checked_archives,
    checked_overrides,
    existing_file,
    fmu_file,
    ignored_values,
    parse_override,
    positive_seconds,
)

# beyond this a run would not end in a day; it also keeps stop / step a finite number
MOST_STEPS = 10**9


def default_results(fmi: int) -> Path:
    return RESULTS if fmi == 2 else RESULTS / f"fmi{fmi}"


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


def parser() -> Parser:
    parser = Parser(prog="smc-cosim", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"smc-cosim {__version__}")
    parser.add_argument("--list", action="store_true",
                        help="the scenarios of --scenario-file, each with its description, and exit")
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


def main(arguments: list[str]) -> None:
    command = parser()
    args = command.parse_args(arguments)
    output = args.results or default_results(args.fmi)
    archives = {c: getattr(args, c) or archive(model, args.fmi) for c, model in COMPONENTS.items()}

    try:
        defined = scenarios.load(args.scenario_file)
    except (ValueError, TypeError) as error:  # tomllib.TOMLDecodeError is a ValueError
        text = str(error)
        where = "" if text.startswith(str(args.scenario_file)) else f"{args.scenario_file}: "
        command.error(f"--scenario-file {where}{text}")
    if args.list:
        print(f"{args.scenario_file}:")
        for name, scenario in defined.items():
            print(f"  {name} (v{scenario.version}, {scenario.stop:g} s at {scenario.step:g} s): {scenario.description}")
        return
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
        checked_archives(descriptions, archives)
        repeated = {f"{fmu}.{name}" for i, (fmu, name, _) in enumerate(args.overrides)
                    if any(later[:2] == (fmu, name) for later in args.overrides[i + 1:])}
        for name in sorted(repeated):
            warn(f"--set {name} is given more than once; the last value is used")
        overrides = checked_overrides(args.overrides, descriptions)
        for name in chosen:
            scenario = defined[name]
            given = [(fmu, variable, as_text(value)) for fmu in COMPONENTS
                     for variable, value in getattr(scenario, fmu).items()]
            checked_overrides(given, descriptions, source=f"--scenario-file {args.scenario_file}: scenario {name}:")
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
        for warning in ignored_values(values, descriptions):
            warn(f"{name}: {warning}")
        label = run_name(name, overridden)
        errors = ErrorLines()
        step, stop = timing[name]
        try:
            result = master.run(values["plant"], values["controller"], step=step, stop=stop,
                                plant_fmu=archives["plant"], controller_fmu=archives["controller"], logger=errors)
        except FMICallException as failure:
            blamed = "--set" if overrides else "--scenario-file"
            # a value refused at set-up is the user's to change, like any usage error; a step
            # that fails is the run's
            if "DoStep" in str(failure.function):
                failed(f"the run {label} failed at t = {errors.time()}: {in_users_words(errors.last())}")
            command.error(f"{blamed}: the FMUs refused the run {label}: {in_users_words(errors.last())}")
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
        shown = {k: v for k, v in summary.items() if k != "wall_seconds"}
        print(f"{label} (v{scenario.version}): " + ", ".join(f"{k} = {_shown(k, v)}" for k, v in shown.items())
              + f" -> {directory}")
    rebuild_comparison(output, list(defined), tuple(results))
    if args.expect_metrics:
        differing = differing_metrics(results, args.expect_metrics)
        if differing:
            raise SystemExit(f"metrics differ from {args.expect_metrics}:\n" + "\n".join(differing))
        print(f"every metric but the wall time equals {args.expect_metrics}'s")


# the exit status of a run that failed while stepping: usage errors, values the FMUs refuse
# at set-up included, exit with 2
RUN_FAILED = 3


def warn(message: str) -> None:
    print(f"smc-cosim: warning: {message}", file=sys.stderr)


def failed(message: str) -> NoReturn:
    print(f"smc-cosim: {message}", file=sys.stderr)
    raise SystemExit(RUN_FAILED)


def _shown(metric: str, value) -> str:
    """A metric as the summary line shows it, to 4 significant digits (metrics.json has them
    all): one over a window the run does not reach is said to be empty, where metrics.json
    holds null."""
    if value is None:
        window = metric.rpartition("_after_")[2]
        return f"none (the window after {window.removesuffix('s')} s is empty)" if window != metric else "none"
    return f"{value:.4g}" if isinstance(value, float) else str(value)


# what the FMUs add for a program that calls them, not for a user of the command
_FMI_CALL = re.compile(r"^fmi[23][A-Za-z]+: (?:[A-Za-z ]+: )?")
_FMI_ADVICE = re.compile(r"; (?:(?:set a valid value and )?call fmi[23][A-Za-z]+ again|the FMU keeps its state .*)$")


def in_users_words(message: str) -> str:
    """An FMU's error line without the FMI function it came through and the advice to call
    it again; the log keeps the whole line."""
    return _FMI_ADVICE.sub("", _FMI_CALL.sub("", message))


class ErrorLines:
    """The FMUs' error lines of one run, for the one line a refused run exits with."""

    def __init__(self):
        self.lines: list[str] = []

    def __call__(self, category: str, message: str) -> None:
        if category == "logStatusError":
            self.lines.append(message)

    def last(self) -> str:
        return self.lines[-1] if self.lines else "no message"

    def time(self) -> str:
        """The instant the last error line names ("at t = ..."), or "an unknown time"."""
        found = re.findall(r"\bt = ([-+0-9.e]+)", self.last())
        return found[0] if found else "an unknown time"
