"""An independent monolithic simulation of the paper's sampled-data loop, written from the
paper's equations with numpy/scipy and nothing from this project but the numbers.

At t_k the law (6) computes u_k from theta_k, omega_k, sigma(t_k), r = sin t and f_hat_k.
Over [t_k, t_k + h], with u_k held, the plant (21) and the observer (9)-(11) are linear
systems; each is written as an autonomous system on an augmented state (the plant with
sin t, cos t, 1 and the held u, the observer with the held e' and the held rest of its
input) and stepped with scipy.linalg.expm. The held values sit in the state, not in the
matrix, so each matrix exponential depends only on the mode and the step length and is
computed once. The plant's step is split at the switching instants k tau_D inside it.

Beyond the paper (issue 11): the reaching law R(s) in place of k_f sgn(s) (sign,
saturation, tanh, exponential, super-twisting), a rate limit and bounds on the applied u,
the observer's x_hat started at the measured e', and one held estimate per mode.
"""

import functools

import numpy as np
from scipy.linalg import expm

A = (6.0, 8.0)
B = (12.0, 15.0)
F_OFFSET = (3.0, 2.0)
F_AMPLITUDE = (0.3, 0.2)
# "no limit": the largest finite double, as the controller's start values
NO_LIMIT = float(np.finfo(np.float64).max)

REACHING_LAWS = ("sign", "saturation", "tanh", "exponential", "super_twisting")
OBSERVER_INITS = ("zero", "measured")
OBSERVER_MODES = ("single", "per_mode")


def mode_at(t, tau_d, switching):
    """0 or 1: mode 1 on [2n tau_D, (2n+1) tau_D), mode 2 on the others; right-continuous."""
    if not switching:
        return 0
    return int(np.floor(t / tau_d + 1e-9)) % 2


@functools.cache
def plant_propagator(a, b, f0, f1, dt):
    """exp(M dt) for y = (theta, omega, sin t, cos t, 1, u) with u held:
    theta' = omega, omega' = -b omega + a u - f0 - f1 sin t."""
    m = np.zeros((6, 6))
    m[0, 1] = 1.0
    m[1, 1], m[1, 2], m[1, 4], m[1, 5] = -b, -f1, -f0, a
    m[2, 3], m[3, 2] = 1.0, -1.0
    return expm(m * dt)


def plant_step(state, mode, u, t0, dt, f_offset=F_OFFSET, f_amplitude=F_AMPLITUDE):
    propagator = plant_propagator(A[mode], B[mode], f_offset[mode], f_amplitude[mode], dt)
    y = propagator @ np.array([state[0], state[1], np.sin(t0), np.cos(t0), 1.0, u])
    return y[:2]


@functools.cache
def observer_propagator(k1, k2, h):
    """exp(M h) for z = (f_hat, x_hat, e', w) with e' and w = -a_i u + r'' + b_i omega held:
    f_hat' = k1 (e' - x_hat), x_hat' = f_hat - k2 x_hat + k2 e' + w (eqs. 9-11)."""
    m = np.array(
        [
            [0.0, -k1, k1, 0.0],
            [1.0, -k2, k2, 1.0],
            [0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0],
        ]
    )
    return expm(m * h)


def observer_step(f_hat, x_hat, k1, k2, e_dot, r_ddot, omega, u, mode, h):
    a, b = A[mode], B[mode]
    z = observer_propagator(k1, k2, h) @ np.array([f_hat, x_hat, e_dot, -a * u + r_ddot + b * omega])
    return z[0], z[1]


def reaching_term(law, s, k_f, phi, q, st_alpha, v):
    """R(s) of the law u = (c e' + r'' + b_i omega + f_hat + R(s)) / a_i; v is the
    super-twisting integral term v_k."""
    if law == "sign":
        return k_f * np.sign(s)
    if law == "saturation":
        return k_f * min(1.0, max(-1.0, s / phi))
    if law == "tanh":
        return k_f * np.tanh(s / phi)
    if law == "exponential":
        return k_f * np.sign(s) + q * s
    if law == "super_twisting":
        return st_alpha * np.sqrt(abs(s)) * np.sign(s) + v
    raise ValueError(f"reaching law {law!r}: choose one of {', '.join(REACHING_LAWS)}")


RECORDED = ("time", "theta", "u", "e", "f", "f_hat", "u_demand", "u_saturated", "x_hat", "f_hat_running", "sigma")


def simulate(
    c,
    k_f,
    use_observer,
    switching,
    h=1e-3,
    stop=20.0,
    tau_d=2.0,
    k1=1200.0,
    k2=250.0,
    reaching_law="sign",
    phi=0.05,
    q=0.0,
    st_alpha=1.5,
    st_beta=1.1,
    u_min=-NO_LIMIT,
    u_max=NO_LIMIT,
    du_max=NO_LIMIT,
    observer_init="zero",
    observer_mode="single",
    f_hat_start=0.0,
    x_hat_start=0.0,
    f_offset=F_OFFSET,
    f_amplitude=F_AMPLITUDE,
):
    """The loop sampled at t_k = k h. Records at every t_k: u the applied (limited) torque,
    u_demand the law's, u_saturated = (u != u_demand), f_hat the estimate the law uses,
    x_hat the observer's x_hat, f_hat_running the running observer's f_hat as propagated
    into t_k (before a per-mode swap; in the single mode it is f_hat), sigma = 1 or 2."""
    if observer_init not in OBSERVER_INITS:
        raise ValueError(f"observer_init {observer_init!r}: choose one of {', '.join(OBSERVER_INITS)}")
    if observer_mode not in OBSERVER_MODES:
        raise ValueError(f"observer_mode {observer_mode!r}: choose one of {', '.join(OBSERVER_MODES)}")
    steps = int(round(stop / h))
    theta_omega = np.array([0.0, 0.0])
    f_hat, x_hat = f_hat_start, x_hat_start
    held = {}  # per_mode: the f_hat each mode's observer had when the loop left it
    previous_mode = None  # the mode of the previous step
    v = 0.0  # super-twisting integral term
    u_previous = t_previous = None
    out = {name: np.empty(steps + 1) for name in RECORDED}
    out["u_saturated"] = np.empty(steps + 1, dtype=bool)
    for k in range(steps + 1):
        t = k * h
        mode = mode_at(t, tau_d, switching)
        theta, omega = theta_omega
        r, r_dot, r_ddot = np.sin(t), np.cos(t), -np.sin(t)
        e, e_dot = r - theta, r_dot - omega
        s = c * e + e_dot
        f_hat_running = f_hat
        # the output shows the observer's state; a measured start sets it for the first step
        x_hat_shown = x_hat
        if k == 0 and observer_init == "measured":
            x_hat = e_dot
        if observer_mode == "per_mode" and previous_mode is not None and mode != previous_mode:
            # only the active mode's observer runs; e' is continuous, so x_hat carries over
            held[previous_mode] = f_hat
            f_hat = held.get(mode, f_hat_start)
        estimate = f_hat if use_observer else 0.0
        law = reaching_term(reaching_law, s, k_f, phi, q, st_alpha, v)
        u_demand = (c * e_dot + r_ddot + B[mode] * omega + estimate + law) / A[mode]
        if u_previous is None:
            u = u_demand
        else:
            change = du_max * (t - t_previous)
            u = min(max(u_demand, u_previous - change), u_previous + change)
        u = min(max(u, u_min), u_max)
        f = f_offset[mode] + f_amplitude[mode] * np.sin(t)
        recorded = {
            "time": t, "theta": theta, "u": u, "e": e, "f": f, "f_hat": f_hat,
            "u_demand": u_demand, "u_saturated": u != u_demand, "x_hat": x_hat_shown,
            "f_hat_running": f_hat_running, "sigma": mode + 1,
        }
        for name, value in recorded.items():
            out[name][k] = value
        if k == steps:
            break
        # plant over [t, t + h], split at switching instants strictly inside
        now, end = t, t + h
        while switching:
            boundary = (np.floor(now / tau_d + 1e-9) + 1) * tau_d
            if boundary >= end - 1e-9:
                break
            theta_omega = plant_step(theta_omega, mode_at(now, tau_d, switching), u, now, boundary - now,
                                     f_offset, f_amplitude)
            now = boundary
        theta_omega = plant_step(theta_omega, mode_at(now, tau_d, switching), u, now, end - now,
                                 f_offset, f_amplitude)
        # the observer is driven by the applied u, with the inputs of t_k held
        f_hat, x_hat = observer_step(f_hat, x_hat, k1, k2, e_dot, r_ddot, omega, u, mode, h)
        if reaching_law == "super_twisting":
            v = v + h * st_beta * np.sign(s)
        previous_mode, u_previous, t_previous = mode, u, t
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
