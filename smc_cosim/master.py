"""A co-simulation master for the plant and controller archives, on fmpy: FMU2Slave loads,
instantiates and initializes each archive, and the loop calls the loaded C functions directly
with arguments converted once (see `_Exchange`), which cuts the master's own Python cost per
step several-fold against FMU2Slave's per-call wrappers.

Per communication point t_k = t0 + k h, with the default Gauss-Seidel coupling: read the
plant's outputs, set the controller's inputs, read u (direct feedthrough), set the plant's
input, then doStep both over [t_k, t_k + h].

The Jacobi coupling reads every output before it sets any input, so the u read at t_k was
computed from the measurements of t_(k-1): this is how libcosim and ecos move values along
the SSP's connections, and the master can reproduce it for comparisons.
"""

from __future__ import annotations

import time as clock
from ctypes import c_double, c_int, c_size_t, c_void_p
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Integer, fmi2Real, fmi2True, fmi2ValueReference, fmi2Warning

ROOT = Path(__file__).resolve().parents[1]
PLANT_FMU = ROOT / "dist" / "SwitchedManipulator.fmu"
CONTROLLER_FMU = ROOT / "dist" / "SmcDoController.fmu"

# what each communication point records, in this order
SIGNALS = ("time", "theta", "omega", "sigma", "f", "r", "u", "e", "e_dot", "s", "f_hat", "x_hat")
COUPLINGS = ("gauss-seidel", "jacobi")


class Slave:
    """One FMU instance with its variables addressable by name."""

    def __init__(self, path: Path, instance_name: str):
        if not path.is_file():
            raise FileNotFoundError(f"{path} is missing: run `cargo run --release -p fmu-package`")
        self.description = read_model_description(str(path))
        self.directory = extract(str(path))
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=self.directory,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate()
        self.initialized = False

    def initialize(self, start: float, stop: float, values: dict) -> None:
        self.fmu.setupExperiment(startTime=start, stopTime=stop)
        for name, value in values.items():
            self.set(name, value)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.initialized = True

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def set(self, name: str, value) -> None:
        """Sets a variable by name; enumerations also take their item names."""
        variable = self.variables.get(name)
        if variable is None:
            known = ", ".join(sorted(self.variables))
            raise KeyError(f"{self.description.modelName} has no variable {name!r}; it has {known}")
        kind = variable.type
        if kind == "Enumeration" and isinstance(value, str):
            items = {item.name: int(item.value) for item in variable.declaredType.items}
            if value not in items:
                raise ValueError(f"{name} = {value!r}: the items are {', '.join(items)}")
            value = items[value]
        if kind == "Real":
            self.fmu.setReal([variable.valueReference], [float(value)])
        elif kind in ("Integer", "Enumeration"):
            self.fmu.setInteger([variable.valueReference], [int(value)])
        elif kind == "Boolean":
            self.fmu.setBoolean([variable.valueReference], [bool(value)])
        else:
            raise TypeError(f"{name} has type {kind}")

    def free(self, terminate: bool = True) -> None:
        """Terminates only an initialized instance, so that a refused set-up is the error
        the caller sees; fmi2FreeInstance is allowed in every state."""
        if terminate and self.initialized:
            self.fmu.terminate()
        self.fmu.freeInstance()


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
    controller_fmu: Path = CONTROLLER_FMU,
) -> Result:
    """Runs the closed loop and records every communication point from start to stop; any
    controller archive with the same variable names can stand in for SmcDoController."""
    if coupling not in COUPLINGS:
        raise ValueError(f"coupling {coupling!r}: choose one of {', '.join(COUPLINGS)}")
    plant_values = plant_values or {}
    controller_values = controller_values or {}
    steps = int(round((stop - start) / step))
    if steps <= 0 or abs(start + steps * step - stop) > 1e-9 * max(1.0, abs(stop)):
        raise ValueError(f"the run from {start} to {stop} is not a whole number of steps of {step}")
    plant = Slave(PLANT_FMU, "plant")
    controller = Slave(controller_fmu, "controller")
    try:
        plant.initialize(start, stop, plant_values)
        controller.initialize(start, stop, controller_values)
        # the gains in force, whether set here or left at the FMU's start values
        effective = dict(zip(("c", "k_f"), controller.fmu.getReal([controller.vr("c"), controller.vr("k_f")])))
        effective["use_observer"] = bool(controller.fmu.getBoolean([controller.vr("use_observer")])[0])
        began = clock.perf_counter()
        record = _loop(plant, controller, start, step, steps, coupling == "jacobi")
        wall = clock.perf_counter() - began
    except BaseException:
        # an instance whose call failed is in state Error, where fmi2Terminate is illegal:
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
        "controller_gains": effective,
    }
    return Result(dict(zip(SIGNALS, record.T)), steps, stop, wall, settings)


# the values that cross the connections each step, in one buffer that the FMUs read and write
# in place: a getter writes a run of it, the setter downstream reads the start of that run
EXCHANGED = ("theta", "omega", "f", "u", "e", "e_dot", "s", "f_hat", "x_hat")


class _Exchange:
    """The loop's FMI calls with their arguments converted to C values once.

    FMU2Slave.getReal and friends allocate two ctypes arrays and a list per call, and the
    prototypes behind them convert every argument again; at 8 calls per step that was most of
    the master's own cost. Here each call is a ``functools.partial`` of the same C function of
    the same loaded library, taken as a function object of its own (``dll[name]`` is a new
    one, so fmpy's keep their prototypes), with arguments that are already C values: a
    component pointer, value references, a size and a pointer into the exchange buffer."""

    def __init__(self):
        self.reals = np.zeros(len(EXCHANGED))
        self.mode = (fmi2Integer * 1)()

    def real(self, slave: Slave, name: str, variables: tuple[str, ...]):
        """Gets or sets `variables`, which sit in this order in the buffer."""
        first = EXCHANGED.index(variables[0])
        assert EXCHANGED[first:first + len(variables)] == variables
        pointer = c_void_p(self.reals.ctypes.data + first * self.reals.itemsize)
        return _call(slave, name, variables, pointer)

    def sigma(self, slave: Slave, name: str):
        return _call(slave, name, ("sigma",), self.mode)


def _c_function(slave: Slave, name: str):
    """`name` of the slave's library bound to its component, to be called with C values."""
    function = slave.fmu.dll[name]
    function.restype = c_int
    return partial(function, c_void_p(slave.fmu.component))


def _call(slave: Slave, name: str, variables: tuple[str, ...], values):
    references = (fmi2ValueReference * len(variables))(*(slave.vr(v) for v in variables))
    return name, partial(_c_function(slave, name), references, c_size_t(len(variables)), values)


def _loop(plant: Slave, controller: Slave, start: float, step: float, steps: int, jacobi: bool) -> np.ndarray:
    exchange = _Exchange()
    get_measured = exchange.real(plant, "fmi2GetReal", ("theta", "omega", "f"))
    get_mode = exchange.sigma(plant, "fmi2GetInteger")
    set_measured = exchange.real(controller, "fmi2SetReal", ("theta", "omega"))
    set_mode = exchange.sigma(controller, "fmi2SetInteger")
    get_control = exchange.real(controller, "fmi2GetReal", ("u", "e", "e_dot", "s", "f_hat", "x_hat"))
    set_control = exchange.real(plant, "fmi2SetReal", ("u",))
    if jacobi:
        calls = (get_measured, get_mode, get_control, set_measured, set_mode, set_control)
    else:
        calls = (get_measured, get_mode, set_measured, set_mode, get_control, set_control)
    do_steps = [_c_function(slave, "fmi2DoStep") for slave in (plant, controller)]
    h, no_prior_state = c_double(step), c_int(fmi2True)

    record = np.empty((steps + 1, len(EXCHANGED)))
    modes = np.empty(steps + 1, dtype=np.int32)
    exchanged, mode = exchange.reals, exchange.mode
    for k in range(steps + 1):
        for name, call in calls:
            status = call()
            if status > fmi2Warning:
                raise FMICallException(function=name, status=status)
        record[k] = exchanged
        modes[k] = mode[0]
        if k < steps:
            t = c_double(start + k * step)
            for do_step in do_steps:
                status = do_step(t, h, no_prior_state)
                if status > fmi2Warning:
                    raise FMICallException(function="fmi2DoStep", status=status)
    column = dict(zip(EXCHANGED, record.T))
    signals = {
        "time": start + np.arange(steps + 1) * step,
        "sigma": modes.astype(float),
        "r": column["theta"] + column["e"],
        **column,
    }
    return np.column_stack([signals[name] for name in SIGNALS])
