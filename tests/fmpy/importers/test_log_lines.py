"""Every scenario through the ClosedLoop archive of both standards, with every log category
on: each line is a sentence a person can read, with no Rust debug dumps and no float longer
than the shortest form that reads back (17 significant digits at most)."""

import re

import pytest
from fmpy.fmi1 import FMICallException

from smc_cosim import master, scenarios

SCENARIOS = scenarios.load()
DUMPS = ("Some(", "None)", "{ ")
# a decimal number, with its exponent if any
NUMBER = re.compile(r"\d[\d.]*(?:[eE][-+]?\d+)?")
STEP, STOP = 1e-3, 4.5


def significant_digits(number: str) -> int:
    mantissa = re.split("[eE]", number)[0]
    return len(mantissa.replace(".", "").lstrip("0"))


@pytest.mark.parametrize("fmi", master.FMI_VERSIONS)
@pytest.mark.parametrize("name", list(SCENARIOS))
def test_every_log_line_of_every_scenario_reads_as_a_sentence(name, fmi):
    lines = []
    loop = master.Slave(master.archive("ClosedLoop", fmi), "loop", logger=lambda *line: lines.append(line))
    try:
        loop.fmu.setDebugLogging(True, [category.name for category in loop.description.logCategories])
        scenario = SCENARIOS[name]
        loop.initialize(0.0, STOP, {f"{component}.{variable}": value
                                    for component in ("plant", "controller")
                                    for variable, value in getattr(scenario, component).items()})
        for k in range(round(STOP / STEP)):
            loop.fmu.doStep(k * STEP, STEP)
    finally:
        loop.free()
    categories = {category for category, _ in lines}
    assert {"logEvents", "logCalls"} <= categories, categories
    switches = scenario.plant.get("switching_law") != "external"
    assert any("switched to mode" in message for _, message in lines) == switches
    for _, message in lines:
        assert not any(dump in message for dump in DUMPS), message
        longest = max((significant_digits(n) for n in NUMBER.findall(message)), default=0)
        assert longest <= 17, message


@pytest.mark.parametrize("fmi", master.FMI_VERSIONS)
@pytest.mark.parametrize("model, settings", [
    ("SwitchedManipulator", {"u": 1e308}),
    ("SmcDoController", {"theta": 1e308, "k1": 1e30}),
    ("SmcDoController", {"u_min": 3.0, "u_max": -3.0}),
])
def test_the_lines_of_refusals_and_failed_steps_read_too(model, settings, fmi):
    lines = []
    slave = master.Slave(master.archive(model, fmi), "failing", logger=lambda *line: lines.append(line))
    try:
        slave.fmu.setDebugLogging(True, [category.name for category in slave.description.logCategories])
        try:
            slave.initialize(0.0, 1.0, settings)
            for k in range(100):
                slave.fmu.doStep(k * 1e-2, 1e-2)
        except Exception:
            pass
    finally:
        slave.free(terminate=False)
    errors = [message for category, message in lines if category == "logStatusError"]
    assert errors, lines[-3:]
    for _, message in lines:
        assert not any(dump in message for dump in DUMPS), message
        longest = max((significant_digits(n) for n in NUMBER.findall(message)), default=0)
        assert longest <= 17, message


@pytest.mark.parametrize("fmi, accessor, hint", [
    (3, "setInt32", "it is switching_law, an Int64 variable: use fmi3SetInt64"),
    (3, "setFloat64", "it is switching_law, an Int64 variable: use fmi3SetInt64"),
    (2, "setReal", "it is switching_law, an Integer variable: use fmi2SetInteger"),
])
def test_the_wrong_accessor_is_told_the_right_one(fmi, accessor, hint):
    """An Enumeration is an Int64 in FMI 3.0: a caller who guesses Int32 is told so."""
    lines = []
    slave = master.Slave(master.archive("SwitchedManipulator", fmi), "wrong", lambda category, line: lines.append(line))
    try:
        with pytest.raises(FMICallException):
            getattr(slave.fmu, accessor)([slave.vr("switching_law")], [2])
    finally:
        slave.free(terminate=False)
    assert lines and lines[-1].endswith(hint), lines
