"""Where the packaged archives are, for the tests that work on them only."""

from pathlib import Path

import pytest

from smc_cosim.topology import COMPONENTS

ROOT = Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"
# the loop's components (plant, controller), and every archive the packager writes: one per
# description
MODELS = tuple(COMPONENTS.values())
ARCHIVES = tuple(sorted(path.stem for path in (ROOT / "modelDescription").glob("*.xml")))
# binaries/<folder>/<model>.<extension> of every archive; aarch64-linux and the fmi-ls-wasm
# component (wasm32-wasip2) only in FMI 3.0's, since FMI 2.0 names no folder for either
PLATFORMS = {"linux64": "so", "aarch64-linux": "so", "win64": "dll", "darwin64": "dylib", "wasm32-wasip2": "wasm"}
FMI3_ONLY = {"aarch64-linux", "wasm32-wasip2"}
# the layered standard's manifest beside the component
WASM_MANIFEST = "extra/org.modelica.fmi-ls-wasm/manifest.xml"


def archive(model: str, fmi: int = 2) -> Path:
    """dist/<model>.fmu, or for FMI 3.0 dist/fmi3/<model>.fmu; a missing one fails the test."""
    path = (DIST if fmi == 2 else DIST / f"fmi{fmi}") / f"{model}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-package` first")
    return path
