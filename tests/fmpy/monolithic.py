"""An independent monolithic simulation of the paper's sampled-data loop, written from the
paper's equations with numpy/scipy and nothing from this project but the numbers.

At t_k the law (6) computes u_k from theta_k, omega_k, sigma(t_k), r = sin t and f_hat_k.
Over [t_k, t_k + h], with u_k held, the plant (21) and the observer (9)-(11) are linear
systems; each is written as an autonomous system on an augmented state (the plant with
sin t, cos t and 1, the observer with 1) and stepped with scipy.linalg.expm. The plant's
step is split at the switching instants k tau_D inside it.
"""

import numpy as np
from scipy.linalg import expm

A = (6.0, 8.0)
B = (12.0, 15.0)
F_OFFSET = (3.0, 2.0)
F_AMPLITUDE = (0.3, 0.2)


def mode_at(t, tau_d, switching):
    """0 or 1: mode 1 on [2n tau_D, (2n+1) tau_D), mode 2 on the others; right-continuous."""
    if not switching:
        return 0
    return int(np.floor(t / tau_d + 1e-9)) % 2


def plant_step(state, mode, u, t0, dt):
    a, b, f0, f1 = A[mode], B[mode], F_OFFSET[mode], F_AMPLITUDE[mode]
    # y = (theta, omega, sin t, cos t, 1)
    m = np.zeros((5, 5))
    m[0, 1] = 1.0
    m[1, 1], m[1, 2], m[1, 4] = -b, -f1, a * u - f0
    m[2, 3], m[3, 2] = 1.0, -1.0
    y = expm(m * dt) @ np.array([state[0], state[1], np.sin(t0), np.cos(t0), 1.0])
    return y[:2]


def observer_step(f_hat, x_hat, k1, k2, e_dot, r_ddot, omega, u, mode, h):
    a, b = A[mode], B[mode]
    # z = (f_hat, x_hat, 1)
    m = np.array(
        [
            [0.0, -k1, k1 * e_dot],
            [1.0, -k2, k2 * e_dot - a * u + r_ddot + b * omega],
            [0.0, 0.0, 0.0],
        ]
    )
    z = expm(m * h) @ np.array([f_hat, x_hat, 1.0])
    return z[0], z[1]


def simulate(c, k_f, use_observer, switching, h=1e-3, stop=20.0, tau_d=2.0, k1=1200.0, k2=250.0):
    steps = int(round(stop / h))
    theta_omega = np.array([0.0, 0.0])
    f_hat = x_hat = 0.0
    out = {name: np.empty(steps + 1) for name in ("time", "theta", "u", "e", "f", "f_hat")}
    for k in range(steps + 1):
        t = k * h
        mode = mode_at(t, tau_d, switching)
        theta, omega = theta_omega
        r, r_dot, r_ddot = np.sin(t), np.cos(t), -np.sin(t)
        e, e_dot = r - theta, r_dot - omega
        s = c * e + e_dot
        estimate = f_hat if use_observer else 0.0
        u = (c * e_dot + r_ddot + B[mode] * omega + estimate + k_f * np.sign(s)) / A[mode]
        f = F_OFFSET[mode] + F_AMPLITUDE[mode] * np.sin(t)
        for name, value in (("time", t), ("theta", theta), ("u", u), ("e", e), ("f", f), ("f_hat", f_hat)):
            out[name][k] = value
        if k == steps:
            break
        # plant over [t, t + h], split at switching instants strictly inside
        now, end = t, t + h
        while switching:
            boundary = (np.floor(now / tau_d + 1e-9) + 1) * tau_d
            if boundary >= end - 1e-9:
                break
            theta_omega = plant_step(theta_omega, mode_at(now, tau_d, switching), u, now, boundary - now)
            now = boundary
        theta_omega = plant_step(theta_omega, mode_at(now, tau_d, switching), u, now, end - now)
        f_hat, x_hat = observer_step(f_hat, x_hat, k1, k2, e_dot, r_ddot, omega, u, mode, h)
    return out


def metrics(out, stop=20.0):
    late = out["time"] >= 2.0
    return {
        "rms_e_after_2s": float(np.sqrt(np.mean(out["e"][late] ** 2))),
        "max_abs_e_after_2s": float(np.max(np.abs(out["e"][late]))),
        "u_total_variation_per_s": float(np.sum(np.abs(np.diff(out["u"]))) / stop),
        "max_abs_u": float(np.max(np.abs(out["u"]))),
        "rms_f_error_after_2s": float(np.sqrt(np.mean((out["f"] - out["f_hat"])[late] ** 2))),
        "steps": len(out["time"]) - 1,
    }
