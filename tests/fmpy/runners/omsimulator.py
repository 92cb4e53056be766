"""The closed loop in OMSimulator (OpenModelica's FMI/SSP co-simulation engine), two ways:
dist/ClosedLoop.ssp from its command line, and a Lua script against its API that builds
the loop from the two FMUs and smc_cosim.topology.CONNECTIONS.

OMSimulator is prebuilt outside the repository, at ../shared/tools/omsimulator. Its
fixed-step master (oms-ma) steps every FMU, then moves the values along the connections in
dependency order: plant outputs, controller inputs, u (direct feedthrough), plant input.
For this loop that is the master's Gauss-Seidel coupling.

What its command line does with an SSP, in this build (OMSimulator 3.0.0-114):
- the step is the one in the SSD's oms:FixedStepMaster; --stepSize does not change it;
- --intervals is read and never used; which points reach the result file is the model's
  loggingInterval (0 in the SSD: every communication point);
- --stopTime (default 1 s) replaces the SSD's stopTime, so it must be given;
- --tempDir is only stored in $HOME/.omsimulator/settings.json; the temporary files go to
  the current directory, so each run here has its own directory, which is also HOME.

The result CSV has two rows per communication point, one after the step and one after the
exchange (OMSimulator's "events"), with 12 significant digits."""

from __future__ import annotations

import os
import subprocess
import tempfile
import time as clock
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smc_cosim import topology
from smc_cosim.locations import ROOT, archive

from .ssp import SSP, STEP

OMSIMULATOR = ROOT.parent / "shared" / "tools" / "omsimulator"
COMPONENTS = {name: archive(model) for name, model in topology.COMPONENTS.items()}
CONNECTIONS = topology.CONNECTIONS
# the model and its root system, named as the SSD names them, so both ways write the same
# column names
MODEL = "ClosedLoop"
SYSTEM = f"{MODEL}.ClosedLoop"
THETA = f"{SYSTEM}.plant.theta"


@dataclass
class Run:
    theta: np.ndarray  # at every communication point t_k = k h, from 0 to stop
    lines: list[str]  # every line OMSimulator printed, stdout and stderr in order
    seconds: float  # wall time of the OMSimulator process


def executable(folder: Path = OMSIMULATOR) -> Path:
    path = folder / "bin" / "OMSimulator"
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: OMSimulator is expected prebuilt in {folder}")
    return path


class _Name(str):
    """A Lua identifier (one of OMSimulator's constants), written as is."""


def _setter(value) -> str:
    """The OMSimulator API function that sets a value of this Python type."""
    if isinstance(value, bool):
        return "oms_setBoolean"
    return "oms_setInteger" if isinstance(value, int) else "oms_setReal"


def _lua_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, _Name):
        return str(value)
    if isinstance(value, (str, Path)):
        escaped = str(value).replace("\\", "\\\\").replace('"', '\\"')
        return f'"{escaped}"'
    return repr(value)


def lua_script(
    work: Path,
    result_file: str = "theta.csv",
    step: float = STEP,
    stop: float = 20.0,
    components: dict[str, Path] = COMPONENTS,
    connections=CONNECTIONS,
    parameters: dict[str, object] | None = None,
) -> str:
    """The loop as OMSimulator API calls; each call's status is checked, so that a refused
    call ends the script with an error (and OMSimulator with exit code 1). With
    `components={"loop": ClosedLoop.fmu}` and no connections it runs the one-archive loop.
    `parameters` maps `<component>.<variable>` to a value, set after instantiation by
    oms_setBoolean, oms_setInteger or oms_setReal after the value's type."""

    def call(function: str, *arguments) -> str:
        return f"call({_lua_value(function)}, {', '.join(_lua_value(a) for a in arguments)})"

    calls = [
        call("oms_setTempDirectory", work / "temp"),
        call("oms_setWorkingDirectory", work),
        call("oms_newModel", MODEL),
        call("oms_addSystem", SYSTEM, _Name("oms_system_wc")),
        *(call("oms_addSubModel", f"{SYSTEM}.{name}", fmu) for name, fmu in components.items()),
        *(
            call("oms_addConnection", f"{SYSTEM}.{source}.{output}", f"{SYSTEM}.{target}.{input_}")
            for source, output, target, input_ in connections
        ),
        call("oms_setFixedStepSize", SYSTEM, step),
        call("oms_setStartTime", MODEL, 0.0),
        call("oms_setStopTime", MODEL, stop),
        # every communication point, as in the SSD
        call("oms_setLoggingInterval", MODEL, 0.0),
        call("oms_setResultFile", MODEL, result_file, 1),
        call("oms_instantiate", MODEL),
        *(call(_setter(value), f"{SYSTEM}.{name}", value) for name, value in (parameters or {}).items()),
        call("oms_initialize", MODEL),
        call("oms_simulate", MODEL),
        call("oms_terminate", MODEL),
        call("oms_delete", MODEL),
    ]
    return (
        "-- the closed loop built by tests.fmpy.runners.omsimulator from smc_cosim.topology.CONNECTIONS\n"
        "local function call(name, ...)\n"
        "  local status = _G[name](...)\n"
        "  if status ~= oms_status_ok then\n"
        '    error(name .. " returned status " .. tostring(status))\n'
        "  end\n"
        "end\n\n" + "\n".join(calls) + "\n"
    )


def _omsimulator(arguments: list[str], work: Path, folder: Path) -> tuple[list[str], float]:
    # HOME is the run's own directory: OMSimulator reads (and, for some flags, writes) its
    # settings in $HOME/.omsimulator
    environment = {**os.environ, "HOME": str(work)}
    began = clock.perf_counter()
    process = subprocess.run(
        [str(executable(folder)), *arguments],
        cwd=work,
        env=environment,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=300,
    )
    seconds = clock.perf_counter() - began
    lines = process.stdout.splitlines()
    if process.returncode != 0:
        raise RuntimeError(f"OMSimulator {' '.join(arguments)} exited with {process.returncode}:\n" + process.stdout)
    return lines, seconds


def read_theta(path: Path, step: float = STEP, stop: float = 20.0, column: str = THETA) -> np.ndarray:
    """theta at each communication point from an OMSimulator result CSV."""
    with open(path) as csv:
        header = [name.strip().strip('"') for name in csv.readline().split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=(0, header.index(column)), ndmin=2)
    times, theta = data[:, 0], data[:, 1]
    first = np.r_[True, times[1:] != times[:-1]]
    last = np.r_[times[1:] != times[:-1], True]
    # the rows of one point differ only in the values the exchange set; theta is an output,
    # set by the step alone
    if not np.array_equal(theta[first], theta[last]):
        raise ValueError(f"{path}: theta changes between the rows of one communication point")
    steps = int(round(stop / step))
    times = times[last]
    if len(times) != steps + 1 or np.max(np.abs(times - step * np.arange(len(times)))) > 1e-9:
        raise ValueError(f"{path}: {len(times)} communication points, not the {steps + 1} of 0:{step}:{stop}")
    return theta[last]


def run_ssp(path: Path = SSP, stop: float = 20.0, folder: Path = OMSIMULATOR) -> Run:
    """`OMSimulator --stopTime=20 --stepSize=0.001 --intervals=20000 --resultFile=r.csv
    ClosedLoop.ssp` in a directory of its own. The step comes from the SSD (see the module
    docstring for what each flag does); the flags are the ones a user would type."""
    steps = int(round(stop / STEP))
    with tempfile.TemporaryDirectory(prefix="omsimulator-") as work:
        work = Path(work)
        arguments = [f"--stopTime={stop!r}", f"--stepSize={STEP!r}", f"--intervals={steps}", "--resultFile=r.csv"]
        lines, seconds = _omsimulator([*arguments, str(Path(path).resolve())], work, folder)
        theta = read_theta(work / "r.csv", STEP, stop)
    return Run(theta, lines, seconds)


def run_lua(step: float = STEP, stop: float = 20.0, folder: Path = OMSIMULATOR) -> Run:
    """lua_script, run by `OMSimulator script.lua` in a directory of its own."""
    return _run_script(lua_script, step, stop, folder, THETA)


def run_closed_loop_fmu(
    step: float = STEP,
    stop: float = 20.0,
    folder: Path = OMSIMULATOR,
    fmi: int = 2,
    parameters: dict[str, object] | None = None,
) -> Run:
    """ClosedLoop.fmu of FMI `fmi` alone, as the one submodel `loop`, through the same API
    calls, with `parameters` of ClosedLoop.fmu by its own names (`plant.n_modes`)."""
    fmu = archive("ClosedLoop", fmi)
    prefixed = {f"loop.{name}": value for name, value in (parameters or {}).items()}

    def script(work, result_file, step, stop):
        return lua_script(work, result_file, step, stop, components={"loop": fmu}, connections=(), parameters=prefixed)

    return _run_script(script, step, stop, folder, f"{SYSTEM}.loop.plant.theta")


def _run_script(script, step: float, stop: float, folder: Path, column: str) -> Run:
    with tempfile.TemporaryDirectory(prefix="omsimulator-") as work:
        work = Path(work)
        path = work / "closed_loop.lua"
        path.write_text(script(work, "theta.csv", step, stop))
        lines, seconds = _omsimulator([str(path)], work, folder)
        theta = read_theta(work / "theta.csv", step, stop, column)
    return Run(theta, lines, seconds)


def model_exchange_script(work: Path, result_file: str, stop: float, with_controller: bool) -> str:
    """Model Exchange in OMSimulator: an FMU of that interface goes in a strongly coupled
    system (oms_system_sc, here with CVode at 1e-12) inside the weakly coupled root. Either
    ClosedLoop.fmu alone in it, or the plant in it and the co-simulation controller in the
    root beside it, connected through the sc system's connectors. OMSimulator starts an
    Integer connector at 0, which the controller refuses as a mode, so `sigma`'s starts at
    the plant's first mode."""

    def call(function: str, *arguments) -> str:
        return f"call({_lua_value(function)}, {', '.join(_lua_value(a) for a in arguments)})"

    sc = f"{SYSTEM}.sc"
    if with_controller:
        parts = [
            call("oms_addSubModel", f"{sc}.plant", archive("SwitchedManipulator")),
            call("oms_addSubModel", f"{SYSTEM}.controller", archive("SmcDoController")),
        ]
        signals = {"theta": "real", "omega": "real", "sigma": "integer"}
        for name, kind in signals.items():
            parts += [
                call(
                    "oms_addConnector", f"{sc}.{name}", _Name("oms_causality_output"), _Name(f"oms_signal_type_{kind}")
                ),
                call("oms_addConnection", f"{sc}.plant.{name}", f"{sc}.{name}"),
                call("oms_addConnection", f"{sc}.{name}", f"{SYSTEM}.controller.{name}"),
            ]
        parts += [
            call("oms_addConnector", f"{sc}.u", _Name("oms_causality_input"), _Name("oms_signal_type_real")),
            call("oms_addConnection", f"{SYSTEM}.controller.u", f"{sc}.u"),
            call("oms_addConnection", f"{sc}.u", f"{sc}.plant.u"),
        ]
        starts = [call("oms_setInteger", f"{sc}.sigma", 1)]
    else:
        parts = [call("oms_addSubModel", f"{sc}.loop", archive("ClosedLoop"))]
        starts = []
    calls = [
        call("oms_setTempDirectory", work / "temp"),
        call("oms_setWorkingDirectory", work),
        call("oms_newModel", MODEL),
        call("oms_addSystem", SYSTEM, _Name("oms_system_wc")),
        call("oms_addSystem", sc, _Name("oms_system_sc")),
        *parts,
        call("oms_setSolver", sc, _Name("oms_solver_sc_cvode")),
        call("oms_setTolerance", sc, 1e-12),
        call("oms_setFixedStepSize", SYSTEM, STEP),
        call("oms_setStartTime", MODEL, 0.0),
        call("oms_setStopTime", MODEL, stop),
        call("oms_setLoggingInterval", MODEL, STEP),
        call("oms_setResultFile", MODEL, result_file, 1),
        call("oms_instantiate", MODEL),
        *starts,
        call("oms_initialize", MODEL),
        call("oms_simulate", MODEL),
        call("oms_terminate", MODEL),
        call("oms_delete", MODEL),
    ]
    return (
        "local function call(name, ...)\n"
        "  local status = _G[name](...)\n"
        "  if status ~= oms_status_ok then\n"
        '    error(name .. " returned status " .. tostring(status))\n'
        "  end\n"
        "end\n\n" + "\n".join(calls) + "\n"
    )


def run_model_exchange(with_controller: bool, stop: float = 20.0, folder: Path = OMSIMULATOR) -> Run:
    """model_exchange_script by `OMSimulator script.lua`; theta at every millisecond (the
    last row where an event repeats an instant)."""
    column = f"{SYSTEM}.sc.plant.theta" if with_controller else f"{SYSTEM}.sc.loop.plant.theta"
    with tempfile.TemporaryDirectory(prefix="omsimulator-") as work:
        work = Path(work)
        path = work / "model_exchange.lua"
        path.write_text(model_exchange_script(work, "theta.csv", stop, with_controller))
        lines, seconds = _omsimulator([str(path)], work, folder)
        with open(work / "theta.csv") as csv:
            header = [name.strip().strip('"') for name in csv.readline().split(",")]
        data = np.loadtxt(work / "theta.csv", delimiter=",", skiprows=1, usecols=(0, header.index(column)), ndmin=2)
    last = {}
    for i, t in enumerate(data[:, 0]):
        if abs(t / STEP - round(t / STEP)) < 1e-6:
            last[round(t / STEP)] = i
    steps = int(round(stop / STEP))
    return Run(data[[last[k] for k in range(steps + 1)], 1], lines, seconds)
