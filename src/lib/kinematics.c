/* kinematics.c - forward kinematics in the standard DH convention (Eq. 1-3). */
#include "swarmik/kinematics.h"
#include "rmath.h"

/*
 * One joint of the position chain: p <- Rz(theta) (Rx(alpha) p + (a, 0, d)),
 * given cos and sin of theta.  DH twists are nearly always multiples of 90
 * degrees, for which robot.c stores cos/sin alpha exactly as 0 or +-1; the
 * two special cases skip multiplications by 0 and 1 that cannot change a
 * non-zero result (only the sign of an exact zero), so every path below gives
 * the same bits as the general formula.  This keeps the serial dependency
 * chain short: it, not the arithmetic, bounds the speed of position FK.
 */
static inline void chain_joint(const swarmik_robot *robot, int i, swarmik_real c, swarmik_real s,
                               swarmik_real *x, swarmik_real *y, swarmik_real *z)
{
    const swarmik_dh *j = &robot->joint[i];
    swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i];
    swarmik_real ux = *x + j->a, uy, uz;
    if (sa == 0) {
        uy = ca * *y;
        uz = ca * *z + j->d;
    } else if (ca == 0) {
        uy = -sa * *z;
        uz = sa * *y + j->d;
    } else {
        uy = ca * *y - sa * *z;
        uz = sa * *y + ca * *z + j->d;
    }
    *x = c * ux - s * uy;
    *y = s * ux + c * uy;
    *z = uz;
}

/* The chain from the end point back to the base, from cached cos/sin pairs. */
static inline void chain_cs(const swarmik_robot *robot, const swarmik_real cs[], swarmik_real p[3])
{
    swarmik_real x = 0, y = 0, z = 0;
    int i;
    /* cs[0 .. 2n-1] were filled for this robot->n; the analyzer assumes libm
     * calls may have changed robot->n in between. */
    for (i = robot->n - 1; i >= 0; i--)
        chain_joint(robot, i, cs[2 * i], cs[2 * i + 1], &x, &y, &z); /* NOLINT(clang-analyzer-core.CallAndMessage) */
    p[0] = x;
    p[1] = y;
    p[2] = z;
}

static inline void sincos_fast(swarmik_real x, swarmik_real *s, swarmik_real *c);

/* Reference path: libm's cos and sin of every joint, then the chain. */
void swarmik_fk_position(const swarmik_robot *robot, const swarmik_real q[], swarmik_real p[3])
{
    swarmik_real cs[2 * SWARMIK_MAX_JOINTS];
    swarmik_fk_trig(robot, q, cs);
    chain_cs(robot, cs, p);
}

void swarmik_fk_trig(const swarmik_robot *robot, const swarmik_real q[], swarmik_real cs[])
{
    int i;
    for (i = 0; i < robot->n; i++) {
        swarmik_real th = q[i] + robot->joint[i].theta_offset;
        cs[2 * i] = r_cos(th);
        cs[2 * i + 1] = r_sin(th);
    }
}

void swarmik_fk_trig_fast(const swarmik_robot *robot, const swarmik_real q[], swarmik_real cs[])
{
    int i;
    for (i = 0; i < robot->n; i++)
        sincos_fast(q[i] + robot->joint[i].theta_offset, &cs[2 * i + 1], &cs[2 * i]);
}

void swarmik_fk_position_cs(const swarmik_robot *robot, const swarmik_real cs[], swarmik_real p[3])
{
    chain_cs(robot, cs, p);
}

/* The chain with joint j's pair taken from pair[] instead of cs (a select, not a branch). */
void swarmik_fk_position_cs1(const swarmik_robot *robot, const swarmik_real cs[], int j,
                             const swarmik_real pair[2], swarmik_real p[3])
{
    swarmik_real x = 0, y = 0, z = 0;
    int i;
    for (i = robot->n - 1; i >= 0; i--) {
        const swarmik_real *t = (i == j) ? pair : &cs[2 * i];
        chain_joint(robot, i, t[0], t[1], &x, &y, &z);
    }
    p[0] = x;
    p[1] = y;
    p[2] = z;
}

void swarmik_fk_position_fast(const swarmik_robot *robot, const swarmik_real q[], swarmik_real p[3])
{
    swarmik_real cs[2 * SWARMIK_MAX_JOINTS];
    swarmik_fk_trig_fast(robot, q, cs);
    chain_cs(robot, cs, p);
}

/*
 * Fast sine and cosine together: one Cody-Waite reduction by pi/2 and the
 * minimax kernels of fdlibm (k_sin.c, k_cos.c; Sun Microsystems 1993) in
 * double, Cephes' sinf/cosf kernels (S. Moshier) in float.  Outside
 * +-SWARMIK_FAST_TRIG_RANGE, and for NaN or infinity, it falls back to libm.
 * tests/unit/test_fastfk.c measures the error against libm (bound in kinematics.h).
 */
#ifdef SWARMIK_REAL_FLOAT
#define FT_RANGE SWARMIK_R(4096)
#define FT_PIO2_1 SWARMIK_R(1.5703125)                /* 8 bits: k * it is exact */
#define FT_PIO2_2 SWARMIK_R(4.837512969970703125e-4)
#define FT_PIO2_3 SWARMIK_R(7.54978995489188216e-8)
static inline swarmik_real kernel_sin(swarmik_real r, swarmik_real z)
{
    return r + r * z * (SWARMIK_R(-1.6666654611e-1) +
                        z * (SWARMIK_R(8.3321608736e-3) + z * SWARMIK_R(-1.9515295891e-4)));
}
static inline swarmik_real kernel_cos(swarmik_real z)
{
    return SWARMIK_R(1) - SWARMIK_R(0.5) * z +
           z * z * (SWARMIK_R(4.166664568298827e-2) +
                    z * (SWARMIK_R(-1.388731625493765e-3) + z * SWARMIK_R(2.443315711809948e-5)));
}
#else
#define FT_RANGE SWARMIK_R(65536)
#define FT_PIO2_1 1.57079632673412561417e+00   /* first 33 bits of pi/2 */
#define FT_PIO2_2 6.07710050630396597660e-11   /* next 33 bits */
#define FT_PIO2_3 2.02226624879595063154e-21   /* pi/2 - PIO2_1 - PIO2_2 */
static inline double kernel_sin(double r, double z)
{
    double v = z * r;
    double t = 8.33333333332248946124e-03 +
               z * (-1.98412698298579493134e-04 +
                    z * (2.75573137070700676789e-06 +
                         z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)));
    return r + v * (-1.66666666666666324348e-01 + z * t);
}
static inline double kernel_cos(double z)
{
    double t = z * (4.16666666666666019037e-02 +
                    z * (-1.38888888888741095749e-03 +
                         z * (2.48015872894767294178e-05 +
                              z * (-2.75573143513906633035e-07 +
                                   z * (2.08757232129817482790e-09 +
                                        z * -1.13596475577881948265e-11)))));
    double hz = 0.5 * z, w = 1.0 - hz;
    return w + (((1.0 - w) - hz) + z * t);
}
#endif
#define FT_2OPI SWARMIK_R(6.36619772367581343076e-01)
#ifdef SWARMIK_REAL_FLOAT
#define FT_SHIFTER SWARMIK_R(12582912.0) /* 1.5 * 2^23 */
#else
#define FT_SHIFTER 6755399441055744.0   /* 1.5 * 2^52 */
#endif

/*
 * No data-dependent branches (joint angles are random in a swarm, so a
 * branch on the sign or the quadrant mispredicts half the time): k is
 * rounded with the 1.5 * 2^52 shifter (needs IEEE round-to-nearest, no
 * -ffast-math), the quadrant swaps sin and cos through a two-slot table and
 * the signs are products with exactly +-1.
 */
static inline void sincos_fast(swarmik_real x, swarmik_real *s, swarmik_real *c)
{
    swarmik_real fk, r, z, t[2], sgn_s, sgn_c;
    unsigned long k;
    if (!(x >= -FT_RANGE && x <= FT_RANGE)) {
        *s = r_sin(x);
        *c = r_cos(x);
        return;
    }
    fk = (x * FT_2OPI + FT_SHIFTER) - FT_SHIFTER;
    k = (unsigned long)(long)fk;
    r = ((x - fk * FT_PIO2_1) - fk * FT_PIO2_2) - fk * FT_PIO2_3;
    z = r * r;
    t[0] = kernel_sin(r, z);
    t[1] = kernel_cos(z);
    sgn_s = (swarmik_real)(1 - (int)(k & 2u));
    sgn_c = (swarmik_real)(1 - (int)((k + 1u) & 2u));
    *s = sgn_s * t[k & 1u];
    *c = sgn_c * t[(k & 1u) ^ 1u];
}

void swarmik_sincos_fast(swarmik_real x, swarmik_real *s, swarmik_real *c)
{
    sincos_fast(x, s, c);
}

/* The top three rows of joint i's transform, Eq. 1. */
static void joint_transform(const swarmik_robot *robot, int i, swarmik_real qi, swarmik_real A[12])
{
    const swarmik_dh *j = &robot->joint[i];
    swarmik_real th = qi + j->theta_offset;
    swarmik_real c = r_cos(th), s = r_sin(th);
    swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i];
    A[0] = c;  A[1] = -s * ca; A[2] = s * sa;   A[3] = j->a * c;
    A[4] = s;  A[5] = c * ca;  A[6] = -c * sa;  A[7] = j->a * s;
    A[8] = 0;  A[9] = sa;      A[10] = ca;      A[11] = j->d;
}

/* T <- T * A for affine 3x4 matrices (the last row 0 0 0 1 implied). */
static void affine_mul(swarmik_real T[12], const swarmik_real A[12])
{
    swarmik_real R[12];
    int r, c;
    for (r = 0; r < 3; r++) {
        const swarmik_real *t = &T[4 * r];
        for (c = 0; c < 4; c++)
            R[4 * r + c] = t[0] * A[c] + t[1] * A[4 + c] + t[2] * A[8 + c];
        R[4 * r + 3] += t[3];
    }
    for (r = 0; r < 12; r++)
        T[r] = R[r];
}

static void affine_identity(swarmik_real T[12])
{
    int r;
    for (r = 0; r < 12; r++)
        T[r] = (r % 5 == 0) ? SWARMIK_R(1) : SWARMIK_R(0);
}

void swarmik_fk_pose(const swarmik_robot *robot, const swarmik_real q[], swarmik_real pose[16])
{
    swarmik_real T[12], A[12];
    int i;
    affine_identity(T);
    for (i = 0; i < robot->n; i++) {
        joint_transform(robot, i, q[i], A);
        affine_mul(T, A);
    }
    for (i = 0; i < 12; i++)
        pose[i] = T[i];
    pose[12] = 0;
    pose[13] = 0;
    pose[14] = 0;
    pose[15] = 1;
}

void swarmik_fk_frames(const swarmik_robot *robot, const swarmik_real q[], swarmik_real origin[][3])
{
    swarmik_real T[12], A[12];
    int i;
    affine_identity(T);
    origin[0][0] = origin[0][1] = origin[0][2] = 0;
    for (i = 0; i < robot->n; i++) {
        joint_transform(robot, i, q[i], A);
        affine_mul(T, A);
        origin[i + 1][0] = T[3];
        origin[i + 1][1] = T[7];
        origin[i + 1][2] = T[11];
    }
}

swarmik_real swarmik_distance(const swarmik_real a[3], const swarmik_real b[3])
{
    swarmik_real dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return r_sqrt(dx * dx + dy * dy + dz * dz);
}
