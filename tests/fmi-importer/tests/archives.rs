//! The packaged archives loaded and run by the `fmi` crate, an FMI 2.0 importer written
//! independently of this project: it unpacks the `.fmu`, parses the model description with its
//! own schema, loads `binaries/linux64/<id>.so` and calls the C functions.

mod common;

use common::Fmi2Archive;
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::CS;

fn real(instance: &mut Instance<CS>, vr: u32) -> f64 {
    let mut value = [0.0];
    instance.get_real(&[vr], &mut value).expect("get");
    value[0]
}

#[test]
fn plant_alone_settles_at_the_torque_balance() {
    let plant = Fmi2Archive::open("SwitchedManipulator");
    let mut instance = plant.start(
        "plant",
        1.9,
        &[("f_amplitude1", 0.0), ("f_amplitude2", 0.0)],
        &[],
    );
    instance.set_real(&[plant.vr("u")], &[2.0]).unwrap();
    let h = 0.01;
    for k in 0..190 {
        instance.do_step(k as f64 * h, h, true).expect("step");
    }
    // mode 1 until t = 2
    let omega = real(&mut instance, plant.vr("omega"));
    let expected = common::mode_1_balance(2.0);
    assert!((omega - expected).abs() < 1e-9, "omega {omega}");
    instance.terminate().expect("terminate");
}

#[test]
fn controller_alone_computes_the_sliding_mode_law() {
    let controller = Fmi2Archive::open("SmcDoController");
    let mut instance = controller.start("ctrl", 1.0, &[], &[]);
    let (theta, omega) = (0.25, 0.5);
    instance
        .set_real(
            &[controller.vr("theta"), controller.vr("omega")],
            &[theta, omega],
        )
        .unwrap();
    let expected = common::law_at_start(theta, omega);
    let u = real(&mut instance, controller.vr("u"));
    assert!((u - expected).abs() < 1e-14, "u {u} expected {expected}");
}

/// The paper's loop with the plant held in mode 1, coupled Gauss-Seidel by this test:
/// plant outputs at t_k, controller inputs, u, plant input, then both step.
#[test]
fn closed_loop_without_switching_tracks_sin_t_within_1e_minus_4() {
    common::assert_tracks_sin_t_in_mode_1(&common::fmi2_closed_loop());
}
