#!/bin/sh
# mk/readme_prefer_block.sh LOG [README] - the docs' copy of `make bench-prefer`, from a real
# run: `make bench-prefer > build/bench-prefer.out && sh mk/readme_prefer_block.sh build/bench-prefer.out`.
set -eu
LOG=${1:?usage: readme_prefer_block.sh LOG [README]}
sh "$(dirname "$0")/readme_section.sh" bench-prefer preferences "$LOG" "${2:-docs/cli.md}"
