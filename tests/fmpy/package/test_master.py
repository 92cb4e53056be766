"""The master (smc_cosim.master): each archive in the standard it declares, the errors a
caller sees, no extracted archive left behind, its plain fmpy path against its fast one, and
a slave reset and run again, as the sweeps run one instance per worker."""

import re
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from smc_cosim import master


def test_master_rejects_a_run_that_is_not_a_whole_number_of_steps():
    with pytest.raises(ValueError, match="whole number of steps"):
        master.run(step=0.3, stop=1.0)


@pytest.mark.parametrize("fmi", [2, 3])
def test_master_reports_the_users_mistake_not_a_follow_up_error(fmi):
    with pytest.raises(KeyError, match="no variable 'tau_d'"):
        master.run(plant_values={"tau_d": 3.0}, stop=0.01, fmi=fmi)
    with pytest.raises(ValueError, match="the items are periodic, random, external"):
        master.run(plant_values={"switching_law": "sometimes"}, stop=0.01, fmi=fmi)

    # k1 h beyond what the observer can propagate: the first step fails, and that failure,
    # not the refused termination of an instance in state Error, reaches the caller
    with pytest.raises(FMICallException, match=f"fmi{fmi}DoStep failed with status 3") as failure:
        master.run(controller_values={"k1": 1e30}, stop=0.01, fmi=fmi)
    assert failure.value.function == f"fmi{fmi}DoStep"


def test_a_run_leaves_no_extracted_archive_behind_whether_it_succeeds_or_is_refused(tmp_path, monkeypatch):
    extracted = tmp_path / "extracted"
    extracted.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(extracted))
    master.run(stop=0.01)
    assert not any(extracted.iterdir())
    with pytest.raises(FMICallException):
        master.run(controller_values={"c": -1.0}, stop=0.01)
    assert not any(extracted.iterdir())
    # an archive whose library refuses to instantiate it: its GUID is not the binary's
    plant = master.archive("SwitchedManipulator")
    stranger = tmp_path / "SwitchedManipulator.fmu"
    with zipfile.ZipFile(plant) as source, zipfile.ZipFile(stranger, "w") as target:
        for item in source.infolist():
            data = source.read(item)
            if item.filename == "modelDescription.xml":
                data = re.sub(rb'guid="[^"]*"', b'guid="{00000000-0000-0000-0000-000000000000}"', data)
            target.writestr(item, data)
    with pytest.raises(Exception, match="instantiate"):
        master.run(stop=0.01, plant_fmu=stranger)
    assert not any(extracted.iterdir())


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize("coupling", master.COUPLINGS)
def test_the_plain_fmpy_path_gives_the_fast_paths_numbers_bit_for_bit(fmi, coupling):
    values = ({"switching_law": "random", "tau_a": 0.5, "seed": 3}, {"u_max": 1.0})
    fast = master.run(*values, stop=4.0, coupling=coupling, fmi=fmi)
    plain = master.run(*values, stop=4.0, coupling=coupling, fmi=fmi, fast=False)
    assert plain.signals.keys() == fast.signals.keys()
    for signal in fast.signals:
        assert np.array_equal(plain[signal], fast[signal]), signal
    assert np.count_nonzero(np.diff(fast["sigma"])) > 3 and fast["u_saturated"].any()


@pytest.mark.parametrize("fmi, slave_class, getter", [(2, FMU2Slave, "fmi2GetReal"), (3, FMU3Slave, "fmi3GetFloat64")])
def test_the_master_opens_each_archive_in_the_standard_it_declares(fmi, slave_class, getter):
    path = master.archive("SwitchedManipulator", fmi)
    assert read_model_description(str(path)).fmiVersion == f"{fmi}.0"
    slave = master.Slave(path, "plant")
    try:
        assert type(slave.fmu) is slave_class
        assert slave.c_function_name("Get", "theta") == getter
    finally:
        slave.free()


def test_fmi3_sets_an_enumeration_through_int64_which_the_fmu_refuses_as_int32():
    slave = master.Slave(master.archive("SwitchedManipulator", 3), "plant")
    try:
        law = slave.vr("switching_law")
        slave.set("switching_law", "random")
        assert slave.fmu.getInt64([law]) == [2]
        with pytest.raises(FMICallException, match="fmi3SetInt32"):
            slave.fmu.setInt32([law], [1])
    finally:
        slave.free(terminate=False)


# a run of the random law, and one that changes fixed parameters (the mode count) too
FIRST = {"plant.switching_law": "random", "plant.seed": 3, "controller.k_f": 0.5}
SECOND = {"plant.n_modes": 3, "controller.n_modes": 3, "plant.tau_D": 0.7, "controller.c": 3.0}
MEASURED = ["plant.theta", "plant.sigma", "controller.u", "controller.e_rms", "controller.u_variation_per_s"]


def one_step_run(slave: master.Slave, values: dict, grouped: bool = False) -> list:
    """`values` over 2 s in one step, on a slave that may have run before: what MEASURED reads
    after it."""
    if slave.initialized:
        slave.reset()
    slave.initialize(0.0, 2.0, values, grouped=grouped)
    slave.do_step(0.0, 2.0)
    return slave.get_values(MEASURED)


@pytest.mark.parametrize("fmi", [2, 3])
def test_a_reset_slave_runs_new_values_as_a_new_instance_does(fmi):
    path = master.archive("ClosedLoop", fmi)
    fresh = {}
    for name, values in (("first", FIRST), ("second", SECOND)):
        slave = master.Slave(path, name)
        try:
            fresh[name] = one_step_run(slave, values)
            # the values read together are the ones read one by one
            assert fresh[name] == [slave.get(measured) for measured in MEASURED]
        finally:
            slave.free()
    assert fresh["first"] != fresh["second"] and fresh["second"][1] == 3
    again = master.Slave(path, "again")
    try:
        for grouped in (False, True):
            assert one_step_run(again, FIRST, grouped) == fresh["first"]
            assert one_step_run(again, SECOND, grouped) == fresh["second"]
        # a failed step leaves the instance in state Error: a renewed one runs on
        again.reset()
        again.initialize(0.0, 2.0, {"controller.k1": 1e30})
        with pytest.raises(FMICallException, match=f"fmi{fmi}DoStep"):
            again.do_step(0.0, 2.0)
        again.renew()
        assert not again.initialized
        assert one_step_run(again, FIRST, grouped=True) == fresh["first"]
    finally:
        again.free()


def test_slaves_of_one_extracted_archive_share_it_and_leave_it_in_place(tmp_path):
    directory = tmp_path / "extracted"
    extract(str(master.archive("ClosedLoop")), unzipdir=str(directory))
    first, second = (master.Slave(directory, name) for name in ("first", "second"))
    try:
        expected = one_step_run(first, FIRST)
    finally:
        first.free()
    # the library stays loaded for the other instance, the files stay where they were
    try:
        assert one_step_run(second, FIRST) == expected
    finally:
        second.free()
    assert (directory / "modelDescription.xml").is_file()
