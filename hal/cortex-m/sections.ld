/* The sections of every Cortex-M board's image, INCLUDEd by its linker.ld
 * after its MEMORY (regions CODE and RAM), _estack (the top of the
 * full-descending stack) and _min_stack_size (what must stay free between
 * .bss and _estack). There is deliberately no heap: the firmware never
 * allocates, and leaving `end`/_sbrk undefined turns any accidental malloc
 * into a link error. */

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

    /* Constructor tables, walked by Reset_Handler (reset.cpp) before main(). */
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
