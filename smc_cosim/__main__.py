"""python -m smc_cosim [--scenario NAME ...] [--step H] [--stop T] [--set fmu.name=value ...] [--fmi 2|3]

Runs the scenarios of scenarios/paper.toml (all by default) through dist/*.fmu and writes
results/<scenario>/metrics.json and figures, and results/comparison/ for the cross-scenario
figure. `--set plant.tau_D=3` or `--set controller.c=2` overrides one variable. `--fmi 3`
runs the FMI 3.0 archives of dist/fmi3/ instead, into results/fmi3/ unless --results says
otherwise, so that the two standards' results sit side by side."""

from __future__ import annotations

import argparse
import difflib
import json
import math
from pathlib import Path

from fmpy import read_model_description

from . import figures, master, scenarios
from .metrics import diagnostics, metrics
from .topology import COMPONENTS

RESULTS = master.ROOT / "results"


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
        items = {item.name: int(item.value) for item in variable.declaredType.items}
        if text in items:
            return text
        if text.lstrip("-").isdigit() and int(text) in items.values():
            return int(text)
        listed = ", ".join(f"{name} ({value})" for name, value in items.items())
        raise ValueError(f"{argument}: {text!r} is not an item; the items are {listed}")
    try:
        value = int(text)
    except ValueError:
        raise ValueError(f"{argument}: {text!r} is not a whole number") from None
    low = int(variable.min) if variable.min is not None else None
    high = int(variable.max) if variable.max is not None else None
    if (low is not None and value < low) or (high is not None and value > high):
        raise ValueError(f"{argument}: {value} is outside the declared range [{low}, {high}]")
    return value


def checked_overrides(overrides: list[tuple[str, str, str]], fmi: int) -> list[tuple[str, str, object]]:
    """Each override with its value typed by the archive's description; an unknown name is
    refused with the names close to it."""
    variables = {
        fmu: {v.name: v for v in read_model_description(str(master.archive(model, fmi))).modelVariables}
        for fmu, model in COMPONENTS.items()
    }
    checked = []
    for fmu, name, text in overrides:
        argument = f"--set {fmu}.{name}"
        known = variables[fmu]
        if name not in known or known[name].causality not in ("parameter", "input"):
            close = difflib.get_close_matches(name, [n for n, v in known.items()
                                                     if v.causality in ("parameter", "input")])
            hint = f"; close names: {', '.join(f'{fmu}.{c}' for c in close)}" if close else ""
            raise ValueError(f"{argument}: {fmu} has no parameter or input {name!r}{hint}")
        checked.append((fmu, name, typed(known[name], text, argument)))
    return checked


def whole_steps(step: float, stop: float, name: str) -> None:
    steps = round(stop / step)
    if steps < 1 or abs(steps * step - stop) > 1e-9 * max(1.0, stop):
        raise ValueError(f"--step {step!r}: {name} runs to {stop!r} s, not a whole number of steps")


def main() -> None:
    parser = Parser(prog="python -m smc_cosim", description=__doc__)
    parser.add_argument("--scenario", action="append", help="a scenario name (repeatable)")
    parser.add_argument("--scenario-file", type=Path, default=scenarios.SCENARIO_FILE)
    parser.add_argument("--step", type=positive_seconds, help="communication step in s (overrides)")
    parser.add_argument("--stop", type=positive_seconds, help="stop time in s (overrides)")
    parser.add_argument("--set", type=parse_override, action="append", default=[], dest="overrides",
                        metavar="FMU.NAME=VALUE",
                        help="a parameter or unconnected input of plant or controller, for every "
                             "scenario run; Booleans take true/false/1/0, Enumerations item names "
                             "or numbers (repeatable)")
    parser.add_argument("--fmi", type=int, choices=master.FMI_VERSIONS, default=2,
                        help="the FMI version of the archives to run (default 2)")
    parser.add_argument("--results", type=Path,
                        help="output directory (default results/, for --fmi 3 results/fmi3/)")
    parser.add_argument("--expect-metrics", type=Path, metavar="DIR",
                        help="fail unless the metrics, but the wall time, equal DIR/<scenario>/metrics.json")
    args = parser.parse_args()
    output = args.results or default_results(args.fmi)

    defined = scenarios.load(args.scenario_file)
    chosen = args.scenario or list(defined)
    unknown = [name for name in chosen if name not in defined]
    if unknown:
        parser.error(f"unknown scenario(s) {unknown}; defined: {', '.join(defined)}")
    try:
        overrides = checked_overrides(args.overrides, args.fmi)
        for name in chosen:
            step = defined[name].step if args.step is None else args.step
            stop = defined[name].stop if args.stop is None else args.stop
            whole_steps(step, stop, name)
    except ValueError as error:
        parser.error(str(error))

    results = {}
    for name in chosen:
        scenario = defined[name]
        values = {"plant": dict(scenario.plant), "controller": dict(scenario.controller)}
        for fmu, variable, value in overrides:
            values[fmu][variable] = value
        result = master.run(
            values["plant"],
            values["controller"],
            step=scenario.step if args.step is None else args.step,
            stop=scenario.stop if args.stop is None else args.stop,
            fmi=args.fmi,
        )
        directory = output / name
        directory.mkdir(parents=True, exist_ok=True)
        summary = metrics(result)
        (directory / "metrics.json").write_text(json.dumps(summary, indent=2) + "\n")
        (directory / "scenario.json").write_text(
            json.dumps({"name": name, "version": scenario.version, **result.settings}, indent=2) + "\n"
        )
        figures.scenario_figures(result, name, directory)
        results[name] = result
        print(f"{name} (v{scenario.version}): " + ", ".join(f"{k} = {v}" for k, v in summary.items()))
    comparison = output / "comparison"
    comparison.mkdir(parents=True, exist_ok=True)
    figures.compare_errors(results, comparison / "tracking_errors_log.png")
    (comparison / "summary.md").write_text(summary_table(results))
    if args.expect_metrics:
        differing = differing_metrics(results, args.expect_metrics)
        if differing:
            raise SystemExit(f"metrics differ from {args.expect_metrics}:\n" + "\n".join(differing))
        print(f"every metric but the wall time equals {args.expect_metrics}'s")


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


def summary_table(results: dict) -> str:
    """The metrics and diagnostics of every scenario run, as a Markdown table."""
    columns = [
        ("rms e, t>=2", "rms_e_after_2s", "{:.3g}"),
        ("max abs e, t>=2", "max_abs_e_after_2s", "{:.3g}"),
        ("max abs e, t>=10", "max_abs_e_after_10s", "{:.3g}"),
        ("u variation /s", "u_total_variation_per_s", "{:.4g}"),
        ("max abs u", "max_abs_u", "{:.3g}"),
        ("rms (f - f_hat), t>=2", "rms_f_error_after_2s", "{:.3g}"),
        ("k_f <= abs(f - f_hat used), share of t>=2", "sliding_condition_failing_after_2s", "{:.1%}"),
        ("switches", "switches", "{}"),
        ("wall s", "wall_seconds", "{:.2f}"),
    ]
    lines = [
        "| scenario | " + " | ".join(title for title, _, _ in columns) + " |",
        "|---|" + "---|" * len(columns),
    ]
    for name, result in results.items():
        values = {**metrics(result), **diagnostics(result)}
        cells = ["-" if values[key] is None else style.format(values[key]) for _, key, style in columns]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
