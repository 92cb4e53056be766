"""A co-simulation master for the plant and controller archives, on fmpy's FMU2Slave API.

Per communication point t_k = t0 + k h, with the default Gauss-Seidel coupling: read the
plant's outputs, set the controller's inputs, read u (direct feedthrough), set the plant's
input, then doStep both over [t_k, t_k + h].

The Jacobi coupling reads every output before it sets any input, so the u read at t_k was
computed from the measurements of t_(k-1): this is how libcosim and ecos move values along
the SSP's connections, and the master can reproduce it for comparisons.
"""

from __future__ import annotations

import time as clock
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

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

    def free(self) -> None:
        """Terminates only an initialized instance, so that a refused set-up is the error
        the caller sees."""
        if self.initialized:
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
    finally:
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


def _loop(plant: Slave, controller: Slave, start: float, step: float, steps: int, jacobi: bool) -> np.ndarray:
    p, c = plant.fmu, controller.fmu
    plant_reals = [plant.vr(n) for n in ("theta", "omega", "f")]
    plant_sigma = [plant.vr("sigma")]
    controller_measurements = [controller.vr("theta"), controller.vr("omega")]
    controller_sigma = [controller.vr("sigma")]
    controller_outputs = [controller.vr(n) for n in ("u", "e", "e_dot", "s", "f_hat", "x_hat")]
    plant_u = [plant.vr("u")]
    record = np.empty((steps + 1, len(SIGNALS)))
    for k in range(steps + 1):
        t = start + k * step
        theta, omega, f = p.getReal(plant_reals)
        sigma = p.getInteger(plant_sigma)
        if jacobi:
            u, e, e_dot, s, f_hat, x_hat = c.getReal(controller_outputs)
        c.setReal(controller_measurements, [theta, omega])
        c.setInteger(controller_sigma, sigma)
        if not jacobi:
            u, e, e_dot, s, f_hat, x_hat = c.getReal(controller_outputs)
        p.setReal(plant_u, [u])
        record[k] = (t, theta, omega, sigma[0], f, theta + e, u, e, e_dot, s, f_hat, x_hat)
        if k < steps:
            p.doStep(t, step)
            c.doStep(t, step)
    return record
