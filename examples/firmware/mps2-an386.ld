/*
 * mps2-an386.ld - memory map of the Arm MPS2 board with the AN386 FPGA image
 * (Cortex-M4F), as QEMU's `-M mps2-an386` models it (hw/arm/mps2.c, the
 * same map as AN385):
 *
 *   0x00000000 .. 0x003fffff  ZBT SSRAM1, 4 MiB: vector table, code, constants,
 *                             and the load image of .data (QEMU loads the ELF here)
 *   0x20000000 .. 0x203fffff  ZBT SSRAM2&3, 4 MiB: .data, .bss, stack
 *
 * On a board with flash the first region is the flash: nothing here relies on
 * it being writable.  .data is placed in RAM but loaded after .text, so the
 * startup code copies it, as it must on real hardware.
 */
MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(fw_reset)

/* Main stack: the solvers use a few hundred bytes; 8 KiB leaves room for the caller. */
STACK_SIZE = 8K;

SECTIONS
{
    /* The core reads the initial SP and the reset vector from address 0 (VTOR = 0). */
    .vectors ORIGIN(CODE) :
    {
        KEEP(*(.vectors))
    } > CODE

    .text :
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > CODE

    /* Unwind tables libgcc may carry; kept so the link does not complain. */
    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > CODE

    .data : ALIGN(4)
    {
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > CODE
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(4)
    {
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM

    .stack (NOLOAD) : ALIGN(8)
    {
        . += STACK_SIZE;
        __stack_top = .;
    } > RAM
}
