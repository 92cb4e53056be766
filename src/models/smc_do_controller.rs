//! Glue of the SmcDoController FMU: its variables onto the sliding-mode law, the
//! disturbance observer and the reference generator.
//!
//! The controller itself, its sampled-data semantics and its state are the `smc-controller`
//! crate's, the source the firmware runs too; this glue checks the parameters and carries
//! the variables to and from it.

use super::checks::require;
use crate::core::switching::{Mode, ModeCount, MAX_MODES};
use fmi_cosim::Model;
use serde::{Deserialize, Serialize};
use smc_controller::actuator::ActuatorLimits;
use smc_controller::controller::{
    Controller, Inputs, ObserverMode, ObserverStart, Settings, StepError,
};
use smc_controller::observer::{ObserverGains, MAX_SCALED_ENTRY};
use smc_controller::reaching_law::ReachingLaw;
use smc_controller::reference::{ReferenceSample, SineReference};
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
    controller: Controller,
}

impl SmcDoController {
    /// `n_modes` is range-checked (1..8) when set.
    fn modes(&self) -> ModeCount {
        ModeCount::new(self.n_modes).unwrap_or(ModeCount::TWO)
    }

    /// The parameters as the controller takes them, Enumerations range-checked when set.
    fn settings(&self) -> Settings {
        use variables::{ObserverInit, ObserverMode as ModeItem, ReachingLaw as Item};
        let k_f = self.k_f;
        let reaching = match Item::from_value(self.reaching_law) {
            Some(Item::Saturation) => ReachingLaw::Saturation { k_f, phi: self.phi },
            Some(Item::Tanh) => ReachingLaw::Tanh { k_f, phi: self.phi },
            Some(Item::Exponential) => ReachingLaw::Exponential { k_f, q: self.q },
            Some(Item::SuperTwisting) => ReachingLaw::SuperTwisting {
                alpha: self.st_alpha,
                beta: self.st_beta,
            },
            Some(Item::Sign) | None => ReachingLaw::Sign { k_f },
        };
        Settings {
            c: self.c,
            reaching,
            gains: ObserverGains {
                k1: self.k1,
                k2: self.k2,
            },
            use_observer: self.use_observer,
            a: self.a,
            b: self.b,
            f_hat_start: self.f_hat_start,
            x_hat_start: self.x_hat_start,
            observer_start: if self.observer_init == ObserverInit::Measured as i32 {
                ObserverStart::Measured
            } else {
                ObserverStart::Given
            },
            observer_mode: if self.observer_mode == ModeItem::PerMode as i32 {
                ObserverMode::PerMode
            } else {
                ObserverMode::Shared
            },
            reference: self.internal_reference.then_some(SineReference {
                amplitude: self.r_amplitude,
                frequency: self.r_frequency,
                phase: self.r_phase,
            }),
            limits: ActuatorLimits {
                u_min: self.u_min,
                u_max: self.u_max,
                du_max: self.du_max,
            },
            monitor_start: self.monitor_start,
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
        if !self.controller.is_finite() {
            let (f_hat, x_hat, v) = self.controller.estimates();
            return Err(format!(
                "the controller state is not finite: observer f_hat = {f_hat:?}, x_hat = \
                 {x_hat:?}, super-twisting v = {v:?}, or a held estimate, the last applied \
                 torque or a tracking measure"
            ));
        }
        let modes = self.modes().get() as usize;
        if let Some(index) = self.controller.last_mode().filter(|&index| index >= modes) {
            return Err(format!(
                "the last mode {} is not a mode in use (1 to n_modes = {})",
                index + 1,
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
        self.controller = Controller::new(&self.settings());
    }

    /// In Model Exchange the controller is the sampled-data system co-simulation steps.
    fn sample_period(&self) -> Option<f64> {
        Some(self.sample_period)
    }

    fn update_outputs(&mut self, time: f64) {
        let inputs = Inputs {
            theta: self.theta,
            omega: self.omega,
            mode: mode_index(self.sigma),
            reference: ReferenceSample {
                r: self.r,
                r_dot: self.r_dot,
                r_ddot: self.r_ddot,
            },
        };
        let outputs = self.controller.outputs(&self.settings(), time, &inputs);
        self.u = outputs.u;
        self.u_demand = outputs.u_demand;
        self.u_saturated = outputs.u_saturated;
        self.e = outputs.e;
        self.e_dot = outputs.e_dot;
        self.s = outputs.s;
        self.f_hat = outputs.f_hat;
        self.x_hat = outputs.x_hat;
        self.e_rms = outputs.measures.e_rms;
        self.e_abs_max = outputs.measures.e_abs_max;
        self.u_variation_per_s = outputs.measures.u_variation_per_s;
    }

    fn do_step(
        &mut self,
        _time: f64,
        step: f64,
        _events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<(), String> {
        self.controller
            .step(&self.settings(), step)
            .map_err(|error| match error {
                StepError::ObserverOutOfRange => format!(
                    "the observer cannot be propagated over {step:?}: k1 = {:?}, k2 = {:?} \
                     times the step overflows the exact propagation (limit \
                     {MAX_SCALED_ENTRY:e})",
                    self.k1, self.k2
                ),
                StepError::ObserverNotFinite { f_hat, x_hat } => format!(
                    "the observer state became non-finite (f_hat {f_hat:?}, x_hat {x_hat:?}) \
                     with u = {:?}, e_dot = {:?}",
                    self.u, self.e_dot
                ),
                StepError::TwistingNotFinite { v } => format!(
                    "the super-twisting integral became {v:?} with st_beta = {:?}",
                    self.st_beta
                ),
            })
    }
}
