"""Sweep specifications (`scenarios/*.sweep.toml`): parsing, checking against the closed-loop
archive's description, and the values of every run as a function of the master seed and the
run's index alone. The format and how grids, runs and draws combine are described in
smc_cosim/sweep/cli.py and docs/SWEEPS.md.

Nothing here imports the co-simulation or the figures, so that a worker unpickling a `Plan`
loads only numpy."""

from __future__ import annotations

import hashlib
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["LAWS", "Draw", "Plan", "SpecError", "Variable", "load", "master_values", "parse"]

# law -> what its parameters are, for the error messages
LAWS = {
    "uniform": "[low, high]",
    "normal": "[mean, standard deviation]",
    "log_uniform": "[low, high], 0 < low",
    "integers": "[low, high], both included",
    "seed": "true",
}
REAL_LAWS = ("uniform", "normal", "log_uniform")
INTEGER_LAWS = ("integers", "seed")
# the draws of `seed = true`: the plant's generator takes any int32, and negative seeds are
# no more random than positive ones
SEED_RANGE = (0, 2**31 - 1)
KEYS = {"base", "scenario_file", "runs", "seed", "batch", "step", "stop", "set", "grid", "draws"}
# ClosedLoop's own parameter, which `step` sets: the controller samples at every step
FIXED_STEP = "fixed_step"


class SpecError(ValueError):
    """A specification that cannot be run; the message is one line naming the entry."""


@dataclass(frozen=True)
class Variable:
    """What a sweep's table needs of one of the archive's variables: its type, its start
    value (the value of a run that does not set it), and for an Enumeration its items by
    name."""

    name: str
    kind: str
    start: object
    items: dict[str, int] = field(default_factory=dict)


@dataclass(frozen=True)
class Draw:
    name: str
    law: str
    parameters: tuple

    def sample(self, seed: int, replicate: int):
        """One value from a generator of its own: the same variable of the same replicate
        gets the same value whatever else the specification draws or in which order."""
        rng = np.random.default_rng([seed, replicate, _stream(self.name)])
        if self.law == "uniform":
            return float(rng.uniform(*self.parameters))
        if self.law == "normal":
            return float(rng.normal(*self.parameters))
        if self.law == "log_uniform":
            low, high = self.parameters
            return float(math.exp(rng.uniform(math.log(low), math.log(high))))
        low, high = SEED_RANGE if self.law == "seed" else self.parameters
        return int(rng.integers(low, high, endpoint=True))


@dataclass(frozen=True)
class Plan:
    """A checked specification: every run's values follow from `run(index)`."""

    source: str
    text: str
    runs: int
    seed: int
    batch: int | None
    # one entry per base scenario: (name, {variable: value} in the order set, step, stop)
    bases: tuple[tuple[str | None, dict, float, float], ...]
    fixed: dict
    # (name, values), the first varying slowest; "base" is the base scenarios' own dimension
    grid: tuple[tuple[str, tuple], ...]
    draws: tuple[Draw, ...]
    variables: dict[str, Variable]

    @property
    def points(self) -> int:
        return math.prod(len(values) for _, values in self.grid)

    @property
    def total(self) -> int:
        return self.points * self.runs

    def split(self, index: int) -> tuple[int, int]:
        """The grid point and the replicate of run `index`."""
        if not 0 <= index < self.total:
            raise IndexError(f"run {index} is outside 0..{self.total - 1}")
        return divmod(index, self.runs)

    def coordinates(self, point: int) -> dict:
        """The grid's value of each dimension at `point`, the last dimension varying fastest."""
        chosen = {}
        for name, values in reversed(self.grid):
            point, position = divmod(point, len(values))
            chosen[name] = values[position]
        return dict(reversed(chosen.items()))

    def run(self, index: int) -> tuple[str | None, dict, float, float]:
        """Run `index`'s base scenario, the value of every variable it sets (base, [set],
        [grid], [draws], later ones winning; `fixed_step` from the step), its step and its
        stop time."""
        point, replicate = self.split(index)
        coordinates = self.coordinates(point)
        base, base_values, step, stop = self.bases[self.base_names.index(coordinates.pop("base", self.bases[0][0]))]
        values = {FIXED_STEP: step, **base_values, **self.fixed, **coordinates}
        for draw in self.draws:
            values[draw.name] = draw.sample(self.seed, replicate)
        return base, values, step, stop

    @property
    def base_names(self) -> list[str | None]:
        return [name for name, _, _, _ in self.bases]

    def columns(self) -> dict[str, Variable]:
        """Every variable that some run sets, in a stable order: a run that does not set one
        ran at its start value, which fills its column."""
        names = [FIXED_STEP]
        for _, values, _, _ in self.bases:
            names += values
        names += self.fixed
        names += [name for name, _ in self.grid if name != "base"]
        names += [draw.name for draw in self.draws]
        return {name: self.variables[name] for name in dict.fromkeys(names)}

    def readable_start(self, name: str):
        variable = self.variables[name]
        if variable.kind == "Enumeration":
            return {number: item for item, number in variable.items.items()}[variable.start]
        return variable.start


def master_values(plan: Plan, index: int) -> tuple[dict, dict, float, float]:
    """Run `index`'s values as the fmpy master takes them: one dictionary per component,
    and its step and stop time."""
    _, values, step, stop = plan.run(index)
    components: dict[str, dict] = {"plant": {}, "controller": {}}
    for name, value in values.items():
        if name != FIXED_STEP:
            component, _, variable = name.partition(".")
            components[component][variable] = value
    return components["plant"], components["controller"], step, stop


def load(path: Path, archive: Path, scenario_file: Path) -> Plan:
    """The specification at `path`, checked against `archive`'s description; base scenarios
    come from `scenario_file` unless the specification names its own (relative to itself)."""
    try:
        text = path.read_text()
    except OSError as error:
        raise SpecError(f"{path}: {error.strerror}") from None
    return parse(text, str(path), archive, scenario_file, path.parent)


def parse(text: str, source: str, archive: Path, scenario_file: Path, directory: Path = Path(".")) -> Plan:
    from fmpy import read_model_description

    from .. import scenarios
    from ..values import settable

    try:
        table = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise SpecError(f"{source}: not TOML: {error}") from None
    unknown = sorted(set(table) - KEYS)
    if unknown:
        raise SpecError(f"{source}: unknown keys {', '.join(unknown)}; a specification has {', '.join(sorted(KEYS))}")
    description = read_model_description(str(archive))
    if description.fmiMajorVersion != 2:
        raise SpecError(f"{archive}: sweeps run FMI 2.0 archives; this one is FMI {description.fmiVersion}")
    variables = {v.name: _variable(v) for v in description.modelVariables}
    # the step is the specification's own entry
    checker = _Checker(source, settable(description, {FIXED_STEP}))

    runs = _whole(table.get("runs", 1), f"{source}: runs", low=1)
    seed = _whole(table.get("seed", 0), f"{source}: seed", low=0)
    batch = _whole(table["batch"], f"{source}: batch", low=1) if "batch" in table else None
    step = _seconds(table["step"], f"{source}: step") if "step" in table else None
    stop = _seconds(table["stop"], f"{source}: stop") if "stop" in table else None

    if "scenario_file" in table:
        scenario_file = directory / _string(table["scenario_file"], f"{source}: scenario_file")
    base = table.get("base")
    bases: list[tuple[str | None, dict, float, float]] = []
    if base is None:
        bases.append((None, {}, step or 1e-3, stop or 20.0))
    else:
        names = base if isinstance(base, list) else [base]
        if not names or not all(isinstance(name, str) for name in names) or len(set(names)) < len(names):
            raise SpecError(f"{source}: base: give a scenario name or a list of distinct ones")
        try:
            defined = scenarios.load(scenario_file)
        except (OSError, ValueError, tomllib.TOMLDecodeError) as error:
            raise SpecError(f"{source}: base: cannot read {scenario_file}: {error}") from None
        for name in names:
            if name not in defined:
                raise SpecError(f"{source}: base: {scenario_file.name} has no scenario {name!r}; "
                                f"it has {', '.join(defined)}")
            scenario = defined[name]
            values = {}
            for component, entries in (("plant", scenario.plant), ("controller", scenario.controller)):
                for key, value in entries.items():
                    values[f"{component}.{key}"] = checker.value(f"{component}.{key}", value, f"base {name}")
            bases.append((name, values, step or scenario.step, stop or scenario.stop))
    for name, _, each_step, each_stop in bases:
        steps = round(each_stop / each_step)
        if steps < 1 or abs(steps * each_step - each_stop) > 1e-9 * max(1.0, each_stop):
            raise SpecError(f"{source}: step {each_step!r} does not divide stop {each_stop!r}"
                            + (f" (base {name})" if name else ""))

    def leaf(name: str, value: dict) -> bool:
        # `plant = { seed = { ... } }` is the variable plant.seed, not a law named seed
        return name in checker.settable or (
            set(value) <= set(LAWS) and not any(isinstance(v, dict) for v in value.values()))

    fixed = {name: checker.value(name, value, "set")
             for name, value in _flatten(_table(table, "set", source), leaf).items()}
    grid: list[tuple[str, tuple]] = []
    if isinstance(base, list):
        grid.append(("base", tuple(base)))
    for name, values in _flatten(_table(table, "grid", source), leaf).items():
        if not isinstance(values, list) or not values:
            raise SpecError(f"{source}: grid {name}: give a non-empty list of values")
        typed = [checker.value(name, value, "grid") for value in values]
        if len(set(typed)) < len(typed):
            raise SpecError(f"{source}: grid {name}: a value is listed twice")
        grid.append((name, tuple(typed)))
    draws = tuple(checker.draw(name, law) for name, law in _flatten(_table(table, "draws", source), leaf).items())

    owners: dict[str, str] = {}
    for section, names in (("set", fixed), ("grid", [n for n, _ in grid]), ("draws", [d.name for d in draws])):
        for name in names:
            if name in owners:
                raise SpecError(f"{source}: {name} is in both [{owners[name]}] and [{section}]: give it once")
            owners[name] = section
    return Plan(source, text, runs, seed, batch, tuple(bases), fixed, tuple(grid), draws, variables)


class _Checker:
    def __init__(self, source: str, settable: dict):
        self.source = source
        self.settable = settable

    def variable(self, name: str, section: str):
        from ..values import close_names

        variable = self.settable.get(name)
        if variable is None:
            if name == FIXED_STEP:
                raise SpecError(f"{self.source}: {section} {name}: set the step with `step`")
            raise SpecError(f"{self.source}: {section} {name}: the archive has no parameter or input {name!r}"
                            f"{close_names(name, self.settable)}")
        return variable

    def value(self, name: str, value, section: str):
        """`value` typed by the variable's declared type, as the command line's --set types
        it; Enumerations by item name."""
        from ..values import typed

        variable = self.variable(name, section)
        if isinstance(value, dict | list):
            raise SpecError(f"{self.source}: {section} {name}: {value!r} is not a single value")
        text = str(value).lower() if isinstance(value, bool) else str(value)
        try:
            return typed(variable, text, f"{self.source}: {section} {name}")
        except ValueError as error:
            raise SpecError(str(error)) from None

    def draw(self, name: str, entry) -> Draw:
        where = f"{self.source}: draws {name}"
        variable = self.variable(name, "draws")
        laws = ", ".join(f"{law} = {parameters}" for law, parameters in LAWS.items())
        if not isinstance(entry, dict) or len(entry) != 1 or next(iter(entry)) not in LAWS:
            raise SpecError(f"{where}: give one law as {{ law = parameters }}: {laws}")
        law, parameters = next(iter(entry.items()))
        allowed = REAL_LAWS if variable.type == "Real" else INTEGER_LAWS if variable.type == "Integer" else ()
        if law not in allowed:
            raise SpecError(f"{where}: {variable.type} variables take "
                            f"{', '.join(allowed) if allowed else 'no draws; use [grid]'}, not {law}")
        if law == "seed":
            if parameters is not True:
                raise SpecError(f"{where}: write seed = true")
            return Draw(name, law, ())
        if not (isinstance(parameters, list) and len(parameters) == 2
                and all(isinstance(p, int | float) and not isinstance(p, bool) for p in parameters)
                and all(math.isfinite(p) for p in parameters)):
            raise SpecError(f"{where}: {law} takes two finite numbers, {LAWS[law]}")
        low, high = parameters
        if law == "normal":
            if high < 0:
                raise SpecError(f"{where}: the standard deviation {high!r} is negative")
            return Draw(name, law, (float(low), float(high)))
        if law == "integers":
            if not all(isinstance(p, int) for p in parameters) or low > high:
                raise SpecError(f"{where}: integers takes whole numbers {LAWS[law]}, low <= high")
            lowest, highest = (None if bound is None else int(bound) for bound in (variable.min, variable.max))
            if (lowest is not None and low < lowest) or (highest is not None and high > highest):
                raise SpecError(f"{where}: [{low}, {high}] is outside the declared range [{lowest}, {highest}]")
            return Draw(name, law, (low, high))
        if not low < high:
            raise SpecError(f"{where}: {law} needs low < high, not {parameters}")
        if law == "log_uniform" and low <= 0:
            raise SpecError(f"{where}: log_uniform needs 0 < low, not {low!r}")
        return Draw(name, law, (float(low), float(high)))


def _variable(variable) -> Variable:
    kind = variable.type
    items = {item.name: int(item.value) for item in variable.declaredType.items} if kind == "Enumeration" else {}
    start = variable.start
    if start is not None:
        start = {"Real": float, "Integer": int, "Enumeration": int}.get(kind, lambda s: s in ("true", "1"))(start)
    return Variable(variable.name, kind, start, items)


def _flatten(entries: dict, leaf, prefix: str = "") -> dict:
    """`controller.k_f = [...]` and `"controller.k_f" = [...]` alike: TOML reads an unquoted
    dotted key as nested tables. `leaf(name, table)` says which tables are values: a
    variable's, or a draw's law."""
    flat = {}
    for key, value in entries.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict) and not leaf(name, value):
            flat.update(_flatten(value, leaf, f"{name}."))
        else:
            flat[name] = value
    return flat


def _table(table: dict, key: str, source: str) -> dict:
    entries = table.get(key, {})
    if not isinstance(entries, dict):
        raise SpecError(f"{source}: {key} must be a table, [{key}]")
    return entries


def _whole(value, where: str, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        raise SpecError(f"{where}: {value!r} is not a whole number >= {low}")
    return value


def _seconds(value, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not (math.isfinite(value) and value > 0):
        raise SpecError(f"{where}: {value!r} is not a positive, finite number of seconds")
    return float(value)


def _string(value, where: str) -> str:
    if not isinstance(value, str):
        raise SpecError(f"{where}: {value!r} is not a string")
    return value


def _stream(name: str) -> int:
    """A variable's own random stream, from its name: stable across processes and Python
    versions, unlike hash()."""
    return int.from_bytes(hashlib.sha256(name.encode()).digest()[:8], "little")
