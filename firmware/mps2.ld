/* Linker script for the Arm MPS2 images as QEMU models them: mps2-an386
   (Cortex-M4F), mps2-an500 (Cortex-M7) and mps2-an385 (Cortex-M3); the
   Cortex-M0+ build (no QEMU board) links with it too. On all three QEMU maps
   4 MB of ZBT SSRAM1 at 0x00000000 (the code memory, "FLASH", the vector
   table at 0) and 4 MB of ZBT SSRAM2/3 at 0x20000000 (RAM); they differ only
   beyond what this image uses (the AN500's 16 MB PSRAM is at 0x60000000 and
   it has no block RAM; the AN385/AN386 have PSRAM at 0x21000000 and 16 KB of
   block RAM at 0x01000000: QEMU 7.2's `info mtree -f`).
   No heap: the image defines no heap region and no `end` symbol, so anything
   that pulls malloc (newlib's _sbrk) fails to link. */

ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* The main stack, at the top of the used RAM. The stack probe paints it. */
STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 8K;

SECTIONS
{
  .isr_vector ORIGIN(FLASH) :
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text :
  {
    *(.text .text.* .gnu.linkonce.t.*)
    *(.glue_7) *(.glue_7t)
    KEEP(*(.init)) KEEP(*(.fini))
  } > FLASH

  .rodata :
  {
    . = ALIGN(4);
    *(.rodata .rodata.* .gnu.linkonce.r.*)
    . = ALIGN(4);
  } > FLASH

  /* Unwind tables: the project builds without exceptions, but libgcc's objects
     may still carry index entries. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.* .gnu.linkonce.b.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_limit = .;
    . = . + STACK_SIZE;
    . = ALIGN(8);
    __stack_top = .;
  } > RAM

  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }

  .ARM.attributes 0 : { *(.ARM.attributes) }
}
