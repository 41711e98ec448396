/* Memory map of the MPS2 AN385 as QEMU models it (hw/arm/mps2.c):
 *   0x00000000 ZBT SSRAM1, 4 MiB: code and read-only data (the vector table
 *              must sit at 0, where the core fetches SP and PC at reset).
 *   0x20000000 ZBT SSRAM2&3, 4 MiB: data, bss and the stack.
 * There is deliberately no heap: the firmware never allocates, and leaving
 * `end`/_sbrk undefined turns any accidental malloc into a link error. */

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

SECTIONS
{
    .isr_vector : ALIGN(4)
    {
        KEEP(*(.isr_vector))
    } > CODE

    .text : ALIGN(4)
    {
        *(.text .text.*)
        *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
    } > CODE

    .rodata : ALIGN(4)
    {
        *(.rodata .rodata.*)
    } > CODE

    /* Present only if something was built with unwind tables. */
    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
    .ARM.exidx :
    {
        __exidx_start = .;
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
        __exidx_end = .;
    } > CODE

    /* Constructor tables, walked by Reset_Handler before main(). */
    .preinit_array : ALIGN(4)
    {
        __preinit_array_start = .;
        KEEP(*(.preinit_array))
        __preinit_array_end = .;
    } > CODE

    .init_array : ALIGN(4)
    {
        __init_array_start = .;
        KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
    } > CODE

    /* Kept for completeness; never run (the board exits via semihosting). */
    .fini_array : ALIGN(4)
    {
        KEEP(*(SORT_BY_INIT_PRIORITY(.fini_array.*)))
        KEEP(*(.fini_array))
    } > CODE

    /* Initialised data: linked to run in RAM, loaded into CODE, copied at reset. */
    .data : ALIGN(4)
    {
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > CODE
    _sidata = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(4)
    {
        _sbss = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM

    ASSERT(_ebss + _min_stack_size <= _estack, "RAM overflow: less than _min_stack_size left for the stack")
}
