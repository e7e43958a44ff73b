#!/bin/sh
# mk/readme_test_block.sh LOG [README] - the docs' "What make test prints" block from a
# real run: `make test 2>&1 | tee build/test.log; sh mk/readme_test_block.sh build/test.log`.
# Keeps the summary line of every suite (counts as printed) and replaces the block between the
# README's make-test-summary markers; nothing else changes.
set -eu
LOG=${1:?usage: readme_test_block.sh LOG [README]}
README=${2:-docs/testing.md}
T=$(mktemp "${TMPDIR:-/tmp}/swarmik-readme.XXXXXX")
trap 'rm -f "$T" "$T.block"' EXIT INT TERM
grep -E '^(heapfree: ok|swarmik-fw: PASS|swarmik unit tests|[0-9]+%: Checks|[a-z0-9 -]+ \((double|float)\): .*(passed|checks|failures|refused)|[a-z-]+: [0-9]+ passed|install-test|kdl tests|abi \(|golden \(|pose-cli|paths|faults|urdf cli|numbers|check_numbers)' "$LOG" |
    grep -v '^gcc\|^clang' > "$T.block" || true
[ -s "$T.block" ] || { echo "readme_test_block.sh: no summary lines in $LOG" >&2; exit 1; }
sh "$(dirname "$0")/readme_block.sh" make-test-summary "$T.block" "$README"
