#!/bin/sh
# mk/stack_table.sh [MAKE_STACK_OUTPUT] - the docs' stack table from `make stack`
# (its output on stdin, or in the file given): the entry points a firmware caller uses.
#   make stack > build/stack.out && sh mk/stack_table.sh build/stack.out --readme
# puts it between docs/testing.md's <!-- stack-table --> markers (mk/readme_block.sh).
set -eu
if [ "${2:-}" = --readme ]; then
    sh "$0" "$1" | README_BLOCK_RAW=1 sh "$(dirname "$0")/readme_block.sh" stack-table - docs/testing.md
    exit 0
fi
awk 'BEGIN { n = split("swarmik_solver_init swarmik_solver_step swarmik_abc_init swarmik_abc_step " \
                       "swarmik_pso_init swarmik_pso_step swarmik_hybrid_init swarmik_hybrid_step " \
                       "swarmik_fk_position swarmik_fk_position_fast swarmik_fk_pose swarmik_fk_frames " \
                       "swarmik_ik_objective swarmik_refine swarmik_refine_pose swarmik_robot_build " \
                       "swarmik_ik_session_step swarmik_collision_clearance", want, " ") }
     $1 ~ /^swarmik_/ { row[$1] = "| `" $1 "` | " $2 " | " $3 " | " $4 " |" }
     END { print "| function | Cortex-M4F float | x86-64 double | x86-64 float |"
           print "| --- | ---: | ---: | ---: |"
           for (i = 1; i <= n; i++) if (want[i] in row) print row[want[i]] }' "${1:--}"
