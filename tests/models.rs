//! What the three models compute and declare, through the exported C functions as a host calls
//! them: the plant against its closed form and on the switching instants, its parameter
//! checks, FMU states continuing the loop's richest runs, a retuned gain acting at once, the
//! mode switches as events, and the `dependencies` of every output, derivative and initial
//! unknown checked against the binary. What holds for any model is the conformance suite's
//! (`tests/conformance.rs`).

mod subject;

use fmi_conformance::host::Array;
use fmi_conformance::{Instance, Interface, Model, Standard, ERROR, OK};
use fmi_description::{Causality, Kind, Variable};
use std::collections::BTreeSet;

const FMI2: Standard = Standard::Fmi2;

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

fn bits(trace: &[(f64, f64, f64, i32)]) -> Vec<(u64, u64, u64, i32)> {
    trace
        .iter()
        .map(|&(t, a, b, s)| (t.to_bits(), a.to_bits(), b.to_bits(), s))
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
    let host = subject::subject().host();
    let modes = [(6.0, 12.0, 3.0, 0.3), (8.0, 15.0, 2.0, 0.2)];
    let (u, start) = (0.7, (0.2, -1.0));
    for h in [1e-4, 3e-4, 1e-3, 7e-3, 1e-2, 3e-2, 1e-1_f64] {
        let plant = host.instantiate(FMI2, subject::plant(), "plant");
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
fn variable_step_sizes_land_on_the_switching_instants() {
    let host = subject::subject().host();
    let regular = host.instantiate(FMI2, subject::plant(), "regular");
    regular.initialize(0.0, None);
    let reference = run_plant(&regular, &[0.5; 20], 0.8, 0.0);
    let irregular = host.instantiate(FMI2, subject::plant(), "irregular");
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
fn plant_parameters_are_checked_in_any_order_and_the_modes_against_n_modes() {
    let host = subject::subject().host();
    let plant = host.instantiate(FMI2, subject::plant(), "plant");
    assert_eq!(plant.setup(0.0, None), OK);
    assert_eq!(plant.set_real("tau_D", 0.0), OK);
    assert_eq!(plant.enter_initialization(), OK);
    assert_eq!(plant.exit_initialization(), ERROR);
    assert!(host.logged_error("plant", &["tau_D = 0.0", "Dwell time of the periodic law"]));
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
fn plant_states_continue_bit_for_bit_across_switching_instants_under_every_law() {
    let host = subject::subject().host();
    // (switching law, n_modes, plant_model): the paper's two laws, and the physical plant
    // over 8 random and 3 periodic modes, whose state holds the solver's input too
    for (law, modes, plant_model) in [(1, 2, 1), (2, 2, 1), (2, 8, 2), (1, 3, 2)] {
        let plant = host.instantiate(FMI2, subject::plant(), "plant");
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
        let other = host.instantiate(FMI2, subject::plant(), "other");
        let (status, restored) = other.deserialize(&bytes);
        assert_eq!(status, OK, "{:?}", host.lines());
        assert_eq!(other.set_state(restored), OK);
        let elsewhere = run_plant(&other, &vec![h; 4000], -0.3, t);
        assert_eq!(bits(&elsewhere), bits(&reference), "{case}: other instance");
        other.free_state(restored);
        plant.free_state(saved);
    }
}

/// The closed loop's `plant.theta`, `controller.u` and `controller.f_hat` after each of
/// `steps` steps of 5 ms (five internal steps each) from `t0`.
fn drive_closed_loop(closed_loop: &Instance, t0: f64, steps: usize) -> Vec<[u64; 3]> {
    let h = 5e-3;
    (0..steps)
        .map(|k| {
            assert_eq!(closed_loop.step(t0 + k as f64 * h, h), OK);
            ["plant.theta", "controller.u", "controller.f_hat"]
                .map(|name| closed_loop.real(name).to_bits())
        })
        .collect()
}

/// A state of the closed loop saved after 300 steps, restored into the same instance and
/// deserialized into another, continues 800 steps (4 s) bit for bit as the run that went on.
fn closed_loop_state_continues(settings: &[(&str, f64)]) {
    let host = subject::subject().host();
    let prepare = |instance: &Instance| {
        for &(name, value) in settings {
            assert_eq!(instance.set_number(name, value), OK, "{name}");
        }
    };
    let instance = host.instantiate(FMI2, subject::closed_loop(), "saved");
    prepare(&instance);
    instance.initialize(0.0, None);
    drive_closed_loop(&instance, 0.0, 300);
    let saved = instance.get_state();
    let bytes = instance.serialize(saved);
    let reference = drive_closed_loop(&instance, 1.5, 800);
    assert_eq!(instance.set_state(saved), OK);
    assert_eq!(drive_closed_loop(&instance, 1.5, 800), reference);
    let other = host.instantiate(FMI2, subject::closed_loop(), "other");
    let (status, restored) = other.deserialize(&bytes);
    assert_eq!(status, OK);
    assert_eq!(other.set_state(restored), OK);
    assert_eq!(drive_closed_loop(&other, 1.5, 800), reference);
    instance.free_state(saved);
    other.free_state(restored);
}

#[test]
fn closed_loop_states_continue_bit_for_bit_across_random_switches() {
    // at the random law's average dwell of 0.5 s: several switches in 4 s
    closed_loop_state_continues(&[("plant.switching_law", 2.0)]);
}

#[test]
fn the_controller_options_are_state_too() {
    // the super-twisting integral, the rate limit's memory and the per-mode estimates held
    // across the plant's random switches
    closed_loop_state_continues(&[
        ("plant.switching_law", 2.0),
        ("controller.reaching_law", 5.0),
        ("controller.observer_mode", 2.0),
        ("controller.observer_init", 2.0),
        ("controller.du_max", 40.0),
        ("controller.u_max", 2.2),
    ]);
}

#[test]
fn a_retuned_gain_acts_at_once() {
    let host = subject::subject().host();
    let controller = host.instantiate(FMI2, subject::controller(), "ctrl");
    controller.initialize(0.0, None);
    assert_eq!(controller.set_real("theta", 0.1), OK);
    let u = controller.real("u");
    assert_eq!(controller.set_real("c", -1.0), ERROR);
    assert!(host.logged_error("ctrl", &["c = -1.0", "keep their previous values"]));
    assert_eq!(controller.real("u").to_bits(), u.to_bits());
    assert_eq!(controller.set_real("c", 5.0), OK);
    assert_ne!(controller.real("u"), u);
}

#[test]
fn the_plant_logs_its_mode_switches_as_events() {
    let host = subject::subject().host();
    let plant = host.instantiate(FMI2, subject::plant(), "plant");
    plant.initialize(0.0, None);
    run_plant(&plant, &[1.0; 3], 0.0, 0.0);
    assert!(
        host.lines().is_empty(),
        "logging is off: {:?}",
        host.lines()
    );
    assert_eq!(plant.set_debug_logging(true), OK);
    run_plant(&plant, &[1.0; 2], 0.0, 3.0);
    assert!(host.lines().iter().any(|l| {
        l.category == "logEvents" && l.message.contains("switched to mode 1 at t = 4.0")
    }));
}

/// Whether changing `input` at a communication point changes `output` at that same point.
/// Several new values are tried, since `u` depends on `r` and `theta` partly through `sgn(s)`.
fn output_moves(model: &Model, output: &str, input: &Variable) -> bool {
    let trials: &[f64] = if input.kind == Kind::Real {
        &[0.77, -5.0, 50.0]
    } else {
        &[0.0]
    };
    // the physical plant's f depends on u, the lumped one's does not
    let plant_model = match model.identifier.as_str() {
        "SwitchedManipulator" => Some("plant_model"),
        "ClosedLoop" => Some("plant.plant_model"),
        _ => None,
    };
    let plant_models: &[f64] = if plant_model.is_some() {
        &[1.0, 2.0]
    } else {
        &[1.0]
    };
    let host = subject::subject().host();
    trials.iter().any(|&value| {
        plant_models.iter().any(|&equations| {
            let instance = host.instantiate(FMI2, model, "probe");
            if let Some(name) = plant_model {
                assert_eq!(instance.set_number(name, equations), OK);
            }
            // per-mode observers show f_hat's dependency on the active mode, and the
            // tracking measures count from the start
            let settings: &[(&str, f64)] = match model.identifier.as_str() {
                "SmcDoController" => &[
                    ("observer_mode", 2.0),
                    ("monitor_start", 0.0),
                    ("internal_reference", 0.0),
                    ("theta", 0.3),
                    ("omega", -0.2),
                    ("r", 0.5),
                    ("r_dot", 0.1),
                ],
                "ClosedLoop" => &[
                    ("controller.internal_reference", 0.0),
                    ("controller.observer_mode", 2.0),
                    ("controller.monitor_start", 0.0),
                    ("plant.switching_law", 3.0),
                    ("plant.theta_start", 0.3),
                    ("controller.r", 0.5),
                    ("controller.r_dot", 0.1),
                ],
                _ => &[("switching_law", 3.0), ("u", 1.0)],
            };
            for &(name, value) in settings {
                assert_eq!(instance.set_number(name, value), OK, "{name}");
            }
            instance.initialize(0.0, None);
            assert_eq!(instance.step(0.0, 0.01), OK);
            // whether u saturates shows where the range binds: pinned at the demand, any
            // move of the demand saturates
            if let Some(prefix) = output.strip_suffix("u_saturated") {
                let demand = instance.number(&format!("{prefix}u_demand"));
                for bound in ["u_max", "u_min"] {
                    assert_eq!(instance.set_real(&format!("{prefix}{bound}"), demand), OK);
                }
            }
            let before = instance.number(output);
            if input.kind == Kind::Real {
                assert_eq!(instance.set_real(&input.name, value), OK);
            } else {
                let mode = instance.number(&input.name);
                assert_eq!(instance.set_number(&input.name, 3.0 - mode), OK);
            }
            instance.number(output) != before
        })
    })
}

#[test]
fn model_structure_dependencies_are_exactly_what_the_outputs_compute_from() {
    for model in &subject::subject().models {
        let variables = model.variables();
        let inputs: Vec<&Variable> = variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .collect();
        for unknown in &model.fmi2.outputs {
            let output = &variables[unknown.variable].name;
            let declared: Vec<&str> = unknown
                .dependencies
                .as_ref()
                .expect("every output declares its dependencies")
                .iter()
                .map(|&i| variables[i].name.as_str())
                .collect();
            for input in &inputs {
                assert_eq!(
                    output_moves(model, output, input),
                    declared.contains(&input.name.as_str()),
                    "{}: does {output} depend on {}?",
                    model.identifier,
                    input.name
                );
            }
        }
    }
}

/// The derivatives of a Model Exchange instance in Continuous-Time Mode after `change`,
/// which may leave and re-enter it through an event.
fn derivatives_after(model: &Model, base: &[(&str, f64)], change: impl Fn(&Instance)) -> Vec<u64> {
    let host = subject::subject().host();
    let instance = host.instantiate_interface(Interface::ModelExchange, FMI2, model, "probe");
    for &(name, value) in base {
        assert_eq!(instance.set_number(name, value), OK, "{name}");
    }
    instance.initialize(0.0, None);
    assert_eq!(instance.update_discrete_states().0, OK);
    assert_eq!(instance.enter_continuous_time_mode(), OK);
    assert_eq!(instance.set_time(0.3), OK);
    change(&instance);
    let (status, derivatives) = instance.array(Array::Derivatives);
    assert_eq!(status, OK, "{:?}", host.lines());
    derivatives.iter().map(|d| d.to_bits()).collect()
}

#[test]
fn derivatives_depend_on_exactly_the_inputs_and_states_their_description_declares() {
    // the models with continuous states; a sampled-data model has no derivatives
    for model in subject::subject()
        .models
        .iter()
        .filter(|m| m.model_exchange() && m.continuous_states() > 0)
    {
        let variables = model.variables();
        let states: Vec<usize> = model
            .fmi2
            .derivatives
            .iter()
            .map(|d| variables[d.variable].derivative.expect("a state"))
            .collect();
        let inputs = variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Input)
            .map(|(i, _)| i);
        let knowns: Vec<usize> = inputs.chain(states.iter().copied()).collect();
        let mut moved = vec![BTreeSet::new(); states.len()];
        // both plant models under the external law, in a state gravity and friction act on
        // (the loop's plant gets its torque from the controller)
        let prefix = if model.identifier == "ClosedLoop" {
            "plant."
        } else {
            ""
        };
        for plant_model in [1.0, 2.0] {
            let mut base = vec![
                (format!("{prefix}plant_model"), plant_model),
                (format!("{prefix}switching_law"), 3.0),
                (format!("{prefix}theta_start"), 0.4),
                (format!("{prefix}omega_start"), 0.003),
            ];
            if prefix.is_empty() {
                base.push(("u".to_owned(), 0.7));
            }
            let base: Vec<(&str, f64)> = base.iter().map(|(n, v)| (n.as_str(), *v)).collect();
            let baseline = derivatives_after(model, &base, |_| {});
            for &known in &knowns {
                let variable = &variables[known];
                let after = derivatives_after(model, &base, |instance| {
                    if let Some(position) = states.iter().position(|&s| s == known) {
                        let (_, mut x) = instance.array(Array::States);
                        x[position] += 0.25;
                        assert_eq!(instance.set_continuous_states(&x), OK);
                    } else if variable.kind == Kind::Real {
                        assert_eq!(instance.set_real(&variable.name, -1.3), OK);
                    } else {
                        // a discrete input changes in Event Mode
                        assert_eq!(instance.enter_event_mode(), OK);
                        assert_eq!(instance.set_number(&variable.name, 2.0), OK);
                        assert_eq!(instance.update_discrete_states().0, OK);
                        assert_eq!(instance.enter_continuous_time_mode(), OK);
                    }
                });
                for (k, (new, old)) in after.iter().zip(&baseline).enumerate() {
                    if new != old {
                        moved[k].insert(known);
                    }
                }
            }
        }
        for (k, unknown) in model.fmi2.derivatives.iter().enumerate() {
            let name = |i: &usize| variables[*i].name.clone();
            let declared: BTreeSet<usize> = unknown
                .dependencies
                .clone()
                .expect("every derivative declares its dependencies")
                .into_iter()
                .collect();
            assert_eq!(
                moved[k].iter().map(name).collect::<Vec<_>>(),
                declared.iter().map(name).collect::<Vec<_>>(),
                "{}: what {} depends on",
                model.identifier,
                variables[unknown.variable].name
            );
        }
    }
}

/// Other admissible values: a flipped Boolean or mode, the last item of an Enumeration or
/// away from it (the external switching law, super-twisting), moved numbers (far enough,
/// too, to flip the sign of `s` in `k_f sgn(s)`).
fn perturbed(model: &Model, variable: &Variable, value: f64) -> Vec<f64> {
    let max = model.fmi2.max(variable).and_then(|m| m.parse::<f64>().ok());
    match (variable.kind, max) {
        (Kind::Boolean, _) => vec![1.0 - value],
        (Kind::Integer, Some(2.0)) => vec![if value == 2.0 { 1.0 } else { 2.0 }],
        (Kind::Integer, Some(max)) if value >= max => vec![value - 1.0],
        (Kind::Enumeration, _) => {
            let items: Vec<f64> = model
                .fmi2
                .items(variable)
                .iter()
                .map(|i| i.value as f64)
                .collect();
            let high = items.iter().copied().fold(f64::MIN, f64::max);
            let low = items.iter().copied().fold(f64::MAX, f64::min);
            vec![if value == high { low } else { high }]
        }
        (Kind::Integer, Some(3.0)) => vec![if value == 3.0 { 1.0 } else { 3.0 }],
        (Kind::Integer, _) => vec![value + 1.0],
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
    match model.identifier.as_str() {
        "SwitchedManipulator" => {
            let mut bases = vec![
                vec![("mode_in", 2.0)],
                vec![("mode_in", 1.0), ("mode_start", 2.0)],
                vec![("mode_in", 2.0), ("switching_law", 3.0)],
            ];
            // every mode of both models, with a state that gravity, the spring and the
            // friction all act on, and a torque that the input gains scale
            for (mode, plant_model) in modes_of_both_models() {
                bases.push(vec![
                    ("u", 0.7),
                    ("n_modes", 8.0),
                    ("switching_law", 3.0),
                    ("mode_in", mode),
                    ("plant_model", plant_model),
                    ("theta_start", 0.4),
                    ("omega_start", 0.003),
                ]);
                // stick-slip at rest: the static friction decides whether it holds
                if plant_model == 2.0 {
                    bases.push(vec![
                        ("u", 0.7),
                        ("n_modes", 8.0),
                        ("switching_law", 3.0),
                        ("mode_in", mode),
                        ("plant_model", 2.0),
                        ("friction_model", 2.0),
                        ("theta_start", 0.4),
                        ("omega_start", 0.0),
                    ]);
                }
            }
            bases
        }
        "SmcDoController" => {
            let with = |extra: &[(&'static str, f64)]| [&controller[..], extra].concat();
            let mut bases = vec![
                with(&[]),
                with(&[("internal_reference", 0.0)]),
                with(&[("sigma", 2.0)]),
                with(&[("reaching_law", 2.0)]),
                with(&[("reaching_law", 4.0)]),
                with(&[("reaching_law", 5.0)]),
            ];
            for sigma in 3..=8 {
                bases.push(with(&[("n_modes", 8.0), ("sigma", f64::from(sigma))]));
            }
            bases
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
                // stick-slip at rest: the static friction decides whether it holds
                if plant_model == 2.0 {
                    bases.push(with(&[
                        ("plant.n_modes", 8.0),
                        ("controller.n_modes", 8.0),
                        ("plant.switching_law", 3.0),
                        ("plant.mode_in", mode),
                        ("plant.plant_model", 2.0),
                        ("plant.friction_model", 2.0),
                        ("plant.omega_start", 0.0),
                    ]));
                }
            }
            bases
        }
    }
}

#[test]
fn initial_unknowns_depend_on_exactly_the_knowns_their_description_declares() {
    // at t0 = 0.5 rather than 0, so that the frequencies of sin(w t) matter too
    let start = 0.5;
    let host = subject::subject().host();
    for model in &subject::subject().models {
        let variables = model.variables();
        let number = |text: Option<&str>| match text {
            Some("true") => 1.0,
            Some("false") => 0.0,
            Some(text) => text.parse().unwrap_or(0.0),
            None => 0.0,
        };
        let initial_unknowns: Vec<(usize, Vec<usize>)> = model
            .fmi2
            .initial_unknowns
            .iter()
            .map(|u| {
                let dependencies = u
                    .dependencies
                    .clone()
                    .expect("every initial unknown declares its dependencies");
                (u.variable, dependencies)
            })
            .collect();
        let knowns: Vec<usize> = (0..variables.len())
            .filter(|&i| {
                matches!(
                    variables[i].causality,
                    Causality::Input | Causality::Parameter
                )
            })
            .collect();
        // the initial unknowns in initialization mode after `settings`
        let initial_values = |settings: &[(usize, f64)]| -> Vec<u64> {
            let instance = host.instantiate(FMI2, model, "probe");
            assert_eq!(instance.setup(start, None), OK);
            for &(index, value) in settings {
                let name = &variables[index].name;
                assert_eq!(instance.set_number(name, value), OK, "set {name} = {value}");
            }
            assert_eq!(instance.enter_initialization(), OK);
            initial_unknowns
                .iter()
                .map(|(index, _)| instance.number(&variables[*index].name).to_bits())
                .collect()
        };
        let mut moved = vec![BTreeSet::new(); initial_unknowns.len()];
        let index_of = |suffix: &str| {
            variables
                .iter()
                .position(|v| v.name == suffix || v.name.ends_with(&format!(".{suffix}")))
        };
        let mut bases: Vec<Vec<(usize, f64)>> = dependency_bases(model)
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
                    .map_or(number(variables[known].start.as_deref()), |&(_, value)| {
                        value
                    });
                for value in perturbed(model, &variables[known], current) {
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
            let name = |i: &usize| variables[*i].name.clone();
            let found: Vec<String> = moved[k].iter().map(name).collect();
            let stated: Vec<String> = declared.iter().map(name).collect();
            assert_eq!(
                found, stated,
                "{}: what {} depends on at initialization",
                model.identifier, variables[*index].name
            );
        }
    }
}

/// The paper's loop in co-simulation, Gauss-Seidel as the master couples it, for `steps`
/// steps of 1 ms: what the controller sampled at each t_k (theta, omega, sigma) and the u
/// it answered.
fn co_simulated_loop(
    plant_settings: &[(&str, f64)],
    controller_settings: &[(&str, f64)],
    steps: usize,
) -> Vec<(f64, f64, i32, u64)> {
    let host = subject::subject().host();
    let plant = host.instantiate(FMI2, subject::plant(), "plant");
    let controller = host.instantiate(FMI2, subject::controller(), "controller");
    for &(name, value) in plant_settings {
        assert_eq!(plant.set_number(name, value), OK, "{name}");
    }
    for &(name, value) in controller_settings {
        assert_eq!(controller.set_number(name, value), OK, "{name}");
    }
    plant.initialize(0.0, None);
    controller.initialize(0.0, None);
    let h = 1e-3;
    let mut samples = Vec::new();
    for k in 0..steps {
        let (theta, omega, sigma) = (
            plant.real("theta"),
            plant.real("omega"),
            plant.integer("sigma"),
        );
        assert_eq!(controller.set_real("theta", theta), OK);
        assert_eq!(controller.set_real("omega", omega), OK);
        assert_eq!(controller.set_integer("sigma", sigma), OK);
        let u = controller.real("u");
        samples.push((theta, omega, sigma, u.to_bits()));
        assert_eq!(plant.set_real("u", u), OK);
        let t = k as f64 * h;
        assert_eq!(plant.step(t, h), OK);
        assert_eq!(controller.step(t, h), OK);
    }
    samples
}

#[test]
fn the_model_exchange_controller_gives_the_co_simulation_u_bit_for_bit() {
    let options = [
        ("reaching_law", 5.0),
        ("observer_mode", 2.0),
        ("du_max", 40.0),
        ("u_max", 2.2),
    ];
    for (plant_settings, controller_settings) in [
        (&[][..], &[][..]),
        (&[("switching_law", 2.0), ("tau_a", 0.2)][..], &options[..]),
    ] {
        let samples = co_simulated_loop(plant_settings, controller_settings, 3000);
        for standard in Standard::BOTH {
            let host = subject::subject().host();
            let controller = host.instantiate_interface(
                Interface::ModelExchange,
                standard,
                subject::controller(),
                "sampled",
            );
            for &(name, value) in controller_settings {
                assert_eq!(controller.set_number(name, value), OK, "{name}");
            }
            controller.initialize(0.0, None);
            let mut time = 0.0;
            for (k, &(theta, omega, sigma, u)) in samples.iter().enumerate() {
                if k > 0 {
                    assert_eq!(controller.enter_continuous_time_mode(), OK);
                    assert_eq!(controller.set_time(time), OK);
                    assert_eq!(controller.completed_integrator_step().0, OK);
                    assert_eq!(controller.enter_event_mode(), OK);
                }
                assert_eq!(controller.set_real("theta", theta), OK);
                assert_eq!(controller.set_real("omega", omega), OK);
                assert_eq!(controller.set_integer("sigma", sigma), OK);
                let (status, update) = controller.update_discrete_states();
                assert_eq!(status, OK, "{:?}", host.lines());
                assert_eq!(
                    controller.real("u").to_bits(),
                    u,
                    "{standard:?}: u at sample {k}"
                );
                // between samples u holds, whatever the inputs do
                time = update.next_event_time.expect("the next sample");
            }
        }
    }
}
