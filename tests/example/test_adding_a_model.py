"""The FMI layer's example model, the first-order lag: its packaged archives (target/examples/,
written by the test command) in fmpy, and "Adding a model" of docs/ARCHITECTURE.md taken at its
word, a crate built from exactly the files it lists."""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "fmi-cosim/tests/first-order-lag"
EXAMPLES = ROOT / "target/examples"
# the example's model, its glue module and its core
PLACEHOLDERS = {"<Model>": "FirstOrderLag", "<model>": "first_order_lag", "<core>": "lag"}


def archive(fmi: int, directory: Path = EXAMPLES) -> Path:
    path = directory / ("FirstOrderLag.fmu" if fmi == 2 else "fmi3/FirstOrderLag.fmu")
    if not path.is_file():
        pytest.fail(f"{path} is missing: the test command packages the example first")
    return path


@pytest.mark.parametrize("fmi", [2, 3])
def test_the_example_archives_are_valid(fmi):
    assert validate_fmu(str(archive(fmi))) == []


def lag_run(path: Path) -> np.ndarray:
    """y over the default experiment, u = 1, K = 2, T = 0.5, y(0) = 0.5."""
    start = {"K": 2.0, "T": 0.5, "y_start": 0.5, "u": 1.0}
    return fmpy.simulate_fmu(str(path), start_values=start, output=["y"], output_interval=0.01)


def test_fmpy_simulates_the_example_as_its_exact_solution_in_both_standards_bit_for_bit():
    runs = [lag_run(archive(fmi)) for fmi in (2, 3)]
    time, y = runs[0]["time"], runs[0]["y"]
    exact = 2.0 + (0.5 - 2.0) * np.exp(-time / 0.5)
    assert len(time) == 501 and math.isclose(time[-1], 5.0)
    assert np.max(np.abs(y - exact)) < 1e-12
    assert np.array_equal(runs[0]["y"], runs[1]["y"])


def readme_section() -> str:
    """The "Adding a model" section of docs/ARCHITECTURE.md, to its end or the next section."""
    text = (ROOT / "docs" / "ARCHITECTURE.md").read_text()
    start = text.index("## Adding a model\n")
    end = text.find("\n## ", start + 1)
    return text[start:] if end < 0 else text[start:end]


def listed_files() -> tuple[list[str], list[str]]:
    """The model's files, from the numbered list, and the files every crate of FMUs has, from
    the sentence that names them, as paths of the example."""
    section = readme_section()
    model = re.findall(r"^\d\. `([^`]+)`", section, re.M)
    scaffolding = re.search(r"what every crate of FMUs has, (.*?), and its tests", section, re.S)
    assert model and scaffolding, "docs/ARCHITECTURE.md's Adding a model has no list of files"
    crate = re.findall(r"`([^`]+)`", scaffolding.group(1))
    declared = re.findall(r"declared in `([^`]+)`", section)

    def instance(path: str) -> str:
        for placeholder, value in PLACEHOLDERS.items():
            path = path.replace(placeholder, value)
        return path

    return [instance(p) for p in model], sorted(set(crate) | set(declared))


def test_the_example_is_the_listed_files_and_what_every_crate_has():
    model, crate = listed_files()
    tracked = subprocess.run(
        ["git", "ls-files", "--", "."], cwd=EXAMPLE, capture_output=True, text=True, check=True
    ).stdout.split()
    beyond_tests = sorted(path for path in tracked if not path.startswith("tests/"))
    assert beyond_tests == sorted(model + crate)


def absolute_path_dependencies(manifest: Path) -> None:
    """The example's path dependencies assume it in fmi-cosim/tests/; its copy, elsewhere,
    names the same folders by their absolute paths. Nothing else of the copy changes."""
    text = manifest.read_text()

    def absolute(match: re.Match) -> str:
        return f'path = "{(EXAMPLE / match.group(1)).resolve()}"'

    manifest.write_text(re.sub(r'path = "([^"]+)"', absolute, text))


def test_a_crate_of_the_listed_files_alone_packages_into_archives_fmpy_runs(tmp_path):
    """A copy of nothing but the listed files, outside the workspace; the packager builds and
    packages it with nothing registered anywhere else, and its archives run as the
    example's do."""
    model, crate = listed_files()
    copy = tmp_path / "crate"
    for path in model + crate:
        (copy / path).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(EXAMPLE / path, copy / path)
    absolute_path_dependencies(copy / "Cargo.toml")
    # the workspace's versions of the crates it needs, already downloaded
    shutil.copy2(ROOT / "Cargo.lock", copy / "Cargo.lock")
    out = tmp_path / "archives"
    packaged = subprocess.run(
        ["cargo", "run", "--quiet", "--release", "-p", "fmu-package", "--", "--crate", str(copy),
         "--out", str(out), "--platform", "linux64"],
        cwd=ROOT, capture_output=True, text=True,
        # the workspace's build cache: the dependencies the example built are reused, only
        # the copy itself compiles
        env={**os.environ, "CARGO_TARGET_DIR": str(ROOT / "target")},
    )
    assert packaged.returncode == 0, packaged.stderr[-3000:]
    for fmi in (2, 3):
        assert validate_fmu(str(archive(fmi, out))) == []
    copied, example = lag_run(archive(2, out)), lag_run(archive(2))
    assert np.array_equal(copied["y"], example["y"])
