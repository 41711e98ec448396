/* Memory map of the MPS2 AN385 as QEMU models it (hw/arm/mps2.c):
 *   0x00000000 ZBT SSRAM1, 4 MiB: code and read-only data (the vector table
 *              must sit at 0, where the core fetches SP and PC at reset).
 *   0x20000000 ZBT SSRAM2&3, 4 MiB: data, bss and the stack.
 * The sections are every board's (hal/cortex-m/sections.ld, found through
 * the -L of ARM_LDFLAGS). */

ENTRY(Reset_Handler)

MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* Full-descending stack starting at the top of RAM. */
_estack = ORIGIN(RAM) + LENGTH(RAM);
/* Space that must stay free between .bss and the top of RAM. The control
 * images link with their own reserve (the Makefile's CONTROL_STACK_RESERVE,
 * which tests/target/check_budget.py holds against the call graph). */
PROVIDE(_min_stack_size = 64K);

INCLUDE sections.ld
