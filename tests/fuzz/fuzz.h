/*
 * fuzz.h - what the fuzz targets share (tests/fuzz/fuzz_*.c).
 *
 * Each target defines LLVMFuzzerTestOneInput and is linked either with
 * libFuzzer (make fuzz, clang) or with replay.c (make test / make sanitize,
 * any compiler).  A target checks properties that must hold for every
 * input and calls fuzz_fail (abort) when one does not, so the fuzzer
 * reports it like a crash.
 */
#ifndef SWARMIK_FUZZ_H
#define SWARMIK_FUZZ_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The input as a read-only stream (fmemopen; an empty input reads as EOF). */
static inline FILE *fuzz_stream(const uint8_t *data, size_t size)
{
    static char none[1];
    /* "r" mode never writes to the buffer, so dropping const is safe. */
    return fmemopen(size > 0 ? (void *)(uintptr_t)data : none, size, "r");
}

/* A property does not hold: say which and abort, so the fuzzer keeps the input. */
#define fuzz_check(cond) \
    do { \
        if (!(cond)) { \
            fprintf(stderr, "%s:%d: property failed: %s\n", __FILE__, __LINE__, #cond); \
            abort(); \
        } \
    } while (0)

#endif
