//! The first-order lag through the C functions of both standards, as an importer calls them
//! (through the conformance suite's host): the layer runs a model it was not written for, and
//! both standards give the same numbers.

use fmi_conformance::{Host, Instance, Standard, Subject, ERROR, OK};
use std::sync::OnceLock;

fn subject() -> &'static Subject {
    static SUBJECT: OnceLock<Subject> = OnceLock::new();
    SUBJECT.get_or_init(|| Subject::of_crate(env!("CARGO_MANIFEST_DIR").as_ref()).unwrap())
}

/// K = 2, T = 0.5, y(0) = 0.5.
fn lag(host: &Host, standard: Standard) -> Instance<'_> {
    let lag = host.instantiate(standard, subject().model("FirstOrderLag"), "lag");
    assert_eq!(lag.set_real("K", 2.0), OK);
    assert_eq!(lag.set_real("T", 0.5), OK);
    assert_eq!(lag.set_real("y_start", 0.5), OK);
    lag
}

/// `y` after each of `steps` steps of `h` from `t0`, with `u = 1`.
fn run(lag: &Instance, t0: f64, h: f64, steps: usize) -> Vec<f64> {
    (0..steps)
        .map(|k| {
            assert_eq!(lag.set_real("u", 1.0), OK);
            assert_eq!(lag.step(t0 + k as f64 * h, h), OK);
            lag.real("y")
        })
        .collect()
}

#[test]
fn both_standards_follow_the_exact_solution_and_agree_bit_for_bit() {
    let host = subject().host();
    let runs: Vec<Vec<f64>> = Standard::BOTH
        .into_iter()
        .map(|standard| {
            let lag = lag(&host, standard);
            lag.initialize(0.0, Some(10.0));
            assert_eq!(lag.real("y"), 0.5);
            run(&lag, 0.0, 0.01, 100)
        })
        .collect();
    for (k, y) in runs[0].iter().enumerate() {
        let t = (k + 1) as f64 * 0.01;
        let exact = 2.0 + (0.5 - 2.0) * (-t / 0.5).exp();
        assert!((y - exact).abs() < 1e-13, "t = {t}: {y} against {exact}");
    }
    assert_eq!(runs[0], runs[1]);
}

#[test]
fn the_enumeration_and_the_boolean_reach_the_model_in_both_standards() {
    let host = subject().host();
    for standard in Standard::BOTH {
        let lag = lag(&host, standard);
        assert_eq!(lag.set_integer("method", 2), OK, "{standard:?}");
        assert_eq!(
            lag.set_integer("method", 3),
            ERROR,
            "{standard:?}: outside the enumeration"
        );
        lag.initialize(0.0, Some(10.0));
        let y = run(&lag, 0.0, 0.1, 1)[0];
        assert_eq!(
            y,
            0.5 + 0.1 * (2.0 - 0.5) / 0.5,
            "{standard:?}: one Euler step"
        );
        assert_eq!(lag.set_boolean("frozen", true), OK);
        assert_eq!(run(&lag, 0.1, 0.1, 3), vec![y; 3], "{standard:?}: frozen");
    }
    // FMI 3.0 keeps Enumerations apart from Int32s
    let lag = lag(&host, Standard::Fmi3);
    assert_eq!(lag.set_integer_vr(lag.vr("method"), 2), ERROR);
}

#[test]
fn a_time_constant_below_its_declared_minimum_is_refused_by_name() {
    let host = subject().host();
    for standard in Standard::BOTH {
        let lag = lag(&host, standard);
        assert_eq!(lag.set_real("T", 0.0), OK);
        assert_eq!(lag.setup(0.0, None), OK);
        assert_eq!(lag.enter_initialization(), OK);
        assert_eq!(lag.exit_initialization(), ERROR);
        assert!(
            lag.logged_error(&["T = 0.0 is outside its declared range"]),
            "{:?}",
            host.lines()
        );
    }
}

#[test]
fn a_restored_state_runs_on_exactly_as_the_uninterrupted_run() {
    let host = subject().host();
    for standard in Standard::BOTH {
        let lag = lag(&host, standard);
        lag.initialize(0.0, Some(10.0));
        run(&lag, 0.0, 0.01, 50);
        let saved = lag.get_state();
        let straight = run(&lag, 0.5, 0.01, 50);
        let (status, copy) = lag.deserialize(&lag.serialize(saved));
        assert_eq!(status, OK);
        assert_eq!(lag.set_state(copy), OK);
        assert_eq!(run(&lag, 0.5, 0.01, 50), straight, "{standard:?}");
        lag.free_state(saved);
        lag.free_state(copy);
    }
}
