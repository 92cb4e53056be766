//! The reaching term `R(s)` of the sliding-mode law `u = (c e' + r'' + b theta' + f_hat +
//! R(s)) / a`: the paper's `k_f sgn(s)` and the usual remedies against its chattering.
//!
//! The law is sampled: `R` is evaluated at each communication point from `s_k` and held over
//! the step. Super-twisting's integral term is discretized by forward Euler over the step,
//! `v_(k+1) = v_k + h beta sgn(s_k)`, `v_0 = 0`. For a lumped disturbance with
//! `|d/dt f| <= L`, the usual gain condition of the continuous-time algorithm is
//! `beta > L` and `alpha > 1.5 sqrt(L)` (one common sufficient form); it is not enforced.

use crate::sign::sgn;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ReachingLaw {
    /// `k_f sgn(s)`, the paper's.
    Sign { k_f: f64 },
    /// `k_f sat(s / phi)`, `sat(x) = min(1, max(-1, x))`: a boundary layer of width `phi`.
    Saturation { k_f: f64, phi: f64 },
    /// `k_f tanh(s / phi)`.
    Tanh { k_f: f64, phi: f64 },
    /// `k_f sgn(s) + q s`.
    Exponential { k_f: f64, q: f64 },
    /// `alpha sqrt(|s|) sgn(s) + v`, with `v' = beta sgn(s)`.
    SuperTwisting { alpha: f64, beta: f64 },
}

impl ReachingLaw {
    /// `R(s)`, with `v` the super-twisting integral (ignored by the other laws).
    pub fn term(&self, s: f64, v: f64) -> f64 {
        match *self {
            ReachingLaw::Sign { k_f } => k_f * sgn(s),
            ReachingLaw::Saturation { k_f, phi } => k_f * (s / phi).clamp(-1.0, 1.0),
            ReachingLaw::Tanh { k_f, phi } => k_f * libm::tanh(s / phi),
            ReachingLaw::Exponential { k_f, q } => k_f * sgn(s) + q * s,
            ReachingLaw::SuperTwisting { alpha, .. } => alpha * libm::sqrt(s.abs()) * sgn(s) + v,
        }
    }

    /// The gain `beta` the integral `v` moves with: super-twisting's; the others have none.
    pub fn integral_gain(&self) -> Option<f64> {
        match *self {
            ReachingLaw::SuperTwisting { beta, .. } => Some(beta),
            _ => None,
        }
    }
}

/// The super-twisting integral after a step of `h` from `v`, with `s` held.
pub fn integrated(v: f64, beta: f64, s: f64, h: f64) -> f64 {
    v + h * beta * sgn(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_law_by_hand() {
        let (k_f, phi) = (0.25, 0.1);
        assert_eq!(ReachingLaw::Sign { k_f }.term(-3.0, 9.0), -0.25);
        assert_eq!(ReachingLaw::Sign { k_f }.term(0.0, 9.0), 0.0);
        assert_eq!(ReachingLaw::Saturation { k_f, phi }.term(0.05, 0.0), 0.125);
        assert_eq!(ReachingLaw::Saturation { k_f, phi }.term(-4.0, 0.0), -0.25);
        let tanh = ReachingLaw::Tanh { k_f, phi }.term(0.05, 0.0);
        assert!((tanh - 0.25 * libm::tanh(0.5)).abs() < 1e-17);
        assert_eq!(
            ReachingLaw::Exponential { k_f, q: 2.0 }.term(0.5, 0.0),
            1.25
        );
        let twisting = ReachingLaw::SuperTwisting {
            alpha: 1.5,
            beta: 1.1,
        };
        assert_eq!(twisting.term(-0.25, 0.1), -1.5 * 0.5 + 0.1);
        assert_eq!(twisting.integral_gain(), Some(1.1));
        assert_eq!(integrated(0.1, 1.1, -0.25, 1e-3), 0.1 - 1.1e-3);
        assert_eq!(ReachingLaw::Sign { k_f }.integral_gain(), None);
    }
}
