//! The switched manipulator joint of the paper's eq. (3)/(21): in mode `i`,
//! `theta'' = -b_i theta' + a_i u - f_i(t)` with `f_i(t) = offset_i + amplitude_i sin(w t)`.
//!
//! With `u` held, each mode is a linear system driven by a constant and a sinusoid, so it is
//! integrated in closed form: the plant adds no integration error of its own.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct JointState {
    pub theta: f64,
    pub omega: f64,
}

impl JointState {
    pub fn is_finite(&self) -> bool {
        self.theta.is_finite() && self.omega.is_finite()
    }
}

/// `f(t) = offset + amplitude sin(frequency t)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disturbance {
    pub offset: f64,
    pub amplitude: f64,
    pub frequency: f64,
}

impl Disturbance {
    pub fn at(&self, t: f64) -> f64 {
        self.offset + self.amplitude * libm::sin(self.frequency * t)
    }
}

/// The dynamics of one mode of the switched plant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeDynamics {
    pub a: f64,
    pub b: f64,
    pub disturbance: Disturbance,
}

impl ModeDynamics {
    /// `theta''` at `t` in `state` under the torque `u`.
    pub fn acceleration(&self, state: JointState, u: f64, t: f64) -> f64 {
        -self.b * state.omega + self.a * u - self.disturbance.at(t)
    }

    /// The state at `t0 + dt` reached from `state` at `t0` with the torque `u` held.
    pub fn advance(&self, state: JointState, u: f64, t0: f64, dt: f64) -> JointState {
        let x = self.b * dt;
        let decay = libm::exp(-x);
        // integral of e^{-b s} over [0, dt], and of that integral once more
        let decay_integral = dt * phi1(x);
        let decay_double_integral = dt * dt * phi2(x);
        let forcing = self.a * u - self.disturbance.offset;
        let (sine_omega, sine_theta) = self.sine_response(t0, dt, decay, decay_integral);
        JointState {
            omega: decay * state.omega + forcing * decay_integral + sine_omega,
            theta: state.theta
                + state.omega * decay_integral
                + forcing * decay_double_integral
                + sine_theta,
        }
    }

    /// Contribution of `-amplitude sin(w t)` over `[t0, t0 + dt]` from a zero start, to
    /// omega and to theta, written as the steady sinusoid `y_p` minus its decaying start.
    fn sine_response(&self, t0: f64, dt: f64, decay: f64, decay_integral: f64) -> (f64, f64) {
        let Disturbance {
            amplitude,
            frequency: w,
            ..
        } = self.disturbance;
        if amplitude == 0.0 || w == 0.0 {
            return (0.0, 0.0);
        }
        let b = self.b;
        let norm = b * b + w * w;
        // y_p(t) = A sin(w t) + B cos(w t) solves y' = -b y - amplitude sin(w t)
        let sin_coefficient = -amplitude * b / norm;
        let cos_coefficient = amplitude * w / norm;
        // one argument reduction for both: the libm crate's sin and cos each do their own
        let steady = |t: f64| {
            let (sin, cos) = libm::sincos(w * t);
            sin_coefficient * sin + cos_coefficient * cos
        };
        let at_start = steady(t0);
        let omega = steady(t0 + dt) - at_start * decay;
        // the integral of y_p over the interval, written without cancelling differences
        let steady_integral = 2.0 * libm::sin(0.5 * w * dt) / w * steady(t0 + 0.5 * dt);
        let theta = steady_integral - at_start * decay_integral;
        (omega, theta)
    }
}

/// `(1 - e^{-x}) / x`, continuous at 0.
fn phi1(x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else {
        -libm::expm1(-x) / x
    }
}

/// `(x - 1 + e^{-x}) / x^2`, continuous at 0; the series avoids the cancellation near 0.
fn phi2(x: f64) -> f64 {
    if x.abs() < 1e-3 {
        0.5 - x / 6.0 + x * x / 24.0 - x * x * x / 120.0 + x * x * x * x / 720.0
    } else {
        (x + libm::expm1(-x)) / (x * x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MODE1: ModeDynamics = ModeDynamics {
        a: 6.0,
        b: 12.0,
        disturbance: Disturbance {
            offset: 3.0,
            amplitude: 0.3,
            frequency: 1.0,
        },
    };

    /// Exact solutions compose: two steps equal one step over their sum. (The comparison
    /// with an independently written closed form, with switching, is in tests/c_abi.rs.)
    #[test]
    fn consecutive_steps_compose_into_one() {
        let start = JointState {
            theta: 0.2,
            omega: -1.0,
        };
        for (t0, first, second) in [(0.0, 0.3, 0.5), (7.1, 1e-4, 2.0), (19.0, 0.1, 1e-3)] {
            let split = MODE1.advance(
                MODE1.advance(start, 0.7, t0, first),
                0.7,
                t0 + first,
                second,
            );
            let whole = MODE1.advance(start, 0.7, t0, first + second);
            assert!(
                (split.theta - whole.theta).abs() < 1e-14,
                "{split:?} {whole:?}"
            );
            assert!(
                (split.omega - whole.omega).abs() < 1e-14,
                "{split:?} {whole:?}"
            );
        }
    }

    #[test]
    fn omega_settles_at_the_static_balance_of_torque_damping_and_disturbance() {
        let constant = ModeDynamics {
            disturbance: Disturbance {
                amplitude: 0.0,
                ..MODE1.disturbance
            },
            ..MODE1
        };
        let end = constant.advance(
            JointState {
                theta: 0.0,
                omega: 0.0,
            },
            2.0,
            0.0,
            5.0,
        );
        assert!((end.omega - (6.0 * 2.0 - 3.0) / 12.0).abs() < 1e-12);
    }

    #[test]
    fn zero_damping_integrates_the_forcing_twice() {
        let free = ModeDynamics {
            a: 2.0,
            b: 0.0,
            disturbance: Disturbance {
                offset: 0.0,
                amplitude: 0.0,
                frequency: 1.0,
            },
        };
        let end = free.advance(
            JointState {
                theta: 1.0,
                omega: 0.5,
            },
            1.5,
            0.0,
            2.0,
        );
        // theta'' = 3: omega = 0.5 + 3 t, theta = 1 + 0.5 t + 1.5 t^2
        assert!((end.omega - 6.5).abs() < 1e-14);
        assert!((end.theta - 8.0).abs() < 1e-14);
    }

    #[test]
    fn phi_series_and_closed_forms_agree_where_they_meet() {
        let x = 1e-3;
        let series = 0.5 - x / 6.0 + x * x / 24.0 - x * x * x / 120.0;
        assert!((phi2(x) - series).abs() < 1e-12);
        assert!((phi2(x * 0.999) - phi2(x * 1.001)).abs() < 1e-6);
        assert!((phi1(1e-12) - 1.0).abs() < 1e-11);
    }

    /// With a perfect disturbance estimate the closed loop reaches s = 0 and stays near it:
    /// in sampled data, within a band of order k_f h.
    #[test]
    fn sliding_variable_reaches_and_stays_near_zero() {
        use smc_controller::reaching_law::ReachingLaw;
        use smc_controller::reference::SineReference;
        use smc_controller::sliding_mode::{NominalMode, SlidingModeLaw};
        let plant = ModeDynamics {
            a: 6.0,
            b: 12.0,
            disturbance: Disturbance {
                offset: 3.0,
                amplitude: 0.0,
                frequency: 1.0,
            },
        };
        let law = SlidingModeLaw {
            c: 2.5,
            reaching: ReachingLaw::Sign { k_f: 0.25 },
        };
        let reference = SineReference {
            amplitude: 1.0,
            frequency: 1.0,
            phase: 0.0,
        };
        let h = 1e-3;
        let mut state = JointState {
            theta: 0.3,
            omega: 0.0,
        };
        let mut late_s: f64 = 0.0;
        for k in 0..10_000 {
            let t = k as f64 * h;
            let action = law.control(
                NominalMode { a: 6.0, b: 12.0 },
                reference.sample(t),
                state.theta,
                state.omega,
                3.0,
                0.0,
            );
            if t > 5.0 {
                late_s = late_s.max(action.s.abs());
            }
            state = plant.advance(state, action.u, t, h);
        }
        assert!(late_s < 10.0 * 0.25 * h, "|s| reached {late_s}");
    }
}
