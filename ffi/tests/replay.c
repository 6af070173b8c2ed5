/* The C ABI's test, run by `host-sim c-replay` (C17, warnings as errors).
 *
 * First the contract checks, each failing with exit status 2 and a message:
 *   - the storage size and alignment constants, the tables' size and the ABI version;
 *   - every single-byte corruption of the Dauphin tables (each byte inverted, and each of its
 *     eight bits flipped, one at a time) is refused with an error code, and the error struct
 *     is written on every refusal; printed as `corruptions <tried> <refused>`;
 *   - null pointers, a field out of range and an unknown tracking value are refused by name;
 *   - a NaN measured thrust is flagged and gives no verdict;
 *   - an update of storage whose init failed gives no verdict.
 * Then the replay: one sample per line from stdin,
 *   dt vx vz thrust mass load_factor density rotor_speed
 * each an IEEE-754 single as 8 hex digits, and per sample on stdout
 *   level raw_level input_flags nu_warning nu_caution margin_caution margin_warning eta
 * (floats as hex bit patterns), compared with the Rust monitor by host-sim. */
#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "vrs_monitor.h"

extern const VrsBoundaryTables VRS_BOUNDARY_TABLES;

static_assert(sizeof(VrsMonitor) == VRS_MONITOR_SIZE, "VRS_MONITOR_SIZE is not sizeof(VrsMonitor)");
static_assert(_Alignof(VrsMonitor) == VRS_MONITOR_ALIGN, "VRS_MONITOR_ALIGN is not _Alignof(VrsMonitor)");
static_assert(sizeof(VrsBoundaryTables) == 4 * VRS_TABLE_WORDS, "VrsBoundaryTables is not VRS_TABLE_WORDS words");

static float from_hex(unsigned int u) {
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static unsigned int to_hex(float f) {
    unsigned int u;
    memcpy(&u, &f, sizeof u);
    return u;
}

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

int main(void) {
    static VrsMonitor monitor; /* caller-owned storage, zeroed */
    static VrsMonitor scratch;
    static VrsBoundaryTables bad;
    VrsConfig config = vrs_config_dauphin();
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

    /* Every single-byte corruption is refused, and the error struct written. */
    unsigned long tried = 0, refused = 0;
    for (size_t i = 0; i < sizeof bad; i++) {
        static const unsigned char masks[9] = {0xFF, 0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80};
        for (size_t k = 0; k < sizeof masks; k++) {
            memcpy(&bad, &VRS_BOUNDARY_TABLES, sizeof bad);
            ((unsigned char *)&bad)[i] ^= masks[k];
            tried++;
            uint32_t c = init(&scratch, &config, &bad, &error);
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
    if (init(NULL, &config, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_NULL_POINTER ||
        strcmp(error.field, "monitor") != 0) {
        return fail("a null monitor was not refused by name");
    }
    if (init(&scratch, NULL, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_NULL_POINTER ||
        strcmp(error.field, "config") != 0) {
        return fail("a null config was not refused by name");
    }
    if (init(&scratch, &config, NULL, &error) != VRS_INIT_NULL_POINTER || strcmp(error.field, "tables") != 0) {
        return fail("null tables were not refused by name");
    }
    if (vrs_monitor_init(&scratch, &config, NULL, NULL) != VRS_INIT_NULL_POINTER) {
        return fail("a refusal without an error struct did not return its code");
    }
    /* Fields out of range, named with value and range. */
    VrsConfig wrong = config;
    wrong.nominal_mass_kg = -1.0f;
    if (init(&scratch, &wrong, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_OUT_OF_RANGE ||
        strcmp(error.field, "nominal_mass_kg") != 0 || error.value != -1.0f) {
        return fail("a negative mass was not refused by name");
    }
    wrong = config;
    wrong.tracking = 7;
    if (init(&scratch, &wrong, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_OUT_OF_RANGE ||
        strcmp(error.field, "tracking") != 0) {
        return fail("an unknown tracking value was not refused by name");
    }
    wrong = config;
    wrong.constants.k_gamma += 0.01f;
    if (init(&scratch, &wrong, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_TABLES_MODEL_MISMATCH) {
        return fail("tables for other constants were accepted");
    }
    /* A failed init leaves storage that gives no verdict. */
    VrsInputs hover = {0.0f, 0.0f, 0.0f, 3500.0f, 1.0f, 1.225f, 36.65f};
    VrsOutputs none = vrs_monitor_update(&scratch, 0.02f, &hover);
    if (none.level != VRS_LEVEL_INVALID || !isnan(none.eta)) {
        return fail("a monitor whose init failed gave a verdict");
    }
    if (vrs_monitor_update(NULL, 0.02f, &hover).level != VRS_LEVEL_INVALID ||
        vrs_monitor_update(&monitor, 0.02f, NULL).level != VRS_LEVEL_INVALID) {
        return fail("a null pointer gave a verdict");
    }
    /* A NaN measured thrust is flagged (bit 4, thrust not finite), not read as "use the mass". */
    if (init(&scratch, &config, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_OK) {
        return fail("a second init was refused");
    }
    VrsInputs nan_thrust = hover;
    nan_thrust.thrust_n = NAN;
    VrsOutputs o = vrs_monitor_update(&scratch, 0.02f, &nan_thrust);
    if (!(o.input_flags & (1u << 4)) || o.raw_level != VRS_LEVEL_INVALID) {
        return fail("a NaN thrust_n was not flagged");
    }

    unsigned int v[8];
    while (scanf("%x %x %x %x %x %x %x %x", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7]) == 8) {
        VrsInputs in = {
            .vx_m_s = from_hex(v[1]),
            .vz_m_s = from_hex(v[2]),
            .thrust_n = from_hex(v[3]),
            .mass_kg = from_hex(v[4]),
            .load_factor = from_hex(v[5]),
            .density_kg_m3 = from_hex(v[6]),
            .rotor_speed_rad_s = from_hex(v[7]),
        };
        VrsOutputs out = vrs_monitor_update(&monitor, from_hex(v[0]), &in);
        printf("%d %d %d %08x %08x %08x %08x %08x %d\n", (int)out.level, (int)out.raw_level, (int)out.input_flags,
               to_hex(out.warning.nu), to_hex(out.caution.nu), to_hex(out.caution.descent_margin_m_s),
               to_hex(out.warning.descent_margin_m_s), to_hex(out.eta), (int)out.johnson_2005_inside);
    }
    return 0;
}
