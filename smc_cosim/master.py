"""A co-simulation master for the plant and controller archives, on fmpy, for FMI 2.0 and FMI
3.0 co-simulation alike: fmpy's FMU2Slave or FMU3Slave loads, instantiates and initializes
each archive, and the loop calls the loaded C functions directly with arguments converted once
(see `_Exchange`), which cuts the master's own Python cost per step several-fold against
fmpy's per-call wrappers. What differs between the two standards is behind `Fmi2` and `Fmi3`;
each archive's own description says which one it speaks.

Per communication point t_k = t0 + k h, with the default Gauss-Seidel coupling: read the
plant's outputs, set the controller's inputs, read u (direct feedthrough), set the plant's
input, then doStep both over [t_k, t_k + h].

The Jacobi coupling reads every output before it sets any input, so the u read at t_k was
computed from the measurements of t_(k-1): this is how libcosim and ecos move values along
the SSP's connections, and the master can reproduce it for comparisons.
"""

from __future__ import annotations

import shutil

import time as clock
from ctypes import byref, c_double, c_int, c_int32, c_size_t, c_void_p
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Callable

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2True, fmi2ValueReference, fmi2Warning
from fmpy.fmi3 import FMU3Slave, fmi3Boolean, fmi3Float64, fmi3True, fmi3Warning

ROOT = Path(__file__).resolve().parents[1]
DIST = ROOT / "dist"
FMI_VERSIONS = (2, 3)


def archive(model: str, fmi: int = 2) -> Path:
    """Where the packager writes `model`'s archive for FMI `fmi`.0."""
    if fmi not in FMI_VERSIONS:
        raise ValueError(f"FMI {fmi}: choose one of {', '.join(map(str, FMI_VERSIONS))}")
    return (DIST if fmi == 2 else DIST / f"fmi{fmi}") / f"{model}.fmu"


PLANT_FMU = archive("SwitchedManipulator")
CONTROLLER_FMU = archive("SmcDoController")

# what each communication point records, in this order
SIGNALS = ("time", "theta", "omega", "sigma", "f", "r", "u", "e", "e_dot", "s", "f_hat", "x_hat")
COUPLINGS = ("gauss-seidel", "jacobi")

# the loop checks statuses against one threshold for both standards
assert fmi2Warning == fmi3Warning
WARNING = fmi2Warning


class Fmi2:
    """FMI 2.0 co-simulation: fmi2SetupExperiment before initialization, Real and Integer."""

    version = 2
    slave_class = FMU2Slave
    prefix = "fmi2"
    # declared type -> (the name fmpy's accessors and the C functions carry, the Python type)
    accessors = {
        "Real": ("Real", float),
        "Integer": ("Integer", int),
        "Enumeration": ("Integer", int),
        "Boolean": ("Boolean", bool),
    }
    # fmi2GetReal(c, vr, nvr, value) passes no count of values
    counts_values = False

    @staticmethod
    def initialize(fmu: FMU2Slave, start: float, stop: float, set_values: Callable[[], None]) -> None:
        fmu.setupExperiment(startTime=start, stopTime=stop)
        set_values()
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()

    @staticmethod
    def stepper(slave: Slave, step: float) -> Callable[[c_double], int]:
        function = _c_function(slave, "fmi2DoStep")
        h, no_prior_state = c_double(step), c_int(fmi2True)
        return lambda t: function(t, h, no_prior_state)


class Fmi3:
    """FMI 3.0 co-simulation: start and stop go with fmi3EnterInitializationMode, Float64 and
    Int32, Enumerations as Int64, and fmi3DoStep reports back through four flags."""

    version = 3
    slave_class = FMU3Slave
    prefix = "fmi3"
    accessors = {
        "Float64": ("Float64", float),
        "Int32": ("Int32", int),
        "Enumeration": ("Int64", int),
        "Boolean": ("Boolean", bool),
    }
    # fmi3GetFloat64(instance, vr, nvr, values, nValues): arrays make the two counts differ
    counts_values = True

    @staticmethod
    def initialize(fmu: FMU3Slave, start: float, stop: float, set_values: Callable[[], None]) -> None:
        set_values()
        fmu.enterInitializationMode(startTime=start, stopTime=stop)
        fmu.exitInitializationMode()

    @staticmethod
    def stepper(slave: Slave, step: float) -> Callable[[c_double], int]:
        function = _c_function(slave, "fmi3DoStep")
        event_handling_needed, terminate_simulation, early_return = fmi3Boolean(), fmi3Boolean(), fmi3Boolean()
        last_successful_time = fmi3Float64()
        arguments = (
            c_double(step),
            fmi3True,  # noSetFMUStatePriorToCurrentPoint
            byref(event_handling_needed),
            byref(terminate_simulation),
            byref(early_return),
            byref(last_successful_time),
        )

        def do_step(t: c_double) -> int:
            status = function(t, *arguments)
            # a step that succeeds can still ask to end the run; a failed one is reported as such
            if status <= WARNING and terminate_simulation.value:
                raise RuntimeError(f"{slave.name} asked to end the simulation in the step from t = {t.value}")
            return status

        return do_step


STANDARDS = {standard.version: standard for standard in (Fmi2, Fmi3)}


class Slave:
    """One FMU instance with its variables addressable by name, in the standard its archive
    declares."""

    def __init__(self, path: Path, instance_name: str):
        if not path.is_file():
            raise FileNotFoundError(f"{path} is missing: run `cargo run --release -p fmu-package`")
        self.name = instance_name
        self.description = read_model_description(str(path))
        self.standard = STANDARDS.get(self.description.fmiMajorVersion)
        if self.standard is None:
            raise ValueError(f"{path} is FMI {self.description.fmiVersion}; the master runs FMI 2.0 and 3.0")
        self.directory = extract(str(path))
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.fmu = self.standard.slave_class(
            guid=self.description.guid,
            unzipDirectory=self.directory,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate()
        self.initialized = False

    def initialize(self, start: float, stop: float, values: dict) -> None:
        def set_values():
            for name, value in values.items():
                self.set(name, value)

        self.standard.initialize(self.fmu, start, stop, set_values)
        self.initialized = True

    def vr(self, name: str) -> int:
        return self.variable(name).valueReference

    def variable(self, name: str):
        variable = self.variables.get(name)
        if variable is None:
            known = ", ".join(sorted(self.variables))
            raise KeyError(f"{self.description.modelName} has no variable {name!r}; it has {known}")
        return variable

    def accessor(self, name: str) -> tuple[str, type]:
        """The suffix of the getter and setter of `name`, and the Python type of its values."""
        kind = self.variable(name).type
        if kind not in self.standard.accessors:
            raise TypeError(f"{name} has type {kind}")
        return self.standard.accessors[kind]

    def c_function_name(self, verb: str, name: str) -> str:
        """The C function that gets (verb "Get") or sets ("Set") variables of `name`'s type."""
        return f"{self.standard.prefix}{verb}{self.accessor(name)[0]}"

    def get(self, name: str):
        suffix, convert = self.accessor(name)
        return convert(getattr(self.fmu, "get" + suffix)([self.vr(name)])[0])

    def set(self, name: str, value) -> None:
        """Sets a variable by name; enumerations also take their item names."""
        variable = self.variable(name)
        if variable.type == "Enumeration" and isinstance(value, str):
            items = {item.name: int(item.value) for item in variable.declaredType.items}
            if value not in items:
                raise ValueError(f"{name} = {value!r}: the items are {', '.join(items)}")
            value = items[value]
        suffix, convert = self.accessor(name)
        getattr(self.fmu, "set" + suffix)([variable.valueReference], [convert(value)])

    def free(self, terminate: bool = True) -> None:
        """Terminates only an initialized instance, so that a refused set-up is the error
        the caller sees; freeing an instance is allowed in every state. The extracted
        archive goes with it."""
        if terminate and self.initialized:
            self.fmu.terminate()
        self.fmu.freeInstance()
        self.fmu.freeLibrary()
        shutil.rmtree(self.directory, ignore_errors=True)


@dataclass
class Result:
    """The recorded signals, one array each, sampled at the communication points."""

    signals: dict[str, np.ndarray]
    steps: int
    stop: float
    wall_seconds: float
    settings: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.signals[name]


def run(
    plant_values: dict | None = None,
    controller_values: dict | None = None,
    step: float = 1e-3,
    stop: float = 20.0,
    start: float = 0.0,
    coupling: str = "gauss-seidel",
    controller_fmu: Path | None = None,
    fmi: int = 2,
) -> Result:
    """Runs the closed loop on the FMI `fmi`.0 archives and records every communication point
    from start to stop; any controller archive with the same variable names, in either
    standard, can stand in for SmcDoController."""
    if coupling not in COUPLINGS:
        raise ValueError(f"coupling {coupling!r}: choose one of {', '.join(COUPLINGS)}")
    plant_fmu = archive("SwitchedManipulator", fmi)
    controller_fmu = controller_fmu or archive("SmcDoController", fmi)
    plant_values = plant_values or {}
    controller_values = controller_values or {}
    steps = int(round((stop - start) / step))
    if steps <= 0 or abs(start + steps * step - stop) > 1e-9 * max(1.0, abs(stop)):
        raise ValueError(f"the run from {start} to {stop} is not a whole number of steps of {step}")
    plant = Slave(plant_fmu, "plant")
    controller = Slave(controller_fmu, "controller")
    try:
        plant.initialize(start, stop, plant_values)
        controller.initialize(start, stop, controller_values)
        # the gains in force, whether set here or left at the FMU's start values
        effective = {name: controller.get(name) for name in ("c", "k_f", "use_observer")}
        began = clock.perf_counter()
        record = _loop(plant, controller, start, step, steps, coupling == "jacobi")
        wall = clock.perf_counter() - began
    except BaseException:
        # an instance whose call failed is in state Error, where terminating is illegal:
        # free both without it, so that the failure is the error the caller sees
        plant.free(terminate=False)
        controller.free(terminate=False)
        raise
    plant.free()
    controller.free()
    settings = {
        "plant": plant_values,
        "controller": controller_values,
        "step": step,
        "stop": stop,
        "coupling": coupling,
        "fmi_version": plant.description.fmiVersion,
        "controller_gains": effective,
    }
    return Result(dict(zip(SIGNALS, record.T)), steps, stop, wall, settings)


# the values that cross the connections each step, in one buffer that the FMUs read and write
# in place: a getter writes a run of it, the setter downstream reads the start of that run
EXCHANGED = ("theta", "omega", "f", "u", "e", "e_dot", "s", "f_hat", "x_hat")


class _Exchange:
    """The loop's FMI calls with their arguments converted to C values once.

    fmpy's getReal and friends allocate two ctypes arrays and a list per call, and the
    prototypes behind them convert every argument again; at 8 calls per step that was most of
    the master's own cost. Here each call is a ``functools.partial`` of the same C function of
    the same loaded library, taken as a function object of its own (``dll[name]`` is a new
    one, so fmpy's keep their prototypes), with arguments that are already C values: a
    component pointer, value references, a size and a pointer into the exchange buffer."""

    def __init__(self):
        self.reals = np.zeros(len(EXCHANGED))
        # fmi2Integer and fmi3Int32 alike
        self.mode = (c_int32 * 1)()

    def real(self, slave: Slave, verb: str, variables: tuple[str, ...]):
        """Gets or sets `variables`, which sit in this order in the buffer."""
        first = EXCHANGED.index(variables[0])
        assert EXCHANGED[first:first + len(variables)] == variables
        pointer = c_void_p(self.reals.ctypes.data + first * self.reals.itemsize)
        return _call(slave, verb, variables, pointer)

    def sigma(self, slave: Slave, verb: str):
        return _call(slave, verb, ("sigma",), self.mode)


def _c_function(slave: Slave, name: str):
    """`name` of the slave's library bound to its instance, to be called with C values."""
    function = slave.fmu.dll[name]
    function.restype = c_int
    return partial(function, c_void_p(slave.fmu.component))


def _call(slave: Slave, verb: str, variables: tuple[str, ...], values):
    name = slave.c_function_name(verb, variables[0])
    assert all(slave.c_function_name(verb, v) == name for v in variables), variables
    references = (fmi2ValueReference * len(variables))(*(slave.vr(v) for v in variables))
    count = c_size_t(len(variables))
    arguments = (references, count, values, count) if slave.standard.counts_values else (references, count, values)
    return name, partial(_c_function(slave, name), *arguments)


def _loop(plant: Slave, controller: Slave, start: float, step: float, steps: int, jacobi: bool) -> np.ndarray:
    exchange = _Exchange()
    get_measured = exchange.real(plant, "Get", ("theta", "omega", "f"))
    get_mode = exchange.sigma(plant, "Get")
    set_measured = exchange.real(controller, "Set", ("theta", "omega"))
    set_mode = exchange.sigma(controller, "Set")
    get_control = exchange.real(controller, "Get", ("u", "e", "e_dot", "s", "f_hat", "x_hat"))
    set_control = exchange.real(plant, "Set", ("u",))
    if jacobi:
        calls = (get_measured, get_mode, get_control, set_measured, set_mode, set_control)
    else:
        calls = (get_measured, get_mode, set_measured, set_mode, get_control, set_control)
    do_steps = [
        (f"{slave.standard.prefix}DoStep", slave.standard.stepper(slave, step)) for slave in (plant, controller)
    ]

    record = np.empty((steps + 1, len(EXCHANGED)))
    modes = np.empty(steps + 1, dtype=np.int32)
    exchanged, mode = exchange.reals, exchange.mode
    for k in range(steps + 1):
        for name, call in calls:
            status = call()
            if status > WARNING:
                raise FMICallException(function=name, status=status)
        record[k] = exchanged
        modes[k] = mode[0]
        if k < steps:
            t = c_double(start + k * step)
            for name, do_step in do_steps:
                status = do_step(t)
                if status > WARNING:
                    raise FMICallException(function=name, status=status)
    column = dict(zip(EXCHANGED, record.T))
    signals = {
        "time": start + np.arange(steps + 1) * step,
        "sigma": modes.astype(float),
        "r": column["theta"] + column["e"],
        **column,
    }
    return np.column_stack([signals[name] for name in SIGNALS])
