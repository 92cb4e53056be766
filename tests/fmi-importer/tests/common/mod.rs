//! What `archives.rs` (FMI 2.0) and `fmi3_archives.rs` (FMI 3.0) share: the FMI 2.0 archives
//! opened by the fmi crate, and the paper's loop coupled Gauss-Seidel over any two components.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, Instance};
use fmi::import;
use fmi::traits::FmiImport;
use fmi::CS;
use std::collections::HashMap;
use std::path::PathBuf;

/// The communication step of the loop, the span it runs over, and from when its error is held
/// to `LATE_ERROR_BOUND`.
pub const H: f64 = 1e-3;
pub const STEPS: usize = 20_000;
pub const STOP: f64 = 20.0;
pub const LATE: f64 = 10.0;
pub const LATE_ERROR_BOUND: f64 = 1e-4;

/// `dist/<model>.fmu` (`fmi = 2`) or `dist/fmi3/<model>.fmu` (`fmi = 3`).
pub fn archive(model: &str, fmi: u8) -> PathBuf {
    let dist = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../dist");
    let path = match fmi {
        2 => dist.join(format!("{model}.fmu")),
        3 => dist.join("fmi3").join(format!("{model}.fmu")),
        _ => unreachable!("FMI {fmi}"),
    };
    assert!(
        path.is_file(),
        "{} is missing: run `cargo run --release -p fmu-package` first",
        path.display()
    );
    path
}

/// A model's value references by variable name.
pub type References = HashMap<String, u32>;

pub fn vr(references: &References, name: &str) -> u32 {
    *references
        .get(name)
        .unwrap_or_else(|| panic!("no variable {name} in the description the fmi crate read"))
}

/// An FMI 2.0 archive as the fmi crate imports it.
pub struct Fmi2Archive {
    pub import: Fmi2Import,
    pub references: References,
}

impl Fmi2Archive {
    pub fn open(model: &str) -> Self {
        let import: Fmi2Import =
            import::from_path(archive(model, 2)).expect("the fmi crate imports the archive");
        let references = import
            .model_description()
            .get_model_variables()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        Self { import, references }
    }

    pub fn vr(&self, name: &str) -> u32 {
        vr(&self.references, name)
    }

    /// Instantiated, set up from 0 to `stop`, the parameters set, initialized.
    pub fn start(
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

/// The calls the loop makes on a component, whatever the standard: Float64 and Int32 in FMI
/// 3.0, Real and Integer in FMI 2.0. Every call must succeed.
pub trait Component {
    fn reals(&mut self, vrs: &[u32], values: &mut [f64]);
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]);
    fn integers(&mut self, vrs: &[u32], values: &mut [i32]);
    fn set_integers(&mut self, vrs: &[u32], values: &[i32]);
    /// One step from `t` to `t + h`.
    fn step(&mut self, t: f64, h: f64);
}

impl Component for Instance<CS> {
    fn reals(&mut self, vrs: &[u32], values: &mut [f64]) {
        self.get_real(vrs, values).expect("fmi2GetReal");
    }
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) {
        self.set_real(vrs, values).expect("fmi2SetReal");
    }
    fn integers(&mut self, vrs: &[u32], values: &mut [i32]) {
        self.get_integer(vrs, values).expect("fmi2GetInteger");
    }
    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) {
        self.set_integer(vrs, values).expect("fmi2SetInteger");
    }
    fn step(&mut self, t: f64, h: f64) {
        self.do_step(t, h, true).expect("fmi2DoStep");
    }
}

/// What the loop exchanged at one communication point t_k = k h.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    pub theta: f64,
    pub omega: f64,
    pub sigma: i32,
    pub u: f64,
    pub e: f64,
}

/// The paper's loop coupled Gauss-Seidel: at t_k = k h, plant outputs, controller inputs, u,
/// plant input, then both step by h; `STEPS` steps, one sample per t_k before its step.
pub fn closed_loop(
    plant: &mut impl Component,
    plant_references: &References,
    controller: &mut impl Component,
    controller_references: &References,
) -> Vec<Sample> {
    let plant_measured = [vr(plant_references, "theta"), vr(plant_references, "omega")];
    let plant_sigma = [vr(plant_references, "sigma")];
    let plant_u = [vr(plant_references, "u")];
    let controller_measured = [
        vr(controller_references, "theta"),
        vr(controller_references, "omega"),
    ];
    let controller_sigma = [vr(controller_references, "sigma")];
    let controller_outputs = [
        vr(controller_references, "u"),
        vr(controller_references, "e"),
    ];

    let mut samples = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        let t = k as f64 * H;
        let mut measured = [0.0; 2];
        plant.reals(&plant_measured, &mut measured);
        let mut sigma = [0];
        plant.integers(&plant_sigma, &mut sigma);
        controller.set_reals(&controller_measured, &measured);
        controller.set_integers(&controller_sigma, &sigma);
        let mut outputs = [0.0; 2];
        controller.reals(&controller_outputs, &mut outputs);
        plant.set_reals(&plant_u, &outputs[..1]);
        samples.push(Sample {
            theta: measured[0],
            omega: measured[1],
            sigma: sigma[0],
            u: outputs[0],
            e: outputs[1],
        });
        plant.step(t, H);
        controller.step(t, H);
    }
    samples
}

/// max |e| over the samples at t >= `LATE`.
pub fn worst_late_error(samples: &[Sample]) -> f64 {
    samples
        .iter()
        .enumerate()
        .filter(|(k, _)| *k as f64 * H >= LATE)
        .map(|(_, sample)| sample.e.abs())
        .fold(0.0, f64::max)
}

/// What the loop held in mode 1 must show: `STEPS` samples, the start at rest
/// (theta = omega = 0) with the law's u, mode 1 throughout, and |e| below `LATE_ERROR_BOUND`
/// from `LATE` on.
pub fn assert_tracks_sin_t_in_mode_1(samples: &[Sample]) {
    assert_eq!(samples.len(), STEPS);
    let first = samples[0];
    assert_eq!((first.theta, first.omega), (0.0, 0.0));
    let u = law_at_start(0.0, 0.0);
    assert!((first.u - u).abs() < 1e-14, "u(0) {} expected {u}", first.u);
    assert!(samples.iter().all(|sample| sample.sigma == 1));
    let worst = worst_late_error(samples);
    assert!(
        worst < LATE_ERROR_BOUND,
        "max |e| over [10, 20] s: {worst:e}"
    );
}

/// The FMI 2.0 loop of `archives.rs`: the plant held in mode 1 by the external law, whose
/// `mode_in` keeps its start value 1.
pub fn fmi2_closed_loop() -> Vec<Sample> {
    let plant = Fmi2Archive::open("SwitchedManipulator");
    let controller = Fmi2Archive::open("SmcDoController");
    let mut plant_instance = plant.start("plant", STOP, &[], &[("switching_law", 3)]);
    let mut controller_instance = controller.start("ctrl", STOP, &[], &[]);
    closed_loop(
        &mut plant_instance,
        &plant.references,
        &mut controller_instance,
        &controller.references,
    )
}

/// The controller's law by hand at t = 0 with the default gains and the internal reference
/// sin t (r = 0, r' = 1, r'' = 0), mode 1 (a = 6, b = 12), the observer's estimate at its start
/// 0: `u = (c e' + r'' + b theta' + f_hat + k_f sgn(s)) / a`.
pub fn law_at_start(theta: f64, omega: f64) -> f64 {
    let (e, e_dot) = (0.0 - theta, 1.0 - omega);
    let s: f64 = 2.5 * e + e_dot;
    (2.5 * e_dot + 0.0 + 12.0 * omega + 0.0 + 0.25 * s.signum()) / 6.0
}

/// The plant's torque balance of mode 1 without the disturbance's sine: omega -> (a1 u - f1) / b1.
pub fn mode_1_balance(u: f64) -> f64 {
    (6.0 * u - 3.0) / 12.0
}
