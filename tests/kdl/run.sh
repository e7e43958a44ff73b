#!/bin/sh
# tests/kdl/run.sh SWARMIK KDL_CHECK SUMMARY - swarmik's URDF chains against Orocos KDL.
#
# For every chain of tests/kdl/chains (URDF|base|tip|robot file):
#   1. `swarmik sample` draws 1000 joint vectors within the limits (seeded);
#   2. `swarmik fk --pose` on them with the URDF, compared by KDL_CHECK with
#      KDL's FK of the same URDF (kdl_parser): 1e-12 m and 1e-12 rad;
#   3. the chain as `swarmik robot` prints it, read back as a robot file: the same;
#   4. the preset robot file in data/robots, if the chain has one: the same, and
#      it must be what mk/robot_presets.sh writes today.
# SUMMARY gets one line per chain: file|base|tip|joints|worst m|worst rad
# (the worst of 2-4), for mk/kdl_table.sh.  Run from the top of the tree.
set -u
S=${1:?usage: run.sh SWARMIK KDL_CHECK SUMMARY}
K=${2:?usage: run.sh SWARMIK KDL_CHECK SUMMARY}
SUM=${3:?usage: run.sh SWARMIK KDL_CHECK SUMMARY}
N=${KDL_VECTORS:-1000}
. "$(cd "$(dirname "$0")/.." && pwd)/lib.sh"
t_begin "kdl tests" kdl
current=kdl
: > "$SUM.tmp"
# kdl_check NAME URDF BASE TIP POSES : KDL_CHECK on $T/q.csv and POSES; its line in $T/lines
kdl_check() {
    if "$K" "$2" "$3" "$4" "$T/q.csv" "$5" > "$T/line" 2> "$T/err"; then
        pass
    else
        fail "$1: $(cat "$T/line" "$T/err" | head -3)"
    fi
    cat "$T/line" >> "$T/lines"
}
while IFS='|' read -r urdf base tip csv; do
    case $urdf in ''|'#'*) continue ;; esac
    : > "$T/lines"
    chain="--robot $urdf --base $base --tip $tip"
    # shellcheck disable=SC2086 # chain is a word list
    if ! "$S" sample -n "$N" --seed 11 $chain > "$T/q.csv" 2> "$T/err"; then
        fail "$urdf: sample failed: $(head -1 "$T/err")"; continue
    fi
    # shellcheck disable=SC2086
    "$S" fk --pose $chain "$T/q.csv" > "$T/p_urdf.csv" 2> "$T/err" || fail "$urdf: fk --pose: $(head -1 "$T/err")"
    kdl_check "$urdf fk --pose" "$urdf" "$base" "$tip" "$T/p_urdf.csv"
    # shellcheck disable=SC2086
    "$S" robot $chain > "$T/robot.csv" 2> "$T/err" || fail "$urdf: robot: $(head -1 "$T/err")"
    "$S" fk --pose --robot "$T/robot.csv" "$T/q.csv" > "$T/p_file.csv" 2> "$T/err" ||
        fail "$urdf: fk --pose of its robot output: $(head -1 "$T/err")"
    kdl_check "$urdf as printed by robot" "$urdf" "$base" "$tip" "$T/p_file.csv"
    if [ -n "$csv" ]; then
        "$S" fk --pose --robot "$csv" "$T/q.csv" > "$T/p_preset.csv" 2> "$T/err" ||
            fail "$csv: fk --pose: $(head -1 "$T/err")"
        kdl_check "$csv" "$urdf" "$base" "$tip" "$T/p_preset.csv"
        # the preset is today's robot output (mk/robot_presets.sh)
        if sed -n '3,$p' "$csv" | cmp -s - "$T/robot.csv"; then pass; else
            fail "$csv is not what mk/robot_presets.sh writes now"; fi
    fi
    joints=$(sed -n 's/.*vectors, \([0-9]*\) joints.*/\1/p' "$T/lines" | head -1)
    awk -v f="$urdf" -v b="$base" -v t="$tip" -v j="$joints" '
        { m = $(NF - 5) + 0; r = $(NF - 3) + 0; if (m > wm) wm = m; if (r > wr) wr = r }
        END { printf "%s|%s|%s|%s|%.3g|%.3g\n", f, b, t, j, wm, wr }' "$T/lines" >> "$SUM.tmp"
    echo "kdl: $urdf ($base -> $tip): $(cut -d: -f2 "$T/lines" | tr '\n' ';' | sed 's/;$//')"
done < tests/kdl/chains
mv "$SUM.tmp" "$SUM"
t_end "($N joint vectors per chain, tolerance 1e-12 m and 1e-12 rad)"
