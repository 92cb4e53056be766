"""Processor-in-the-loop: the plant FMU in this process, the controller as Cortex-M firmware
(firmware/, the smc-controller crate's source) in QEMU, one sample frame each way per step
over semihosting. The same scenario then runs with both FMUs, and the two records of theta
and u must agree bit for bit.

    smc-cosim pil --core m7 --scenario paper-with-observer

The frames are firmware/src/protocol.rs's: a marker, a kind, a length, the payload and a
CRC-32. The firmware answers a malformed frame with an error frame and keeps its state; the
host stops at the first error frame with a message that names the step."""

from __future__ import annotations

import argparse
import json
import shutil
import struct
import subprocess
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import master, scenarios
from .locations import DIST, RESULTS, SCENARIO_FILE, archive
from .topology import COMPONENTS

# QEMU's boards: the Cortex-M7 has a double-precision FPU; the Cortex-M4F computes f64 in
# software
CORES = {
    "m7": ("mps2-an500", "cortex-m7"),
    "m4f": ("mps2-an386", "cortex-m4"),
}
FIRMWARE = DIST / "firmware"
MAGIC = 0xA5
GREETING = "smc-firmware 1;"
OUTPUTS = ("u", "u_demand", "u_saturated", "e", "e_dot", "s", "f_hat", "x_hat", "e_rms", "e_abs_max",
           "u_variation_per_s", "ticks")
ERRORS = {1: "checksum", 2: "length", 3: "kind", 4: "not configured", 5: "value", 6: "step"}


class LinkError(RuntimeError):
    """The firmware refused a frame, or the link broke."""


def image(core: str) -> Path:
    return FIRMWARE / f"smc-firmware-{core}.elf"


class Firmware:
    """The firmware running in QEMU, spoken to in frames over QEMU's standard streams."""

    def __init__(self, core: str, elf: Path | None = None, icount: bool = True):
        elf = elf or image(core)
        if not elf.is_file():
            raise FileNotFoundError(f"{elf} is missing: build the firmware with scripts/main.sh")
        if shutil.which("qemu-system-arm") is None:
            raise FileNotFoundError("qemu-system-arm is missing: apt-get install qemu-system-arm")
        machine, cpu = CORES[core]
        command = ["qemu-system-arm", "-M", machine, "-cpu", cpu, "-nographic", "-monitor", "none",
                   "-serial", "null", "-semihosting-config", "enable=on,target=native", "-kernel", str(elf)]
        # a fixed virtual time per instruction, so that SysTick counts instructions
        if icount:
            command[1:1] = ["-icount", "shift=6"]
        self.process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        kind, payload = self.receive()
        text = payload.decode(errors="replace")
        if kind != "R" or not text.startswith(GREETING):
            self.close()
            raise LinkError(f"the firmware's first frame is {kind!r} {text!r}, not its greeting")
        self.settings = text[len(GREETING):].split(",")

    def send(self, kind: str, payload: bytes) -> None:
        header = kind.encode() + struct.pack("<H", len(payload))
        self.process.stdin.write(bytes([MAGIC]) + header + payload + struct.pack("<I", zlib.crc32(header + payload)))
        self.process.stdin.flush()

    def receive(self) -> tuple[str, bytes]:
        while self._read(1)[0] != MAGIC:
            pass
        header = self._read(3)
        (length,) = struct.unpack("<H", header[1:])
        payload = self._read(length)
        (checksum,) = struct.unpack("<I", self._read(4))
        if zlib.crc32(header + payload) != checksum:
            raise LinkError("a frame from the firmware fails its checksum")
        return chr(header[0]), payload

    def exchange(self, kind: str, payload: bytes, answer: str) -> bytes:
        self.send(kind, payload)
        got, reply = self.receive()
        if got == "E":
            raise LinkError(f"the firmware refused the frame ({ERRORS.get(reply[0], reply[0])}): "
                            f"{reply[1:].decode(errors='replace')}")
        if got != answer:
            raise LinkError(f"the firmware answered {got!r} where {answer!r} was due")
        return reply

    def configure(self, values: dict[str, float]) -> None:
        missing = [name for name in self.settings if name not in values]
        if missing:
            raise LinkError(f"no value for the firmware's settings {', '.join(missing)}")
        self.exchange("C", struct.pack(f"<{len(self.settings)}d", *(values[n] for n in self.settings)), "A")

    def sample(self, *fields: float) -> tuple[float, ...]:
        """`time, theta, omega, sigma, r, r_dot, r_ddot, step` in; OUTPUTS out."""
        return struct.unpack(f"<{len(OUTPUTS)}d", self.exchange("S", struct.pack("<8d", *fields), "O"))

    def footprint(self) -> dict[str, float]:
        stack, nops = struct.unpack("<2d", self.exchange("Q", b"", "F"))
        return {"stack_bytes": stack, "ticks_per_4096_nops": nops}

    def _read(self, count: int) -> bytes:
        data = self.process.stdout.read(count)
        if len(data) < count:
            raise LinkError(f"QEMU closed the link (exit status {self.process.poll()})")
        return data

    def close(self) -> None:
        if self.process.poll() is None:
            self.process.stdin.close()
            try:
                self.process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()


@dataclass
class PilRun:
    signals: dict[str, np.ndarray]
    footprint: dict[str, float]
    instructions: np.ndarray


def controller_settings(controller_values: dict, fmi: int, names: list[str]) -> tuple[dict, dict]:
    """The controller FMU's values of the firmware's settings with `controller_values` set
    (Enumerations and Booleans as numbers), and of its reference inputs."""
    slave = master.Slave(archive(COMPONENTS["controller"], fmi), "controller")
    try:
        slave.initialize(0.0, 1.0, controller_values)
        settings = {name: float(slave.get(name)) for name in names}
        reference = {name: float(slave.get(name)) for name in ("r", "r_dot", "r_ddot")}
    finally:
        slave.free()
    return settings, reference


def run(core: str, plant_values: dict, controller_values: dict, step: float, stop: float, fmi: int = 2,
        elf: Path | None = None) -> PilRun:
    steps = int(round(stop / step))
    firmware = Firmware(core, elf)
    try:
        settings, reference = controller_settings(controller_values, fmi, firmware.settings)
        firmware.configure(settings)
        plant = master.Slave(archive(COMPONENTS["plant"], fmi), "plant")
        try:
            plant.initialize(0.0, stop, plant_values)
            measured = [plant.vr(name) for name in ("theta", "omega")]
            sigma, torque = plant.vr("sigma"), [plant.vr("u")]
            get_real, get_integer = plant.fmu.getReal if fmi == 2 else plant.fmu.getFloat64, \
                plant.fmu.getInteger if fmi == 2 else plant.fmu.getInt32
            set_real = plant.fmu.setReal if fmi == 2 else plant.fmu.setFloat64
            record = np.empty((steps + 1, 3 + len(OUTPUTS)))
            # an instance's time after doStep(t_k, h) is t_k + h, which the controller FMU's
            # reference is computed at; the master's next communication point is (k + 1) h
            now = 0.0
            for k in range(steps + 1):
                t = k * step
                theta, omega = get_real(measured)
                mode = float(get_integer([sigma])[0])
                try:
                    outputs = firmware.sample(now, theta, omega, mode, reference["r"], reference["r_dot"],
                                              reference["r_ddot"], step)
                except LinkError as error:
                    raise LinkError(f"step {k} (t = {t:g} s): {error}") from None
                record[k] = (theta, omega, mode, *outputs)
                if k < steps:
                    set_real(torque, [outputs[0]])
                    plant.do_step(t, step)
                    now = t + step
        finally:
            plant.free()
        footprint = firmware.footprint()
    finally:
        firmware.close()
    names = ("theta", "omega", "sigma", *OUTPUTS)
    signals = {"time": np.arange(steps + 1) * step} | {n: record[:, i] for i, n in enumerate(names)}
    # SysTick's ticks less its own two reads, as instructions
    instructions = signals.pop("ticks") * 4096.0 / footprint["ticks_per_4096_nops"]
    return PilRun(signals, footprint, instructions)


def identical(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and bool(np.all(a.view(np.uint64) == b.view(np.uint64)))


def main(arguments: list[str]) -> None:
    command = argparse.ArgumentParser(
        prog="smc-cosim pil",
        description="Processor-in-the-loop: the plant FMU on the host, the controller as Cortex-M firmware in "
                    "QEMU; then the same scenario with both FMUs, theta and u compared bit for bit.")
    command.add_argument("--core", choices=sorted(CORES), default="m7",
                         help="m7: Cortex-M7 with a double-precision FPU (QEMU mps2-an500); m4f: Cortex-M4F, f64 "
                              "in software (mps2-an386)")
    command.add_argument("--scenario", default="paper-with-observer", help="a scenario of the scenario file")
    command.add_argument("--scenario-file", type=Path, default=SCENARIO_FILE)
    command.add_argument("--stop", type=float, help="the end time, instead of the scenario's")
    command.add_argument("--fmi", type=int, choices=(2, 3), default=2, help="the plant archive's standard")
    command.add_argument("--firmware", type=Path, help="the firmware image, instead of dist/firmware's")
    command.add_argument("--results", type=Path, help="where the records go (default results/pil/CORE/SCENARIO)")
    args = command.parse_args(arguments)
    defined = scenarios.load(args.scenario_file)
    if args.scenario not in defined:
        command.error(f"--scenario: unknown {args.scenario}; defined: {', '.join(defined)}")
    scenario = defined[args.scenario]
    stop = args.stop or scenario.stop
    try:
        pil = run(args.core, dict(scenario.plant), dict(scenario.controller), scenario.step, stop, args.fmi,
                  args.firmware)
    except (FileNotFoundError, LinkError) as error:
        raise SystemExit(f"smc-cosim pil: {error}") from None
    fmus = master.run(dict(scenario.plant), dict(scenario.controller), step=scenario.step, stop=stop, fmi=args.fmi)
    agreement = {name: identical(pil.signals[name], fmus[name]) for name in ("theta", "u")}
    directory = args.results or RESULTS / "pil" / args.core / args.scenario
    directory.mkdir(parents=True, exist_ok=True)
    names = list(pil.signals)
    np.savetxt(directory / "timeseries.csv", np.column_stack([pil.signals[n] for n in names]), delimiter=",",
               header=",".join(names), comments="", fmt="%.17g")
    summary = {
        "core": args.core,
        "scenario": args.scenario,
        "steps": len(pil.instructions),
        "bit_identical_with_the_fmus": agreement,
        "stack_bytes": int(pil.footprint["stack_bytes"]),
        "instructions_per_sample": {"median": float(np.median(pil.instructions)),
                                    "max": float(np.max(pil.instructions))},
    }
    (directory / "pil.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"{args.scenario} on {args.core}: theta {'bit-identical' if agreement['theta'] else 'DIFFERS'}, "
          f"u {'bit-identical' if agreement['u'] else 'DIFFERS'} with the FMU loop over {len(pil.instructions)} "
          f"samples; stack {summary['stack_bytes']} bytes; instructions per sample median "
          f"{summary['instructions_per_sample']['median']:.0f}, max {summary['instructions_per_sample']['max']:.0f}"
          f" -> {directory}")
    if not all(agreement.values()):
        raise SystemExit(1)
