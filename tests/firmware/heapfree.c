/*
 * heapfree.c - the rest of the heap-free link check (make firmware-check).
 *
 * The check links every swarmik object with -nostdlib against libm and
 * libgcc alone, so any call into the C library (malloc, printf, exit,
 * memcpy, ...) is an undefined reference and fails the link.  This file
 * supplies only what is not swarmik's to supply:
 *  - an entry point, so the linker has one;
 *  - __errno, which newlib's libm calls to set errno on a range error (expf,
 *    used by the Ackley benchmark function).  swarmik never reads errno.
 */
int *__errno(void);
void _start(void);

static int errno_value;

int *__errno(void)
{
    return &errno_value;
}

void _start(void)
{
    for (;;) {
    }
}
