/*
 * swarmik/config.h - scalar type, compile-time limits and status codes.
 *
 * Every size in swarmik is fixed at compile time so that a caller can place
 * each state struct in static memory.  Override any limit on the compiler
 * command line, for example -DSWARMIK_MAX_JOINTS=8 -DSWARMIK_MAX_POP=64.
 *
 * The scalar type follows kissfft's kiss_fft_scalar: double by default,
 * float when SWARMIK_REAL_FLOAT is defined (the Makefile's REAL=float).
 */
#ifndef SWARMIK_CONFIG_H
#define SWARMIK_CONFIG_H

#include <stdint.h>

#define SWARMIK_VERSION "0.1.0"

#if defined(SWARMIK_REAL_FLOAT) && defined(SWARMIK_REAL_DOUBLE)
#error "define at most one of SWARMIK_REAL_FLOAT and SWARMIK_REAL_DOUBLE"
#endif

#ifdef SWARMIK_REAL_FLOAT
typedef float swarmik_real;
#define SWARMIK_REAL_NAME "float"
#define SWARMIK_REAL_EPSILON 1.1920929e-07f
#else
typedef double swarmik_real;
#define SWARMIK_REAL_NAME "double"
#define SWARMIK_REAL_EPSILON 2.2204460492503131e-16
#endif

/* A literal in the build's precision, so float builds do no double math. */
#define SWARMIK_R(x) ((swarmik_real)(x))

/* Most revolute joints in one robot model. */
#ifndef SWARMIK_MAX_JOINTS
#define SWARMIK_MAX_JOINTS 16
#endif

/* Most decision variables of one problem (joints for IK, D for benchmarks). */
#ifndef SWARMIK_MAX_DIM
#define SWARMIK_MAX_DIM 32
#endif

/* Most PSO particles, and most ABC colony members (NP = 2 x food sources). */
#ifndef SWARMIK_MAX_POP
#define SWARMIK_MAX_POP 320
#endif

/* Hard ceilings on the work of one solve, so every loop is bounded. */
#ifndef SWARMIK_MAX_ITERATIONS
#define SWARMIK_MAX_ITERATIONS 1000000L
#endif
#ifndef SWARMIK_MAX_EVALUATIONS
#define SWARMIK_MAX_EVALUATIONS 100000000L
#endif

#if SWARMIK_MAX_JOINTS < 1 || SWARMIK_MAX_DIM < 1 || SWARMIK_MAX_POP < 4
#error "swarmik limits must be positive (SWARMIK_MAX_POP at least 4)"
#endif
#if SWARMIK_MAX_DIM < SWARMIK_MAX_JOINTS
#error "SWARMIK_MAX_DIM must be at least SWARMIK_MAX_JOINTS"
#endif

/*
 * Status codes: zero is success, positive values are normal outcomes of a
 * step call, negative values are errors (as in jsmn).
 */
typedef enum swarmik_status {
    SWARMIK_OK = 0,          /* done what was asked; a step: more to do */
    SWARMIK_DONE = 1,        /* a step: the solve has finished */
    SWARMIK_EINVAL = -1,     /* a NULL pointer or a meaningless argument */
    SWARMIK_ETOOBIG = -2,    /* a size beyond a compile-time limit */
    SWARMIK_EBOUNDS = -3,    /* a lower bound above its upper bound */
    SWARMIK_ENOTFINITE = -4  /* a NaN or infinite number where one is needed */
} swarmik_status;

/*
 * Where a configuration check failed: the field (its name in the config
 * struct, e.g. "colony", "swarm.colony") and the rule it breaks, as text
 * (e.g. "even, 4..320").  Both point to constant strings; field is NULL when
 * the config pointer itself was NULL.
 */
typedef struct swarmik_config_fault {
    const char *field;
    const char *rule;
} swarmik_config_fault;

/* A short English name for a status code ("ok", "too big", ...). */
const char *swarmik_status_name(swarmik_status status);

#endif /* SWARMIK_CONFIG_H */
