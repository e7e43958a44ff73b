#!/bin/sh
# mk/readme_section.sh NAME HEADING LOG [DOC] - the section of a bench log that starts at the
# line `== HEADING...` (up to the next `== ` line) as DOC's (default docs/cli.md) code block
# between <!-- NAME --> and <!-- end NAME --> (mk/readme_block.sh): a copy of a real run.
set -eu
NAME=${1:?usage: readme_section.sh NAME HEADING LOG [DOC]}
HEAD=${2:?usage: readme_section.sh NAME HEADING LOG [DOC]}
LOG=${3:?usage: readme_section.sh NAME HEADING LOG [DOC]}
DOC=${4:-docs/cli.md}
awk -v h="== $HEAD" 'index($0, h) == 1 { on = 1; print; next } /^== / { on = 0 } on { print }' "$LOG" |
    sh "$(dirname "$0")/readme_block.sh" "$NAME" - "$DOC"
