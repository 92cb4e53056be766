//! A communication step: the checks on its time and size, the model's step, and what a
//! failed step leaves behind.

use super::state::ModelInstance;
use crate::logging::Category;
use crate::model::Model;
use crate::standard::{Call, Standard};
use crate::status::Status;
use std::fmt;

/// Why a step is refused before it is taken.
#[derive(Clone, Copy, Debug)]
enum StepRefusal {
    StepSize,
    NotTheFmusTime,
    PastTheStopTime(f64),
}

/// Communication points computed by a master as `t0 + k h` or as a running sum differ from
/// the FMU's time by floating-point noise that grows with `|t|`; a step from within this
/// distance starts at the FMU's time. It never exceeds a thousandth of the step.
fn same_instant_tolerance(t: f64, step: f64) -> f64 {
    (1e-10 * t.abs().max(1.0)).min(1e-3 * step.abs())
}

impl<M: Model, S: Standard> ModelInstance<M, S> {
    pub(super) fn step(&mut self, function: &str, t: f64, step: f64) -> Result<(), Status> {
        self.check(Call::DoStep, function)?;
        if let Some(refusal) = self.step_refusal(t, step) {
            return Err(self.refuse_step(function, refusal, t, step));
        }
        // adopt the master's clock, so that floating-point noise cannot accumulate here; the
        // outputs stay as the master read them, so the step uses the very u it handed on
        self.time = t;
        if let Err(status) = self.refresh_finite(function) {
            self.phase = S::AFTER_FAILURE;
            return Err(status);
        }
        let ModelInstance { model, log, .. } = self;
        let mut events = |message: fmt::Arguments| log.emit(Category::Events, Status::Ok, message);
        match model.do_step(t, step, &mut events) {
            Ok(()) => {
                self.time = t + step;
                self.outputs_stale = true;
                Ok(())
            }
            Err(why) => Err(self.step_failed(function, t, step, &why)),
        }
    }

    /// What is wrong with a step from `t` by `step`, if anything. Each check compares exactly
    /// first, so that a regular step pays no tolerance.
    #[inline]
    fn step_refusal(&self, t: f64, step: f64) -> Option<StepRefusal> {
        if !(step > 0.0 && step <= f64::MAX) {
            return Some(StepRefusal::StepSize);
        }
        if t != self.time
            && !(t.is_finite() && (t - self.time).abs() <= same_instant_tolerance(self.time, step))
        {
            return Some(StepRefusal::NotTheFmusTime);
        }
        match self.stop_time {
            Some(stop)
                if t + step > stop && t + step > stop + same_instant_tolerance(stop, step) =>
            {
                Some(StepRefusal::PastTheStopTime(stop))
            }
            _ => None,
        }
    }

    #[cold]
    #[inline(never)]
    fn refuse_step(&self, function: &str, refusal: StepRefusal, t: f64, step: f64) -> Status {
        match refusal {
            StepRefusal::StepSize => self.log.error(format_args!(
                "{function}: communicationStepSize = {step:?} must be finite and > 0"
            )),
            StepRefusal::NotTheFmusTime => self.log.error(format_args!(
                "{function}: currentCommunicationPoint = {t:?} does not match the FMU's \
                 time {:?}",
                self.time
            )),
            StepRefusal::PastTheStopTime(stop) => self.log.error(format_args!(
                "{function}: a step to t = {:?} goes past the stop time {stop:?} of the \
                 experiment",
                t + step
            )),
        }
    }

    #[cold]
    #[inline(never)]
    fn step_failed(&mut self, function: &str, t: f64, step: f64, why: &str) -> Status {
        self.phase = S::AFTER_FAILURE;
        let prefix = S::PREFIX;
        self.log.error(format_args!(
            "{function}: the step from t = {t:?} by {step:?} failed: {why}; the FMU keeps its \
             state at t = {t:?} and accepts only {prefix}Reset, {prefix}Set{}, getters and \
             {prefix}FreeInstance",
            if prefix == "fmi2" {
                "FMUstate"
            } else {
                "FMUState"
            }
        ))
    }
}
