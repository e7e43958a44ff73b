#!/bin/sh
# mk/readme_paths_block.sh LOG [README] - the docs' copy of `make bench-paths`, from a real
# run: `make bench-paths > build/bench-paths.out && sh mk/readme_paths_block.sh build/bench-paths.out`.
set -eu
LOG=${1:?usage: readme_paths_block.sh LOG [README]}
README=${2:-docs/cli.md}
awk '/^== paths/ { on = 1 } on { print }' "$LOG" | sh "$(dirname "$0")/readme_block.sh" bench-paths - "$README"
