//! Glue of the SmcDoController FMU: its variables onto the sliding-mode law, the
//! disturbance observer and the reference generator.
//!
//! Sampled-data semantics: at a communication point the inputs are read and `u` is computed
//! (direct feedthrough): the law's demand, then the actuator's rate and range; a step then
//! propagates the observer over the step exactly, with the applied `u` and the inputs held,
//! and the super-twisting integral by one Euler step.
//!
//! With `observer_mode = per_mode` one estimate is held per mode and only the active mode's
//! observer runs: at a step in another mode than the last one, the estimate of the mode left
//! is held and the one of the mode entered resumes (from `f_hat_start` the first time), while
//! `x_hat`, an estimate of the continuous `e'`, carries on.

use super::checks::require;
use crate::core::actuator::ActuatorLimits;
use crate::core::monitor::TrackingMonitor;
use crate::core::observer::{DisturbanceObserver, ObserverGains, ObserverInputs, MAX_SCALED_ENTRY};
use crate::core::reaching_law::{integrated, ReachingLaw};
use crate::core::reference::{ReferenceSample, SineReference};
use crate::core::sliding_mode::{NominalMode, SlidingModeLaw};
use crate::core::switching::{Mode, ModeCount, MAX_MODES};
use fmi_cosim::Model;
use serde::{Deserialize, Serialize};
use std::fmt;

mod variables {
    include!(concat!(env!("OUT_DIR"), "/SmcDoController.rs"));
}
pub use variables::{Boolean, Integer, Real};

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct SmcDoController {
    theta: f64,
    omega: f64,
    sigma: i32,
    r: f64,
    r_dot: f64,
    r_ddot: f64,
    u: f64,
    e: f64,
    e_dot: f64,
    s: f64,
    f_hat: f64,
    x_hat: f64,
    c: f64,
    k_f: f64,
    k1: f64,
    k2: f64,
    use_observer: bool,
    /// The nominal `a_i` and `b_i` of modes 1 to 8.
    a: [f64; MAX_MODES],
    b: [f64; MAX_MODES],
    n_modes: i32,
    f_hat_start: f64,
    x_hat_start: f64,
    internal_reference: bool,
    r_amplitude: f64,
    r_frequency: f64,
    r_phase: f64,
    reaching_law: i32,
    phi: f64,
    q: f64,
    st_alpha: f64,
    st_beta: f64,
    u_min: f64,
    u_max: f64,
    du_max: f64,
    u_demand: f64,
    u_saturated: bool,
    observer_init: i32,
    observer_mode: i32,
    monitor_start: f64,
    sample_period: f64,
    e_rms: f64,
    e_abs_max: f64,
    u_variation_per_s: f64,
    /// The samples of the tracking measures taken so far.
    monitor: TrackingMonitor,
    /// The time the outputs were computed at, which the tracking measures' sample carries:
    /// the step may start at the master's reading of that instant, a rounding apart.
    sampled_at: f64,
    /// The running observer: the active mode's under `per_mode`.
    observer: DisturbanceObserver,
    /// Under `per_mode`, the estimate each mode's observer held when it was last left.
    held_f_hat: [Option<f64>; MAX_MODES],
    /// The mode of the last step, `None` before the first.
    last_mode: Option<i32>,
    /// The super-twisting integral `v`.
    twisting: f64,
    /// `st_beta` while the law in force is super-twisting: what the step integrates `v`
    /// with. Set with the outputs, which a step always follows.
    twisting_rate: Option<f64>,
    /// The time and the applied torque of the last step, for the rate limit.
    last_applied: Option<(f64, f64)>,
    /// The reference the outputs were computed from; the step propagates with it. Saved
    /// with the FMU state: in Model Exchange the outputs hold between samples, so a restored
    /// state steps from these, not from outputs computed again.
    reference_used: ReferenceSample,
}

impl SmcDoController {
    fn nominal(&self) -> NominalMode {
        let index = mode_index(self.sigma);
        NominalMode {
            a: self.a[index],
            b: self.b[index],
        }
    }

    /// `n_modes` is range-checked (1..8) when set.
    fn modes(&self) -> ModeCount {
        ModeCount::new(self.n_modes).unwrap_or(ModeCount::TWO)
    }

    /// The range-checked item of `reaching_law`, with its gains.
    fn reaching(&self) -> ReachingLaw {
        use variables::ReachingLaw as Item;
        let k_f = self.k_f;
        match Item::from_value(self.reaching_law) {
            Some(Item::Saturation) => ReachingLaw::Saturation { k_f, phi: self.phi },
            Some(Item::Tanh) => ReachingLaw::Tanh { k_f, phi: self.phi },
            Some(Item::Exponential) => ReachingLaw::Exponential { k_f, q: self.q },
            Some(Item::SuperTwisting) => ReachingLaw::SuperTwisting {
                alpha: self.st_alpha,
                beta: self.st_beta,
            },
            Some(Item::Sign) | None => ReachingLaw::Sign { k_f },
        }
    }

    fn limits(&self) -> ActuatorLimits {
        ActuatorLimits {
            u_min: self.u_min,
            u_max: self.u_max,
            du_max: self.du_max,
        }
    }

    fn per_mode(&self) -> bool {
        self.observer_mode == variables::ObserverMode::PerMode as i32
    }

    fn measured_start(&self) -> bool {
        self.observer_init == variables::ObserverInit::Measured as i32
    }

    /// Whether a step in mode `sigma` enters another mode's observer.
    fn switches_observer(&self) -> bool {
        self.per_mode() && self.last_mode.is_some_and(|mode| mode != self.sigma)
    }

    /// The estimate the law uses at this sample: the running one, or under `per_mode` right
    /// after a switch the one held for the mode entered.
    fn estimate(&self) -> f64 {
        if self.switches_observer() {
            self.held_f_hat[mode_index(self.sigma)].unwrap_or(self.f_hat_start)
        } else {
            self.observer.f_hat
        }
    }

    fn reference(&self, time: f64) -> ReferenceSample {
        if self.internal_reference {
            SineReference {
                amplitude: self.r_amplitude,
                frequency: self.r_frequency,
                phase: self.r_phase,
            }
            .sample(time)
        } else {
            ReferenceSample {
                r: self.r,
                r_dot: self.r_dot,
                r_ddot: self.r_ddot,
            }
        }
    }
}

/// `sigma` is range-checked against `n_modes` when set, and `n_modes` against 1..8.
fn mode_index(sigma: i32) -> usize {
    Mode::from_number(sigma).unwrap_or(Mode::FIRST).index()
}

impl Model for SmcDoController {
    fmi_cosim::accessors! {
        Real {
            Theta => theta,
            Omega => omega,
            R => r,
            RDot => r_dot,
            RDdot => r_ddot,
            U => u,
            E => e,
            EDot => e_dot,
            S => s,
            FHat => f_hat,
            XHat => x_hat,
            C => c,
            KF => k_f,
            K1 => k1,
            K2 => k2,
            A1 => a[0],
            A2 => a[1],
            A3 => a[2],
            A4 => a[3],
            A5 => a[4],
            A6 => a[5],
            A7 => a[6],
            A8 => a[7],
            B1 => b[0],
            B2 => b[1],
            B3 => b[2],
            B4 => b[3],
            B5 => b[4],
            B6 => b[5],
            B7 => b[6],
            B8 => b[7],
            FHatStart => f_hat_start,
            XHatStart => x_hat_start,
            RAmplitude => r_amplitude,
            RFrequency => r_frequency,
            RPhase => r_phase,
            Phi => phi,
            Q => q,
            StAlpha => st_alpha,
            StBeta => st_beta,
            UMin => u_min,
            UMax => u_max,
            DuMax => du_max,
            UDemand => u_demand,
            MonitorStart => monitor_start,
            SamplePeriod => sample_period,
            ERms => e_rms,
            EAbsMax => e_abs_max,
            UVariationPerS => u_variation_per_s,
        }
        Integer {
            Sigma => sigma,
            ReachingLaw => reaching_law,
            ObserverInit => observer_init,
            ObserverMode => observer_mode,
            NModes => n_modes,
        }
        Boolean {
            UseObserver => use_observer,
            InternalReference => internal_reference,
            USaturated => u_saturated,
        }
    }

    /// The declared ranges (`c > 0`, `k_f >= 0`, the observer's and the reaching laws'
    /// gains, the rate limit) are the layer's to check; these are the conditions no
    /// declaration states: the modes in use, and one bound below the other.
    fn check_parameters(&self) -> Result<(), String> {
        for (index, &a) in self.a.iter().enumerate().take(self.modes().get() as usize) {
            require(
                &format!("a{}", index + 1),
                a,
                a > 0.0,
                "the nominal input gain must be > 0",
            )?;
        }
        if let Some(why) = super::checks::mode_refusal("sigma", self.sigma, self.n_modes) {
            return Err(why);
        }
        if self.u_min > self.u_max {
            return Err(format!(
                "u_min = {:?} is invalid: it is above u_max = {:?}",
                self.u_min, self.u_max
            ));
        }
        Ok(())
    }

    fn check_states(&self) -> Result<(), String> {
        let observer = &self.observer;
        let held = self.held_f_hat.iter().flatten();
        let applied = self.last_applied.iter().flat_map(|&(t, u)| [t, u]);
        let finite = [observer.f_hat, observer.x_hat, self.twisting]
            .into_iter()
            .chain(held.copied())
            .chain(applied)
            .all(f64::is_finite)
            && self.monitor.is_finite();
        if !finite {
            return Err(format!(
                "the controller state is not finite: observer f_hat = {:?}, x_hat = {:?}, \
                 super-twisting v = {:?}, or a held estimate, the last applied torque or a \
                 tracking measure",
                observer.f_hat, observer.x_hat, self.twisting
            ));
        }
        if let Some(mode) = self.last_mode.filter(|mode| !(1..=self.n_modes).contains(mode)) {
            return Err(format!(
                "the last mode {mode} is not a mode in use (1 to n_modes = {})",
                self.n_modes
            ));
        }
        Ok(())
    }

    fn input_refusal(&self, variable: Integer, value: i32) -> Option<String> {
        (variable == Integer::Sigma)
            .then(|| super::checks::mode_refusal("sigma", value, self.n_modes))
            .flatten()
    }

    fn initialize(&mut self, _start_time: f64) {
        self.observer = DisturbanceObserver::new(self.f_hat_start, self.x_hat_start);
        self.held_f_hat = [None; MAX_MODES];
        self.last_mode = None;
        self.twisting = 0.0;
        self.last_applied = None;
        self.monitor = TrackingMonitor::default();
    }

    /// In Model Exchange the controller is the sampled-data system co-simulation steps.
    fn sample_period(&self) -> Option<f64> {
        Some(self.sample_period)
    }

    fn update_outputs(&mut self, time: f64) {
        let reaching = self.reaching();
        self.twisting_rate = reaching.integral_gain();
        let law = SlidingModeLaw {
            c: self.c,
            reaching,
        };
        let estimate = self.estimate();
        let f_hat_used = if self.use_observer { estimate } else { 0.0 };
        self.reference_used = self.reference(time);
        let action = law.control(
            self.nominal(),
            self.reference_used,
            self.theta,
            self.omega,
            f_hat_used,
            self.twisting,
        );
        self.u_demand = action.u;
        self.u = self.limits().applied(action.u, time, self.last_applied);
        self.u_saturated = self.u != self.u_demand;
        self.e = action.e;
        self.e_dot = action.e_dot;
        self.s = action.s;
        self.f_hat = estimate;
        // the observer's own state: a measured start sets it at the first step, so that the
        // outputs at a point depend on that point's inputs as ModelStructure says
        self.x_hat = self.observer.x_hat;
        self.sampled_at = time;
        let measures = self
            .monitor
            .measures(self.monitor_start, time, self.e, self.u);
        self.e_rms = measures.e_rms;
        self.e_abs_max = measures.e_abs_max;
        self.u_variation_per_s = measures.u_variation_per_s;
    }

    fn do_step(
        &mut self,
        time: f64,
        step: f64,
        _events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<(), String> {
        // the step starts from the running observer, or from the handover at a switch, or
        // from the measured e' at a measured start; on error the observer is put back
        let before = (self.observer.f_hat, self.observer.x_hat);
        // the estimate the mode left holds, stored once the step has succeeded
        let mut left = None;
        if self.switches_observer() {
            left = self.last_mode.map(|mode| (mode_index(mode), before.0));
            self.observer.f_hat = self.estimate();
        }
        if self.last_mode.is_none() && self.measured_start() {
            self.observer.x_hat = self.e_dot;
        }
        let result = self.propagate(step);
        if result.is_err() {
            (self.observer.f_hat, self.observer.x_hat) = before;
        }
        let (f_hat, x_hat, twisting) = result?;
        self.observer.f_hat = f_hat;
        self.observer.x_hat = x_hat;
        if let Some((index, estimate)) = left {
            self.held_f_hat[index] = Some(estimate);
        }
        self.last_mode = Some(self.sigma);
        self.twisting = twisting;
        self.last_applied = Some((time, self.u));
        self.monitor
            .record(self.monitor_start, self.sampled_at, self.e, self.u);
        Ok(())
    }
}

impl SmcDoController {
    /// The observer's estimates and the super-twisting integral after `step`, from the
    /// observer's current state, with the applied `u` and the inputs held.
    fn propagate(&mut self, step: f64) -> Result<(f64, f64, f64), String> {
        let nominal = self.nominal();
        let inputs = ObserverInputs {
            e_dot: self.e_dot,
            r_ddot: self.reference_used.r_ddot,
            omega: self.omega,
            u: self.u,
            a: nominal.a,
            b: nominal.b,
        };
        let gains = ObserverGains {
            k1: self.k1,
            k2: self.k2,
        };
        let Some((f_hat, x_hat)) = self.observer.propagated(gains, &inputs, step) else {
            return Err(format!(
                "the observer cannot be propagated over {step:?}: k1 = {:?}, k2 = {:?} times the \
                 step overflows the exact propagation (limit {MAX_SCALED_ENTRY:e})",
                self.k1, self.k2
            ));
        };
        if !(f_hat.is_finite() && x_hat.is_finite()) {
            return Err(format!(
                "the observer state became non-finite (f_hat {f_hat:?}, x_hat {x_hat:?}) with \
                 u = {:?}, e_dot = {:?}",
                self.u, self.e_dot
            ));
        }
        let twisting = self
            .twisting_rate
            .map_or(self.twisting, |beta| integrated(self.twisting, beta, self.s, step));
        if !twisting.is_finite() {
            return Err(format!(
                "the super-twisting integral became {twisting:?} with st_beta = {:?}",
                self.st_beta
            ));
        }
        Ok((f_hat, x_hat, twisting))
    }
}
