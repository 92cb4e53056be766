//! A communication step of the paper's loop allocates nothing: the loop of the two models
//! through the exported C functions, and the ClosedLoop model at five internal steps per
//! communication step, counted by the conformance host, which sees the binary's allocations
//! (see `fmi_conformance::allocations`). That the models' steps alone allocate nothing is the
//! suite's `allocations_per_step`, on every model.

// This file plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

mod subject;

use fmi_conformance::allocations::counted;
use fmi_conformance::{Standard, OK};

#[test]
fn the_closed_loop_allocates_nothing_per_step_across_switches() {
    let host = subject::subject().host();
    let f = host.fmi2();
    let plant = host.instantiate(Standard::Fmi2, subject::plant(), "plant");
    let controller = host.instantiate(Standard::Fmi2, subject::controller(), "controller");
    let stop = 20.0;
    plant.initialize(0.0, Some(stop));
    controller.initialize(0.0, Some(stop));
    let measured = [plant.vr("theta"), plant.vr("omega")];
    let (plant_sigma, plant_u) = (plant.vr("sigma"), plant.vr("u"));
    let inputs = [controller.vr("theta"), controller.vr("omega")];
    let (controller_sigma, controller_u) = (controller.vr("sigma"), controller.vr("u"));
    let (p, c) = (plant.component, controller.component);
    let h = 1e-3;
    // runs the steps and returns how often the plant's mode changed
    let steps = |range: std::ops::Range<usize>| {
        let (mut values, mut sigma, mut u) = ([0.0; 2], 0, 0.0);
        let (mut previous, mut switches) = (None, 0);
        for k in range {
            let t = k as f64 * h;
            let statuses = unsafe {
                [
                    (f.fmi2GetReal)(p, measured.as_ptr(), 2, values.as_mut_ptr()),
                    (f.fmi2GetInteger)(p, &plant_sigma, 1, &mut sigma),
                    (f.fmi2SetReal)(c, inputs.as_ptr(), 2, values.as_ptr()),
                    (f.fmi2SetInteger)(c, &controller_sigma, 1, &sigma),
                    (f.fmi2GetReal)(c, &controller_u, 1, &mut u),
                    (f.fmi2SetReal)(p, &plant_u, 1, &u),
                    (f.fmi2DoStep)(p, t, h, 1),
                    (f.fmi2DoStep)(c, t, h, 1),
                ]
            };
            assert!(statuses.iter().all(|&s| s == OK), "step {k}: {statuses:?}");
            switches += usize::from(previous.is_some_and(|mode| mode != sigma));
            previous = Some(sigma);
        }
        switches
    };
    // the counter sees this thread's allocations
    let ((), one) = counted(|| drop(std::hint::black_box(vec![0u8; 16])));
    assert_eq!(one, 1);
    // the first steps: the observer's discretization for this h, the first outputs
    steps(0..100);
    // the rest of the paper's 20 s, across the switches every 2 s
    let (switches, made) = counted(|| steps(100..20_000));
    assert_eq!(made, 0, "allocations in 19,900 steps");
    assert_eq!(switches, 9, "the mode changes at t = 2, 4, ..., 18 s");
}

#[test]
fn the_closed_loop_through_fmi3_with_the_controller_options_allocates_nothing_per_step() {
    let host = subject::subject().host();
    let f = host.fmi3();
    let plant = host.instantiate(Standard::Fmi3, subject::plant(), "plant");
    let controller = host.instantiate(Standard::Fmi3, subject::controller(), "controller");
    // with the controller's options on: their state is allocation-free too
    assert_eq!(controller.set_integer("reaching_law", 5), OK);
    assert_eq!(controller.set_integer("observer_mode", 2), OK);
    assert_eq!(controller.set_real("u_max", 2.0), OK);
    assert_eq!(controller.set_real("du_max", 50.0), OK);
    plant.initialize(0.0, Some(20.0));
    controller.initialize(0.0, Some(20.0));
    let measured = [plant.vr("theta"), plant.vr("omega")];
    let (plant_sigma, plant_u) = (plant.vr("sigma"), plant.vr("u"));
    let inputs = [controller.vr("theta"), controller.vr("omega")];
    let (controller_sigma, controller_u) = (controller.vr("sigma"), controller.vr("u"));
    let (p, c) = (plant.component, controller.component);
    let h = 1e-3;
    let steps = |range: std::ops::Range<usize>| {
        let (mut values, mut sigma, mut u) = ([0.0; 2], 0, 0.0);
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        for k in range {
            let t = k as f64 * h;
            let statuses = unsafe {
                [
                    (f.fmi3GetFloat64)(p, measured.as_ptr(), 2, values.as_mut_ptr(), 2),
                    (f.fmi3GetInt32)(p, &plant_sigma, 1, &mut sigma, 1),
                    (f.fmi3SetFloat64)(c, inputs.as_ptr(), 2, values.as_ptr(), 2),
                    (f.fmi3SetInt32)(c, &controller_sigma, 1, &sigma, 1),
                    (f.fmi3GetFloat64)(c, &controller_u, 1, &mut u, 1),
                    (f.fmi3SetFloat64)(p, &plant_u, 1, &u, 1),
                    (f.fmi3DoStep)(
                        p,
                        t,
                        h,
                        true,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    ),
                    (f.fmi3DoStep)(
                        c,
                        t,
                        h,
                        true,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    ),
                ]
            };
            assert!(statuses.iter().all(|&s| s == OK), "step {k}: {statuses:?}");
        }
    };
    steps(0..100);
    let ((), made) = counted(|| steps(100..20_000));
    assert_eq!(made, 0, "allocations in 19,900 steps");
}

#[test]
fn the_closed_loop_fmu_allocates_nothing_per_step_at_five_internal_steps() {
    let host = subject::subject().host();
    let f = host.fmi2();
    let closed_loop = host.instantiate(Standard::Fmi2, subject::closed_loop(), "loop");
    closed_loop.initialize(0.0, Some(20.0));
    let outputs = [
        closed_loop.vr("plant.theta"),
        closed_loop.vr("controller.u"),
    ];
    let sigma = closed_loop.vr("plant.sigma");
    let c = closed_loop.component;
    let h = 5e-3;
    let steps = |range: std::ops::Range<usize>| {
        let (mut values, mut mode) = ([0.0; 2], 0);
        for k in range {
            let statuses = unsafe {
                [
                    (f.fmi2GetReal)(c, outputs.as_ptr(), 2, values.as_mut_ptr()),
                    (f.fmi2GetInteger)(c, &sigma, 1, &mut mode),
                    (f.fmi2DoStep)(c, k as f64 * h, h, 1),
                ]
            };
            assert!(statuses.iter().all(|&s| s == OK), "step {k}: {statuses:?}");
        }
    };
    steps(0..20);
    let ((), made) = counted(|| steps(20..4_000));
    assert_eq!(made, 0, "allocations in 3,980 steps");
}

#[test]
fn the_counter_sees_the_binarys_own_allocations() {
    // the physical plant's integrator allocates its stage vectors in every step, inside the
    // binary: were the binary's malloc not the host's, the zeros above would prove nothing
    let host = subject::subject().host();
    let f = host.fmi2();
    let plant = host.instantiate(Standard::Fmi2, subject::plant(), "plant");
    assert_eq!(plant.set_integer("plant_model", 2), OK);
    plant.initialize(0.0, Some(1.0));
    let p = plant.component;
    let h = 1e-2;
    let steps = |range: std::ops::Range<usize>| {
        for k in range {
            let status = unsafe { (f.fmi2DoStep)(p, k as f64 * h, h, 1) };
            assert_eq!(status, OK, "step {k}");
        }
    };
    steps(0..10);
    let ((), made) = counted(|| steps(10..100));
    assert!(
        made >= 90,
        "{made} allocations in 90 steps of the physical plant"
    );
}
