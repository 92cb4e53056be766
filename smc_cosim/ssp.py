"""dist/ClosedLoop.ssp: an SSP 1.0 system with the two FMUs and their connections, and
runners for the engines that read it: libcosim (libcosimpy), ecos (ecospy) and fmpy's own
SSP runner (OMSimulator's runners are in smc_cosim/omsimulator.py).

Each runner returns theta at every communication point t_k = k h, from 0 to stop. The
defaults are the paper-with-observer scenario (the FMUs' own start values).

Start values that differ from the FMUs' travel inside the SSP as one parameter set per
component (resources/<component>.ssv, set name PARAMETER_SET), which is how a libcosim
user sets them from the SSP file alone: libcosim applies each component's first parameter
binding, ecos the set named at init. libcosim ignores Enumeration variables, so the plant's
switching law goes there as the Integer parameter switching_law_code (1 periodic, 2
random, 3 external; 0 leaves the Enumeration switching_law in charge)."""

from __future__ import annotations

import argparse
import os
import zipfile
from contextlib import contextmanager
from pathlib import Path
from unittest import mock

import numpy as np
from fmpy import read_model_description

from . import topology
from .locations import DIST, ROOT, archive

SSP = DIST / "ClosedLoop.ssp"
# the communication step of the SSD's fixed-step master (OMSimulator's annotation)
STEP = topology.FIXED_STEP
CONNECTIONS = topology.CONNECTIONS
COMPONENTS = {name: archive(model) for name, model in topology.COMPONENTS.items()}
# the name of every component's parameter set, the name an ecos user passes to init()
PARAMETER_SET = "initialValues"
# the plant's default parameter set: the switching-law knob for tools without Enumerations,
# at its FMU default, so that a user sees it and only has to change the number
DEFAULT_PARAMETERS = {"plant": {"switching_law_code": 0}}
SWITCHING_LAW_CODES = {"periodic": 1, "random": 2, "external": 3}

# OMSimulator reads its settings from its own vendor annotation; this namespace and the
# element names below are what OMSimulator 3.0 writes when its API exports an SSP
OMS_NAMESPACE = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
SSV_TYPES = {"Real": "Real", "Integer": "Integer", "Boolean": "Boolean"}


def _oms_annotation(content: str, indent: str) -> str:
    return (
        f"{indent}<ssd:Annotations>\n"
        f'{indent} <ssc:Annotation type="org.openmodelica">\n'
        f"{indent}  <oms:Annotations>\n"
        f"{indent}   {content}\n"
        f"{indent}  </oms:Annotations>\n"
        f"{indent} </ssc:Annotation>\n"
        f"{indent}</ssd:Annotations>\n"
    )


def system_structure(parameters: dict[str, dict] | None = None, step: float = STEP) -> str:
    """The SSD; `parameters` names, per component, the start values its parameter set holds
    (each component with any gets a binding to resources/<component>.ssv)."""
    parameters = DEFAULT_PARAMETERS if parameters is None else parameters
    connectors = {name: [] for name in COMPONENTS}
    for source, output, target, input_ in CONNECTIONS:
        connectors[source].append((output, "output"))
        connectors[target].append((input_, "input"))
    elements = []
    for name, fmu in COMPONENTS.items():
        # each connector's type is its variable's, as the component's description declares it
        types = {v.name: v.type for v in read_model_description(str(fmu), validate=False).modelVariables}
        lines = [
            f'      <ssd:Connector name="{variable}" kind="{kind}"><ssc:{types[variable]}/></ssd:Connector>'
            for variable, kind in connectors[name]
        ]
        bindings = ""
        if parameters.get(name):
            bindings = (
                "     <ssd:ParameterBindings>\n"
                f'      <ssd:ParameterBinding source="resources/{name}.ssv"/>\n'
                "     </ssd:ParameterBindings>\n"
            )
        elements.append(
            f'    <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" '
            f'source="resources/{fmu.name}">\n'
            "     <ssd:Connectors>\n" + "\n".join(lines) + "\n     </ssd:Connectors>\n"
            + bindings
            + "    </ssd:Component>"
        )
    connections = [
        f'    <ssd:Connection startElement="{s}" startConnector="{o}" endElement="{t}" endConnector="{i}"/>'
        for s, o, t, i in CONNECTIONS
    ]
    # OMSimulator: without a master in the system's annotation it cannot create the system
    # ("[NewSystem] internal error"); oms-ma is its fixed-step master, which exchanges the
    # values at each communication point in dependency order (Gauss-Seidel for this loop)
    master = _oms_annotation(
        f'<oms:SimulationInformation><oms:FixedStepMaster description="oms-ma" stepSize="{step!r}"/>'
        "</oms:SimulationInformation>",
        "  ",
    )
    # OMSimulator warns "Wrong/deprecated content detected" for a DefaultExperiment without
    # its annotation, and reads a missing attribute there as empty or 0 (no result file), so
    # all three are given: its own default result file and buffer, and loggingInterval 0,
    # which writes every communication point (an interval equal to the step would drop
    # points, its clock being a running sum of the step)
    results = _oms_annotation(
        '<oms:SimulationInformation resultFile="ClosedLoop_res.mat" loggingInterval="0" bufferSize="10"/>', "  "
    )
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<ssd:SystemStructureDescription version="1.0" name="ClosedLoop"\n'
        '  xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"\n'
        '  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"\n'
        f'  xmlns:oms="{OMS_NAMESPACE}">\n'
        ' <ssd:System name="ClosedLoop" description="SwitchedManipulator and SmcDoController in closed loop">\n'
        "  <ssd:Elements>\n" + "\n".join(elements) + "\n  </ssd:Elements>\n"
        "  <ssd:Connections>\n" + "\n".join(connections) + "\n  </ssd:Connections>\n"
        + master
        + " </ssd:System>\n"
        ' <ssd:DefaultExperiment startTime="0" stopTime="20">\n'
        + results
        + " </ssd:DefaultExperiment>\n"
        "</ssd:SystemStructureDescription>\n"
    )


def parameter_values(component: str, values: dict) -> str:
    """The .ssv for one component, each value typed as the FMU declares the variable."""
    description = read_model_description(str(COMPONENTS[component]), validate=False)
    variables = {v.name: v for v in description.modelVariables}
    lines = []
    for name, value in values.items():
        variable = variables.get(name)
        if variable is None or variable.causality not in ("parameter", "input"):
            raise KeyError(f"{component} has no parameter or input {name!r}")
        if variable.type not in SSV_TYPES:
            # libcosim cannot read an ssv:Enumeration (it aborts on it)
            hint = " (use switching_law_code)" if name == "switching_law" else ""
            raise TypeError(f"{component}.{name} is an {variable.type}; SSP engines here read no such value{hint}")
        if variable.type == "Boolean":
            text = "true" if value else "false"
        elif variable.type == "Integer":
            text = str(int(value))
        else:
            text = repr(float(value))
        lines.append(
            f'  <ssv:Parameter name="{name}"><ssv:{SSV_TYPES[variable.type]} value="{text}"/></ssv:Parameter>'
        )
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<ssv:ParameterSet version="1.0" name="{PARAMETER_SET}"\n'
        '  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">\n'
        " <ssv:Parameters>\n" + "\n".join(lines) + "\n </ssv:Parameters>\n"
        "</ssv:ParameterSet>\n"
    )


def build(path: Path = SSP, parameters: dict[str, dict] | None = None) -> Path:
    """Writes the SSP; `parameters` replaces DEFAULT_PARAMETERS, e.g.
    {"plant": {"switching_law_code": 2}} for the random switching law."""
    parameters = DEFAULT_PARAMETERS if parameters is None else parameters
    unknown = set(parameters) - set(COMPONENTS)
    if unknown:
        raise KeyError(f"no component {', '.join(sorted(unknown))}; the components are {', '.join(COMPONENTS)}")
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("SystemStructure.ssd", system_structure(parameters))
        for name, values in parameters.items():
            if values:
                archive.writestr(f"resources/{name}.ssv", parameter_values(name, values))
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
        simulation.init(parameter_set=PARAMETER_SET)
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
    return ParameterSet(name=PARAMETER_SET, parameters=parameters)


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


if __name__ == "__main__":
    parser = argparse.ArgumentParser(prog="python -m smc_cosim.ssp", description="Writes the SSP.")
    parser.add_argument("output", nargs="?", type=Path, default=SSP, help=f"default {SSP.relative_to(ROOT)}")
    parser.add_argument(
        "--switching-law", choices=SWITCHING_LAW_CODES,
        help="the plant's law, as switching_law_code in resources/plant.ssv (default: the FMU's)",
    )
    arguments = parser.parse_args()
    chosen = None
    if arguments.switching_law:
        chosen = {"plant": {"switching_law_code": SWITCHING_LAW_CODES[arguments.switching_law]}}
    print(f"wrote {build(arguments.output, chosen)}")
