//! The clock of a sampled-data system in Model Exchange: its samples at time events, at the
//! instants a co-simulation master's communication points would be; and what an instance of
//! a sampled-data model keeps of its samples.

use crate::model::Model;
use serde::{Deserialize, Serialize};

/// Samples at `t0 + k T`, computed as a master computes them: step `k` starts at `t0 + k T`
/// and ends at `(t0 + k T) + T`, the instant of sample `k + 1`, where the stepped FMU
/// computes its outputs. The same inputs then give the same outputs, bit for bit, as in
/// co-simulation at step `T`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SampleClock {
    start: f64,
    period: f64,
    /// How many samples have been taken, the one at `start` first.
    taken: u64,
}

impl SampleClock {
    pub fn new(start: f64, period: f64) -> Self {
        SampleClock {
            start,
            period,
            taken: 0,
        }
    }

    pub fn period(&self) -> f64 {
        self.period
    }

    fn step_start(&self, k: u64) -> f64 {
        self.start + k as f64 * self.period
    }

    fn instant(&self, k: u64) -> f64 {
        match k {
            0 => self.start,
            _ => self.step_start(k - 1) + self.period,
        }
    }

    /// The instant of the next sample.
    pub fn next(&self) -> f64 {
        self.instant(self.taken)
    }

    /// Whether the next sample is due at `time`, within a solver's rounding of it.
    pub fn is_due(&self, time: f64) -> bool {
        let next = self.next();
        time >= next - 1e-10 * next.abs().max(1.0)
    }

    /// Takes the due sample; returns where the step over the period it ends began, if it
    /// ends one (the first sample ends none).
    pub fn take(&mut self) -> Option<f64> {
        let step = (self.taken > 0).then(|| self.step_start(self.taken - 1));
        self.taken += 1;
        step
    }

    /// Why a decoded clock could not have been made by a model, if it could not.
    pub fn problem(&self) -> Option<String> {
        let finite = self.period > 0.0 && self.period.is_finite() && self.start.is_finite();
        (!finite).then(|| {
            format!(
                "its sample period {:?} or start {:?} is not a finite time",
                self.period, self.start
            )
        })
    }
}

/// The samples of a sampled-data model in Model Exchange.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct Sampling<M> {
    pub(crate) clock: SampleClock,
    /// The model as the last sample left it: its inputs, outputs and states then.
    pub(crate) last: M,
}

impl<M: Model> Sampling<M> {
    /// Why a decoded sampling could not have been made by this model, if it could not.
    pub(crate) fn problem(&self) -> Option<String> {
        self.clock
            .problem()
            .or_else(|| self.last.check_states().err())
    }
}
