/* Linker script of the C firmware image (ffi/firmware) for QEMU's mps2-an386 (Cortex-M4F):
 * code and constants in ZBT SSRAM1 at 0 (4 MiB, read as flash), data in SSRAM2/3 at
 * 0x20000000 (4 MiB). The top STACK_SIZE bytes of RAM are the stack, kept apart from the heap
 * (newlib's stdio allocates there) so that painting the stack cannot touch live data. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = 0x10000;
__stack_top = ORIGIN(RAM) + LENGTH(RAM);
__stack_bottom = __stack_top - STACK_SIZE;

ENTRY(Reset_Handler)

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > FLASH
  .text : { *(.text .text.*) } > FLASH
  .rodata : { *(.rodata .rodata.*) . = ALIGN(4); } > FLASH
  .ARM.exidx : { *(.ARM.exidx .ARM.exidx.* .gnu.linkonce.armexidx.*) } > FLASH
  _sidata = LOADADDR(.data);
  .data : { _sdata = .; *(.data .data.*) . = ALIGN(4); _edata = .; } > RAM AT > FLASH
  .bss (NOLOAD) : { _sbss = .; *(.bss .bss.*) *(COMMON) . = ALIGN(4); _ebss = .; } > RAM
  . = ALIGN(8);
  /* The heap starts here (newlib's _sbrk). */
  end = .;
  _end = .;
  __end__ = .;
  ASSERT(end < __stack_bottom, "static data overlaps the stack")
}
