//! Glue of the FirstOrderLag FMU: its variables onto the lag.

use crate::core::lag::{advance, Method};
use fmi_cosim::Model;
use serde::{Deserialize, Serialize};
use std::fmt;

mod variables {
    include!(concat!(env!("OUT_DIR"), "/FirstOrderLag.rs"));
}
pub use variables::{Boolean, Integer, Real};

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct FirstOrderLag {
    u: f64,
    frozen: bool,
    y: f64,
    gain: f64,
    time_constant: f64,
    y_start: f64,
    method: i32,
    /// The lag's state; `y` shows it.
    state: f64,
}

impl FirstOrderLag {
    fn method(&self) -> Method {
        match variables::Method::from_value(self.method) {
            Some(variables::Method::Euler) => Method::Euler,
            Some(variables::Method::Exact) | None => Method::Exact,
        }
    }
}

impl Model for FirstOrderLag {
    fmi_cosim::accessors! {
        Real {
            U => u,
            Y => y,
            K => gain,
            T => time_constant,
            YStart => y_start,
        }
        Integer {
            Method => method,
        }
        Boolean {
            Frozen => frozen,
        }
    }

    /// `T > 0` is its declared minimum, which the layer checks.
    fn check_parameters(&self) -> Result<(), String> {
        Ok(())
    }

    fn check_states(&self) -> Result<(), String> {
        if self.state.is_finite() {
            Ok(())
        } else {
            Err(format!("the state {:?} is not finite", self.state))
        }
    }

    fn initialize(&mut self, _start_time: f64) {
        self.state = self.y_start;
    }

    fn update_outputs(&mut self, _time: f64) {
        self.y = self.state;
    }

    fn do_step(
        &mut self,
        _time: f64,
        step: f64,
        _events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<(), String> {
        if self.frozen {
            return Ok(());
        }
        let next = advance(self.state, self.u, self.gain, self.time_constant, step, self.method());
        if !next.is_finite() {
            return Err(format!("y became {next:?} with u = {} and K = {}", self.u, self.gain));
        }
        self.state = next;
        Ok(())
    }
}
