"""The closed loop in OMSimulator, from dist/ClosedLoop.ssp on its command line, from a Lua
script against its API that connects the two archives, and as dist/ClosedLoop.fmu alone,
against the Gauss-Seidel fmpy master.

OMSimulator's fixed-step master exchanges the values in dependency order after each step
(plant outputs, then the controller's u), which is the master's Gauss-Seidel coupling. Its
result CSV has 12 significant digits and its clock is a running sum of the step, so it
agrees with the master to about 1e-11 rad, not to the last bit."""

import functools
import re
import zipfile

import numpy as np
import pytest

from smc_cosim import master, topology

from .. import runs
from ..archives import ROOT
from ..runners import omsimulator, ssp

# prebuilt beside the checkout (it installs from no registry); like every other importer
# here, a missing one fails the tests rather than skipping them
TOOL = ROOT.parent / "shared" / "tools" / "omsimulator"


# the SSP, the two archives through the Lua API, ClosedLoop.fmu through it, and the FMI 3.0
# ClosedLoop.fmu the same way. (This build's FMI 3.0 import takes the two FMI 3.0 archives
# connected for an algebraic loop and then reads sigma, an Int32, as a Real: "Unknown signal
# plant.sigma"; the FMI 2.0 ones, with the same dependencies, it couples in order.)
WAYS = ["ssp", "lua", "closed-loop-fmu", "closed-loop-fmu-fmi3"]
# what this build prints to stdout for an FMI 3.0 archive, the one line without a level
FMI3_LOADING = "Loading FMI version 3..."
# OMSimulator reads its settings from its own vendor annotation, in the namespace (and with
# the elements) that OMSimulator 3.0 writes when its API exports an SSP
OMS_NAMESPACE = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"


@functools.cache
def run(way):
    if not (TOOL / "bin" / "OMSimulator").is_file():
        pytest.fail(f"OMSimulator is not at {TOOL}: it is expected prebuilt in ../shared/tools/omsimulator")
    runner = {
        "ssp": omsimulator.run_ssp,
        "lua": omsimulator.run_lua,
        "closed-loop-fmu": omsimulator.run_closed_loop_fmu,
        "closed-loop-fmu-fmi3": functools.partial(omsimulator.run_closed_loop_fmu, fmi=3),
    }[way]
    return runner(folder=TOOL)


def test_the_tool_is_where_the_module_looks():
    assert omsimulator.OMSIMULATOR.resolve() == TOOL.resolve()


def test_the_ssd_carries_omsimulator_fixed_step_master():
    with zipfile.ZipFile(ssp.SSP) as archive:
        structure = archive.read("SystemStructure.ssd").decode()
    assert f'xmlns:oms="{OMS_NAMESPACE}"' in structure
    assert re.search(r'<oms:FixedStepMaster description="oms-ma" stepSize="0.001"/>', structure)
    assert structure.count('<ssc:Annotation type="org.openmodelica">') == 2


def test_the_lua_script_has_one_connection_per_connection_of_the_loop():
    script = omsimulator.lua_script(ROOT)
    added = re.findall(
        r'call\("oms_addConnection", "ClosedLoop\.ClosedLoop\.(\w+)\.(\w+)", '
        r'"ClosedLoop\.ClosedLoop\.(\w+)\.(\w+)"\)',
        script,
    )
    assert [tuple(a) for a in added] == list(topology.CONNECTIONS)


@pytest.mark.parametrize("way", WAYS)
def test_omsimulator_agrees_with_the_gauss_seidel_master_at_every_point(way):
    theta = run(way).theta
    assert len(theta) == 20_001
    assert np.max(np.abs(theta - runs.theta("gauss-seidel"))) < 1e-10
    # and it is not the Jacobi ordering of libcosim and ecos
    assert np.max(np.abs(theta - runs.theta("jacobi"))) > 1e-3


@pytest.mark.parametrize("way", WAYS)
def test_omsimulator_prints_only_information(way):
    # our FMUs' log messages would come as "warning:"/"error:" lines ("[fmi2logger] ...",
    # "[fmi3logger] ..."),
    # and any warning or error is followed by its count in an "info:" line
    lines = run(way).lines
    assert lines, "OMSimulator printed nothing"
    assert [line for line in lines if not line.startswith("info:") and line != FMI3_LOADING] == []
    assert not any("logger]" in line or re.search(r"\d+ (warnings|errors)$", line) for line in lines), lines


def test_omsimulator_runs_the_fmi3_closed_loop_exactly_as_the_fmi2_one():
    assert np.array_equal(run("closed-loop-fmu-fmi3").theta, run("closed-loop-fmu").theta)


# the physical plant of eq. (1) over four random modes, set through OMSimulator's API with
# the Integer twin of plant_model (the Enumeration itself works too, but this is the route
# for tools that cannot set one)
PHYSICAL_FOUR_MODES = {
    "plant.plant_model_code": 2,
    "plant.n_modes": 4,
    "controller.n_modes": 4,
    "plant.switching_law_code": 2,
}


def test_omsimulator_runs_the_physical_plant_over_four_random_modes_as_the_master_does():
    if not (TOOL / "bin" / "OMSimulator").is_file():
        pytest.fail(f"OMSimulator is not at {TOOL}: it is expected prebuilt in ../shared/tools/omsimulator")
    run = omsimulator.run_closed_loop_fmu(folder=TOOL, parameters=PHYSICAL_FOUR_MODES)
    plant = {
        name.removeprefix("plant."): value for name, value in PHYSICAL_FOUR_MODES.items() if name.startswith("plant.")
    }
    reference = master.run(plant, {"n_modes": 4})
    assert set(np.unique(reference["sigma"])) == {1, 2, 3, 4}, "the run visits every mode"
    assert np.max(np.abs(run.theta - reference["theta"])) < 1e-10
    assert [line for line in run.lines if not line.startswith("info:")] == []


def test_omsimulator_runs_the_closed_loop_as_model_exchange_under_cvode():
    # ClosedLoop.fmu in a strongly coupled system, CVode at 1e-12: measured 3.4e-10 rad
    run = omsimulator.run_model_exchange(with_controller=False)
    assert [line for line in run.lines if line.startswith(("error", "warning"))] == []
    assert np.max(np.abs(run.theta - runs.theta())) <= 1e-8


def test_omsimulator_runs_the_plant_as_model_exchange_beside_the_co_simulation_controller():
    # the plant in a strongly coupled system under CVode, the controller in the root: 1.1e-3
    # rad from the Gauss-Seidel master, which hands the controller the mode a switch enters
    # at once; through the sc system's connector sigma reaches it a step later (the result
    # file shows the controller's sigma turn 2 at t = 2.001, not 2.0)
    run = omsimulator.run_model_exchange(with_controller=True)
    assert [line for line in run.lines if line.startswith(("error", "warning"))] == []
    assert np.max(np.abs(run.theta - runs.theta())) <= 2e-3
