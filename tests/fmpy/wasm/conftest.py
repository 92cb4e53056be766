"""What the WebAssembly tests share: Node and jco (web/node_modules, which scripts/lib.sh's
ensure_node_packages installs), each archive's fmi-ls-wasm component transpiled once, and the
plans tests/wasm/run.mjs and conformance.test.mjs read."""

import json
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description

from ..archives import ROOT, archive

JCO = ROOT / "web" / "node_modules" / ".bin" / "jco"
COMPONENT = "binaries/wasm32-wasip2/{model}.wasm"


def node() -> str:
    found = shutil.which("node")
    if not found:
        pytest.fail("node is not installed: apt-get install nodejs")
    return found


def jco() -> str:
    if not JCO.is_file():
        pytest.fail(f"{JCO} is missing: scripts/lib.sh's ensure_node_packages installs it (npm ci in web/)")
    return str(JCO)


@pytest.fixture(scope="session")
def transpiled(tmp_path_factory):
    """transpiled(model): the JavaScript module jco makes of the FMI 3.0 archive's component,
    made once per model."""
    folder = tmp_path_factory.mktemp("wasm")
    made = {}

    def get(model: str) -> Path:
        if model not in made:
            with zipfile.ZipFile(archive(model, 3)) as zf:
                component = Path(zf.extract(COMPONENT.format(model=model), folder / model))
            out = folder / model / "js"
            subprocess.run([jco(), "transpile", str(component), "--out-dir", str(out), "--name", model,
                            "--instantiation", "async", "--no-typescript", "--quiet"], check=True, timeout=120)
            made[model] = out / f"{model}.js"
        return made[model]

    return get


def variables(model: str) -> dict:
    """name -> {vr, type} of the FMI 3.0 description, as web/src/loop.js takes them."""
    description = read_model_description(str(archive(model, 3)))
    return {v.name: {"vr": v.valueReference, "type": v.type} for v in description.modelVariables}


def numeric(model: str, values: dict) -> dict:
    """Start values as the component's setters take them: an Enumeration's item as its value."""
    description = read_model_description(str(archive(model, 3)))
    declared = {v.name: v for v in description.modelVariables}
    out = {}
    for name, value in values.items():
        variable = declared[name]
        if variable.type == "Enumeration" and isinstance(value, str):
            value = next(int(item.value) for item in variable.declaredType.items if item.name == value)
        out[name] = value
    return out


def side(model: str, module: Path, values: dict | None = None) -> dict:
    description = read_model_description(str(archive(model, 3)))
    return {"module": str(module), "token": description.guid, "variables": variables(model),
            "values": numeric(model, values or {}), "states": description.numberOfContinuousStates,
            "indicators": description.numberOfEventIndicators}


def run_plan(plan: dict, path: Path) -> tuple[list[str], dict]:
    """Runs tests/wasm/run.mjs on `plan`: the points' lines and the closing JSON."""
    path.write_text(json.dumps(plan))
    done = subprocess.run([node(), str(ROOT / "tests" / "wasm" / "run.mjs"), str(path)], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    assert done.stderr == "", f"the FMUs logged: {done.stderr[-3000:]}"
    *lines, last = done.stdout.splitlines()
    return lines, json.loads(last)
