"""Processor-in-the-loop (smc_cosim.pil): the controller as Cortex-M7 and Cortex-M4F firmware
under QEMU against the plant FMU, bit for bit the loop of the two FMUs; the link's framing
and its refusals; the firmware's footprint."""

import re
import shutil
import struct
import subprocess

import numpy as np
import pytest

from smc_cosim import master, pil, scenarios

CORES = ("m7", "m4f")
SCENARIOS = ("paper-with-observer", "super-twisting-with-observer")


@pytest.fixture(scope="module")
def defined():
    return scenarios.load()


def firmware_image(core: str):
    path = pil.image(core)
    if not path.is_file():
        pytest.fail(f"{path} is missing: scripts/lib.sh's build_firmware builds it")
    return path


@pytest.mark.parametrize("scenario", SCENARIOS)
@pytest.mark.parametrize("core", CORES)
def test_the_firmware_in_the_loop_gives_the_fmu_loops_theta_and_u_bit_for_bit(core, scenario, defined):
    chosen = defined[scenario]
    run = pil.run(core, dict(chosen.plant), dict(chosen.controller), chosen.step, chosen.stop,
                  elf=firmware_image(core))
    fmus = master.run(dict(chosen.plant), dict(chosen.controller), step=chosen.step, stop=chosen.stop)
    assert len(run.signals["theta"]) == 20_001
    for name in ("theta", "u", "e", "f_hat"):
        assert pil.identical(run.signals[name], fmus[name]), name
    # the loop tracks: it is the scenario, not two records of zeros
    assert np.max(np.abs(run.signals["theta"])) > 0.9


def sample(time=0.0, theta=0.0, omega=0.0, sigma=1.0, step=1e-3) -> tuple:
    return time, theta, omega, sigma, 0.0, 0.0, 0.0, step


@pytest.fixture
def configured(defined):
    """The m7 firmware configured with the paper scenario's settings, closed afterwards."""
    firmware = pil.Firmware("m7", firmware_image("m7"))
    settings, _ = pil.controller_settings(dict(defined["paper-with-observer"].controller), 2, firmware.settings)
    firmware.configure(settings)
    yield firmware, settings
    firmware.close()


def refusal(firmware: pil.Firmware) -> tuple[int, str]:
    kind, payload = firmware.receive()
    assert kind == "E"
    return payload[0], payload[1:].decode()


def test_malformed_frames_get_error_frames_and_the_firmware_keeps_its_state(configured, defined):
    firmware, settings = configured
    samples = [sample(k * 1e-3, theta=0.01 * k, omega=0.1, sigma=1.0 + (k >= 5)) for k in range(10)]
    for fields in samples[:5]:
        firmware.sample(*fields)
    # a flipped payload byte, an unknown kind, a short payload, an overlong length, a mode
    # that does not exist, a NaN setting: each refused with its code
    header = b"S" + struct.pack("<H", 64)
    payload = struct.pack("<8d", *samples[5])
    checksum = struct.pack("<I", pil.zlib.crc32(header + payload))
    corrupted = bytearray(payload)
    corrupted[9] ^= 0x40
    firmware.process.stdin.write(bytes([pil.MAGIC]) + header + bytes(corrupted) + checksum)
    firmware.process.stdin.flush()
    assert refusal(firmware) == (1, "the frame's checksum does not match")
    firmware.send("X", b"")
    assert refusal(firmware)[0] == 3
    firmware.send("S", payload[:40])
    assert refusal(firmware)[0] == 2
    firmware.process.stdin.write(bytes([pil.MAGIC]) + b"S" + struct.pack("<H", 4000))
    firmware.process.stdin.flush()
    assert refusal(firmware)[0] == 2
    # the overlong frame's bytes are skipped up to the next marker
    firmware.send("S", struct.pack("<8d", *sample(sigma=9.0)))
    assert refusal(firmware) == (5, "sigma is not a mode 1 to 8")
    nan = dict(settings, c=float("nan"))
    with pytest.raises(pil.LinkError, match="value"):
        firmware.configure(nan)
    after = [firmware.sample(*fields) for fields in samples[5:]]

    fresh = pil.Firmware("m7", firmware_image("m7"))
    try:
        fresh.configure(settings)
        uninterrupted = [fresh.sample(*fields) for fields in samples][5:]
    finally:
        fresh.close()
    # the outputs but SysTick's count, which the refused frames do not touch either
    assert [a[:-1] for a in after] == [u[:-1] for u in uninterrupted]


def test_the_host_stops_at_a_refused_sample_and_names_the_step(defined, monkeypatch):
    chosen = defined["paper-with-observer"]
    sent = pil.Firmware.send
    count = {"samples": 0}

    def corrupting(self, kind, payload):
        if kind == "S":
            count["samples"] += 1
            if count["samples"] == 8:
                payload = payload[:-1] + bytes([payload[-1] ^ 1])
                header = kind.encode() + struct.pack("<H", len(payload))
                self.process.stdin.write(bytes([pil.MAGIC]) + header + payload + b"\0\0\0\0")
                self.process.stdin.flush()
                return
        sent(self, kind, payload)

    monkeypatch.setattr(pil.Firmware, "send", corrupting)
    with pytest.raises(pil.LinkError, match=r"^step 7 \(t = 0\.007 s\): the firmware refused the frame "
                                            r"\(checksum\)"):
        pil.run("m7", dict(chosen.plant), dict(chosen.controller), chosen.step, 0.05, elf=firmware_image("m7"))


@pytest.mark.parametrize("core", CORES)
def test_the_footprint_is_a_few_kib_of_stack_and_the_m7_needs_fewer_instructions(core, defined):
    chosen = defined["paper-with-observer"]
    run = pil.run(core, dict(chosen.plant), dict(chosen.controller), chosen.step, 0.2, elf=firmware_image(core))
    # the painted stack: touched, and far below the board's RAM
    assert 512 < run.footprint["stack_bytes"] < 16 * 1024
    # SysTick under -icount: a calibration of 4,096 nops, and counts that vary per sample
    assert run.footprint["ticks_per_4096_nops"] > 0
    median = np.median(run.instructions)
    bounds = {"m7": (200, 5_000), "m4f": (5_000, 100_000)}[core]
    assert bounds[0] < median < bounds[1]


@pytest.mark.parametrize("core", CORES)
def test_the_m7_image_computes_f64_in_its_fpu_and_the_m4f_image_in_software(core):
    """The M7 build (target-cpu cortex-m7) holds double-precision FPU instructions and no call
    to the run-time's software doubles; the M4F build, whose FPU is single-precision only,
    the other way round."""
    objdump = shutil.which("llvm-objdump-22")
    if objdump is None:
        pytest.fail("llvm-objdump-22 is missing: apt-get install llvm-22")
    listing = subprocess.run([objdump, "-d", "--mcpu=cortex-m7", str(firmware_image(core))], capture_output=True,
                             text=True, check=True).stdout
    hardware = len(re.findall(r"\tv(?:mul|add|sub|div|mla|mls|fma)\.f64\t", listing))
    software = len(re.findall(r"<__aeabi_d(?:mul|add|sub|div)>", listing))
    if core == "m7":
        assert hardware > 50 and software == 0, (hardware, software)
    else:
        assert hardware == 0 and software > 50, (hardware, software)
