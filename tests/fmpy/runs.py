"""Runs of the fmpy master that many tests compare with, each made once per test session."""

import functools

import numpy as np

from smc_cosim import master, scenarios

SCENARIOS = scenarios.load()


@functools.cache
def scenario(name: str, fmi: int = 2) -> master.Result:
    """A scenario of scenarios/paper.toml through the two archives of FMI `fmi`.0."""
    defined = SCENARIOS[name]
    return master.run(defined.plant, defined.controller, step=defined.step, stop=defined.stop, fmi=fmi)


@functools.cache
def loop(coupling: str = "gauss-seidel", law: str = "periodic") -> master.Result:
    """The paper's scenario with the observer (the archives' defaults) under `law`, in the
    master's `coupling`: what the engines that couple one way or the other are held to."""
    return master.run({"switching_law": law}, {}, coupling=coupling)


def theta(coupling: str = "gauss-seidel", law: str = "periodic") -> np.ndarray:
    return loop(coupling, law)["theta"]


def same_bits(ours: np.ndarray, theirs: np.ndarray) -> bool:
    """The same type, shape and bytes: also tells -0.0 from 0.0."""
    ours, theirs = np.asarray(ours), np.asarray(theirs)
    return ours.dtype == theirs.dtype and ours.shape == theirs.shape and ours.tobytes() == theirs.tobytes()
