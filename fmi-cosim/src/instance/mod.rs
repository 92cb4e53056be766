//! One instance of a model through one standard: its state (`state`: the state machine,
//! time keeping, logging, FMU-state snapshots), variable access (`variables`), co-simulation
//! steps (`steps`), Model Exchange (`model_exchange`), and the calls the C ABI drives it
//! through (`calls`, [`Instance`]).

mod calls;
mod model_exchange;
mod state;
mod steps;
mod variables;

pub use calls::Instance;
pub use model_exchange::{DiscreteStates, Sampling};

/// Instants within this distance of a due event are that event's: a solver's time carries
/// rounding that grows with `|t|`.
pub(crate) fn same_instant_tolerance(t: f64) -> f64 {
    1e-10 * t.abs().max(1.0)
}
pub use state::ModelInstance;
pub use variables::CBoolean;
