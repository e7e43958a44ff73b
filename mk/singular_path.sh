#!/bin/sh
# mk/singular_path.sh [ROWS] [T0] [T1] - a smooth joint motion of the iiwa 14 (7 joints,
# degrees, id,q1..q7) that passes near its upright stretched pose: the elbow nearly straight
# (q4 down to 0.5 degrees at t = 0.684), the shoulder (q2) and the wrist (q6) through 0 close
# by, so joints 1, 3, 5 and 7 are nearly aligned there.  Sines of t in [T0, T1] (default the
# whole [0, 1]), ROWS rows (default 300: the largest joint step 1.03 degrees).  Its 6-D
# targets: swarmik fk -r data/robots/iiwa14.urdf --tip iiwa_link_ee --pose.  Used by
# make bench-singular (mk/bench_singular.sh) and tests/cli/paths.sh.
set -eu
awk -v n="${1:-300}" -v t0="${2:-0}" -v t1="${3:-1}" 'BEGIN { pi = atan2(0, -1)
    printf "id"; for (j = 1; j <= 7; j++) printf ",q%d", j; print ""
    for (i = 0; i < n; i++) {
        t = t0 + (t1 - t0) * i / (n - 1)
        q[1] = -43.75 + 57.75 * sin(1.7 * pi * t + 2.532)
        q[2] = 47.8 + 48.34 * sin(1.468 * pi * t + 1.554)
        q[3] = -22.81 + 58.99 * sin(1.294 * pi * t + 5.93)
        q[4] = 0.5 + 60 * (t - 0.684) ^ 2
        q[5] = 6.13 + 2.77 * sin(1.427 * pi * t + 2.672)
        q[6] = 30.22 + 46.57 * sin(1.494 * pi * t + 1.07)
        q[7] = -21.71 + 18.66 * sin(1.537 * pi * t + 0.65)
        printf "%d", i + 1; for (j = 1; j <= 7; j++) printf ",%.9f", q[j]; print ""
    } }'
