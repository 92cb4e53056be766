"""The benchmark peer: the same sliding-mode controller with disturbance observer, written
as a PythonFMU, the way a Python user would build it. Same variables, same sampled-data
semantics as SmcDoController (u is computed from the inputs at the FMU's clock; the step
propagates the observer exactly with u and the inputs held), so results agree to rounding.
Built by `pythonfmu build -f benches/peer/SmcDoControllerPeer.py`."""

import numpy as np
from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from scipy.linalg import expm


class SmcDoControllerPeer(Fmi2Slave):
    author = "smc-fmu benchmarks"
    description = "Sliding-mode controller with disturbance observer, as a PythonFMU (benchmark peer)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.theta = 0.0
        self.omega = 0.0
        self.sigma = 1
        self.c = 2.5
        self.k_f = 0.25
        self.k1 = 1200.0
        self.k2 = 250.0
        self.use_observer = True
        self.a1, self.a2, self.b1, self.b2 = 6.0, 8.0, 12.0, 15.0
        self.f_hat = 0.0
        self.x_hat = 0.0
        self.clock = 0.0
        self.discretization = None
        continuous, discrete = Fmi2Variability.continuous, Fmi2Variability.discrete
        for name in ("theta", "omega"):
            self.register_variable(Real(name, causality=Fmi2Causality.input, variability=continuous))
        self.register_variable(Integer("sigma", causality=Fmi2Causality.input, variability=discrete))
        for name in ("c", "k_f"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        for name in ("k1", "k2", "a1", "a2", "b1", "b2"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        self.register_variable(
            Boolean("use_observer", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable)
        )
        for index, name in enumerate(("u", "e", "e_dot", "s")):
            self.register_variable(
                Real(name, causality=Fmi2Causality.output, variability=continuous, getter=self._output(index))
            )
        for name in ("f_hat", "x_hat"):
            self.register_variable(Real(name, causality=Fmi2Causality.output, variability=continuous))

    def _output(self, index):
        return lambda: self._law()[index]

    def _law(self):
        t = self.clock
        r, r_dot, r_ddot = np.sin(t), np.cos(t), -np.sin(t)
        a, b = (self.a1, self.b1) if self.sigma == 1 else (self.a2, self.b2)
        e = r - self.theta
        e_dot = r_dot - self.omega
        s = self.c * e + e_dot
        estimate = self.f_hat if self.use_observer else 0.0
        u = (self.c * e_dot + r_ddot + b * self.omega + estimate + self.k_f * np.sign(s)) / a
        return u, e, e_dot, s, r_ddot, a, b

    def do_step(self, current_time, step_size):
        u, _, e_dot, _, r_ddot, a, b = self._law()
        key = (step_size, self.k1, self.k2)
        if self.discretization is None or self.discretization[0] != key:
            augmented = np.zeros((4, 4))
            augmented[:2, :2] = np.array([[0.0, -self.k1], [1.0, -self.k2]]) * step_size
            augmented[:2, 2:] = np.eye(2) * step_size
            exponential = expm(augmented)
            self.discretization = (key, exponential[:2, :2], exponential[:2, 2:])
        _, transition, inputs = self.discretization
        forcing = np.array([self.k1 * e_dot, self.k2 * e_dot - a * u + r_ddot + b * self.omega])
        z = transition @ np.array([self.f_hat, self.x_hat]) + inputs @ forcing
        self.f_hat, self.x_hat = float(z[0]), float(z[1])
        self.clock = current_time + step_size
        return True
