#!/bin/sh
# scripts/reach_demo.sh SWARMIK RESULTS [FIGURE] - make reach-demo: the reachability map
# of the KUKA iiwa 14 (data/robots/iiwa14.urdf to iiwa_link_ee) at REACH_STEP m (default
# 0.1) with REACH_K orientations (default 50), in two shards on this machine's cores with
# GNU parallel when it is installed, into RESULTS/reach_iiwa14.csv, and its figure
# (scripts/reach.gp) RESULTS/reach_iiwa14.png; with FIGURE, the figure copied there too
# (docs/reach_iiwa14.png, the one docs/reach.md shows).
set -eu
S=${1:?usage: reach_demo.sh SWARMIK RESULTS [FIGURE]}
R=${2:?usage: reach_demo.sh SWARMIK RESULTS [FIGURE]}
FIG=${3-}
STEP=${REACH_STEP:-0.1}
K=${REACH_K:-50}
ARM="--robot data/robots/iiwa14.urdf --tip iiwa_link_ee"
mkdir -p "$R"
map=$R/reach_iiwa14.csv
echo "reach-demo: the iiwa 14 at $STEP m, $K orientations -> $map"
if command -v parallel >/dev/null 2>&1; then
    parallel --will-cite -j2 "$S reach $ARM --step $STEP -k $K -q --part {}/2 > $map.{}" ::: 1 2
    { head -1 "$map.1"; for f in "$map.1" "$map.2"; do sed 1d "$f"; done | LC_ALL=C sort -t, -k1,1g -k2,2g -k3,3g; } >"$map"
    rm -f "$map.1" "$map.2"
else
    "$S" reach $ARM --step "$STEP" -k "$K" -q >"$map"
fi
awk -F, 'NR > 1 { r += $4; t += $5; if ($5 > 0) v++ } END { printf "reach-demo: %d voxels solved, %d of %d poses reached\n", v, r, t }' "$map"
if command -v gnuplot >/dev/null 2>&1; then
    gnuplot -e "map='$map'; out='$R/reach_iiwa14.png'; title='KUKA iiwa 14, $STEP m voxels, $K orientations'" scripts/reach.gp
    echo "reach-demo: figure $R/reach_iiwa14.png"
    [ -z "$FIG" ] || { cp "$R/reach_iiwa14.png" "$FIG"; echo "reach-demo: and $FIG"; }
else
    echo "reach-demo: gnuplot is not installed: figure skipped (sh mk/deps.sh plots)"
fi
