/* C-ABI harness for the gearbox FMU's shared library: dlopens it like an importer and runs
 * its life cycle through the FMI 2.0 functions only.
 *
 *   harness LIB.so GUID cycles N     N x (instantiate, setup, init, 20 steps, outputs, get
 *                                    state, step, set state, serialise, deserialise, set,
 *                                    free states, refused calls, reset, init, step,
 *                                    terminate, free) - for valgrind memcheck
 *   harness LIB.so GUID soak SECONDS simulated SECONDS in 1 ms communication steps: every
 *                                    output finite, max |mesh force|, wall time, RSS
 *
 * Exit status 0 when every call returned the expected status and every output was finite.
 * Build: gcc -O1 -g -o harness harness.c -ldl (tests/valgrind/run.sh, scripts/soak.sh). */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Boolean;
typedef int fmi2Status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal */
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static int log_lines = 0;
static int quiet = 0;

static void logger(void *env, const char *name, fmi2Status st, const char *cat, const char *msg, ...) {
    char buf[2048];
    va_list ap;
    (void)env;
    va_start(ap, msg);
    vsnprintf(buf, sizeof buf, msg, ap);
    va_end(ap);
    log_lines++;
    if (!quiet) printf("  log [%s] %d %s: %s\n", name, st, cat, buf);
}

#define FN(ret, name, args) typedef ret(*name##_t) args; static name##_t name;
FN(fmi2Component, fmi2Instantiate, (const char *, int, const char *, const char *, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean))
FN(void, fmi2FreeInstance, (fmi2Component))
FN(fmi2Status, fmi2SetupExperiment, (fmi2Component, fmi2Boolean, double, double, fmi2Boolean, double))
FN(fmi2Status, fmi2EnterInitializationMode, (fmi2Component))
FN(fmi2Status, fmi2ExitInitializationMode, (fmi2Component))
FN(fmi2Status, fmi2Terminate, (fmi2Component))
FN(fmi2Status, fmi2Reset, (fmi2Component))
FN(fmi2Status, fmi2GetReal, (fmi2Component, const fmi2ValueReference *, size_t, double *))
FN(fmi2Status, fmi2SetReal, (fmi2Component, const fmi2ValueReference *, size_t, const double *))
FN(fmi2Status, fmi2GetString, (fmi2Component, const fmi2ValueReference *, size_t, const char **))
FN(fmi2Status, fmi2SetString, (fmi2Component, const fmi2ValueReference *, size_t, const char *const *))
FN(fmi2Status, fmi2DoStep, (fmi2Component, double, double, fmi2Boolean))
FN(fmi2Status, fmi2GetFMUstate, (fmi2Component, fmi2FMUstate *))
FN(fmi2Status, fmi2SetFMUstate, (fmi2Component, fmi2FMUstate))
FN(fmi2Status, fmi2FreeFMUstate, (fmi2Component, fmi2FMUstate *))
FN(fmi2Status, fmi2SerializedFMUstateSize, (fmi2Component, fmi2FMUstate, size_t *))
FN(fmi2Status, fmi2SerializeFMUstate, (fmi2Component, fmi2FMUstate, char *, size_t))
FN(fmi2Status, fmi2DeSerializeFMUstate, (fmi2Component, const char *, size_t, fmi2FMUstate *))
FN(const char *, fmi2GetVersion, (void))

static int failures = 0;
#define EXPECT(call, want)                                                                 \
    do {                                                                                   \
        fmi2Status st_ = (call);                                                           \
        if (st_ != (want)) {                                                               \
            printf("FAIL line %d: %s -> %d, expected %d\n", __LINE__, #call, st_, want);    \
            failures++;                                                                    \
        }                                                                                  \
    } while (0)

/* value references, passed by the run scripts (read from modelDescription.xml) */
static fmi2ValueReference vr_load, vr_force1, vr_force2, vr_torsion;
static fmi2ValueReference vr_out[64];
static size_t n_out = 0;

static int outputs_finite(fmi2Component c, double *max_force) {
    double y[64];
    size_t i;
    EXPECT(fmi2GetReal(c, vr_out, n_out, y), 0);
    for (i = 0; i < n_out; i++) {
        if (!isfinite(y[i])) {
            printf("FAIL: output vr %u = %g\n", vr_out[i], y[i]);
            failures++;
            return 0;
        }
    }
    if (max_force) {
        double f[2];
        EXPECT(fmi2GetReal(c, &vr_force1, 1, &f[0]), 0);
        EXPECT(fmi2GetReal(c, &vr_force2, 1, &f[1]), 0);
        for (i = 0; i < 2; i++)
            if (fabs(f[i]) > *max_force) *max_force = fabs(f[i]);
    }
    return 1;
}

static long rss_kb(void) {
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    long kb = -1;
    if (!f) return -1;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "VmRSS:", 6) == 0) kb = strtol(line + 6, NULL, 10);
    fclose(f);
    return kb;
}

static fmi2Component make(const char *guid, const fmi2CallbackFunctions *cb) {
    fmi2Component c = fmi2Instantiate("harness", 1, guid, "file:///nonexistent/resources", cb, 0, 0);
    if (!c) {
        printf("FAIL: fmi2Instantiate returned NULL\n");
        exit(2);
    }
    return c;
}

static void cycle(const char *guid, const fmi2CallbackFunctions *cb) {
    fmi2Component c = make(guid, cb);
    fmi2FMUstate s = NULL, s2 = NULL;
    size_t n = 0;
    char *buf;
    double t = 0.0, h = 1e-4, x = 80.0, nan = NAN;
    int k;
    const char *str = NULL;
    fmi2ValueReference bad = 1000000;

    EXPECT(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
    EXPECT(fmi2SetReal(c, &vr_load, 1, &x), 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    EXPECT(fmi2ExitInitializationMode(c), 0);
    for (k = 0; k < 20; k++, t += h) EXPECT(fmi2DoStep(c, t, h, 1), 0);
    outputs_finite(c, NULL);
    EXPECT(fmi2GetString(c, &vr_torsion, 1, &str), 0);
    if (!str || strcmp(str, "auto") != 0) { printf("FAIL: boundary.torsion = %s\n", str ? str : "NULL"); failures++; }
    EXPECT(fmi2GetFMUstate(c, &s), 0);
    EXPECT(fmi2DoStep(c, t, h, 1), 0);
    EXPECT(fmi2SetFMUstate(c, s), 0);
    EXPECT(fmi2SerializedFMUstateSize(c, s, &n), 0);
    buf = malloc(n);
    EXPECT(fmi2SerializeFMUstate(c, s, buf, n), 0);
    EXPECT(fmi2DeSerializeFMUstate(c, buf, n, &s2), 0);
    EXPECT(fmi2SetFMUstate(c, s2), 0);
    buf[n / 2] ^= 1; /* corrupted: refused */
    EXPECT(fmi2DeSerializeFMUstate(c, buf, n, &s2), 3);
    free(buf);
    EXPECT(fmi2FreeFMUstate(c, &s), 0);
    EXPECT(fmi2FreeFMUstate(c, &s2), 0);
    /* refused calls: the instance stays usable */
    EXPECT(fmi2GetReal(c, &bad, 1, &x), 3);
    EXPECT(fmi2GetReal(c, NULL, 1, &x), 3);
    EXPECT(fmi2SetReal(c, &vr_load, 1, &nan), 3);
    EXPECT(fmi2DoStep(c, t + 1.0, h, 1), 3);
    EXPECT(fmi2DoStep(c, t, -h, 1), 3);
    EXPECT(fmi2EnterInitializationMode(c), 3);
    EXPECT(fmi2DoStep(c, t, h, 1), 0);
    outputs_finite(c, NULL);
    EXPECT(fmi2Reset(c), 0);
    EXPECT(fmi2EnterInitializationMode(c), 0);
    EXPECT(fmi2ExitInitializationMode(c), 0);
    EXPECT(fmi2DoStep(c, 0.0, h, 1), 0);
    outputs_finite(c, NULL);
    EXPECT(fmi2Terminate(c), 0);
    fmi2FreeInstance(c);
    /* an instance freed without initialisation, and one in state Error */
    c = make(guid, cb);
    fmi2FreeInstance(c);
    c = make(guid, cb);
    {
        const char *fast = "fast";
        EXPECT(fmi2SetString(c, &vr_torsion, 1, &fast), 0);
        EXPECT(fmi2EnterInitializationMode(c), 0);
        EXPECT(fmi2ExitInitializationMode(c), 3); /* invalid boundary.torsion: state Error */
        EXPECT(fmi2GetFMUstate(c, &s), 0);
        EXPECT(fmi2SetFMUstate(c, s), 3); /* a state recorded in Error is refused */
        EXPECT(fmi2FreeFMUstate(c, &s), 0);
    }
    fmi2FreeInstance(c);
}

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        printf("FAIL: %s not exported\n", name);
        exit(2);
    }
    return p;
}

int main(int argc, char **argv) {
    void *lib;
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    const char *guid;
    char *list, *tok;
    if (argc < 6) {
        fprintf(stderr, "usage: %s LIB.so GUID VR_LIST cycles N | soak SECONDS\n"
                        "  VR_LIST: load,force1,force2,torsion,out1,out2,... (value references)\n", argv[0]);
        return 2;
    }
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        printf("FAIL: dlopen: %s\n", dlerror());
        return 2;
    }
#define LOAD(name) name = (name##_t)sym(lib, #name)
    LOAD(fmi2Instantiate); LOAD(fmi2FreeInstance); LOAD(fmi2SetupExperiment);
    LOAD(fmi2EnterInitializationMode); LOAD(fmi2ExitInitializationMode); LOAD(fmi2Terminate);
    LOAD(fmi2Reset); LOAD(fmi2GetReal); LOAD(fmi2SetReal); LOAD(fmi2GetString); LOAD(fmi2SetString); LOAD(fmi2DoStep);
    LOAD(fmi2GetFMUstate); LOAD(fmi2SetFMUstate); LOAD(fmi2FreeFMUstate);
    LOAD(fmi2SerializedFMUstateSize); LOAD(fmi2SerializeFMUstate); LOAD(fmi2DeSerializeFMUstate);
    LOAD(fmi2GetVersion);
    guid = argv[2];
    list = strdup(argv[3]);
    tok = strtok(list, ",");
    vr_load = (fmi2ValueReference)atoi(tok);
    vr_force1 = (fmi2ValueReference)atoi(strtok(NULL, ","));
    vr_force2 = (fmi2ValueReference)atoi(strtok(NULL, ","));
    vr_torsion = (fmi2ValueReference)atoi(strtok(NULL, ","));
    while ((tok = strtok(NULL, ",")) && n_out < 64) vr_out[n_out++] = (fmi2ValueReference)atoi(tok);
    free(list);
    if (strcmp(fmi2GetVersion(), "2.0") != 0) { printf("FAIL: version %s\n", fmi2GetVersion()); return 1; }

    if (strcmp(argv[4], "cycles") == 0) {
        int n = atoi(argv[5]), i;
        quiet = 1;
        for (i = 0; i < n; i++) cycle(guid, &cb);
        printf("%d cycles, %d log lines, %d failures\n", n, log_lines, failures);
    } else if (strcmp(argv[4], "soak") == 0) {
        double seconds = atof(argv[5]), h = 1e-3, t = 0.0, max_force = 0.0;
        long steps = (long)(seconds / h + 0.5), k, rss0, rss1;
        struct timespec a, b;
        fmi2Component c = make(guid, &cb);
        EXPECT(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, seconds), 0);
        EXPECT(fmi2EnterInitializationMode(c), 0);
        EXPECT(fmi2ExitInitializationMode(c), 0);
        /* warm-up second, then RSS before */
        for (k = 0; k < 1000 && k < steps; k++, t = k * h) EXPECT(fmi2DoStep(c, t, h, 1), 0);
        rss0 = rss_kb();
        clock_gettime(CLOCK_MONOTONIC, &a);
        for (; k < steps && failures == 0; k++) {
            t = k * h;
            EXPECT(fmi2DoStep(c, t, h, 1), 0);
            if (!outputs_finite(c, &max_force)) break;
            if (k % 60000 == 0) {
                printf("  t = %5.0f s, max |mesh force| so far %.1f N, RSS %ld kB\n", t, max_force, rss_kb());
                fflush(stdout);
            }
        }
        clock_gettime(CLOCK_MONOTONIC, &b);
        rss1 = rss_kb();
        printf("soak: %.0f s simulated in %ld steps of 1 ms; wall %.1f s after a 1 s warm-up; "
               "max |mesh force| %.1f N; RSS %ld kB -> %ld kB; %d failures\n",
               seconds, steps, (b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec), max_force, rss0, rss1,
               failures);
        if (max_force > 1e5) { printf("FAIL: mesh force beyond 1e5 N\n"); failures++; }
        EXPECT(fmi2Terminate(c), 0);
        fmi2FreeInstance(c);
    } else {
        fprintf(stderr, "unknown mode %s\n", argv[4]);
        return 2;
    }
    dlclose(lib);
    return failures == 0 ? 0 : 1;
}
