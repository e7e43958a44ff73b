# stack_usage.awk - stack use of each public swarmik function, per build.
#
# Input: first a list of public function names (one per line, from the
# headers), then the .ci call-graph files gcc writes with -fcallgraph-info=su,
# grouped by build: a file's build is its path up to "/obj/".  For each public
# function and build it prints the function's own frame and the deepest chain
# of frames below it ("worst"), following direct calls inside the library.
# Callees outside the graph:
#   libm and compiler builtins (sin, cos, memmove, ...): counted as 0 bytes;
#   indirect calls (the objective and the clock/trace hooks): counted as the
#   library's own IK objective, swarmik_ik_objective; a caller's own objective
#   or hook adds its own depth instead.
# A dynamic (alloca/VLA) frame or a recursive call makes the exit status 1.
# The column heading is the first folder below -v root=DIR (the build's O=).
# Usage: awk -v root=build/stack -f scripts/stack_usage.awk public.txt build/stack/*/obj/lib/*.ci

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

/^node:/ {
    t = field($0, "title"); lab = field($0, "label")
    if (match(lab, /[0-9]+ bytes/)) {
        own[b, t] = substr(lab, RSTART, RLENGTH) + 0
        if (lab ~ /dynamic/) bad = 1
    }
    next
}
/^edge:/ {
    s = field($0, "sourcename"); d = field($0, "targetname")
    if (!((b, s, d) in seen)) { seen[b, s, d] = 1; n = ++ncallee[b, s]; callee[b, s, n] = d }
    next
}

# Own frame of t plus its deepest callee, in build bb.
function depth(bb, t, level,    best, k, v) {
    if (level > 64) { bad = 1; return 0 }
    if (t == "__indirect_call") t = "swarmik_ik_objective"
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
