/* robot.c - DH robot models, the paper's arm built in. */
#include <stddef.h>
#include "swarmik/robot.h"
#include "rmath.h"

#define DEG(x) (SWARMIK_R(x) * R_PI / SWARMIK_R(180))

/* Dereli & Koker 2019, Table 1: a, alpha, d, offset, min, max. */
static const swarmik_dh paper_table[SWARMIK_PAPER_JOINTS] = {
    {SWARMIK_R(0.0),  DEG(-90), SWARMIK_R(0.5),  SWARMIK_R(0), DEG(-180), DEG(180)},
    {SWARMIK_R(0.2),  DEG(90),  SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(30)},
    {SWARMIK_R(0.25), DEG(-90), SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(120)},
    {SWARMIK_R(0.3),  DEG(90),  SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(90)},
    {SWARMIK_R(0.2),  DEG(-90), SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(90)},
    {SWARMIK_R(0.2),  DEG(0),   SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(90)},
    {SWARMIK_R(0.1),  DEG(0),   SWARMIK_R(0.05), SWARMIK_R(0), DEG(-30),  DEG(90)},
};

const swarmik_dh *swarmik_paper_table(void)
{
    return paper_table;
}

swarmik_real swarmik_deg2rad(swarmik_real degrees)
{
    return degrees * (R_PI / SWARMIK_R(180));
}

swarmik_real swarmik_rad2deg(swarmik_real radians)
{
    return radians * (SWARMIK_R(180) / R_PI);
}

static swarmik_status check_row(const swarmik_dh *row)
{
    if (!r_finite(row->a) || !r_finite(row->alpha) || !r_finite(row->d) ||
        !r_finite(row->theta_offset) || !r_finite(row->qmin) || !r_finite(row->qmax) ||
        !r_finite(row->qmax - row->qmin)) /* the solvers scale by the range */
        return SWARMIK_ENOTFINITE;
    if (row->qmin > row->qmax)
        return SWARMIK_EBOUNDS;
    return SWARMIK_OK;
}

/* cos/sin of a twist, exact for the multiples of 90 degrees DH tables use. */
static void twist(swarmik_real alpha, swarmik_real *c, swarmik_real *s)
{
    swarmik_real quarter = alpha / (R_PI / SWARMIK_R(2));
    /* Range first: casting a real beyond LONG_MAX to long is undefined behaviour. */
    long k = r_fabs(quarter) < SWARMIK_R(1000) ?
        (long)(quarter < 0 ? quarter - SWARMIK_R(0.5) : quarter + SWARMIK_R(0.5)) : 1000;
    if (r_fabs(quarter - (swarmik_real)k) < SWARMIK_R(1e-6) && k > -1000 && k < 1000) {
        static const signed char cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        int m = (int)(((k % 4) + 4) % 4);
        *c = (swarmik_real)cs[m][0];
        *s = (swarmik_real)cs[m][1];
        return;
    }
    *c = r_cos(alpha);
    *s = r_sin(alpha);
}

swarmik_status swarmik_robot_init(swarmik_robot *robot, int n, const swarmik_dh table[])
{
    int i;
    if (robot == NULL)
        return SWARMIK_EINVAL;
    robot->n = 0;
    if (table == NULL || n < 1)
        return SWARMIK_EINVAL;
    if (n > SWARMIK_MAX_JOINTS)
        return SWARMIK_ETOOBIG;
    for (i = 0; i < n; i++) {
        swarmik_status st = check_row(&table[i]);
        if (st != SWARMIK_OK)
            return st;
    }
    for (i = 0; i < n; i++) {
        robot->joint[i] = table[i];
        twist(table[i].alpha, &robot->cos_alpha[i], &robot->sin_alpha[i]);
    }
    robot->n = n;
    return SWARMIK_OK;
}

void swarmik_robot_paper(swarmik_robot *robot)
{
    (void)swarmik_robot_init(robot, SWARMIK_PAPER_JOINTS, paper_table);
}

int swarmik_robot_within_limits(const swarmik_robot *robot, const swarmik_real q[])
{
    int i;
    for (i = 0; i < robot->n; i++)
        if (!(q[i] >= robot->joint[i].qmin && q[i] <= robot->joint[i].qmax))
            return 0;
    return 1;
}
