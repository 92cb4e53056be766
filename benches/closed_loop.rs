//! The paper's closed loop (20 s at h = 1 ms, with observer, periodic switching), native:
//! through the FMI 2.0 and the FMI 3.0 C ABI of the binary the archives in dist/ and
//! dist/fmi3/ carry, loaded by the FMI layer's conformance host, and through the model glue
//! called directly (the same arithmetic with no FMI layer: the limit). Also how the cost
//! grows with steps and with instances on threads, memory per instance, and what one
//! Model Exchange derivative evaluation costs against one co-simulation step.
//!
//! `cargo bench --bench closed_loop` (after `scripts/main.sh` or the packager); medians of
//! several runs, side by side in one run.

// This benchmark plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use fmi_conformance::binary::{Binary, Fmi2Functions, Fmi3Functions};
use fmi_conformance::{Standard, Subject};
use fmi_cosim::abi::headers::fmi2::{fmi2CallbackFunctions, fmi2Status};
use fmi_cosim::{model_with_start_values, Model};
use smc_fmu::models::{SmcDoController, SwitchedManipulator};
use std::ffi::{c_char, c_int, c_void, CString};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

type Component = *mut c_void;

unsafe extern "C" fn discard(
    _: *mut c_void,
    _: *const c_char,
    _: fmi2Status,
    _: *const c_char,
    _: *const c_char,
) {
}

/// The packaged binary of `dist/` and `dist/fmi3/`, loaded by the FMI layer's conformance
/// host, and the two models' tokens in both standards.
fn packaged() -> Subject {
    let dist = root().join("dist");
    let pairs: Vec<(PathBuf, PathBuf)> = ["SwitchedManipulator", "SmcDoController"]
        .iter()
        .map(|model| {
            let file = format!("{model}.fmu");
            (dist.join(&file), dist.join("fmi3").join(&file))
        })
        .collect();
    Subject::of_archives(&pairs, None).unwrap_or_else(|e| panic!("{e}; run the packager first"))
}

/// The FMI 2.0 functions a co-simulation master needs, from one loaded binary, and the
/// model's GUID.
struct Fmi2Binary {
    _binary: Arc<Binary>,
    instantiate: <fmi_cosim::abi::headers::fmi2::fmi2InstantiateTYPE as fmi_conformance::binary::FunctionType>::Pointer,
    setup: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> u32,
    enter: unsafe extern "C" fn(Component) -> u32,
    exit: unsafe extern "C" fn(Component) -> u32,
    get_real: unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> u32,
    get_integer: unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> u32,
    set_real: unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> u32,
    set_integer: unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> u32,
    do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> u32,
    free: unsafe extern "C" fn(Component),
    guid: CString,
}

impl Fmi2Binary {
    fn of(subject: &Subject, model: &str) -> Self {
        let token = subject.model(model).token(Standard::Fmi2);
        Self::from(subject.binary.clone(), token)
    }

    fn from(binary: Arc<Binary>, guid: &str) -> Self {
        let f: &Fmi2Functions = binary.fmi2();
        Self {
            instantiate: f.fmi2Instantiate,
            setup: f.fmi2SetupExperiment,
            enter: f.fmi2EnterInitializationMode,
            exit: f.fmi2ExitInitializationMode,
            get_real: f.fmi2GetReal,
            get_integer: f.fmi2GetInteger,
            set_real: f.fmi2SetReal,
            set_integer: f.fmi2SetInteger,
            do_step: f.fmi2DoStep,
            free: f.fmi2FreeInstance,
            guid: CString::new(guid).unwrap(),
            _binary: binary,
        }
    }

    /// An instance ready to step. FMI 2.0 keeps the pointer to `callbacks`: they must outlive
    /// the instance.
    fn start(&self, callbacks: &fmi2CallbackFunctions, stop: f64) -> Component {
        unsafe {
            let c = (self.instantiate)(
                c"bench".as_ptr(),
                1,
                self.guid.as_ptr(),
                std::ptr::null(),
                callbacks,
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!((self.setup)(c, 0, 0.0, 0.0, 1, stop), 0);
            assert_eq!((self.enter)(c), 0);
            assert_eq!((self.exit)(c), 0);
            c
        }
    }
}

/// The FMI 3.0 functions a co-simulation master needs, from one loaded binary, and the
/// model's instantiation token.
struct Fmi3Binary {
    _binary: Arc<Binary>,
    instantiate: <fmi_cosim::abi::headers::fmi3::fmi3InstantiateCoSimulationTYPE as fmi_conformance::binary::FunctionType>::Pointer,
    enter: unsafe extern "C" fn(Component, bool, f64, f64, bool, f64) -> u32,
    exit: unsafe extern "C" fn(Component) -> u32,
    get_float64: unsafe extern "C" fn(Component, *const u32, usize, *mut f64, usize) -> u32,
    get_int32: unsafe extern "C" fn(Component, *const u32, usize, *mut i32, usize) -> u32,
    set_float64: unsafe extern "C" fn(Component, *const u32, usize, *const f64, usize) -> u32,
    set_int32: unsafe extern "C" fn(Component, *const u32, usize, *const i32, usize) -> u32,
    do_step: unsafe extern "C" fn(
        Component,
        f64,
        f64,
        bool,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut f64,
    ) -> u32,
    free: unsafe extern "C" fn(Component),
    token: CString,
}

impl Fmi3Binary {
    fn of(subject: &Subject, model: &str) -> Self {
        let binary = subject.binary.clone();
        let f: &Fmi3Functions = binary.fmi3();
        Self {
            instantiate: f.fmi3InstantiateCoSimulation,
            enter: f.fmi3EnterInitializationMode,
            exit: f.fmi3ExitInitializationMode,
            get_float64: f.fmi3GetFloat64,
            get_int32: f.fmi3GetInt32,
            set_float64: f.fmi3SetFloat64,
            set_int32: f.fmi3SetInt32,
            do_step: f.fmi3DoStep,
            free: f.fmi3FreeInstance,
            token: CString::new(subject.model(model).token(Standard::Fmi3)).unwrap(),
            _binary: binary.clone(),
        }
    }

    /// An instance ready to step. Logging is off, so the log callback may be NULL.
    fn start(&self, stop: f64) -> Component {
        unsafe {
            let c = (self.instantiate)(
                c"bench".as_ptr(),
                self.token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                None,
                None,
            );
            assert!(!c.is_null());
            assert_eq!((self.enter)(c, false, 0.0, 0.0, true, stop), 0);
            assert_eq!((self.exit)(c), 0);
            c
        }
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn callbacks() -> fmi2CallbackFunctions {
    // a function with the fixed arguments only, as the variadic callback's pointer
    let logger = unsafe {
        std::mem::transmute::<
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                fmi2Status,
                *const c_char,
                *const c_char,
            ),
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                fmi2Status,
                *const c_char,
                *const c_char,
                ...
            ),
        >(discard)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

// value references, from modelDescription/*.xml
const PLANT_THETA_OMEGA_F: [u32; 3] = [3, 4, 6];
const PLANT_SIGMA: u32 = 5;
const PLANT_U: u32 = 1;
const CONTROLLER_THETA_OMEGA: [u32; 2] = [1, 2];
const CONTROLLER_SIGMA: u32 = 3;
const CONTROLLER_U: u32 = 7;
const INSTANCES: usize = 1000;

/// The Gauss-Seidel loop through the FMI 2.0 C ABI; returns the final theta. Never inlined,
/// so that a profiler can single it out.
#[inline(never)]
fn fmi_loop(plant: &Fmi2Binary, controller: &Fmi2Binary, steps: usize) -> f64 {
    let callbacks = callbacks();
    let h = 1e-3;
    let stop = steps as f64 * h;
    let (p, c) = (
        plant.start(&callbacks, stop),
        controller.start(&callbacks, stop),
    );
    let mut measured = [0.0; 3];
    let mut sigma = 0;
    let mut u = 0.0;
    unsafe {
        for k in 0..steps {
            let t = k as f64 * h;
            (plant.get_real)(p, PLANT_THETA_OMEGA_F.as_ptr(), 3, measured.as_mut_ptr());
            (plant.get_integer)(p, &PLANT_SIGMA, 1, &mut sigma);
            (controller.set_real)(c, CONTROLLER_THETA_OMEGA.as_ptr(), 2, measured.as_ptr());
            (controller.set_integer)(c, &CONTROLLER_SIGMA, 1, &sigma);
            (controller.get_real)(c, &CONTROLLER_U, 1, &mut u);
            (plant.set_real)(p, &PLANT_U, 1, &u);
            (plant.do_step)(p, t, h, 1);
            (controller.do_step)(c, t, h, 1);
        }
        (plant.get_real)(p, PLANT_THETA_OMEGA_F.as_ptr(), 3, measured.as_mut_ptr());
        (plant.free)(p);
        (controller.free)(c);
    }
    measured[0]
}

/// The same loop through the FMI 3.0 C ABI, never inlined for the same reason.
#[inline(never)]
fn fmi3_loop(plant: &Fmi3Binary, controller: &Fmi3Binary, steps: usize) -> f64 {
    let h = 1e-3;
    let stop = steps as f64 * h;
    let (p, c) = (plant.start(stop), controller.start(stop));
    let mut measured = [0.0; 3];
    let mut sigma = 0;
    let mut u = 0.0;
    // neither FMU has Event Mode or returns early: the flags are written and never set
    let (mut event, mut terminate, mut early, mut reached) = (false, false, false, 0.0);
    unsafe {
        for k in 0..steps {
            let t = k as f64 * h;
            (plant.get_float64)(p, PLANT_THETA_OMEGA_F.as_ptr(), 3, measured.as_mut_ptr(), 3);
            (plant.get_int32)(p, &PLANT_SIGMA, 1, &mut sigma, 1);
            (controller.set_float64)(c, CONTROLLER_THETA_OMEGA.as_ptr(), 2, measured.as_ptr(), 2);
            (controller.set_int32)(c, &CONTROLLER_SIGMA, 1, &sigma, 1);
            (controller.get_float64)(c, &CONTROLLER_U, 1, &mut u, 1);
            (plant.set_float64)(p, &PLANT_U, 1, &u, 1);
            (plant.do_step)(
                p,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut reached,
            );
            (controller.do_step)(
                c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut reached,
            );
        }
        (plant.get_float64)(p, PLANT_THETA_OMEGA_F.as_ptr(), 3, measured.as_mut_ptr(), 3);
        (plant.free)(p);
        (controller.free)(c);
    }
    measured[0]
}

/// The same loop on the model glue directly: the arithmetic the FMUs must do, no FMI.
#[inline(never)]
fn direct_loop(steps: usize) -> f64 {
    use smc_fmu::models::smc_do_controller::{Integer as ControllerInteger, Real as C};
    use smc_fmu::models::switched_manipulator::{Integer as PlantInteger, Real as P};
    let mut plant = model_with_start_values::<SwitchedManipulator>();
    let mut controller = model_with_start_values::<SmcDoController>();
    let h = 1e-3;
    let mut ignore = |_: std::fmt::Arguments| {};
    // the FMUs' clock: the last communication point plus the step, as the FMI layer keeps it
    let mut clock = 0.0;
    for k in 0..steps {
        let t = k as f64 * h;
        plant.update_outputs(clock);
        *controller.real(C::Theta) = *plant.real(P::Theta);
        *controller.real(C::Omega) = *plant.real(P::Omega);
        *controller.integer(ControllerInteger::Sigma) = *plant.integer(PlantInteger::Sigma);
        controller.update_outputs(clock);
        *plant.real(P::U) = *controller.real(C::U);
        plant.do_step(t, h, &mut ignore).unwrap();
        controller.do_step(t, h, &mut ignore).unwrap();
        clock = t + h;
    }
    plant.update_outputs(clock);
    *plant.real(P::Theta)
}

/// The value references of `names` in a model description.
fn references(description: &fmi_description::Description, names: [&str; 3]) -> [u32; 3] {
    names.map(|name| {
        description
            .variable(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .value_reference
    })
}

/// One controller's `fmi2DoStep` alone, its inputs set before each call: ns per call.
/// `vrs` are the controller's theta, omega and u.
fn do_step_cost(
    binary: &Fmi2Binary,
    vrs: [u32; 3],
    resources: Option<&CString>,
    steps: usize,
) -> f64 {
    let callbacks = callbacks();
    let h = 1e-3;
    unsafe {
        let c = (binary.instantiate)(
            c"bench".as_ptr(),
            1,
            binary.guid.as_ptr(),
            resources.map_or(std::ptr::null(), |r| r.as_ptr()),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null(), "instantiation failed");
        assert_eq!((binary.setup)(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!((binary.enter)(c), 0);
        assert_eq!((binary.exit)(c), 0);
        let mut u = 0.0;
        let began = Instant::now();
        for k in 0..steps {
            let t = k as f64 * h;
            let measured = [0.9 * t.sin(), 0.8 * t.cos()];
            (binary.set_real)(c, vrs.as_ptr(), 2, measured.as_ptr());
            (binary.get_real)(c, &vrs[2], 1, &mut u);
            (binary.do_step)(c, t, h, 1);
        }
        let seconds = began.elapsed().as_secs_f64();
        (binary.free)(c);
        seconds / steps as f64 * 1e9
    }
}

/// Our controller against the PythonFMU peer (dist/peer/SmcDoControllerPeer.fmu, built by
/// scripts/bench.sh), both driven natively: set the measurements, get u, step. The peer's
/// binary embeds Python, so libpython (SMC_LIBPYTHON) is loaded globally first.
#[allow(non_snake_case)]
fn peer_doStep_comparison(
    subject: &Subject,
    ours: &Fmi2Binary,
    scratch: &Path,
) -> Result<String, String> {
    let archive = root().join("dist/peer/SmcDoControllerPeer.fmu");
    let libpython = std::env::var("SMC_LIBPYTHON").map_err(|_| "SMC_LIBPYTHON is not set")?;
    if !archive.is_file() {
        return Err(format!("{} is missing", archive.display()));
    }
    let _python = unsafe {
        libloading::os::unix::Library::open(
            Some(&libpython),
            libloading::os::unix::RTLD_NOW | libloading::os::unix::RTLD_GLOBAL,
        )
        .map_err(|e| format!("{libpython}: {e}"))?
    };
    let folder = scratch.join("peer");
    let file = std::fs::File::open(&archive).map_err(|e| e.to_string())?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| e.to_string())?;
    zip.extract(&folder).map_err(|e| e.to_string())?;
    let description =
        std::fs::read_to_string(folder.join("modelDescription.xml")).map_err(|e| e.to_string())?;
    let description = fmi_description::parse(&description)?;
    let binary = Binary::load(&folder.join("binaries/linux64/SmcDoControllerPeer.so"))?;
    let peer = Fmi2Binary::from(Arc::new(binary), &description.token);
    let location = format!("file://{}", folder.join("resources").display());
    let resources = CString::new(location).map_err(|e| e.to_string())?;
    let steps = STEPS;
    let names = ["theta", "omega", "u"];
    let our_vrs = references(&subject.model("SmcDoController").fmi2, names);
    let peer_vrs = references(&description, names);
    let mine = median(
        (0..5)
            .map(|_| do_step_cost(ours, our_vrs, None, steps))
            .collect(),
    );
    let theirs = median(
        (0..5)
            .map(|_| do_step_cost(&peer, peer_vrs, Some(&resources), steps))
            .collect(),
    );
    Ok(format!(
        "| controller alone, natively: set inputs, get u, doStep | ours {mine:.0} ns, PythonFMU peer {theirs:.0} ns per step, ratio {:.0} |",
        theirs / mine
    ))
}

fn median(mut samples: Vec<f64>) -> f64 {
    samples.sort_by(f64::total_cmp);
    samples[samples.len() / 2]
}

fn time<F: FnMut() -> f64>(runs: usize, mut f: F) -> (f64, f64) {
    let mut result = 0.0;
    let seconds = (0..runs)
        .map(|_| {
            let began = Instant::now();
            result = f();
            began.elapsed().as_secs_f64()
        })
        .collect();
    (median(seconds), result)
}

/// glibc's `struct mallinfo2`; the FMU binaries allocate through the same malloc.
#[repr(C)]
struct MallInfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

extern "C" {
    fn mallinfo2() -> MallInfo2;
}

fn heap_bytes_in_use() -> f64 {
    let info = unsafe { mallinfo2() };
    (info.uordblks + info.hblkhd) as f64
}

fn resident_bytes() -> f64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: f64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4096.0
}

/// The sections of this bench; `cargo bench --bench closed_loop -- ratio` runs only those
/// named, no name runs them all but `once`, which runs each loop once for an instruction
/// counter (benches/instructions.sh).
const SECTIONS: [&str; 7] = [
    "memory",
    "ratio",
    "scaling",
    "derivatives",
    "threads",
    "peer",
    "once",
];

fn main() {
    let chosen: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    if let Some(unknown) = chosen.iter().find(|c| !SECTIONS.contains(&c.as_str())) {
        panic!("unknown section {unknown:?}; the sections are {SECTIONS:?}");
    }
    let runs_section =
        |name: &str| (chosen.is_empty() && name != "once") || chosen.iter().any(|c| c == name);
    let scratch = std::env::temp_dir().join(format!("smc-fmu-bench-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    let subject = packaged();
    let plant = Fmi2Binary::of(&subject, "SwitchedManipulator");
    let controller = Fmi2Binary::of(&subject, "SmcDoController");
    let plant3 = Fmi3Binary::of(&subject, "SwitchedManipulator");
    let controller3 = Fmi3Binary::of(&subject, "SmcDoController");

    println!("| measurement | value |");
    println!("|---|---|");
    // first, while the heap holds nothing freed that new instances could reuse
    if runs_section("memory") {
        memory(&plant, &controller);
    }
    if runs_section("ratio") {
        ratio(&plant, &controller, &plant3, &controller3);
    }
    if runs_section("once") {
        let theta = direct_loop(STEPS);
        for (standard, theta_fmi) in [
            ("FMI 2.0", fmi_loop(&plant, &controller, STEPS)),
            ("FMI 3.0", fmi3_loop(&plant3, &controller3, STEPS)),
        ] {
            assert_eq!(
                theta_fmi.to_bits(),
                theta.to_bits(),
                "the loop through {standard} computes the direct loop's run"
            );
        }
        println!("| steps in one run of each loop | {STEPS} |");
        println!("| final theta, bit for bit the same in the three loops | {theta:?} rad |");
    }
    if runs_section("scaling") {
        scaling(&plant, &controller);
    }
    if runs_section("derivatives") {
        derivatives(&subject);
    }
    let plant = Arc::new(plant);
    let controller = Arc::new(controller);
    if runs_section("threads") {
        threads(&plant, &controller);
    }
    if runs_section("peer") {
        match peer_doStep_comparison(&subject, &controller, &scratch) {
            Ok(line) => println!("{line}"),
            Err(why) => {
                println!("| controller alone against the PythonFMU peer | not measured: {why} |")
            }
        }
    }

    std::fs::remove_dir_all(&scratch).ok();
}

const STEPS: usize = 20_000;
const RUNS: usize = 21;

/// Model Exchange: what one evaluation of the plant's derivatives costs a solver (set the
/// time and the states, get the derivatives), against one co-simulation step of the plant
/// (set u, get theta, step 1 ms), both through the FMI 2.0 C ABI, medians side by side.
fn derivatives(subject: &Subject) {
    let host = subject.host();
    let plant = subject.model("SwitchedManipulator");
    let calls = 200_000;
    let exchanged = host.instantiate_interface(
        fmi_conformance::Interface::ModelExchange,
        Standard::Fmi2,
        plant,
        "bench",
    );
    exchanged.initialize(0.0, None);
    assert_eq!(exchanged.update_discrete_states().0, 0);
    assert_eq!(exchanged.enter_continuous_time_mode(), 0);
    let mut derivatives = [0.0; 2];
    let samples = |f: &mut dyn FnMut() -> f64| median((0..RUNS).map(|_| f()).collect());
    let me = samples(&mut || {
        let began = Instant::now();
        for k in 0..calls {
            // inside the first mode: no event is due
            let t = 1.0 + k as f64 * 1e-6;
            exchanged.set_time(t);
            exchanged.set_continuous_states(&[0.1 * t, 0.2]);
            exchanged.get_array(
                fmi_conformance::host::Array::Derivatives,
                derivatives.as_mut_ptr(),
                2,
            );
        }
        began.elapsed().as_secs_f64() / calls as f64 * 1e9
    });
    assert!(derivatives.iter().all(|d| d.is_finite()));
    let stepped = host.instantiate(Standard::Fmi2, plant, "bench-cs");
    stepped.initialize(0.0, None);
    let cs = samples(&mut || {
        let began = Instant::now();
        for k in 0..STEPS {
            let t = k as f64 * 1e-3;
            stepped.set_real("u", 0.5);
            stepped.real("theta");
            stepped.step(t, 1e-3);
        }
        began.elapsed().as_secs_f64() / STEPS as f64 * 1e9
    });
    println!("| plant, Model Exchange: fmi2SetTime + fmi2SetContinuousStates + fmi2GetDerivatives | {me:.0} ns |");
    println!("| plant, co-simulation: fmi2SetReal u + fmi2GetReal theta + fmi2DoStep 1 ms (lumped, closed form) | {cs:.0} ns |");
    println!(
        "| one derivative evaluation / one co-simulation step | {:.2} |",
        me / cs
    );
}

fn memory(plant: &Fmi2Binary, controller: &Fmi2Binary) {
    let callbacks = callbacks();
    for (name, binary) in [
        ("SwitchedManipulator", plant),
        ("SmcDoController", controller),
    ] {
        let (before, heap_before) = (resident_bytes(), heap_bytes_in_use());
        let instances: Vec<Component> = (0..INSTANCES)
            .map(|_| binary.start(&callbacks, 20.0))
            .collect();
        let (after, heap_after) = (resident_bytes(), heap_bytes_in_use());
        println!(
            "| heap per {name} instance ({INSTANCES} instances, malloc in use) | {:.0} bytes |",
            (heap_after - heap_before) / INSTANCES as f64
        );
        println!(
            "| resident memory per {name} instance ({INSTANCES} instances) | {:.0} bytes |",
            (after - before) / INSTANCES as f64
        );
        for c in instances {
            unsafe { (binary.free)(c) };
        }
        let size = std::fs::metadata(root().join("dist").join(format!("{name}.fmu")))
            .unwrap()
            .len();
        println!("| {name}.fmu archive | {size} bytes |");
    }
}

/// FMI and direct runs interleaved, so that the machine's load drifts over all alike.
fn ratio(
    plant: &Fmi2Binary,
    controller: &Fmi2Binary,
    plant3: &Fmi3Binary,
    controller3: &Fmi3Binary,
) {
    let through: [(&str, &dyn Fn() -> f64); 2] = [
        ("FMI 2.0", &|| fmi_loop(plant, controller, STEPS)),
        ("FMI 3.0", &|| fmi3_loop(plant3, controller3, STEPS)),
    ];
    let (mut direct_runs, mut fmi_runs) = (Vec::new(), [Vec::new(), Vec::new()]);
    for _ in 0..RUNS {
        let (seconds, theta_direct) = time(1, || direct_loop(STEPS));
        direct_runs.push(seconds);
        for ((standard, run), runs) in through.iter().zip(&mut fmi_runs) {
            let (seconds, theta) = time(1, run);
            runs.push(seconds);
            assert_eq!(
                theta.to_bits(),
                theta_direct.to_bits(),
                "the loop through {standard} computes the direct loop's run"
            );
        }
    }
    let per_step = |seconds: f64| {
        format!(
            "{:.2} ms, {:.0} ns per step",
            seconds * 1e3,
            seconds / STEPS as f64 * 1e9
        )
    };
    for ((standard, _), runs) in through.iter().zip(&fmi_runs) {
        println!(
            "| paper scenario through the {standard} C ABI (20,000 steps) | {} |",
            per_step(median(runs.clone()))
        );
    }
    let direct = median(direct_runs.clone());
    println!(
        "| the same loop on the model glue directly | {} |",
        per_step(direct)
    );
    for ((standard, _), runs) in through.iter().zip(&fmi_runs) {
        let ratios = runs.iter().zip(&direct_runs).map(|(f, d)| f / d).collect();
        println!(
            "| ratio {standard} / direct (median of the {RUNS} interleaved pairs) | {:.2} |",
            median(ratios)
        );
    }
    // for benches/fmpy_master.py, which puts it against the Python master's time per step;
    // that master drives FMI 2.0
    let figures = format!(
        "{{\"fmi_ns_per_step\": {}, \"direct_ns_per_step\": {}}}\n",
        median(fmi_runs[0].clone()) / STEPS as f64 * 1e9,
        direct / STEPS as f64 * 1e9
    );
    std::fs::write(root().join("target/closed_loop.json"), figures).unwrap();
}

fn scaling(plant: &Fmi2Binary, controller: &Fmi2Binary) {
    for n in [1_000usize, 10_000, 100_000, 1_000_000, 10_000_000] {
        let repeat = if n >= 1_000_000 { 3 } else { RUNS };
        let (seconds, _) = time(repeat, || fmi_loop(plant, controller, n));
        println!(
            "| {n} steps through FMI | {:.4} s, {:.0} ns per step |",
            seconds,
            seconds / n as f64 * 1e9
        );
    }
}

fn threads(plant: &Arc<Fmi2Binary>, controller: &Arc<Fmi2Binary>) {
    for threads in [1usize, 2, 4, 8, 16] {
        let (seconds, _) = time(3, || {
            let handles: Vec<_> = (0..threads)
                .map(|_| {
                    let (p, c) = (plant.clone(), controller.clone());
                    std::thread::spawn(move || fmi_loop(&p, &c, STEPS))
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).sum()
        });
        println!(
            "| {threads} closed loops at once on threads (20,000 steps each) | {:.2} ms |",
            seconds * 1e3
        );
    }
}
