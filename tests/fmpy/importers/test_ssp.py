"""dist/ClosedLoop.ssp in the engines that read SSP 1.0 here, against the fmpy master
(OMSimulator's runs are in test_omsimulator.py), and the SSP's variants that the packager
writes (`fmu-package ssp --set`).

libcosim, ecos and fmpy's SSP runner move values along the connections Jacobi-style: every
output is read before any input is set, so the controller's u at t_k is computed from the
measurements of t_(k-1). The master reproduces that ordering with coupling="jacobi" for the
comparison."""

import zipfile

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from .. import runs
from ..runners import ssp

ENGINES = {"libcosim": ssp.run_libcosim, "ecos": ssp.run_ecos, "fmpy": ssp.run_fmpy}
# the parameter set's name that the user guide gives ecos users, init(parameter_set="initialValues")
PARAMETER_SET = "initialValues"


def test_ssp_holds_the_system_structure_the_plant_parameters_and_both_fmus():
    with zipfile.ZipFile(ssp.SSP) as archive:
        assert set(archive.namelist()) == {
            "SystemStructure.ssd",
            "resources/plant.ssv",
            "resources/SwitchedManipulator.fmu",
            "resources/SmcDoController.fmu",
        }
        structure = archive.read("SystemStructure.ssd").decode()
        plant = archive.read("resources/plant.ssv").decode()
    assert 'version="1.0"' in structure
    assert structure.count("<ssd:Connection ") == 4
    assert '<ssd:ParameterBinding source="resources/plant.ssv"/>' in structure
    # the knob is there, at the FMU's default (the Enumeration switching_law decides)
    assert f'name="{PARAMETER_SET}"' in plant and ssp.parameter_set() == PARAMETER_SET
    assert '<ssv:Parameter name="switching_law_code"><ssv:Integer value="0"/></ssv:Parameter>' in plant


def test_the_ssd_is_valid_ssp_1_0():
    # fmpy validates it against the SSP 1.0 schemas (and the .ssv with it)
    from fmpy.ssp.ssd import read_ssd

    system = read_ssd(str(ssp.SSP)).system
    assert [c.name for c in system.elements] == ["plant", "controller"]


@pytest.mark.parametrize("engine", ENGINES.values(), ids=ENGINES.keys())
def test_engine_runs_the_ssp_and_agrees_with_the_master_in_the_same_ordering(engine):
    theta = engine()
    assert len(theta) == 20_001
    assert np.max(np.abs(theta - runs.theta("jacobi"))) < 1e-9


def test_the_ordering_matters_for_this_loop():
    difference = np.max(np.abs(runs.theta("jacobi") - runs.theta("gauss-seidel")))
    assert difference > 1e-3


@pytest.fixture(scope="module")
def random_law_ssp(tmp_path_factory):
    """The SSP a libcosim user makes for the random law: only resources/plant.ssv changes."""
    return ssp.build(tmp_path_factory.mktemp("ssp") / "random.ssp", {"plant.switching_law_code": 2})


@pytest.mark.parametrize("engine", ENGINES.values(), ids=ENGINES.keys())
def test_switching_law_code_in_the_ssp_chooses_the_random_law(engine, random_law_ssp):
    theta = engine(random_law_ssp)
    assert np.max(np.abs(theta - runs.theta("jacobi", "random"))) < 1e-9
    assert np.max(np.abs(theta - runs.theta("jacobi", "periodic"))) > 1e-3


def test_libcosim_reports_theta_at_the_start_time(tmp_path):
    # theta(0) comes from libcosim (its observer's step 0), not from the runner
    path = ssp.build(tmp_path / "start.ssp", {"plant.theta_start": 0.25})
    theta = ssp.run_libcosim(path, stop=0.01)
    assert len(theta) == 11
    assert theta[0] == 0.25
    assert theta[1] != 0.25


def test_an_enumeration_cannot_go_into_the_ssp(tmp_path):
    # libcosim reads no ssv:Enumeration; the Integer switching_law_code stands in for it
    refused = ssp.package(tmp_path / "enumeration.ssp", {"plant.switching_law": 2})
    assert refused.returncode != 0
    assert "switching_law_code" in refused.stderr, refused.stderr


def test_fmpy_runner_alone_pushes_zero_into_sigma_before_the_first_exchange(capfd, monkeypatch, tmp_path):
    """Why run_fmpy needs fmpy_initial_exchange: simulate_ssp starts every connector at 0.0
    and sets the inputs from the connectors before the first fmi2DoStep, so the controller
    is handed sigma = 0, outside its declared [1, 8], whatever the SSD says. If a later fmpy
    exchanges the initial outputs first, this test fails and run_fmpy can drop the shim."""
    import tempfile

    from fmpy.ssp.simulation import simulate_ssp

    # the failed run leaves its extracted archives behind: in tmp_path, not in /tmp
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    with pytest.raises(FMICallException, match="fmi2SetInteger"):
        simulate_ssp(str(ssp.SSP), stop_time=0.01, step_size=1e-3)
    assert "refused sigma = 0 is outside its declared range [1, 8]" in capfd.readouterr().out
