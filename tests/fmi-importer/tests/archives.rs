//! The packaged archives loaded and run by the `fmi` crate, an FMI 2.0 importer written
//! independently of this project: it unpacks the `.fmu`, parses the model description with its
//! own schema, loads `binaries/linux64/<id>.so` and calls the C functions.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::import;
use fmi::traits::FmiImport;
use fmi::CS;
use std::collections::HashMap;
use std::path::PathBuf;

struct Loaded {
    import: Fmi2Import,
    references: HashMap<String, u32>,
}

fn load(model: &str) -> Loaded {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../dist")
        .join(format!("{model}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: run `cargo run --release -p fmu-package` first",
        path.display()
    );
    let import: Fmi2Import = import::from_path(&path).expect("the fmi crate imports the archive");
    let references = import
        .model_description()
        .get_model_variables()
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    Loaded { import, references }
}

impl Loaded {
    fn vr(&self, name: &str) -> u32 {
        self.references[name]
    }

    fn start(
        &self,
        name: &str,
        stop: f64,
        reals: &[(&str, f64)],
        integers: &[(&str, i32)],
    ) -> Instance<CS> {
        let mut instance = self
            .import
            .instantiate_cs(name, false, false)
            .expect("instantiate");
        instance
            .setup_experiment(None, 0.0, Some(stop))
            .expect("setup");
        for &(parameter, value) in reals {
            instance
                .set_real(&[self.vr(parameter)], &[value])
                .expect("set parameter");
        }
        for &(parameter, value) in integers {
            instance
                .set_integer(&[self.vr(parameter)], &[value])
                .expect("set parameter");
        }
        instance
            .enter_initialization_mode()
            .expect("enter initialization");
        instance
            .exit_initialization_mode()
            .expect("exit initialization");
        instance
    }
}

fn real(instance: &mut Instance<CS>, vr: u32) -> f64 {
    let mut value = [0.0];
    instance.get_real(&[vr], &mut value).expect("get");
    value[0]
}

#[test]
fn plant_alone_settles_at_the_torque_balance() {
    let plant = load("SwitchedManipulator");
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
    // mode 1 until t = 2: omega -> (a1 u - f1) / b1
    let omega = real(&mut instance, plant.vr("omega"));
    assert!(
        (omega - (6.0 * 2.0 - 3.0) / 12.0).abs() < 1e-9,
        "omega {omega}"
    );
    instance.terminate().expect("terminate");
}

#[test]
fn controller_alone_computes_the_sliding_mode_law() {
    let controller = load("SmcDoController");
    let mut instance = controller.start("ctrl", 1.0, &[], &[]);
    let (theta, omega) = (0.25, 0.5);
    instance
        .set_real(
            &[controller.vr("theta"), controller.vr("omega")],
            &[theta, omega],
        )
        .unwrap();
    // internal reference sin t at t = 0: r = 0, r' = 1, r'' = 0
    let (e, e_dot) = (0.0 - theta, 1.0 - omega);
    let s: f64 = 2.5 * e + e_dot;
    let expected = (2.5 * e_dot + 0.0 + 12.0 * omega + 0.0 + 0.25 * s.signum()) / 6.0;
    let u = real(&mut instance, controller.vr("u"));
    assert!((u - expected).abs() < 1e-14, "u {u} expected {expected}");
}

/// The paper's loop with the plant held in mode 1, coupled Gauss-Seidel by this test:
/// plant outputs at t_k, controller inputs, u, plant input, then both step.
#[test]
fn closed_loop_without_switching_tracks_sin_t_within_1e_minus_4() {
    let plant = load("SwitchedManipulator");
    let controller = load("SmcDoController");
    // the external law with mode_in at its start value 1 holds the plant in mode 1
    let mut plant_instance = plant.start("plant", 20.0, &[], &[("switching_law", 3)]);
    let mut controller_instance = controller.start("ctrl", 20.0, &[], &[]);

    let h = 1e-3;
    let mut worst_late_error: f64 = 0.0;
    for k in 0..20_000 {
        let t = k as f64 * h;
        let mut measured = [0.0; 2];
        plant_instance
            .get_real(&[plant.vr("theta"), plant.vr("omega")], &mut measured)
            .unwrap();
        let mut sigma = [0];
        plant_instance
            .get_integer(&[plant.vr("sigma")], &mut sigma)
            .unwrap();
        controller_instance
            .set_real(&[controller.vr("theta"), controller.vr("omega")], &measured)
            .unwrap();
        controller_instance
            .set_integer(&[controller.vr("sigma")], &sigma)
            .unwrap();
        let mut outputs = [0.0; 2];
        controller_instance
            .get_real(&[controller.vr("u"), controller.vr("e")], &mut outputs)
            .unwrap();
        plant_instance
            .set_real(&[plant.vr("u")], &outputs[..1])
            .unwrap();
        if t >= 10.0 {
            worst_late_error = worst_late_error.max(outputs[1].abs());
        }
        plant_instance.do_step(t, h, true).unwrap();
        controller_instance.do_step(t, h, true).unwrap();
    }
    assert!(
        worst_late_error < 1e-4,
        "max |e| over [10, 20] s: {worst_late_error:e}"
    );
}
