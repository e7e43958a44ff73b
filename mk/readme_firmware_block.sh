#!/bin/sh
# mk/readme_firmware_block.sh LOG [README] - the docs' copy of what the firmware image
# prints, from a real run: `make firmware-run 2>&1 | tee build/fw.log` (or a `make test` log),
# then this script: the lines from the image's banner to its PASS/FAIL line replace the block
# between the docs' firmware-output markers.
set -eu
LOG=${1:?usage: readme_firmware_block.sh LOG [README]}
README=${2:-docs/firmware.md}
T=$(mktemp "${TMPDIR:-/tmp}/swarmik-readme.XXXXXX")
trap 'rm -f "$T" "$T.block"' EXIT INT TERM
awk '/^swarmik .* firmware example: Cortex-M4F/ { on = 1; n = 0 } on { l[++n] = $0 }
     on && /^swarmik-fw: (PASS|FAIL)/ { for (i = 1; i <= n; i++) print l[i]; exit }' "$LOG" > "$T.block"
[ -s "$T.block" ] || { echo "readme_firmware_block.sh: no firmware output in $LOG" >&2; exit 1; }
sh "$(dirname "$0")/readme_block.sh" firmware-output "$T.block" "$README"
