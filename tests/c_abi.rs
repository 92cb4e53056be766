//! The FMI semantics of both FMUs, exercised through the exported C functions as a host
//! would call them.

// This file plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

mod common;

use common::{Host, Instance, Model, DISCARD, ERROR, OK};
use smc_fmu::exports::*;
use std::ffi::c_int;

/// Runs the plant with a constant torque and returns (t, theta, omega, sigma) per step.
fn run_plant(plant: &Instance, steps: &[f64], u: f64, t0: f64) -> Vec<(f64, f64, f64, i32)> {
    assert_eq!(plant.set_real("u", u), OK);
    let mut t = t0;
    let mut trace = Vec::new();
    for &h in steps {
        assert_eq!(plant.step(t, h), OK, "{:?}", plant.host.lines());
        t += h;
        trace.push((
            t,
            plant.real("theta"),
            plant.real("omega"),
            plant.integer("sigma"),
        ));
    }
    trace
}

/// One step of a deterministic measurement signal driving the controller alone; returns
/// (u, f_hat, x_hat) read before the step.
fn drive_step(controller: &Instance, t: f64, h: f64) -> [f64; 3] {
    assert_eq!(controller.set_real("theta", 0.9 * t.sin()), OK);
    assert_eq!(controller.set_real("omega", 0.8 * t.cos()), OK);
    assert_eq!(
        controller.set_integer("sigma", 1 + (t / 1.3) as i32 % 2),
        OK
    );
    let sample = [
        controller.real("u"),
        controller.real("f_hat"),
        controller.real("x_hat"),
    ];
    assert_eq!(controller.step(t, h), OK);
    sample
}

fn drive_controller(controller: &Instance, t0: f64, steps: usize, h: f64) -> Vec<[f64; 3]> {
    (0..steps)
        .map(|k| drive_step(controller, t0 + k as f64 * h, h))
        .collect()
}

/// The plant's closed form over [t0, t] in one mode with u held, from the
/// variation-of-constants formula: omega = w_ss + C e^{-b t} + y_p(t), theta its integral.
fn closed_form(
    mode: (f64, f64, f64, f64),
    start: (f64, f64),
    u: f64,
    t0: f64,
    t: f64,
) -> (f64, f64) {
    let (a, b, offset, amplitude) = mode;
    let omega_ss = (a * u - offset) / b;
    let p = -amplitude * b / (b * b + 1.0);
    let q = amplitude / (b * b + 1.0);
    let y = |t: f64| p * t.sin() + q * t.cos();
    let y_integral = |t: f64| -p * t.cos() + q * t.sin();
    let c = start.1 - omega_ss - y(t0);
    let decay = (-b * (t - t0)).exp();
    (
        start.0 + omega_ss * (t - t0) + c * (1.0 - decay) / b + y_integral(t) - y_integral(t0),
        omega_ss + c * decay + y(t),
    )
}

#[test]
fn plant_matches_the_closed_form_across_switches_at_every_step_size() {
    let host = Host::new();
    let modes = [(6.0, 12.0, 3.0, 0.3), (8.0, 15.0, 2.0, 0.2)];
    let (u, start) = (0.7, (0.2, -1.0));
    for h in [1e-4, 3e-4, 1e-3, 7e-3, 1e-2, 3e-2, 1e-1_f64] {
        let plant = host.instantiate(&Model::plant(), "plant");
        assert_eq!(plant.set_real("theta_start", start.0), OK);
        assert_eq!(plant.set_real("omega_start", start.1), OK);
        plant.initialize(0.0, None);
        let steps = (20.0 / h).round() as usize;
        let trace = run_plant(&plant, &vec![h; steps], u, 0.0);
        // the exact trajectory, chained over the dwell intervals [2n, 2n + 2)
        let mut state = start;
        let mut worst: f64 = 0.0;
        let mut segment_start = 0.0;
        let mut k = 0;
        for n in 0..11 {
            let mode = modes[n % 2];
            let segment_end = 2.0 * (n + 1) as f64;
            while k < trace.len() && trace[k].0 <= segment_end + 1e-12 {
                let exact = closed_form(mode, state, u, segment_start, trace[k].0);
                worst = worst
                    .max((trace[k].1 - exact.0).abs())
                    .max((trace[k].2 - exact.1).abs());
                k += 1;
            }
            state = closed_form(mode, state, u, segment_start, segment_end);
            segment_start = segment_end;
        }
        assert_eq!(k, trace.len());
        assert!(worst < 1e-9, "h = {h}: error {worst:e}");
    }
}

#[test]
fn invalid_gains_are_refused_when_initialization_ends_naming_the_parameter() {
    let host = Host::new();
    let model = Model::controller();
    let cases = [
        ("c", 0.0),
        ("c", -2.5),
        ("c", f64::NAN),
        ("k_f", -0.25),
        ("k_f", f64::INFINITY),
        ("k1", 0.0),
        ("k1", -1200.0),
        ("k2", 0.0),
        ("k2", f64::NEG_INFINITY),
        ("a1", 0.0),
        ("a2", -8.0),
        ("b1", f64::NAN),
    ];
    for (name, value) in cases {
        host.clear();
        let controller = host.instantiate(&model, "ctrl");
        assert_eq!(controller.setup(0.0, Some(20.0)), OK);
        assert_eq!(
            controller.set_real(name, value),
            OK,
            "parameters are checked at exit"
        );
        assert_eq!(controller.enter_initialization(), OK);
        assert_eq!(controller.exit_initialization(), ERROR, "{name} = {value}");
        let named = format!("{name} = {value:?}");
        assert!(
            host.logged_error("ctrl", &["fmi2ExitInitializationMode", &named]),
            "{name}: {:?}",
            host.lines()
        );
        // nothing is lost: the user fixes the value and goes on
        let paper = if name == "k_f" { 0.25 } else { 1.0 };
        assert_eq!(controller.set_real(name, paper), OK);
        assert_eq!(controller.exit_initialization(), OK, "{:?}", host.lines());
        assert_eq!(controller.step(0.0, 1e-3), OK);
    }
}

#[test]
fn plant_parameters_are_checked_too() {
    let host = Host::new();
    let plant = host.instantiate(&Model::plant(), "plant");
    assert_eq!(plant.setup(0.0, None), OK);
    assert_eq!(plant.set_real("tau_D", 0.0), OK);
    assert_eq!(plant.enter_initialization(), OK);
    assert_eq!(plant.exit_initialization(), ERROR);
    assert!(host.logged_error("plant", &["tau_D = 0.0"]));
    assert_eq!(plant.set_real("tau_D", 2.0), OK);
    assert_eq!(plant.set_real("b2", -1.0), OK);
    assert_eq!(plant.exit_initialization(), ERROR);
    assert!(host.logged_error("plant", &["b2 = -1.0", "declared range"]));
    // integer ranges are refused when set, keeping the old value
    assert_eq!(plant.set_integer("mode_start", 9), ERROR);
    assert_eq!(plant.set_integer("switching_law", 0), ERROR);
    assert!(host.logged_error("plant", &["switching_law = 0", "keeps its value 1"]));
    // a mode beyond n_modes is refused when initialization ends, in whatever order the two
    // were set
    assert_eq!(plant.set_real("b2", 15.0), OK);
    assert_eq!(plant.set_integer("mode_start", 3), OK);
    assert_eq!(plant.exit_initialization(), ERROR);
    assert!(host.logged_error(
        "plant",
        &["mode_start = 3 is not a mode in use", "n_modes = 2"]
    ));
    assert_eq!(plant.set_integer("n_modes", 3), OK);
    assert_eq!(plant.exit_initialization(), OK, "{:?}", host.lines());
    // then the external mode is refused when set beyond n_modes, keeping its value
    assert_eq!(plant.set_integer("mode_in", 4), ERROR);
    assert!(host.logged_error(
        "plant",
        &["mode_in = 4 is not a mode in use", "keeps its value 1"]
    ));
    assert_eq!(plant.set_integer("mode_in", 3), OK);
}

#[test]
fn fmu_state_round_trips_continue_bit_identically_across_switching_instants() {
    let host = Host::new();
    // (switching law, n_modes, plant_model): the paper's two laws, and the physical plant
    // over 8 random and 3 periodic modes, whose state holds the solver's input too
    for (law, modes, plant_model) in [(1, 2, 1), (2, 2, 1), (2, 8, 2), (1, 3, 2)] {
        let plant = host.instantiate(&Model::plant(), "plant");
        assert_eq!(plant.set_integer("switching_law", law), OK);
        assert_eq!(plant.set_integer("n_modes", modes), OK);
        assert_eq!(plant.set_integer("plant_model", plant_model), OK);
        assert_eq!(plant.set_real("tau_D", 0.7), OK);
        plant.initialize(0.0, None);
        let h = 1e-3;
        run_plant(&plant, &vec![h; 1500], 0.4, 0.0);
        let t = 1.5;
        let saved = plant.get_state();
        let bytes = plant.serialize(saved);
        let reference = run_plant(&plant, &vec![h; 4000], -0.3, t);
        assert!(
            reference.windows(2).any(|w| w[0].3 != w[1].3),
            "no switch in the window"
        );

        assert_eq!(plant.set_state(saved), OK);
        let again = run_plant(&plant, &vec![h; 4000], -0.3, t);
        let case = format!("law {law}, {modes} modes, plant model {plant_model}");
        assert_eq!(bits(&again), bits(&reference), "{case}: set state");

        let other = host.instantiate(&Model::plant(), "other");
        let (status, restored) = other.deserialize(&bytes);
        assert_eq!(status, OK, "{:?}", host.lines());
        assert_eq!(other.set_state(restored), OK);
        let elsewhere = run_plant(&other, &vec![h; 4000], -0.3, t);
        assert_eq!(bits(&elsewhere), bits(&reference), "{case}: other instance");
        other.free_state(restored);
        plant.free_state(saved);
    }
}

fn bits(trace: &[(f64, f64, f64, i32)]) -> Vec<(u64, u64, u64, i32)> {
    trace
        .iter()
        .map(|&(t, a, b, s)| (t.to_bits(), a.to_bits(), b.to_bits(), s))
        .collect()
}

/// A state saved after `warm_up` steps, restored into the same instance and deserialized
/// into another, continues from `resume` for `ahead` steps bit for bit as the run that went on.
fn assert_state_continues_bit_for_bit(
    model: &Model,
    prepare: impl Fn(&Instance),
    drive: impl Fn(&Instance, f64, usize) -> Vec<[u64; 3]>,
    (warm_up, resume, ahead): (usize, f64, usize),
) {
    let host = Host::new();
    let instance = host.instantiate(model, "saved");
    prepare(&instance);
    instance.initialize(0.0, None);
    drive(&instance, 0.0, warm_up);
    let saved = instance.get_state();
    let bytes = instance.serialize(saved);
    let reference = drive(&instance, resume, ahead);
    assert_eq!(instance.set_state(saved), OK);
    assert_eq!(drive(&instance, resume, ahead), reference);
    let other = host.instantiate(model, "other");
    let (status, restored) = other.deserialize(&bytes);
    assert_eq!(status, OK);
    assert_eq!(other.set_state(restored), OK);
    assert_eq!(drive(&other, resume, ahead), reference);
}

#[test]
fn controller_state_round_trip_continues_bit_identically() {
    let h = 2e-3;
    let drive = |controller: &Instance, t0, steps| {
        let trace = drive_controller(controller, t0, steps, h);
        trace.iter().map(|s| s.map(f64::to_bits)).collect()
    };
    assert_state_continues_bit_for_bit(&Model::controller(), |_| {}, drive, (700, 1.4, 900));
}

/// The closed loop's `plant.theta`, `controller.u` and `controller.f_hat` after each of
/// `steps` steps of `h` from `t0`, at 5 ms: five internal steps each.
fn drive_closed_loop(closed_loop: &Instance, t0: f64, steps: usize, h: f64) -> Vec<[u64; 3]> {
    (0..steps)
        .map(|k| {
            assert_eq!(closed_loop.step(t0 + k as f64 * h, h), OK);
            ["plant.theta", "controller.u", "controller.f_hat"]
                .map(|name| closed_loop.real(name).to_bits())
        })
        .collect()
}

#[test]
fn the_controller_options_state_round_trips_bit_identically_across_switches() {
    // the super-twisting integral, the rate limit's memory and the per-mode estimates held
    // across the plant's random switches are state too
    let options = |closed_loop: &Instance| {
        assert_eq!(closed_loop.set_integer("plant.switching_law", 2), OK);
        assert_eq!(closed_loop.set_integer("controller.reaching_law", 5), OK);
        assert_eq!(closed_loop.set_integer("controller.observer_mode", 2), OK);
        assert_eq!(closed_loop.set_integer("controller.observer_init", 2), OK);
        assert_eq!(closed_loop.set_real("controller.du_max", 40.0), OK);
        assert_eq!(closed_loop.set_real("controller.u_max", 2.2), OK);
    };
    let drive = |closed_loop: &Instance, t0, steps| drive_closed_loop(closed_loop, t0, steps, 5e-3);
    assert_state_continues_bit_for_bit(&Model::closed_loop(), options, drive, (300, 1.5, 800));
}

#[test]
fn closed_loop_state_round_trip_continues_bit_identically_across_switches() {
    let random_law = |closed_loop: &Instance| {
        assert_eq!(closed_loop.set_integer("plant.switching_law", 2), OK);
    };
    let drive = |closed_loop: &Instance, t0, steps| drive_closed_loop(closed_loop, t0, steps, 5e-3);
    // 4 s ahead at the random law's average dwell of 0.5 s: several switches
    assert_state_continues_bit_for_bit(&Model::closed_loop(), random_law, drive, (300, 1.5, 800));
}

#[test]
fn damaged_foreign_and_empty_serialized_states_are_refused() {
    let host = Host::new();
    let plant = host.instantiate(&Model::plant(), "plant");
    plant.initialize(0.0, None);
    run_plant(&plant, &[1e-3; 10], 1.0, 0.0);
    let state = plant.get_state();
    let bytes = plant.serialize(state);
    let mut refused = 0;
    for cut in [0, 1, 7, 8, 12, 20, bytes.len() / 2, bytes.len() - 1] {
        host.clear();
        let (status, handle) = plant.deserialize(&bytes[..cut]);
        assert_eq!(status, ERROR, "truncated to {cut}");
        assert!(handle.is_null());
        assert!(
            host.logged_error("plant", &["fmi2DeSerializeFMUstate"]),
            "cut {cut}"
        );
        refused += 1;
    }
    for position in (0..bytes.len()).step_by(3) {
        let mut corrupted = bytes.clone();
        corrupted[position] ^= 0x5a;
        assert_eq!(
            plant.deserialize(&corrupted).0,
            ERROR,
            "byte {position} flipped"
        );
        refused += 1;
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(plant.deserialize(&longer).0, ERROR);

    let controller = host.instantiate(&Model::controller(), "ctrl");
    host.clear();
    assert_eq!(controller.deserialize(&bytes).0, ERROR);
    assert!(host.logged_error("ctrl", &["saved by another model"]));
    assert_eq!(controller.set_state(state), ERROR);
    assert!(host.logged_error("ctrl", &["belongs to SwitchedManipulator"]));
    // the refusals cost nothing: both instances go on
    assert!(refused > 20);
    assert_eq!(plant.step(0.01, 1e-3), OK);
    plant.free_state(state);
}

#[test]
fn several_instances_in_one_process_share_nothing() {
    let host = Host::new();
    let model = Model::controller();
    let alone = |c: f64| {
        let controller = host.instantiate(&model, "alone");
        assert_eq!(controller.set_real("c", c), OK);
        controller.initialize(0.0, None);
        drive_controller(&controller, 0.0, 300, 1e-3)
    };
    let expected = [alone(2.5), alone(4.0)];
    let first = host.instantiate(&model, "first");
    let second = host.instantiate(&model, "second");
    assert_eq!(second.set_real("c", 4.0), OK);
    first.initialize(0.0, None);
    second.initialize(0.0, None);
    let mut interleaved = [Vec::new(), Vec::new()];
    for k in 0..300 {
        for (i, controller) in [&first, &second].into_iter().enumerate() {
            interleaved[i].push(drive_step(controller, k as f64 * 1e-3, 1e-3));
        }
    }
    assert_eq!(interleaved[0], expected[0]);
    assert_eq!(interleaved[1], expected[1]);
    assert_ne!(expected[0], expected[1]);
}

#[test]
fn calls_in_the_wrong_state_are_refused_with_a_log_line() {
    let host = Host::new();
    let plant = host.instantiate(&Model::plant(), "plant");
    assert_eq!(plant.step(0.0, 1e-3), ERROR);
    assert!(host.logged_error("plant", &["fmi2DoStep", "illegal call sequence"]));
    assert_eq!(plant.try_real("theta").0, ERROR);
    assert_eq!(plant.exit_initialization(), ERROR);
    plant.initialize(0.0, Some(1.0));
    assert_eq!(plant.enter_initialization(), ERROR);
    assert_eq!(plant.setup(0.0, None), ERROR);
    assert_eq!(plant.terminate(), OK);
    assert_eq!(plant.terminate(), ERROR);
    assert_eq!(plant.step(0.0, 1e-3), ERROR);
    assert!(host.logged_error("plant", &["fmi2Terminate", "state Terminated"]));
    // values stay readable after terminate, and reset starts over
    assert_eq!(plant.try_real("theta").0, OK);
    assert_eq!(unsafe { fmi2Reset(plant.component) }, OK);
    plant.initialize(0.0, None);
    assert_eq!(plant.step(0.0, 1e-3), OK);
    // NULL components are refused without a crash
    assert_eq!(
        unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0) },
        ERROR
    );
}

#[test]
fn fixed_parameters_are_frozen_after_initialization_and_tunable_ones_are_checked() {
    let host = Host::new();
    let controller = host.instantiate(&Model::controller(), "ctrl");
    controller.initialize(0.0, None);
    assert_eq!(controller.set_real("theta", 0.1), OK);
    let u = controller.real("u");
    assert_eq!(controller.set_real("k1", 1000.0), ERROR);
    assert!(host.logged_error("ctrl", &["k1", "fixed parameter"]));
    assert_eq!(controller.set_real("c", -1.0), ERROR);
    assert!(host.logged_error("ctrl", &["c = -1.0", "keep their previous values"]));
    assert_eq!(controller.real("u").to_bits(), u.to_bits());
    assert_eq!(controller.set_real("c", 5.0), OK);
    assert_ne!(controller.real("u"), u);
    assert_eq!(controller.set_real("u", 1.0), ERROR);
    assert!(host.logged_error("ctrl", &["cannot set u", "output"]));
    assert_eq!(controller.set_real("time", 1.0), ERROR);
    assert!(host.logged_error("ctrl", &["independent variable time"]));
    let unknown = 999;
    let value = 0.0;
    assert_eq!(
        unsafe { fmi2SetReal(controller.component, &unknown, 1, &value) },
        ERROR
    );
    assert!(host.logged_error("ctrl", &["999 is not the value reference of a Real"]));
}

#[test]
fn non_finite_inputs_are_refused_and_the_previous_value_kept() {
    let host = Host::new();
    let plant = host.instantiate(&Model::plant(), "plant");
    plant.initialize(0.0, None);
    assert_eq!(plant.set_real("u", 1.5), OK);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(plant.set_real("u", bad), ERROR);
    }
    assert!(host.logged_error(
        "plant",
        &["u = NaN is not a finite number", "keeps its value 1.5"]
    ));
    assert_eq!(plant.real("u"), 1.5);
    assert_eq!(plant.step(0.0, 0.1), OK);
}

#[test]
fn a_state_that_would_turn_non_finite_fails_the_step_and_keeps_the_last_good_values() {
    let host = Host::new();
    let plant = host.instantiate(&Model::plant(), "plant");
    plant.initialize(0.0, None);
    assert_eq!(plant.set_real("u", 1e308), OK);
    let theta = plant.real("theta");
    assert_eq!(plant.step(0.0, 1.0), ERROR);
    assert!(host.logged_error("plant", &["non-finite"]));
    assert_eq!(plant.real("theta"), theta);
    assert_eq!(
        plant.step(0.0, 1.0),
        ERROR,
        "the instance is in the error state"
    );
    assert_eq!(unsafe { fmi2Reset(plant.component) }, OK);
}

#[test]
fn step_sizes_and_communication_points_are_checked() {
    let host = Host::new();
    let plant = host.instantiate(&Model::plant(), "plant");
    plant.initialize(0.0, Some(1.0));
    for bad in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        host.clear();
        assert_eq!(plant.step(0.0, bad), ERROR, "h = {bad}");
        assert!(host.logged_error("plant", &["communicationStepSize"]));
    }
    assert_eq!(plant.step(0.5, 1e-3), ERROR);
    assert!(host.logged_error("plant", &["does not match the FMU's time"]));
    assert_eq!(plant.step(0.0, 0.5), OK);
    // floating-point noise on the communication point is accepted
    assert_eq!(plant.step(0.5 + 1e-15, 0.25), OK);
    assert_eq!(plant.step(0.75, 0.5), ERROR);
    assert!(host.logged_error("plant", &["past the stop time"]));
    assert_eq!(plant.step(0.75, 0.25), OK);
}

#[test]
fn variable_step_sizes_land_on_the_switching_instants() {
    let host = Host::new();
    let model = Model::plant();
    let regular = host.instantiate(&model, "regular");
    regular.initialize(0.0, None);
    let reference = run_plant(&regular, &[0.5; 20], 0.8, 0.0);
    let irregular = host.instantiate(&model, "irregular");
    irregular.initialize(0.0, None);
    // steps of 0.3, 0.7, 1.3, ... that straddle the switches at 2, 4, 6, ...
    let mut steps = Vec::new();
    let mut t: f64 = 0.0;
    let mut k = 0;
    while t < 10.0 - 1e-12 {
        let h = [0.3_f64, 0.7, 1.3, 0.05, 0.15][k % 5].min(10.0 - t);
        steps.push(h);
        t += h;
        k += 1;
    }
    let trace = run_plant(&irregular, &steps, 0.8, 0.0);
    let at = |trace: &[(f64, f64, f64, i32)], time: f64| {
        *trace
            .iter()
            .find(|s| (s.0 - time).abs() < 1e-9)
            .expect("sample at time")
    };
    for time in [2.5, 5.0, 7.5, 10.0] {
        let (a, b) = (at(&reference, time), at(&trace, time));
        assert!(
            (a.1 - b.1).abs() < 1e-12 && (a.2 - b.2).abs() < 1e-12,
            "t = {time}"
        );
        assert_eq!(a.3, b.3);
    }
}

#[test]
fn model_structure_dependencies_are_exactly_what_the_outputs_compute_from() {
    for model in Model::all() {
        let xml = std::fs::read_to_string(format!(
            "{}/modelDescription/{}.xml",
            env!("CARGO_MANIFEST_DIR"),
            model.identifier
        ))
        .unwrap();
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let variables: Vec<_> = doc
            .descendants()
            .filter(|n| n.has_tag_name("ScalarVariable"))
            .collect();
        let name = |index: usize| variables[index - 1].attribute("name").unwrap().to_owned();
        let kind = |index: usize| {
            variables[index - 1]
                .children()
                .find(|n| n.is_element())
                .unwrap()
                .tag_name()
                .name()
        };
        let inputs: Vec<usize> = (1..=variables.len())
            .filter(|&i| variables[i - 1].attribute("causality") == Some("input"))
            .collect();
        let outputs = doc
            .descendants()
            .find(|n| n.has_tag_name("Outputs"))
            .unwrap();
        for unknown in outputs.children().filter(|n| n.has_tag_name("Unknown")) {
            let output: usize = unknown.attribute("index").unwrap().parse().unwrap();
            let declared: Vec<usize> = unknown
                .attribute("dependencies")
                .unwrap()
                .split_whitespace()
                .map(|d| d.parse().unwrap())
                .collect();
            for &input in &inputs {
                let moved = output_moves(&model, &name(output), &name(input), kind(input));
                assert_eq!(
                    moved,
                    declared.contains(&input),
                    "{}: does {} depend on {}?",
                    model.identifier,
                    name(output),
                    name(input)
                );
            }
        }
    }
}

/// Whether changing `input` at a communication point changes `output` at that same point.
/// Several new values are tried, since `u` depends on `r` and `theta` partly through `sgn(s)`.
fn output_moves(model: &Model, output: &str, input: &str, input_type: &str) -> bool {
    let trials: &[f64] = if input_type == "Integer" {
        &[0.0]
    } else {
        &[0.77, -5.0, 50.0]
    };
    // the physical plant's f depends on u, the lumped one's does not
    let plant_model = match model.identifier {
        "SwitchedManipulator" => Some("plant_model"),
        "ClosedLoop" => Some("plant.plant_model"),
        _ => None,
    };
    let plant_models: &[i32] = if plant_model.is_some() { &[1, 2] } else { &[1] };
    let settings = trials.iter().flat_map(|&value| {
        plant_models
            .iter()
            .map(move |&equations| (value, equations))
    });
    settings.into_iter().any(|(value, equations)| {
        let host = Host::new();
        let instance = host.instantiate(model, "probe");
        if let Some(name) = plant_model {
            assert_eq!(instance.set_integer(name, equations), OK);
        }
        // per-mode observers show f_hat's dependency on the active mode, and the tracking
        // measures count from the start
        if model.identifier == "SmcDoController" {
            assert_eq!(instance.set_integer("observer_mode", 2), OK);
            assert_eq!(instance.set_real("monitor_start", 0.0), OK);
            assert_eq!(instance.set_boolean("internal_reference", false), OK);
            for (name, start) in [("theta", 0.3), ("omega", -0.2), ("r", 0.5), ("r_dot", 0.1)] {
                assert_eq!(instance.set_real(name, start), OK);
            }
        } else if model.identifier == "ClosedLoop" {
            assert_eq!(
                instance.set_boolean("controller.internal_reference", false),
                OK
            );
            assert_eq!(instance.set_integer("controller.observer_mode", 2), OK);
            assert_eq!(instance.set_real("controller.monitor_start", 0.0), OK);
            assert_eq!(instance.set_integer("plant.switching_law", 3), OK);
            assert_eq!(instance.set_real("plant.theta_start", 0.3), OK);
            for (name, start) in [("controller.r", 0.5), ("controller.r_dot", 0.1)] {
                assert_eq!(instance.set_real(name, start), OK);
            }
        } else {
            assert_eq!(instance.set_integer("switching_law", 3), OK);
            assert_eq!(instance.set_real("u", 1.0), OK);
        }
        instance.initialize(0.0, None);
        assert_eq!(instance.step(0.0, 0.01), OK);
        // whether u saturates shows where the range binds: pinned at the demand, any move of
        // the demand saturates
        if let Some(prefix) = output.strip_suffix("u_saturated") {
            let demand = read_as_real(&instance, &format!("{prefix}u_demand"));
            for bound in ["u_max", "u_min"] {
                assert_eq!(instance.set_real(&format!("{prefix}{bound}"), demand), OK);
            }
        }
        let before = read_as_real(&instance, output);
        if input_type == "Integer" {
            let mode = read_as_real(&instance, input) as i32;
            assert_eq!(instance.set_integer(input, 3 - mode), OK);
        } else {
            assert_eq!(instance.set_real(input, value), OK);
        }
        read_as_real(&instance, output) != before
    })
}

fn read_as_real(instance: &Instance, name: &str) -> f64 {
    let vr = instance.vr(name);
    let (mut real, mut integer): (f64, c_int) = (0.0, 0);
    unsafe {
        if fmi2GetReal(instance.component, &vr, 1, &mut real) == OK {
            real
        } else if fmi2GetInteger(instance.component, &vr, 1, &mut integer) == OK {
            f64::from(integer)
        } else {
            assert_eq!(
                fmi2GetBoolean(instance.component, &vr, 1, &mut integer),
                OK,
                "{name}"
            );
            f64::from(integer)
        }
    }
}

#[test]
fn wrong_guid_missing_name_and_model_exchange_get_null_and_a_log_line() {
    let host = Host::new();
    assert!(host
        .instantiate_raw(common::Standard::Fmi2, Some("x"), "{wrong}", false)
        .is_null());
    assert!(host.logged_error("x", &["fmuGUID {wrong} matches none", "SmcDoController"]));
    host.clear();
    assert!(host
        .instantiate_raw(common::Standard::Fmi2, None, &Model::plant().guid, false)
        .is_null());
    assert!(host
        .lines()
        .iter()
        .any(|l| l.message.contains("instanceName is NULL")));
    let guid = std::ffi::CString::new(Model::plant().guid).unwrap();
    let model_exchange = unsafe {
        fmi2Instantiate(
            c"me".as_ptr(),
            0,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(
        model_exchange.is_null(),
        "NULL callbacks: no logger, no instance"
    );
}

#[test]
fn debug_logging_controls_events_and_calls_but_never_errors() {
    let host = Host::new();
    let plant = host.instantiate(&Model::plant(), "plant");
    plant.initialize(0.0, None);
    run_plant(&plant, &[1.0; 3], 0.0, 0.0);
    assert!(
        host.lines().is_empty(),
        "logging is off: {:?}",
        host.lines()
    );
    assert_eq!(plant.step(7.0, 1.0), ERROR);
    assert_eq!(host.lines().len(), 1, "errors are always logged");
    host.clear();
    let events = [c"logEvents".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(plant.component, 1, 1, events.as_ptr()) },
        OK
    );
    run_plant(&plant, &[1.0; 2], 0.0, 3.0);
    let lines = host.lines();
    assert!(lines
        .iter()
        .any(|l| l.category == "logEvents" && l.message.contains("switched to mode 1 at t = 4.0")));
    assert!(lines.iter().all(|l| l.category != "logCalls"));
    let unknown = [c"logEverything".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(plant.component, 1, 1, unknown.as_ptr()) },
        ERROR
    );
    assert!(host.logged_error("plant", &["unknown log category \"logEverything\""]));
    assert_eq!(
        unsafe { fmi2SetDebugLogging(plant.component, 1, 0, std::ptr::null()) },
        OK
    );
    host.clear();
    plant.real("theta");
    assert!(host
        .lines()
        .iter()
        .any(|l| l.category == "logCalls" && l.message.starts_with("fmi2GetReal")));
}

#[test]
fn status_queries_answer_what_a_synchronous_slave_knows() {
    let host = Host::new();
    let plant = host.instantiate(&Model::plant(), "plant");
    plant.initialize(0.0, None);
    assert_eq!(plant.step(0.0, 0.25), OK);
    let mut time = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(plant.component, 2, &mut time) },
        OK
    );
    assert_eq!(time, 0.25);
    let mut terminated = 1;
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(plant.component, 3, &mut terminated) },
        OK
    );
    assert_eq!(terminated, 0);
    let mut pending = std::ptr::null();
    assert_eq!(
        unsafe { fmi2GetStringStatus(plant.component, 1, &mut pending) },
        DISCARD
    );
    assert_eq!(unsafe { fmi2CancelStep(plant.component) }, ERROR);
}

#[test]
fn a_state_taken_before_initialization_restores_and_the_run_goes_on() {
    let host = Host::new();
    for model in [Model::plant(), Model::controller()] {
        let instance = host.instantiate(&model, "fresh");
        let state = instance.get_state();
        let bytes = instance.serialize(state);
        let (status, restored) = instance.deserialize(&bytes);
        assert_eq!(status, OK, "{}: {:?}", model.identifier, host.lines());
        assert_eq!(instance.set_state(restored), OK);
        instance.initialize(0.0, None);
        assert_eq!(instance.step(0.0, 1e-3), OK);
        instance.free_state(restored);
        instance.free_state(state);
    }
}

/// One ScalarVariable of a committed description, as the dependency checks need it.
struct Declared {
    name: String,
    causality: String,
    kind: String,
    start: f64,
    max: Option<f64>,
    /// An Enumeration's lowest and highest item values.
    items: Option<(f64, f64)>,
}

fn declared_variables(model: &Model) -> (Vec<Declared>, Vec<(usize, Vec<usize>)>) {
    let xml = std::fs::read_to_string(format!(
        "{}/modelDescription/{}.xml",
        env!("CARGO_MANIFEST_DIR"),
        model.identifier
    ))
    .unwrap();
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let items = |declared: &str| -> Option<(f64, f64)> {
        let values: Vec<f64> = doc
            .descendants()
            .find(|n| n.has_tag_name("SimpleType") && n.attribute("name") == Some(declared))?
            .descendants()
            .filter(|n| n.has_tag_name("Item"))
            .filter_map(|n| n.attribute("value")?.parse().ok())
            .collect();
        Some((
            values.iter().copied().fold(f64::MAX, f64::min),
            values.iter().copied().fold(f64::MIN, f64::max),
        ))
    };
    let number = |text: Option<&str>| match text {
        Some("true") => Some(1.0),
        Some("false") => Some(0.0),
        Some(text) => text.parse().ok(),
        None => None,
    };
    let variables = doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .map(|n| {
            let typed = n.children().find(|c| c.is_element()).unwrap();
            Declared {
                name: n.attribute("name").unwrap().to_owned(),
                causality: n.attribute("causality").unwrap_or("local").to_owned(),
                kind: typed.tag_name().name().to_owned(),
                start: number(typed.attribute("start")).unwrap_or(0.0),
                max: number(typed.attribute("max")),
                items: typed.attribute("declaredType").and_then(items),
            }
        })
        .collect();
    let initial_unknowns = doc
        .descendants()
        .find(|n| n.has_tag_name("InitialUnknowns"))
        .unwrap()
        .children()
        .filter(|n| n.has_tag_name("Unknown"))
        .map(|u| {
            let index = u.attribute("index").unwrap().parse().unwrap();
            let dependencies = u
                .attribute("dependencies")
                .expect("every initial unknown declares its dependencies")
                .split_whitespace()
                .map(|d| d.parse().unwrap())
                .collect();
            (index, dependencies)
        })
        .collect();
    (variables, initial_unknowns)
}

fn set_as(instance: &Instance, variable: &Declared, value: f64) {
    let status = match variable.kind.as_str() {
        "Real" => instance.set_real(&variable.name, value),
        "Boolean" => instance.set_boolean(&variable.name, value != 0.0),
        _ => instance.set_integer(&variable.name, value as i32),
    };
    assert_eq!(status, OK, "set {} = {value}", variable.name);
}

/// Other admissible values: a flipped Boolean or mode, the last item of an Enumeration or
/// away from it (the external switching law, super-twisting), moved numbers (far enough,
/// too, to flip the sign of `s` in `k_f sgn(s)`).
fn perturbed(variable: &Declared, value: f64) -> Vec<f64> {
    match (variable.kind.as_str(), variable.max) {
        ("Boolean", _) => vec![1.0 - value],
        ("Integer", Some(2.0)) => vec![if value == 2.0 { 1.0 } else { 2.0 }],
        ("Integer", Some(max)) if value >= max => vec![value - 1.0],
        ("Enumeration", _) => {
            let (low, high) = variable.items.expect("an Enumeration's items");
            vec![if value == high { low } else { high }]
        }
        ("Integer", Some(3.0)) => vec![if value == 3.0 { 1.0 } else { 3.0 }],
        ("Integer", _) => vec![value + 1.0],
        // none lands on 0, which a divisor such as a = 5 would reach at value - 5
        _ => vec![value * 1.5 + 0.25, value - 5.5, value + 50.0],
    }
}

/// Each of the 8 modes under each plant model, as `(mode_in, plant_model)`.
fn modes_of_both_models() -> impl Iterator<Item = (f64, f64)> {
    (1..=8).flat_map(|mode| [(f64::from(mode), 1.0), (f64::from(mode), 2.0)])
}

/// Settings under which each declared dependency can show: every mode, the physical plant,
/// the external reference, the external switching law, nonzero states and estimates.
fn dependency_bases(model: &Model) -> Vec<Vec<(&'static str, f64)>> {
    let controller = [
        ("f_hat_start", 0.7),
        ("x_hat_start", 0.3),
        ("theta", 0.2),
        ("omega", -0.1),
        ("r", 0.4),
        ("r_dot", 0.3),
        ("r_ddot", -0.2),
        // the tracking measures count from t0 on
        ("monitor_start", 0.0),
    ];
    match model.identifier {
        "SwitchedManipulator" => {
            let mut bases = vec![
                vec![("mode_in", 2.0)],
                vec![("mode_in", 1.0), ("mode_start", 2.0)],
                vec![("mode_in", 2.0), ("switching_law", 3.0)],
            ];
            // every mode of both models, with a state that gravity, the spring and the
            // friction all act on
            for (mode, plant_model) in modes_of_both_models() {
                bases.push(vec![
                    ("n_modes", 8.0),
                    ("switching_law", 3.0),
                    ("mode_in", mode),
                    ("plant_model", plant_model),
                    ("theta_start", 0.4),
                    ("omega_start", 0.003),
                ]);
            }
            bases
        }
        "SmcDoController" => {
            let with = |extra: &[(&'static str, f64)]| [&controller[..], extra].concat();
            vec![
                with(&[]),
                with(&[("internal_reference", 0.0)]),
                with(&[("sigma", 2.0)]),
                with(&[("n_modes", 8.0), ("sigma", 3.0)]),
                with(&[("n_modes", 8.0), ("sigma", 4.0)]),
                with(&[("n_modes", 8.0), ("sigma", 5.0)]),
                with(&[("n_modes", 8.0), ("sigma", 6.0)]),
                with(&[("n_modes", 8.0), ("sigma", 7.0)]),
                with(&[("n_modes", 8.0), ("sigma", 8.0)]),
                with(&[("reaching_law", 2.0)]),
                with(&[("reaching_law", 4.0)]),
                with(&[("reaching_law", 5.0)]),
            ]
        }
        _ => {
            let base = [
                ("plant.mode_in", 2.0),
                ("plant.theta_start", 0.2),
                ("plant.omega_start", -0.1),
                ("controller.f_hat_start", 0.7),
                ("controller.x_hat_start", 0.3),
                ("controller.r", 0.4),
                ("controller.r_dot", 0.3),
                ("controller.r_ddot", -0.2),
                ("controller.monitor_start", 0.0),
            ];
            let with = |extra: &[(&'static str, f64)]| [&base[..], extra].concat();
            let mut bases = vec![
                with(&[]),
                with(&[
                    ("controller.internal_reference", 0.0),
                    ("plant.mode_start", 2.0),
                ]),
                with(&[("plant.switching_law", 3.0)]),
                with(&[("controller.reaching_law", 2.0)]),
                // the physical plant's f depends on u, and so on all that u depends on
                with(&[
                    ("plant.plant_model", 2.0),
                    ("plant.switching_law", 3.0),
                    ("controller.internal_reference", 0.0),
                ]),
                with(&[("plant.plant_model", 2.0), ("controller.reaching_law", 2.0)]),
                with(&[("plant.plant_model", 2.0), ("controller.reaching_law", 4.0)]),
                with(&[("plant.plant_model", 2.0), ("controller.reaching_law", 5.0)]),
                with(&[("controller.reaching_law", 4.0)]),
                with(&[("controller.reaching_law", 5.0)]),
            ];
            for (mode, plant_model) in modes_of_both_models() {
                bases.push(with(&[
                    ("plant.n_modes", 8.0),
                    ("controller.n_modes", 8.0),
                    ("plant.switching_law", 3.0),
                    ("plant.mode_in", mode),
                    ("plant.plant_model", plant_model),
                    ("plant.omega_start", 0.003),
                ]));
            }
            bases
        }
    }
}

#[test]
fn initial_unknowns_depend_on_exactly_the_knowns_their_description_declares() {
    // at t0 = 0.5 rather than 0, so that the frequencies of sin(w t) matter too
    let start = 0.5;
    for model in Model::all() {
        let (variables, initial_unknowns) = declared_variables(&model);
        let knowns: Vec<usize> = (1..=variables.len())
            .filter(|&i| matches!(variables[i - 1].causality.as_str(), "input" | "parameter"))
            .collect();
        let host = Host::new();
        // the initial unknowns in initialization mode after `settings`
        let initial_values = |settings: &[(usize, f64)]| -> Vec<u64> {
            let instance = host.instantiate(&model, "probe");
            assert_eq!(instance.setup(start, None), OK);
            for &(index, value) in settings {
                set_as(&instance, &variables[index - 1], value);
            }
            assert_eq!(instance.enter_initialization(), OK);
            initial_unknowns
                .iter()
                .map(|(index, _)| read_as_real(&instance, &variables[index - 1].name).to_bits())
                .collect()
        };
        let mut moved = vec![std::collections::BTreeSet::new(); initial_unknowns.len()];
        let index_of = |suffix: &str| {
            variables
                .iter()
                .position(|v| v.name == suffix || v.name.ends_with(&format!(".{suffix}")))
                .map(|i| i + 1)
        };
        let mut bases: Vec<Vec<(usize, f64)>> = dependency_bases(&model)
            .iter()
            .map(|base| {
                base.iter()
                    .map(|&(name, value)| (index_of(name).unwrap(), value))
                    .collect()
            })
            .collect();
        // the actuator's range shows only where it binds: each base again with each bound
        // at the demand, so that a move of the demand or of the bound saturates
        if let (Some(demand), Some(low), Some(high)) =
            (index_of("u_demand"), index_of("u_min"), index_of("u_max"))
        {
            let position = initial_unknowns
                .iter()
                .position(|(i, _)| *i == demand)
                .unwrap();
            for base in bases.clone() {
                let value = f64::from_bits(initial_values(&base)[position]);
                for bound in [low, high] {
                    bases.push([&base[..], &[(bound, value)]].concat());
                }
            }
        }
        for base in bases {
            let baseline = initial_values(&base);
            for &known in &knowns {
                let current = base
                    .iter()
                    .rev()
                    .find(|(index, _)| *index == known)
                    .map_or(variables[known - 1].start, |&(_, value)| value);
                for value in perturbed(&variables[known - 1], current) {
                    let mut settings = base.clone();
                    settings.push((known, value));
                    for (k, value) in initial_values(&settings).into_iter().enumerate() {
                        if value != baseline[k] {
                            moved[k].insert(known);
                        }
                    }
                }
            }
        }
        for (k, (index, declared)) in initial_unknowns.iter().enumerate() {
            let name = |i: &usize| variables[i - 1].name.clone();
            let found: Vec<String> = moved[k].iter().map(name).collect();
            let stated: Vec<String> = declared.iter().map(name).collect();
            assert_eq!(
                found,
                stated,
                "{}: what {} depends on at initialization",
                model.identifier,
                variables[index - 1].name
            );
        }
    }
}
