"""Each archive simulated alone with fmpy.simulate_fmu and an input signal, against physics
worked out here by hand."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from ..archives import archive

H = 1e-3


def constant_inputs(stop, **values):
    """A structured input table holding every named input constant over [0, stop]."""
    dtype = [("time", np.float64)] + [
        (name, np.int32 if isinstance(value, int) else np.float64) for name, value in values.items()
    ]
    return np.array([(0.0, *values.values()), (stop, *values.values())], dtype=dtype)


def test_plant_omega_settles_at_the_torque_balance_of_each_mode():
    u = 2.0
    result = simulate_fmu(
        str(archive("SwitchedManipulator")),
        start_time=0.0,
        stop_time=8.0,
        output_interval=H,
        input=constant_inputs(8.0, u=u),
        start_values={"f_amplitude1": 0.0, "f_amplitude2": 0.0},
        output=["omega", "sigma"],
    )
    t = result["time"]
    # periodic law, tau_D = 2, starting in mode 1: omega -> (a_i u - f_i) / b_i
    for end, mode, (a, b, f) in [(2.0, 1, (6, 12, 3)), (4.0, 2, (8, 15, 2)), (6.0, 1, (6, 12, 3))]:
        k = np.searchsorted(t, end - 0.01)
        assert result["sigma"][k] == mode
        assert result["omega"][k] == pytest.approx((a * u - f) / b, abs=1e-9)
    assert set(result["sigma"][(t > 2.0005) & (t < 3.9995)]) == {2}


def test_plant_follows_the_sinusoidal_steady_state_under_constant_torque():
    u = 0.5
    result = simulate_fmu(
        str(archive("SwitchedManipulator")),
        start_time=0.0,
        stop_time=10.0,
        output_interval=H,
        input=constant_inputs(10.0, u=u, mode_in=1),
        start_values={"switching_law": 3},
        output=["omega", "f"],
    )
    t = result["time"]
    a, b, f0, f1 = 6.0, 12.0, 3.0, 0.3
    # y' = -b y - f1 sin t has the particular solution p sin t + q cos t
    p, q = -f1 * b / (b * b + 1), f1 / (b * b + 1)
    late = t > 3.0
    expected = (a * u - f0) / b + p * np.sin(t) + q * np.cos(t)
    assert np.max(np.abs(result["omega"][late] - expected[late])) < 1e-9
    assert np.max(np.abs(result["f"] - (f0 + f1 * np.sin(t)))) < 1e-12


@pytest.mark.parametrize("use_observer", [False, True])
@pytest.mark.parametrize("sigma", [1, 2])
@pytest.mark.parametrize("theta", [0.2, 0.45])
def test_controller_u_is_the_sliding_mode_law_of_its_inputs(use_observer, sigma, theta):
    inputs = dict(theta=theta, omega=0.7, sigma=sigma, r=0.3, r_dot=0.9, r_ddot=-0.4)
    c, k_f = 2.5, 0.25
    result = simulate_fmu(
        str(archive("SmcDoController")),
        start_time=0.0,
        stop_time=0.5,
        output_interval=H,
        input=constant_inputs(0.5, **inputs),
        start_values={"internal_reference": False, "use_observer": use_observer},
        output=["u", "e", "e_dot", "s", "f_hat"],
    )
    a, b = {1: (6.0, 12.0), 2: (8.0, 15.0)}[sigma]
    e = inputs["r"] - theta
    e_dot = inputs["r_dot"] - inputs["omega"]
    s = c * e + e_dot
    # the law feeds the observer's estimate in only when use_observer is on
    f_hat = result["f_hat"] if use_observer else np.zeros_like(result["time"])
    u = (c * e_dot + inputs["r_ddot"] + b * inputs["omega"] + f_hat + k_f * np.sign(s)) / a
    assert np.max(np.abs(result["e"] - e)) < 1e-15
    assert np.max(np.abs(result["s"] - s)) < 1e-15
    assert np.max(np.abs(result["u"] - u)) < 1e-12
    # the observer runs in both cases, driven by e' != x_hat
    assert abs(result["f_hat"][-1]) > 0.1


def test_controller_internal_reference_is_sin_t_by_default():
    result = simulate_fmu(
        str(archive("SmcDoController")),
        start_time=0.0,
        stop_time=2.0,
        output_interval=H,
        input=constant_inputs(2.0, theta=0.0, omega=0.0, sigma=1),
        output=["e", "e_dot"],
    )
    t = result["time"]
    assert np.max(np.abs(result["e"] - np.sin(t))) < 1e-12
    assert np.max(np.abs(result["e_dot"] - np.cos(t))) < 1e-12
