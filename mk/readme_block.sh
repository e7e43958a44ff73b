#!/bin/sh
# mk/readme_block.sh NAME FILE [README] - put FILE's lines (FILE - : standard input), as a code block, between the
# README's markers <!-- NAME --> and <!-- end NAME -->, so numbers in the docs are copies of a
# real run's output, never hand-kept.  The readme_*_block.sh scripts pick the lines to copy.
# With README_BLOCK_RAW=1 the lines go in as they are (a Markdown table), without the fence.
set -eu
FENCE='```'
[ "${README_BLOCK_RAW:-0}" = 1 ] && FENCE=
NAME=${1:?usage: readme_block.sh NAME FILE [README]}
FILE=${2:?usage: readme_block.sh NAME FILE [README]}
README=${3:-README.md}
T=$(mktemp "${TMPDIR:-/tmp}/swarmik-readme.XXXXXX")
trap 'rm -f "$T" "$T.in"' EXIT INT TERM
if [ "$FILE" = - ]; then # the lines on standard input
    cat >"$T.in"
    FILE=$T.in
fi
[ -s "$FILE" ] || { echo "readme_block.sh: $FILE is empty: nothing to copy" >&2; exit 1; }
grep -q "<!-- $NAME -->" "$README" || { echo "readme_block.sh: no <!-- $NAME --> in $README" >&2; exit 1; }
awk -v name="$NAME" -v block="$FILE" -v fence="$FENCE" '
    $0 == "<!-- " name " -->" { print; if (fence != "") print fence
                                while ((getline l < block) > 0) print l
                                if (fence != "") print fence; skip = 1; next }
    $0 == "<!-- end " name " -->" { skip = 0 }
    !skip { print }' "$README" > "$T"
cat "$T" > "$README"
