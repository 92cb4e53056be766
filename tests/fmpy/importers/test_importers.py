"""The importer matrix, each FMU alone: fmu-manipulation-toolbox's checker, libcosim and
ecos, and ClosedLoop.fmu alone in both engines. (fmpy and the fmi crate run them in
physics/test_simulate_alone.py and tests/fmi-importer; the SSP's loop of the two archives in
each engine is in test_ssp.py.)"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from .. import runs
from ..archives import ARCHIVES, archive
from ..runners.ssp import one_cpu


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize("model", ARCHIVES)
def test_fmu_manipulation_toolbox_check_is_clean(model, fmi):
    fmutool = Path(sys.executable).parent / "fmutool"
    run = subprocess.run([str(fmutool), "-input", str(archive(model, fmi)), "-check"], capture_output=True, text=True)
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    assert f"This FMU seems to be compliant with FMI-{fmi}.0." in output
    assert f"No semantic error against the FMI-{fmi} standard." in output
    assert "ERROR" not in output and "WARNING" not in output, output


def libcosim_alone(model, step_ns, start_values, until_ns, reals=(), integers=()):
    """Runs one FMU alone in libcosim from the given start values; returns the last values
    of the named Real and Integer variables."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    with one_cpu():
        execution = CosimExecution.from_step_size(step_size=step_ns)
        slave = execution.add_local_slave(CosimLocalSlave(fmu_path=str(archive(model)), instance_name="alone"))
        refs = {v.name.decode(): v.reference for v in execution.slave_variables(slave)}
        for name, value in start_values.items():
            execution.real_initial_value(slave, refs[name], value)
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer)
        execution.simulate_until(target_time=until_ns)
        last_reals = observer.last_real_values(slave, [refs[n] for n in reals]) if reals else []
        last_integers = observer.last_integer_values(slave, [refs[n] for n in integers]) if integers else []
    return list(last_reals), list(last_integers)


def test_libcosim_runs_the_plant_alone_to_its_torque_balance():
    # 10 ms steps until 1.9 s (libcosim counts in nanoseconds), still in mode 1
    (omega,), (sigma,) = libcosim_alone(
        "SwitchedManipulator", int(1e7), {"u": 2.0, "f_amplitude1": 0.0}, int(1.9e9),
        reals=["omega"], integers=["sigma"],
    )
    assert sigma == 1
    assert omega == pytest.approx((6 * 2 - 3) / 12, abs=1e-9)


def test_libcosim_runs_the_controller_alone_to_the_law():
    (u, f_hat), _ = libcosim_alone(
        "SmcDoController", int(1e6), {"theta": 0.25, "omega": 0.5}, int(1e8), reals=["u", "f_hat"],
    )
    t = 0.1
    e, e_dot = np.sin(t) - 0.25, np.cos(t) - 0.5
    expected = (2.5 * e_dot - np.sin(t) + 12 * 0.5 + f_hat + 0.25 * np.sign(2.5 * e + e_dot)) / 6
    assert u == pytest.approx(expected, abs=1e-12)


def test_ecos_runs_each_fmu_alone():
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.EcosSimulationStructure import EcosSimulationStructure

    structure = EcosSimulationStructure()
    structure.add_model("plant", str(archive("SwitchedManipulator")))
    structure.add_model("ctrl", str(archive("SmcDoController")))
    with EcosSimulation(structure=structure, step_size=0.01) as simulation:
        simulation.set_real("plant::u", 2.0)
        simulation.set_real("plant::f_amplitude1", 0.0)
        simulation.set_real("ctrl::theta", 0.25)
        simulation.init()
        simulation.step(190)
        omega = simulation.get_real("plant::omega")
        sigma = simulation.get_integer("plant::sigma")
        e = simulation.get_real("ctrl::e")
        t = simulation.get_time()
        simulation.terminate()
    assert sigma == 1
    assert omega == pytest.approx((6 * 2 - 3) / 12, abs=1e-9)
    assert e == pytest.approx(np.sin(t) - 0.25, abs=1e-12)


def test_libcosim_runs_the_closed_loop_fmu_as_the_master_runs_the_two_archives():
    # the loop is inside the one FMU, so libcosim's Jacobi ordering does not enter
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    steps = 20_000
    with one_cpu():
        execution = CosimExecution.from_step_size(step_size=int(1e6))
        slave = execution.add_local_slave(CosimLocalSlave(fmu_path=str(archive("ClosedLoop")), instance_name="loop"))
        theta = next(v.reference for v in execution.slave_variables(slave) if v.name.decode() == "plant.theta")
        observer = CosimObserver.create_time_series(buffer_size=steps + 1)
        execution.add_observer(observer)
        observer.start_time_series(slave, theta, CosimVariableType.REAL)
        execution.step(steps)
        _, numbers, values = observer.time_series_real_samples(slave, theta, from_step=1, sample_count=steps)
    assert list(numbers) == list(range(1, steps + 1))
    assert np.max(np.abs(np.asarray(values) - runs.theta("gauss-seidel")[1:])) < 1e-9


def test_ecos_runs_the_closed_loop_fmu_as_the_master_runs_the_two_archives():
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.EcosSimulationStructure import EcosSimulationStructure

    structure = EcosSimulationStructure()
    structure.add_model("loop", str(archive("ClosedLoop")))
    theta = []
    with EcosSimulation(structure=structure, step_size=1e-3) as simulation:
        simulation.init()
        theta.append(simulation.get_real("loop::plant.theta"))
        for _ in range(20_000):
            simulation.step(1)
            theta.append(simulation.get_real("loop::plant.theta"))
        simulation.terminate()
    assert np.max(np.abs(np.array(theta) - runs.theta("gauss-seidel"))) < 1e-9
