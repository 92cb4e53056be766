"""The runner's command line refuses bad input with exit status 2 and one line that names the
argument, takes typed values (Booleans and Enumerations as a user writes them), runs the
archives it is given, and through --fmi 3 the FMI 3.0 ones, checked with --expect-metrics
against the FMI 2.0 runs."""

import json
import subprocess
import sys

import pytest

from smc_cosim.run import RESULTS, default_results

from ..archives import ROOT

SCENARIO = "paper-with-observer"


def runner(*arguments, results=None):
    command = [sys.executable, "-m", "smc_cosim", "--scenario", SCENARIO, *arguments]
    if results is not None:
        command += ["--results", str(results)]
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=120)


def the_run(results):
    """The one run folder a command wrote beside comparison/."""
    (folder,) = [f for f in results.iterdir() if f.name != "comparison"]
    return folder


@pytest.mark.parametrize(
    "arguments, named",
    [
        (["--set", "controller.use_observer=maybe"], "--set controller.use_observer"),
        (["--set", "controller.c=abc"], "--set controller.c"),
        (["--set", "controller.c=nan"], "--set controller.c"),
        (["--set", "controller.cc=1"], "controller.c"),
        (["--set", "plant.switching_law=sometimes"], "--set plant.switching_law"),
        (["--set", "plant.switching_law=7"], "--set plant.switching_law"),
        (["--set", "plant.mode_in=9"], "--set plant.mode_in"),
        (["--set", "plant.mode_in=3"], "not a mode in use"),
        (["--set", "plant.n_modes=3"], "controller.n_modes = 2 is invalid"),
        (["--set", "plant.theta=1"], "--set plant.theta"),
        (["--set", "observer.c=1"], "--set"),
        (["--step", "0"], "--step"),
        (["--step", "-1"], "--step"),
        (["--step", "nan"], "--step"),
        (["--stop", "0"], "--stop"),
        (["--stop", "inf"], "--stop"),
        (["--step", "0.003"], "--step"),
        (["--scenario", "paper-with-obsrver"], "--scenario"),
        (["--plant", "missing.fmu"], "--plant"),
        (["--controller", "missing.fmu"], "--controller"),
        (["--scenario-file", "missing.toml"], "--scenario-file"),
        (["--step", "1e-320", "--stop", "1"], "--step"),
        (["--stop", "1e300", "--step", "1e-300"], "--step"),
        (["--plant", "README.md"], "--plant"),
        (["--controller", "dist/fmi3/SmcDoController.fmu"], "--plant, --controller"),
        (["--set", "controller.c=-1"], "--set"),
        (["--set", "plant.a1=0"], "--set"),
        (["--set", "plant.switching_law=--1"], "--set plant.switching_law"),
        (["--set", "plant.seed=4294967297"], "--set plant.seed"),
        (["--set", "controller.theta=0.5"], "--set controller.theta"),
    ],
)
def test_a_bad_argument_exits_with_2_and_one_line_naming_it(arguments, named, tmp_path):
    run = runner(*arguments, results=tmp_path)
    assert run.returncode == 2, run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and named in lines[0], run.stderr
    assert "Traceback" not in run.stderr
    assert not any(tmp_path.iterdir()), "nothing is written for a refused command"


def test_an_unknown_name_gets_the_close_ones(tmp_path):
    run = runner("--set", "plant.tua_D=3", results=tmp_path)
    assert run.returncode == 2
    assert "close names: plant.tau_D" in run.stderr


@pytest.mark.parametrize("text, expected", [("False", False), ("0", False), ("TRUE", True), ("1", True)])
def test_booleans_take_what_a_user_writes(text, expected, tmp_path):
    run = runner("--set", f"controller.use_observer={text}", "--stop", "0.01", results=tmp_path)
    assert run.returncode == 0, run.stderr
    recorded = json.loads((the_run(tmp_path) / "scenario.json").read_text())
    assert recorded["controller"]["use_observer"] is expected
    assert recorded["effective"]["controller"]["use_observer"] is expected


@pytest.mark.parametrize("text", ["random", "2"])
def test_enumerations_take_an_item_name_or_number(text, tmp_path):
    run = runner("--set", f"plant.switching_law={text}", "--stop", "2", results=tmp_path)
    assert run.returncode == 0, run.stderr
    metrics = json.loads((the_run(tmp_path) / "metrics.json").read_text())
    assert metrics["steps"] == 2000
    recorded = json.loads((the_run(tmp_path) / "scenario.json").read_text())
    assert recorded["effective"]["plant"]["switching_law"] == "random"


def test_archives_given_as_arguments_are_the_ones_run(tmp_path):
    fmi3 = ROOT / "dist" / "fmi3"
    given = runner("--plant", str(fmi3 / "SwitchedManipulator.fmu"), "--controller", str(fmi3 / "SmcDoController.fmu"),
                   "--stop", "1", results=tmp_path / "given")
    assert given.returncode == 0, given.stderr
    recorded = json.loads((the_run(tmp_path / "given") / "scenario.json").read_text())
    assert recorded["fmi_version"] == "3.0"
    assert recorded["archives"]["plant"] == str(fmi3 / "SwitchedManipulator.fmu")
    built = runner("--stop", "1", results=tmp_path / "built")
    assert built.returncode == 0, built.stderr
    ours, theirs = (json.loads((the_run(tmp_path / name) / "metrics.json").read_text()) for name in ("given", "built"))
    assert ours | {"wall_seconds": 0} == theirs | {"wall_seconds": 0}


@pytest.mark.parametrize("text", ["[broken", "[a]\nversion = 1\n", "[a]\nversion = 1\ndescription = 'x'\ncolour = 2\n"])
def test_a_bad_scenario_file_exits_with_2_and_one_line_naming_it(text, tmp_path):
    scenario_file = tmp_path / "bad.toml"
    scenario_file.write_text(text)
    run = subprocess.run([sys.executable, "-m", "smc_cosim", "--scenario-file", str(scenario_file),
                          "--results", str(tmp_path / "out")], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert run.returncode == 2, run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and "--scenario-file" in lines[0], run.stderr


def test_a_refused_value_is_named_by_the_fmus_message(tmp_path):
    run = runner("--set", "controller.c=-1", results=tmp_path)
    assert run.returncode == 2
    assert "c = -1.0 is outside its declared range [1e-60, ..]" in run.stderr, run.stderr
    assert "Slope of the sliding surface" in run.stderr, run.stderr


def test_one_run_has_one_name_however_its_overrides_are_written(tmp_path):
    for arguments in (["--set", "plant.switching_law=2", "--set", "controller.k_f=0.5"],
                      ["--set", "controller.k_f=0.5", "--set", "plant.switching_law=random"]):
        assert runner(*arguments, "--stop", "0.5", results=tmp_path).returncode == 0
    assert the_run(tmp_path).name == "paper-with-observer+controller.k_f=0.5+plant.switching_law=random+stop=0.5"


def test_the_runner_takes_fmi_3_and_checks_its_metrics_against_the_fmi2_runs(tmp_path):
    def runner(fmi, results, *extra):
        return subprocess.run(
            [sys.executable, "-m", "smc_cosim", "--scenario", "paper-with-observer", "--stop", "2",
             "--fmi", str(fmi), "--results", str(results), *extra],
            capture_output=True, text=True, cwd=ROOT,
        )

    assert (default_results(2), default_results(3)) == (RESULTS, RESULTS / "fmi3")
    assert runner(2, tmp_path / "fmi2").returncode == 0
    same = runner(3, tmp_path / "fmi3", "--expect-metrics", str(tmp_path / "fmi2"))
    assert same.returncode == 0, same.stderr
    name = "paper-with-observer+stop=2.0"
    settings = json.loads((tmp_path / "fmi3" / name / "scenario.json").read_text())
    assert settings["fmi_version"] == "3.0"
    # a metric that differs is named
    written = tmp_path / "fmi2" / name / "metrics.json"
    metrics = json.loads(written.read_text())
    written.write_text(json.dumps({**metrics, "u_total_variation_per_s": 1.0}))
    other = runner(3, tmp_path / "other", "--expect-metrics", str(tmp_path / "fmi2"))
    assert other.returncode != 0
    assert f"{name}: u_total_variation_per_s = " in other.stderr
