/* Replays a profile through the C ABI (issue #15): reads one sample per line from stdin,
 *   dt vx vz thrust mass load_factor density rotor_speed
 * each an IEEE-754 single as 8 hex digits, and prints per sample
 *   level raw_level input_flags nu_warning nu_caution margin_caution margin_warning eta
 * (floats as hex bit patterns). Built and compared with the Rust monitor by
 * `host-sim c-replay`. Uses the Dauphin configuration and the ground-generated tables of
 * dauphin_tables.c. First checks three refusals: corrupted tables, a field out of range
 * (named), an update of a monitor whose init failed. */
#include <stdio.h>
#include <string.h>
#include "vrs_monitor.h"

extern const VrsBoundaryTables VRS_BOUNDARY_TABLES;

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

int main(void) {
    static VrsMonitor monitor; /* caller-owned storage, zeroed */
    VrsConfig config = vrs_config_dauphin();
    VrsInitError error;
    VrsInitCode code = vrs_monitor_init(&monitor, &config, &VRS_BOUNDARY_TABLES, &error);
    if (code != VrsInitCode_Ok) {
        fprintf(stderr, "init refused (%d): %s = %g, accepted [%g, %g]\n", (int)code, (const char *)error.field,
                (double)error.value, (double)error.min, (double)error.max);
        return 1;
    }
    /* Refusals, with the reason and the field named. */
    static VrsMonitor scratch;
    static VrsBoundaryTables bad;
    bad = VRS_BOUNDARY_TABLES;
    bad.warning[0].eta_entry[0] += 0.001f;
    if (vrs_monitor_init(&scratch, &config, &bad, &error) != VrsInitCode_TablesCorrupted) {
        fprintf(stderr, "corrupted tables were accepted\n");
        return 2;
    }
    VrsConfig wrong = config;
    wrong.nominal_mass_kg = -1.0f;
    if (vrs_monitor_init(&scratch, &wrong, &VRS_BOUNDARY_TABLES, &error) != VrsInitCode_OutOfRange ||
        strcmp((const char *)error.field, "nominal_mass_kg") != 0) {
        fprintf(stderr, "a negative mass was not refused by name\n");
        return 2;
    }
    VrsOutputs none = vrs_monitor_update(&scratch, 0.02f, NULL);
    if (none.level != VrsLevel_Invalid) {
        fprintf(stderr, "an uninitialised monitor gave a verdict\n");
        return 2;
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
        VrsOutputs o = vrs_monitor_update(&monitor, from_hex(v[0]), &in);
        printf("%d %d %d %08x %08x %08x %08x %08x\n", (int)o.level, (int)o.raw_level, (int)o.input_flags,
               to_hex(o.warning.nu), to_hex(o.caution.nu), to_hex(o.caution.descent_margin_m_s),
               to_hex(o.warning.descent_margin_m_s), to_hex(o.eta));
    }
    return 0;
}
