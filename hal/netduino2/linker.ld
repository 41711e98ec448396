/* Memory map of the STM32F205RF on the netduino2 (RM0033, section 2.3; QEMU
 * hw/arm/stm32f205_soc.c):
 *   0x08000000 flash, 1 MiB: code and read-only data, the vector table
 *              first (the chip aliases flash at 0, where the core fetches
 *              SP and PC at reset).
 *   0x20000000 SRAM, 128 KiB: data, bss and the stack.
 * The sections are every board's (hal/cortex-m/sections.ld, found through
 * the -L of the link line). */

ENTRY(Reset_Handler)

MEMORY
{
    CODE (rx)  : ORIGIN = 0x08000000, LENGTH = 1M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

/* Full-descending stack starting at the top of RAM. */
_estack = ORIGIN(RAM) + LENGTH(RAM);
/* Space that must stay free between .bss and the top of RAM: the stack
 * painting span (cortex-m/stack_paint.hpp) and more. */
PROVIDE(_min_stack_size = 32K);

INCLUDE sections.ld
