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
pub use model_exchange::DiscreteStates;
pub use state::ModelInstance;
pub use variables::CBoolean;
