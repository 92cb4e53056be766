"""The closed loop of dist/ClosedLoop.ssp in the engines that read SSP 1.0 here: libcosim
(libcosimpy), ecos (ecospy) and fmpy's own SSP runner (OMSimulator's runners are in
omsimulator.py); and variants of the SSP, which the packager writes (`fmu-package ssp`).

Each runner returns theta at every communication point t_k = k h, from 0 to stop. The
defaults are the paper-with-observer scenario (the FMUs' own start values).

Start values that differ from the FMUs' travel inside the SSP as one parameter set per
component (resources/<component>.ssv), which is how a libcosim user sets them from the SSP
file alone: libcosim applies each component's first parameter binding, ecos the set named at
init. libcosim ignores Enumeration variables, so the plant's switching law goes there as the
Integer parameter switching_law_code (1 periodic, 2 random, 3 external; 0 leaves the
Enumeration switching_law in charge)."""

from __future__ import annotations

import os
import subprocess
import zipfile
from contextlib import contextmanager
from pathlib import Path
from unittest import mock
from xml.etree import ElementTree

import numpy as np

from smc_cosim.locations import DIST, ROOT
from smc_cosim.topology import FIXED_STEP

SSP = DIST / "ClosedLoop.ssp"
# the communication step of the SSD's fixed-step master, the loop's own
STEP = FIXED_STEP
SSD_NAMESPACE = "http://ssp-standard.org/SSP1/SystemStructureDescription"


def parameter_set(path: Path = SSP) -> str:
    """The name of the SSP's parameter sets (one for every component that has one), the name
    an ecos user passes to init()."""
    with zipfile.ZipFile(path) as archive:
        system = ElementTree.fromstring(archive.read("SystemStructure.ssd"))
        bindings = system.iter(f"{{{SSD_NAMESPACE}}}ParameterBinding")
        names = {ElementTree.fromstring(archive.read(binding.get("source"))).get("name") for binding in bindings}
    if len(names) != 1:
        raise ValueError(f"{path}: the parameter sets are named {sorted(names)}, not by one name")
    return names.pop()


def _text(value) -> str:
    return ("true" if value else "false") if isinstance(value, bool) else repr(value)


def package(path: Path, values: dict[str, object]) -> subprocess.CompletedProcess:
    """`fmu-package ssp --out path --set component.name=value ...` from the repository root,
    whatever it answers: the SSP of the built archives with `values` as its parameter sets
    instead of the default one."""
    command = ["cargo", "run", "--quiet", "--release", "-p", "fmu-package", "--", "ssp", "--out", str(path)]
    for name, value in values.items():
        command += ["--set", f"{name}={_text(value)}"]
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=1800)


def build(path: Path, values: dict[str, object]) -> Path:
    """The SSP `package` writes, e.g. {"plant.switching_law_code": 2} for the random law."""
    packaged = package(path, values)
    if packaged.returncode != 0 or not path.is_file():
        raise RuntimeError(f"fmu-package ssp exited with {packaged.returncode}:\n{packaged.stderr}")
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


def run_libcosim(path: Path = SSP, step: float = STEP, stop: float = 20.0) -> np.ndarray:
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    # libcosimpy's default level is TRACE (every FMI call). At WARNING it still prints, per
    # model description FMI Library parses (each FMU's twice), the error "Start attribute is
    # required for this causality, variability and initial combination" for the independent
    # variable `time`: FMI 2.0 (2.2.7, causality "independent") says it "must be defined as
    # Real without a start attribute", so the FMUs are right and FMI Library's check is wrong
    # (FMI Library's issue 21, fixed there in 2024, after the copy libcosimpy 0.0.6 ships).
    # Only FATAL would silence it, and real errors with it.
    log_output_level(CosimLogLevel.WARNING)
    steps = int(round(stop / step))
    with one_cpu():
        # libcosim counts time in integer nanoseconds
        execution = CosimExecution.from_ssp_file(str(path), step_size=int(round(step * 1e9)))
        # a time series observer also records the values after initialization, as step 0
        observer = CosimObserver.create_time_series(buffer_size=steps + 1)
        execution.add_observer(observer)
        plant = execution.slave_index_from_instance_name("plant")
        theta = next(v.reference for v in execution.slave_variables(plant) if v.name.decode() == "theta")
        observer.start_time_series(plant, theta, CosimVariableType.REAL)
        execution.step(steps)  # the first step also initializes
        # libcosimpy trims as many samples as it finds step number 0 (its marker for an
        # empty slot), so step 0 comes on its own from a two-sample read, the rest after it
        _, first_step, first = observer.time_series_real_samples(plant, theta, from_step=0, sample_count=2)
        _, numbers, rest = observer.time_series_real_samples(plant, theta, from_step=1, sample_count=steps)
    if list(first_step) != [0] or list(numbers) != list(range(1, steps + 1)):
        raise RuntimeError(f"libcosim recorded steps {first_step} and {numbers[:3]}..{numbers[-1:]}")
    return np.concatenate([first, rest])


def run_ecos(path: Path = SSP, step: float = STEP, stop: float = 20.0) -> np.ndarray:
    from ecospy.EcosSimulation import EcosSimulation

    steps = int(round(stop / step))
    trace = np.empty(steps + 1)
    with EcosSimulation(step_size=step, ssp_path=str(path)) as simulation:
        # ecos applies a parameter set only when init names it
        simulation.init(parameter_set=parameter_set(path))
        trace[0] = simulation.get_real("plant::theta")
        for k in range(1, steps + 1):
            simulation.step(1)
            trace[k] = simulation.get_real("plant::theta")
        simulation.terminate()
    return trace


@contextmanager
def fmpy_initial_exchange():
    """fmpy's SSP runner (fmpy.ssp.simulation.simulate_ssp) with the one step it lacks.

    simulate_ssp sets every connector's value to 0.0 before it instantiates the FMUs, and
    its do_step pushes each input connector's value into the FMU before fmi2DoStep; the
    first exchange along the connections comes only after every FMU has taken its first
    step. So the controller's first step sees sigma = 0, which the controller refuses
    (sigma is declared in [1, 8]). The SSD cannot change this: fmpy reads a connector's
    name and kind only, and ignores the SSD's parameter bindings.

    Inside this context, the first do_step of a run first copies every connected output, as
    the initialized FMUs report it, to its input connector: the exchange at the start time
    that an SSP run has. `initial` maps each connected output's path to that value."""
    from fmpy.ssp import simulation

    original = simulation.do_step
    initial: dict[str, float] = {}
    exchanged: set[int] = set()

    def do_step(component, time, step_size):
        root = component
        while root.parent is not None:
            root = root.parent
        if id(root) not in exchanged:
            exchanged.add(id(root))
            for start, end in simulation.get_connections(root):
                end.value = initial[start.path] = simulation.get_value(start.parent, start.name)
        original(component, time, step_size)

    with mock.patch.object(simulation, "do_step", do_step):
        yield initial


def fmpy_parameter_set(path: Path = SSP):
    """The SSD's parameter bindings as the one parameter set simulate_ssp takes, which it
    applies before fmi2EnterInitializationMode: it reads the bindings but does not apply
    them itself. Its names are paths from the system ("plant.switching_law_code"), and
    the values are typed here because its setter compares a Boolean's value with 0.0."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    convert = {"Real": float, "Integer": int, "Boolean": lambda text: text.strip() in ("true", "1")}
    parameters = []
    for component in read_ssd(str(path)).system.elements:
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    value = convert[p.type](p.value)
                    parameters.append(Parameter(name=f"{component.name}.{p.name}", type=p.type, value=value))
    return ParameterSet(name=parameter_set(path), parameters=parameters)


def run_fmpy(path: Path = SSP, step: float = STEP, stop: float = 20.0) -> np.ndarray:
    """theta from fmpy's SSP runner, with the SSP's parameter set (fmpy_parameter_set) and
    fmpy_initial_exchange (without it the run is refused, see there). Its loop steps every
    FMU on the values of the previous exchange, then exchanges: Jacobi. Its row k holds the
    values after the step from t_k, so row k is theta(t_(k+1)); theta(t_0) is the initial
    exchange's."""
    from fmpy.ssp.simulation import simulate_ssp

    parameter_set = fmpy_parameter_set(path)
    with fmpy_initial_exchange() as initial:
        # the runner's own defaults are stop 1 s and step stop/100, whatever the SSD says
        rows = simulate_ssp(str(path), start_time=0.0, stop_time=stop, step_size=step, parameter_set=parameter_set)
    # its clock is a running sum of the step, which can fall short of stop by a rounding
    # error and take one step more
    steps = int(round(stop / step))
    if len(rows) < steps:
        raise RuntimeError(f"fmpy took {len(rows)} steps, not {steps}")
    return np.concatenate([[initial["plant.theta"]], rows["plant.theta"][:steps]])
