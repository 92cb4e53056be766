"""fmi-sim, the fmi crate's command-line FMI simulator, run on one archive in co-simulation
or Model Exchange.

The binary is the one named by SMC_FMI_SIM (scripts/test.sh builds it and exports the path).
How fmi-sim 0.7 behaves, which shapes the calls here:

- its communication step is the output interval (`--output-interval`); `--step` and `-n` are
  parsed but unused in co-simulation, so the step is given as the output interval; in
  Model Exchange its forward Euler steps by the output interval too;
- `--init-values name=value` sets a start value before fmi2SetupExperiment; inputs can be
  given that way too (they then stay constant) or from a CSV input file (`-i`), whose Real
  columns are interpolated linearly and whose Integer columns are held;
- it prints one "Recorded outputs at time ..." line per row on stdout, which is noise;
- its log lines and the FMU's (the logger callback, at INFO for OK, WARN for Warning, ERROR
  for Error and Fatal) go to stderr through RUST_LOG, with the default "LEVEL [module]
  message" format: the FMU's lines carry the module "logger" through FMI 2.0 and "fmu"
  through FMI 3.0, fmi-sim's own lines their Rust module (fmi_sim, fmi::import, ...). With RUST_LOG unset it logs
  nothing, so the runs here set RUST_LOG=info, and a warning or an error of either shows;
- it ignores the status that fmi2SetReal and friends return, so a start value that the FMU
  refuses shows only as the FMU's ERROR line: Run.problems() is what catches it;
- it exits 1 on --help and --version as well (clap's message goes out as an error).
"""

from __future__ import annotations

import csv
import os
import re
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

ENV = "SMC_FMI_SIM"
# FMI version -> the module that fmi-sim's log record of an FMU's logger callback carries
FMU_LOG_MODULE = {2: "logger", 3: "fmu"}
# a line of fmi-sim's stderr that is neither a warning nor an error
_QUIET_LINE = re.compile(r"^(INFO|DEBUG|TRACE) \[")


def binary() -> Path:
    """The fmi-sim executable named by SMC_FMI_SIM. Missing means the test command did not
    install it: that is a failure, not a reason to skip."""
    value = os.environ.get(ENV)
    if not value:
        pytest.fail(
            f"{ENV} is unset: it must name the fmi-sim binary "
            "(scripts/test.sh builds it with `cargo install fmi-sim` and exports it)"
        )
    path = Path(value)
    if not path.is_file() or not os.access(path, os.X_OK):
        pytest.fail(f"{ENV}={value} is not an executable file: build it with `cargo install fmi-sim`")
    return path


@dataclass
class Run:
    command: list[str]
    columns: dict[str, np.ndarray]
    log: list[str]

    def problems(self) -> list[str]:
        """The stderr lines that are warnings, errors or anything but plain log lines."""
        return [line for line in self.log if not _QUIET_LINE.match(line)]

    def fmu_log(self, fmi: int = 2) -> list[str]:
        """The lines that came through the logger callback of an FMU of FMI `fmi`.0."""
        return [line for line in self.log if f" [{FMU_LOG_MODULE[fmi]}] " in line]


def _text(value) -> str:
    """A start or input value as fmi-sim parses it: repr keeps every bit of a float."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value)


def write_constant_inputs(path: Path, stop: float, inputs: dict) -> None:
    """A CSV input file that holds every named input constant over [0, stop]."""
    with path.open("w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(["time", *inputs])
        for time in (0.0, stop):
            writer.writerow([_text(time), *(_text(v) for v in inputs.values())])


def read_result(path: Path) -> dict[str, np.ndarray]:
    """fmi-sim's result CSV as one float array per column (Booleans as 0 and 1)."""
    with path.open(newline="") as file:
        rows = list(csv.reader(file))
    header, body = rows[0], rows[1:]
    number = {"true": 1.0, "false": 0.0}
    values = np.array([[number[cell] if cell in number else float(cell) for cell in row] for row in body])
    return {name: values[:, k] for k, name in enumerate(header)}


def simulate(
    fmu: Path,
    workdir: Path,
    start_values: dict | None = None,
    inputs: dict | None = None,
    stop: float = 20.0,
    interval: float = 1e-3,
    interface: str = "co-simulation",
) -> Run:
    """Runs `fmu` alone in fmi-sim's `interface` (co-simulation or model-exchange) from 0 to
    `stop` with step `interval`, `start_values` set by --init-values and `inputs` held
    constant from a CSV input file; fails the test if fmi-sim exits non-zero."""
    output = workdir / "fmi-sim-result.csv"
    command = [str(binary()), "--model", str(fmu), "-o", str(output)]
    if inputs:
        input_file = workdir / "fmi-sim-inputs.csv"
        write_constant_inputs(input_file, stop, inputs)
        command += ["-i", str(input_file)]
    command += [interface, "--output-interval", _text(interval), "-s", "0", "-f", _text(stop)]
    for name, value in (start_values or {}).items():
        command += ["--init-values", f"{name}={_text(value)}"]
    # RUST_LOG=info shows the FMU's log and fmi-sim's own, warnings and errors included;
    # RUST_BACKTRACE=0 keeps an error to its message
    environment = dict(os.environ, RUST_LOG="info", RUST_BACKTRACE="0")
    run = subprocess.run(command, capture_output=True, text=True, env=environment, timeout=60)
    if run.returncode != 0:
        pytest.fail(f"fmi-sim exited with {run.returncode}: {' '.join(command)}\n{run.stderr}")
    return Run(command, read_result(output), run.stderr.splitlines())
