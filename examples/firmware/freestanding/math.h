/*
 * math.h - the C99 prototypes swarmik uses, for toolchains without a C
 * library (riscv64-unknown-elf- as Debian ships it).  Declarations only:
 * the functions come from whatever libm the final image links.
 * Used by `make firmware-riscv`; never by a hosted or newlib build.
 */
#ifndef SWARMIK_FREESTANDING_MATH_H
#define SWARMIK_FREESTANDING_MATH_H

float sinf(float x);
float cosf(float x);
float atan2f(float y, float x);
float sqrtf(float x);
float fabsf(float x);
float expf(float x);
float powf(float x, float y);
double sin(double x);
double cos(double x);
double sqrt(double x);
double fabs(double x);
double exp(double x);
double pow(double x, double y);

#define HUGE_VALF (__builtin_huge_valf())
#define HUGE_VAL (__builtin_huge_val())

#endif
