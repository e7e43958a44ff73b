#!/bin/sh
# mk/test_summary.sh LOG RC - make test's last line, from the suites' own
# summary lines in LOG ("NAME: N passed, M failed", and Check's "Checks: N,
# Failures: F, Errors: E"): "make test: S suites, C checks, F failed".
# RC is the exit status of the suites' run; the script exits with it (a
# run that stopped early says so: its count is of the suites that ran).
set -u
log=${1:?usage: test_summary.sh LOG RC}
rc=${2:-1}
awk -v rc="$rc" '
    match($0, /[0-9]+ passed, [0-9]+ failed/) {
        split(substr($0, RSTART, RLENGTH), w, " "); suites++; checks += w[1] + w[3]; failed += w[3]; next }
    match($0, /Checks: [0-9]+, Failures: [0-9]+, Errors: [0-9]+/) {
        split(substr($0, RSTART, RLENGTH), w, /[ ,]+/); suites++; checks += w[2]; failed += w[4] + w[6]; next }
    END {
        if (rc == 0 && failed == 0)
            printf "make test: %d suites, %d checks, 0 failed\n", suites, checks
        else
            printf "make test: FAILED (exit %s): %d suites ran, %d checks, %d failed (the FAIL lines above)\n",
                rc, suites, checks, failed
    }' "$log"
[ "$rc" = 0 ]
