/*
 * test_model.c - the general robot model (robot.h): base and tool
 * transforms, fixed transforms before joints, prismatic, unlimited and
 * modified-DH joints, checked against plain 4x4 matrix products written
 * here in double (elementary rotations and translations, multiplied in the
 * order the conventions state), not against the library's own formulas.
 */
#include <math.h>
#include <string.h>
#include "suites.h"
#include "../../src/lib/refine_fold.h"

#define PI 3.14159265358979323846

typedef double m4[4][4];

static void m_id(m4 m)
{
    int r, c;
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++)
            m[r][c] = r == c;
}

static void m_mul(m4 a, m4 b) /* a <- a b */
{
    m4 t;
    int r, c, k;
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++) {
            t[r][c] = 0;
            for (k = 0; k < 4; k++)
                t[r][c] += a[r][k] * b[k][c];
        }
    memcpy(a, t, sizeof t);
}

static void rot(m4 a, int axis, double t) /* a <- a R_axis(t) */
{
    m4 m;
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m_id(m);
    m[i][i] = cos(t);
    m[i][j] = -sin(t);
    m[j][i] = sin(t);
    m[j][j] = cos(t);
    m_mul(a, m);
}

static void trans(m4 a, double x, double y, double z)
{
    m4 m;
    m_id(m);
    m[0][3] = x;
    m[1][3] = y;
    m[2][3] = z;
    m_mul(a, m);
}

/* a <- a Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll) */
static void rpy(m4 a, double x, double y, double z, double r, double p, double yw)
{
    trans(a, x, y, z);
    rot(a, 2, yw);
    rot(a, 1, p);
    rot(a, 0, r);
}

static void to12(m4 m, swarmik_real T[12])
{
    int r, c;
    for (r = 0; r < 3; r++)
        for (c = 0; c < 4; c++)
            T[4 * r + c] = (swarmik_real)m[r][c];
}

static void set_row(swarmik_joint_def *j, double a, double alpha, double d, double th, double lo,
                    double hi, unsigned kind)
{
    j->dh.a = (swarmik_real)a;
    j->dh.alpha = (swarmik_real)alpha;
    j->dh.d = (swarmik_real)d;
    j->dh.theta_offset = (swarmik_real)th;
    j->dh.qmin = (swarmik_real)lo;
    j->dh.qmax = (swarmik_real)hi;
    j->kind = kind;
}

/*
 * A 5-joint robot with every feature: base, a P before joint 3, standard
 * revolute, standard prismatic, modified revolute, modified prismatic,
 * an unlimited joint, and a tool.
 */
static void mixed_def(swarmik_robot_def *def)
{
    m4 m;
    memset(def, 0, sizeof *def);
    def->n = 5;
    def->has_base = 1;
    m_id(m);
    rpy(m, 0.1, -0.2, 0.3, 0.4, -0.5, 0.6);
    to12(m, def->base);
    def->has_tool = 1;
    m_id(m);
    rpy(m, 0.01, 0.02, 0.15, PI / 2, 0.1, -0.3);
    to12(m, def->tool);
    set_row(&def->joint[0], 0.3, -PI / 2, 0.4, 0.1, -2, 2, 0);
    set_row(&def->joint[1], 0.05, 0.7, 0.2, 0.3, -0.1, 0.5, SWARMIK_JOINT_PRISMATIC);
    set_row(&def->joint[2], 0.25, PI / 2, 0.1, -0.2, 0, 0, SWARMIK_JOINT_MODIFIED |
                                                         SWARMIK_JOINT_UNLIMITED | SWARMIK_JOINT_PRE);
    m_id(m);
    rpy(m, 0.0, 0.12, -0.07, -0.3, 0.9, 1.7);
    to12(m, def->joint[2].pre);
    set_row(&def->joint[3], 0.2, -0.4, 0.3, 0.5, -0.2, 0.3,
            SWARMIK_JOINT_MODIFIED | SWARMIK_JOINT_PRISMATIC);
    set_row(&def->joint[4], 0.1, 0.0, 0.05, 0.0, -2, 2, 0);
}

/* The reference: B, then per joint P_i and A_i by its convention, then E. */
static void reference(const swarmik_robot_def *def, const double q[], m4 T)
{
    int i, r, c;
    m_id(T);
    if (def->has_base) {
        m4 b;
        m_id(b);
        for (r = 0; r < 3; r++)
            for (c = 0; c < 4; c++)
                b[r][c] = (double)def->base[4 * r + c];
        m_mul(T, b);
    }
    for (i = 0; i < def->n; i++) {
        const swarmik_joint_def *j = &def->joint[i];
        double th = (double)j->dh.theta_offset, d = (double)j->dh.d;
        if (j->kind & SWARMIK_JOINT_PRE) {
            m4 p;
            m_id(p);
            for (r = 0; r < 3; r++)
                for (c = 0; c < 4; c++)
                    p[r][c] = (double)j->pre[4 * r + c];
            m_mul(T, p);
        }
        if (j->kind & SWARMIK_JOINT_PRISMATIC)
            d += q[i];
        else
            th += q[i];
        if (j->kind & SWARMIK_JOINT_MODIFIED) {
            rot(T, 0, (double)j->dh.alpha);
            trans(T, (double)j->dh.a, 0, 0);
            rot(T, 2, th);
            trans(T, 0, 0, d);
        } else {
            rot(T, 2, th);
            trans(T, 0, 0, d);
            trans(T, (double)j->dh.a, 0, 0);
            rot(T, 0, (double)j->dh.alpha);
        }
    }
    if (def->has_tool) {
        m4 e;
        m_id(e);
        for (r = 0; r < 3; r++)
            for (c = 0; c < 4; c++)
                e[r][c] = (double)def->tool[4 * r + c];
        m_mul(T, e);
    }
}

START_TEST(general_chain_matches_matrix_products)
{
    static swarmik_robot_def def;
    static swarmik_robot r;
    static const double qs[3][5] = {
        {0, 0, 0, 0, 0}, {0.3, 0.2, -2.5, 0.1, 1.0}, {-1.9, -0.05, 3.0, -0.15, -0.4}};
    swarmik_real q[5], pose[16], p[3], pf[3], frames[6][12], axis[5][3], point[5][3], T12[12];
    int k, i, r0;
    mixed_def(&def);
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_OK);
    ck_assert_int_eq(r.general, 1);
    ck_assert(r.joint[2].qmin == -(swarmik_real)PI && r.joint[2].qmax == (swarmik_real)PI);
    for (k = 0; k < 3; k++) {
        m4 T;
        for (i = 0; i < 5; i++)
            q[i] = (swarmik_real)qs[k][i];
        reference(&def, qs[k], T);
        swarmik_fk_pose(&r, q, pose);
        swarmik_fk_position(&r, q, p);
        swarmik_fk_position_fast(&r, q, pf);
        swarmik_fk_frame_poses(&r, q, frames);
        swarmik_fk_axes(&r, q, T12, axis, point);
        for (r0 = 0; r0 < 3; r0++) {
            int c;
            for (c = 0; c < 4; c++) {
                ck_near(pose[4 * r0 + c], T[r0][c], TOL_POS);
                ck_near(frames[5][4 * r0 + c], T[r0][c], TOL_POS);
                ck_near(T12[4 * r0 + c], T[r0][c], TOL_POS);
            }
            ck_near(p[r0], T[r0][3], TOL_POS);
            ck_near(pf[r0], T[r0][3], 4 * TOL_POS);
            ck_near(frames[0][4 * r0 + 3], def.base[4 * r0 + 3], 0);
        }
        /* each joint axis by finite differences of the reference: a revolute
         * joint's velocity is axis x (p - point), a prismatic one's axis */
        for (i = 0; i < 5; i++) {
            double qd[5], h = 1e-6, v[3], w[3];
            m4 Tp, Tm;
            memcpy(qd, qs[k], sizeof qd);
            qd[i] += h;
            reference(&def, qd, Tp);
            qd[i] -= 2 * h;
            reference(&def, qd, Tm);
            for (r0 = 0; r0 < 3; r0++)
                v[r0] = (Tp[r0][3] - Tm[r0][3]) / (2 * h);
            if (def.joint[i].kind & SWARMIK_JOINT_PRISMATIC) {
                for (r0 = 0; r0 < 3; r0++)
                    w[r0] = (double)axis[i][r0];
            } else {
                double dx = T[0][3] - (double)point[i][0], dy = T[1][3] - (double)point[i][1];
                double dz = T[2][3] - (double)point[i][2];
                w[0] = (double)axis[i][1] * dz - (double)axis[i][2] * dy;
                w[1] = (double)axis[i][2] * dx - (double)axis[i][0] * dz;
                w[2] = (double)axis[i][0] * dy - (double)axis[i][1] * dx;
            }
            for (r0 = 0; r0 < 3; r0++)
                ck_near(w[r0], v[r0], 1e-4);
        }
    }
}
END_TEST

/*
 * The LM's folded pass (refine_fold.h) on the mixed chain made all revolute
 * (base, tool, a P_i, modified and standard DH, a URDF-style bare joint
 * after a P_i): the end transform, every axis and point as the reference
 * products'; a prismatic joint leaves the chain unfolded (n = 0).
 */
START_TEST(folded_pass_matches_matrix_products)
{
    static swarmik_robot_def def;
    static swarmik_robot r;
    static swarmik_fold f;
    static const double qs[3][5] = {
        {0, 0, 0, 0, 0}, {0.3, 0.2, -2.5, 0.1, 1.0}, {-1.9, -0.05, 3.0, -0.15, -0.4}};
    swarmik_real q[5], T12[12], Tp[12], axis[5][3], point[5][3], ax2[5][3], pt2[5][3];
    m4 m;
    int k, i, c;
    mixed_def(&def);
    swarmik_robot_build(&r, &def);
    swarmik_fold_build(&f, &r);
    ck_assert_int_eq(f.n, 0); /* prismatic joints: not folded */
    def.joint[1].kind = 0;
    def.joint[3].kind = SWARMIK_JOINT_MODIFIED;
    def.joint[4].kind = SWARMIK_JOINT_PRE; /* a bare rotation after a fixed frame */
    def.joint[4].dh.a = 0;
    def.joint[4].dh.d = 0;
    m_id(m);
    rpy(m, 0.02, -0.03, 0.11, PI / 2, 0, PI);
    to12(m, def.joint[4].pre);
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_OK);
    swarmik_fold_build(&f, &r);
    ck_assert_int_eq(f.n, 5);
    for (k = 0; k < 3; k++) {
        m4 T;
        for (i = 0; i < 5; i++)
            q[i] = (swarmik_real)qs[k][i];
        reference(&def, qs[k], T);
        swarmik_fold_pass(&f, &r, q, 1, T12, axis, point);
        swarmik_fk_axes(&r, q, Tp, ax2, pt2);
        for (i = 0; i < 3; i++) {
            for (c = 0; c < 4; c++)
                ck_near(T12[4 * i + c], T[i][c], 4 * TOL_POS);
        }
        for (i = 0; i < 5; i++)
            for (c = 0; c < 3; c++) {
                ck_near(axis[i][c], ax2[i][c], 4 * TOL_POS);
                ck_near(point[i][c], pt2[i][c], 4 * TOL_POS);
            }
    }
    swarmik_fold_pass(&f, &r, q, 0, Tp, ax2, pt2); /* the position pass: the end point alone */
    for (i = 0; i < 3; i++)
        ck_near(Tp[4 * i + 3], T12[4 * i + 3], 0);
}
END_TEST

/* The largest distance from c of the reference FK over random joint vectors within the limits. */
static double sampled_reach(const swarmik_robot_def *def, const swarmik_robot *r, const swarmik_real c[3])
{
    swarmik_rng rng;
    double q[SWARMIK_MAX_JOINTS], far = 0;
    int k, i;
    swarmik_rng_seed(&rng, 17, 3);
    for (k = 0; k < 5000; k++) {
        m4 T;
        double dx, dy, dz;
        for (i = 0; i < def->n; i++)
            q[i] = k == 0 ? 0 : (double)swarmik_rng_range(&rng, r->joint[i].qmin, r->joint[i].qmax);
        reference(def, q, T);
        dx = T[0][3] - (double)c[0], dy = T[1][3] - (double)c[1], dz = T[2][3] - (double)c[2];
        far = fmax(far, sqrt(dx * dx + dy * dy + dz * dz));
    }
    return far;
}

/*
 * swarmik_robot_reach on general chains: sound (no sampled end point beyond
 * it) whatever joint 1 is, and on a chain worked by hand exactly the
 * stretched arm: base (1, 2, 3), joint 1 revolute with d 0.5 and a 0.2, P_2
 * a translation of 0.3 along joint 1's axis, joint 2 with a 0.4, a tool
 * 0.1 along x: center (1, 2, 3.8), radius 0.2 + 0.4 + 0.1.
 */
START_TEST(reach_of_general_chains)
{
    static swarmik_robot_def def;
    static swarmik_robot r;
    swarmik_real c[3], radius;
    m4 m;
    int v;
    for (v = 0; v < 3; v++) {
        mixed_def(&def);
        if (v == 1) { /* joint 1 modified, with a P_1 of its own */
            def.joint[0].kind = SWARMIK_JOINT_MODIFIED | SWARMIK_JOINT_PRE;
            m_id(m);
            rpy(m, 0.2, 0.1, -0.3, 0.5, 0.2, -0.7);
            to12(m, def.joint[0].pre);
        }
        if (v == 2) /* joint 1 prismatic: nothing of its translation is fixed */
            def.joint[0].kind = SWARMIK_JOINT_PRISMATIC;
        ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_OK);
        swarmik_robot_reach(&r, c, &radius);
        ck_assert_msg(sampled_reach(&def, &r, c) <= (double)radius, "variant %d: beyond %g", v,
                      (double)radius);
    }
    memset(&def, 0, sizeof def);
    def.n = 2;
    def.has_base = def.has_tool = 1;
    m_id(m);
    trans(m, 1, 2, 3);
    to12(m, def.base);
    m_id(m);
    trans(m, 0.1, 0, 0);
    to12(m, def.tool);
    set_row(&def.joint[0], 0.2, 0, 0.5, 0, -3, 3, 0);
    set_row(&def.joint[1], 0.4, 0, 0, 0, -3, 3, SWARMIK_JOINT_PRE);
    m_id(m);
    trans(m, 0, 0, 0.3);
    to12(m, def.joint[1].pre);
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_OK);
    swarmik_robot_reach(&r, c, &radius);
    ck_near(c[0], 1, TOL_POS);
    ck_near(c[1], 2, TOL_POS);
    ck_near(c[2], 3.8, TOL_POS);
    /* the slack: a few ulps a term, and in float the 1e-5 rotations may stretch by */
    ck_near(radius, 0.7, (double)SWARMIK_REAL_EPSILON > 1e-10 ? 5e-4 : 1e-6);
    ck_assert((double)radius >= 0.7 * (1 - 1e-12));
    ck_near(sampled_reach(&def, &r, c), 0.7, 1e-6); /* q = 0 stretches it */
}
END_TEST

START_TEST(refine_on_general_chain)
{
    static swarmik_robot_def def;
    static swarmik_robot r;
    swarmik_refine_config cfg;
    swarmik_refine_result res;
    swarmik_real q[5] = {SWARMIK_R(0.4), SWARMIK_R(0.25), SWARMIK_R(2.9), SWARMIK_R(-0.1),
                         SWARMIK_R(0.7)};
    swarmik_real start[5] = {0, 0, SWARMIK_R(-2.9), 0, 0}, target[3];
    int i;
    mixed_def(&def);
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_OK);
    swarmik_fk_position(&r, q, target);
    swarmik_refine_config_default(&cfg);
    cfg.max_iterations = 200;
    ck_assert_int_eq(swarmik_refine(&r, target, start, &cfg, &res), SWARMIK_OK);
#ifdef SWARMIK_REAL_FLOAT
    ck_assert(res.error <= 1e-5);
#else
    ck_assert(res.error <= 1e-9);
#endif
    ck_assert(swarmik_robot_within_limits(&r, start));
    for (i = 0; i < 5; i++)
        ck_assert(start[i] == start[i]);
}
END_TEST

START_TEST(build_rejects_bad_parts)
{
    static swarmik_robot_def def;
    static swarmik_robot r;
    mixed_def(&def);
    def.base[0] = 2; /* not a rotation */
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_EINVAL);
    ck_assert_int_eq(r.n, 0);
    mixed_def(&def);
    def.tool[5] = -def.tool[5]; /* not orthonormal */
    def.tool[6] = -def.tool[6];
    def.tool[4] = -def.tool[4];
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_EINVAL); /* a reflection */
    mixed_def(&def);
    def.joint[2].pre[3] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_ENOTFINITE);
    mixed_def(&def);
    def.joint[1].kind |= SWARMIK_JOINT_UNLIMITED; /* prismatic without limits */
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_EINVAL);
    mixed_def(&def);
    def.joint[1].kind |= 64u;
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_EINVAL);
    mixed_def(&def);
    def.joint[0].dh.qmin = 3; /* above qmax 2 */
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_EBOUNDS);
    def.joint[2].dh.qmin = 3; /* ignored for an unlimited joint */
    def.joint[0].dh.qmin = -2;
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_OK);
    def.n = SWARMIK_MAX_JOINTS + 1;
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_ETOOBIG);
    ck_assert_int_eq(swarmik_robot_build(&r, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_robot_build(NULL, &def), SWARMIK_EINVAL);
}
END_TEST

START_TEST(identity_parts_are_dropped)
{
    /* The paper's arm written as a def with identity base, tool and P_i: the
     * same model as swarmik_robot_paper, so the same fast paths and bits. */
    static swarmik_robot_def def;
    static swarmik_robot r, paper;
    swarmik_real q[7] = {SWARMIK_R(0.1), SWARMIK_R(-0.2), SWARMIK_R(0.3), SWARMIK_R(0.4),
                         SWARMIK_R(-0.5), SWARMIK_R(0.6), SWARMIK_R(0.7)}, p[3], pp[3];
    int i, k;
    memset(&def, 0, sizeof def);
    def.n = 7;
    def.has_base = def.has_tool = 1;
    for (k = 0; k < 12; k++)
        def.base[k] = def.tool[k] = (k % 5 == 0) ? 1 : 0;
    for (i = 0; i < 7; i++) {
        def.joint[i].dh = swarmik_paper_table()[i];
        def.joint[i].kind = SWARMIK_JOINT_PRE;
        memcpy(def.joint[i].pre, def.base, sizeof def.base);
    }
    ck_assert_int_eq(swarmik_robot_build(&r, &def), SWARMIK_OK);
    swarmik_robot_paper(&paper);
    ck_assert_int_eq(r.general, 0);
    ck_assert_int_eq(r.has_base + r.has_tool, 0);
    swarmik_fk_position(&r, q, p);
    swarmik_fk_position(&paper, q, pp);
    ck_assert(p[0] == pp[0] && p[1] == pp[1] && p[2] == pp[2]);
}
END_TEST

START_TEST(twist_snaps_only_exact_multiples)
{
    swarmik_real c, s, angles[3] = {0, 0, 0}, xyz[3] = {1, 2, 3}, T[12];
    int k;
    /* the case that was wrong once: 90.00005 degrees is not 90 */
    swarmik_cos_sin(swarmik_deg2rad(SWARMIK_R(90.00005)), &c, &s);
#ifndef SWARMIK_REAL_FLOAT
    ck_assert(c != 0);
    ck_near(c, cos(90.00005 * PI / 180), 1e-16);
#endif
    /* a URDF's 1.570796 is used as written */
    swarmik_cos_sin(SWARMIK_R(1.570796), &c, &s);
    ck_assert(c != 0);
    ck_near(c, cos(1.570796), 1e-7);
    /* exact multiples, in each of the library's conversions, are exact */
    for (k = -8; k <= 8; k++) {
        swarmik_real a1 = (swarmik_real)(90 * k) * (swarmik_real)PI / SWARMIK_R(180);
        swarmik_real a2 = swarmik_deg2rad((swarmik_real)(90 * k));
        swarmik_real a3 = (swarmik_real)k * ((swarmik_real)PI / SWARMIK_R(2));
        swarmik_real want_c = (swarmik_real)((k % 4 + 4) % 4 == 0 ? 1 : ((k % 4 + 4) % 4 == 2 ? -1 : 0));
        swarmik_real want_s = (swarmik_real)((k % 4 + 4) % 4 == 1 ? 1 : ((k % 4 + 4) % 4 == 3 ? -1 : 0));
        swarmik_cos_sin(a1, &c, &s);
        ck_assert(c == want_c && s == want_s);
        swarmik_cos_sin(a2, &c, &s);
        ck_assert(c == want_c && s == want_s);
        swarmik_cos_sin(a3, &c, &s);
        ck_assert(c == want_c && s == want_s);
    }
    /* and a robot's twist: 90.00005 degrees moves a 1 m link by 8.7e-7 m */
    {
        swarmik_dh t[2] = {{0, 0, 0, 0, -1, 1}, {0, 0, 0, 0, -1, 1}};
        swarmik_robot r;
        swarmik_real q[2] = {0, 0}, p[3];
        t[0].alpha = swarmik_deg2rad(SWARMIK_R(90.00005));
        t[1].d = 1;
        ck_assert_int_eq(swarmik_robot_init(&r, 2, t), SWARMIK_OK);
        swarmik_fk_position(&r, q, p);
#ifndef SWARMIK_REAL_FLOAT
        ck_near(p[1], -sin(90.00005 * PI / 180), 1e-15);
        ck_near(p[2], cos(90.00005 * PI / 180), 1e-15);
        ck_assert(fabs((double)p[2]) > 8e-7);
#endif
    }
    angles[2] = (swarmik_real)(PI / 2);
    swarmik_transform_rpy(T, xyz, angles);
    ck_assert(T[0] == 0 && T[1] == -1 && T[4] == 1 && T[5] == 0 && T[3] == 1 && T[11] == 3);
}
END_TEST

Suite *model_suite(void)
{
    Suite *s = suite_create("model");
    TCase *tc = tcase_create("general");
    tcase_add_test(tc, general_chain_matches_matrix_products);
    tcase_add_test(tc, folded_pass_matches_matrix_products);
    tcase_add_test(tc, refine_on_general_chain);
    tcase_add_test(tc, reach_of_general_chains);
    tcase_add_test(tc, build_rejects_bad_parts);
    tcase_add_test(tc, identity_parts_are_dropped);
    tcase_add_test(tc, twist_snaps_only_exact_multiples);
    suite_add_tcase(s, tc);
    return s;
}
