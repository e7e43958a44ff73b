# loop_bounds.awk - list every loop of the library with its stopping condition.
#
# The library's rule (NASA/JPL Power of Ten, rule 2): every loop has a bound
# a reader can see in its header.  This script makes the list a reviewer checks
# by hand and enforces the mechanical part: each `for` or `while` condition
# holds an ordering comparison (i < n, iterations < max, ...), and there is
# no do-while or goto (whose bound would hide at the bottom or in a jump).
# Comments and string literals are ignored.  Exit status 1 on a violation.
# Usage: awk -f mk/loop_bounds.awk src/lib/*.c

function strip(s,    out, i, c, n) {
    out = ""
    n = length(s)
    for (i = 1; i <= n; i++) {
        c = substr(s, i, 2)
        if (incomment) {
            if (c == "*/") { incomment = 0; i++ }
            continue
        }
        if (c == "/*") { incomment = 1; i++; continue }
        if (c == "//") break
        c = substr(s, i, 1)
        if (c == "\"") {   # skip a string literal
            for (i++; i <= n && substr(s, i, 1) != "\""; i++)
                if (substr(s, i, 1) == "\\") i++
            out = out "\"\""
            continue
        }
        out = out c
    }
    return out
}

# An ordering comparison, not "->" or a shift.
function bounded(cond,    c) {
    c = cond
    gsub(/->|<<|>>/, " ", c)
    return c ~ /[<>]/
}

function report(kind, cond) {
    gsub(/^[ \t]+|[ \t]+$/, "", cond)
    if (cond == "" || !bounded(cond)) {
        printf "%s:%d: %s loop without a bound in its condition: %s\n", FILENAME, FNR, kind, code
        bad = 1
    } else {
        printf "%s:%d: %s (%s)\n", FILENAME, FNR, cond, kind
    }
    loops++
}

FNR == 1 { incomment = 0 }
{
    code = strip($0)
    if (code ~ /(^|[^A-Za-z0-9_])goto([^A-Za-z0-9_]|$)/ ||
        code ~ /(^|[^A-Za-z0-9_])do[ \t]*(\{|$)/ || code ~ /^[ \t]*\}[ \t]*while/) {
        printf "%s:%d: do-while or goto: %s\n", FILENAME, FNR, code
        bad = 1
        next
    }
    if (match(code, /(^|[^A-Za-z0-9_])for[ \t]*\(/)) {
        n = split(substr(code, RSTART + RLENGTH), part, ";")
        report("for", n >= 2 ? part[2] : "")
    } else if (match(code, /(^|[^A-Za-z0-9_])while[ \t]*\(/)) {
        cond = substr(code, RSTART + RLENGTH)
        sub(/\)[ \t]*\{?[ \t]*$/, "", cond)
        report("while", cond)
    }
}
END {
    printf "loops: %d, %s\n", loops, bad ? "VIOLATIONS above" : "each bounded in its header; no do-while or goto"
    exit bad
}
