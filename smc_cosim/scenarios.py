"""The named, versioned scenario definitions of scenarios/*.toml."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .locations import SCENARIO_FILE

__all__ = ["SCENARIO_FILE", "Scenario", "load"]


@dataclass
class Scenario:
    name: str
    version: int
    description: str
    step: float = 1e-3
    stop: float = 20.0
    plant: dict = field(default_factory=dict)
    controller: dict = field(default_factory=dict)
    # figure file stem (as smc_cosim.figures writes them) -> the paper's figure number
    paper_figures: dict = field(default_factory=dict)


def load(path: Path = SCENARIO_FILE) -> dict[str, Scenario]:
    with open(path, "rb") as f:
        table = tomllib.load(f)
    scenarios = {}
    for name, entry in table.items():
        if not isinstance(entry, dict):
            raise ValueError(f"{path}: {name} is not a scenario table ([{name}] with version and description)")
        unknown = set(entry) - {"version", "description", "step", "stop", "plant", "controller", "paper_figures"}
        if unknown:
            raise ValueError(f"{path}: scenario {name} has unknown keys {sorted(unknown)}")
        missing = [key for key in ("version", "description") if key not in entry]
        if missing:
            raise ValueError(f"{path}: scenario {name} lacks {' and '.join(missing)}, which every scenario states")
        scenarios[name] = Scenario(name=name, **entry)
    return scenarios
