"""The controller archive on a plant of your own, written in Python, through fmpy alone.

The plant is a link with gravity and viscous friction whose load changes at t = 5 s; the
controller knows only a nominal inertia and damping (a1 = 1/I, b1 = d/I), and its observer
estimates everything else as the lumped disturbance f (the paper's k_f = 0.25 is too small
for what it leaves of this one: 0.07 rad rms, against 1.8e-4 with k_f = 1). Run from the checkout, after
scripts/main.sh has built dist/:

    python examples/own_plant_fmpy.py [SmcDoController.fmu]
"""

import math
import sys
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

BUILT = Path(__file__).resolve().parents[1] / "dist" / "SmcDoController.fmu"
ARCHIVE = Path(sys.argv[1]) if len(sys.argv) > 1 else BUILT
H, STOP = 1e-3, 10.0


def plant(theta: float, omega: float, u: float, t: float) -> tuple[float, float]:
    """Your model: theta' and omega' under the torque u."""
    inertia = 0.15 if t < 5.0 else 0.2
    return omega, (u - 1.2 * omega - 0.5 * math.sin(theta)) / inertia


description = read_model_description(ARCHIVE)
vr = {v.name: v.valueReference for v in description.modelVariables}
controller = FMU2Slave(guid=description.guid, unzipDirectory=extract(ARCHIVE),
                       modelIdentifier=description.coSimulation.modelIdentifier, instanceName="controller")
controller.instantiate()
controller.setupExperiment(startTime=0.0, stopTime=STOP)
controller.enterInitializationMode()
# the nominal model, and a switching gain above what the observer leaves of this disturbance
controller.setReal([vr["a1"], vr["b1"], vr["k_f"]], [1 / 0.175, 1.2 / 0.175, 1.0])
controller.exitInitializationMode()

theta, omega, squares, samples = 0.0, 0.0, 0.0, 0
for k in range(round(STOP / H)):
    t = k * H
    controller.setReal([vr["theta"], vr["omega"]], [theta, omega])
    controller.setInteger([vr["sigma"]], [1])
    u, e = controller.getReal([vr["u"], vr["e"]])
    if t >= 2.0:
        squares, samples = squares + e * e, samples + 1
    for _ in range(10):  # the plant at 0.1 ms, u held over the controller's 1 ms
        d_theta, d_omega = plant(theta, omega, u, t)
        theta, omega, t = theta + 1e-4 * d_theta, omega + 1e-4 * d_omega, t + 1e-4
    controller.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)

print(f"rms e after 2 s: {math.sqrt(squares / samples):.3g} rad")
controller.terminate()
controller.freeInstance()
