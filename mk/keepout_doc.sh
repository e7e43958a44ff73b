#!/bin/sh
# mk/keepout_doc.sh OUT ENV DOC - the keep-out table of docs/keepout.md from a make bench-keepout
# run (OUT: mk/bench_keepout.sh's rows, ENV: the run's date, machine and load), between the
# doc's <!-- keepout-table --> markers: per arm the hybrid with the model (ok: within 1e-9 m and
# rad of the target by KDL's FK, within the limits and clear by FCL's distances), the same
# targets without obstacles, and KDL's LMA with restarts and an FCL check per answer; the
# targets (>= 99 % ok, median at most 3x the obstacle-free one, at least 10x below KDL's).
set -eu
OUT=${1:?usage: keepout_doc.sh OUT ENV DOC} ENV=${2:?} DOC=${3:?}
T=$(mktemp "${TMPDIR:-/tmp}/swarmik-keepout.XXXXXX")
trap 'rm -f "$T"' EXIT INT TERM
awk -F, -v env="$(cat "$ENV")" '
    $2 == "keepout" || $2 == "free" || $2 == "kdl_lma_fcl" { key = $1 SUBSEP $2; n[key] = $3; ok[key] = $4
        med[key] = $5; mean[key] = $6; p99[key] = $7; max[key] = $8; if (!($1 in seen)) { seen[$1] = 1; arms[++na] = $1 } }
    $2 == "fcl_check" { fok[$1] = $4; fm[$1] = $5; fr[$1] = $6; fc[$1] = $7 }
    function row(arm, run, label, okv) {
        key = arm SUBSEP run
        printf "| %s | %s | %d | %.1f %% | %.1f | %.1f | %.1f | %.1f |\n", arm, label, n[key], okv, med[key], mean[key], p99[key], max[key]
    }
    END {
        print "| arm | solver | targets | ok | median us | mean us | p99 us | max us |"
        print "| --- | --- | --- | --- | --- | --- | --- | --- |"
        for (i = 1; i <= na; i++) {
            a = arms[i]
            row(a, "keepout", "swarmik hybrid, keep-out (ok by KDL FK + FCL)", fok[a])
            row(a, "free", "swarmik hybrid, no obstacles", ok[a SUBSEP "free"])
            row(a, "kdl_lma_fcl", "KDL LMA + restarts, FCL check, retry until clear (5 ms)", ok[a SUBSEP "kdl_lma_fcl"])
        }
        print ""
        print "| arm | ok >= 99 % | median vs no obstacles (<= 3x) | KDL median / swarmik median (>= 10x) | FCL vs clearance_m, worst | worst error of an ok answer (KDL FK) |"
        print "| --- | --- | --- | --- | --- | --- |"
        for (i = 1; i <= na; i++) {
            a = arms[i]; k = med[a SUBSEP "keepout"]; f = med[a SUBSEP "free"]; d = med[a SUBSEP "kdl_lma_fcl"]
            y1 = (fok[a] >= 99) ? "yes" : "no"; y2 = (k <= 3 * f) ? "yes" : "no"; y3 = (d >= 10 * k) ? "yes" : "no"
            printf "| %s | %.1f %%: %s | %.2fx: %s | %.1fx: %s | %s m | %s m, %s rad |\n", a, fok[a], y1, k / f, y2, d / k, y3, fc[a], fm[a], fr[a]
        }
        print ""
        print "Measured " env "."
    }' "$OUT" > "$T"
README_BLOCK_RAW=1 sh "$(dirname "$0")/readme_block.sh" keepout-table "$T" "$DOC"
