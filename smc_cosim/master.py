"""A co-simulation master for the plant and controller archives, on fmpy, for FMI 2.0 and FMI
3.0 co-simulation alike: fmpy's FMU2Slave or FMU3Slave loads, instantiates and initializes
each archive, and the loop calls the loaded C functions directly with arguments converted once
(see `_Exchange`), which cuts the master's own Python cost per step several-fold against
fmpy's per-call wrappers. What differs between the two standards is behind `Fmi2` and `Fmi3`;
each archive's own description says which one it speaks.

Per communication point t_k = t0 + k h, with the default Gauss-Seidel coupling: read the
plant's outputs, set the controller's inputs, read u (direct feedthrough), set the plant's
input, read again the plant's outputs that depend on it (the physical plant's f), then
doStep both over [t_k, t_k + h].

The Jacobi coupling reads every output before it sets any input, so the u read at t_k was
computed from the measurements of t_(k-1): this is how libcosim and ecos move values along
the SSP's connections, and the master can reproduce it for comparisons.
"""

from __future__ import annotations

import shutil
import time as clock
from collections.abc import Callable
from ctypes import byref, c_double, c_int, c_size_t, c_void_p
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    defaultCallbacks,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2True,
    fmi2ValueReference,
    fmi2Warning,
)
from fmpy.fmi3 import FMU3Slave, fmi3Boolean, fmi3Float64, fmi3True, fmi3Warning

from .locations import DIST, FMI_VERSIONS, ROOT, archive
from .topology import COMPONENTS, CONNECTIONS

__all__ = ["DIST", "FMI_VERSIONS", "ROOT", "archive", "run", "Result", "RunRefused", "Slave"]

COUPLINGS = ("gauss-seidel", "jacobi")

# what a slave's log lines go to, if anything: (category, message)
Logger = Callable[[str, str], None]

# the loop checks statuses against one threshold for both standards
assert fmi2Warning == fmi3Warning
WARNING = fmi2Warning


class RunRefused(ValueError):
    """Settings the archives accept one by one but cannot run together."""


class Fmi2:
    """FMI 2.0 co-simulation: fmi2SetupExperiment before initialization, Real and Integer."""

    version = 2
    slave_class = FMU2Slave
    prefix = "fmi2"
    # declared type -> (the name fmpy's accessors and the C functions carry, the Python type,
    # the C type as numpy's, for the loop's buffers)
    accessors = {
        "Real": ("Real", float, np.float64),
        "Integer": ("Integer", int, np.int32),
        "Enumeration": ("Integer", int, np.int32),
        "Boolean": ("Boolean", bool, np.int32),
    }
    # fmi2GetReal(c, vr, nvr, value) passes no count of values
    counts_values = False

    @staticmethod
    def instantiate(fmu: FMU2Slave, logger: Logger | None) -> None:
        if logger is None:
            fmu.instantiate()
            return

        def log(environment, instance, status, category, message):
            logger(category.decode(), message.decode())

        # fmpy's memory functions, the caller's logger; the structure keeps the callback alive
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = defaultCallbacks.allocateMemory
        callbacks.freeMemory = defaultCallbacks.freeMemory
        fmu.instantiate(callbacks=callbacks, loggingOn=True)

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
        return lambda t: function(c_double(t), h, no_prior_state)

    @staticmethod
    def plain_stepper(slave: Slave, step: float) -> Callable[[float], int]:
        def do_step(t: float) -> int:
            # fmpy raises on a failed step itself
            slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            return 0

        return do_step


class Fmi3:
    """FMI 3.0 co-simulation: start and stop go with fmi3EnterInitializationMode, Float64 and
    Int32, Enumerations as Int64, and fmi3DoStep reports back through four flags."""

    version = 3
    slave_class = FMU3Slave
    prefix = "fmi3"
    accessors = {
        "Float64": ("Float64", float, np.float64),
        "Int32": ("Int32", int, np.int32),
        "Enumeration": ("Int64", int, np.int64),
        "Boolean": ("Boolean", bool, np.bool_),
    }
    # fmi3GetFloat64(instance, vr, nvr, values, nValues): arrays make the two counts differ
    counts_values = True

    @staticmethod
    def instantiate(fmu: FMU3Slave, logger: Logger | None) -> None:
        if logger is None:
            fmu.instantiate()
            return

        def log(environment, status, category, message):
            logger(category.decode(), message.decode())

        fmu.instantiate(loggingOn=True, logMessage=log)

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

        def do_step(t: float) -> int:
            status = function(c_double(t), *arguments)
            # a step that succeeds can still ask to end the run; a failed one is reported as such
            if status <= WARNING and terminate_simulation.value:
                raise RuntimeError(f"{slave.name} asked to end the simulation in the step from t = {t}")
            return status

        return do_step

    @staticmethod
    def plain_stepper(slave: Slave, step: float) -> Callable[[float], int]:
        def do_step(t: float) -> int:
            # fmpy raises on a failed step itself
            _, terminate_simulation, _, _ = slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            if terminate_simulation:
                raise RuntimeError(f"{slave.name} asked to end the simulation in the step from t = {t}")
            return 0

        return do_step


STANDARDS = {standard.version: standard for standard in (Fmi2, Fmi3)}


class Slave:
    """One FMU instance with its variables addressable by name, in the standard its archive
    declares."""

    def __init__(self, path: Path, instance_name: str, logger: Logger | None = None):
        """`path` is an archive, extracted for this instance and removed when it is freed, or
        the directory of an archive already extracted, which stays (instances of one archive
        in one process can share it). `logger` receives the instance's log lines, with logging
        on for the categories that are on by default; `fmu.setDebugLogging` chooses others."""
        if not (path.is_file() or path.is_dir()):
            raise FileNotFoundError(f"{path} is missing: build the archives with scripts/main.sh")
        self.name = instance_name
        self.path = path
        self.logger = logger
        self.description = read_model_description(str(path))
        self.standard = STANDARDS.get(self.description.fmiMajorVersion)
        if self.standard is None:
            raise ValueError(f"{path} is FMI {self.description.fmiVersion}; the master runs FMI 2.0 and 3.0")
        self.extracted = path.is_file()
        self.directory = extract(str(path)) if self.extracted else str(path)
        self.variables = {v.name: v for v in self.description.modelVariables}
        try:
            self.fmu = self.standard.slave_class(
                guid=self.description.guid,
                unzipDirectory=self.directory,
                modelIdentifier=self.description.coSimulation.modelIdentifier,
                instanceName=instance_name,
            )
            self.standard.instantiate(self.fmu, logger)
        except BaseException:
            # nothing of a refused instance stays behind: not its library, not its files
            if hasattr(self, "fmu"):
                self.fmu.freeLibrary()
            self._remove_extraction()
            raise
        self.initialized = False

    def initialize(self, start: float, stop: float, values: dict, grouped: bool = False) -> None:
        """Sets `values` by name and initializes the instance for a run from `start` to
        `stop`. The values go in one setter call each, or `grouped` in one per type (see
        `set_values`)."""

        def set_values():
            if grouped:
                self.set_values(values)
            else:
                for name, value in values.items():
                    self.set(name, value)

        self.standard.initialize(self.fmu, start, stop, set_values)
        self.initialized = True

    def reset(self) -> None:
        """Back to the state after instantiation (fmi2Reset, fmi3Reset), so that `initialize`
        runs the instance again with new values, fixed parameters too."""
        self.fmu.reset()
        self.initialized = False

    def renew(self) -> None:
        """A new instance of the same library in place of this one, with the same logger: the
        way on after a failed call, since an instance in state Error takes little but its
        freeing."""
        getattr(self.fmu, f"{self.standard.prefix}FreeInstance")(self.fmu.component)
        self.initialized = False
        self.standard.instantiate(self.fmu, self.logger)

    def do_step(self, t: float, step: float) -> None:
        """One step from `t` through fmpy, which raises on a failed one."""
        self.standard.plain_stepper(self, step)(t)

    def names(self, causality: str) -> list[str]:
        return [v.name for v in self.description.modelVariables if v.causality == causality]

    def vr(self, name: str) -> int:
        return self.variable(name).valueReference

    def variable(self, name: str):
        variable = self.variables.get(name)
        if variable is None:
            known = ", ".join(sorted(self.variables))
            raise KeyError(f"{self.description.modelName} has no variable {name!r}; it has {known}")
        return variable

    def accessor(self, name: str) -> tuple[str, type, type]:
        """The suffix of the getter and setter of `name`, the Python type of its values and
        their C type, as numpy's."""
        return self._accessor(self.variable(name))

    def _accessor(self, variable) -> tuple[str, type, type]:
        accessor = self.standard.accessors.get(variable.type)
        if accessor is None:
            raise TypeError(f"{variable.name} has type {variable.type}")
        return accessor

    def c_function_name(self, verb: str, name: str) -> str:
        """The C function that gets (verb "Get") or sets ("Set") variables of `name`'s type."""
        return f"{self.standard.prefix}{verb}{self.accessor(name)[0]}"

    def get(self, name: str):
        suffix, convert, _ = self.accessor(name)
        return convert(getattr(self.fmu, "get" + suffix)([self.vr(name)])[0])

    def get_readable(self, name: str):
        """The value of `name`, an Enumeration's as its item's name."""
        value = self.get(name)
        variable = self.variable(name)
        if variable.type == "Enumeration":
            items = {int(item.value): item.name for item in variable.declaredType.items}
            return items.get(value, value)
        return value

    def set(self, name: str, value) -> None:
        """Sets a variable by name; enumerations also take their item names."""
        suffix, reference, converted = self._setting(name, value)
        getattr(self.fmu, "set" + suffix)([reference], [converted])

    def set_values(self, values: dict) -> None:
        """Sets every variable of `values` by name, as `set` does, in one setter call per
        type in the order each type first comes: fewer calls for a caller that sets many
        values in every run."""
        calls: dict[str, tuple[list[int], list]] = {}
        for name, value in values.items():
            suffix, reference, converted = self._setting(name, value)
            references, values_of_type = calls.setdefault(suffix, ([], []))
            references.append(reference)
            values_of_type.append(converted)
        for suffix, (references, values_of_type) in calls.items():
            getattr(self.fmu, "set" + suffix)(references, values_of_type)

    def get_values(self, names: list[str]) -> list:
        """The values of `names`, as `get` gives each, in one getter call per type."""
        calls: dict[str, tuple[type, list[int], list[int]]] = {}
        for position, name in enumerate(names):
            variable = self.variable(name)
            suffix, convert, _ = self._accessor(variable)
            _, positions, references = calls.setdefault(suffix, (convert, [], []))
            positions.append(position)
            references.append(variable.valueReference)
        values = [None] * len(names)
        for suffix, (convert, positions, references) in calls.items():
            for position, value in zip(positions, getattr(self.fmu, "get" + suffix)(references), strict=True):
                values[position] = convert(value)
        return values

    def _setting(self, name: str, value) -> tuple[str, int, object]:
        """The setter's suffix, the reference and the value as the setter takes it; an
        enumeration's item name becomes its number."""
        variable = self.variable(name)
        if variable.type == "Enumeration" and isinstance(value, str):
            items = {item.name: int(item.value) for item in variable.declaredType.items}
            if value not in items:
                raise ValueError(f"{name} = {value!r}: the items are {', '.join(items)}")
            value = items[value]
        suffix, convert, _ = self._accessor(variable)
        return suffix, variable.valueReference, convert(value)

    def free(self, terminate: bool = True) -> None:
        """Terminates only an initialized instance, so that a refused set-up is the error
        the caller sees; freeing an instance is allowed in every state. The instance, the
        library and the archive this instance extracted go whatever the termination says."""
        try:
            if terminate and self.initialized:
                self.fmu.terminate()
        finally:
            # fmpy's freeInstance unloads the library too: once, as another instance of the
            # same extraction may still hold it
            self.fmu.freeInstance()
            self._remove_extraction()

    def _remove_extraction(self) -> None:
        if self.extracted:
            shutil.rmtree(self.directory, ignore_errors=True)


@dataclass
class Result:
    """The recorded signals, one array each, sampled at the communication points: `time`,
    every output of every component under its own name (or `component.name` where two
    components share one), and `r` = theta + e."""

    signals: dict[str, np.ndarray]
    steps: int
    stop: float
    wall_seconds: float
    settings: dict = field(default_factory=dict)
    # each signal's unit, where its variable declares one
    units: dict[str, str] = field(default_factory=dict)
    # the signals of Integer, Enumeration and Boolean variables, held as floats in `signals`
    whole: set[str] = field(default_factory=set)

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
    plant_fmu: Path | None = None,
    fast: bool = True,
    logger: Logger | None = None,
) -> Result:
    """Runs the closed loop of smc_cosim.topology on the FMI `fmi`.0 archives (or on the
    archives given, both of one standard, FMI 2.0 or 3.0) and records every output at every
    communication point from start to stop. Any archives whose variables the topology's
    connections name can stand in for the plant and the controller.

    `fast` calls the loaded C functions with arguments converted once (see `_Exchange`);
    otherwise every call goes through fmpy's own accessors, which gives the same numbers bit
    for bit at several times the master's cost per step. `logger` receives every log line
    of both instances, as `Slave` says."""
    if coupling not in COUPLINGS:
        raise ValueError(f"coupling {coupling!r}: choose one of {', '.join(COUPLINGS)}")
    archives = {
        "plant": plant_fmu or archive(COMPONENTS["plant"], fmi),
        "controller": controller_fmu or archive(COMPONENTS["controller"], fmi),
    }
    values = {"plant": plant_values or {}, "controller": controller_values or {}}
    steps = int(round((stop - start) / step))
    if steps <= 0 or abs(start + steps * step - stop) > 1e-9 * max(1.0, abs(stop)):
        raise ValueError(f"the run from {start} to {stop} is not a whole number of steps of {step}")
    slaves: dict[str, Slave] = {}
    try:
        for name in COMPONENTS:
            slaves[name] = Slave(archives[name], name, logger)
        versions = {name: slave.description.fmiVersion for name, slave in slaves.items()}
        if len(set(versions.values())) > 1:
            raise ValueError("the archives must speak one FMI version: "
                             + ", ".join(f"{name} is FMI {version}" for name, version in versions.items()))
        for name, slave in slaves.items():
            slave.initialize(start, stop, values[name])
        _check_mode_counts(slaves)
        # every parameter in force, whether set here or left at the archive's start value
        effective = {
            name: {p: slave.get_readable(p) for p in slave.names("parameter")} for name, slave in slaves.items()
        }
        exchange = _Exchange(slaves, fast)
        units, whole = exchange.annotations()
        began = clock.perf_counter()
        recorded = exchange.loop(start, step, steps, coupling == "jacobi")
        wall = clock.perf_counter() - began
    except BaseException:
        # an instance whose call failed is in state Error, where terminating is illegal:
        # free every one without it, so that the failure is the error the caller sees
        for slave in slaves.values():
            slave.free(terminate=False)
        raise
    # every instance is freed, even after another's termination fails; the first failure tells
    failures = []
    for slave in slaves.values():
        try:
            slave.free()
        except Exception as failure:
            failures.append(failure)
    if failures:
        raise failures[0]
    signals = {"time": start + np.arange(steps + 1) * step, **recorded}
    units["time"] = "s"
    if "r" not in signals and {"theta", "e"} <= signals.keys():
        signals["r"] = signals["theta"] + signals["e"]
        if "theta" in units:
            units["r"] = units["theta"]
    settings = {
        "plant": values["plant"],
        "controller": values["controller"],
        "step": step,
        "stop": stop,
        "coupling": coupling,
        "fmi_version": slaves["plant"].description.fmiVersion,
        "archives": {name: str(path) for name, path in archives.items()},
        "effective": effective,
    }
    return Result(signals, steps, stop, wall, settings, units, whole)


@dataclass
class _Outputs:
    """The outputs of one type of one slave: one getter call writes them all into `values`."""

    slave: Slave
    names: list[str]
    values: np.ndarray

    def index(self, name: str) -> int:
        return self.names.index(name)


class _Exchange:
    """The loop's FMI calls, built once from the topology, in one of two forms.

    The fast form calls the C functions directly. fmpy's getReal and friends allocate two
    ctypes arrays and a list per call, and the prototypes behind them convert every argument
    again; at 6 calls per step that was most of the master's own cost. Here each call is a
    ``functools.partial`` of the same C function of the same loaded library, taken as a
    function object of its own (``dll[name]`` is a new one, so fmpy's keep their
    prototypes), with arguments that are already C values: a component pointer, value
    references, a size and a pointer into a buffer. Each getter writes one slave's outputs of
    one type into a buffer of their own; each setter reads the run of a buffer that its
    connections' outputs occupy.

    The plain form makes the same calls through fmpy's accessors, with lists."""

    def __init__(self, slaves: dict[str, Slave], fast: bool):
        self.slaves = slaves
        self.fast = fast
        self.outputs: dict[tuple[str, str], _Outputs] = {}
        for component, slave in slaves.items():
            by_type: dict[str, list[str]] = {}
            for name in slave.names("output"):
                by_type.setdefault(slave.accessor(name)[0], []).append(name)
            for suffix, names in by_type.items():
                dtype = slave.accessor(names[0])[2]
                self.outputs[component, suffix] = _Outputs(slave, names, np.zeros(len(names), dtype=dtype))

    def getter(self, outputs: _Outputs) -> tuple[str, Callable[[], int]]:
        slave = outputs.slave
        if self.fast:
            return _c_call(slave, "Get", outputs.names, c_void_p(outputs.values.ctypes.data))
        get = getattr(slave.fmu, "get" + slave.accessor(outputs.names[0])[0])
        references = [slave.vr(name) for name in outputs.names]

        def call() -> int:
            outputs.values[:] = get(references)
            return 0

        return f"{slave.standard.prefix}Get{slave.accessor(outputs.names[0])[0]}", call

    def setter(self, source: _Outputs, first: int, target: Slave, inputs: list[str]) -> tuple[str, Callable[[], int]]:
        """Sets `inputs` of `target` from source.values[first:first + len(inputs)]."""
        values = source.values
        if self.fast:
            pointer = c_void_p(values.ctypes.data + first * values.itemsize)
            return _c_call(target, "Set", inputs, pointer)
        suffix, convert, _ = target.accessor(inputs[0])
        set_ = getattr(target.fmu, "set" + suffix)
        references = [target.vr(name) for name in inputs]
        last = first + len(inputs)

        def call() -> int:
            set_(references, [convert(value) for value in values[first:last]])
            return 0

        return f"{target.standard.prefix}Set{suffix}", call

    def setters(self, connections) -> list[tuple[str, Callable[[], int]]]:
        """One setter per run of connections from consecutive outputs of one buffer to
        inputs of one type of one slave."""
        runs: list[tuple[_Outputs, int, Slave, list[str]]] = []
        for source, output, target, input_ in connections:
            slave, target_slave = self.slaves[source], self.slaves[target]
            suffix = slave.accessor(output)[0]
            if target_slave.accessor(input_)[0] != suffix:
                raise TypeError(f"{source}.{output} ({suffix}) cannot feed {target}.{input_} "
                                f"({target_slave.accessor(input_)[0]})")
            buffer = self.outputs[source, suffix]
            index = buffer.index(output)
            if runs and runs[-1][0] is buffer and runs[-1][2] is target_slave \
                    and runs[-1][1] + len(runs[-1][3]) == index:
                runs[-1][3].append(input_)
            else:
                runs.append((buffer, index, target_slave, [input_]))
        return [self.setter(*run) for run in runs]

    def calls(self, jacobi: bool) -> list[tuple[str, Callable[[], int]]]:
        """Gauss-Seidel: in the topology's order, each slave gets the inputs that slaves
        before it feed, then gives its outputs; the inputs fed from later slaves (u) are set
        last, before the steps. Jacobi: every output, then every input."""
        order = list(COMPONENTS)
        getters = {c: [self.getter(o) for (s, _), o in self.outputs.items() if s == c] for c in order}
        if jacobi:
            return [g for c in order for g in getters[c]] + self.setters(CONNECTIONS) + self.rereads(CONNECTIONS)
        calls = []
        for c in order:
            calls += self.setters([k for k in CONNECTIONS if k[2] == c and order.index(k[0]) < order.index(c)])
            calls += getters[c]
        feedback = [k for k in CONNECTIONS if order.index(k[0]) >= order.index(k[2])]
        return calls + self.setters(feedback) + self.rereads(feedback)

    def rereads(self, connections) -> list[tuple[str, Callable[[], int]]]:
        """The getters of the outputs that depend on inputs these connections set after the
        outputs were read (the physical plant's f depends on u), so that the record of a
        point holds the outputs of that point's inputs. A buffer whose connected outputs
        depend on them is not read again: the record keeps the values the connections
        carried (the Jacobi coupling's u of the previous measurements)."""
        fed: dict[str, set[str]] = {}
        for _, _, target, input_ in connections:
            fed.setdefault(target, set()).add(input_)
        sources = {(source, output) for source, output, _, _ in CONNECTIONS}
        calls = []
        for (component, _), buffer in self.outputs.items():
            inputs = fed.get(component, set())
            dependent = {
                unknown.variable.name
                for unknown in buffer.slave.description.outputs
                # no dependencies attribute: the output may depend on every input
                if unknown.dependencies is None or any(d.name in inputs for d in unknown.dependencies)
            } & set(buffer.names) if inputs else set()
            carried = {name for name in dependent if (component, name) in sources}
            if dependent and not carried:
                calls.append(self.getter(buffer))
        return calls

    def loop(self, start: float, step: float, steps: int, jacobi: bool) -> dict[str, np.ndarray]:
        calls = self.calls(jacobi)
        stepper = "stepper" if self.fast else "plain_stepper"
        do_steps = [
            (f"{slave.standard.prefix}DoStep", getattr(slave.standard, stepper)(slave, step))
            for slave in self.slaves.values()
        ]
        buffers = list(self.outputs.values())
        records = [np.empty((steps + 1, len(b.names)), dtype=b.values.dtype) for b in buffers]
        for k in range(steps + 1):
            for name, call in calls:
                status = call()
                if status > WARNING:
                    raise FMICallException(function=name, status=status)
            for buffer, record in zip(buffers, records, strict=True):
                record[k] = buffer.values
            if k < steps:
                t = start + k * step
                for name, do_step in do_steps:
                    status = do_step(t)
                    if status > WARNING:
                        raise FMICallException(function=name, status=status)
        return self.signals(buffers, records)

    def keys(self) -> list[tuple[str, _Outputs, str]]:
        """(key, buffer, name) of every output: its own name, or `component.name` where two
        components share it."""
        owners: dict[str, list[str]] = {}
        for (component, _), buffer in self.outputs.items():
            for name in buffer.names:
                owners.setdefault(name, []).append(component)
        return [(name if len(owners[name]) == 1 else f"{component}.{name}", buffer, name)
                for (component, _), buffer in self.outputs.items() for name in buffer.names]

    def signals(self, buffers: list[_Outputs], records: list[np.ndarray]) -> dict[str, np.ndarray]:
        """Each output's record under its key; integers and Booleans as floats, as a time
        series holds them."""
        columns = [column for record in records for column in record.T]
        return {key: column.astype(float) for (key, _, _), column in zip(self.keys(), columns, strict=True)}

    def annotations(self) -> tuple[dict[str, str], set[str]]:
        """The outputs' units by key, and the keys of the Integer, Enumeration and Boolean
        ones."""
        units, whole = {}, set()
        for key, buffer, name in self.keys():
            variable = buffer.slave.variable(name)
            unit = variable.unit or getattr(variable.declaredType, "unit", None)
            if unit:
                units[key] = unit
            if variable.type not in ("Real", "Float64", "Float32"):
                whole.add(key)
        return units, whole


def _check_mode_counts(slaves: dict[str, Slave]) -> None:
    """The controller needs the nominal model of every mode the plant can enter: refused
    before the run, as ClosedLoop.fmu refuses it, rather than at the first switch beyond."""
    counts = {name: slave.get("n_modes") for name, slave in slaves.items() if "n_modes" in slave.variables}
    if {"plant", "controller"} <= counts.keys() and counts["controller"] < counts["plant"]:
        raise RunRefused(f"controller.n_modes = {counts['controller']} is invalid: the plant has plant.n_modes = "
                         f"{counts['plant']} modes, and the controller needs the nominal a_i, b_i of each")


def _c_function(slave: Slave, name: str):
    """`name` of the slave's library bound to its instance, to be called with C values."""
    function = slave.fmu.dll[name]
    function.restype = c_int
    return partial(function, c_void_p(slave.fmu.component))


def _c_call(slave: Slave, verb: str, variables: list[str], values) -> tuple[str, Callable[[], int]]:
    name = slave.c_function_name(verb, variables[0])
    assert all(slave.c_function_name(verb, v) == name for v in variables), variables
    references = (fmi2ValueReference * len(variables))(*(slave.vr(v) for v in variables))
    count = c_size_t(len(variables))
    arguments = (references, count, values, count) if slave.standard.counts_values else (references, count, values)
    return name, partial(_c_function(slave, name), *arguments)
