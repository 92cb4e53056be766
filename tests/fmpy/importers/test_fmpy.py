"""fmpy on the closed loop, in both standards: `fmpy simulate` and fmpy.simulate_fmu on
ClosedLoop.fmu, and fmpy's own container FMU of the two archives
(tests/fmpy/runners/container.py), against the fmpy master on the two archives and against
each other.

fmpy simulate sums its communication points (t += h) where the master multiplies
(t_k = k h), so ClosedLoop.fmu under it is held to the master's sampled reference within the
rounding; the two standards are two sets of entry points into the same library, so the FMI
3.0 archives give the FMI 2.0 ones' numbers bit for bit: the bytes of every sample, which
also tells -0.0 from 0.0."""

import json
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.util import read_csv
from fmpy.validation import validate_fmu

from smc_cosim import master

from .. import runs
from ..runners import container

FMPY = Path(sys.executable).parent / "fmpy"
WITHOUT_OBSERVER = {"controller.c": 2.85, "controller.k_f": 5.0, "controller.use_observer": False}
# the same, as `fmpy simulate --start-values` takes it
WITHOUT_OBSERVER_ARGUMENTS = ("controller.c", "2.85", "controller.k_f", "5", "controller.use_observer", "false")


def fmpy_simulate(archive: Path, output: Path, *arguments: str) -> np.ndarray:
    """`fmpy simulate` from the command line, exactly as a user's CI would run it, every
    communication point at 1 ms."""
    command = [str(FMPY), "simulate", str(archive), "--stop-time", "20",
               "--output-interval", "0.001", "--output-file", str(output), *arguments]
    subprocess.run(command, check=True, capture_output=True)
    return read_csv(str(output))


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize(
    "name, start_values",
    [("paper-with-observer", ()), ("paper-without-observer", WITHOUT_OBSERVER_ARGUMENTS)],
)
def test_fmpy_simulate_on_the_closed_loop_gives_the_python_masters_theta(tmp_path, fmi, name, start_values):
    # fmpy writes a Boolean output as False/True, which its own read_csv cannot read back
    arguments = ["--output-variables", "plant.theta", "plant.sigma"]
    if start_values:
        arguments += ["--start-values", *start_values]
    result = fmpy_simulate(master.archive("ClosedLoop", fmi), tmp_path / "closed_loop.csv", *arguments)
    loop = runs.scenario(name, fmi)
    assert len(result) == len(loop["time"])
    assert np.max(np.abs(result["plant.theta"] - loop["theta"])) < 1e-9
    assert np.array_equal(result["plant.sigma"], loop["sigma"])


@pytest.mark.parametrize(
    "name, start_values",
    [
        ("paper-with-observer", {}),
        ("paper-without-observer", WITHOUT_OBSERVER),
        ("random-dwell-with-observer", {"plant.switching_law": 2}),
    ],
)
def test_the_fmi3_closed_loop_under_simulate_fmu_gives_the_fmi2_ones_results_bit_for_bit(name, start_values):
    results = {
        fmi: simulate_fmu(str(master.archive("ClosedLoop", fmi)), stop_time=20.0, output_interval=1e-3,
                          start_values=dict(start_values))
        for fmi in (2, 3)
    }
    assert results[3].dtype.names == results[2].dtype.names
    assert "plant.theta" in results[3].dtype.names and len(results[3]) == 20_001
    for column in results[2].dtype.names:
        assert runs.same_bits(results[3][column], results[2][column]), column
    # the start values took effect: the run is the scenario's (fmpy sums t += h where the
    # master multiplies, hence no more than the rounding of the sampled reference)
    assert np.max(np.abs(results[3]["plant.theta"] - runs.scenario(name, 2)["theta"])) < 1e-9


@pytest.fixture(scope="module")
def containers(tmp_path_factory) -> dict[int, Path]:
    """fmpy's container of the archives of each standard, itself an FMU of that standard."""
    folder = tmp_path_factory.mktemp("container")
    return {fmi: container.build(folder / f"FmpyContainer{fmi}.fmu", fmi=fmi) for fmi in (2, 3)}


# standard -> the container's Linux binary, and the types of its time, its parameter for the
# plant's switching law (an Enumeration inside: FMI 2.0 sets it as an Integer, FMI 3.0 as an
# Int64) and its output sigma; FMI 2.0 declares no time variable
CONTAINER_LAYOUT = {
    2: ("binaries/linux64/container_fmu.so", (None, "Integer", "Integer")),
    3: ("binaries/x86_64-linux/container_fmu.so", ("Float64", "Int64", "Int32")),
}


@pytest.mark.parametrize("fmi", [2, 3])
def test_fmpys_container_is_a_valid_fmu_of_components_of_its_standard(containers, fmi):
    description = read_model_description(str(containers[fmi]))
    assert description.fmiVersion == f"{fmi}.0"
    assert validate_fmu(str(containers[fmi])) == []
    binary, expected_types = CONTAINER_LAYOUT[fmi]
    with zipfile.ZipFile(containers[fmi]) as archive:
        configuration = json.loads(archive.read("resources/container.json"))
        assert binary in archive.namelist()
    assert [c["fmiMajorVersion"] for c in configuration["components"]] == [str(fmi), str(fmi)]
    types = {v.name: v.type for v in description.modelVariables}
    assert tuple(types.get(name) for name in ("time", "plant.switching_law", "plant.sigma")) == expected_types


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize(
    "name, start_values",
    [("paper-with-observer", ()), ("paper-without-observer", WITHOUT_OBSERVER_ARGUMENTS)],
)
def test_fmpys_container_runs_the_masters_loop_bit_for_bit(containers, tmp_path, fmi, name, start_values):
    # The container moves its connections in the master's order (plant outputs to the
    # controller, then u to the plant) after each fixed step of 1 ms, and steps its components
    # at its own clock, which is start + n h (its components' call log shows
    # currentCommunicationPoint = 0.999 at n = 999, where a running sum reaches
    # 0.9990000000000008): the master's t_k = k h. fmpy's own running sum only chooses when to
    # ask for the next 1 ms, so no sample differs, and the CSV (Python's repr) keeps every bit.
    arguments = ["--start-values", *start_values] if start_values else []
    result = fmpy_simulate(containers[fmi], tmp_path / "container.csv", *arguments)
    loop = runs.scenario(name, fmi)
    assert len(result) == len(loop["time"]) == 20_001
    assert runs.same_bits(result["plant.theta"], loop["theta"])
    for outer, signal in (("plant.omega", "omega"), ("plant.f", "f"), ("controller.u", "u"),
                          ("controller.e", "e"), ("controller.s", "s"), ("controller.f_hat", "f_hat")):
        assert runs.same_bits(result[outer], loop[signal]), outer
    assert np.array_equal(result["plant.sigma"], loop["sigma"])


@pytest.mark.parametrize("fmi", [2, 3])
def test_fmpys_container_under_simulate_fmu_runs_the_masters_loop(containers, fmi):
    # fmpy's container applies its connections in order at the same communication point
    # (plant outputs to the controller, then u to the plant) and steps both: the master's order
    result = simulate_fmu(str(containers[fmi]), stop_time=20.0, output_interval=1e-3)
    assert np.max(np.abs(result["plant.theta"] - runs.scenario("paper-with-observer", fmi)["theta"])) < 1e-9
