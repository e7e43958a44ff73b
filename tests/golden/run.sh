#!/bin/sh
# tests/golden/run.sh SWARMIK REAL [--update] - answers stay bit-identical.
#
# Runs every case of tests/golden/cases (solve options) on its input (tests/golden/targets.csv
# unless the case names another file of tests/golden)
# with --no-times and compares the rows, and the --trace file where the case asks
# for one, byte for byte with tests/golden/REAL/NAME.csv (NAME.trace).  The
# expected files were written by an earlier build; --update rewrites them (only
# for an intended change of the answers: say which and why in the commit).
set -u
S=${1:?usage: run.sh SWARMIK double|float [--update]}
REAL=${2:?usage: run.sh SWARMIK double|float [--update]}
UPDATE=${3:-}
D=$(cd "$(dirname "$0")" && pwd)
G=$D/$REAL
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-golden.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
mkdir -p "$G"
passed=0 failed=0
compare() { # NAME FILE EXPECTED
    if [ "$UPDATE" = --update ]; then cp "$2" "$3"; passed=$((passed + 1)); return; fi
    if [ -s "$3" ] && cmp -s "$2" "$3"; then passed=$((passed + 1)); else
        failed=$((failed + 1)); echo "FAIL: golden $1: output differs from ${3#$D/}" >&2
        diff "$3" "$2" | head -6 >&2
    fi
}
while IFS='|' read -r name args input; do
    case $name in ''|'#'*) continue ;; esac
    input=$D/${input:-targets.csv}
    case $args in
    *--trace) args="${args% --trace} --trace $T/$name.trace" ;;
    esac
    # shellcheck disable=SC2086 # args is a word list on purpose
    "$S" solve $args --no-times -q "$input" > "$T/$name.csv"
    rc=$?
    [ $rc -eq 0 ] || { failed=$((failed + 1)); echo "FAIL: golden $name: exit $rc" >&2; }
    compare "$name" "$T/$name.csv" "$G/$name.csv"
    [ -f "$T/$name.trace" ] && compare "$name trace" "$T/$name.trace" "$G/$name.trace"
done < "$D/cases"
# sample and fk: the numbers they write (the shortest digits that read back).
"$S" sample -n 40 --seed 3 > "$T/sample.csv" || { failed=$((failed + 1)); echo "FAIL: golden sample: exit" >&2; }
compare sample "$T/sample.csv" "$G/sample.csv"
"$S" fk --frames "$T/sample.csv" > "$T/fk-frames.csv" || { failed=$((failed + 1)); echo "FAIL: golden fk: exit" >&2; }
compare fk-frames "$T/fk-frames.csv" "$G/fk-frames.csv"
echo "golden ($REAL): $passed passed, $failed failed"
[ "$failed" -eq 0 ]
