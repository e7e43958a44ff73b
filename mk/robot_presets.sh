#!/bin/sh
# mk/robot_presets.sh SWARMIK - write data/robots/NAME.csv from each preset URDF.
#
# The chains are those of tests/kdl/chains whose URDF lies in data/robots/.
# Run from the top of the tree after a change to the URDF reader or to
# `swarmik robot`; make test checks that the files are what this writes.
set -eu
S=${1:?usage: robot_presets.sh SWARMIK}
while IFS='|' read -r urdf base tip csv; do
    case $urdf in ''|'#'*) continue ;; esac
    [ -n "$csv" ] || continue
    {
        echo "# $(basename "$csv"): the chain $base -> $tip of $(basename "$urdf") (see SOURCES.md),"
        echo "# written by mk/robot_presets.sh: swarmik robot --robot $urdf --base $base --tip $tip"
        "$S" robot --robot "$urdf" --base "$base" --tip "$tip"
    } > "$csv.tmp"
    mv "$csv.tmp" "$csv"
    echo "wrote $csv"
done < tests/kdl/chains
