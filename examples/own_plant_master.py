"""The same plant of your own as own_plant_fmpy.py, with the controller driven through
smc_cosim.master.Slave: variables by name, Enumerations by item name, the archive found in
the checkout or the installed package.

    python examples/own_plant_master.py
"""

import math

from smc_cosim import master

H, STOP = 1e-3, 10.0


def plant(theta: float, omega: float, u: float, t: float) -> tuple[float, float]:
    inertia = 0.15 if t < 5.0 else 0.2
    return omega, (u - 1.2 * omega - 0.5 * math.sin(theta)) / inertia


controller = master.Slave(master.archive("SmcDoController"), "controller")
# a boundary layer against chattering: u varies by 0.76 N.m/s, against 232 with the sign law
controller.initialize(0.0, STOP, {"a1": 1 / 0.175, "b1": 1.2 / 0.175, "k_f": 1.0, "reaching_law": "saturation",
                                  "phi": 0.01})
theta, omega = 0.0, 0.0
for k in range(round(STOP / H)):
    t = k * H
    controller.set("theta", theta)
    controller.set("omega", omega)
    controller.set("sigma", 1)
    u = controller.get("u")
    for _ in range(10):
        d_theta, d_omega = plant(theta, omega, u, t)
        theta, omega, t = theta + 1e-4 * d_theta, omega + 1e-4 * d_omega, t + 1e-4
    controller.do_step(k * H, H)
print(f"rms e after 2 s: {controller.get('e_rms'):.3g} rad, max |e| {controller.get('e_abs_max'):.3g} rad, "
      f"u varies by {controller.get('u_variation_per_s'):.3g} N.m/s")
controller.free()
