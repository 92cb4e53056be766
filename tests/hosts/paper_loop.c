/* A plain C host for the paper's closed loop: loads the plant and the controller binaries,
 * couples them Gauss-Seidel at every communication point t_k = k h (plant outputs, controller
 * inputs, controller u, plant u, then a step of both) from 0 to 20 s at h = 1 ms, through the
 * FMI 2.0 or the FMI 3.0 entry points, and prints theta and u at each of the 20,001 points in
 * C's hexadecimal notation (%a), so that two builds of the same source on two platforms can be
 * compared bit for bit.
 *
 * It knows no model facts: the libraries, GUIDs (FMI 3.0: instantiation tokens) and value
 * references all come from the command line (the test reads them from the archives' model
 * descriptions).
 *
 * Usage: paper_loop fmi2|fmi3 PLANT_LIBRARY PLANT_GUID CONTROLLER_LIBRARY CONTROLLER_GUID
 *                   PLANT_THETA PLANT_OMEGA PLANT_SIGMA PLANT_U
 *                   CONTROLLER_THETA CONTROLLER_OMEGA CONTROLLER_SIGMA CONTROLLER_U
 *
 * Builds with gcc on Linux (dlopen) and with x86_64-w64-mingw32-gcc for Windows
 * (LoadLibraryW), where it also runs under wine. */
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#define WIN32_LEAN_AND_MEAN
#include <windows.h>
typedef HMODULE Library;
#else
#include <dlfcn.h>
typedef void *Library;
#endif

/* The FMI 2.0 types this host touches, spelled out so that it needs no FMI headers. */
typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef int fmi2Status;
enum { fmi2OK = 0 };
enum { fmi2CoSimulation = 1 };
enum { fmi2False = 0, fmi2True = 1 };

typedef void (*fmi2CallbackLogger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocate_memory)(size_t, size_t);
    void (*free_memory)(void *);
    void (*step_finished)(void *, fmi2Status);
    void *environment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*ComponentCall)(fmi2Component);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
typedef fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *);
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);

/* The FMI 3.0 types, likewise; fmi3Int32 is int32_t, fmi3Boolean is bool. */
typedef void *fmi3Instance;
typedef uint32_t fmi3ValueReference;
typedef void (*fmi3LogMessageCallback)(void *, int, const char *, const char *);
typedef fmi3Instance (*Instantiate3)(const char *, const char *, const char *, bool, bool, bool, bool,
                                     const fmi3ValueReference *, size_t, void *, fmi3LogMessageCallback, void *);
typedef int (*EnterInitializationMode3)(fmi3Instance, bool, double, double, bool, double);
typedef int (*GetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, double *, size_t);
typedef int (*SetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, const double *, size_t);
typedef int (*GetInt32)(fmi3Instance, const fmi3ValueReference *, size_t, int32_t *, size_t);
typedef int (*SetInt32)(fmi3Instance, const fmi3ValueReference *, size_t, const int32_t *, size_t);
typedef int (*DoStep3)(fmi3Instance, double, double, bool, bool *, bool *, bool *, double *);

typedef struct {
    const char *name;
    Library library;
    Instantiate instantiate;
    SetupExperiment setup_experiment;
    ComponentCall enter_initialization_mode;
    ComponentCall exit_initialization_mode;
    ComponentCall terminate;
    GetReal get_real;
    SetReal set_real;
    GetInteger get_integer;
    SetInteger set_integer;
    DoStep do_step;
    FreeInstance free_instance;
    Instantiate3 instantiate3;
    EnterInitializationMode3 enter_initialization_mode3;
    GetFloat64 get_float64;
    SetFloat64 set_float64;
    GetInt32 get_int32;
    SetInt32 set_int32;
    DoStep3 do_step3;
    bool fmi3;
    fmi2Component component;
} Slave;

static void die(const char *what, const char *detail) {
    fprintf(stderr, "paper_loop: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    exit(2);
}

/* The FMUs hand over the finished message as the format, with every '%' doubled and no
 * arguments, so vfprintf prints it exactly as they wrote it. */
static void log_line(void *environment, const char *instance, fmi2Status status, const char *category,
                     const char *message, ...) {
    (void)environment;
    va_list arguments;
    va_start(arguments, message);
    fprintf(stderr, "[%s] status %d, %s: ", instance ? instance : "?", status, category ? category : "");
    vfprintf(stderr, message ? message : "", arguments);
    fputc('\n', stderr);
    va_end(arguments);
}

static void log_message(void *environment, int status, const char *category, const char *message) {
    fprintf(stderr, "[%s] status %d, %s: %s\n", environment ? (const char *)environment : "?", status,
            category ? category : "", message ? message : "");
}

#ifdef _WIN32
static Library open_library(const char *path) {
    /* argv arrives in the ANSI code page; the wide call then takes any path that can
     * be spelled there, and is the one importers use */
    int length = MultiByteToWideChar(CP_ACP, 0, path, -1, NULL, 0);
    if (length <= 0) die("not a path in the ANSI code page", path);
    wchar_t *wide = malloc(sizeof(wchar_t) * (size_t)length);
    if (!wide) die("out of memory", NULL);
    MultiByteToWideChar(CP_ACP, 0, path, -1, wide, length);
    Library library = LoadLibraryW(wide);
    free(wide);
    if (!library) {
        char code[32];
        snprintf(code, sizeof code, "error %lu", (unsigned long)GetLastError());
        fprintf(stderr, "paper_loop: cannot load %s\n", path);
        die("LoadLibraryW failed", code);
    }
    return library;
}

static void *symbol(Library library, const char *name) {
    /* GetProcAddress hands back a function pointer as FARPROC; its bits are the address */
    FARPROC function = GetProcAddress(library, name);
    void *address = NULL;
    memcpy(&address, &function, sizeof address);
    return address;
}

static void close_library(Library library) { FreeLibrary(library); }
#else
static Library open_library(const char *path) {
    Library library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!library) die("dlopen failed", dlerror());
    return library;
}

static void *symbol(Library library, const char *name) { return dlsym(library, name); }

static void close_library(Library library) { dlclose(library); }
#endif

static void *load(Slave *slave, const char *name) {
    void *function = symbol(slave->library, name);
    if (!function) {
        fprintf(stderr, "paper_loop: %s: ", slave->name);
        die("missing export", name);
    }
    return function;
}

static void open_slave(Slave *slave, const char *name, const char *path, bool fmi3) {
    slave->name = name;
    slave->fmi3 = fmi3;
    slave->library = open_library(path);
    /* ISO C has no conversion from void * to a function pointer; POSIX and Win32 both
     * guarantee that the bits are the function's address, so memcpy moves them */
#define BIND(field, function)                                    \
    do {                                                         \
        void *address = load(slave, function);                   \
        memcpy(&slave->field, &address, sizeof slave->field);    \
    } while (0)
    if (fmi3) {
        BIND(instantiate3, "fmi3InstantiateCoSimulation");
        BIND(enter_initialization_mode3, "fmi3EnterInitializationMode");
        BIND(exit_initialization_mode, "fmi3ExitInitializationMode");
        BIND(terminate, "fmi3Terminate");
        BIND(get_float64, "fmi3GetFloat64");
        BIND(set_float64, "fmi3SetFloat64");
        BIND(get_int32, "fmi3GetInt32");
        BIND(set_int32, "fmi3SetInt32");
        BIND(do_step3, "fmi3DoStep");
        BIND(free_instance, "fmi3FreeInstance");
    } else {
        BIND(instantiate, "fmi2Instantiate");
        BIND(setup_experiment, "fmi2SetupExperiment");
        BIND(enter_initialization_mode, "fmi2EnterInitializationMode");
        BIND(exit_initialization_mode, "fmi2ExitInitializationMode");
        BIND(terminate, "fmi2Terminate");
        BIND(get_real, "fmi2GetReal");
        BIND(set_real, "fmi2SetReal");
        BIND(get_integer, "fmi2GetInteger");
        BIND(set_integer, "fmi2SetInteger");
        BIND(do_step, "fmi2DoStep");
        BIND(free_instance, "fmi2FreeInstance");
    }
#undef BIND
}

/* Every call the loop makes must return fmi2OK: a warning, too, means the two platforms
 * did not run the same scenario. */
static void check(const Slave *slave, const char *function, fmi2Status status, double time) {
    if (status != fmi2OK) {
        fprintf(stderr, "paper_loop: %s: %s returned status %d at t = %.17g\n", slave->name, function, status,
                time);
        exit(3);
    }
}

/* The calls of the loop in either standard; each returns the call's status. */
static int get_reals(const Slave *s, const fmi2ValueReference *vr, size_t n, double *values) {
    return s->fmi3 ? s->get_float64(s->component, vr, n, values, n) : s->get_real(s->component, vr, n, values);
}

static int set_reals(const Slave *s, const fmi2ValueReference *vr, size_t n, const double *values) {
    return s->fmi3 ? s->set_float64(s->component, vr, n, values, n) : s->set_real(s->component, vr, n, values);
}

static int get_integer(const Slave *s, fmi2ValueReference vr, int32_t *value) {
    return s->fmi3 ? s->get_int32(s->component, &vr, 1, value, 1) : s->get_integer(s->component, &vr, 1, value);
}

static int set_integer(const Slave *s, fmi2ValueReference vr, const int32_t *value) {
    return s->fmi3 ? s->set_int32(s->component, &vr, 1, value, 1) : s->set_integer(s->component, &vr, 1, value);
}

static int do_step(const Slave *s, double t, double h) {
    if (!s->fmi3) return s->do_step(s->component, t, h, fmi2True);
    bool event = false, terminate = false, early = false;
    double reached = t;
    return s->do_step3(s->component, t, h, true, &event, &terminate, &early, &reached);
}

static void instantiate(Slave *s, const char *token, const fmi2CallbackFunctions *callbacks) {
    if (s->fmi3)
        s->component = s->instantiate3(s->name, token, NULL, false, false, false, false, NULL, 0, (void *)s->name,
                                       log_message, NULL);
    else
        s->component = s->instantiate(s->name, fmi2CoSimulation, token, "", callbacks, fmi2False, fmi2False);
    if (!s->component) die("instantiation failed", s->name);
}

static fmi2ValueReference reference(const char *text) {
    char *end = NULL;
    unsigned long value = strtoul(text, &end, 10);
    if (!*text || *end || value > 0xFFFFFFFFul) die("not a value reference", text);
    return (fmi2ValueReference)value;
}

int main(int argc, char **argv) {
    if (argc != 14 || (strcmp(argv[1], "fmi2") != 0 && strcmp(argv[1], "fmi3") != 0))
        die("usage", "fmi2|fmi3 PLANT_LIBRARY PLANT_GUID CONTROLLER_LIBRARY CONTROLLER_GUID PLANT_THETA "
                     "PLANT_OMEGA PLANT_SIGMA PLANT_U CONTROLLER_THETA CONTROLLER_OMEGA CONTROLLER_SIGMA "
                     "CONTROLLER_U");
    const bool fmi3 = strcmp(argv[1], "fmi3") == 0;
    char **arguments = argv + 1;
    const double start = 0.0, stop = 20.0, h = 1e-3;
    const long steps = 20000;
    /* plant: theta, omega (Real) then sigma (Integer), u (Real input); controller likewise */
    const fmi2ValueReference plant_measured[2] = {reference(arguments[5]), reference(arguments[6])};
    const fmi2ValueReference plant_sigma = reference(arguments[7]), plant_u = reference(arguments[8]);
    const fmi2ValueReference controller_measured[2] = {reference(arguments[9]), reference(arguments[10])};
    const fmi2ValueReference controller_sigma = reference(arguments[11]), controller_u = reference(arguments[12]);

    Slave plant, controller;
    memset(&plant, 0, sizeof plant);
    memset(&controller, 0, sizeof controller);
    open_slave(&plant, "plant", arguments[1], fmi3);
    open_slave(&controller, "controller", arguments[3], fmi3);

    /* no memory callbacks: the archives declare canNotUseMemoryManagementFunctions; no
     * resource location: they ship no resources */
    const fmi2CallbackFunctions callbacks = {log_line, NULL, NULL, NULL, NULL};
    instantiate(&plant, arguments[2], &callbacks);
    instantiate(&controller, arguments[4], &callbacks);

    Slave *both[2] = {&plant, &controller};
    for (int i = 0; i < 2; i++) {
        Slave *s = both[i];
        if (fmi3) {
            check(s, "fmi3EnterInitializationMode",
                  s->enter_initialization_mode3(s->component, false, 0.0, start, true, stop), start);
        } else {
            check(s, "fmi2SetupExperiment",
                  s->setup_experiment(s->component, fmi2False, 0.0, start, fmi2True, stop), start);
            check(s, "fmi2EnterInitializationMode", s->enter_initialization_mode(s->component), start);
        }
        check(s, "ExitInitializationMode", s->exit_initialization_mode(s->component), start);
    }

    double measured[2];
    int32_t sigma;
    double u;
    for (long k = 0; k <= steps; k++) {
        /* t_k as k h, not a running sum: no rounding piles up, and the instants are the Python master's */
        const double t = start + (double)k * h;
        check(&plant, "get the plant's reals", get_reals(&plant, plant_measured, 2, measured), t);
        check(&plant, "get the plant's sigma", get_integer(&plant, plant_sigma, &sigma), t);
        check(&controller, "set the controller's reals", set_reals(&controller, controller_measured, 2, measured), t);
        check(&controller, "set the controller's sigma", set_integer(&controller, controller_sigma, &sigma), t);
        check(&controller, "get the controller's u", get_reals(&controller, &controller_u, 1, &u), t);
        printf("%a %a\n", measured[0], u);
        if (k == steps) break; /* the last point is read, not stepped from */
        check(&plant, "set the plant's u", set_reals(&plant, &plant_u, 1, &u), t);
        check(&controller, "DoStep", do_step(&controller, t, h), t);
        check(&plant, "DoStep", do_step(&plant, t, h), t);
    }

    for (int i = 0; i < 2; i++) {
        check(both[i], "Terminate", both[i]->terminate(both[i]->component), stop);
        both[i]->free_instance(both[i]->component);
    }
    close_library(controller.library);
    close_library(plant.library);
    if (fflush(stdout) != 0 || ferror(stdout)) die("cannot write the output", NULL);
    return 0;
}
