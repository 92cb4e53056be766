"""dist/ClosedLoop.ssp: an SSP 1.0 system with the two FMUs and their connections, and
runners for the two engines that read it, libcosim (libcosimpy) and ecos (ecospy).

Each runner returns theta at every communication point t_k = k h, from 0 to stop. The
defaults are the paper-with-observer scenario (the FMUs' own start values)."""

from __future__ import annotations

import os
import zipfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from .container import CONNECTIONS
from .master import CONTROLLER_FMU, PLANT_FMU, ROOT

SSP = ROOT / "dist" / "ClosedLoop.ssp"
COMPONENTS = {"plant": PLANT_FMU, "controller": CONTROLLER_FMU}
CONNECTOR_TYPES = {"theta": "Real", "omega": "Real", "u": "Real", "sigma": "Integer"}


def system_structure() -> str:
    connectors = {name: [] for name in COMPONENTS}
    for source, output, target, input_ in CONNECTIONS:
        connectors[source].append((output, "output"))
        connectors[target].append((input_, "input"))
    elements = []
    for name, fmu in COMPONENTS.items():
        lines = [
            f'      <ssd:Connector name="{variable}" kind="{kind}"><ssc:{CONNECTOR_TYPES[variable]}/></ssd:Connector>'
            for variable, kind in connectors[name]
        ]
        elements.append(
            f'    <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" '
            f'source="resources/{fmu.name}">\n'
            "     <ssd:Connectors>\n" + "\n".join(lines) + "\n     </ssd:Connectors>\n"
            "    </ssd:Component>"
        )
    connections = [
        f'    <ssd:Connection startElement="{s}" startConnector="{o}" endElement="{t}" endConnector="{i}"/>'
        for s, o, t, i in CONNECTIONS
    ]
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<ssd:SystemStructureDescription version="1.0" name="ClosedLoop"\n'
        '  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"\n'
        '  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon">\n'
        ' <ssd:System name="ClosedLoop" description="SwitchedManipulator and SmcDoController in closed loop">\n'
        "  <ssd:Elements>\n" + "\n".join(elements) + "\n  </ssd:Elements>\n"
        "  <ssd:Connections>\n" + "\n".join(connections) + "\n  </ssd:Connections>\n"
        " </ssd:System>\n"
        ' <ssd:DefaultExperiment startTime="0" stopTime="20"/>\n'
        "</ssd:SystemStructureDescription>\n"
    )


def build(path: Path = SSP) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("SystemStructure.ssd", system_structure())
        for fmu in COMPONENTS.values():
            archive.write(fmu, f"resources/{fmu.name}")
    return path


@contextmanager
def one_cpu():
    """libcosim's worker threads spin; on one CPU it runs many times faster."""
    previous = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(previous)})
    try:
        yield
    finally:
        os.sched_setaffinity(0, previous)


def run_libcosim(path: Path = SSP, step: float = 1e-3, stop: float = 20.0) -> np.ndarray:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    # FMI Library, inside libcosim, reports the independent variable's missing start value as
    # an error at any level below WARNING; FMI 2.0 forbids that start value, so it is noise
    log_output_level(CosimLogLevel.WARNING)
    steps = int(round(stop / step))
    with one_cpu():
        # libcosim counts time in integer nanoseconds
        execution = CosimExecution.from_ssp_file(str(path), step_size=int(round(step * 1e9)))
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer)
        plant = execution.slave_index_from_instance_name("plant")
        theta = next(v.reference for v in execution.slave_variables(plant) if v.name.decode() == "theta")
        trace = np.empty(steps + 1)
        execution.step(1)  # the first step also initializes; theta(0) is the start value
        trace[0] = 0.0
        trace[1] = observer.last_real_values(plant, [theta])[0]
        for k in range(2, steps + 1):
            execution.step(1)
            trace[k] = observer.last_real_values(plant, [theta])[0]
    return trace


def run_ecos(path: Path = SSP, step: float = 1e-3, stop: float = 20.0) -> np.ndarray:
    from ecospy.EcosSimulation import EcosSimulation

    steps = int(round(stop / step))
    trace = np.empty(steps + 1)
    with EcosSimulation(step_size=step, ssp_path=str(path)) as simulation:
        simulation.init()
        trace[0] = simulation.get_real("plant::theta")
        for k in range(1, steps + 1):
            simulation.step(1)
            trace[k] = simulation.get_real("plant::theta")
        simulation.terminate()
    return trace


if __name__ == "__main__":
    print(f"wrote {build()}")
