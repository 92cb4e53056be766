"""fmpy's container FMU of the two archives (fmpy.container_fmu), one of the importers the
tests run the loop in. The shipped dist/ClosedLoop.fmu is the project's own (the packager
builds it from the same models); fmpy's container binary needs glibc 2.34 and exists for the
platforms fmpy's wheel carries.

The container exposes the loop's signals as outputs and the controller's gains and the
plant's switching law as parameters; its defaults are the paper-with-observer scenario.
`build(path, fmi=3)` makes an FMI 3.0 container of the FMI 3.0 archives."""

from __future__ import annotations

import copy
import tempfile
import uuid
import zipfile
from pathlib import Path

import fmpy.container_fmu
from fmpy import read_model_description
from fmpy.container_fmu import Configuration, write_configuration
from fmpy.container_fmu.config import Component, Connection
from fmpy.model_description import (
    CoSimulation,
    DefaultExperiment,
    ModelDescription,
    ModelVariable,
    Unknown,
    write_model_description,
)

from smc_cosim import master
from smc_cosim.topology import COMPONENTS, CONNECTIONS
from smc_cosim.topology import FIXED_STEP as STEP

OUTPUTS = (
    ("plant", "theta"),
    ("plant", "omega"),
    ("plant", "sigma"),
    ("plant", "f"),
    ("controller", "u"),
    ("controller", "e"),
    ("controller", "s"),
    ("controller", "f_hat"),
)
PARAMETERS = (
    ("controller", "c"),
    ("controller", "k_f"),
    ("controller", "use_observer"),
    ("plant", "switching_law"),
    ("plant", "tau_D"),
)

# per FMI version of the components: the type the container's configuration names (the FMI 3
# way) for each declared type. The container sets an FMI 2.0 Enumeration with fmi2SetInteger,
# an FMI 3.0 one with fmi3SetInt64.
CONTAINER_TYPES = {
    2: {"Real": "Float64", "Integer": "Int32", "Enumeration": "Int32", "Boolean": "Boolean"},
    3: {"Float64": "Float64", "Int32": "Int32", "Enumeration": "Int64", "Boolean": "Boolean"},
}
# the container's own variable for a component's Enumeration: a plain integer of the width
# the container passes on, since the container has no type definitions of its own
OUTER_ENUMERATION = {2: "Integer", 3: "Int64"}
FLOATS = ("Real", "Float64")
# the folder of the container's Linux binary
BINARY_FOLDER = {2: "linux64", 3: "x86_64-linux"}


def _as_container_type(variable: ModelVariable, fmi: int) -> ModelVariable:
    renamed = copy.copy(variable)
    renamed.type = CONTAINER_TYPES[fmi][variable.type]
    return renamed


def build(path: Path, fmi: int = 2) -> Path:
    """Writes the container of the FMI `fmi`.0 archives, itself an FMI `fmi`.0 FMU."""
    components = {}
    for name, model in COMPONENTS.items():
        fmu = master.archive(model, fmi)
        components[name] = Component(name=name, filename=fmu, modelDescription=read_model_description(str(fmu)))
    variables = {
        name: {v.name: v for v in component.modelDescription.modelVariables}
        for name, component in components.items()
    }

    description = ModelDescription()
    description.fmiVersion = f"{fmi}.0"
    description.modelName = "ClosedLoop"
    description.description = (
        "SwitchedManipulator and SmcDoController coupled: the paper's closed loop "
        "(defaults: with observer, periodic switching tau_D = 2 s)"
    )
    token = "smc-fmu/ClosedLoop/1" if fmi == 2 else f"smc-fmu/ClosedLoop/1/fmi{fmi}"
    description.guid = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, token)) + "}"
    description.generationTool = "smc-fmu tests.fmpy.runners.container"
    # the container steps its components at this fixed step, whatever the master's step
    description.coSimulation = CoSimulation(modelIdentifier="container_fmu", fixedInternalStepSize=STEP)
    description.defaultExperiment = DefaultExperiment(startTime="0", stopTime="20", stepSize=str(STEP))
    units = {}
    for component in components.values():
        for unit in component.modelDescription.unitDefinitions:
            units.setdefault(unit.name, unit)
    description.unitDefinitions = list(units.values())

    mappings = {}
    for role, sources in (("output", OUTPUTS), ("parameter", PARAMETERS)):
        for component, name in sources:
            inner = variables[component][name]
            outer = copy.copy(inner)
            outer.name = f"{component}.{name}"
            outer.causality = role
            if inner.type == "Enumeration":
                outer.type = OUTER_ENUMERATION[fmi]
            if role == "output":
                outer.variability = "continuous" if outer.type in FLOATS else "discrete"
                outer.initial = "calculated"
                outer.start = None
            else:
                outer.variability = "fixed"
                outer.initial = "exact"
            outer.declaredType = None
            description.modelVariables.append(outer)
            mappings[outer] = [(components[component], inner)]
    for variable in description.modelVariables:
        if variable.causality == "output":
            unknown = Unknown(variable=variable, dependencies=[])
            description.outputs.append(unknown)
            description.initialUnknowns.append(Unknown(variable=variable))

    connections = [
        Connection(
            startElement=components[source],
            startConnectors=[_as_container_type(variables[source][output], fmi)],
            endElement=components[target],
            endConnectors=[_as_container_type(variables[target][input_], fmi)],
        )
        for source, output, target, input_ in CONNECTIONS
    ]
    configuration = Configuration(
        parallelDoStep=False,
        modelDescription=description,
        components=list(components.values()),
        connections=connections,
        variableMappings=mappings,
    )
    # the container binary reserves value reference 0 (time) and maps n to its n-th variable
    for index, variable in enumerate(description.modelVariables, start=1):
        variable.valueReference = index
    if fmi == 3:
        # FMI 3.0 requires the independent variable that FMI 2.0 may leave out
        time = ModelVariable(name="time", valueReference=0, type="Float64", causality="independent",
                             variability="continuous", unit="s", description="Simulation time")
        description.modelVariables.insert(0, time)
    _write_archive(configuration, path, BINARY_FOLDER[fmi])
    return path


def _write_archive(configuration: Configuration, path: Path, binary_folder: str) -> None:
    """The archive fmpy's container builder would write, for Linux only (the components
    have no other binaries) and without its stray partial zip."""
    container_binary = Path(fmpy.container_fmu.__file__).parent / "binaries" / "x86_64-linux" / "container_fmu.so"
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        work = Path(work)
        write_model_description(configuration.modelDescription, work / "modelDescription.xml")
        write_configuration(configuration, work / "container.json")
        with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
            archive.write(work / "modelDescription.xml", "modelDescription.xml")
            archive.write(work / "container.json", "resources/container.json")
            archive.write(container_binary, f"binaries/{binary_folder}/container_fmu.so")
            for component in configuration.components:
                with zipfile.ZipFile(component.filename) as inner:
                    for entry in inner.infolist():
                        folder = f"resources/{Path(component.filename).stem}/"
                        archive.writestr(folder + entry.filename, inner.read(entry))


