"""The closed loop's topology, read from modelDescription/ClosedLoop.toml: the one place that
names the components and their connections, for the ClosedLoop FMU and the SSP (which the
packager writes from it) and the fmpy master."""

from __future__ import annotations

import tomllib

from .locations import TOPOLOGY

with TOPOLOGY.open("rb") as _file:
    _topology = tomllib.load(_file)

# component name -> model identifier, in the order in which they compute their outputs
COMPONENTS: dict[str, str] = {c["name"]: c["model"] for c in _topology["components"]}
# (source component, output, target component, input)
CONNECTIONS: tuple[tuple[str, str, str, str], ...] = tuple(
    (*output.split(".", 1), *input_.split(".", 1)) for output, input_ in _topology["connections"]
)
FIXED_STEP: float = _topology["fixed_step"]
