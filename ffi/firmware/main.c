/* C firmware image for QEMU mps2-an386 (Cortex-M4F), built by `host-sim target-bench` with
 * Debian's gcc-arm-none-eabi and newlib: no Rust in the image but libvrs_monitor_ffi.a (built
 * for thumbv7em-none-eabihf). The Dauphin monitor, initialised from the tables `host-sim boundary
 * --emit c` writes (ffi/tests/dauphin_tables.c), replays the canned profile (canned_profile.h,
 * written by target-bench from the crate vrs-canned). Output (semihosting, newlib's stdio), the
 * protocol of the Rust image host-sim/firmware:
 *   N <ticks>   SysTick ticks of vrs_monitor_init;
 *   O <ticks>   ticks of an empty measurement (subtracted from each update);
 *   U <i> <class> <ticks> <level> <nu_2> <nu_3> <margin_caution> <margin_warning>
 *               one update, the floats as hex bit patterns (a missing margin is `none`);
 *   S <bytes>   stack used by vrs_monitor_update below its caller's SP (records are buffered
 *               and printed afterwards, so formatting is not counted);
 *   SN <bytes>  stack used by vrs_monitor_init; E: end.
 * With -DVRS_BASELINE the same image without the monitor's calls, to measure the library's
 * share of flash. SysTick counts core clock ticks; under QEMU's -icount shift=10 one
 * instruction is 1024 ns of virtual time at a 25 MHz clock. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "canned_profile.h"
#include "vrs_monitor.h"

extern const VrsBoundaryTables VRS_BOUNDARY_TABLES;
extern uint32_t __stack_bottom;

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define RELOAD 0x00FFFFFFu
#define PAINT 0xA5A55A5Au

static volatile uint32_t wraps;

void SysTick_Handler(void) { wraps++; }

static inline uint32_t now(void) { return SYST_CVR; }

static uint32_t ticks24(uint32_t start, uint32_t end) { return (start - end) & RELOAD; }

static inline uintptr_t sp(void) {
    uintptr_t v;
    __asm volatile("mov %0, sp" : "=r"(v));
    return v;
}

/* Paints the stack region from its bottom to 256 bytes below the current SP (the margin covers
 * this function's own frame); returns that SP. */
static __attribute__((noinline)) uintptr_t paint_stack(void) {
    uintptr_t top = sp() - 256;
    for (volatile uint32_t *p = &__stack_bottom; (uintptr_t)p < top; p++) {
        *p = PAINT;
    }
    return top + 256;
}

/* Lowest address written since paint_stack. */
static __attribute__((noinline)) uintptr_t lowest_touched(void) {
    volatile uint32_t *p = &__stack_bottom;
    while ((uintptr_t)p < sp() && *p == PAINT) {
        p++;
    }
    return (uintptr_t)p;
}

static float from_bits(uint32_t u) {
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static uint32_t to_bits(float f) {
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

struct record {
    uint32_t cls, ticks, level, johnson_2005, nu_2, nu_3, caution, warning;
};

static struct record records[VRS_CANNED_LEN];
#ifndef VRS_BASELINE
static VrsMonitor monitor; /* caller-owned storage: counted as the library's RAM */
#endif

static void print_margin(uint32_t bits) {
    if (isnan(from_bits(bits))) {
        printf(" none");
    } else {
        printf(" %08lx", (unsigned long)bits);
    }
}

int main(void) {
    VrsInitError error;
    memset(&error, 0, sizeof error);
    uintptr_t sp_init = paint_stack();
    SYST_RVR = RELOAD;
    SYST_CVR = 0;
    SYST_CSR = 0x7u; /* core clock, interrupt on wrap, enabled */
    uint32_t w0 = wraps, t0 = now();
#ifndef VRS_BASELINE
    VrsConfig config = vrs_config_dauphin();
    uint32_t code = vrs_monitor_init(&monitor, &config, &VRS_BOUNDARY_TABLES, &error);
#else
    uint32_t code = VRS_INIT_OK;
#endif
    uint32_t t1 = now(), w1 = wraps;
    uintptr_t stack_init = sp_init - lowest_touched();
    if (code != VRS_INIT_OK) {
        printf("CONFIG ERROR %lu %s\n", (unsigned long)code, error.field);
        return 1;
    }
    uint64_t init_ticks = (uint64_t)(w1 - w0) * (RELOAD + 1u) + t0 - t1;
    if (init_ticks > UINT32_MAX) {
        printf("START-UP TOO LONG\n");
        return 1;
    }
    SYST_CSR = 0x5u; /* no more interrupts: the updates are shorter than a wrap */
    uint32_t a = now(), b = now();
    uint32_t overhead = ticks24(a, b);

    uintptr_t sp_update = paint_stack();
    for (uint32_t i = 0; i < VRS_CANNED_LEN; i++) {
        const uint32_t *s = vrs_canned[i].words;
        VrsInputs in = {from_bits(s[1]), from_bits(s[2]), s[3], from_bits(s[4]),
                        from_bits(s[5]), from_bits(s[6]), from_bits(s[7]), from_bits(s[8])};
        float dt = from_bits(s[0]);
        uint32_t t_a = now();
#ifndef VRS_BASELINE
        VrsOutputs o = vrs_monitor_update(&monitor, dt, &in);
#else
        VrsOutputs o;
        memset(&o, 0, sizeof o);
        o.warning.nu = dt + in.vz_m_s;
#endif
        uint32_t t_b = now();
        uint32_t ticks = ticks24(t_a, t_b);
        records[i] = (struct record){vrs_canned[i].cls,
                                     ticks > overhead ? ticks - overhead : 0,
                                     o.level,
                                     o.johnson_2005_inside,
                                     to_bits(o.warning.nu),
                                     to_bits(o.caution.nu),
                                     to_bits(o.caution.descent_margin_m_s),
                                     to_bits(o.warning.descent_margin_m_s)};
    }
    uintptr_t stack_update = sp_update - lowest_touched();

    printf("N %lu\n", (unsigned long)init_ticks);
    printf("O %lu\n", (unsigned long)overhead);
    for (uint32_t i = 0; i < VRS_CANNED_LEN; i++) {
        const struct record *r = &records[i];
        printf("U %lu %lu %lu %lu %lu %08lx %08lx", (unsigned long)i, (unsigned long)r->cls, (unsigned long)r->ticks,
               (unsigned long)r->level, (unsigned long)r->johnson_2005, (unsigned long)r->nu_2, (unsigned long)r->nu_3);
        print_margin(r->caution);
        print_margin(r->warning);
        printf("\n");
    }
    printf("S %lu\n", (unsigned long)stack_update);
    printf("SN %lu\n", (unsigned long)stack_init);
    printf("E\n");
    return 0;
}
