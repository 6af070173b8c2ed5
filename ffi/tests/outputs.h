/* Shared by the C ABI's test programs (C17 and C++17): one sample's inputs read from a line of
 * hex words, and the outputs printed in the schema's order (vrs_monitor::schema::OUTPUTS), so
 * `host-sim c-replay` compares every output with the Rust monitor's. */
#ifndef VRS_TEST_OUTPUTS_H
#define VRS_TEST_OUTPUTS_H

#include <stdio.h>
#include <string.h>

#include "vrs_monitor.h"

static float vrs_test_float(unsigned int u) {
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static unsigned int vrs_test_bits(float f) {
    unsigned int u;
    memcpy(&u, &f, sizeof u);
    return u;
}

/* One line `dt vx vz thrust_source thrust_n mass_kg load_factor density rotor_speed`, each
 * 32-bit word in hex (floats as their IEEE-754 bits, the source as an integer). Returns 1 when
 * a sample was read. */
static int vrs_test_read(FILE *in, float *dt, VrsInputs *x) {
    unsigned int v[9];
    if (fscanf(in, "%x %x %x %x %x %x %x %x %x", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8]) != 9) {
        return 0;
    }
    *dt = vrs_test_float(v[0]);
    x->vx_m_s = vrs_test_float(v[1]);
    x->vz_m_s = vrs_test_float(v[2]);
    x->thrust_source = v[3];
    x->thrust_n = vrs_test_float(v[4]);
    x->mass_kg = vrs_test_float(v[5]);
    x->load_factor = vrs_test_float(v[6]);
    x->density_kg_m3 = vrs_test_float(v[7]);
    x->rotor_speed_rad_s = vrs_test_float(v[8]);
    return 1;
}

static void vrs_test_criterion(FILE *out, const VrsCriterion *c) {
    fprintf(out, " %08x %08x %08x %08x %08x %08x %u %u", vrs_test_bits(c->nu), vrs_test_bits(c->eta_plus_nu),
            vrs_test_bits(c->one_plus_nu_eta), vrs_test_bits(c->z_w_per_s), vrs_test_bits(c->descent_margin_m_s),
            vrs_test_bits(c->forward_speed_to_exit_m_s), (unsigned)c->status, (unsigned)c->inside);
}

/* Every output in the schema's order: levels, flags and booleans in decimal, floats as their
 * bits in hex. */
static void vrs_test_print(FILE *out, const VrsOutputs *o) {
    fprintf(out, "%u %u %lu %08x %08x %08x %08x %08x %08x", (unsigned)o->level, (unsigned)o->raw_level,
            (unsigned long)o->input_flags, vrs_test_bits(o->eta), vrs_test_bits(o->mu_bar), vrs_test_bits(o->v_h_m_s),
            vrs_test_bits(o->ct), vrs_test_bits(o->vz_rate_m_s2), vrs_test_bits(o->time_to_warning_s));
    vrs_test_criterion(out, &o->warning);
    vrs_test_criterion(out, &o->caution);
    fprintf(out, " %u\n", (unsigned)o->johnson_2005_inside);
}

#endif
