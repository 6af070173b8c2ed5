/* An FMI 2.0 importer of our own (not FMPy), run by `host-sim c-replay` (under valgrind memcheck
 * in CI, which must report no error): `importer LIBRARY PERIOD`, LIBRARY the FMU's shared library
 * (ffi/fmu/target/release/libvrs_monitor_fmu.so), PERIOD the sample period, s.
 *
 * First the probes, each printed `probe <name>` when the FMU answered as documented (else exit
 * status 2 with a message): instantiation refused for a wrong GUID or type; functions called out
 * of order; null arrays with n > 0; unknown and wrong-kind value references; overlapping arrays;
 * a parameter set while stepping; NaN, repeated and earlier times; the logger calling back into
 * the FMU (it is never called while the instance is borrowed); a freed instance and a foreign
 * pointer (fmi2Error, never dereferenced: valgrind would see it); a second fmi2FreeInstance.
 *
 * Then the replay: one sample per line from stdin (ffi/tests/outputs.h's format; its dt is not
 * used: sample k is stepped at t = k * PERIOD, as an importer's communication points are),
 * and per sample every output variable in the model description's order (the schema's) as
 * ffi/tests/outputs.h prints the C ABI's: Integers and Booleans in decimal, Reals as the bits of
 * their single-precision value in hex. */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
enum { fmi2OK = 0, fmi2Error = 3 };

typedef void (*fmi2CallbackLogger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *allocate;
    void (*free)(void *);
    void *step_finished;
    void *environment;
} fmi2CallbackFunctions;

/* The functions used, looked up by name. */
static struct {
    const char *(*description)(void);
    fmi2Component (*instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int);
    void (*free_instance)(fmi2Component);
    fmi2Status (*setup)(fmi2Component, int, double, double, int, double);
    fmi2Status (*enter_init)(fmi2Component);
    fmi2Status (*exit_init)(fmi2Component);
    fmi2Status (*terminate)(fmi2Component);
    fmi2Status (*reset)(fmi2Component);
    fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference *, size_t, double *);
    fmi2Status (*get_integer)(fmi2Component, const fmi2ValueReference *, size_t, int *);
    fmi2Status (*get_boolean)(fmi2Component, const fmi2ValueReference *, size_t, int *);
    fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
    fmi2Status (*set_integer)(fmi2Component, const fmi2ValueReference *, size_t, const int *);
    fmi2Status (*do_step)(fmi2Component, double, double, int);
} fmi;

static int fail(const char *what) {
    fprintf(stderr, "importer.c: %s\n", what);
    return 2;
}

/* One variable of the model description. */
typedef struct {
    char name[64];
    char type[8];
    char causality[12];
    unsigned vr;
} Var;

static Var vars[200];
static int nvars;

/* The attribute `key` of the element starting at `at`, into `out`. */
static int attribute(const char *at, const char *end, const char *key, char *out, size_t size) {
    char pattern[32];
    snprintf(pattern, sizeof pattern, " %s=\"", key);
    const char *p = strstr(at, pattern);
    if (p == NULL || p > end) {
        return 0;
    }
    p += strlen(pattern);
    const char *q = strchr(p, '"');
    size_t n = (size_t)(q - p) < size - 1 ? (size_t)(q - p) : size - 1;
    memcpy(out, p, n);
    out[n] = 0;
    return 1;
}

static int read_description(const char *xml) {
    const char *at = xml;
    while ((at = strstr(at, "<ScalarVariable ")) != NULL && nvars < 200) {
        const char *end = strstr(at, "</ScalarVariable>");
        if (end == NULL) {
            return 0;
        }
        Var *v = &vars[nvars];
        char vr[16];
        if (!attribute(at, end, "name", v->name, sizeof v->name) || !attribute(at, end, "valueReference", vr, sizeof vr) ||
            !attribute(at, end, "causality", v->causality, sizeof v->causality)) {
            return 0;
        }
        v->vr = (unsigned)strtoul(vr, NULL, 10);
        const char *type = strchr(at + 1, '<');
        snprintf(v->type, sizeof v->type, "%s", strncmp(type, "<Real", 5) == 0 ? "Real"
                                                 : strncmp(type, "<Integer", 8) == 0 ? "Integer"
                                                                                       : "Boolean");
        nvars++;
        at = end;
    }
    return nvars > 0;
}

static unsigned vr_of(const char *name) {
    for (int i = 0; i < nvars; i++) {
        if (strcmp(vars[i].name, name) == 0) {
            return vars[i].vr;
        }
    }
    fprintf(stderr, "importer.c: no variable %s\n", name);
    exit(2);
}

/* The logger: counts messages and calls back into the FMU (fmi2GetReal of the instance the
 * environment names), which must work: the FMU calls the logger with no borrow alive. */
static int messages;
static fmi2Component logging_instance;

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *format, ...) {
    (void)env;
    (void)name;
    (void)status;
    (void)category;
    (void)format;
    messages++;
    if (logging_instance != NULL) {
        fmi2ValueReference vr = vr_of("radius_m");
        double v = 0.0;
        if (fmi.get_real(logging_instance, &vr, 1, &v) != fmi2OK || v != (double)5.6f) {
            fprintf(stderr, "importer.c: the logger's call back into the FMU failed\n");
            exit(2);
        }
    }
}

static const char *guid;

static fmi2Component instantiate(const char *name) {
    static fmi2CallbackFunctions callbacks;
    callbacks.logger = logger;
    callbacks.free = free;
    return fmi.instantiate(name, 1, guid, "", &callbacks, 0, 1);
}

static int initialise(fmi2Component c) {
    return fmi.setup(c, 0, 0.0, 0.0, 0, 0.0) == fmi2OK && fmi.enter_init(c) == fmi2OK && fmi.exit_init(c) == fmi2OK;
}

static int probes(void) {
    static fmi2CallbackFunctions callbacks;
    callbacks.logger = logger;
    if (fmi.instantiate("x", 1, "{not-this-fmu}", "", &callbacks, 0, 1) != NULL ||
        fmi.instantiate("x", 0, guid, "", &callbacks, 0, 1) != NULL) {
        return fail("a wrong GUID or FMU type was instantiated");
    }
    puts("probe instantiation refused for a wrong GUID or type");

    fmi2Component c = instantiate("probes");
    if (c == NULL) {
        return fail("instantiation failed");
    }
    logging_instance = c;
    if (fmi.do_step(c, 0.0, 0.02, 1) != fmi2Error) {
        return fail("fmi2DoStep before initialisation was accepted");
    }
    if (fmi.reset(c) != fmi2OK || fmi.exit_init(c) != fmi2Error || fmi.reset(c) != fmi2OK) {
        return fail("fmi2ExitInitializationMode before fmi2EnterInitializationMode was accepted");
    }
    puts("probe functions called out of order");
    int before = messages;
    if (fmi.reset(c) != fmi2OK || fmi.do_step(c, 0.0, 0.02, 1) != fmi2Error || messages == before) {
        return fail("an error was not logged");
    }
    puts("probe the logger calls back into the FMU");
    if (fmi.reset(c) != fmi2OK || !initialise(c)) {
        return fail("initialisation failed");
    }
    double buf[4] = {0};
    fmi2ValueReference eta = vr_of("eta");
    if (fmi.get_real(c, &eta, 1, NULL) != fmi2Error || fmi.get_real(c, NULL, 1, buf) != fmi2Error ||
        fmi.get_real(c, NULL, 0, NULL) != fmi2OK) {
        return fail("a null array with n > 0 was accepted (or n = 0 refused)");
    }
    puts("probe null arrays");
    fmi2ValueReference unknown = 100000;
    fmi2ValueReference level = vr_of("level");
    if (fmi.get_real(c, &unknown, 1, buf) != fmi2Error || fmi.get_real(c, &level, 1, buf) != fmi2Error) {
        return fail("an unknown or wrong-kind value reference was accepted");
    }
    puts("probe unknown and wrong-kind references");
    /* Overlapping arrays: the references and the values in one buffer. */
    int shared[2];
    shared[0] = (int)vr_of("level");
    shared[1] = (int)vr_of("raw_level");
    if (fmi.get_integer(c, (const fmi2ValueReference *)shared, 2, shared) != fmi2OK || shared[0] != 3) {
        return fail("overlapping arrays were not read and written element by element");
    }
    puts("probe overlapping arrays");
    fmi2ValueReference radius = vr_of("radius_m");
    double r = 7.0;
    if (fmi.set_real(c, &radius, 1, &r) != fmi2Error) {
        return fail("a parameter was set while stepping");
    }
    fmi.reset(c);
    if (!initialise(c) || fmi.do_step(c, NAN, 0.02, 1) != fmi2Error) {
        return fail("a NaN time was accepted");
    }
    fmi.reset(c);
    if (!initialise(c) || fmi.do_step(c, 1.0, 0.02, 1) != fmi2OK || fmi.do_step(c, 1.0, 0.02, 1) != fmi2Error) {
        return fail("a repeated time was accepted");
    }
    fmi.reset(c);
    if (!initialise(c) || fmi.do_step(c, 1.0, 0.02, 1) != fmi2OK || fmi.do_step(c, 0.5, 0.02, 1) != fmi2Error ||
        fmi.do_step(c, 2.0, NAN, 1) != fmi2Error) {
        return fail("an earlier time or a NaN step was accepted");
    }
    puts("probe NaN, repeated and earlier times");
    logging_instance = NULL;
    fmi.free_instance(c);
    /* Freed: every call refused without a dereference; a second free harmless. */
    if (fmi.get_real(c, &eta, 1, buf) != fmi2Error || fmi.do_step(c, 3.0, 0.02, 1) != fmi2Error ||
        fmi.reset(c) != fmi2Error) {
        return fail("a freed instance was used");
    }
    fmi.free_instance(c);
    double local = 0.0;
    if (fmi.get_real(&local, &eta, 1, buf) != fmi2Error || fmi.get_real(NULL, &eta, 1, buf) != fmi2Error) {
        return fail("a foreign or null pointer was used as an instance");
    }
    fmi.free_instance(&local);
    fmi.free_instance(NULL);
    puts("probe freed, foreign and null instances; a second free");
    return 0;
}

int main(int argc, char **argv) {
    if (argc != 3) {
        return fail("usage: importer LIBRARY PERIOD");
    }
    double period = strtod(argv[2], NULL);
    void *so = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (so == NULL) {
        fprintf(stderr, "importer.c: %s\n", dlerror());
        return 2;
    }
#define LOOK(field, symbol)                                   \
    do {                                                      \
        *(void **)(&fmi.field) = dlsym(so, symbol);           \
        if (fmi.field == NULL) return fail("no " symbol);     \
    } while (0)
    LOOK(description, "vrs_fmu_model_description");
    LOOK(instantiate, "fmi2Instantiate");
    LOOK(free_instance, "fmi2FreeInstance");
    LOOK(setup, "fmi2SetupExperiment");
    LOOK(enter_init, "fmi2EnterInitializationMode");
    LOOK(exit_init, "fmi2ExitInitializationMode");
    LOOK(terminate, "fmi2Terminate");
    LOOK(reset, "fmi2Reset");
    LOOK(get_real, "fmi2GetReal");
    LOOK(get_integer, "fmi2GetInteger");
    LOOK(get_boolean, "fmi2GetBoolean");
    LOOK(set_real, "fmi2SetReal");
    LOOK(set_integer, "fmi2SetInteger");
    LOOK(do_step, "fmi2DoStep");
    const char *xml = fmi.description();
    static char guid_buf[128];
    const char *g = strstr(xml, "guid=\"");
    if (g == NULL || !read_description(xml)) {
        return fail("cannot read the model description");
    }
    g += 6;
    snprintf(guid_buf, sizeof guid_buf, "%.*s", (int)(strchr(g, '"') - g), g);
    guid = guid_buf;
    int status = probes();
    if (status != 0) {
        return status;
    }

    fmi2Component c = instantiate("replay");
    if (c == NULL || !initialise(c)) {
        return fail("the replay's instance could not be initialised");
    }
    const char *real_inputs[7] = {"vx_m_s", "vz_m_s", "thrust_n", "mass_kg", "load_factor", "density_kg_m3",
                                  "rotor_speed_rad_s"};
    fmi2ValueReference in_vr[7];
    for (int i = 0; i < 7; i++) {
        in_vr[i] = vr_of(real_inputs[i]);
    }
    fmi2ValueReference source_vr = vr_of("thrust_source");
    unsigned v[9];
    for (long k = 0; scanf("%x %x %x %x %x %x %x %x %x", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8]) == 9;
         k++) {
        const unsigned words[7] = {v[1], v[2], v[4], v[5], v[6], v[7], v[8]};
        double x[7];
        for (int i = 0; i < 7; i++) {
            float f;
            memcpy(&f, &words[i], sizeof f);
            x[i] = f;
        }
        int source = (int)v[3];
        if (fmi.set_real(c, in_vr, 7, x) != fmi2OK || fmi.set_integer(c, &source_vr, 1, &source) != fmi2OK ||
            fmi.do_step(c, (double)k * period, period, 1) != fmi2OK) {
            return fail("a step of the replay failed");
        }
        int first = 1;
        for (int i = 0; i < nvars; i++) {
            if (strcmp(vars[i].causality, "output") != 0) {
                continue;
            }
            fputs(first ? "" : " ", stdout);
            first = 0;
            if (strcmp(vars[i].type, "Real") == 0) {
                double d;
                fmi.get_real(c, &vars[i].vr, 1, &d);
                float f = (float)d;
                unsigned u;
                memcpy(&u, &f, sizeof u);
                printf("%08x", u);
            } else {
                int n;
                if (strcmp(vars[i].type, "Integer") == 0) {
                    fmi.get_integer(c, &vars[i].vr, 1, &n);
                } else {
                    fmi.get_boolean(c, &vars[i].vr, 1, &n);
                }
                printf("%u", (unsigned)n);
            }
        }
        putchar('\n');
    }
    fmi.terminate(c);
    fmi.free_instance(c);
    /* The library stays loaded, as an importer keeps it: its process-lifetime caches (the model
     * description, the ground tables computed) stay reachable, not leaked. */
    return 0;
}
