//! The paper's closed loop (20 s at h = 1 ms, with observer, periodic switching), native:
//! through the FMI 2.0 and the FMI 3.0 C ABI of the two binaries loaded from the archives in
//! dist/ and dist/fmi3/, and through the model glue called directly (the same arithmetic with
//! no FMI layer: the limit). Also how the cost grows with steps and with instances on
//! threads, and memory per instance.
//!
//! `cargo bench --bench closed_loop` (after `scripts/main.sh` or the packager); medians of
//! several runs, side by side in one run. With `SMC_BENCH_KEEP=1` the binaries extracted
//! from the archives stay in the temporary folder, for profilers.

// This benchmark plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use fmi_cosim::{model_with_start_values, Model};
use smc_fmu::models::{SmcDoController, SwitchedManipulator};
use std::ffi::{c_char, c_int, c_void, CString};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::time::Instant;

type Component = *mut c_void;

#[repr(C)]
struct Callbacks {
    logger: unsafe extern "C" fn(),
    allocate: *mut c_void,
    free: *mut c_void,
    step_finished: *mut c_void,
    environment: *mut c_void,
}

unsafe extern "C" fn discard(
    _: *mut c_void,
    _: *const c_char,
    _: c_int,
    _: *const c_char,
    _: *const c_char,
) {
}

/// Where one standard's archives keep what a master needs.
struct Packaging {
    folder: &'static str,
    platform: &'static str,
    token_attribute: &'static str,
}

const FMI2: Packaging = Packaging {
    folder: "dist",
    platform: "linux64",
    token_attribute: "guid",
};

const FMI3: Packaging = Packaging {
    folder: "dist/fmi3",
    platform: "x86_64-linux",
    token_attribute: "instantiationToken",
};

/// Extracts `<model>.so` for this platform from the model's archive, into a folder of its
/// own per platform: overwriting a binary that is already loaded would corrupt it. Returns
/// its path and the token from the archive's description.
fn unpack(model: &str, packaging: &Packaging, scratch: &Path) -> (PathBuf, CString) {
    let archive = root().join(packaging.folder).join(format!("{model}.fmu"));
    let file = std::fs::File::open(&archive)
        .unwrap_or_else(|e| panic!("{}: {e}; run the packager first", archive.display()));
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut entry = |name: &str| {
        let mut bytes = Vec::new();
        zip.by_name(name).unwrap().read_to_end(&mut bytes).unwrap();
        bytes
    };
    let description = String::from_utf8(entry("modelDescription.xml")).unwrap();
    let token = root_attribute(&description, packaging.token_attribute)
        .unwrap_or_else(|| panic!("{}: no {}", archive.display(), packaging.token_attribute));
    let binary = entry(&format!("binaries/{}/{model}.so", packaging.platform));
    let folder = scratch.join(packaging.platform);
    std::fs::create_dir_all(&folder).unwrap();
    let path = folder.join(format!("{model}.so"));
    std::fs::write(&path, binary).unwrap();
    (path, CString::new(token).unwrap())
}

/// An attribute of a model description's root element: the GUID or instantiation token.
fn root_attribute(description: &str, name: &str) -> Option<String> {
    let doc = roxmltree::Document::parse(description).ok()?;
    doc.root_element().attribute(name).map(str::to_owned)
}

/// # Safety
/// `T` is the type of the C function `name`.
unsafe fn symbol<T: Copy>(library: &libloading::Library, name: &[u8]) -> T {
    *unsafe { library.get::<T>(name) }
        .unwrap_or_else(|e| panic!("{}: {e}", String::from_utf8_lossy(name)))
}

/// The FMI 2.0 functions a co-simulation master needs, from one loaded binary.
struct Fmi2Binary {
    _library: libloading::Library,
    instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const Callbacks,
        c_int,
        c_int,
    ) -> Component,
    setup: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int,
    enter: unsafe extern "C" fn(Component) -> c_int,
    exit: unsafe extern "C" fn(Component) -> c_int,
    get_real: unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> c_int,
    get_integer: unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> c_int,
    set_real: unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> c_int,
    set_integer: unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> c_int,
    do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int,
    free: unsafe extern "C" fn(Component),
    guid: CString,
}

impl Fmi2Binary {
    fn load(model: &str, scratch: &Path) -> Self {
        let (path, guid) = unpack(model, &FMI2, scratch);
        Self::open(&path, guid)
    }

    fn open(path: &Path, guid: CString) -> Self {
        unsafe {
            let library = libloading::Library::new(path).unwrap();
            Self {
                instantiate: symbol(&library, b"fmi2Instantiate"),
                setup: symbol(&library, b"fmi2SetupExperiment"),
                enter: symbol(&library, b"fmi2EnterInitializationMode"),
                exit: symbol(&library, b"fmi2ExitInitializationMode"),
                get_real: symbol(&library, b"fmi2GetReal"),
                get_integer: symbol(&library, b"fmi2GetInteger"),
                set_real: symbol(&library, b"fmi2SetReal"),
                set_integer: symbol(&library, b"fmi2SetInteger"),
                do_step: symbol(&library, b"fmi2DoStep"),
                free: symbol(&library, b"fmi2FreeInstance"),
                guid,
                _library: library,
            }
        }
    }

    /// An instance ready to step. FMI 2.0 keeps the pointer to `callbacks`: they must outlive
    /// the instance.
    fn start(&self, callbacks: &Callbacks, stop: f64) -> Component {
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

type Fmi3LogMessage = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

/// The FMI 3.0 functions a co-simulation master needs, from one loaded binary.
struct Fmi3Binary {
    _library: libloading::Library,
    instantiate: unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        bool,
        bool,
        bool,
        bool,
        *const u32,
        usize,
        *mut c_void,
        Option<Fmi3LogMessage>,
        *mut c_void,
    ) -> Component,
    enter: unsafe extern "C" fn(Component, bool, f64, f64, bool, f64) -> c_int,
    exit: unsafe extern "C" fn(Component) -> c_int,
    get_float64: unsafe extern "C" fn(Component, *const u32, usize, *mut f64, usize) -> c_int,
    get_int32: unsafe extern "C" fn(Component, *const u32, usize, *mut i32, usize) -> c_int,
    set_float64: unsafe extern "C" fn(Component, *const u32, usize, *const f64, usize) -> c_int,
    set_int32: unsafe extern "C" fn(Component, *const u32, usize, *const i32, usize) -> c_int,
    do_step: unsafe extern "C" fn(
        Component,
        f64,
        f64,
        bool,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut f64,
    ) -> c_int,
    free: unsafe extern "C" fn(Component),
    token: CString,
}

impl Fmi3Binary {
    fn load(model: &str, scratch: &Path) -> Self {
        let (path, token) = unpack(model, &FMI3, scratch);
        unsafe {
            let library = libloading::Library::new(path).unwrap();
            Self {
                instantiate: symbol(&library, b"fmi3InstantiateCoSimulation"),
                enter: symbol(&library, b"fmi3EnterInitializationMode"),
                exit: symbol(&library, b"fmi3ExitInitializationMode"),
                get_float64: symbol(&library, b"fmi3GetFloat64"),
                get_int32: symbol(&library, b"fmi3GetInt32"),
                set_float64: symbol(&library, b"fmi3SetFloat64"),
                set_int32: symbol(&library, b"fmi3SetInt32"),
                do_step: symbol(&library, b"fmi3DoStep"),
                free: symbol(&library, b"fmi3FreeInstance"),
                token,
                _library: library,
            }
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
                std::ptr::null_mut(),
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

fn callbacks() -> Callbacks {
    Callbacks {
        logger: unsafe {
            std::mem::transmute::<*const (), unsafe extern "C" fn()>(discard as *const ())
        },
        allocate: std::ptr::null_mut(),
        free: std::ptr::null_mut(),
        step_finished: std::ptr::null_mut(),
        environment: std::ptr::null_mut(),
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
fn references(description: &str, names: [&str; 3]) -> [u32; 3] {
    let doc = roxmltree::Document::parse(description).unwrap();
    names.map(|name| {
        doc.descendants()
            .find(|n| n.has_tag_name("ScalarVariable") && n.attribute("name") == Some(name))
            .and_then(|n| n.attribute("valueReference"))
            .and_then(|vr| vr.parse().ok())
            .unwrap_or_else(|| panic!("no variable {name}"))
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
fn peer_doStep_comparison(ours: &Fmi2Binary, scratch: &Path) -> Result<String, String> {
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
    let guid = root_attribute(&description, "guid").ok_or("no guid in the peer's description")?;
    let peer = Fmi2Binary::open(
        &folder.join("binaries/linux64/SmcDoControllerPeer.so"),
        CString::new(guid).map_err(|e| e.to_string())?,
    );
    let location = format!("file://{}", folder.join("resources").display());
    let resources = CString::new(location).map_err(|e| e.to_string())?;
    let steps = STEPS;
    let names = ["theta", "omega", "u"];
    let our_description =
        std::fs::read_to_string(root().join("modelDescription/SmcDoController.xml")).unwrap();
    let (our_vrs, peer_vrs) = (
        references(&our_description, names),
        references(&description, names),
    );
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
const SECTIONS: [&str; 6] = ["memory", "ratio", "scaling", "threads", "peer", "once"];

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
    let plant = Fmi2Binary::load("SwitchedManipulator", &scratch);
    let controller = Fmi2Binary::load("SmcDoController", &scratch);
    let plant3 = Fmi3Binary::load("SwitchedManipulator", &scratch);
    let controller3 = Fmi3Binary::load("SmcDoController", &scratch);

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
    let plant = std::sync::Arc::new(plant);
    let controller = std::sync::Arc::new(controller);
    if runs_section("threads") {
        threads(&plant, &controller);
    }
    if runs_section("peer") {
        match peer_doStep_comparison(&controller, &scratch) {
            Ok(line) => println!("{line}"),
            Err(why) => {
                println!("| controller alone against the PythonFMU peer | not measured: {why} |")
            }
        }
    }

    // SMC_BENCH_KEEP keeps the extracted binaries, so that a profiler can resolve symbols
    if std::env::var_os("SMC_BENCH_KEEP").is_none() {
        std::fs::remove_dir_all(&scratch).ok();
    }
}

const STEPS: usize = 20_000;
const RUNS: usize = 21;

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

fn threads(plant: &std::sync::Arc<Fmi2Binary>, controller: &std::sync::Arc<Fmi2Binary>) {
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
