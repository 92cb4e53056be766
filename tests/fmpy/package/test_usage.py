"""What a user sees when something is off: one line and exit status 2 for a usage error
(swapped archives, a misspelled name in a scenario file, a scenario without its description,
a worker count of 0, a sweep name that does not exist), one line and exit status 3 for a run
or a sweep that fails while running, and a warning for what would otherwise pass silently (a
repeated --set, a value the chosen law does not read, an empty metrics window). No
traceback anywhere."""

import subprocess
import sys

import pytest

from smc_cosim import __version__

from ..archives import ROOT


def smc_cosim(*arguments, timeout=180):
    return subprocess.run([sys.executable, "-m", "smc_cosim", *map(str, arguments)], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout)


def one_line(run, status: int, *named: str) -> str:
    assert run.returncode == status, run.stderr
    assert "Traceback" not in run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1, run.stderr
    for text in named:
        assert text in lines[0], lines[0]
    return lines[0]


def test_swapped_archives_are_named_before_anything_runs(tmp_path):
    run = smc_cosim("--plant", "dist/SmcDoController.fmu", "--controller", "dist/SwitchedManipulator.fmu",
                    "--results", tmp_path)
    one_line(run, 2, "--plant dist/SmcDoController.fmu", "this is SmcDoController", "SwitchedManipulator archive")
    assert not any(tmp_path.iterdir())


@pytest.mark.parametrize("entry, named", [
    ("controller = { k_ff = 1.0 }", "close names: controller.k_f"),
    ("plant = { tau_D = 'long' }", "plant.tau_D: 'long' is not a number"),
    ("controller = { use_observer = 3 }", "controller.use_observer: '3' is not a Boolean"),
])
def test_a_scenario_files_values_are_checked_as_set_is(tmp_path, entry, named):
    scenario_file = tmp_path / "mine.toml"
    scenario_file.write_text(f"[mine]\nversion = 1\ndescription = 'mine'\n{entry}\n")
    one_line(smc_cosim("--scenario-file", scenario_file, "--results", tmp_path / "out"), 2,
             f"--scenario-file {scenario_file}: scenario mine:", named)


def test_a_scenario_without_its_description_is_named(tmp_path):
    scenario_file = tmp_path / "mine.toml"
    scenario_file.write_text("[mine]\nversion = 1\n")
    one_line(smc_cosim("--scenario-file", scenario_file), 2, "scenario mine lacks description")


def test_a_worker_count_of_zero_is_refused_at_once():
    one_line(smc_cosim("analyze", "pareto", "--workers", "0", timeout=30), 2, "--workers", "'0'")


def test_a_run_that_fails_while_stepping_exits_with_3_and_one_line(tmp_path):
    # k1 h = 1e27 is beyond the observer's exact propagation: the first step fails
    run = smc_cosim("--scenario", "paper-with-observer", "--set", "controller.k1=1e30", "--stop", "0.01",
                    "--results", tmp_path)
    line = one_line(run, 3, "failed at t = 0.0", "the observer cannot be propagated")
    # in the user's words: no FMI function to call again, no FMU state machine
    assert "fmi2" not in line


def test_a_repeated_set_and_a_value_the_law_ignores_are_warned_about(tmp_path):
    run = smc_cosim("--scenario", "paper-with-observer", "--set", "controller.k_f=1", "--set", "controller.k_f=2",
                    "--set", "plant.tau_a=3", "--set", "controller.phi=0.1", "--stop", "0.01", "--results", tmp_path)
    assert run.returncode == 0, run.stderr
    warnings = run.stderr.strip().splitlines()
    assert warnings == [
        "smc-cosim: warning: --set controller.k_f is given more than once; the last value is used",
        "smc-cosim: warning: paper-with-observer: plant.tau_a has no effect: plant.switching_law is periodic, and "
        "only random reads it",
        "smc-cosim: warning: paper-with-observer: controller.phi has no effect: controller.reaching_law is sign, "
        "and only saturation and tanh read it",
    ]
    # and the law that reads it gets no warning
    quiet = smc_cosim("--scenario", "random-dwell-with-observer", "--set", "plant.tau_a=3", "--stop", "0.01",
                      "--results", tmp_path)
    assert quiet.returncode == 0 and quiet.stderr == "", quiet.stderr


def test_an_empty_metrics_window_is_said_to_be_empty(tmp_path):
    run = smc_cosim("--scenario", "paper-with-observer", "--stop", "0.001", "--results", tmp_path)
    assert run.returncode == 0, run.stderr
    assert "rms_e_after_2s = none (the window after 2 s is empty)" in run.stdout
    assert "None" not in run.stdout


def test_messages_speak_of_the_run_not_of_fmi_calls(tmp_path):
    run = smc_cosim("--scenario", "paper-with-observer", "--set", "controller.c=-1", "--results", tmp_path)
    refused = one_line(run, 2, "c = -1.0 is outside its declared range")
    assert "fmi2" not in refused
    one_line(smc_cosim("--scenario", "paper-with-observer", "--set", "controller.u=3"), 2,
             "controller.u is an output")


def test_the_summary_line_rounds_and_says_where_the_files_went(tmp_path):
    run = smc_cosim("--scenario", "paper-with-observer", "--stop", "3", "--results", tmp_path)
    assert run.returncode == 0, run.stderr
    line = run.stdout.strip().splitlines()[-1]
    assert line.endswith(f"-> {tmp_path / 'paper-with-observer+stop=3.0'}"), line
    assert "max_abs_u = 2.159," in line, line


def test_list_and_version():
    listed = smc_cosim("--list")
    assert listed.returncode == 0, listed.stderr
    described = "paper-with-observer (v1, 20 s at 0.001 s): The paper's controller with disturbance observer"
    assert described in listed.stdout
    version = smc_cosim("--version")
    assert version.returncode == 0 and version.stdout.strip() == f"smc-cosim {__version__}"


def test_bundled_sweeps_are_listed_and_run_by_name(tmp_path):
    listed = smc_cosim("sweep", "--list")
    assert listed.returncode == 0, listed.stderr
    assert "gain-grid: The paper's scenario with the observer" in listed.stdout
    assert str(ROOT / "scenarios" / "monte-carlo.sweep.toml") in listed.stdout
    one_line(smc_cosim("sweep", "gain-grd"), 2, "'gain-grd' is neither a file nor a bundled sweep (gain-grid, "
                                                 "gain-grid-random, monte-carlo")
    one_line(smc_cosim("sweep"), 2, "smc-cosim sweep --list")


def test_a_sweep_with_failed_runs_exits_with_3_unless_allowed(tmp_path):
    spec = tmp_path / "failing.sweep.toml"
    spec.write_text('base = "paper-with-observer"\nstop = 0.01\n[grid]\ncontroller.k1 = [1200.0, 1e30]\n')
    run = smc_cosim("sweep", spec, "--workers", 1, "--quiet", "--no-figures", "--results", tmp_path / "out")
    line = one_line(run, 3, "1 of 2 runs failed", "--allow-failures")
    assert str(tmp_path / "out") in line
    assert (tmp_path / "out" / "runs.parquet").is_file(), "the results are written all the same"
    allowed = smc_cosim("sweep", spec, "--workers", 1, "--quiet", "--no-figures", "--allow-failures", "--results",
                        tmp_path / "allowed")
    assert allowed.returncode == 0, allowed.stderr


def under_a_pseudo_terminal(*arguments, timeout=300) -> tuple[int, str]:
    """The command with its standard streams on a new pseudo-terminal of no declared size
    (as `script` and CI runners make them), and everything it wrote there."""
    import os
    import pty

    controller, terminal = pty.openpty()
    process = subprocess.Popen([sys.executable, "-m", "smc_cosim", *map(str, arguments)], cwd=ROOT,
                               stdin=terminal, stdout=terminal, stderr=terminal)
    os.close(terminal)
    written = b""
    while True:
        try:
            chunk = os.read(controller, 65536)
        except OSError:  # the terminal closes with the last process that holds it
            break
        if not chunk:
            break
        written += chunk
    os.close(controller)
    return process.wait(timeout=timeout), written.decode(errors="replace")


def test_sweeps_and_analyses_show_a_progress_bar_on_a_terminal(tmp_path):
    status, written = under_a_pseudo_terminal("sweep", "gain-grid", "--workers", 2, "--no-figures", "--results",
                                              tmp_path / "sweep")
    assert status == 0, written
    assert "100%" in written and "144/144" in written, written
    status, written = under_a_pseudo_terminal("analyze", "dwell", "--workers", 2, "--results", tmp_path / "analysis")
    assert status == 0, written
    assert "[1/1] dwell ..." in written and "100%" in written, written
    # and not where the output is a file
    piped = smc_cosim("sweep", "gain-grid", "--workers", 2, "--no-figures", "--results", tmp_path / "piped")
    assert piped.returncode == 0 and "100%" not in piped.stderr, piped.stderr
