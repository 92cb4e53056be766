"""The fmi-ls-wasm component against the native binary: ClosedLoop's 20 s paper scenario in
one do-step (20,000 internal steps of 1 ms), in V8 (Node, the component transpiled by jco)
and natively (the linux64 binary of the same FMI 3.0 archive through fmpy), alternately in
one run so that the machine's load falls on both alike; and the page's loop, a do-step and
the signals read at each of the 20,001 points, in V8. Prints a table.

Needs dist/fmi3/ClosedLoop.fmu with its component and web/node_modules (scripts/lib.sh's
ensure_node_packages). Run from the repository root as `python -m benches.component`."""

import json
import statistics
import subprocess
import tempfile
import time
import zipfile
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

ROOT = Path(__file__).resolve().parents[1]
ARCHIVE = ROOT / "dist" / "fmi3" / "ClosedLoop.fmu"
ROUNDS, REPEATS = 5, 3


def native_one_step(description, unzipped: str) -> float:
    slave = FMU3Slave(guid=description.guid, unzipDirectory=unzipped, modelIdentifier="ClosedLoop",
                      instanceName="bench")
    slave.instantiate()
    slave.enterInitializationMode(startTime=0.0, stopTime=20.0)
    slave.exitInitializationMode()
    began = time.perf_counter()
    slave.doStep(0.0, 20.0)
    seconds = time.perf_counter() - began
    slave.terminate()
    slave.freeInstance()
    return seconds


def main() -> None:
    description = read_model_description(str(ARCHIVE))
    unzipped = extract(str(ARCHIVE))
    variables = {v.name: {"vr": v.valueReference, "type": v.type} for v in description.modelVariables}
    native, component, loop = [], [], []
    with tempfile.TemporaryDirectory() as folder:
        with zipfile.ZipFile(ARCHIVE) as zf:
            wasm = zf.extract("binaries/wasm32-wasip2/ClosedLoop.wasm", folder)
        js = Path(folder) / "js"
        subprocess.run([str(ROOT / "web/node_modules/.bin/jco"), "transpile", wasm, "--out-dir", str(js), "--name",
                        "ClosedLoop", "--instantiation", "async", "--no-typescript", "--quiet"], check=True)
        (Path(folder) / "variables.json").write_text(json.dumps(variables))
        for _ in range(ROUNDS):
            native += [native_one_step(description, unzipped) for _ in range(REPEATS)]
            ran = subprocess.run(["node", str(ROOT / "benches" / "component.mjs"), str(js / "ClosedLoop.js"),
                                  description.guid, str(Path(folder) / "variables.json"), str(REPEATS)],
                                 capture_output=True, text=True, check=True)
            measured = json.loads(ran.stdout)
            # the first run of each process includes V8's compilation tiers warming up
            component += measured["one_step"][1:]
            loop += measured["loop"][1:]
    ratio = statistics.median(component) / statistics.median(native)
    print("| measurement | median | runs |")
    print("|---|---|---|")
    for name, runs in (("native linux64, one 20 s do-step", native),
                       ("component in V8 (Node), one 20 s do-step", component),
                       ("component in V8, the page's loop (20,001 points read)", loop)):
        print(f"| {name} | {statistics.median(runs) * 1e3:.1f} ms | {len(runs)} |")
    print(f"| component / native, one do-step | {ratio:.2f} | |")


if __name__ == "__main__":
    main()
