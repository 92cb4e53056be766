//! The sliding-mode law of the paper's eqs. (5)-(6):
//! `s = c e + e'`, `u = (c e' + r'' + b_i theta' + f_hat + k_f sgn(s)) / a_i`, `e = r - theta`,
//! with `k_f sgn(s)` generalized to the reaching term `R(s)` of [`ReachingLaw`].

use crate::reaching_law::ReachingLaw;
use crate::reference::ReferenceSample;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlidingModeLaw {
    pub c: f64,
    pub reaching: ReachingLaw,
}

/// The controller's model of the active mode: `theta'' = -b theta' + a u - f`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NominalMode {
    pub a: f64,
    pub b: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ControlAction {
    pub u: f64,
    pub e: f64,
    pub e_dot: f64,
    pub s: f64,
}

impl SlidingModeLaw {
    /// The torque the law demands for the measured state, the reference, the disturbance
    /// estimate (`f_hat = 0` gives the law without observer) and the super-twisting
    /// integral `v`.
    pub fn control(
        &self,
        mode: NominalMode,
        reference: ReferenceSample,
        theta: f64,
        omega: f64,
        f_hat: f64,
        v: f64,
    ) -> ControlAction {
        let e = reference.r - theta;
        let e_dot = reference.r_dot - omega;
        let s = self.c * e + e_dot;
        let reaching = self.reaching.term(s, v);
        let u = (self.c * e_dot + reference.r_ddot + mode.b * omega + f_hat + reaching) / mode.a;
        ControlAction { u, e, e_dot, s }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn law_matches_eq_6_by_hand() {
        let law = SlidingModeLaw {
            c: 2.5,
            reaching: ReachingLaw::Sign { k_f: 0.25 },
        };
        let reference = ReferenceSample {
            r: 0.5,
            r_dot: 0.8,
            r_ddot: -0.5,
        };
        let action = law.control(
            NominalMode { a: 6.0, b: 12.0 },
            reference,
            0.4,
            0.7,
            3.1,
            0.0,
        );
        // e = 0.1, e' = 0.1, s = 0.35 > 0
        let by_hand = (2.5 * 0.1 - 0.5 + 12.0 * 0.7 + 3.1 + 0.25) / 6.0;
        assert!((action.u - by_hand).abs() < 1e-15);
        assert!((action.s - 0.35).abs() < 1e-15);
        let negative = law.control(
            NominalMode { a: 6.0, b: 12.0 },
            reference,
            0.6,
            0.9,
            0.0,
            0.0,
        );
        let by_hand = (2.5 * -0.1 - 0.5 + 12.0 * 0.9 - 0.25) / 6.0;
        assert!((negative.u - by_hand).abs() < 1e-15);
    }
}
