"""The package installs outside the checkout, with the built archives, and its command runs
a scenario there."""

import json
import subprocess
import sys
import venv

from ..archives import ROOT, archive


def test_pip_install_gives_a_command_that_finds_the_archives(tmp_path):
    for model in ("SwitchedManipulator", "SmcDoController"):
        archive(model)
    environment = tmp_path / "venv"
    venv.create(environment, with_pip=True)
    python = environment / "bin" / "python"
    subprocess.run([python, "-m", "pip", "install", "-q", str(ROOT)], check=True, cwd=tmp_path,
                   capture_output=True, timeout=600)
    # the installed package, not the checkout's: nothing of ROOT on its path
    located = subprocess.run([python, "-c", "import smc_cosim.locations as l; print(l.ROOT, l.IN_CHECKOUT)"],
                             check=True, cwd=tmp_path, capture_output=True, text=True)
    assert str(ROOT) not in located.stdout and located.stdout.split()[-1] == "False", located.stdout
    run = subprocess.run([environment / "bin" / "smc-cosim", "--scenario", "paper-with-observer",
                          "--results", "out"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    written = tmp_path / "out" / "paper-with-observer"
    assert json.loads((written / "metrics.json").read_text())["steps"] == 20_000
    assert (written / "timeseries.csv").stat().st_size > 1_000_000
    assert "| paper-with-observer |" in (tmp_path / "out" / "comparison" / "summary.md").read_text()
    # the same numbers as the checkout's runner gives
    here = subprocess.run([sys.executable, "-m", "smc_cosim", "--scenario", "paper-with-observer",
                           "--results", str(tmp_path / "checkout")], cwd=ROOT, capture_output=True, timeout=300)
    assert here.returncode == 0
    ours = json.loads((tmp_path / "checkout" / "paper-with-observer" / "metrics.json").read_text())
    theirs = json.loads((written / "metrics.json").read_text())
    assert {k: v for k, v in ours.items() if k != "wall_seconds"} == {
        k: v for k, v in theirs.items() if k != "wall_seconds"}


def test_the_installed_command_lists_helps_and_runs_a_bundled_sweep_with_the_extra(tmp_path):
    """`smc-cosim sweep --help` works without the sweep extra and a sweep says what to
    install; with `pip install '<checkout>[sweep]'` the bundled gain-grid runs by name."""
    archive("ClosedLoop")
    environment = tmp_path / "venv"
    venv.create(environment, with_pip=True)
    python, command = environment / "bin" / "python", environment / "bin" / "smc-cosim"

    def install(target: str) -> None:
        subprocess.run([python, "-m", "pip", "install", "-q", target], check=True, cwd=tmp_path, capture_output=True,
                       timeout=900)

    def run(*arguments, timeout=300):
        return subprocess.run([command, *arguments], cwd=tmp_path, capture_output=True, text=True, timeout=timeout)

    install(str(ROOT))
    assert run("--version").stdout.startswith("smc-cosim ")
    assert "paper-with-observer (v1" in run("--list").stdout
    helped = run("sweep", "--help")
    assert helped.returncode == 0 and "bundled" in helped.stdout, helped.stderr
    assert "gain-grid:" in run("sweep", "--list").stdout
    without = run("sweep", "gain-grid")
    assert without.returncode == 2 and "Traceback" not in without.stderr
    assert "needs the sweep extra: pip install '<checkout or sdist>[sweep]'" in without.stderr, without.stderr

    install(f"{ROOT}[sweep]")
    swept = run("sweep", "gain-grid", "--workers", "2", "--quiet", timeout=600)
    assert swept.returncode == 0, swept.stderr
    written = tmp_path / "results" / "sweeps" / "gain-grid"
    assert (written / "runs.parquet").is_file() and (written / "sweep.json").is_file()

    # the examples, against the installed package and its archives, away from the checkout
    def example(*arguments) -> str:
        done = subprocess.run([python, *map(str, arguments)], cwd=tmp_path, capture_output=True, text=True,
                              timeout=300)
        assert done.returncode == 0, done.stderr
        return done.stdout

    packaged = example("-c", "from smc_cosim.locations import archive; print(archive('SmcDoController'))").strip()
    assert str(ROOT) not in packaged
    assert "rms e after 2 s" in example(ROOT / "examples" / "own_plant_fmpy.py", packaged)
    assert "rms e after 2 s" in example(ROOT / "examples" / "own_plant_master.py")
    assert "the smallest rms e" in example(ROOT / "examples" / "sweep_table.py", written / "runs.parquet",
                                           tmp_path / "plot.png")
    install("nbclient")
    install("ipykernel")
    executed = example("-c", "import nbclient, nbformat, sys; n = nbformat.read(sys.argv[1], as_version=4); "
                             "nbclient.NotebookClient(n, timeout=300, kernel_name='python3').execute(); "
                             "print(''.join(o.get('text', '') for c in n.cells for o in c.get('outputs', [])))",
                       ROOT / "examples" / "own_plant.ipynb")
    assert "rms e after 2 s" in executed
