/* Start-up of the C firmware image (ffi/firmware): the vector table, and the reset handler that
 * enables the FPU, copies .data, zeroes .bss, opens newlib's semihosting streams and runs main,
 * whose status leaves through semihosting (QEMU exits with it). */
#include <stdint.h>
#include <stdlib.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, __stack_top;
extern int main(void);
extern void initialise_monitor_handles(void);
void Reset_Handler(void);
void SysTick_Handler(void);

static void Default_Handler(void) {
    for (;;) {
    }
}

/* Initial SP, reset, then the exceptions up to SysTick (15): the SP a data pointer, the rest
 * handlers (a struct, so no object pointer is converted to a function pointer: ISO C). */
typedef void (*handler)(void);
struct vector_table {
    const uint32_t *initial_sp;
    handler exceptions[15];
};

__attribute__((section(".vectors"), used)) static const struct vector_table vectors = {
    &__stack_top,
    {
        Reset_Handler,
        Default_Handler, /* NMI */
        Default_Handler, /* HardFault */
        Default_Handler, /* MemManage */
        Default_Handler, /* BusFault */
        Default_Handler, /* UsageFault */
        0, 0, 0, 0,
        Default_Handler, /* SVCall */
        Default_Handler, /* DebugMonitor */
        0,
        Default_Handler, /* PendSV */
        SysTick_Handler,
    },
};

void Reset_Handler(void) {
    /* CPACR: full access to CP10 and CP11 (the single-precision FPU) before any float code. */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm volatile("dsb\n\tisb");
    for (uint32_t *s = &_sidata, *d = &_sdata; d < &_edata;) {
        *d++ = *s++;
    }
    for (uint32_t *d = &_sbss; d < &_ebss;) {
        *d++ = 0;
    }
    initialise_monitor_handles();
    exit(main());
}
