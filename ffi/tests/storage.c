/* The C ABI's storage contract, run by `host-sim c-replay` under valgrind memcheck (which must
 * report no error: an init that read the storage it is given, or an update that branched on
 * bytes nobody wrote, would be one). Each probe prints `ok <name>` or fails with exit status 2:
 *   - init on storage never written (malloc): init writes it and never reads it;
 *   - update before any init, on a zeroed static: no verdict, VRS_INPUT_MONITOR_NOT_INITIALISED;
 *   - update on garbage storage (every byte 0xA5): the same;
 *   - update on storage another layout or build marked (the mark's layout id changed, as
 *     `.noinit` RAM left by another firmware would hold): the same;
 *   - tables held in RAM corrupted after init (one word changed): the updates flag
 *     VRS_INPUT_TABLES_CORRUPTED within 2 x VRS_TABLE_WORDS updates of the change and give no
 *     verdict from then on; printed as `corrupted <word> after <updates>`. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vrs_monitor.h"

extern const VrsBoundaryTables VRS_BOUNDARY_TABLES;

static int fail(const char *what) {
    fprintf(stderr, "storage.c: %s\n", what);
    return 2;
}

static const VrsInputs HOVER = {0.0f, 0.0f, VRS_THRUST_WEIGHT, NAN, 3500.0f, 1.0f, 1.225f, 36.65f};

/* A verdict: the hover sample computed and classified (the level shown is Invalid while the
 * monitor warms up, VRS_INPUT_WARMING_UP; the raw level is the sample's). */
static int verdict(VrsOutputs o) {
    return o.raw_level == VRS_LEVEL_CLEAR && !isnan(o.eta) && !(o.input_flags & VRS_INPUT_MONITOR_NOT_INITIALISED);
}

/* No verdict, flagged: the storage holds no monitor. */
static int refused(VrsMonitor *m) {
    VrsOutputs o = vrs_monitor_update(m, 0.02f, &HOVER);
    return o.level == VRS_LEVEL_INVALID && o.input_flags == VRS_INPUT_MONITOR_NOT_INITIALISED && isnan(o.eta);
}

int main(void) {
    VrsConfig config = vrs_config_dauphin();
    VrsInitError error;

    /* Init on storage never written: valgrind reports any read of it. */
    VrsMonitor *fresh = malloc(sizeof *fresh);
    if (fresh == NULL) {
        return fail("no memory");
    }
    if (vrs_monitor_init(fresh, &config, &VRS_BOUNDARY_TABLES, &error) != VRS_INIT_OK) {
        return fail("init on fresh storage was refused");
    }
    VrsOutputs o = vrs_monitor_update(fresh, 0.02f, &HOVER);
    if (!verdict(o)) {
        return fail("the monitor init wrote into fresh storage gave no verdict");
    }
    printf("ok init on storage never written\n");

    static VrsMonitor zeroed;
    if (!refused(&zeroed)) {
        return fail("an update before init gave a verdict");
    }
    printf("ok update before init\n");

    VrsMonitor garbage;
    memset(&garbage, 0xA5, sizeof garbage);
    if (!refused(&garbage)) {
        return fail("garbage storage gave a verdict");
    }
    printf("ok garbage storage\n");

    /* Storage another build marked: this build's storage with another layout id. */
    VrsMonitor other;
    memcpy(&other, fresh, sizeof other);
    if (!verdict(vrs_monitor_update(&other, 0.02f, &HOVER))) {
        return fail("a byte copy of initialised storage was refused");
    }
    other.mark ^= 1u; /* the low 32 bits: the layout id */
    if ((uint32_t)(other.mark & 0xFFFFFFFFu) == vrs_layout_id() || !refused(&other)) {
        return fail("storage of another layout was accepted");
    }
    memcpy(&other, fresh, sizeof other);
    other.mark ^= (uint64_t)1u << 40; /* the magic */
    if (!refused(&other)) {
        return fail("storage with another magic was accepted");
    }
    printf("ok storage of another layout or build\n");

    /* Tables held in RAM, corrupted after init. */
    static VrsBoundaryTables ram;
    static VrsMonitor flying;
    memcpy(&ram, &VRS_BOUNDARY_TABLES, sizeof ram);
    if (vrs_monitor_init(&flying, &config, &ram, &error) != VRS_INIT_OK) {
        return fail("init with tables in RAM was refused");
    }
    for (int k = 0; k < 100; k++) {
        if (vrs_monitor_update(&flying, 0.02f, &HOVER).input_flags & VRS_INPUT_TABLES_CORRUPTED) {
            return fail("good tables were flagged corrupted");
        }
    }
    const unsigned word = 50; /* read by the running pass already: found by the next one */
    ram.words[word] ^= 0x00010000u;
    long found = -1;
    for (long k = 1; k <= 2L * VRS_TABLE_WORDS + 10; k++) {
        o = vrs_monitor_update(&flying, 0.02f, &HOVER);
        if (o.input_flags & VRS_INPUT_TABLES_CORRUPTED) {
            found = k;
            break;
        }
    }
    if (found < 0 || found > 2L * VRS_TABLE_WORDS) {
        return fail("a corruption after init was not flagged within 2 x VRS_TABLE_WORDS updates");
    }
    if (o.raw_level != VRS_LEVEL_INVALID || !isnan(o.eta)) {
        return fail("corrupted tables gave a verdict");
    }
    ram.words[word] ^= 0x00010000u; /* restored: still flagged (latched until init) */
    for (int k = 0; k < 2 * VRS_TABLE_WORDS; k++) {
        o = vrs_monitor_update(&flying, 0.02f, &HOVER);
    }
    if (!(o.input_flags & VRS_INPUT_TABLES_CORRUPTED) || o.level != VRS_LEVEL_INVALID) {
        return fail("the corruption flag was not latched");
    }
    printf("corrupted %u after %ld\n", word, found);
    free(fresh);
    return 0;
}
