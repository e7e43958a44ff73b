/*
 * startup.c - reset and fault handlers and the vector table of a Cortex-M4F
 * image, with no C library.
 *
 * Reset order matters: the FPU is off out of reset and the first floating-
 * point instruction would fault (UsageFault, escalated to HardFault), so
 * CPACR is written before anything that may touch a float register.  Then
 * .data is copied from its load address (newlib's rdimon crt0 does not do
 * this) and .bss is zeroed, and only then is main called.
 */
#include <stdint.h>
#include "semihost.h"

/* From the linker script. */
extern uint32_t __data_start[], __data_end[], __data_load[];
extern uint32_t __bss_start[], __bss_end[], __stack_top[];

int main(void);
void fw_reset(void);

/* Coprocessor Access Control Register: CP10 and CP11 (the FPU) full access. */
#define SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)
#define CPACR_FPU_FULL (0xFu << 20)

static void fpu_enable(void)
{
    SCB_CPACR |= CPACR_FPU_FULL;
    /* The write must complete before the next instruction that might use the FPU. */
    __asm__ volatile("dsb\n\tisb" ::: "memory");
}

/* An initialised variable lives in .data, loaded in flash and copied to RAM. */
#define DATA_CANARY 0x5a17c0deu
static volatile uint32_t data_canary = DATA_CANARY;

/* Words between two linker symbols, counted on addresses: comparing pointers
 * to different objects would be undefined in C. */
static uint32_t words(const uint32_t *start, const uint32_t *end)
{
    return (uint32_t)(((uintptr_t)end - (uintptr_t)start) / sizeof(uint32_t));
}

void fw_reset(void)
{
    uint32_t i, n;
    fpu_enable();
    /* Plain word loops (built with -fno-tree-loop-distribute-patterns: no memcpy). */
    n = words(__data_start, __data_end);
    for (i = 0; i < n; i++)
        __data_start[i] = __data_load[i];
    n = words(__bss_start, __bss_end);
    for (i = 0; i < n; i++)
        __bss_start[i] = 0;
    /* RAM starts zeroed under QEMU: only a working copy gives this value. */
    if (data_canary != DATA_CANARY) {
        fw_puts("swarmik-fw: .data was not copied\n");
        fw_exit(4);
    }
    fw_exit(main());
}

/* Any fault or unexpected interrupt: say so and end with a failure status. */
static void fw_fault(void)
{
    fw_puts("\nswarmik-fw: fault or unexpected interrupt\n");
    fw_exit(3);
}

/* 16 system exceptions (the first word is the initial stack pointer) + 32 IRQs (AN386). */
#define FW_VECTORS 48
typedef void (*fw_handler)(void);
struct fw_vector_table {
    uint32_t *initial_sp;
    fw_handler handler[FW_VECTORS - 1];
};

__attribute__((section(".vectors"), used))
static const struct fw_vector_table fw_vectors = {
    __stack_top,
    {
        fw_reset, /* 1 Reset */
        fw_fault, /* 2 NMI */
        fw_fault, /* 3 HardFault */
        fw_fault, /* 4 MemManage */
        fw_fault, /* 5 BusFault */
        fw_fault, /* 6 UsageFault */
        0, 0, 0, 0,
        fw_fault, /* 11 SVCall */
        fw_fault, /* 12 DebugMonitor */
        0,
        fw_fault, /* 14 PendSV */
        fw_fault, /* 15 SysTick */
        fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault,
        fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault,
        fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault,
        fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault, fw_fault,
    }
};
