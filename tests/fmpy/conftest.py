"""Shared paths for the tests that work on the packaged archives only."""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# the co-simulation package lives at the repository root
sys.path.insert(0, str(ROOT))
DIST = ROOT / "dist"

from smc_cosim.topology import COMPONENTS  # noqa: E402  (needs the path above)

# the loop's components (plant, controller), and every archive the packager writes: one per
# description
MODELS = tuple(COMPONENTS.values())
ARCHIVES = tuple(sorted(path.stem for path in (ROOT / "modelDescription").glob("*.xml")))
# binaries/<folder>/<model>.<extension> of every archive
PLATFORMS = {"linux64": "so", "win64": "dll", "darwin64": "dylib"}


def archive(model: str) -> Path:
    path = DIST / f"{model}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-package` first")
    return path


@pytest.fixture(params=MODELS)
def model(request) -> str:
    return request.param


@pytest.fixture(params=ARCHIVES)
def any_archive(request) -> str:
    return request.param
