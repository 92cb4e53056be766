//! Glue of the SwitchedManipulator FMU: its variables onto the plant and switching cores.

use super::checks::require;
use crate::core::manipulator::{Link, PhysicalMode, Tolerances};
use crate::core::plant::{Disturbance, JointState, ModeDynamics};
use crate::core::stick_slip::{FrictionPhase, StickSlipMode, Transition};
use crate::core::switching::{Mode, ModeCount, SwitchingLaw, SwitchingSignal, MAX_MODES};
use smc_controller::time::same_instant_tolerance;
use fmi_cosim::Model;
use serde::{Deserialize, Serialize};
use std::fmt;

mod variables {
    include!(concat!(env!("OUT_DIR"), "/SwitchedManipulator.rs"));
}
pub use variables::{Boolean, Integer, Real};

/// A hundred times a double's relative rounding: the tightest relative error a step can
/// be asked for.
const MIN_RELATIVE_TOLERANCE: f64 = 100.0 * f64::EPSILON;

/// Stops a runaway step (a tiny average dwell time with a long step) with an error.
const MAX_SWITCHES_PER_STEP: u32 = 100_000;

/// The parameters of one mode: eq. (3)'s for the lumped model, eq. (1)'s for the physical.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
struct ModeParameters {
    a: f64,
    b: f64,
    f_offset: f64,
    f_amplitude: f64,
    inertia: f64,
    inertia_error: f64,
    damping: f64,
    damping_error: f64,
    stiffness: f64,
    mass: f64,
    length: f64,
    viscous_friction: f64,
    coulomb_friction: f64,
    static_friction: f64,
}

impl ModeParameters {
    /// Eq. (1)'s conditions, for a mode in use; `number` names it in the message.
    fn check_physical(&self, number: usize) -> Result<(), String> {
        let name = |symbol: &str| format!("{symbol}{number}");
        require(
            &name("I"),
            self.inertia,
            self.inertia > 0.0,
            "the nominal inertia must be > 0",
        )?;
        let inertia = self.inertia + self.inertia_error;
        require(
            &name("dI"),
            self.inertia_error,
            inertia > 0.0,
            &format!(
                "the true inertia I{number} + dI{number} = {inertia:?} must be > 0"
            ),
        )?;
        require(
            &name("l"),
            self.length,
            self.length > 0.0,
            "the distance to the centre of mass must be > 0",
        )
    }
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct SwitchedManipulator {
    u: f64,
    mode_in: i32,
    theta: f64,
    omega: f64,
    sigma: i32,
    f: f64,
    mode1: ModeParameters,
    mode2: ModeParameters,
    mode3: ModeParameters,
    mode4: ModeParameters,
    mode5: ModeParameters,
    mode6: ModeParameters,
    mode7: ModeParameters,
    mode8: ModeParameters,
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
    n_modes: i32,
    plant_model: i32,
    plant_model_code: i32,
    gravity: f64,
    stiction_velocity: f64,
    rtol: f64,
    atol: f64,
    theta_derivative: f64,
    omega_derivative: f64,
    friction_model: i32,
    friction_indicator: f64,
    joint: JointState,
    /// Stick-slip friction's phase; unused by the other models.
    friction_phase: FrictionPhase,
    signal: SwitchingSignal,
}

/// Mode numbers are range-checked against `n_modes` when set, and `n_modes` against 1..8,
/// so only modes in use arrive.
fn mode(number: i32) -> Mode {
    Mode::from_number(number).unwrap_or(Mode::FIRST)
}

/// What a mode integrates: eq. (3) in closed form, or eq. (1) with error control, its
/// friction smooth or stick-slip.
enum Dynamics {
    Lumped(ModeDynamics),
    Physical(PhysicalMode, Tolerances),
    StickSlip(StickSlipMode, Tolerances),
}

impl SwitchedManipulator {
    fn parameters(&self, mode: Mode) -> &ModeParameters {
        match mode.number() {
            1 => &self.mode1,
            2 => &self.mode2,
            3 => &self.mode3,
            4 => &self.mode4,
            5 => &self.mode5,
            6 => &self.mode6,
            7 => &self.mode7,
            _ => &self.mode8,
        }
    }

    /// `n_modes` is range-checked (1..8) when set.
    fn modes(&self) -> ModeCount {
        ModeCount::new(self.n_modes).unwrap_or(ModeCount::TWO)
    }

    /// Both are range-checked when set; a nonzero `plant_model_code` overrides the
    /// enumeration, for tools that cannot set one.
    fn physical(&self) -> bool {
        let number = if self.plant_model_code != 0 {
            self.plant_model_code
        } else {
            self.plant_model
        };
        number == variables::PlantModel::Physical as i32
    }

    /// `friction_model` is range-checked when set; only the physical model has friction.
    fn stick_slip(&self) -> bool {
        self.physical() && self.friction_model == variables::FrictionModel::StickSlip as i32
    }

    fn dynamics(&self, mode: Mode) -> Dynamics {
        let p = self.parameters(mode);
        if self.physical() {
            let link = Link {
                inertia: p.inertia,
                inertia_error: p.inertia_error,
                damping: p.damping,
                damping_error: p.damping_error,
                stiffness: p.stiffness,
                mass: p.mass,
                length: p.length,
                viscous_friction: p.viscous_friction,
                coulomb_friction: p.coulomb_friction,
            };
            let physical = PhysicalMode {
                link,
                gravity: self.gravity,
                stiction_velocity: self.stiction_velocity,
            };
            let tolerances = Tolerances {
                relative: self.rtol,
                absolute: self.atol,
            };
            if self.stick_slip() {
                let stick_slip = StickSlipMode {
                    mode: physical,
                    static_friction: p.static_friction,
                };
                return Dynamics::StickSlip(stick_slip, tolerances);
            }
            Dynamics::Physical(physical, tolerances)
        } else {
            Dynamics::Lumped(ModeDynamics {
                a: p.a,
                b: p.b,
                disturbance: Disturbance {
                    offset: p.f_offset,
                    amplitude: p.f_amplitude,
                    frequency: self.f_frequency,
                },
            })
        }
    }

    /// The state and friction phase after `duration` from `now` in `mode` with `u` held;
    /// stick-slip's stops and breakaways go to `transitions`, timed from `now`.
    #[inline(always)]
    fn advance(
        &self,
        mode: Mode,
        joint: JointState,
        phase: FrictionPhase,
        now: f64,
        duration: f64,
        transitions: &mut Vec<Transition>,
    ) -> Result<(JointState, FrictionPhase), String> {
        let failed = |why: String| {
            format!(
                "the integration of eq. (1) from t = {now:?} over {duration:?} failed: {why} \
                 (x counts from t = {now:?}; a small v_s = {:?} makes the friction stiff near \
                 rest, and tight rtol and atol take more steps)",
                self.stiction_velocity
            )
        };
        match self.dynamics(mode) {
            Dynamics::Lumped(lumped) => Ok((lumped.advance(joint, self.u, now, duration), phase)),
            Dynamics::Physical(physical, tolerances) => physical
                .advance(joint, self.u, duration, tolerances)
                .map(|joint| (joint, phase))
                .map_err(failed),
            Dynamics::StickSlip(stick_slip, tolerances) => stick_slip
                .advance(joint, phase, self.u, duration, tolerances, transitions)
                .map_err(failed),
        }
    }

    /// `theta''` of `mode` at `time` in the current state and torque.
    fn acceleration(&self, mode: Mode, time: f64) -> f64 {
        match self.dynamics(mode) {
            Dynamics::Lumped(lumped) => lumped.acceleration(self.joint, self.u, time),
            Dynamics::Physical(physical, _) => {
                physical.acceleration(self.joint.theta, self.joint.omega, self.u)
            }
            Dynamics::StickSlip(stick_slip, _) => {
                stick_slip.acceleration(self.friction_phase, self.joint, self.u)
            }
        }
    }

    /// The lumped disturbance of `mode` at `time` in the current state and torque.
    fn disturbance(&self, mode: Mode, time: f64) -> f64 {
        match self.dynamics(mode) {
            Dynamics::Lumped(lumped) => lumped.disturbance.at(time),
            Dynamics::Physical(physical, _) => {
                physical.lumped_disturbance(self.joint.theta, self.joint.omega, self.u)
            }
            Dynamics::StickSlip(stick_slip, _) => {
                stick_slip.lumped_disturbance(self.friction_phase, self.joint, self.u)
            }
        }
    }

    /// Recomputes the outputs that depend on `u` after it changed: `f` of the physical model.
    /// (The lumped `f` does not depend on `u`.)
    pub fn torque_changed(&mut self, time: f64) {
        if self.physical() {
            self.f = self.disturbance(self.signal.mode(), time);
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
    fmi_cosim::accessors! {
        Real {
            U => u,
            Theta => theta,
            Omega => omega,
            F => f,
            A1 => mode1.a,
            A2 => mode2.a,
            A3 => mode3.a,
            A4 => mode4.a,
            A5 => mode5.a,
            A6 => mode6.a,
            A7 => mode7.a,
            A8 => mode8.a,
            B1 => mode1.b,
            B2 => mode2.b,
            B3 => mode3.b,
            B4 => mode4.b,
            B5 => mode5.b,
            B6 => mode6.b,
            B7 => mode7.b,
            B8 => mode8.b,
            FOffset1 => mode1.f_offset,
            FOffset2 => mode2.f_offset,
            FOffset3 => mode3.f_offset,
            FOffset4 => mode4.f_offset,
            FOffset5 => mode5.f_offset,
            FOffset6 => mode6.f_offset,
            FOffset7 => mode7.f_offset,
            FOffset8 => mode8.f_offset,
            FAmplitude1 => mode1.f_amplitude,
            FAmplitude2 => mode2.f_amplitude,
            FAmplitude3 => mode3.f_amplitude,
            FAmplitude4 => mode4.f_amplitude,
            FAmplitude5 => mode5.f_amplitude,
            FAmplitude6 => mode6.f_amplitude,
            FAmplitude7 => mode7.f_amplitude,
            FAmplitude8 => mode8.f_amplitude,
            I1 => mode1.inertia,
            I2 => mode2.inertia,
            I3 => mode3.inertia,
            I4 => mode4.inertia,
            I5 => mode5.inertia,
            I6 => mode6.inertia,
            I7 => mode7.inertia,
            I8 => mode8.inertia,
            DI1 => mode1.inertia_error,
            DI2 => mode2.inertia_error,
            DI3 => mode3.inertia_error,
            DI4 => mode4.inertia_error,
            DI5 => mode5.inertia_error,
            DI6 => mode6.inertia_error,
            DI7 => mode7.inertia_error,
            DI8 => mode8.inertia_error,
            D1 => mode1.damping,
            D2 => mode2.damping,
            D3 => mode3.damping,
            D4 => mode4.damping,
            D5 => mode5.damping,
            D6 => mode6.damping,
            D7 => mode7.damping,
            D8 => mode8.damping,
            Dd1 => mode1.damping_error,
            Dd2 => mode2.damping_error,
            Dd3 => mode3.damping_error,
            Dd4 => mode4.damping_error,
            Dd5 => mode5.damping_error,
            Dd6 => mode6.damping_error,
            Dd7 => mode7.damping_error,
            Dd8 => mode8.damping_error,
            Delta01 => mode1.stiffness,
            Delta02 => mode2.stiffness,
            Delta03 => mode3.stiffness,
            Delta04 => mode4.stiffness,
            Delta05 => mode5.stiffness,
            Delta06 => mode6.stiffness,
            Delta07 => mode7.stiffness,
            Delta08 => mode8.stiffness,
            M1 => mode1.mass,
            M2 => mode2.mass,
            M3 => mode3.mass,
            M4 => mode4.mass,
            M5 => mode5.mass,
            M6 => mode6.mass,
            M7 => mode7.mass,
            M8 => mode8.mass,
            L1 => mode1.length,
            L2 => mode2.length,
            L3 => mode3.length,
            L4 => mode4.length,
            L5 => mode5.length,
            L6 => mode6.length,
            L7 => mode7.length,
            L8 => mode8.length,
            FV1 => mode1.viscous_friction,
            FV2 => mode2.viscous_friction,
            FV3 => mode3.viscous_friction,
            FV4 => mode4.viscous_friction,
            FV5 => mode5.viscous_friction,
            FV6 => mode6.viscous_friction,
            FV7 => mode7.viscous_friction,
            FV8 => mode8.viscous_friction,
            FC1 => mode1.coulomb_friction,
            FC2 => mode2.coulomb_friction,
            FC3 => mode3.coulomb_friction,
            FC4 => mode4.coulomb_friction,
            FC5 => mode5.coulomb_friction,
            FC6 => mode6.coulomb_friction,
            FC7 => mode7.coulomb_friction,
            FC8 => mode8.coulomb_friction,
            FFrequency => f_frequency,
            ThetaStart => theta_start,
            OmegaStart => omega_start,
            TauD => tau_d,
            TauA => tau_a,
            G => gravity,
            VS => stiction_velocity,
            Rtol => rtol,
            Atol => atol,
            DerTheta => theta_derivative,
            DerOmega => omega_derivative,
            FS1 => mode1.static_friction,
            FS2 => mode2.static_friction,
            FS3 => mode3.static_friction,
            FS4 => mode4.static_friction,
            FS5 => mode5.static_friction,
            FS6 => mode6.static_friction,
            FS7 => mode7.static_friction,
            FS8 => mode8.static_friction,
            EventIndicatorFriction => friction_indicator,
        }
        Integer {
            ModeIn => mode_in,
            Sigma => sigma,
            ModeStart => mode_start,
            SwitchingLaw => switching_law,
            SwitchingLawCode => switching_law_code,
            N0 => n0,
            Seed => seed,
            NModes => n_modes,
            PlantModel => plant_model,
            PlantModelCode => plant_model_code,
            FrictionModel => friction_model,
        }
        Boolean {}
    }

    /// Only what is in force is checked: the modes in use, and of them the model chosen. The
    /// declared ranges (the dwell times, the dampings) are the layer's to check.
    fn check_parameters(&self) -> Result<(), String> {
        for number in 1..=self.modes().get() as usize {
            let parameters = self.parameters(mode(number as i32));
            if self.physical() {
                parameters.check_physical(number)?;
            } else {
                // a = 1/I: the input gain of a joint is positive
                require(
                    &format!("a{number}"),
                    parameters.a,
                    parameters.a > 0.0,
                    "the input gain must be > 0",
                )?;
            }
        }
        if self.stick_slip() {
            for number in 1..=self.modes().get() as usize {
                let p = self.parameters(mode(number as i32));
                require(
                    &format!("F_s{number}"),
                    p.static_friction,
                    p.static_friction >= p.coulomb_friction,
                    &format!(
                        "the static friction must be at least the Coulomb friction F_c{number} \
                         = {:?}",
                        p.coulomb_friction
                    ),
                )?;
            }
        }
        if self.physical() {
            require(
                "v_s",
                self.stiction_velocity,
                self.stiction_velocity > 0.0,
                "the friction's smoothing velocity must be > 0",
            )?;
            require(
                "rtol",
                self.rtol,
                (MIN_RELATIVE_TOLERANCE..1.0).contains(&self.rtol),
                &format!(
                    "the relative tolerance must be in [{MIN_RELATIVE_TOLERANCE:e}, 1): below, \
                     it asks for less than a double's rounding; at 1 or above, for no accuracy"
                ),
            )?;
            require(
                "atol",
                self.atol,
                self.atol > 0.0 && self.atol < 1.0,
                "the absolute tolerance must be in (0, 1) rad (or rad/s)",
            )?;
        }
        // the input as the refusal when it is set later has it, under every law
        if let Some(why) = super::checks::mode_refusal("mode_in", self.mode_in, self.n_modes) {
            return Err(why);
        }
        if self.law() == SwitchingLaw::External {
            return Ok(());
        }
        super::checks::mode_refusal("mode_start", self.mode_start, self.n_modes)
            .map_or(Ok(()), Err)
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
        if self.signal.modes() != self.modes() {
            return Err(format!(
                "the switching signal ranges over {} modes, not n_modes = {}",
                self.signal.modes().get(),
                self.n_modes
            ));
        }
        Ok(())
    }

    /// Only the physical model's `f` depends on `u`.
    fn real_input_affects_outputs(&self, variable: Real) -> bool {
        variable != Real::U || self.physical()
    }

    fn input_refusal(&self, variable: Integer, value: i32) -> Option<String> {
        (variable == Integer::ModeIn)
            .then(|| super::checks::mode_refusal("mode_in", value, self.n_modes))
            .flatten()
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
        self.signal = SwitchingSignal::new(self.law(), self.modes(), first, start_time);
        self.friction_phase = match self.dynamics(first) {
            Dynamics::StickSlip(stick_slip, _) => stick_slip.phase_of(self.joint, self.u),
            _ => FrictionPhase::default(),
        };
    }

    fn update_outputs(&mut self, time: f64) {
        self.signal.command(mode(self.mode_in));
        let active = self.signal.mode();
        self.theta = self.joint.theta;
        self.omega = self.joint.omega;
        self.sigma = active.number();
        self.f = self.disturbance(active, time);
    }

    fn continuous_states(&self, states: &mut [f64]) {
        if let [theta, omega] = states {
            (*theta, *omega) = (self.joint.theta, self.joint.omega);
        }
    }

    fn set_continuous_states(&mut self, states: &[f64]) {
        if let &[theta, omega] = states {
            self.joint = JointState { theta, omega };
        }
    }

    fn evaluate(&mut self, time: f64) {
        self.theta_derivative = self.joint.omega;
        self.omega_derivative = self.acceleration(self.signal.mode(), time);
        self.friction_indicator = match self.dynamics(self.signal.mode()) {
            Dynamics::StickSlip(stick_slip, _) => {
                stick_slip.indicator(self.friction_phase, self.joint, self.u)
            }
            _ => 1.0,
        };
    }

    /// The periodic and random laws' next switching instant; the external law's mode
    /// changes only when `mode_in` is set, in Event Mode.
    fn next_time_event(&self) -> Option<f64> {
        let next = self.signal.next_switch();
        next.is_finite().then_some(next)
    }

    /// Performs the switches due by `time` (within rounding of it), drawing from the same
    /// stream as co-simulation, so that a seed gives the same instants in both interfaces.
    /// The joint state is continuous across a switch, its acceleration is not: a switch
    /// restarts the importer's integrator.
    fn update_discrete_states(
        &mut self,
        time: f64,
        events: &mut dyn FnMut(fmt::Arguments),
    ) -> Result<bool, String> {
        let tolerance = same_instant_tolerance(time, f64::INFINITY);
        let mut signal = self.signal.clone();
        let mut switches = 0;
        while signal.next_switch() <= time + tolerance {
            let at = signal.next_switch();
            signal.switch();
            events(format_args!(
                "switched to mode {} at t = {at:?} (event at t = {time:?})",
                signal.mode().number()
            ));
            switches += 1;
            if switches > MAX_SWITCHES_PER_STEP {
                return Err(format!(
                    "more than {MAX_SWITCHES_PER_STEP} switching instants due at once; tau_a \
                     = {:?} is too small",
                    self.tau_a
                ));
            }
        }
        // under the external law an event is where mode_in may have changed the mode
        let mut restart = switches > 0 || self.law() == SwitchingLaw::External;
        self.signal = signal;
        if let Dynamics::StickSlip(stick_slip, _) = self.dynamics(self.signal.mode()) {
            let phase = self.friction_phase;
            let stopped = phase != FrictionPhase::Stuck
                && stick_slip.indicator(phase, self.joint, self.u) <= 0.0;
            if stopped {
                // theta' reached 0 against the direction of sliding: it is 0 from here
                self.joint.omega = 0.0;
            }
            let next = if stopped || phase == FrictionPhase::Stuck {
                stick_slip.at_rest(self.joint.theta, self.u)
            } else {
                phase
            };
            if next != phase {
                self.friction_phase = next;
                restart = true;
                let mut transitions = vec![Transition {
                    after: 0.0,
                    phase: next,
                }];
                log_transitions(&mut transitions, time, events);
            }
        }
        Ok(restart)
    }

    /// Integrates mode by mode, landing on every switching instant inside the step. A switch
    /// within floating-point noise of the step's end happens at the end, so that `t_k = k h`
    /// grids see the paper's instants on the grid.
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
        let mut phase = self.friction_phase;
        let mut now = time;
        let mut switches = 0;
        let mut transitions = Vec::new();
        while signal.next_switch() <= end + tolerance {
            let at = signal.next_switch().max(now);
            let segment_end = if at < end - tolerance { at } else { end };
            (joint, phase) = self.advance(
                signal.mode(),
                joint,
                phase,
                now,
                segment_end - now,
                &mut transitions,
            )?;
            if !transitions.is_empty() {
                log_transitions(&mut transitions, now, events);
            }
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
            (joint, phase) =
                self.advance(signal.mode(), joint, phase, now, end - now, &mut transitions)?;
            if !transitions.is_empty() {
                log_transitions(&mut transitions, now, events);
            }
        }
        if !joint.is_finite() {
            return Err(format!(
                "the joint state became non-finite (theta = {:?}, omega = {:?}) with u = {:?}",
                joint.theta, joint.omega, self.u
            ));
        }
        self.joint = joint;
        self.friction_phase = phase;
        self.signal = signal;
        Ok(())
    }
}

/// Logs stick-slip's stops and breakaways of a segment that began at `start`.
#[cold]
#[inline(never)]
fn log_transitions(
    transitions: &mut Vec<Transition>,
    start: f64,
    events: &mut dyn FnMut(fmt::Arguments),
) {
    for transition in transitions.drain(..) {
        let at = start + transition.after;
        match transition.phase {
            FrictionPhase::Stuck => events(format_args!("stuck at t = {at:?}")),
            FrictionPhase::Sliding { forwards } => events(format_args!(
                "sliding {} from t = {at:?}",
                if forwards { "forwards" } else { "backwards" }
            )),
        }
    }
}

const _: () = assert!(MAX_MODES == 8, "the description declares the parameters of 8 modes");
