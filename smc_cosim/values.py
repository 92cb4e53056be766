"""Values as a user writes them, typed and checked before anything runs: the command lines'
argument types and their usage errors, and the values of FMU variables typed by the archive's
description, for the run command's `--set` and the sweep specifications alike."""

from __future__ import annotations

import argparse
import difflib
import math
import zipfile
from pathlib import Path

from fmpy.model_description import ModelDescription

from .topology import COMPONENTS, CONNECTIONS

BOOLEANS = {"true": True, "1": True, "false": False, "0": False}
# fmi2Integer and fmi3Int32, the Integers these archives declare
INT32 = (-(2**31), 2**31 - 1)


class Parser(argparse.ArgumentParser):
    """A usage error is one line naming the argument, and exit status 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")


def parse_override(text: str) -> tuple[str, str, str]:
    """`fmu.name=value`, unchecked: the value is checked against the variable's type once the
    archives are known."""
    target, _, value = text.partition("=")
    fmu, _, name = target.partition(".")
    if fmu not in COMPONENTS or not name or not value:
        raise argparse.ArgumentTypeError(
            f"{text!r}: expected {' or '.join(f'{c}.NAME=VALUE' for c in COMPONENTS)}")
    return fmu, name, value


def positive_seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text!r} must be positive and finite")
    return value


def positive_count(text: str) -> int:
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number >= 1")
    return int(text)


def existing_file(text: str) -> Path:
    path = Path(text)
    if not path.is_file():
        raise argparse.ArgumentTypeError(f"{text!r} is not a file")
    return path


def fmu_file(text: str) -> Path:
    """An FMI archive: a zip file with a model description."""
    path = existing_file(text)
    try:
        with zipfile.ZipFile(path) as archive_:
            archive_.getinfo("modelDescription.xml")
    except (zipfile.BadZipFile, KeyError):
        raise argparse.ArgumentTypeError(f"{text!r} is not an FMU: no zip with a modelDescription.xml") from None
    return path


def typed(variable, text: str, argument: str):
    """`text` as a value of `variable`'s type: Reals finite numbers, Integers whole numbers
    in the declared range, Booleans true/false/1/0 in any case, Enumerations an item's name
    or value. What else the FMU refuses (c > 0, ...) it says itself."""
    kind = variable.type
    if kind in ("Real", "Float64"):
        try:
            value = float(text)
        except ValueError:
            raise ValueError(f"{argument}: {text!r} is not a number") from None
        if not math.isfinite(value):
            raise ValueError(f"{argument}: {text!r} is not a finite number")
        return value
    if kind == "Boolean":
        if text.lower() not in BOOLEANS:
            raise ValueError(f"{argument}: {text!r} is not a Boolean: give true, false, 1 or 0")
        return BOOLEANS[text.lower()]
    if kind == "Enumeration":
        # by item name, whichever way it was given, so that one run has one name
        items = {item.name: int(item.value) for item in variable.declaredType.items}
        names = {value: name for name, value in items.items()}
        if text in items:
            return text
        number = _whole(text)
        if number in names:
            return names[number]
        listed = ", ".join(f"{name} ({value})" for name, value in items.items())
        raise ValueError(f"{argument}: {text!r} is not an item; the items are {listed}")
    value = _whole(text)
    if value is None:
        raise ValueError(f"{argument}: {text!r} is not a whole number")
    # an undeclared bound is the C type's: a wider value would wrap on its way in
    low = int(variable.min) if variable.min is not None else INT32[0]
    high = int(variable.max) if variable.max is not None else INT32[1]
    if not low <= value <= high:
        raise ValueError(f"{argument}: {value} is outside the range [{low}, {high}]")
    return value


def _whole(text: str) -> int | None:
    try:
        return int(text)
    except ValueError:
        return None


def settable(description: ModelDescription, excluded=()) -> dict:
    """The variables of `description` a user may give a value before a run, by name: its
    parameters and inputs, but those `excluded` (what the run sets itself)."""
    return {v.name: v for v in description.modelVariables
            if v.causality in ("parameter", "input") and v.name not in excluded}


def close_names(name: str, known, prefix: str = "") -> str:
    """The hint for an unknown `name`: the known names close to it, each after `prefix`, or
    nothing when none is."""
    close = difflib.get_close_matches(name, known)
    return f"; close names: {', '.join(prefix + c for c in close)}" if close else ""


def checked_archives(descriptions: dict[str, ModelDescription], paths: dict[str, Path]) -> None:
    """Refuses archives that cannot take their place in the loop: each connection's output
    and input must be the named component's, so that swapped or foreign archives are named
    before anything runs."""
    for source, output, target, input_ in CONNECTIONS:
        for fmu, name, causality in ((source, output, "output"), (target, input_, "input")):
            description = descriptions[fmu]
            found = {v.name: v.causality for v in description.modelVariables}
            if found.get(name) != causality:
                raise ValueError(f"--{fmu} {paths[fmu]}: this is {description.modelName}, with no {causality} "
                                 f"{name!r} for the loop's {source}.{output} -> {target}.{input_}; the {fmu} is a "
                                 f"{COMPONENTS[fmu]} archive")


def as_text(value) -> str:
    """A value as `--set` would spell it: TOML's and Python's Booleans as true or false."""
    return str(value).lower() if isinstance(value, bool) else str(value)


def _causality(variable) -> str:
    return {"output": "an output", "local": "a local variable", "independent": "the time",
            "calculatedParameter": "a calculated parameter"}.get(variable.causality, variable.causality)


def checked_overrides(
    overrides: list[tuple[str, str, str]], descriptions: dict[str, ModelDescription], source: str = "--set"
) -> list[tuple[str, str, object]]:
    """Each override with its value typed by the archive's description; an unknown name is
    refused with the names close to it. `source` names where the values came from in the
    messages: `--set`, or a scenario file's scenario."""
    connected = {(target, input_) for _, _, target, input_ in CONNECTIONS}
    variables = {
        fmu: settable(description, {name for target, name in connected if target == fmu})
        for fmu, description in descriptions.items()
    }
    checked = []
    for fmu, name, text in overrides:
        argument = f"{source} {fmu}.{name}"
        if (fmu, name) in connected:
            raise ValueError(f"{argument}: {fmu}.{name} is fed by a connection of the loop, which would "
                             "overwrite it at every step")
        if name not in variables[fmu]:
            declared = next((v for v in descriptions[fmu].modelVariables if v.name == name), None)
            if declared is not None:
                raise ValueError(f"{argument}: {fmu}.{name} is {_causality(declared)}, which the {fmu} computes; "
                                 "only parameters and unconnected inputs take a value")
            hint = close_names(name, variables[fmu], f"{fmu}.")
            raise ValueError(f"{argument}: {fmu} has no parameter or unconnected input {name!r}{hint}")
        checked.append((fmu, name, typed(variables[fmu][name], text, argument)))
    return checked


# parameters that only one choice of an Enumeration reads: (fmu, name) -> (the Enumeration,
# the items that read it)
READ_ONLY_UNDER = {
    ("plant", "tau_D"): ("switching_law", {"periodic"}),
    ("plant", "tau_a"): ("switching_law", {"random"}),
    ("plant", "N0"): ("switching_law", {"random"}),
    ("plant", "seed"): ("switching_law", {"random"}),
    ("controller", "phi"): ("reaching_law", {"saturation", "tanh"}),
    ("controller", "q"): ("reaching_law", {"exponential"}),
    ("controller", "st_alpha"): ("reaching_law", {"super_twisting"}),
    ("controller", "st_beta"): ("reaching_law", {"super_twisting"}),
}


def ignored_values(values: dict[str, dict], descriptions: dict[str, ModelDescription]) -> list[str]:
    """Warnings for the values given that the run will not read: a law's parameter set while
    another law is chosen (given or by default)."""
    warnings = []
    for (fmu, name), (selector, items) in READ_ONLY_UNDER.items():
        if name not in values.get(fmu, {}):
            continue
        variable = next((v for v in descriptions[fmu].modelVariables if v.name == selector), None)
        if variable is None:
            continue
        chosen = typed(variable, as_text(values[fmu].get(selector, variable.start)), f"{fmu}.{selector}")
        # switching_law_code, for tools without Enumerations, overrides the Enumeration
        code = values[fmu].get(f"{selector}_code", 0)
        if code:
            chosen = typed(variable, as_text(code), f"{fmu}.{selector}_code")
        if chosen not in items:
            readers = " and ".join(sorted(items))
            warnings.append(f"{fmu}.{name} has no effect: {fmu}.{selector} is {chosen}, and only {readers} "
                            f"read{'s' if len(items) == 1 else ''} it")
    return warnings
