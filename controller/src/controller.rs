//! The whole controller as a sampled-data system: at each sample [`Controller::outputs`]
//! reads the measurements and gives the torque (direct feedthrough): the law's demand, then
//! the actuator's rate and range. [`Controller::step`] then propagates the state to the next
//! sample: the observer exactly, with the applied `u` and the sampled inputs held, and the
//! super-twisting integral by one Euler step.
//!
//! With [`ObserverMode::PerMode`] one estimate is held per mode and only the active mode's
//! observer runs: at a step in another mode than the last one, the estimate of the mode left
//! is held and the one of the mode entered resumes (from `f_hat_start` the first time), while
//! `x_hat`, an estimate of the continuous `e'`, carries on.

use crate::actuator::ActuatorLimits;
use crate::monitor::{TrackingMeasures, TrackingMonitor};
use crate::observer::{DisturbanceObserver, ObserverGains, ObserverInputs};
use crate::reaching_law::{integrated, ReachingLaw};
use crate::reference::{ReferenceSample, SineReference};
use crate::sliding_mode::{ControlAction, NominalMode, SlidingModeLaw};
use crate::MAX_MODES;
use serde::{Deserialize, Serialize};

/// Where the observer's `x_hat` starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObserverStart {
    /// At `x_hat_start`.
    Given,
    /// At the `e'` measured at the first sample.
    Measured,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObserverMode {
    /// One observer, whatever the mode.
    Shared,
    /// One estimate per mode; see the module's documentation.
    PerMode,
}

/// The controller's parameters. The caller checks their ranges (`c > 0`, `a_i > 0`, ...);
/// the controller computes with whatever it is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub c: f64,
    pub reaching: ReachingLaw,
    pub gains: ObserverGains,
    /// Without the observer the law uses `f_hat = 0`; the observer runs all the same.
    pub use_observer: bool,
    /// The nominal `a_i`, `b_i` of modes 1 to 8.
    pub a: [f64; MAX_MODES],
    pub b: [f64; MAX_MODES],
    pub f_hat_start: f64,
    pub x_hat_start: f64,
    pub observer_start: ObserverStart,
    pub observer_mode: ObserverMode,
    /// The reference generated inside; None when it is measured with the plant's state.
    pub reference: Option<SineReference>,
    pub limits: ActuatorLimits,
    /// The settle time from which the tracking measures count samples.
    pub monitor_start: f64,
}

/// What the controller reads at a sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    pub theta: f64,
    pub omega: f64,
    /// The active mode's position, 0 for mode 1; the caller keeps it below `MAX_MODES`.
    pub mode: usize,
    /// The reference, when it is not generated inside.
    pub reference: ReferenceSample,
}

/// What the controller gives at a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// The applied torque: the demand within the actuator's rate and range.
    pub u: f64,
    pub u_demand: f64,
    pub u_saturated: bool,
    pub e: f64,
    pub e_dot: f64,
    pub s: f64,
    /// The estimate in force at this sample (used by the law only with the observer on).
    pub f_hat: f64,
    /// The observer's `x_hat` before the step.
    pub x_hat: f64,
    /// The tracking measures with this sample counted.
    pub measures: TrackingMeasures,
}

/// Why a step failed; the controller's state is then unchanged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepError {
    /// `k1`, `k2` or the step is beyond the exact propagation's range
    /// ([`crate::observer::MAX_SCALED_ENTRY`]).
    ObserverOutOfRange,
    ObserverNotFinite {
        f_hat: f64,
        x_hat: f64,
    },
    TwistingNotFinite {
        v: f64,
    },
}

/// What the last outputs were computed from: the step propagates with it, so a saved state
/// steps from these rather than from outputs computed again.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Sample {
    time: f64,
    mode: usize,
    omega: f64,
    reference: ReferenceSample,
    e: f64,
    e_dot: f64,
    s: f64,
    u: f64,
    /// `beta` while the law in force is super-twisting: what the step integrates `v` with.
    twisting_rate: Option<f64>,
}

/// The controller's state between samples.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Controller {
    /// The running observer: the active mode's under `PerMode`.
    observer: DisturbanceObserver,
    /// Under `PerMode`, the estimate each mode's observer held when it was last left.
    held_f_hat: [Option<f64>; MAX_MODES],
    /// The mode of the last step, None before the first.
    last_mode: Option<usize>,
    /// The super-twisting integral `v`.
    twisting: f64,
    /// The time and the applied torque of the last step, for the rate limit.
    last_applied: Option<(f64, f64)>,
    monitor: TrackingMonitor,
    sample: Sample,
}

impl Controller {
    /// The state before the first sample.
    pub fn new(settings: &Settings) -> Controller {
        Controller {
            observer: DisturbanceObserver::new(settings.f_hat_start, settings.x_hat_start),
            ..Controller::default()
        }
    }

    /// The outputs at `time` for `inputs`; the next [`Controller::step`] propagates from them.
    pub fn outputs(&mut self, settings: &Settings, time: f64, inputs: &Inputs) -> Outputs {
        let law = SlidingModeLaw {
            c: settings.c,
            reaching: settings.reaching,
        };
        let estimate = self.estimate(settings, inputs.mode);
        let f_hat_used = if settings.use_observer { estimate } else { 0.0 };
        let reference = match settings.reference {
            Some(generator) => generator.sample(time),
            None => inputs.reference,
        };
        let nominal = nominal(settings, inputs.mode);
        let action = law.control(
            nominal,
            reference,
            inputs.theta,
            inputs.omega,
            f_hat_used,
            self.twisting,
        );
        let u = settings.limits.applied(action.u, time, self.last_applied);
        let ControlAction { e, e_dot, s, .. } = action;
        self.sample = Sample {
            time,
            mode: inputs.mode,
            omega: inputs.omega,
            reference,
            e,
            e_dot,
            s,
            u,
            twisting_rate: settings.reaching.integral_gain(),
        };
        Outputs {
            u,
            u_demand: action.u,
            u_saturated: u != action.u,
            e,
            e_dot,
            s,
            f_hat: estimate,
            // a measured start sets x_hat at the first step, so that the outputs at a
            // sample depend on that sample's inputs only
            x_hat: self.observer.x_hat,
            measures: self.monitor.measures(settings.monitor_start, time, e, u),
        }
    }

    /// The state at the next sample, `step` after the one the last outputs were computed at.
    pub fn step(&mut self, settings: &Settings, step: f64) -> Result<(), StepError> {
        let sample = self.sample;
        let mut observer = self.observer.clone();
        // the estimate the mode left holds, stored once the step has succeeded
        let mut left = None;
        if self.switches_observer(settings, sample.mode) {
            left = self.last_mode.map(|mode| (mode, observer.f_hat));
            observer.f_hat = self.estimate(settings, sample.mode);
        }
        if self.last_mode.is_none() && settings.observer_start == ObserverStart::Measured {
            observer.x_hat = sample.e_dot;
        }
        let nominal = nominal(settings, sample.mode);
        let inputs = ObserverInputs {
            e_dot: sample.e_dot,
            r_ddot: sample.reference.r_ddot,
            omega: sample.omega,
            u: sample.u,
            a: nominal.a,
            b: nominal.b,
        };
        let (f_hat, x_hat) = observer
            .propagated(settings.gains, &inputs, step)
            .ok_or(StepError::ObserverOutOfRange)?;
        if !(f_hat.is_finite() && x_hat.is_finite()) {
            return Err(StepError::ObserverNotFinite { f_hat, x_hat });
        }
        let twisting = sample.twisting_rate.map_or(self.twisting, |beta| {
            integrated(self.twisting, beta, sample.s, step)
        });
        if !twisting.is_finite() {
            return Err(StepError::TwistingNotFinite { v: twisting });
        }
        observer.f_hat = f_hat;
        observer.x_hat = x_hat;
        self.observer = observer;
        if let Some((mode, estimate)) = left {
            self.held_f_hat[mode] = Some(estimate);
        }
        self.last_mode = Some(sample.mode);
        self.twisting = twisting;
        self.last_applied = Some((sample.time, sample.u));
        self.monitor
            .record(settings.monitor_start, sample.time, sample.e, sample.u);
        Ok(())
    }

    /// The mode of the last step, None before the first.
    pub fn last_mode(&self) -> Option<usize> {
        self.last_mode
    }

    /// Whether every number held is finite, as a restored state must be.
    pub fn is_finite(&self) -> bool {
        let held = self.held_f_hat.iter().flatten().copied();
        let applied = self.last_applied.iter().flat_map(|&(t, u)| [t, u]);
        [self.observer.f_hat, self.observer.x_hat, self.twisting]
            .into_iter()
            .chain(held)
            .chain(applied)
            .all(f64::is_finite)
            && self.monitor.is_finite()
    }

    /// The running observer's `(f_hat, x_hat)` and the super-twisting integral `v`.
    pub fn estimates(&self) -> (f64, f64, f64) {
        (self.observer.f_hat, self.observer.x_hat, self.twisting)
    }

    /// Whether a step in `mode` enters another mode's observer.
    fn switches_observer(&self, settings: &Settings, mode: usize) -> bool {
        settings.observer_mode == ObserverMode::PerMode
            && self.last_mode.is_some_and(|last| last != mode)
    }

    /// The estimate the law uses at a sample in `mode`: the running one, or under `PerMode`
    /// right after a switch the one held for the mode entered.
    fn estimate(&self, settings: &Settings, mode: usize) -> f64 {
        if self.switches_observer(settings, mode) {
            self.held_f_hat[mode].unwrap_or(settings.f_hat_start)
        } else {
            self.observer.f_hat
        }
    }
}

fn nominal(settings: &Settings, mode: usize) -> NominalMode {
    NominalMode {
        a: settings.a[mode],
        b: settings.b[mode],
    }
}
