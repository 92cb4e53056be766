//! The internal reference `r = A sin(w t + phi)` and its first two derivatives.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct ReferenceSample {
    pub r: f64,
    pub r_dot: f64,
    pub r_ddot: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SineReference {
    pub amplitude: f64,
    pub frequency: f64,
    pub phase: f64,
}

impl SineReference {
    pub fn sample(&self, t: f64) -> ReferenceSample {
        let angle = self.frequency * t + self.phase;
        let (sin, cos) = libm::sincos(angle);
        ReferenceSample {
            r: self.amplitude * sin,
            r_dot: self.amplitude * self.frequency * cos,
            r_ddot: -self.amplitude * self.frequency * self.frequency * sin,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let reference = SineReference {
            amplitude: 1.3,
            frequency: 0.7,
            phase: 0.2,
        };
        let (t, d) = (1.7, 1e-5);
        let (before, now, after) = (
            reference.sample(t - d),
            reference.sample(t),
            reference.sample(t + d),
        );
        assert!(((after.r - before.r) / (2.0 * d) - now.r_dot).abs() < 1e-8);
        assert!(((after.r_dot - before.r_dot) / (2.0 * d) - now.r_ddot).abs() < 1e-8);
    }
}
