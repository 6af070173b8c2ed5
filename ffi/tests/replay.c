/* The C ABI's test, run by `host-sim c-replay` (C17, -Wall -Wextra -Werror -pedantic).
 *
 * First the contract checks, each failing with exit status 2 and a message:
 *   - the storage size and alignment constants, the tables' size and the ABI version;
 *   - every single-byte corruption of the Dauphin tables (each byte inverted, and each of its
 *     eight bits flipped, one at a time) is refused with an error code, and the error struct
 *     is written on every refusal; printed as `corruptions <tried> <refused>`;
 *   - null pointers, a field out of range and an unknown tracking value are refused by name;
 *   - tables for another rotor (one ulp of twist) or other constants are refused naming the
 *     field with both values; vrs_tables_read gives the rotor and constants they were made for,
 *     and a configuration with them is accepted;
 *   - the thrust source is explicit: a measured thrust of 0, negative or NaN is flagged and
 *     gives no verdict (never replaced by the weight), an unknown source is flagged;
 *   - an update of storage whose init failed gives no verdict, flagged not initialised.
 * Then the replay: one sample per line from stdin (outputs.h: dt and the VrsInputs fields as
 * hex words), and per sample on stdout every output in the schema's order, compared with the
 * Rust monitor by host-sim. With an argument `wide`, the monitor is configured with the wide
 * envelope (1500–6500 kg, 0.6–1.5 kg/m³, n 0.6–1.5, 0.9–1.1 Ω) and linked with the tables
 * emitted for it. */
#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "outputs.h"
#include "vrs_monitor.h"

extern const VrsBoundaryTables VRS_BOUNDARY_TABLES;

static_assert(sizeof(VrsMonitor) == VRS_MONITOR_SIZE, "VRS_MONITOR_SIZE is not sizeof(VrsMonitor)");
static_assert(_Alignof(VrsMonitor) == VRS_MONITOR_ALIGN, "VRS_MONITOR_ALIGN is not _Alignof(VrsMonitor)");
static_assert(sizeof(VrsBoundaryTables) == 4 * VRS_TABLE_WORDS, "VrsBoundaryTables is not VRS_TABLE_WORDS words");

static int fail(const char *what) {
    fprintf(stderr, "replay.c: %s\n", what);
    return 2;
}

/* Whether `e` was written by a refusal: its field is NUL-terminated within its 48 bytes
 * (the sentinel fill below has no NUL). */
static int written(const VrsInitError *e) {
    return memchr(e->field, 0, sizeof e->field) != NULL;
}

/* init with the error struct filled with a sentinel first. */
static uint32_t init(VrsMonitor *m, const VrsConfig *c, const VrsBoundaryTables *t, VrsInitError *e) {
    memset(e, 0x55, sizeof *e);
    return vrs_monitor_init(m, c, t, e);
}

/* The configuration the tables linked in were made for. */
static VrsConfig configuration(int wide) {
    VrsConfig c = vrs_config_dauphin();
    if (wide) {
        c.mass_kg[0] = 1500.0f;
        c.mass_kg[1] = 6500.0f;
        c.density_kg_m3[0] = 0.6f;
        c.density_kg_m3[1] = 1.5f;
        c.load_factor[0] = 0.6f;
        c.load_factor[1] = 1.5f;
        c.rotor_speed_fraction[0] = 0.9f;
        c.rotor_speed_fraction[1] = 1.1f;
    }
    return c;
}

static int contract_checks(VrsMonitor *monitor, const VrsConfig *config) {
    static VrsMonitor scratch;
    static VrsBoundaryTables bad;
    VrsInitError error;

    /* Every single-byte corruption is refused, and the error struct written. */
    unsigned long tried = 0, refused = 0;
    for (size_t i = 0; i < sizeof bad; i++) {
        static const unsigned char masks[9] = {0xFF, 0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80};
        for (size_t k = 0; k < sizeof masks; k++) {
            memcpy(&bad, &VRS_BOUNDARY_TABLES, sizeof bad);
            ((unsigned char *)&bad)[i] ^= masks[k];
            tried++;
            uint32_t c = init(&scratch, config, &bad, &error);
            if (c != VRS_INIT_OK && c >= VRS_INIT_TABLES_MAGIC && c <= VRS_INIT_TABLES_CT_RANGE && written(&error)) {
                refused++;
            } else {
                fprintf(stderr, "byte %zu ^ 0x%02x: code %u, error %s\n", i, masks[k], (unsigned)c,
                        written(&error) ? "written" : "not written");
            }
        }
    }
    printf("corruptions %lu %lu\n", tried, refused);

    /* Null pointers, named; the error written. */
    if (init(NULL, config, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_NULL_POINTER ||
        strcmp(error.field, "monitor") != 0) {
        return fail("a null monitor was not refused by name");
    }
    if (init(&scratch, NULL, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_NULL_POINTER ||
        strcmp(error.field, "config") != 0) {
        return fail("a null config was not refused by name");
    }
    if (init(&scratch, config, NULL, &error) != VRS_INIT_NULL_POINTER || strcmp(error.field, "tables") != 0) {
        return fail("null tables were not refused by name");
    }
    if (vrs_monitor_init(&scratch, config, NULL, NULL) != VRS_INIT_NULL_POINTER) {
        return fail("a refusal without an error struct did not return its code");
    }
    /* Fields out of range, named with value and range. */
    VrsConfig wrong = *config;
    wrong.nominal_mass_kg = -1.0f;
    if (init(&scratch, &wrong, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_OUT_OF_RANGE ||
        strcmp(error.field, "nominal_mass_kg") != 0 || error.value != -1.0f) {
        return fail("a negative mass was not refused by name");
    }
    wrong = *config;
    wrong.tracking = 7;
    if (init(&scratch, &wrong, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_OUT_OF_RANGE ||
        strcmp(error.field, "tracking") != 0) {
        return fail("an unknown tracking value was not refused by name");
    }
    /* Tables for another rotor: a twist one ulp off the tables' (as degrees x pi / 180 typed in
     * another order of operations gives). */
    wrong = *config;
    wrong.rotor.twist_rad = nextafterf(config->rotor.twist_rad, -1.0f);
    if (init(&scratch, &wrong, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_TABLES_ROTOR_MISMATCH ||
        strcmp(error.field, "twist_rad") != 0 || error.value != wrong.rotor.twist_rad ||
        error.min != config->rotor.twist_rad || error.max != config->rotor.twist_rad) {
        fprintf(stderr, "field `%s`, value %.9g, tables %.9g\n", error.field, (double)error.value, (double)error.min);
        return fail("a rotor one ulp off was not named with both values");
    }
    wrong = *config;
    wrong.constants.k_gamma += 0.01f;
    if (init(&scratch, &wrong, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_TABLES_MODEL_MISMATCH ||
        strcmp(error.field, "k_gamma") != 0 || error.value != wrong.constants.k_gamma ||
        error.min != config->constants.k_gamma) {
        return fail("tables for other constants were not refused naming the constant");
    }
    /* The rotor and constants from the tables: a configuration made of them is accepted. */
    VrsConfig from_tables = wrong;
    if (vrs_tables_read(&VRS_BOUNDARY_TABLES, &from_tables.rotor, &from_tables.constants, &error) != VRS_INIT_OK) {
        return fail("vrs_tables_read refused good tables");
    }
    if (init(&scratch, &from_tables, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_OK) {
        return fail("the rotor and constants vrs_tables_read gave were refused");
    }
    memcpy(&bad, &VRS_BOUNDARY_TABLES, sizeof bad);
    bad.words[40] ^= 1u;
    VrsRotor untouched;
    memset(&untouched, 0x55, sizeof untouched);
    if (vrs_tables_read(&bad, &untouched, NULL, &error) != VRS_INIT_TABLES_CORRUPTED ||
        ((const unsigned char *)&untouched)[0] != 0x55) {
        return fail("vrs_tables_read accepted corrupted tables, or wrote their rotor");
    }
    if (vrs_tables_read(NULL, NULL, NULL, &error) != VRS_INIT_NULL_POINTER || strcmp(error.field, "tables") != 0) {
        return fail("vrs_tables_read accepted null tables");
    }

    /* A failed init leaves storage that gives no verdict, flagged. */
    VrsInputs hover = {0.0f, 0.0f, VRS_THRUST_WEIGHT, NAN, 3500.0f, 1.0f, 1.225f, 36.65f};
    wrong = *config;
    wrong.tracking = 7;
    (void)init(&scratch, &wrong, &VRS_BOUNDARY_TABLES, &error);
    VrsOutputs none = vrs_monitor_update(&scratch, 0.02f, &hover);
    if (none.level != VRS_LEVEL_INVALID || !isnan(none.eta) ||
        none.input_flags != VRS_INPUT_MONITOR_NOT_INITIALISED) {
        return fail("a monitor whose init failed gave a verdict");
    }
    if (vrs_monitor_update(NULL, 0.02f, &hover).input_flags != VRS_INPUT_MONITOR_NOT_INITIALISED) {
        return fail("a null monitor gave a verdict");
    }
    /* The thrust source is explicit: a measured thrust of 0, negative or NaN is unusable. */
    if (init(&scratch, config, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_OK) {
        return fail("a second init was refused");
    }
    const float bad_thrusts[3] = {0.0f, -1000.0f, NAN};
    for (int k = 0; k < 3; k++) {
        VrsInputs measured = hover;
        measured.thrust_source = VRS_THRUST_MEASURED;
        measured.thrust_n = bad_thrusts[k];
        uint32_t want = isnan(bad_thrusts[k]) ? VRS_INPUT_THRUST_NOT_FINITE : VRS_INPUT_THRUST_OUT_OF_RANGE;
        VrsOutputs o = vrs_monitor_update(&scratch, 0.02f, &measured);
        if (!(o.input_flags & want) || o.raw_level != VRS_LEVEL_INVALID) {
            return fail("a bad measured thrust was not flagged (or was replaced by the weight)");
        }
    }
    VrsInputs unknown = hover;
    unknown.thrust_source = 0;
    VrsOutputs o = vrs_monitor_update(&scratch, 0.02f, &unknown);
    if (o.input_flags != VRS_INPUT_THRUST_SOURCE_INVALID || o.raw_level != VRS_LEVEL_INVALID ||
        o.warning.status != VRS_STATUS_INPUTS_UNUSABLE) {
        return fail("an unknown thrust source was not flagged");
    }
    /* A null inputs pointer is a sample without inputs: every input flagged. */
    o = vrs_monitor_update(monitor, 0.02f, NULL);
    if (!(o.input_flags & VRS_INPUT_VX_NOT_FINITE) || !(o.input_flags & VRS_INPUT_THRUST_SOURCE_INVALID) ||
        o.raw_level != VRS_LEVEL_INVALID) {
        return fail("a null inputs pointer was not a sample without inputs");
    }
    return 0;
}

int main(int argc, char **argv) {
    static VrsMonitor monitor; /* caller-owned storage, zeroed */
    int wide = argc > 1 && strcmp(argv[1], "wide") == 0;
    VrsConfig config = configuration(wide);
    VrsInitError error;

    if (vrs_abi_version() != VRS_ABI_VERSION) {
        return fail("the library's ABI version is not the header's");
    }
    uint32_t code = init(&monitor, &config, &VRS_BOUNDARY_TABLES, &error);
    if (code != VRS_INIT_OK) {
        fprintf(stderr, "init refused (%u): %s = %g, accepted [%g, %g]\n", (unsigned)code, error.field,
                (double)error.value, (double)error.min, (double)error.max);
        return 1;
    }
    if (!wide) {
        int status = contract_checks(&monitor, &config);
        if (status != 0) {
            return status;
        }
        /* The null-inputs probe updated the monitor: start the replay on a fresh one. */
        if (init(&monitor, &config, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_OK) {
            return fail("init after the checks was refused");
        }
    }
    float dt;
    VrsInputs in;
    while (vrs_test_read(stdin, &dt, &in)) {
        VrsOutputs out = vrs_monitor_update(&monitor, dt, &in);
        vrs_test_print(stdout, &out);
    }
    return 0;
}
