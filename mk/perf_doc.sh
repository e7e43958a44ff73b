#!/bin/sh
# mk/perf_doc.sh BENCH_ARMS_OUT [DOC [README]] - docs/performance.md's per-arm tables, from
# the output of mk/bench_arms.sh (make bench-tail writes build/bench-arms.out and runs this).
# The tables go between the <!-- arms-table --> and <!-- end arms-table --> markers of DOC
# (default docs/performance.md), and a summary of the 6-D rows between <!-- arms-summary -->
# and <!-- end arms-summary --> of README (default README.md), by mk/readme_block.sh; nothing
# in them is typed by hand.
set -eu
F=${1:?usage: perf_doc.sh BENCH_ARMS_OUT [DOC]}
DOC=${2:-docs/performance.md}
README=${3:-README.md}
[ -s "$F" ] || { echo "perf_doc.sh: $F is empty" >&2; exit 1; }
ENV=$(cat "${F%.out}.env" 2>/dev/null || true) # the run's date, machine and load (make bench-tail)
# The bench's rows by arm, set and solver: f(arm, set, solver, column), KDL over swarmik
# ratio(), and quad(): median / mean / p99 / max from column c0 on.
TABLE='
    NR == 1 { next }
    { k = $1 SUBSEP $2 SUBSEP $3; line[k] = $0; if (!($1 in seen)) { seen[$1] = 1; arm[++n] = $1 } }
    function f(a, s, solver, col,   v) { if (!((a SUBSEP s SUBSEP solver) in line)) return ""
        split(line[a SUBSEP s SUBSEP solver], v, ","); return v[col] }
    function ratio(a, s, col,   o, k) { o = f(a, s, "swarmik_hybrid", col); k = f(a, s, "kdl_lma_restarts", col)
        return (o > 0 && k != "") ? sprintf("%.1fx", k / o) : "" }
    function quad(a, s, solver, c0) { if (f(a, s, solver, c0) == "") return "skipped"
        return f(a, s, solver, c0) " / " f(a, s, solver, c0 + 1) " / " f(a, s, solver, c0 + 2) " / " f(a, s, solver, c0 + 3) }
'
awk -F, -v env="$ENV" "$TABLE"'
    END {
        if (env != "") { printf "Measured %s.\n\n", env }
        t = f(arm[1], "6d", "swarmik_hybrid", 4)
        printf "6-D targets (%s random reachable poses per arm), time per target in microseconds,\n", t
        print "median / mean / p99 / max; ratios are KDL over swarmik (higher: swarmik faster)."
        print ""
        print "| arm | swarmik ok | swarmik us | KDL ok | KDL us | median ratio | mean ratio | p99 ratio | KDL faster on |"
        print "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
        for (i = 1; i <= n; i++) { a = arm[i]
            printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", a, f(a, "6d", "swarmik_hybrid", 5),
                quad(a, "6d", "swarmik_hybrid", 6), f(a, "6d", "kdl_lma_restarts", 5), quad(a, "6d", "kdl_lma_restarts", 6),
                ratio(a, "6d", 6), ratio(a, "6d", 7), ratio(a, "6d", 8), f(a, "6d", "slower_than_kdl", 5) }
        print ""
        print "FK passes per 6-D target, median / mean / p99 / max (swarmik: the evaluations column;"
        print "KDL: one pose and Jacobian per LMA iteration), and KDL'\''s FK check of swarmik'\''s answers"
        print "(worst position and rotation error, share within the limits):"
        print ""
        print "| arm | swarmik passes | mean / median | KDL passes | KDL check: ok | worst m | worst rad | within limits |"
        print "| --- | --- | --- | --- | --- | --- | --- | --- |"
        for (i = 1; i <= n; i++) { a = arm[i]
            md = f(a, "6d", "swarmik_hybrid", 10); mn = f(a, "6d", "swarmik_hybrid", 11)
            printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", a, quad(a, "6d", "swarmik_hybrid", 10),
                (md > 0 ? sprintf("%.2f", mn / md) : ""), quad(a, "6d", "kdl_lma_restarts", 10),
                f(a, "6d", "kdl_check", 5), f(a, "6d", "kdl_check", 6), f(a, "6d", "kdl_check", 7), f(a, "6d", "kdl_check", 8) }
        print ""
        t = f(arm[1], "near", "swarmik_hybrid", 4)
        printf "Near-limit 6-D targets (%s per arm: every joint in the outer 5 %% of its range) and\n", t
        t = f(arm[1], "3d", "swarmik_hybrid", 4)
        printf "position-only targets (%s per arm), time in microseconds, median / mean / p99 / max:\n", t
        print ""
        print "| arm | near: swarmik ok | swarmik us | KDL ok | KDL us | position: swarmik ok | swarmik us | KDL ok | KDL us | position median ratio |"
        print "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
        for (i = 1; i <= n; i++) { a = arm[i]
            printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", a,
                f(a, "near", "swarmik_hybrid", 5), quad(a, "near", "swarmik_hybrid", 6),
                f(a, "near", "kdl_lma_restarts", 5), quad(a, "near", "kdl_lma_restarts", 6),
                f(a, "3d", "swarmik_hybrid", 5), quad(a, "3d", "swarmik_hybrid", 6),
                f(a, "3d", "kdl_lma_restarts", 5), quad(a, "3d", "kdl_lma_restarts", 6), ratio(a, "3d", 6) }
    }' "$F" | README_BLOCK_RAW=1 sh "$(dirname "$0")/readme_block.sh" arms-table - "$DOC"
awk -F, -v env="$ENV" "$TABLE"'
    END {
        print "| arm | swarmik ok | swarmik us | KDL ok | KDL us | KDL / swarmik: median, mean, p99 |"
        print "| --- | --- | --- | --- | --- | --- |"
        for (i = 1; i <= n; i++) { a = arm[i]
            printf "| %s | %s | %s | %s | %s | %s, %s, %s |\n", a, f(a, "6d", "swarmik_hybrid", 5),
                quad(a, "6d", "swarmik_hybrid", 6), f(a, "6d", "kdl_lma_restarts", 5), quad(a, "6d", "kdl_lma_restarts", 6),
                ratio(a, "6d", 6), ratio(a, "6d", 7), ratio(a, "6d", 8) }
        if (env != "") { printf "\nMeasured %s.\n", env }
    }' "$F" | README_BLOCK_RAW=1 sh "$(dirname "$0")/readme_block.sh" arms-summary - "$README"
