//! Glue of the SwitchedManipulator FMU: its variables onto the plant and switching cores.

use super::require;
use crate::core::plant::{Disturbance, JointState, ModeDynamics};
use crate::core::switching::{Mode, SwitchingLaw, SwitchingSignal};
use crate::core::time::same_instant_tolerance;
use fmi_cosim::Model;
use serde::{Deserialize, Serialize};
use std::fmt;

mod variables {
    include!(concat!(env!("OUT_DIR"), "/SwitchedManipulator.rs"));
}
pub use variables::{Boolean, Integer, Real};

/// Stops a runaway step (a tiny average dwell time with a long step) with an error.
const MAX_SWITCHES_PER_STEP: u32 = 100_000;

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct SwitchedManipulator {
    u: f64,
    mode_in: i32,
    theta: f64,
    omega: f64,
    sigma: i32,
    f: f64,
    a1: f64,
    a2: f64,
    b1: f64,
    b2: f64,
    f_offset1: f64,
    f_offset2: f64,
    f_amplitude1: f64,
    f_amplitude2: f64,
    f_frequency: f64,
    theta_start: f64,
    omega_start: f64,
    mode_start: i32,
    switching_law: i32,
    switching_law_code: i32,
    tau_d: f64,
    tau_a: f64,
    n0: i32,
    seed: i32,
    joint: JointState,
    signal: SwitchingSignal,
}

/// Mode numbers are range-checked when set (declared min 1, max 2), so only 1 and 2 arrive.
fn mode(number: i32) -> Mode {
    Mode::from_number(number).unwrap_or(Mode::One)
}

impl SwitchedManipulator {
    fn dynamics(&self, mode: Mode) -> ModeDynamics {
        let (a, b, offset, amplitude) = match mode {
            Mode::One => (self.a1, self.b1, self.f_offset1, self.f_amplitude1),
            Mode::Two => (self.a2, self.b2, self.f_offset2, self.f_amplitude2),
        };
        ModeDynamics {
            a,
            b,
            disturbance: Disturbance {
                offset,
                amplitude,
                frequency: self.f_frequency,
            },
        }
    }

    /// Both are range-checked when set, so every value names an item; a nonzero
    /// `switching_law_code` overrides the enumeration, for tools that cannot set one.
    fn law(&self) -> SwitchingLaw {
        let number = if self.switching_law_code != 0 {
            self.switching_law_code
        } else {
            self.switching_law
        };
        match variables::SwitchingLaw::from_value(number) {
            Some(variables::SwitchingLaw::Random) => SwitchingLaw::AverageDwell {
                average_dwell: self.tau_a,
                chatter_bound: self.n0.max(1) as u32,
                seed: u64::from(self.seed as u32),
            },
            Some(variables::SwitchingLaw::External) => SwitchingLaw::External,
            Some(variables::SwitchingLaw::Periodic) | None => {
                SwitchingLaw::Periodic { dwell: self.tau_d }
            }
        }
    }
}

impl Model for SwitchedManipulator {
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
            U => u,
            Theta => theta,
            Omega => omega,
            F => f,
            A1 => a1,
            A2 => a2,
            B1 => b1,
            B2 => b2,
            FOffset1 => f_offset1,
            FOffset2 => f_offset2,
            FAmplitude1 => f_amplitude1,
            FAmplitude2 => f_amplitude2,
            FFrequency => f_frequency,
            ThetaStart => theta_start,
            OmegaStart => omega_start,
            TauD => tau_d,
            TauA => tau_a,
        }
        Integer {
            ModeIn => mode_in,
            Sigma => sigma,
            ModeStart => mode_start,
            SwitchingLaw => switching_law,
            SwitchingLawCode => switching_law_code,
            N0 => n0,
            Seed => seed,
        }
        Boolean {}
    }

    fn check_parameters(&self) -> Result<(), String> {
        // a = 1/I: the input gain of a joint is positive
        require("a1", self.a1, self.a1 > 0.0, "the input gain must be > 0")?;
        require("a2", self.a2, self.a2 > 0.0, "the input gain must be > 0")?;
        require(
            "tau_D",
            self.tau_d,
            self.tau_d > 0.0,
            "the dwell time must be > 0",
        )?;
        require(
            "tau_a",
            self.tau_a,
            self.tau_a > 0.0,
            "the average dwell time must be > 0",
        )
    }

    fn check_states(&self) -> Result<(), String> {
        if !self.joint.is_finite() {
            return Err(format!(
                "the joint state (theta = {:?}, omega = {:?}) is not finite",
                self.joint.theta, self.joint.omega
            ));
        }
        if !self.signal.is_consistent() {
            return Err(
                "the switching signal is inconsistent: its mode, next switching instant or \
                 dwell budget is out of range"
                    .to_owned(),
            );
        }
        Ok(())
    }

    fn initialize(&mut self, start_time: f64) {
        self.joint = JointState {
            theta: self.theta_start,
            omega: self.omega_start,
        };
        let first = match self.law() {
            SwitchingLaw::External => mode(self.mode_in),
            _ => mode(self.mode_start),
        };
        self.signal = SwitchingSignal::new(self.law(), first, start_time);
    }

    fn update_outputs(&mut self, time: f64) {
        self.signal.command(mode(self.mode_in));
        let active = self.signal.mode();
        self.theta = self.joint.theta;
        self.omega = self.joint.omega;
        self.sigma = active.number();
        self.f = self.dynamics(active).disturbance.at(time);
    }

    /// Integrates in closed form, segment by segment, landing on every switching instant
    /// inside the step. A switch within floating-point noise of the step's end happens at
    /// the end, so that `t_k = k h` grids see the paper's instants on the grid.
    fn do_step(
        &mut self,
        time: f64,
        step: f64,
        events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<(), String> {
        // the step's end as a sum, for the switching instants only: the log shows the
        // communication point and the step as the importer passed them
        let end = time + step;
        let tolerance = same_instant_tolerance(end, step);
        let mut signal = self.signal.clone();
        let mut joint = self.joint;
        let mut now = time;
        let mut switches = 0;
        while signal.next_switch() <= end + tolerance {
            let at = signal.next_switch().max(now);
            let segment_end = if at < end - tolerance { at } else { end };
            joint = self
                .dynamics(signal.mode())
                .advance(joint, self.u, now, segment_end - now);
            now = segment_end;
            signal.switch();
            events(format_args!(
                "switched to mode {} at t = {at:?} (in the step from t = {time:?} by {step:?})",
                signal.mode().number()
            ));
            switches += 1;
            if switches > MAX_SWITCHES_PER_STEP {
                return Err(format!(
                    "more than {MAX_SWITCHES_PER_STEP} switching instants in one step; \
                     tau_a = {:?} is too small for a step of {step:?}",
                    self.tau_a
                ));
            }
        }
        if now < end {
            joint = self
                .dynamics(signal.mode())
                .advance(joint, self.u, now, end - now);
        }
        if !joint.is_finite() {
            return Err(format!(
                "the joint state became non-finite (theta = {:?}, omega = {:?}) with u = {:?}",
                joint.theta, joint.omega, self.u
            ));
        }
        self.joint = joint;
        self.signal = signal;
        Ok(())
    }
}
