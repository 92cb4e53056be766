//! Glue of the SmcDoController FMU: its variables onto the sliding-mode law, the
//! disturbance observer and the reference generator.
//!
//! Sampled-data semantics: at a communication point the inputs are read and `u` is computed
//! (direct feedthrough); `fmi2DoStep` then propagates the observer over the step exactly,
//! with `u` and the inputs held.

use super::require;
use crate::core::observer::{DisturbanceObserver, ObserverGains, ObserverInputs, MAX_SCALED_ENTRY};
use crate::core::reference::{ReferenceSample, SineReference};
use crate::core::sliding_mode::{NominalMode, SlidingModeLaw};
use crate::core::switching::Mode;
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
    a1: f64,
    a2: f64,
    b1: f64,
    b2: f64,
    f_hat_start: f64,
    x_hat_start: f64,
    internal_reference: bool,
    r_amplitude: f64,
    r_frequency: f64,
    r_phase: f64,
    observer: DisturbanceObserver,
    /// The reference the outputs were computed from; the step propagates with it. Derived,
    /// so recomputed after a restore rather than saved.
    #[serde(skip)]
    reference_used: ReferenceSample,
}

impl SmcDoController {
    /// `sigma` is range-checked when set (declared min 1, max 2), so only 1 and 2 arrive.
    fn nominal(&self) -> NominalMode {
        match Mode::from_number(self.sigma) {
            Some(Mode::Two) => NominalMode {
                a: self.a2,
                b: self.b2,
            },
            _ => NominalMode {
                a: self.a1,
                b: self.b1,
            },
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

impl Model for SmcDoController {
    const MODEL_IDENTIFIER: &'static str = variables::MODEL_IDENTIFIER;
    const GUID: &'static str = variables::GUID;
    const INSTANTIATION_TOKEN: &'static str = variables::INSTANTIATION_TOKEN;
    const TIME_VALUE_REFERENCE: u32 = variables::TIME_VR;
    const LOG_CATEGORIES: &'static [&'static str] = variables::LOG_CATEGORIES;
    type Real = Real;
    type Integer = Integer;
    type Boolean = Boolean;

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
            A1 => a1,
            A2 => a2,
            B1 => b1,
            B2 => b2,
            FHatStart => f_hat_start,
            XHatStart => x_hat_start,
            RAmplitude => r_amplitude,
            RFrequency => r_frequency,
            RPhase => r_phase,
        }
        Integer {
            Sigma => sigma,
        }
        Boolean {
            UseObserver => use_observer,
            InternalReference => internal_reference,
        }
    }

    fn check_parameters(&self) -> Result<(), String> {
        require(
            "c",
            self.c,
            self.c > 0.0,
            "the sliding surface slope must be > 0",
        )?;
        require(
            "k_f",
            self.k_f,
            self.k_f >= 0.0,
            "the switching gain must be >= 0",
        )?;
        require(
            "k1",
            self.k1,
            self.k1 > 0.0,
            "the observer gain must be > 0",
        )?;
        require(
            "k2",
            self.k2,
            self.k2 > 0.0,
            "the observer gain must be > 0",
        )?;
        require(
            "a1",
            self.a1,
            self.a1 > 0.0,
            "the nominal input gain must be > 0",
        )?;
        require(
            "a2",
            self.a2,
            self.a2 > 0.0,
            "the nominal input gain must be > 0",
        )
    }

    fn check_states(&self) -> Result<(), String> {
        let observer = &self.observer;
        if observer.f_hat.is_finite() && observer.x_hat.is_finite() {
            Ok(())
        } else {
            Err(format!(
                "the observer state (f_hat {}, x_hat {}) is not finite",
                observer.f_hat, observer.x_hat
            ))
        }
    }

    fn initialize(&mut self, _start_time: f64) {
        self.observer = DisturbanceObserver::new(self.f_hat_start, self.x_hat_start);
    }

    fn update_outputs(&mut self, time: f64) {
        let law = SlidingModeLaw {
            c: self.c,
            k_f: self.k_f,
        };
        let f_hat_used = if self.use_observer {
            self.observer.f_hat
        } else {
            0.0
        };
        self.reference_used = self.reference(time);
        let action = law.control(
            self.nominal(),
            self.reference_used,
            self.theta,
            self.omega,
            f_hat_used,
        );
        self.u = action.u;
        self.e = action.e;
        self.e_dot = action.e_dot;
        self.s = action.s;
        self.f_hat = self.observer.f_hat;
        self.x_hat = self.observer.x_hat;
    }

    fn do_step(
        &mut self,
        _time: f64,
        step: f64,
        _events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<(), String> {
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
                "the observer cannot be propagated over {step}: k1 = {}, k2 = {} times the \
                 step overflows the exact propagation (limit {MAX_SCALED_ENTRY:e})",
                self.k1, self.k2
            ));
        };
        if !(f_hat.is_finite() && x_hat.is_finite()) {
            return Err(format!(
                "the observer state became non-finite (f_hat {f_hat}, x_hat {x_hat}) with \
                 u = {}, e_dot = {}",
                self.u, self.e_dot
            ));
        }
        self.observer.f_hat = f_hat;
        self.observer.x_hat = x_hat;
        Ok(())
    }
}
