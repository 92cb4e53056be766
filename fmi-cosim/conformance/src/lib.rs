//! The conformance suite of the `fmi-cosim` layer, for any binary it exports.
//!
//! A [`Subject`] is an exported binary, loaded as an importer loads it ([`binary`]), and its
//! models' descriptions, read through `fmi-description`, with the facts each model's glue
//! keeps beside it ([`facts`]). The [`host`] calls the binary's C functions of either
//! standard with a logger that records every line. The [`groups`] run on every model: the
//! hostile callers (instantiation, NULL instances, every call in every state, bad arrays,
//! references, values, steps, times and parameters, numerical faults, FMU-state misuse,
//! and for the models that offer Model Exchange its state table and a solver's misuses),
//! FMU states continuing runs bit for bit, fuzzing of states and call sequences, instances
//! sharing nothing in one thread and on sixteen, allocations per step ([`allocations`]
//! counts them, the binary's included) and log lines that read as sentences. The variables
//! a group needs are picked from the description; a group that finds none, or lacks a fact,
//! skips with the reason.
//!
//! A crate of FMUs runs the suite on its own binary with one line in a test file:
//!
//! ```ignore
//! fmi_conformance::conformance_tests!(
//!     fmi_conformance::Subject::of_crate(env!("CARGO_MANIFEST_DIR").as_ref()).unwrap()
//! );
//! ```

pub mod allocations;
pub mod binary;
mod cases;
pub mod facts;
pub mod groups;
pub mod host;
mod model;
mod standard;
mod subject;

pub use cases::Cases;
pub use host::{Host, Instance, LogLine, DISCARD, ERROR, FATAL, OK, WARNING};
pub use model::Model;
pub use standard::{Interface, Standard};
pub use subject::Subject;

/// One `#[test]` per group and standard of the suite on the subject `$subject` builds (once,
/// for all of them).
#[macro_export]
macro_rules! conformance_tests {
    ($subject:expr) => {
        fn __conformance_subject() -> &'static $crate::Subject {
            static SUBJECT: ::std::sync::OnceLock<$crate::Subject> = ::std::sync::OnceLock::new();
            SUBJECT.get_or_init(|| $subject)
        }

        $crate::__conformance_groups! {
            fmi2_instantiation_refusals: fmi2_instantiation();
            fmi3_instantiation_refusals: fmi3_instantiation();
            fmi2_null_component_on_every_function: fmi2_null_component();
            fmi3_null_instance_on_every_function: fmi3_null_instance();
            fmi2_every_call_in_every_state: every_call_in_every_state(Fmi2);
            fmi3_every_call_in_every_state: every_call_in_every_state(Fmi3);
            fmi2_bad_arrays_references_and_values: fmi2_bad_arrays();
            fmi3_bad_arrays_references_and_values: fmi3_bad_arrays();
            fmi2_bad_steps_and_times: bad_steps_and_times(Fmi2);
            fmi3_bad_steps_and_times: bad_steps_and_times(Fmi3);
            fmi2_bad_parameters: bad_parameters(Fmi2);
            fmi3_bad_parameters: bad_parameters(Fmi3);
            fmi2_refused_inputs: refused_inputs(Fmi2);
            fmi3_refused_inputs: refused_inputs(Fmi3);
            fmi2_retuned_parameters: retuned_parameters(Fmi2);
            fmi3_retuned_parameters: retuned_parameters(Fmi3);
            fmi2_numerical_faults: numerical_faults(Fmi2);
            fmi3_numerical_faults: numerical_faults(Fmi3);
            fmi2_fmu_state_misuse: fmu_state_misuse(Fmi2);
            fmi3_fmu_state_misuse: fmu_state_misuse(Fmi3);
            fmi2_states_continue_bit_for_bit: states_continue_bit_for_bit(Fmi2);
            fmi3_states_continue_bit_for_bit: states_continue_bit_for_bit(Fmi3);
            fmi2_debug_logging: debug_logging(Fmi2);
            fmi3_debug_logging: debug_logging(Fmi3);
            fmi2_status_queries: fmi2_status_queries();
            fmi2_instances_share_nothing: instances_share_nothing(Fmi2);
            fmi3_instances_share_nothing: instances_share_nothing(Fmi3);
            threads_equal_serial_runs: threads_equal_serial_runs();
            fmi2_allocations_per_step: allocations_per_step(Fmi2);
            fmi3_allocations_per_step: allocations_per_step(Fmi3);
            log_lines_read_as_sentences: log_lines_read_as_sentences();
            real_frames_are_accepted: real_frames_are_accepted();
            fuzzed_states_are_refused_without_harm: fuzzed_states();
            fuzzed_call_sequences_never_panic_or_fail_silently: fuzzed_calls();
            fmi2_model_exchange_in_every_state: model_exchange_in_every_state(Fmi2);
            fmi3_model_exchange_in_every_state: model_exchange_in_every_state(Fmi3);
            fmi2_model_exchange_misuse: model_exchange_misuse(Fmi2);
            fmi3_model_exchange_misuse: model_exchange_misuse(Fmi3);
            fmi2_model_exchange_states_continue_bit_for_bit:
                model_exchange_states_continue_bit_for_bit(Fmi2);
            fmi3_model_exchange_states_continue_bit_for_bit:
                model_exchange_states_continue_bit_for_bit(Fmi3);
        }
    };
}

/// The tests of [`conformance_tests!`], one per entry.
#[doc(hidden)]
#[macro_export]
macro_rules! __conformance_groups {
    ($($test:ident: $group:ident($($standard:ident)?);)+) => {
        $(
            #[test]
            fn $test() {
                let mut cases = $crate::Cases::default();
                $crate::groups::$group(__conformance_subject(), &mut cases $(, $crate::Standard::$standard)?);
                cases.finish(stringify!($test));
            }
        )+
    };
}
