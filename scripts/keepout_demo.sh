#!/bin/sh
# scripts/keepout_demo.sh SWARMIK RESULTS [FIGURE] - make keepout-demo: the KUKA iiwa 14
# (data/robots/iiwa14.urdf to iiwa_link_ee, examples/keepout/iiwa14_spheres.csv) solves
# one target under the shelf of examples/keepout/scene.csv with the hybrid and
# --clearance 0.02; its answer's spheres are placed by `fk --frames --pose` (each sphere's
# centre in its frame, `robot --spheres`, moved by the frame's pose) and drawn among the
# obstacles by scripts/keepout.gp, from the side and from above, into
# RESULTS/keepout_iiwa14.png (and FIGURE, e.g. docs/keepout_iiwa14.png, when given).
set -eu
S=${1:?usage: keepout_demo.sh SWARMIK RESULTS [FIGURE]}
R=${2:?usage: keepout_demo.sh SWARMIK RESULTS [FIGURE]}
FIG=${3-}
ARM="--robot data/robots/iiwa14.urdf --tip iiwa_link_ee"
KEEP="--collision examples/keepout/iiwa14_spheres.csv --obstacles examples/keepout/scene.csv"
TARGET=${KEEPOUT_TARGET:-0.5,0.3,0.7}
mkdir -p "$R"
W=$R/keepout
mkdir -p "$W"
printf 'id,x,y,z\n1,%s\n' "$TARGET" >"$W/target.csv"
# shellcheck disable=SC2086 # option lists
"$S" solve $ARM $KEEP --solver hybrid --clearance 0.02 --no-times -q "$W/target.csv" >"$W/answer.csv"
# the answer's joint values, and every frame's pose for them
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; print "id,q1,q2,q3,q4,q5,q6,q7"; next }
    { printf "1"; for (j = 1; j <= 7; j++) printf ",%s", $c["q" j]; print "" }' "$W/answer.csv" >"$W/q.csv"
# shellcheck disable=SC2086
"$S" fk --frames --pose $ARM "$W/q.csv" >"$W/frames.csv"
# shellcheck disable=SC2086
"$S" robot --spheres $ARM $KEEP >"$W/spheres.csv"
# spheres in the base frame: x,y,z,r (the frame's rotation from its quaternion)
awk -F, 'NR == FNR { if (FNR > 1) { f = $2; x[f] = $3; y[f] = $4; z[f] = $5; qx[f] = $6; qy[f] = $7; qz[f] = $8; qw[f] = $9 } next }
    /^#/ || /^frame/ || /^ignore/ { next }
    { f = $1; a = qx[f]; b = qy[f]; c = qz[f]; w = qw[f]; u = $2; v = $3; s = $4
      X = x[f] + (1 - 2 * (b * b + c * c)) * u + 2 * (a * b - c * w) * v + 2 * (a * c + b * w) * s
      Y = y[f] + 2 * (a * b + c * w) * u + (1 - 2 * (a * a + c * c)) * v + 2 * (b * c - a * w) * s
      Z = z[f] + 2 * (a * c - b * w) * u + 2 * (b * c + a * w) * v + (1 - 2 * (a * a + b * b)) * s
      printf "%.9g %.9g %.9g %.9g\n", X, Y, Z, $5 }' "$W/frames.csv" "$W/spheres.csv" >"$W/arm.dat"
awk -F, 'NR > 1 { printf "%.9g %.9g %.9g\n", $3, $4, $5 }' "$W/frames.csv" >"$W/chain.dat"
# obstacles as outlines in the two views (xz, xy): circles (x y r) and line segments
rm -f "$W/xz" "$W/xy" "$W/xz_c" "$W/xy_c"
awk -F, -v W="$W" 'function seg(f, a1, b1, a2, b2) { printf "%.9g %.9g\n%.9g %.9g\n\n", a1, b1, a2, b2 >> f }
    function capsule(f, a1, b1, a2, b2, r,   dx, dy, l, nx, ny) {
        printf "%.9g %.9g %.9g\n%.9g %.9g %.9g\n", a1, b1, r, a2, b2, r >> (f "_c"); dx = a2 - a1; dy = b2 - b1; l = sqrt(dx * dx + dy * dy)
        if (l > 0) { nx = -dy / l * r; ny = dx / l * r; seg(f, a1 + nx, b1 + ny, a2 + nx, b2 + ny); seg(f, a1 - nx, b1 - ny, a2 - nx, b2 - ny) } }
    /^#/ || NF == 0 { next }
    $1 == "sphere" { printf "%s %s %s\n", $2, $4, $5 >> (W "/xz_c"); printf "%s %s %s\n", $2, $3, $5 >> (W "/xy_c") }
    $1 == "capsule" { capsule(W "/xz", $2, $4, $5, $7, $8); capsule(W "/xy", $2, $3, $5, $6, $8) }
    $1 == "box" { a = $8; b = $9; c = $10; w = $11
        R[1] = 1 - 2 * (b * b + c * c); R[2] = 2 * (a * b - c * w); R[3] = 2 * (a * c + b * w)
        R[4] = 2 * (a * b + c * w); R[5] = 1 - 2 * (a * a + c * c); R[6] = 2 * (b * c - a * w)
        R[7] = 2 * (a * c - b * w); R[8] = 2 * (b * c + a * w); R[9] = 1 - 2 * (a * a + b * b)
        for (k = 0; k < 8; k++) { s1 = (k % 2 ? 1 : -1) * $5; s2 = (int(k / 2) % 2 ? 1 : -1) * $6; s3 = (int(k / 4) ? 1 : -1) * $7
            px[k] = $2 + R[1] * s1 + R[2] * s2 + R[3] * s3; py[k] = $3 + R[4] * s1 + R[5] * s2 + R[6] * s3; pz[k] = $4 + R[7] * s1 + R[8] * s2 + R[9] * s3 }
        for (k = 0; k < 8; k++) for (m = 0; m < 3; m++) { j = k + 2 ^ m; if (int(k / 2 ^ m) % 2 == 0) {
            seg(W "/xz", px[k], pz[k], px[j], pz[j]); seg(W "/xy", px[k], py[k], px[j], py[j]) } } }' examples/keepout/scene.csv
for f in xz xy xz_c xy_c; do [ -e "$W/$f" ] || echo "" >"$W/$f"; done
status=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { printf "status %s, error %.2g m, clearance %.3f m", $c["status"], $c["error_m"], $c["clearance_m"] }' "$W/answer.csv")
echo "keepout-demo: target ($TARGET): $status"
if command -v gnuplot >/dev/null 2>&1; then
    gnuplot -e "dir='$W'; out='$R/keepout_iiwa14.png'; target='$TARGET'; title='KUKA iiwa 14 among obstacles: target ($TARGET), $status'" scripts/keepout.gp
    echo "keepout-demo: figure $R/keepout_iiwa14.png"
    [ -z "$FIG" ] || { cp "$R/keepout_iiwa14.png" "$FIG"; echo "keepout-demo: and $FIG"; }
else
    echo "keepout-demo: gnuplot is not installed: figure skipped (sh mk/deps.sh plots)"
fi
