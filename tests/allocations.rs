//! A communication step allocates nothing: the paper's closed loop through the exported C
//! functions, under a global allocator that counts every allocation made on this thread,
//! the FMU code's included (it is linked in).

// This file plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

mod common;

use common::{Host, Model, Standard, OK};
use smc_fmu::exports::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

// SAFETY: forwards to the system allocator; the count is a plain thread-local cell.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        // SAFETY: as the caller promises.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as the caller promises.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        // SAFETY: as the caller promises.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

#[test]
fn the_closed_loop_allocates_nothing_per_step_across_switches() {
    let host = Host::new();
    let (plant_model, controller_model) = (Model::plant(), Model::controller());
    let plant = host.instantiate(&plant_model, "plant");
    let controller = host.instantiate(&controller_model, "controller");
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
            // SAFETY: live components and arrays of the lengths given.
            let statuses = unsafe {
                [
                    fmi2GetReal(p, measured.as_ptr(), 2, values.as_mut_ptr()),
                    fmi2GetInteger(p, &plant_sigma, 1, &mut sigma),
                    fmi2SetReal(c, inputs.as_ptr(), 2, values.as_ptr()),
                    fmi2SetInteger(c, &controller_sigma, 1, &sigma),
                    fmi2GetReal(c, &controller_u, 1, &mut u),
                    fmi2SetReal(p, &plant_u, 1, &u),
                    fmi2DoStep(p, t, h, 1),
                    fmi2DoStep(c, t, h, 1),
                ]
            };
            assert!(statuses.iter().all(|&s| s == OK), "step {k}: {statuses:?}");
            switches += usize::from(previous.is_some_and(|mode| mode != sigma));
            previous = Some(sigma);
        }
        switches
    };
    // the counter sees this thread's allocations
    let before = allocations();
    drop(std::hint::black_box(vec![0u8; 16]));
    assert_eq!(allocations() - before, 1);

    // the first steps: the observer's discretization for this h, the first outputs
    steps(0..100);
    let before = allocations();
    // the rest of the paper's 20 s, across the switches every 2 s
    let switches = steps(100..20_000);
    assert_eq!(allocations() - before, 0, "allocations in 19,900 steps");
    assert_eq!(switches, 9, "the mode changes at t = 2, 4, ..., 18 s");
}

#[test]
fn the_closed_loop_through_fmi3_with_the_controller_options_allocates_nothing_per_step() {
    let host = Host::new();
    let plant = host.instantiate_in(Standard::Fmi3, &Model::plant(), "plant");
    let controller = host.instantiate_in(Standard::Fmi3, &Model::controller(), "controller");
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
            // SAFETY: live instances and arrays of the lengths given.
            let statuses = unsafe {
                [
                    fmi3GetFloat64(p, measured.as_ptr(), 2, values.as_mut_ptr(), 2),
                    fmi3GetInt32(p, &plant_sigma, 1, &mut sigma, 1),
                    fmi3SetFloat64(c, inputs.as_ptr(), 2, values.as_ptr(), 2),
                    fmi3SetInt32(c, &controller_sigma, 1, &sigma, 1),
                    fmi3GetFloat64(c, &controller_u, 1, &mut u, 1),
                    fmi3SetFloat64(p, &plant_u, 1, &u, 1),
                    fmi3DoStep(
                        p,
                        t,
                        h,
                        true,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    ),
                    fmi3DoStep(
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
    let before = allocations();
    steps(100..20_000);
    assert_eq!(allocations() - before, 0, "allocations in 19,900 steps");
}

#[test]
fn the_closed_loop_fmu_allocates_nothing_per_step_at_five_internal_steps() {
    let host = Host::new();
    let closed_loop = host.instantiate(&Model::closed_loop(), "loop");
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
            // SAFETY: a live component and arrays of the lengths given.
            let statuses = unsafe {
                [
                    fmi2GetReal(c, outputs.as_ptr(), 2, values.as_mut_ptr()),
                    fmi2GetInteger(c, &sigma, 1, &mut mode),
                    fmi2DoStep(c, k as f64 * h, h, 1),
                ]
            };
            assert!(statuses.iter().all(|&s| s == OK), "step {k}: {statuses:?}");
        }
    };
    steps(0..20);
    let before = allocations();
    steps(20..4_000);
    assert_eq!(allocations() - before, 0, "allocations in 3,980 steps");
}
