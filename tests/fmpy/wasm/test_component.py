"""The fmi-ls-wasm component in the FMI 3.0 archives (binaries/wasm32-wasip2/<model>.wasm, with
the layered standard's manifest), run through its WIT interface by a WebAssembly host: jco
transpiles it for Node, and tests/wasm/run.mjs drives it with the importer and the loop of the
page (web/src). Both loops, the two FMUs coupled as the plain C host couples them and
ClosedLoop alone, match linux64 bit for bit at every point; tests/wasm/conformance.test.mjs
runs the conformance groups that apply through WIT.

`python -m pytest tests/fmpy/wasm -s` prints what matched and how long each run took."""

import ctypes
import json
import math
import re
import subprocess
import zipfile
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Model, FMU3Slave

from smc_cosim import master, scenarios

from ..archives import ARCHIVES, ROOT, WASM_MANIFEST, archive
from .conftest import COMPONENT, jco, node, run_plan, side

STEP, STOP = 1e-3, 20.0
POINTS = round(STOP / STEP) + 1
MANIFEST_NAMESPACE = "{http://fmi-standard.org/fmi-ls-manifest}"
# a component's preamble: the magic, then layer 1 and version 0x0d (a core module's is 1, 0)
COMPONENT_PREAMBLE = b"\0asm\x0d\x00\x01\x00"
LOOP_SCENARIOS = ("paper-with-observer", "paper-without-observer", "super-twisting-with-observer")


@pytest.mark.parametrize("model", ARCHIVES)
def test_the_fmi3_archive_carries_the_component_and_the_layered_standards_manifest(model):
    with zipfile.ZipFile(archive(model, 3)) as zf:
        component = zf.read(COMPONENT.format(model=model))
        manifest = ElementTree.fromstring(zf.read(WASM_MANIFEST))
    assert component.startswith(COMPONENT_PREAMBLE), "not a WebAssembly component"
    assert manifest.tag == "fmiLayeredStandardManifest"
    assert manifest.get(f"{MANIFEST_NAMESPACE}fmi-ls-name") == "org.modelica.fmi-ls-wasm"
    assert re.fullmatch(r"\d+\.\d+\.\d+", manifest.get(f"{MANIFEST_NAMESPACE}fmi-ls-version"))
    assert manifest.get(f"{MANIFEST_NAMESPACE}fmi-ls-description") == "FMI Layered Standard for WebAssembly"
    with zipfile.ZipFile(archive(model, 2)) as zf:
        assert not [n for n in zf.namelist() if "wasm" in n], "FMI 2.0 names no WebAssembly platform"


@pytest.mark.parametrize("model", ARCHIVES)
def test_the_component_serves_both_worlds_and_imports_only_the_fmi_interfaces(model, tmp_path):
    """What jco reads of the component's type: it exports the draft's `common`,
    `co-simulation` and `model-exchange`, so it is a component of both of the draft's worlds
    for these archives' interfaces, and imports nothing but FMI's `types` and `callbacks`, no
    WASI, so that any host of those worlds, the browser included, can run it as it is."""
    with zipfile.ZipFile(archive(model, 3)) as zf:
        component = zf.extract(COMPONENT.format(model=model), tmp_path)
    wit = subprocess.run([jco(), "wit", component], capture_output=True, text=True, check=True, timeout=60).stdout
    imports = set(re.findall(r"^\s*import ([\w:/.@-]+);", wit, re.MULTILINE))
    exports = set(re.findall(r"^\s*export ([\w:/.@-]+);", wit, re.MULTILINE))
    assert exports == {"fmi:fmi3/common@3.0.0", "fmi:fmi3/co-simulation@3.0.0", "fmi:fmi3/model-exchange@3.0.0"}, wit
    assert imports == {"fmi:fmi3/types@3.0.0", "fmi:fmi3/callbacks@3.0.0"}, wit


def bits(lines: list[str]) -> np.ndarray:
    """The points' theta and u as their IEEE bits, one row a point."""
    return np.array([[int(x, 16) for x in line.split()] for line in lines], dtype=np.uint64)


def report(entry: str, ours: np.ndarray, reference: np.ndarray, seconds: float) -> None:
    assert ours.shape == reference.shape == (POINTS, 2)
    same = [int(np.sum(ours[:, i] == reference[:, i])) for i in range(2)]
    print(f"\n{entry}: theta {same[0]}/{POINTS} and u {same[1]}/{POINTS} points bit-identical with linux64 "
          f"({seconds:.2f} s in the component)")
    assert same == [POINTS, POINTS]


@pytest.mark.parametrize("name", LOOP_SCENARIOS)
def test_the_two_fmus_through_wit_match_linux64_bit_for_bit(transpiled, tmp_path, name):
    """The loop of the plain C host (tests/hosts/paper_loop.c): plant outputs, controller
    inputs, u, then a step of each, at t_k = k h; against the fmpy master on the linux64
    binaries, which test_bit_identity.py shows equal to that host's."""
    chosen = scenarios.load()[name]
    plan = {"loop": "pair", "step": STEP, "stop": STOP,
            "plant": side("SwitchedManipulator", transpiled("SwitchedManipulator"), dict(chosen.plant)),
            "controller": side("SmcDoController", transpiled("SmcDoController"), dict(chosen.controller))}
    lines, closing = run_plan(plan, tmp_path / "plan.json")
    run = master.run(dict(chosen.plant), dict(chosen.controller), step=STEP, stop=STOP)
    reference = np.column_stack([run["theta"], run["u"]]).view(np.uint64)
    report(f"{name}, plant and controller components", bits(lines), reference, closing["seconds"])


def closed_loop_instance(kind, values: dict):
    """ClosedLoop's linux64 binary as an fmpy instance of `kind` (FMU3Slave or FMU3Model),
    instantiated with the start values `values`; with its description and variables by name."""
    path = str(archive("ClosedLoop", 3))
    description = read_model_description(path)
    declared = {v.name: v for v in description.modelVariables}
    fmu = kind(guid=description.guid, unzipDirectory=extract(path), modelIdentifier="ClosedLoop",
               instanceName="reference")
    fmu.instantiate()
    setters = {"Float64": fmu.setFloat64, "Int32": fmu.setInt32, "Enumeration": fmu.setInt64,
               "Boolean": fmu.setBoolean}
    for name, value in values.items():
        setters[declared[name].type]([declared[name].valueReference], [value])
    return fmu, description, declared


def closed_loop_on_linux64(values: dict) -> tuple[np.ndarray, list[float]]:
    """ClosedLoop's linux64 binary through fmpy, driven as web/src/loop.js drives the
    component: theta and u at each point, and the monitor's measures at the end."""
    slave, _, declared = closed_loop_instance(FMU3Slave, values)
    slave.enterInitializationMode(startTime=0.0, stopTime=STOP)
    slave.exitInitializationMode()
    read = [declared[n].valueReference for n in ("plant.theta", "controller.u")]
    rows = np.empty((POINTS, 2))
    for k in range(POINTS):
        rows[k] = slave.getFloat64(read)
        if k + 1 < POINTS:
            slave.doStep(k * STEP, STEP)
    measures = slave.getFloat64([declared[n].valueReference
                                 for n in ("controller.e_rms", "controller.e_abs_max", "controller.u_variation_per_s")])
    slave.terminate()
    slave.freeInstance()
    return rows.view(np.uint64), measures


@pytest.mark.parametrize("name", ["paper-with-observer", "paper-without-observer", "random-dwell-with-observer"])
def test_closed_loop_through_wit_matches_linux64_bit_for_bit(transpiled, tmp_path, name):
    chosen = scenarios.load()[name]
    values = {f"{component}.{k}": v for component, given in (("plant", chosen.plant), ("controller", chosen.controller))
              for k, v in given.items()}
    closed = side("ClosedLoop", transpiled("ClosedLoop"), values)
    plan = {"loop": "closed", "step": STEP, "stop": STOP, "module": closed["module"], "token": closed["token"],
            "variables": closed["variables"], "values": closed["values"]}
    lines, closing = run_plan(plan, tmp_path / "plan.json")
    reference, measures = closed_loop_on_linux64(closed["values"])
    report(f"{name}, ClosedLoop component", bits(lines), reference, closing["seconds"])
    ours = [int(closing["measures"][m], 16) for m in ("e_rms", "e_abs_max", "u_variation_per_s")]
    assert ours == list(np.array(measures).view(np.uint64))


def model_exchange_on_linux64(values: dict, step: float, stop: float) -> np.ndarray:
    """ClosedLoop's linux64 binary through fmpy's Model Exchange functions, integrated by the
    forward Euler of tests/wasm/run.mjs's modelExchangeLoop, the same arithmetic in the same
    order: the time and theta after each event, as IEEE bits."""
    model, description, declared = closed_loop_instance(FMU3Model, values)
    states, indicators = description.numberOfContinuousStates, description.numberOfEventIndicators
    x, dx, z, after = np.zeros(states), np.zeros(states), np.zeros(indicators), np.zeros(indicators)

    def pointer(array):
        return array.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    def iterate() -> float:
        while True:
            needed, _, _, _, defined, when = model.updateDiscreteStates()
            if not needed:
                return when if defined else math.inf

    theta = declared["plant.theta"].valueReference
    model.enterInitializationMode(startTime=0.0, stopTime=stop)
    model.exitInitializationMode()
    upcoming = iterate()
    model.enterContinuousTimeMode()
    t = 0.0
    model.getContinuousStates(pointer(x), states)
    model.getEventIndicators(pointer(z), indicators)
    rows = []
    while t < stop:
        end = min(t + step, upcoming, stop)
        model.getContinuousStateDerivatives(pointer(dx), states)
        h = end - t
        x = x + h * dx
        t = end
        model.setTime(t)
        model.setContinuousStates(pointer(x), states)
        model.completedIntegratorStep(True)
        model.getEventIndicators(pointer(after), indicators)
        if t == upcoming or np.any((after > 0) != (z > 0)):
            model.enterEventMode()
            upcoming = iterate()
            model.enterContinuousTimeMode()
            model.getContinuousStates(pointer(x), states)
            rows.append((t, model.getFloat64([theta])[0]))
        model.getEventIndicators(pointer(z), indicators)
    model.terminate()
    model.freeInstance()
    return np.array(rows).view(np.uint64)


@pytest.mark.parametrize("name", ["paper-with-observer", "paper-without-observer"])
def test_closed_loop_through_wit_model_exchange_matches_linux64_bit_for_bit(transpiled, tmp_path, name):
    """The component's model-exchange interface: ClosedLoop integrated by the same forward
    Euler on both sides (at most 0.25 ms, to each of the controller's time events), 2 s of the
    scenario; the time and theta after each of the 2,000 sample events, bit for bit."""
    chosen = scenarios.load()[name]
    values = {f"{component}.{k}": v for component, given in (("plant", chosen.plant), ("controller", chosen.controller))
              for k, v in given.items()}
    closed = side("ClosedLoop", transpiled("ClosedLoop"), values)
    step, stop = 2.5e-4, 2.0
    plan = {"loop": "model-exchange", "step": step, "stop": stop, "module": closed["module"],
            "token": closed["token"], "variables": closed["variables"], "values": closed["values"]}
    lines, closing = run_plan(plan, tmp_path / "plan.json")
    ours = bits(lines)
    reference = model_exchange_on_linux64(closed["values"], step, stop)
    # a time event at every controller sample, the mode switches among them
    described = read_model_description(str(archive("ClosedLoop", 3))).modelVariables
    period = float(next(v.start for v in described if v.name == "controller.sample_period"))
    assert ours.shape == reference.shape == (round(stop / period), 2), (ours.shape, reference.shape)
    assert np.max(np.abs(reference[:, 1].view(np.float64))) > 0.5, "theta follows r = sin t"
    same = int(np.sum(np.all(ours == reference, axis=1)))
    print(f"\n{name}, ClosedLoop component through Model Exchange: {same}/{len(reference)} events' time and "
          f"theta bit-identical with linux64 ({closing['seconds']:.2f} s in the component)")
    assert same == len(reference)


def test_the_conformance_groups_that_apply_through_wit(transpiled, tmp_path):
    plan = {"closed": side("ClosedLoop", transpiled("ClosedLoop")),
            "plant": side("SwitchedManipulator", transpiled("SwitchedManipulator")),
            "controller": side("SmcDoController", transpiled("SmcDoController"))}
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(plan))
    tests = ROOT / "tests" / "wasm" / "conformance.test.mjs"
    done = subprocess.run([node(), "--test", "--test-reporter=spec", str(tests)],
                          capture_output=True, text=True, timeout=300, env={"SMC_WASM_PLAN": str(path), "PATH": ""},
                          cwd=ROOT)
    print(done.stdout)
    assert done.returncode == 0, done.stdout[-5000:] + done.stderr[-3000:]
    declared = len(re.findall(r"^test\(", tests.read_text(), re.MULTILINE))
    assert re.search(rf"^ℹ pass {declared}$", done.stdout, re.MULTILINE), done.stdout[-2000:]
    assert re.search(r"^ℹ fail 0$", done.stdout, re.MULTILINE)
