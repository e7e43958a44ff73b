# tests/lib.sh - the one harness of the shell suites (sourced, not run):
#
#   . "$ROOT/tests/lib.sh"; t_begin "NAME (REAL)" PREFIX
#
# t_begin makes $T, a temporary folder of the suite's own (removed when the
# suite ends, also on INT, TERM, HUP), zeroes the counts and sets the bounds
# below.  Then:
#   current=TEXT          the check being run (fail names it)
#   pass, ok              one check passed
#   fail MSG, bad MSG     one check failed: "FAIL: current: MSG" on stderr,
#                         with the first lines of $T/err when it has any
#   ok_if TEXT RESULT     passes when RESULT is "ok", else fails "TEXT: RESULT"
#   check TEXT CMD...     passes when CMD succeeds, else fails with TEXT
#   err_has / err_lacks / out_has STRING   grep -F in $T/err or $T/out
#   t_end [NOTE]          "NAME: N passed, M failed[ NOTE]" (make test adds these
#                         lines up, mk/test_summary.sh); returns 0 when none failed
#
# Bounds, whatever the suite inherits (signals ignored, no limits): every
# file the suite or its commands write is at most TEST_FILE_MB MiB (ulimit -f;
# default 512), so no test can fill the disk; a command that streams without
# end also gets its own timeout and a smaller limit where it runs.

t_begin() {
    t_name=$1
    T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-${2:-test}.XXXXXX") || exit 1
    trap 'rm -rf "$T"' EXIT
    trap 'rm -rf "$T"; exit 130' INT
    trap 'rm -rf "$T"; exit 143' TERM
    trap 'rm -rf "$T"; exit 129' HUP
    passed=0 failed=0 current=""
    # ulimit -f counts 512-byte blocks in sh (dash) and POSIX-mode bash
    ulimit -f $((${TEST_FILE_MB:-512} * 2048)) 2>/dev/null || true
}

pass() { passed=$((passed + 1)); }
ok() { pass; }

fail() {
    failed=$((failed + 1))
    echo "FAIL: ${current:+$current: }$*" >&2
    if [ -n "${T:-}" ] && [ -s "$T/err" ]; then sed 's/^/    stderr: /' "$T/err" | head -3 >&2; fi
}
bad() { fail "$@"; }

ok_if() {
    if [ "$2" = ok ]; then pass; else fail "$1: $2"; fi
}

check() {
    t_text=$1
    shift
    if "$@"; then pass; else fail "$t_text"; fi
}

err_has() { if grep -qF -- "$1" "$T/err"; then pass; else fail "stderr lacks '$1'"; fi; }
err_lacks() { if grep -qF -- "$1" "$T/err"; then fail "stderr has '$1'"; else pass; fi; }
out_has() { if grep -qF -- "$1" "$T/out"; then pass; else fail "stdout lacks '$1'"; fi; }

t_end() {
    echo "$t_name: $passed passed, $failed failed${1:+ $1}"
    [ "$failed" -eq 0 ]
}
