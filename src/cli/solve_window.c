/* solve_window.c - the rows of a followed path held before they are written (solve_window.h). */
#include <math.h>
#include <stddef.h>
#include "solve_window.h"

int cli_window_applies(int lookahead, const swarmik_ik_request *req, int n, int solutions,
                       int timed)
{
    int curve = (req->mode == SWARMIK_IK_POSE && n == 7) || (req->mode == SWARMIK_IK_AXIS && n == 6);
    return lookahead > 0 && curve && req->solver == SWARMIK_SOLVER_HYBRID && solutions == 0 &&
           !timed && req->collision == NULL && req->start.prefer == SWARMIK_PREFER_NEAREST;
}

void cli_window_begin(cli_window *w, const swarmik_robot *robot, int rows,
                      const swarmik_ik_request *req, const swarmik_real start[])
{
    swarmik_lookahead_config cfg;
    int j;
    swarmik_lookahead_config_default(&cfg);
    cfg.rows = rows;
    if (req->tol > 0) /* the plan's answers: within the request's tolerances */
        cfg.tol = req->tol;
    if (req->tol_rot > 0)
        cfg.tol_rot = req->tol_rot;
    (void)swarmik_lookahead_init(&w->la, robot, &cfg, start); /* rows checked by the options */
    w->first = 0;
    w->has_prev = start != NULL;
    for (j = 0; j < robot->n && start != NULL; j++)
        w->prev[j] = start[j];
    w->tol = req->tol;
    w->tol_rot = req->tol_rot;
    w->max_step = req->max_step;
    w->max_step_m = req->max_step_m;
    w->rules = *req;
}

const swarmik_real *cli_window_start(const cli_window *w)
{
    return swarmik_lookahead_start(&w->la);
}

int cli_window_count(const cli_window *w)
{
    return swarmik_lookahead_count(&w->la);
}

int cli_window_full(const cli_window *w)
{
    return swarmik_lookahead_full(&w->la);
}

int cli_window_push(cli_window *w, const swarmik_ik *ik, uint64_t id, const swarmik_ik_request *req,
                    const swarmik_ik_result *r, double (*clock)(void *))
{
    cli_window_row *h = &w->row[(w->first + cli_window_count(w)) % SWARMIK_LOOKAHEAD_ROWS];
    long evaluations = w->la.evaluations;
    double t0 = clock != NULL ? clock(NULL) : 0;
    int k;
    h->id = id;
    h->ik = *ik;
    for (k = 0; k < 3; k++)
        h->position[k] = req->position[k];
    for (k = 0; k < 4; k++)
        h->orientation[k] = req->orientation[k];
    h->r = *r;
    if (swarmik_lookahead_push(&w->la, ik, r->q) != SWARMIK_OK)
        return -1;
    h->r.evaluations += w->la.evaluations - evaluations;
    if (clock != NULL)
        h->r.compute_time_s += clock(NULL) - t0;
    return 0;
}

/* Judge r again: its errors where its answer changed, its step from the start, the verdict. */
static void judge(const cli_window *w, const swarmik_ik *ik, int changed, swarmik_ik_result *r)
{
    const swarmik_robot *robot = ik->robot;
    swarmik_real pe = r->error, re = r->rot_error, step = 0;
    int j, jump = 0;
    if (changed)
        r->verdict = swarmik_ik_assess(ik, r->q, 0, w->tol, w->tol_rot, &pe, &re);
    r->error = pe;
    r->rot_error = re;
    for (j = 0; j < robot->n && r->has_start; j++) {
        swarmik_real d = (swarmik_real)fabs((double)(r->q[j] - r->start[j]));
        swarmik_real bound = (robot->kind[j] & SWARMIK_JOINT_PRISMATIC) && w->max_step_m > 0
                                 ? w->max_step_m : w->max_step;
        step = d > step ? d : step;
        jump |= w->max_step > 0 && d > bound;
    }
    r->step = step;
    if (r->verdict == SWARMIK_IK_OK && jump)
        r->verdict = SWARMIK_IK_JUMP;
    else if (r->verdict == SWARMIK_IK_JUMP && !jump)
        r->verdict = SWARMIK_IK_OK;
}

void cli_window_pop(cli_window *w, cli_window_row *out)
{
    swarmik_real q[SWARMIK_MAX_JOINTS];
    int j, changed = 0, moved, n;
    *out = w->row[w->first];
    n = out->ik.robot->n;
    (void)swarmik_lookahead_pop(&w->la, q, &changed); /* the window is not empty */
    w->first = (w->first + 1) % SWARMIK_LOOKAHEAD_ROWS;
    moved = changed;
    for (j = 0; j < n; j++) {
        out->r.q[j] = q[j];
        if (out->r.has_start && w->has_prev && out->r.start[j] != w->prev[j]) {
            out->r.start[j] = w->prev[j];
            moved = 1;
        }
    }
    if (moved)
        judge(w, &out->ik, changed, &out->r);
    for (j = 0; j < n; j++)
        w->prev[j] = q[j];
    w->has_prev = 1;
}

int cli_window_hold(cli_window *w, const swarmik_ik *ik, uint64_t id, const swarmik_ik_request *req,
                    const swarmik_ik_result *r, double (*clock)(void *), cli_window_write_fn write,
                    void *ctx)
{
    cli_window_row h;
    if (cli_window_full(w)) {
        cli_window_pop(w, &h);
        if (write(ctx, &h) != 0)
            return -1;
    }
    return cli_window_push(w, ik, id, req, r, clock);
}

int cli_window_flush(cli_window *w, cli_window_write_fn write, void *ctx, const swarmik_real start[],
                     int begin)
{
    cli_window_row h;
    swarmik_ik_request rules;
    while (cli_window_count(w) > 0) {
        cli_window_pop(w, &h);
        if (write(ctx, &h) != 0)
            return -1;
    }
    rules = w->rules;
    if (begin)
        cli_window_begin(w, w->la.robot, w->la.cfg.rows, &rules, start);
    return 0;
}
