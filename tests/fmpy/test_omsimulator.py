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

from conftest import ROOT
from smc_cosim import master, omsimulator, ssp

# prebuilt beside the checkout (it installs from no registry); like every other importer
# here, a missing one fails the tests rather than skipping them
TOOL = ROOT.parent / "shared" / "tools" / "omsimulator"


@functools.cache
def master_theta(coupling):
    return master.run({"switching_law": "periodic"}, {}, coupling=coupling)["theta"]


@functools.cache
def run(way):
    if not (TOOL / "bin" / "OMSimulator").is_file():
        pytest.fail(f"OMSimulator is not at {TOOL}: it is expected prebuilt in ../shared/tools/omsimulator")
    runner = {"ssp": omsimulator.run_ssp, "lua": omsimulator.run_lua, "closed-loop-fmu": omsimulator.run_closed_loop_fmu}[way]
    return runner(folder=TOOL)


def test_the_tool_is_where_the_module_looks():
    assert omsimulator.OMSIMULATOR.resolve() == TOOL.resolve()


def test_the_ssd_carries_omsimulator_fixed_step_master():
    with zipfile.ZipFile(ssp.SSP) as archive:
        structure = archive.read("SystemStructure.ssd").decode()
    assert f'xmlns:oms="{ssp.OMS_NAMESPACE}"' in structure
    assert re.search(r'<oms:FixedStepMaster description="oms-ma" stepSize="0.001"/>', structure)
    assert structure.count('<ssc:Annotation type="org.openmodelica">') == 2


def test_the_lua_script_has_one_connection_per_connection_of_the_loop():
    script = omsimulator.lua_script(ROOT)
    added = re.findall(r'call\("oms_addConnection", "ClosedLoop\.ClosedLoop\.(\w+)\.(\w+)", '
                       r'"ClosedLoop\.ClosedLoop\.(\w+)\.(\w+)"\)', script)
    assert [tuple(a) for a in added] == list(ssp.CONNECTIONS)


@pytest.mark.parametrize("way", ["ssp", "lua", "closed-loop-fmu"])
def test_omsimulator_agrees_with_the_gauss_seidel_master_at_every_point(way):
    theta = run(way).theta
    assert len(theta) == 20_001
    assert np.max(np.abs(theta - master_theta("gauss-seidel"))) < 1e-10
    # and it is not the Jacobi ordering of libcosim and ecos
    assert np.max(np.abs(theta - master_theta("jacobi"))) > 1e-3


@pytest.mark.parametrize("way", ["ssp", "lua", "closed-loop-fmu"])
def test_omsimulator_prints_only_information(way):
    # our FMUs' log messages would come as "warning:"/"error:" lines ("[fmi2logger] ..."),
    # and any warning or error is followed by its count in an "info:" line
    lines = run(way).lines
    assert lines, "OMSimulator printed nothing"
    assert [line for line in lines if not line.startswith("info:")] == []
    assert not any("fmi2logger" in line or re.search(r"\d+ (warnings|errors)$", line) for line in lines), lines
