"""The examples in examples/ run as a user runs them and do what they say: the controller
archive on a Python plant through fmpy and through smc_cosim.master, the notebook, and the
sweep table's plot. (test_install.py runs them from an installed package too.)"""

import html
import os
import re
import subprocess
import sys

import nbclient
import nbformat
import pyarrow.parquet as pq

from ..archives import ROOT, archive

EXAMPLES = ROOT / "examples"


def run(*arguments, cwd=ROOT):
    environment = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, *map(str, arguments)], cwd=cwd, capture_output=True, text=True,
                          timeout=300, env=environment)
    assert done.returncode == 0, done.stderr
    return done.stdout


def rms(printed: str) -> float:
    return float(re.search(r"rms e after 2 s: ([0-9.e+-]+) rad", printed).group(1))


def test_the_fmpy_example_tracks_a_plant_of_your_own():
    archive("SmcDoController")
    assert rms(run(EXAMPLES / "own_plant_fmpy.py")) < 1e-3


def test_the_master_example_tracks_it_with_a_boundary_layer():
    printed = run(EXAMPLES / "own_plant_master.py")
    assert rms(printed) < 5e-3
    assert float(re.search(r"u varies by ([0-9.e+-]+) N.m/s", printed).group(1)) < 5.0


def test_the_notebook_runs_and_draws_its_figure():
    notebook = nbformat.read(EXAMPLES / "own_plant.ipynb", as_version=4)
    nbclient.NotebookClient(notebook, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(ROOT)}}).execute()
    outputs = [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
    printed = "".join(o.get("text", "") for o in outputs if o.get("output_type") == "stream")
    assert rms(printed) < 1e-3
    assert sum("image/png" in o.get("data", {}) for o in outputs) == 1
    assert not [o for o in outputs if o.get("output_type") == "error"]


def test_the_sweep_table_example_plots_a_sweeps_parquet(tmp_path):
    run("-m", "smc_cosim", "sweep", "gain-grid", "--workers", "2", "--quiet", "--no-figures", "--results",
        tmp_path / "sweep")
    table = tmp_path / "sweep" / "runs.parquet"
    printed = run(EXAMPLES / "sweep_table.py", table, tmp_path / "plot.png")
    assert (tmp_path / "plot.png").stat().st_size > 10_000
    best = min(pq.read_table(table).to_pylist(), key=lambda row: row["e_rms"])
    assert f"at c = {best['controller.c']:g}, k_f = {best['controller.k_f']:g}" in printed


def test_the_loop_on_the_controllers_page_runs_as_written(tmp_path):
    """The fmpy loop of SmcDoController's page (docs/models/SmcDoController.use.html, on its
    archive's documentation page), run as a reader would copy it."""
    page = (ROOT / "docs" / "models" / "SmcDoController.use.html").read_text()
    (code,) = re.findall(r"<pre>\n(.*?)</pre>", page, flags=re.S)
    code = html.unescape(code).replace('archive = "SmcDoController.fmu"', f'archive = r"{archive("SmcDoController")}"')
    script = tmp_path / "loop.py"
    script.write_text(code)
    assert float(run(script).strip()) < 1e-3
