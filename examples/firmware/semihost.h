/*
 * semihost.h - console output and exit through Arm semihosting.
 *
 * Semihosting hands a request to the debugger (here QEMU with
 * -semihosting-config enable=on) through `bkpt 0xAB`: no UART driver, no
 * libc.  On a board without a debugger attached the bkpt faults, so a real
 * product replaces these functions with its own UART or RTT output.
 */
#ifndef SWARMIK_FW_SEMIHOST_H
#define SWARMIK_FW_SEMIHOST_H

/* Text to the host console; output is buffered until '\n' or fw_flush. */
void fw_puts(const char *s);
void fw_put_long(long v);
/* v with `decimals` digits after the point, rounded (|v| < 4e9). */
void fw_put_fixed(float v, int decimals);
/* v as d.ddde-XX with `digits` significant digits (1..7). */
void fw_put_sci(float v, int digits);
void fw_flush(void);

/* End the program: SYS_EXIT_EXTENDED, so the host sees `status` as QEMU's exit status. */
void fw_exit(int status);

#endif
