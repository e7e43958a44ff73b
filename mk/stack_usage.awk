# stack_usage.awk - stack use of each public swarmik function, per build.
#
# Input: first a list of public function names (one per line, from the
# headers), then the .ci call-graph files gcc writes with -fcallgraph-info=su,
# grouped by build: a file's build is its path up to "/obj/".  For each public
# function and build it prints the function's own frame and the deepest chain
# of frames below it ("worst"), following direct calls inside the library.
# Callees outside the graph:
#   libm and compiler builtins (sin, cos, memmove, ...): counted as 0 bytes;
#   indirect calls (objectives, incremental evaluators, clock/trace hooks):
#   counted as the deepest of the library's own callbacks, which are its
#   static functions never called directly (so only through a pointer) and
#   its public objectives (swarmik_ik_objective*, the benchmark functions);
#   a caller's own objective or hook adds its own depth instead.
# An unbounded dynamic (alloca/VLA) frame or a recursive call makes the exit
# status 1 (gcc's "dynamic,bounded" frames report their bound and count as it).
# The column heading is the first folder below -v root=DIR (the build's O=).
# Usage: awk -v root=build/stack -f mk/stack_usage.awk public.txt build/stack/*/obj/lib/*.ci

function field(line, key,    i, rest) {
    i = index(line, key ": \"")
    if (i == 0) return ""
    rest = substr(line, i + length(key) + 3)
    return substr(rest, 1, index(rest, "\"") - 1)
}

FNR == NR { if ($1 != "") public[$1] = 1; next }

FNR == 1 {
    b = FILENAME
    sub(/\/obj\/.*$/, "", b)
    if (!(b in isbuild)) { isbuild[b] = 1; builds[++nbuild] = b }
}

# Link names carry the build's configuration tag (swarmik/abi.h): drop it,
# so that a node is named as in the headers.
/^(node|edge):/ { gsub(/__[df]_j[0-9]+_d[0-9]+_p[0-9]+_i[01]/, "") }

/^node:/ {
    t = field($0, "title"); lab = field($0, "label")
    if (match(lab, /[0-9]+ bytes/)) {
        own[b, t] = substr(lab, RSTART, RLENGTH) + 0
        # "dynamic,bounded": gcc knows a bound and reports it (e.g. pushed call
        # arguments); only a dynamic frame without one (alloca, a VLA) fails
        if (lab ~ /dynamic/ && lab !~ /bounded/) bad = 1
    }
    next
}
/^edge:/ {
    s = field($0, "sourcename"); d = field($0, "targetname")
    if (!((b, s, d) in seen)) { seen[b, s, d] = 1; n = ++ncallee[b, s]; callee[b, s, n] = d }
    called[b, d] = 1
    next
}

# The deepest callback of build bb (see the top); computed once per build.
function indirect(bb, level,    k, t, v, best) {
    if (bb in ind_memo) return ind_memo[bb]
    if (bb in ind_busy) return 0      # a callback that itself calls through a pointer
    ind_busy[bb] = 1
    best = 0
    for (k in own) {
        split(k, key, SUBSEP)
        if (key[1] != bb) continue
        t = key[2]
        if ((t ~ /:/ && !((bb, t) in called)) ||
            t ~ /^swarmik_(ik_objective|sphere|rosenbrock|rastrigin|griewank|ackley)/) {
            v = depth(bb, t, level + 1)
            if (v > best) best = v
        }
    }
    delete ind_busy[bb]
    ind_memo[bb] = best
    return best
}

# Own frame of t plus its deepest callee, in build bb.
function depth(bb, t, level,    best, k, v) {
    if (level > 64) { bad = 1; return 0 }
    if (t == "__indirect_call") return indirect(bb, level)
    if (!((bb, t) in own)) return 0
    best = 0
    for (k = 1; k <= ncallee[bb, t]; k++) {
        v = depth(bb, callee[bb, t, k], level + 1)
        if (v > best) best = v
    }
    return own[bb, t] + best
}

END {
    n = 0
    for (t in public) names[++n] = t
    for (i = 2; i <= n; i++) {       # insertion sort: mawk has no asort
        v = names[i]
        for (j = i - 1; j >= 1 && names[j] > v; j--) names[j + 1] = names[j]
        names[j + 1] = v
    }
    printf "%-32s", "bytes: frame/worst"
    for (k = 1; k <= nbuild; k++) { h = builds[k]; sub("^" root "/", "", h); sub(/\/.*$/, "", h); printf " %15s", h }
    printf "\n"
    for (i = 1; i <= n; i++) {
        t = names[i]
        printf "%-32s", t
        for (k = 1; k <= nbuild; k++) {
            if ((builds[k], t) in own)
                printf " %15s", own[builds[k], t] "/" depth(builds[k], t, 0)
            else
                printf " %15s", "-"
        }
        printf "\n"
    }
    if (bad) print "stack_usage: a dynamic frame or recursion was found" > "/dev/stderr"
    exit bad
}
