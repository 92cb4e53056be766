/* A plain C host of FMI 3.0: loads an FMU binary with dlopen and runs N whole lifecycles
 * (instantiate, initialization with the experiment, steps, FMU state
 * get/serialize/deserialize/set, a refused call, terminate, free), for leak checking under
 * valgrind. The FMI 2.0 host beside it does the same through fmi2*.
 * Usage: lifecycle_cycles_fmi3 LIBRARY TOKEN INPUT_VR CYCLES */
#include <dlfcn.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*LogMessage)(void *, int, const char *, const char *);

static unsigned long lines;

static void count_lines(void *environment, int status, const char *category, const char *message) {
    (void)environment; (void)status; (void)category; (void)message;
    lines++;
}

#define LOAD(name, result, arguments)                                  \
    result(*name) arguments = (result(*) arguments)dlsym(library, #name); \
    if (!name) return fail(#name)

static int fail(const char *what) {
    fprintf(stderr, "lifecycle_cycles_fmi3: %s\n", what);
    return 2;
}

int main(int argc, char **argv) {
    if (argc != 5) return fail("usage: LIBRARY TOKEN INPUT_VR CYCLES");
    void *library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!library) return fail(dlerror());
    uint32_t input = (uint32_t)atoi(argv[3]);
    long cycles = atol(argv[4]);
    LOAD(fmi3InstantiateCoSimulation, void *,
         (const char *, const char *, const char *, bool, bool, bool, bool, const uint32_t *, size_t,
          void *, LogMessage, void *));
    LOAD(fmi3EnterInitializationMode, int, (void *, bool, double, double, bool, double));
    LOAD(fmi3ExitInitializationMode, int, (void *));
    LOAD(fmi3SetFloat64, int, (void *, const uint32_t *, size_t, const double *, size_t));
    LOAD(fmi3GetFloat64, int, (void *, const uint32_t *, size_t, double *, size_t));
    LOAD(fmi3DoStep, int, (void *, double, double, bool, bool *, bool *, bool *, double *));
    LOAD(fmi3GetFMUState, int, (void *, void **));
    LOAD(fmi3SetFMUState, int, (void *, void *));
    LOAD(fmi3FreeFMUState, int, (void *, void **));
    LOAD(fmi3SerializedFMUStateSize, int, (void *, void *, size_t *));
    LOAD(fmi3SerializeFMUState, int, (void *, void *, unsigned char *, size_t));
    LOAD(fmi3DeserializeFMUState, int, (void *, const unsigned char *, size_t, void **));
    LOAD(fmi3Terminate, int, (void *));
    LOAD(fmi3FreeInstance, void, (void *));
    double value = 0.5;
    for (long cycle = 0; cycle < cycles; cycle++) {
        void *c = fmi3InstantiateCoSimulation("cycle", argv[2], "/tmp/resources/", false, cycle % 2,
                                              false, false, NULL, 0, NULL, count_lines, NULL);
        if (!c) return fail("fmi3InstantiateCoSimulation");
        int status = fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, 1.0);
        status |= fmi3ExitInitializationMode(c);
        status |= fmi3SetFloat64(c, &input, 1, &value, 1);
        bool event, terminate, early;
        double last;
        for (int k = 0; k < 5; k++)
            status |= fmi3DoStep(c, k * 1e-3, 1e-3, true, &event, &terminate, &early, &last);
        void *state = NULL, *restored = NULL;
        size_t size = 0;
        status |= fmi3GetFMUState(c, &state) | fmi3SerializedFMUStateSize(c, state, &size);
        unsigned char *bytes = malloc(size);
        status |= fmi3SerializeFMUState(c, state, bytes, size);
        status |= fmi3DeserializeFMUState(c, bytes, size, &restored) | fmi3SetFMUState(c, restored);
        free(bytes);
        /* refused calls allocate log messages: they must be freed too */
        double out;
        uint32_t unknown = 4096;
        if (fmi3GetFloat64(c, &unknown, 1, &out, 1) != 3) return fail("unknown value reference accepted");
        status |= fmi3FreeFMUState(c, &state) | fmi3FreeFMUState(c, &restored) | fmi3Terminate(c);
        fmi3FreeInstance(c);
        if (status != 0) return fail("a call failed");
    }
    dlclose(library);
    printf("%ld cycles, %lu log lines\n", cycles, lines);
    return 0;
}
