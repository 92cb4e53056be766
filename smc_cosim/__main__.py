"""python -m smc_cosim [--scenario NAME ...] [--step H] [--stop T] [--set fmu.name=value ...] [--fmi 2|3]

Runs the scenarios of scenarios/paper.toml (all by default) through dist/*.fmu and writes
results/<scenario>/metrics.json and figures, and results/comparison/ for the cross-scenario
figure. `--set plant.tau_D=3` or `--set controller.c=2` overrides one variable. `--fmi 3`
runs the FMI 3.0 archives of dist/fmi3/ instead, into results/fmi3/ unless --results says
otherwise, so that the two standards' results sit side by side."""

from __future__ import annotations

import argparse
import json
import tomllib
from pathlib import Path

from . import figures, master, scenarios
from .metrics import diagnostics, metrics

RESULTS = master.ROOT / "results"


def default_results(fmi: int) -> Path:
    return RESULTS if fmi == 2 else RESULTS / f"fmi{fmi}"


def parse_override(text: str) -> tuple[str, str, object]:
    target, _, value = text.partition("=")
    fmu, _, name = target.partition(".")
    if fmu not in ("plant", "controller") or not name or not value:
        raise argparse.ArgumentTypeError(f"{text!r}: expected plant.NAME=VALUE or controller.NAME=VALUE")
    try:
        parsed = tomllib.loads(f"v = {value}")["v"]
    except tomllib.TOMLDecodeError:
        parsed = value  # a bare word, such as an enumeration item
    return fmu, name, parsed


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m smc_cosim", description=__doc__)
    parser.add_argument("--scenario", action="append", help="a scenario name (repeatable)")
    parser.add_argument("--scenario-file", type=Path, default=scenarios.SCENARIO_FILE)
    parser.add_argument("--step", type=float, help="communication step in s (overrides)")
    parser.add_argument("--stop", type=float, help="stop time in s (overrides)")
    parser.add_argument("--set", type=parse_override, action="append", default=[], dest="overrides")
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

    results = {}
    for name in chosen:
        scenario = defined[name]
        values = {"plant": dict(scenario.plant), "controller": dict(scenario.controller)}
        for fmu, variable, value in args.overrides:
            values[fmu][variable] = value
        result = master.run(
            values["plant"],
            values["controller"],
            step=args.step or scenario.step,
            stop=args.stop or scenario.stop,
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
