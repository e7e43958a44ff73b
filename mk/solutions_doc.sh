#!/bin/sh
# mk/solutions_doc.sh BENCH_SOLUTIONS_KDL_OUT [DOC] - the output of mk/bench_solutions_kdl.sh
# (make bench-solutions-kdl writes build/bench-solutions-kdl.out and runs this) as the code block
# between DOC's (default docs/cli.md) <!-- solutions-kdl --> markers, by mk/readme_block.sh,
# with the run's date and load: nothing in it is typed by hand.
set -eu
F=${1:?usage: solutions_doc.sh BENCH_SOLUTIONS_KDL_OUT [DOC]}
DOC=${2:-docs/cli.md}
[ -s "$F" ] || { echo "solutions_doc.sh: $F is empty" >&2; exit 1; }
if ! grep -q '^ur5,' "$F" || ! grep -q '^irb2400,' "$F"; then
    echo "solutions_doc.sh: $F has no UR5 and IRB 2400 rows" >&2
    exit 1
fi
{
    printf '# %s, load %s\n' "$(date -u '+%Y-%m-%d %H:%M UTC')" "$(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo '?')"
    grep -v '^== ' "$F"
} | sh "$(dirname "$0")/readme_block.sh" solutions-kdl - "$DOC"
