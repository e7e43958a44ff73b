#!/bin/sh
# mk/readme_singular_block.sh LOG [README] - the docs' copy of `make bench-singular`, from a real
# run: `make bench-singular > build/bench-singular.out && sh mk/readme_singular_block.sh build/bench-singular.out`.
set -eu
LOG=${1:?usage: readme_singular_block.sh LOG [README]}
README=${2:-docs/cli.md}
awk '/^== singular/ { on = 1 } /^== / && !/^== singular/ { on = 0 } on { print }' "$LOG" |
    sh "$(dirname "$0")/readme_block.sh" bench-singular - "$README"
