#!/bin/sh
# mk/readme_callgrind_block.sh LOG [README] - the docs' copy of `make bench-callgrind`, from
# a real run: `make bench-callgrind > build/callgrind.out && sh mk/readme_callgrind_block.sh build/callgrind.out`.
set -eu
LOG=${1:?usage: readme_callgrind_block.sh LOG [README]}
README=${2:-docs/performance.md}
awk '/^solve,instructions/ { on = 1 } on && /^[a-z]/ { print }' "$LOG" | sh "$(dirname "$0")/readme_block.sh" bench-callgrind - "$README"
