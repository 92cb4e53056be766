/* A plain C host: loads an FMU binary with dlopen and runs N whole lifecycles
 * (instantiate, set-up, initialization, steps, FMU state get/serialize/deserialize/set,
 * terminate, free), for leak checking under valgrind.
 * Usage: lifecycle_cycles LIBRARY GUID INPUT_VR CYCLES */
#include <dlfcn.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*Logger)(void *, const char *, int, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *allocate_memory;
    void *free_memory;
    void *step_finished;
    void *environment;
} Callbacks;

static unsigned long lines;

static void count_lines(void *environment, const char *instance, int status, const char *category,
                        const char *message, ...) {
    (void)environment; (void)instance; (void)status; (void)category; (void)message;
    lines++;
}

#define LOAD(name, result, arguments)                                  \
    result(*name) arguments = (result(*) arguments)dlsym(library, #name); \
    if (!name) return fail(#name)

static int fail(const char *what) {
    fprintf(stderr, "lifecycle_cycles: %s\n", what);
    return 2;
}

int main(int argc, char **argv) {
    if (argc != 5) return fail("usage: LIBRARY GUID INPUT_VR CYCLES");
    void *library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!library) return fail(dlerror());
    unsigned int input = (unsigned int)atoi(argv[3]);
    long cycles = atol(argv[4]);
    LOAD(fmi2Instantiate, void *, (const char *, int, const char *, const char *, const Callbacks *, int, int));
    LOAD(fmi2SetupExperiment, int, (void *, int, double, double, int, double));
    LOAD(fmi2EnterInitializationMode, int, (void *));
    LOAD(fmi2ExitInitializationMode, int, (void *));
    LOAD(fmi2SetReal, int, (void *, const unsigned int *, size_t, const double *));
    LOAD(fmi2GetReal, int, (void *, const unsigned int *, size_t, double *));
    LOAD(fmi2DoStep, int, (void *, double, double, int));
    LOAD(fmi2GetFMUstate, int, (void *, void **));
    LOAD(fmi2SetFMUstate, int, (void *, void *));
    LOAD(fmi2FreeFMUstate, int, (void *, void **));
    LOAD(fmi2SerializedFMUstateSize, int, (void *, void *, size_t *));
    LOAD(fmi2SerializeFMUstate, int, (void *, void *, unsigned char *, size_t));
    LOAD(fmi2DeSerializeFMUstate, int, (void *, const unsigned char *, size_t, void **));
    LOAD(fmi2Terminate, int, (void *));
    LOAD(fmi2FreeInstance, void, (void *));
    Callbacks callbacks = {count_lines, NULL, NULL, NULL, NULL};
    double value = 0.5;
    for (long cycle = 0; cycle < cycles; cycle++) {
        void *c = fmi2Instantiate("cycle", 1, argv[2], "file:///tmp/resources", &callbacks, 0, cycle % 2);
        if (!c) return fail("fmi2Instantiate");
        int status = fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0);
        status |= fmi2EnterInitializationMode(c) | fmi2ExitInitializationMode(c);
        status |= fmi2SetReal(c, &input, 1, &value);
        for (int k = 0; k < 5; k++) status |= fmi2DoStep(c, k * 1e-3, 1e-3, 1);
        void *state = NULL, *restored = NULL;
        size_t size = 0;
        status |= fmi2GetFMUstate(c, &state) | fmi2SerializedFMUstateSize(c, state, &size);
        unsigned char *bytes = malloc(size);
        status |= fmi2SerializeFMUstate(c, state, bytes, size);
        status |= fmi2DeSerializeFMUstate(c, bytes, size, &restored) | fmi2SetFMUstate(c, restored);
        free(bytes);
        /* refused calls allocate log messages: they must be freed too */
        double out;
        unsigned int unknown = 4096;
        if (fmi2GetReal(c, &unknown, 1, &out) != 3) return fail("unknown value reference accepted");
        status |= fmi2FreeFMUstate(c, &state) | fmi2FreeFMUstate(c, &restored) | fmi2Terminate(c);
        fmi2FreeInstance(c);
        if (status != 0) return fail("a call failed");
    }
    dlclose(library);
    printf("%ld cycles, %lu log lines\n", cycles, lines);
    return 0;
}
