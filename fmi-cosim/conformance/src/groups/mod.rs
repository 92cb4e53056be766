//! The groups of the suite. Each takes the subject and the cases it records, runs on every
//! model through the standard it names, and checks every case's exact status and, where the
//! FMU has a logger to speak through, its error line. Nothing may crash.

mod arrays;
mod faults;
mod fuzz;
mod instances;
mod instantiation;
mod log_lines;
mod logging;
mod model_exchange;
mod null;
mod parameters;
mod runs;
mod setup;
mod state_machine;
mod states;
mod steps;

pub use arrays::{fmi2_bad_arrays, fmi3_bad_arrays};
pub use faults::numerical_faults;
pub use fuzz::{fuzzed_calls, fuzzed_states, real_frames_are_accepted};
pub use instances::{allocations_per_step, instances_share_nothing, threads_equal_serial_runs};
pub use instantiation::{fmi2_instantiation, fmi3_instantiation};
pub use log_lines::log_lines_read_as_sentences;
pub use logging::{debug_logging, fmi2_status_queries};
pub use model_exchange::{
    model_exchange_in_every_state, model_exchange_misuse,
    model_exchange_states_continue_bit_for_bit,
};
pub use null::{fmi2_null_component, fmi3_null_instance};
pub use parameters::{bad_parameters, refused_inputs, retuned_parameters};
pub use setup::{for_every_model, instance_in, State, NAME, STATES};
pub use state_machine::every_call_in_every_state;
pub use states::{fmu_state_misuse, states_continue_bit_for_bit};
pub use steps::bad_steps_and_times;
