//! The disturbance observer of the paper's eqs. (9)-(11):
//!
//! ```text
//! f_hat' = k1 (e' - x_hat)
//! x_hat' = f_hat - a_i u + k2 (e' - x_hat) + r'' + b_i theta'
//! ```
//!
//! In a sampled-data loop its inputs (e', r'', theta', u, and the mode's a_i, b_i) are held
//! over each communication step, so it is a linear system `z' = A z + g` with constant `g`
//! and is propagated exactly: `z(h) = e^{Ah} z(0) + (integral of e^{As} over [0, h]) g`.
//! Both matrices come from one exponential of the augmented matrix `[[A, I], [0, 0]] h`.
//! That stays exact and stable for any step, where forward Euler with the paper's k2 = 250
//! diverges beyond h = 8 ms.

use crate::matrix::{exponential_and_integral, Matrix2};
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ObserverGains {
    pub k1: f64,
    pub k2: f64,
}

impl ObserverGains {
    /// `A` of `z' = A z + g` for `z = (f_hat, x_hat)`; its characteristic polynomial is
    /// `s^2 + k2 s + k1`, the observer's error dynamics.
    pub fn system_matrix(&self) -> Matrix2 {
        Matrix2([[0.0, -self.k1], [1.0, -self.k2]])
    }
}

/// What the observer reads at a communication point and holds over the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObserverInputs {
    pub e_dot: f64,
    pub r_ddot: f64,
    pub omega: f64,
    pub u: f64,
    pub a: f64,
    pub b: f64,
}

/// The observer's state. Its gains are the caller's parameters, passed at every step, so a
/// saved state cannot carry gains of its own that disagree with them.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct DisturbanceObserver {
    pub f_hat: f64,
    pub x_hat: f64,
    /// Derived from (gains, step) alone, so it is rebuilt rather than saved with FMU state.
    #[serde(skip)]
    discretization: Option<Discretization>,
}

/// The largest `|k1 h|`, `|k2 h|` or `h` the exact propagation accepts: it halves the
/// augmented matrix below a norm of 1/2 in at most 87 exact steps, and its Taylor terms and
/// their squares stay far from overflow.
pub const MAX_SCALED_ENTRY: f64 = 1e25;

#[derive(Clone, Copy, Debug)]
struct Discretization {
    gains: ObserverGains,
    step: f64,
    transition: Matrix2,
    input: Matrix2,
}

impl Discretization {
    /// None when `A h` or `h` is beyond `MAX_SCALED_ENTRY`, or not finite.
    fn new(gains: ObserverGains, step: f64) -> Option<Self> {
        let a = gains.system_matrix();
        let within = |x: f64| x.abs() <= MAX_SCALED_ENTRY;
        if !(a.scaled(step).entries().all(within) && within(step)) {
            return None;
        }
        let (transition, input) = exponential_and_integral(a, step);
        Some(Discretization {
            gains,
            step,
            transition,
            input,
        })
    }
}

/// The constant forcing `g` for inputs held over a step.
fn forcing(gains: ObserverGains, i: &ObserverInputs) -> [f64; 2] {
    [
        gains.k1 * i.e_dot,
        gains.k2 * i.e_dot - i.a * i.u + i.r_ddot + i.b * i.omega,
    ]
}

impl DisturbanceObserver {
    pub fn new(f_hat: f64, x_hat: f64) -> Self {
        DisturbanceObserver {
            f_hat,
            x_hat,
            discretization: None,
        }
    }

    /// The estimate after `step` seconds with `inputs` held, without changing the observer;
    /// None when `gains` times `step` overflows.
    pub fn propagated(
        &mut self,
        gains: ObserverGains,
        inputs: &ObserverInputs,
        step: f64,
    ) -> Option<(f64, f64)> {
        let d = match self.discretization {
            Some(d) if d.step == step && d.gains == gains => d,
            _ => *self
                .discretization
                .insert(Discretization::new(gains, step)?),
        };
        let free = d.transition.apply([self.f_hat, self.x_hat]);
        let forced = d.input.apply(forcing(gains, inputs));
        Some((free[0] + forced[0], free[1] + forced[1]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: ObserverGains = ObserverGains {
        k1: 1200.0,
        k2: 250.0,
    };

    /// The real eigenvalues of a 2 x 2 matrix, in ascending order (None if complex).
    fn real_eigenvalues(m: Matrix2) -> Option<[f64; 2]> {
        let [[a, b], [c, d]] = m.0;
        let half_trace = 0.5 * (a + d);
        let discriminant = half_trace * half_trace - (a * d - b * c);
        (discriminant >= 0.0).then(|| {
            let root = libm::sqrt(discriminant);
            [half_trace - root, half_trace + root]
        })
    }

    #[test]
    fn error_dynamics_have_the_poles_of_s2_plus_k2_s_plus_k1() {
        let found = real_eigenvalues(PAPER.system_matrix()).expect("real poles");
        let discriminant = libm::sqrt(PAPER.k2 * PAPER.k2 - 4.0 * PAPER.k1);
        let expected = [
            (-PAPER.k2 - discriminant) / 2.0,
            (-PAPER.k2 + discriminant) / 2.0,
        ];
        for (f, e) in found.iter().zip(expected) {
            assert!((f - e).abs() < 1e-9 * e.abs(), "{f} vs {e}");
        }
    }

    #[test]
    fn discrete_transition_has_the_sampled_poles_exp_lambda_h() {
        let h = 1e-3;
        let mut observer = DisturbanceObserver::new(0.0, 0.0);
        let inputs = ObserverInputs {
            e_dot: 0.0,
            r_ddot: 0.0,
            omega: 0.0,
            u: 0.0,
            a: 1.0,
            b: 0.0,
        };
        observer.propagated(PAPER, &inputs, h);
        let transition = observer
            .discretization
            .expect("built by the step")
            .transition;
        let discriminant = libm::sqrt(PAPER.k2 * PAPER.k2 - 4.0 * PAPER.k1);
        let poles = [
            (-PAPER.k2 - discriminant) / 2.0,
            (-PAPER.k2 + discriminant) / 2.0,
        ];
        let expected = poles.map(|l| libm::exp(l * h));
        let found = real_eigenvalues(transition).expect("real poles");
        for (f, e) in found.iter().zip(expected) {
            assert!((f - e).abs() < 1e-12, "{f} vs {e}");
        }
    }

    /// When the plant holds e' constant (a u = f + b theta' + r''), the held inputs are exact
    /// and the estimate converges to the true disturbance with no sampling bias.
    #[test]
    fn estimate_converges_to_a_constant_disturbance() {
        let (f, a, b, omega, r_ddot) = (2.5, 6.0, 12.0, 0.3, -0.1);
        let inputs = ObserverInputs {
            e_dot: 0.7,
            r_ddot,
            omega,
            u: (f + b * omega + r_ddot) / a,
            a,
            b,
        };
        let mut observer = DisturbanceObserver::new(0.0, 0.0);
        for _ in 0..10_000 {
            let (f_hat, x_hat) = observer.propagated(PAPER, &inputs, 1e-3).unwrap();
            observer.f_hat = f_hat;
            observer.x_hat = x_hat;
        }
        assert!(
            (observer.f_hat - f).abs() < 1e-9,
            "f_hat {}",
            observer.f_hat
        );
        assert!(
            (observer.x_hat - 0.7).abs() < 1e-9,
            "x_hat {}",
            observer.x_hat
        );
    }

    #[test]
    fn exact_propagation_matches_many_small_steps() {
        let inputs = ObserverInputs {
            e_dot: 0.3,
            r_ddot: -0.2,
            omega: 1.1,
            u: 0.8,
            a: 8.0,
            b: 15.0,
        };
        let mut coarse = DisturbanceObserver::new(1.0, -0.5);
        let (f_coarse, x_coarse) = coarse.propagated(PAPER, &inputs, 0.05).unwrap();
        let mut fine = DisturbanceObserver::new(1.0, -0.5);
        for _ in 0..50_000 {
            let (f, x) = fine.propagated(PAPER, &inputs, 1e-6).unwrap();
            fine.f_hat = f;
            fine.x_hat = x;
        }
        assert!((fine.f_hat - f_coarse).abs() < 1e-8 * f_coarse.abs().max(1.0));
        assert!((fine.x_hat - x_coarse).abs() < 1e-8 * x_coarse.abs().max(1.0));
    }

    #[test]
    fn large_steps_stay_bounded_where_forward_euler_diverges() {
        let inputs = ObserverInputs {
            e_dot: 0.0,
            r_ddot: 0.0,
            omega: 0.0,
            u: 0.0,
            a: 6.0,
            b: 12.0,
        };
        let mut observer = DisturbanceObserver::new(1.0, 1.0);
        for _ in 0..1000 {
            let (f, x) = observer.propagated(PAPER, &inputs, 0.1).unwrap();
            observer.f_hat = f;
            observer.x_hat = x;
        }
        assert!(observer.f_hat.abs() < 1e-6 && observer.x_hat.abs() < 1e-6);
        // forward Euler's amplification at the fast pole for the same step
        let fast_pole = (-PAPER.k2 - libm::sqrt(PAPER.k2 * PAPER.k2 - 4.0 * PAPER.k1)) / 2.0;
        assert!((1.0 + fast_pole * 0.1).abs() > 1.0);
    }

    #[test]
    fn gains_times_step_beyond_the_exponentials_range_are_refused_not_spun_on() {
        let inputs = ObserverInputs {
            e_dot: 0.1,
            r_ddot: 0.0,
            omega: 0.0,
            u: 0.0,
            a: 6.0,
            b: 12.0,
        };
        // finite, but beyond the scale the propagation accepts
        let stiff = ObserverGains { k1: 1e60, k2: 1e60 };
        let mut observer = DisturbanceObserver::new(0.0, 0.0);
        assert_eq!(observer.propagated(stiff, &inputs, 1.0), None);
        // and one whose product is infinite
        let huge = ObserverGains { k1: 1.0, k2: 1e300 };
        assert_eq!(observer.propagated(huge, &inputs, 1e10), None);
        // the largest accepted scale still gives a finite, stable answer
        let edge = ObserverGains { k1: 1e12, k2: 1e12 };
        let (f_hat, x_hat) = observer
            .propagated(edge, &inputs, 1.0)
            .expect("within range");
        assert!(f_hat.is_finite() && x_hat.is_finite());
    }
}
