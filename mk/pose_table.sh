#!/bin/sh
# mk/pose_table.sh [BENCH_POSE_OUT] - the docs' table of 6-D results, from the
# output of `make bench-pose` (build/bench-pose.out by default; mk/bench_pose.sh writes it).
#   sh mk/pose_table.sh build/bench-pose.out --readme
# puts it between docs/cli.md's <!-- pose-table --> markers (mk/readme_block.sh).
set -eu
F=${1:-build/bench-pose.out}
if [ "${2:-}" = --readme ]; then
    sh "$0" "$F" | README_BLOCK_RAW=1 sh "$(dirname "$0")/readme_block.sh" pose-table - docs/cli.md
    exit 0
fi
awk -F, '
    NR == 1 { next }
    $2 == "swarmik_hybrid" { arm[++n] = $1; t[$1] = $3; ok[$1] = $4; med[$1] = $5; mean[$1] = $6; p99[$1] = $7; mx[$1] = $8 }
    $2 == "kdl_lma_restarts_6d" { kok[$1] = $4; kmed[$1] = $5; kmean[$1] = $6; kp99[$1] = $7; kmx[$1] = $8 }
    END {
        print "| arm | targets | swarmik hybrid: ok at 1e-9 m and 1e-9 rad | median / mean / p99 / max (us) | KDL LMA + restarts (5 ms): ok | median / mean / p99 / max (us) | KDL median / ours |"
        print "| --- | --- | --- | --- | --- | --- | --- |"
        for (i = 1; i <= n; i++) { a = arm[i]
            printf "| %s | %s | %s | %s / %s / %s / %s | %s | %s | %s |\n", a, t[a], ok[a], med[a], mean[a], p99[a], mx[a],
                (a in kok) ? kok[a] : "skipped", (a in kok) ? kmed[a] " / " kmean[a] " / " kp99[a] " / " kmx[a] : "",
                (a in kok) ? sprintf("%.1fx", kmed[a] / med[a]) : "" }
    }' "$F"
