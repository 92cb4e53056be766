//! The Dormand-Prince 5(4) method with step-size control, for the physical plant's
//! two-state segments: the coefficients of Dormand and Prince (1980), the error norm, the
//! PI step-size controller and the initial step of Hairer, Norsett and Wanner, *Solving
//! Ordinary Differential Equations I*, section II.4 (their DOPRI5).
//!
//! Written here rather than taken from a crate: the controller's `err^alpha` is a `pow`, and
//! the crates call the platform's, which rounds differently on each system; this one calls
//! the `libm` crate's, so that the plant computes the same bits everywhere.

/// The right-hand side of `y' = f(y)` (the segments are autonomous: `u` is held), and an
/// optional stop: `stops_at` is asked after each accepted step.
pub trait Autonomous {
    fn derivative(&self, y: [f64; 2]) -> [f64; 2];

    fn stops_at(&self, _y: [f64; 2]) -> bool {
        false
    }
}

/// The solver's settings: tolerances on each component, the first step to try (0: the
/// method's own estimate) and the most steps a segment may take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub relative: f64,
    pub absolute: f64,
    pub first_step: f64,
    pub max_steps: u32,
}

/// Hairer's defaults: safety factor, the PI controller's `beta`, and the bounds on the
/// ratio of two steps.
const SAFETY: f64 = 0.9;
const BETA: f64 = 0.04;
const ALPHA: f64 = 0.2 - 0.75 * BETA;
const SHRINK_AT_MOST: f64 = 0.2;
const GROW_AT_MOST: f64 = 10.0;

// Dormand-Prince's tableau (its nodes are not needed: the segments are autonomous): stages
// A, the fifth-order weights B and the differences E between the fifth- and the fourth-order
// weights
const A2: [f64; 1] = [0.2];
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A5: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
const A6: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// `y + h sum(a_j k_j)`.
fn combined(y: [f64; 2], h: f64, a: &[f64], k: &[[f64; 2]]) -> [f64; 2] {
    let mut out = y;
    for (i, value) in out.iter_mut().enumerate() {
        let sum: f64 = a.iter().zip(k).map(|(a, k)| a * k[i]).sum();
        *value += h * sum;
    }
    out
}

/// The root mean square of `values / scale`, each component scaled by the tolerances at
/// `y` and `y_new`.
fn error_norm(settings: &Settings, errors: [f64; 2], y: [f64; 2], y_new: [f64; 2]) -> f64 {
    let sum: f64 = (0..2)
        .map(|i| {
            let scale = settings.absolute + settings.relative * y[i].abs().max(y_new[i].abs());
            (errors[i] / scale) * (errors[i] / scale)
        })
        .sum();
    libm::sqrt(sum / 2.0)
}

/// Hairer's initial step: an explicit Euler step of a size that the first derivatives
/// suggest, corrected by the second derivative's estimate, for a method of order 5.
fn initial_step(
    system: &impl Autonomous,
    settings: &Settings,
    y: [f64; 2],
    f0: [f64; 2],
    h_max: f64,
) -> f64 {
    let scale = |i: usize| settings.absolute + settings.relative * y[i].abs();
    let norm = |v: [f64; 2]| {
        let (a, b) = (v[0] / scale(0), v[1] / scale(1));
        libm::sqrt((a * a + b * b) / 2.0)
    };
    let (d0, d1) = (norm(y), norm(f0));
    let mut h0 = if d0 < 1e-10 || d1 < 1e-10 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h0 = h0.min(h_max);
    let f1 = system.derivative(combined(y, h0, &[1.0], &[f0]));
    let d2 = norm([f1[0] - f0[0], f1[1] - f0[1]]) / h0;
    let largest = d1.max(d2);
    let h1 = if largest <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        libm::pow(0.01 / largest, 0.2)
    };
    (100.0 * h0).min(h1).min(h_max)
}

/// Integrates from `start` over `[0, duration]` and returns every accepted step's end time
/// and state, the last at `duration` exactly, or earlier where `stops_at` holds.
pub fn integrate(
    system: &impl Autonomous,
    start: [f64; 2],
    duration: f64,
    settings: &Settings,
) -> Result<Vec<(f64, [f64; 2])>, String> {
    let mut accepted = Vec::new();
    let (mut x, mut y) = (0.0, start);
    let mut k1 = system.derivative(y);
    let mut h = if settings.first_step > 0.0 {
        settings.first_step.min(duration)
    } else {
        initial_step(system, settings, y, k1, duration)
    };
    let mut previous_error: f64 = 1e-4;
    let mut rejected_last = false;
    let mut steps = 0;
    while x < duration {
        if steps >= settings.max_steps {
            return Err(format!(
                "the integration of a segment took more than {} steps (at x = {x:?} of {duration:?})",
                settings.max_steps
            ));
        }
        if 0.1 * h.abs() <= f64::EPSILON * x.abs() {
            return Err(format!("the step became too small at x = {x:?}"));
        }
        // the last step ends at the segment's end exactly
        if x + 1.01 * h >= duration {
            h = duration - x;
        }
        steps += 1;
        let k2 = system.derivative(combined(y, h, &A2, &[k1]));
        let k3 = system.derivative(combined(y, h, &A3, &[k1, k2]));
        let k4 = system.derivative(combined(y, h, &A4, &[k1, k2, k3]));
        let k5 = system.derivative(combined(y, h, &A5, &[k1, k2, k3, k4]));
        let k6 = system.derivative(combined(y, h, &A6, &[k1, k2, k3, k4, k5]));
        let y_new = combined(y, h, &B, &[k1, k2, k3, k4, k5, k6]);
        let k7 = system.derivative(y_new);
        let stages = [k1, k2, k3, k4, k5, k6, k7];
        let errors = combined([0.0, 0.0], h, &E, &stages);
        let error = error_norm(settings, errors, y, y_new);
        // the PI controller: the new step over the old one is 1 / factor
        let proportional = libm::pow(error, ALPHA);
        let factor = (proportional / libm::pow(previous_error, BETA) / SAFETY)
            .clamp(1.0 / GROW_AT_MOST, 1.0 / SHRINK_AT_MOST);
        if error <= 1.0 {
            previous_error = error.max(1e-4);
            x = if h == duration - x { duration } else { x + h };
            y = y_new;
            k1 = k7;
            accepted.push((x, y));
            if system.stops_at(y) {
                break;
            }
            let mut next = h / factor;
            if rejected_last {
                next = next.min(h);
            }
            rejected_last = false;
            h = next.min(duration);
        } else {
            h /= (proportional / SAFETY).min(1.0 / SHRINK_AT_MOST);
            rejected_last = true;
        }
        if !h.is_finite() || !y.iter().all(|v| v.is_finite()) {
            return Err(format!("the integration became non-finite at x = {x:?}"));
        }
    }
    Ok(accepted)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `theta'' = -theta`: theta = cos t from (1, 0).
    struct Oscillator;

    impl Autonomous for Oscillator {
        fn derivative(&self, y: [f64; 2]) -> [f64; 2] {
            [y[1], -y[0]]
        }
    }

    const TIGHT: Settings = Settings {
        relative: 1e-10,
        absolute: 1e-12,
        first_step: 0.0,
        max_steps: 100_000,
    };

    #[test]
    fn the_oscillator_ends_at_the_segments_end_within_the_tolerance() {
        let steps = integrate(&Oscillator, [1.0, 0.0], 10.0, &TIGHT).unwrap();
        let (x, y) = *steps.last().unwrap();
        assert_eq!(x, 10.0);
        assert!((y[0] - libm::cos(10.0)).abs() < 1e-8, "{}", y[0]);
        assert!((y[1] + libm::sin(10.0)).abs() < 1e-8, "{}", y[1]);
        // tighter tolerances take more steps: the controller works
        let loose = Settings {
            relative: 1e-6,
            absolute: 1e-8,
            ..TIGHT
        };
        assert!(
            integrate(&Oscillator, [1.0, 0.0], 10.0, &loose)
                .unwrap()
                .len()
                < steps.len()
        );
    }

    #[test]
    fn the_error_shrinks_as_the_fifth_power_of_the_tolerance_allows() {
        let at = |relative: f64| {
            let settings = Settings {
                relative,
                absolute: relative,
                ..TIGHT
            };
            let y = integrate(&Oscillator, [1.0, 0.0], 5.0, &settings).unwrap();
            (y.last().unwrap().1[0] - libm::cos(5.0)).abs()
        };
        assert!(at(1e-10) < 1e-3 * at(1e-5));
    }

    struct Falling;

    impl Autonomous for Falling {
        fn derivative(&self, y: [f64; 2]) -> [f64; 2] {
            [y[1], -1.0]
        }

        fn stops_at(&self, y: [f64; 2]) -> bool {
            y[1] < 0.0
        }
    }

    #[test]
    fn a_stop_ends_the_integration_at_the_first_step_past_it() {
        let steps = integrate(&Falling, [0.0, 1.0], 10.0, &TIGHT).unwrap();
        let (x, y) = *steps.last().unwrap();
        assert!(x > 1.0 && x < 10.0 && y[1] < 0.0);
        assert!(steps[steps.len() - 2].1[1] >= 0.0);
    }

    #[test]
    fn too_few_steps_is_an_error_that_says_so() {
        let few = Settings {
            max_steps: 3,
            ..TIGHT
        };
        let why = integrate(&Oscillator, [1.0, 0.0], 100.0, &few).unwrap_err();
        assert!(why.contains("more than 3 steps"), "{why}");
    }
}
