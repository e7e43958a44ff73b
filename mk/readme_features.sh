#!/bin/sh
# mk/readme_features.sh [README] [DOC] - README's table of what the solution sets, the
# preferences and the paths measure, between <!-- features-summary --> and its end marker:
# the figures are read from DOC's (default docs/cli.md) blocks, each a copy of a real run
# (solutions-kdl: make bench-solutions-kdl; solutions-spread and bench-timed: make
# bench-solutions; bench-prefer: make bench-prefer; bench-paths: make bench-paths;
# bench-singular: make bench-singular), so the two never disagree.
# tests/docs checks that README holds what this script writes.
set -eu
README=${1:-README.md}
DOC=${2:-docs/cli.md}
block() { # NAME: the lines of DOC's block NAME, without its fences
    awk -v n="$1" '$0 == "<!-- " n " -->" { on = 1; next } $0 == "<!-- end " n " -->" { on = 0 }
        on && !/^```/' "$DOC"
}
for b in solutions-kdl solutions-spread bench-prefer bench-timed bench-paths bench-singular; do
    [ -n "$(block "$b")" ] || { echo "readme_features.sh: $DOC has no $b block" >&2; exit 1; }
done
{
    echo "| feature | arm | measured | command |"
    echo "| --- | --- | --- | --- |"
    block solutions-kdl | awk -F, '/^#/ || /^arm,/ { next }
        { split($10, t, " / ")
          printf "| every branch, `--solutions 16` | %s | holds every answer KDL finds from 50 seeds on %s of %d targets; %s answers per target; median %s us, %s a single solve, KDL %s slower | `make bench-solutions-kdl` |\n",
              $1, $4, $2, $8, t[1], $12, $13 }'
    block solutions-spread | awk -F, '/^==/ || /^arm,/ || NF < 11 { next }
        { cover = $5 == "-" ? "" : sprintf("; covering radius median %s degrees (farthest-point sampling on the family enumerated apart: %s), at most %sx the optimum'"'"'s lower bound", $5, $7, $8)
          printf "| answers spread over the self-motion, `--solutions 8` | %s | %s answers per target, at least %s degrees apart%s; %s a single solve | `make bench-solutions` |\n",
              $1, $3, $4, cover, $11 }'
    block bench-prefer | awk -F, '$2 == "nearest" { ok[$1] = $4 } /^[a-z0-9]+: nearest \/ none/ {
        split($0, a, ": "); split(a[3], f, ", ")
        sub(/median dq_deg /, "", f[1]); sub(/median time /, "", f[3])
        printf "| `--prefer nearest` on 6-D targets started 30 degrees off | %s | median largest joint motion %s that of `none`, %s of rows at 1e-9 m and rad, %s the time | `make bench-prefer` |\n",
            a[1], f[1], ok[a[1]], f[3] }'
    block bench-timed | awk -F, '/^==/ || /^arm,/ { next }
        { printf "| timed 1 kHz 6-D path, URDF velocity limits | %s | %d of %d rows ok at 1e-9 m and rad, %d too fast, largest speed ratio %s | `make bench-solutions` |\n",
              $1, $3, $2, $4, $5 }'
    block bench-paths | awk -F, '/^== paths/ { s = $0; sub(/.*largest generating step /, "", s); sub(/ deg.*/, "", s) }
        /^follow,/ { step = $6 } /^median time per point: cold/ { split($0, c, " "); cold = c[8]; sub(/,$/, "", cold) }
        /^median time per point: KDL/ { split($0, k, " "); kdl = k[9]; sub(/,$/, "", kdl); printf "| `--follow` on a smooth 1000-row path, steps up to %s degrees | paper arm, positions | largest step %s the motion'"'"'s, %s faster than cold solves, %s faster than KDL warm-started | `make bench-paths` |\n", s, step, cold, kdl }'
    block bench-singular | awk -F, '/^== singular path/ { n = $0; sub(/^== singular path: /, "", n); sub(/ rows.*/, "", n) }
        $1 == "nearest" { d = $5; over = $6 } $1 == "nearest_alone" { alone = $5 }
        END { printf "| `--follow` on a %s-row 6-D path near the stretched singular pose | iiwa14 | largest step %s the motion'"'"'s, %s rows over 3x (row by row, `--lookahead 0`: %s) | `make bench-singular` |\n", n, d, over, alone }'
} | README_BLOCK_RAW=1 sh "$(dirname "$0")/readme_block.sh" features-summary - "$README"
