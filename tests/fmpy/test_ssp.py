"""dist/ClosedLoop.ssp in the two engines that read SSP 1.0, against the fmpy master.

Both engines move values along the connections Jacobi-style: every output is read before any
input is set, so the controller's u at t_k is computed from the measurements of t_(k-1). The
master reproduces that ordering with coupling="jacobi" for the comparison."""

import functools
import zipfile

import numpy as np
import pytest

from smc_cosim import master, ssp


@functools.cache
def master_theta(coupling):
    return master.run({"switching_law": "periodic"}, {}, coupling=coupling)["theta"]


def test_ssp_holds_the_system_structure_and_both_fmus():
    with zipfile.ZipFile(ssp.SSP) as archive:
        assert set(archive.namelist()) == {
            "SystemStructure.ssd",
            "resources/SwitchedManipulator.fmu",
            "resources/SmcDoController.fmu",
        }
        structure = archive.read("SystemStructure.ssd").decode()
    assert 'version="1.0"' in structure
    assert structure.count("<ssd:Connection ") == 4


@pytest.mark.parametrize("engine", [ssp.run_libcosim, ssp.run_ecos], ids=["libcosim", "ecos"])
def test_engine_runs_the_ssp_and_agrees_with_the_master_in_the_same_ordering(engine):
    theta = engine()
    assert len(theta) == 20_001
    assert np.max(np.abs(theta - master_theta("jacobi"))) < 1e-9


def test_the_ordering_matters_for_this_loop():
    difference = np.max(np.abs(master_theta("jacobi") - master_theta("gauss-seidel")))
    assert difference > 1e-3
