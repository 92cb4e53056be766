//! The FMI 3.0 archives of `dist/fmi3/` through the `fmi` crate's FMI 3.0 import, as
//! `archives.rs` runs the FMI 2.0 ones: each model alone, the loop of the two, and that loop
//! against the FMI 2.0 one, bit for bit.
//!
//! The crate's model-description schema (fmi-schema 0.8.0) has no `Enumeration` variables:
//! its `ModelVariables` is not strict, so an Enumeration (the plant's `switching_law`) is
//! dropped without a word. That is pinned below, so that this file shows when the crate
//! changes, and the plant is held in mode 1 through `switching_law_code`, the Int32 twin of
//! the Enumeration. (It also refuses a `unit` on a `Float64` variable, which FMI 3.0 allows;
//! our descriptions state units through a `Float64Type` named after the unit, as the
//! Reference FMUs do, and import as packaged.)

mod common;

use common::{Component, Fmi2Archive, References, Sample, STOP};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use std::fs::File;
use std::io::Read;

const MODELS: [&str; 3] = ["SwitchedManipulator", "SmcDoController", "ClosedLoop"];

/// Every field of a sample to the bit (-0.0 is not 0.0).
fn bits(sample: &Sample) -> [u64; 5] {
    [
        sample.theta.to_bits(),
        sample.omega.to_bits(),
        u64::from(sample.sigma as u32),
        sample.u.to_bits(),
        sample.e.to_bits(),
    ]
}

/// The names of the `<Enumeration>` variables of a description.
fn enumerations(xml: &str) -> Vec<String> {
    const OPEN: &str = "<Enumeration name=\"";
    xml.match_indices(OPEN)
        .map(|(at, _)| {
            let name = &xml[at + OPEN.len()..];
            name[..name.find('"').expect("a closed attribute")].to_owned()
        })
        .collect()
}

/// An FMI 3.0 archive imported by the fmi crate.
struct Fmi3Archive {
    import: Fmi3Import,
    references: References,
    /// the archive's own description
    xml: String,
}

impl Fmi3Archive {
    fn open(model: &str) -> Self {
        let path = common::archive(model, 3);
        let import: Fmi3Import =
            fmi::import::from_path(&path).expect("the fmi crate imports the archive");
        let mut xml = String::new();
        zip::ZipArchive::new(File::open(&path).expect("open the archive"))
            .expect("a zip archive")
            .by_name("modelDescription.xml")
            .expect("modelDescription.xml")
            .read_to_string(&mut xml)
            .expect("UTF-8");
        let references = import
            .model_description()
            .model_variables
            .iter_abstract()
            .map(|v| (v.name().to_owned(), v.value_reference()))
            .collect();
        Self {
            import,
            references,
            xml,
        }
    }

    fn vr(&self, name: &str) -> u32 {
        common::vr(&self.references, name)
    }

    /// Instantiated (no event mode, no early return), the parameters set, initialized from 0 to
    /// `stop`: in Step Mode.
    fn start(
        &self,
        name: &str,
        stop: f64,
        reals: &[(&str, f64)],
        integers: &[(&str, i32)],
    ) -> InstanceCS {
        let mut instance = self
            .import
            .instantiate_cs(name, false, false, false, false, &[])
            .expect("fmi3InstantiateCoSimulation");
        for &(parameter, value) in reals {
            instance
                .set_float64(&[self.vr(parameter)], &[value])
                .expect("fmi3SetFloat64");
        }
        for &(parameter, value) in integers {
            instance
                .set_int32(&[self.vr(parameter)], &[value])
                .expect("fmi3SetInt32");
        }
        instance
            .enter_initialization_mode(None, 0.0, Some(stop))
            .expect("fmi3EnterInitializationMode");
        instance
            .exit_initialization_mode()
            .expect("fmi3ExitInitializationMode");
        instance
    }
}

impl Component for InstanceCS {
    fn reals(&mut self, vrs: &[u32], values: &mut [f64]) {
        self.get_float64(vrs, values).expect("fmi3GetFloat64");
    }
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) {
        self.set_float64(vrs, values).expect("fmi3SetFloat64");
    }
    fn integers(&mut self, vrs: &[u32], values: &mut [i32]) {
        self.get_int32(vrs, values).expect("fmi3GetInt32");
    }
    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) {
        self.set_int32(vrs, values).expect("fmi3SetInt32");
    }
    /// `fmi3DoStep`, which must complete the step: no event, no termination, no early return,
    /// `lastSuccessfulTime` the step's end.
    fn step(&mut self, t: f64, h: f64) {
        let (mut event, mut terminate, mut early_return) = (true, true, true);
        let mut last_successful_time = f64::NAN;
        self.do_step(
            t,
            h,
            true,
            &mut event,
            &mut terminate,
            &mut early_return,
            &mut last_successful_time,
        )
        .expect("fmi3DoStep");
        assert!(
            !event && !terminate && !early_return,
            "fmi3DoStep({t}, {h}): eventHandlingNeeded {event}, terminateSimulation {terminate}, earlyReturn {early_return}"
        );
        assert_eq!(last_successful_time, t + h, "fmi3DoStep({t}, {h})");
    }
}

fn fmi3_closed_loop() -> Vec<Sample> {
    let plant = Fmi3Archive::open("SwitchedManipulator");
    let controller = Fmi3Archive::open("SmcDoController");
    // the external law (through the Int32 twin of the Enumeration) with mode_in at its start
    // value 1 holds the plant in mode 1, as the FMI 2.0 loop does through the Enumeration
    let mut plant_instance = plant.start("plant", STOP, &[], &[("switching_law_code", 3)]);
    let mut controller_instance = controller.start("ctrl", STOP, &[], &[]);
    let samples = common::closed_loop(
        &mut plant_instance,
        &plant.references,
        &mut controller_instance,
        &controller.references,
    );
    plant_instance.terminate().expect("fmi3Terminate");
    controller_instance.terminate().expect("fmi3Terminate");
    samples
}

/// Every variable of the FMI 3.0 description has the name and value reference of the FMI 2.0
/// one, and the fmi crate lists all but the Enumerations, which it drops.
#[test]
fn the_fmi_crate_lists_every_variable_but_the_enumerations() {
    for model in MODELS {
        let fmi3 = Fmi3Archive::open(model);
        let mut expected = Fmi2Archive::open(model).references;
        let dropped = enumerations(&fmi3.xml);
        for name in &dropped {
            assert!(expected.remove(name).is_some(), "{model}: {name}");
        }
        assert_eq!(fmi3.references, expected, "{model}");
    }
}

#[test]
fn plant_alone_settles_at_the_torque_balance() {
    let plant = Fmi3Archive::open("SwitchedManipulator");
    let mut instance = plant.start(
        "plant",
        1.9,
        &[("f_amplitude1", 0.0), ("f_amplitude2", 0.0)],
        &[],
    );
    instance.set_reals(&[plant.vr("u")], &[2.0]);
    let h = 0.01;
    for k in 0..190 {
        instance.step(k as f64 * h, h);
    }
    // mode 1 until t = 2
    let mut outputs = [0.0];
    instance.reals(&[plant.vr("omega")], &mut outputs);
    let mut sigma = [0];
    instance.integers(&[plant.vr("sigma")], &mut sigma);
    let expected = common::mode_1_balance(2.0);
    assert!((outputs[0] - expected).abs() < 1e-9, "omega {}", outputs[0]);
    assert_eq!(sigma, [1]);
    instance.terminate().expect("fmi3Terminate");
}

#[test]
fn controller_alone_computes_the_sliding_mode_law() {
    let controller = Fmi3Archive::open("SmcDoController");
    let mut instance = controller.start("ctrl", 1.0, &[], &[]);
    let (theta, omega) = (0.25, 0.5);
    instance.set_reals(
        &[controller.vr("theta"), controller.vr("omega")],
        &[theta, omega],
    );
    let expected = common::law_at_start(theta, omega);
    let mut u = [0.0];
    instance.reals(&[controller.vr("u")], &mut u);
    assert!(
        (u[0] - expected).abs() < 1e-14,
        "u {} expected {expected}",
        u[0]
    );
}

/// The paper's loop with the plant held in mode 1, coupled Gauss-Seidel by this test at
/// h = 1 ms over 20 s, as `archives.rs` couples the FMI 2.0 archives.
#[test]
fn closed_loop_without_switching_tracks_sin_t_within_1e_minus_4() {
    common::assert_tracks_sin_t_in_mode_1(&fmi3_closed_loop());
}

/// The same binary behind two standards' entry points, the same calls at the same points: every
/// value the two loops exchange is the same to the bit.
#[test]
fn closed_loop_equals_the_fmi2_loop_bit_for_bit() {
    let fmi3 = fmi3_closed_loop();
    let fmi2 = common::fmi2_closed_loop();
    assert_eq!(fmi3.len(), common::STEPS);
    assert_eq!(fmi2.len(), common::STEPS);
    for (k, (three, two)) in fmi3.iter().zip(&fmi2).enumerate() {
        assert_eq!(
            bits(three),
            bits(two),
            "t = {}: FMI 3.0 {three:?}, FMI 2.0 {two:?}",
            k as f64 * common::H
        );
    }
}
