/* solve_fields.c - columns worked out from an answer (solve_fields.h). */
#include <math.h>
#include "solve_fields.h"

int cli_preference_value(const swarmik_robot *robot, const swarmik_ik_request *q,
                         const swarmik_ik_result *r, cli_units u, double *v)
{
    swarmik_prefer p = q->start.prefer;
    swarmik_ik ik;
    swarmik_problem pb;
    swarmik_status st;
    int j;
    *v = 0;
    if (p == SWARMIK_PREFER_NEAREST) {
        if (!r->has_start)
            return -1;
        for (j = 0; j < robot->n; j++) {
            double d = cli_joint_to_user(robot, j, r->q[j], u) - cli_joint_to_user(robot, j, r->start[j], u);
            *v += d * d;
        }
        *v = sqrt(*v);
        return 0;
    }
    st = q->mode == SWARMIK_IK_POSE
             ? swarmik_ik_init_pose(&ik, robot, q->position, q->orientation, q->rot_weight, &pb)
         : q->mode == SWARMIK_IK_AXIS
             ? swarmik_ik_init_axis(&ik, robot, q->position, q->orientation, q->rot_weight, &pb)
             : swarmik_ik_init(&ik, robot, q->position, &pb);
    if (st != SWARMIK_OK)
        return -1;
    *v = (double)swarmik_preference_value(&ik, p, NULL, r->q);
    return 0;
}
