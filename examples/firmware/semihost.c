/* semihost.c - console output and exit through Arm semihosting (no libc). */
#include "semihost.h"

/* Operation numbers of the Arm semihosting specification. */
#define SYS_WRITE0 0x04          /* r1: NUL-terminated string */
#define SYS_EXIT 0x18            /* r1: reason code (32-bit Arm) */
#define SYS_EXIT_EXTENDED 0x20   /* r1: {reason, exit status} */
#define ADP_STOPPED_APPLICATION_EXIT 0x20026
#define ADP_STOPPED_RUNTIME_ERROR_UNKNOWN 0x20023

static long semihost(long op, const void *arg)
{
    register long r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

/* One line at a time: each semihosting call traps to the host, so batch them. */
static char line[128];
static int used;

void fw_flush(void)
{
    if (used == 0)
        return;
    line[used] = '\0';
    (void)semihost(SYS_WRITE0, line);
    used = 0;
}

static void put_char(char c)
{
    if (used == (int)sizeof line - 1)
        fw_flush();
    line[used++] = c;
    if (c == '\n')
        fw_flush();
}

void fw_puts(const char *s)
{
    int i;
    for (i = 0; s[i] != '\0' && i < 4096; i++)
        put_char(s[i]);
}

static void put_unsigned(unsigned long v, int min_digits)
{
    char digits[12];
    int n = 0;
    do {
        digits[n++] = (char)('0' + v % 10);
        v /= 10;
    } while ((v != 0 || n < min_digits) && n < (int)sizeof digits);
    while (n > 0)
        put_char(digits[--n]);
}

void fw_put_long(long v)
{
    if (v < 0) {
        put_char('-');
        put_unsigned(0UL - (unsigned long)v, 1);
    } else {
        put_unsigned((unsigned long)v, 1);
    }
}

static unsigned long pow10ul(int n)
{
    unsigned long p = 1;
    while (n-- > 0)
        p *= 10;
    return p;
}

/* Leaves |v|, after printing its sign; 0 when v is not a printable number. */
static int put_sign(float *v)
{
    if (*v != *v) {
        fw_puts("nan");
        return 0;
    }
    if (*v < 0) {
        put_char('-');
        *v = -*v;
    }
    if (*v > 4e9f) {
        fw_puts("inf");
        return 0;
    }
    return 1;
}

void fw_put_fixed(float v, int decimals)
{
    unsigned long ip, fp, scale;
    if (!put_sign(&v))
        return;
    decimals = decimals < 0 ? 0 : decimals > 7 ? 7 : decimals;
    scale = pow10ul(decimals);
    ip = (unsigned long)v;
    /* v - ip is exact in float; only the last digit is rounded. */
    fp = (unsigned long)((v - (float)ip) * (float)scale + 0.5f);
    if (fp >= scale) {
        ip++;
        fp -= scale;
    }
    put_unsigned(ip, 1);
    if (decimals > 0) {
        put_char('.');
        put_unsigned(fp, decimals);
    }
}

void fw_put_sci(float v, int digits)
{
    int e = 0;
    unsigned long m, top;
    if (!put_sign(&v))
        return;
    digits = digits < 1 ? 1 : digits > 7 ? 7 : digits;
    /* Scale into [1, 10); each step rounds by half an ulp, far below the digits shown. */
    while (v >= 10.0f && e < 40) {
        v /= 10.0f;
        e++;
    }
    while (v < 1.0f && v > 0.0f && e > -50) {
        v *= 10.0f;
        e--;
    }
    top = pow10ul(digits - 1);
    m = (unsigned long)(v * (float)top + 0.5f);
    if (m >= 10 * top) {
        m /= 10;
        e++;
    }
    put_unsigned(m / top, 1);
    if (digits > 1) {
        put_char('.');
        put_unsigned(m % top, digits - 1);
    }
    put_char('e');
    put_char(e < 0 ? '-' : '+');
    put_unsigned((unsigned long)(e < 0 ? -e : e), 2);
}

void fw_exit(int status)
{
    /* Kept static: the host reads the block after the trap, from our memory. */
    static long block[2];
    fw_flush();
    block[0] = ADP_STOPPED_APPLICATION_EXIT;
    block[1] = status;
    (void)semihost(SYS_EXIT_EXTENDED, block);
    /* A host without SYS_EXIT_EXTENDED: plain SYS_EXIT can still tell 0 from not 0. */
    (void)semihost(SYS_EXIT, (const void *)(status == 0 ? ADP_STOPPED_APPLICATION_EXIT
                                                        : ADP_STOPPED_RUNTIME_ERROR_UNKNOWN));
    for (;;) {
    }
}
