/* robotparts.c - a robot description's links, collision spheres and ignored pairs (robotparts.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "robotparts.h"

void cli_robot_parts_init(cli_robot_parts *p)
{
    memset(p, 0, sizeof *p);
}

void cli_robot_parts_free(cli_robot_parts *p)
{
    int i;
    for (i = 0; i < p->nlinks; i++)
        free(p->link[i].name);
    free(p->link);
    free(p->shape);
    free(p->sphere);
    free(p->name);
    cli_robot_parts_init(p);
}

int cli_robot_parts_link(const cli_robot_parts *p, const char *name)
{
    int i;
    for (i = 0; i < p->nlinks; i++)
        if (strcmp(p->link[i].name, name) == 0)
            return i;
    return -1;
}

/* How many pieces of length at most step cover len: at least 1, at most cap. */
static int pieces(double len, double step, int cap)
{
    double k;
    if (!(len > 0))
        return 1;
    k = step > 0 ? ceil(len / step - 1e-9) : (double)cap;
    return k < 1 ? 1 : (k > cap ? cap : (int)k);
}

/* A sphere at the point (x,y,z) of pose T. */
static void put(cli_part_sphere *s, const swarmik_real T[12], double x, double y, double z, double r)
{
    int k;
    for (k = 0; k < 3; k++)
        s->c[k] = (swarmik_real)((double)T[4 * k] * x + (double)T[4 * k + 1] * y +
                                 (double)T[4 * k + 2] * z + (double)T[4 * k + 3]);
    s->r = (swarmik_real)r;
}

static int cover_box(const double size[3], const swarmik_real T[12], cli_part_sphere s[], double *over)
{
    double lo = fmin(size[0], fmin(size[1], size[2])), hi = fmax(size[0], fmax(size[1], size[2]));
    double side = fmax(lo, hi / 4), e[3], r, emin;
    int n[3], i, j, k, m = 0;
    for (k = 0; k < 3; k++) {
        n[k] = pieces(size[k], side, 4);
        e[k] = size[k] / (2.0 * n[k]);
    }
    r = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    emin = fmin(e[0], fmin(e[1], e[2]));
    for (i = 0; i < n[0]; i++)
        for (j = 0; j < n[1]; j++)
            for (k = 0; k < n[2]; k++)
                put(&s[m++], T, -size[0] / 2 + (2 * i + 1) * e[0], -size[1] / 2 + (2 * j + 1) * e[1],
                    -size[2] / 2 + (2 * k + 1) * e[2], r);
    *over = r - emin;
    return m;
}

int cli_cover_shape(cli_shape_kind kind, const double dims[3], const swarmik_real T[12],
                    cli_part_sphere s[], double *overshoot)
{
    double r = dims[0], len = dims[1], h, big;
    int k, i;
    *overshoot = 0;
    switch (kind) {
    case CLI_SHAPE_SPHERE:
        put(&s[0], T, 0, 0, 0, r);
        return 1;
    case CLI_SHAPE_BOX:
        return cover_box(dims, T, s, overshoot);
    case CLI_SHAPE_CYLINDER:
        k = pieces(len, r, CLI_COVER_MAX);
        h = len / k;
        big = sqrt(r * r + h * h / 4);
        for (i = 0; i < k; i++)
            put(&s[i], T, 0, 0, -len / 2 + (i + 0.5) * h, big);
        *overshoot = big - fmin(r, h / 2);
        return k;
    case CLI_SHAPE_CAPSULE:
        if (!(len > 0)) {
            put(&s[0], T, 0, 0, 0, r);
            return 1;
        }
        k = pieces(len, r, CLI_COVER_MAX - 1) + 1;
        h = len / (k - 1);
        big = sqrt(r * r + h * h / 4);
        for (i = 0; i < k; i++)
            put(&s[i], T, 0, 0, -len / 2 + i * h, big);
        *overshoot = big - r;
        return k;
    case CLI_SHAPE_MESH:
        break;
    }
    return 0;
}
