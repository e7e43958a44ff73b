#!/bin/sh
# mk/readme_size_block.sh LOG [README] - the docs' copy of `make size`, from a real run:
# `make size > build/size.log && sh mk/readme_size_block.sh build/size.log`.  The lines from
# "swarmik sizes:" to the end of the struct table replace the block between the README's
# size-output markers.
set -eu
LOG=${1:?usage: readme_size_block.sh LOG [README]}
README=${2:-docs/firmware.md}
T=$(mktemp "${TMPDIR:-/tmp}/swarmik-readme.XXXXXX")
trap 'rm -f "$T" "$T.block"' EXIT INT TERM
awk '/^swarmik sizes:/ { on = 1 } on && !/^make/ { print }' "$LOG" > "$T.block"
[ -s "$T.block" ] || { echo "readme_size_block.sh: no make size output in $LOG" >&2; exit 1; }
sh "$(dirname "$0")/readme_block.sh" size-output "$T.block" "$README"
