#!/bin/sh
# tests/cli/keepout.sh SWARMIK [REAL] - the collision model on the command line.
#
# fk --clearance against distances worked out apart (awk, from the geometry:
# a one-joint arm's sphere against a sphere, a capsule, a box and a turned
# box; a planar arm's spheres against each other); frames by number and by
# URDF link name; ignore rows (robot file, --collision file) and an SRDF's
# <disable_collisions>; a URDF's <collision> shapes covered by spheres
# (robot --spheres): every sampled point of each shape inside a sphere, and
# every sampled point of the spheres within the stated overshoot of the
# shape; a mesh link's message; every bad input with its FILE:LINE message
# and exit 65; solve's clearance_m against fk --clearance of its answers, the status
# collision, --follow.
set -u
S=${1:?usage: keepout.sh SWARMIK [double|float]}
REAL=${2:-double}
case $S in /*) ;; *) S=$(pwd)/$S ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
. "$ROOT/tests/lib.sh"
t_begin "keepout cli tests ($REAL)" keepout
if [ "$REAL" = float ]; then TOL=2e-6; else TOL=1e-12; fi
run() { # NAME WANT_RC CMD...
    current=$1 want=$2
    shift 2
    timeout 60 "$@" </dev/null >"$T/out" 2>"$T/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then pass; else fail "exit $rc, expected $want"; fi
}
# near GOT WANT: |GOT - WANT| <= TOL
near() { awk -v g="$1" -v w="$2" -v t="$TOL" 'BEGIN { d = g - w; if (d < 0) d = -d; print (d <= t ? "ok" : g " vs " w) }'; }
# the clearance_m column (the last) of fk's one output row
clearance() { awk -F, 'NR == 2 { print $NF }' "$T/out"; }

# ---- fk --clearance against distances worked apart -------------------------------------------
# One revolute joint, a = 1: frame 1's origin is (cos q, sin q, 0); a sphere of radius 0.1 there.
echo "1,0,0,0,-180,180" >"$T/one.csv"
echo "1,0,0,0,0.1" >"$T/one_s.csv"
obst() { printf '%s\n' "$1" >"$T/ob.csv"; }
# distance from (cos q, sin q, 0) to each obstacle, minus the arm sphere's 0.1
want() { # OBSTACLE-KIND Q
    awk -v k="$1" -v q="$2" 'function hypot3(a, b, c) { return sqrt(a * a + b * b + c * c) }
        function out(v, h) { v = (v < 0 ? -v : v) - h; return v > 0 ? v : 0 }
        BEGIN { pi = atan2(0, -1); x = cos(q * pi / 180); y = sin(q * pi / 180); z = 0
        if (k == "sphere") d = hypot3(x - 1.05, y, z) - 0.1
        if (k == "capsule") { d = hypot3(x - 1, y - 1, 0) - 0.2 }     # segment (1,1,-1)-(1,1,1)
        if (k == "box") d = hypot3(out(x - 2, 0.5), out(y, 0.5), out(z, 0.5))
        if (k == "tbox") { u = (x - 2) * cos(pi / 4) + y * sin(pi / 4); v = -(x - 2) * sin(pi / 4) + y * cos(pi / 4)
                           d = hypot3(out(u, 0.5), out(v, 0.5), out(z, 0.5)) }
        printf "%.17g\n", d - 0.1 }'
}
for q in 0 30 90 -135; do
    for k in sphere capsule box tbox; do
        case $k in
        sphere) obst "sphere,1.05,0,0,0.1" ;;
        capsule) obst "capsule,1,1,-1,1,1,1,0.2" ;;
        box) obst "box,2,0,0,0.5,0.5,0.5,0,0,0,1" ;;
        tbox) obst "box,2,0,0,0.5,0.5,0.5,0,0,0.38268343236508978,0.92387953251128674" ;;
        esac
        run "fk --clearance, $k, q = $q" 0 "$S" fk -r "$T/one.csv" --collision "$T/one_s.csv" --obstacles "$T/ob.csv" -- "$q"
        ok_if "$current: clearance_m" "$(near "$(clearance)" "$(want $k "$q")")"
    done
done
run "fk --clearance header" 0 "$S" fk -r "$T/one.csv" --collision "$T/one_s.csv" --obstacles "$T/ob.csv" 0
ok_if "$current" "$(head -1 "$T/out" | awk '$0 == "x,y,z,clearance_m" { print "ok"; exit } { print }')"
# Several obstacles: the least of their distances.
printf 'sphere,1.05,0,0,0.1\ncapsule,1,1,-1,1,1,1,0.2\nbox,2,0,0,0.5,0.5,0.5,0,0,0,1\n' >"$T/three.csv"
run "three obstacles" 0 "$S" fk -r "$T/one.csv" --collision "$T/one_s.csv" --obstacles "$T/three.csv" 90
ok_if "$current: the least" "$(near "$(clearance)" "$(want capsule 90)")"
# CSV input, --frames, --pose: the column at the end of every row.
printf 'id,q1\n7,0\n8,90\n' >"$T/q1.csv"
run "fk --clearance from CSV" 0 "$S" fk -r "$T/one.csv" --collision "$T/one_s.csv" --obstacles "$T/three.csv" "$T/q1.csv"
ok_if "$current" "$(awk -F, -v a="$(want sphere 0)" -v b="$(want capsule 90)" -v t="$TOL" '
    NR == 1 { if ($0 != "id,x,y,z,clearance_m") { print "header " $0; exit } next }
    { w = NR == 2 ? a : b; d = $5 - w; if (d < 0) d = -d; if (d > t) { print "row " NR ": " $5; exit } }
    END { if (NR == 3) print "ok" }' "$T/out")"
run "fk --clearance --frames --pose" 0 "$S" fk -r "$T/one.csv" --collision "$T/one_s.csv" --obstacles "$T/three.csv" --frames --pose 0
ok_if "$current" "$(awk -F, -v w="$(want sphere 0)" -v t="$TOL" 'NR == 1 { if ($0 != "frame,x,y,z,qx,qy,qz,qw,clearance_m") { print "header " $0; exit } next }
    { d = $9 - w; if (d < 0) d = -d; if (NF != 9 || d > t) { print "row " NR ": " $0; exit } } END { if (NR == 3) print "ok" }' "$T/out")"

# Self-collision: a planar arm of three joints, a = 0.5 each; spheres on frames 1 and 3 (not
# neighbours) and on frame 2 (a neighbour of both: never checked).
printf '0.5,0,0,0,-180,180\n0.5,0,0,0,-180,180\n0.5,0,0,0,-180,180\n' >"$T/planar.csv"
printf 'frame,x,y,z,r\n1,0,0,0,0.05\n2,0,0,0,0.3\n3,0,0,0,0.05\n' >"$T/planar_s.csv"
self_want() { awk -v a="$1" -v b="$2" -v c="$3" 'BEGIN { pi = atan2(0, -1); a *= pi / 180; b *= pi / 180; c *= pi / 180
    x1 = 0.5 * cos(a); y1 = 0.5 * sin(a); x3 = x1 + 0.5 * cos(a + b) + 0.5 * cos(a + b + c); y3 = y1 + 0.5 * sin(a + b) + 0.5 * sin(a + b + c)
    printf "%.17g\n", sqrt((x3 - x1) ^ 2 + (y3 - y1) ^ 2) - 0.1 }'; }
for qs in "0 0 0" "10 170 -170" "-40 150 150" "0 120 120"; do
    # shellcheck disable=SC2086 # three angles
    run "self-collision at $qs" 0 "$S" fk -r "$T/planar.csv" --collision "$T/planar_s.csv" -- $qs
    # shellcheck disable=SC2086
    ok_if "$current" "$(near "$(clearance)" "$(self_want $qs)")"
done
# ignore rows: in the robot file, or in the --collision file: no pair is left
{ cat "$T/planar.csv"; echo "ignore,3,1"; } >"$T/planar_ig.csv"
run "robot file ignore row" 0 "$S" fk -r "$T/planar_ig.csv" --collision "$T/planar_s.csv" 0 120 120
ok_if "$current: no pair" "$( [ "$(clearance)" = inf ] && echo ok || clearance)"
run "robot file with an ignore row, no model" 0 "$S" fk -r "$T/planar_ig.csv" 0 120 120
ok_if "$current: positions as before" "$(awk -F, 'NR == 1 && $0 == "x,y,z" { h = 1 } END { print (h && NR == 2 ? "ok" : "output changed") }' "$T/out")"
run "robot keeps a robot file's ignore rows" 0 "$S" robot -r "$T/planar_ig.csv"
ok_if "$current" "$(tail -1 "$T/out" | awk '$0 == "ignore,3,1" { print "ok"; exit } { print }')"
{ cat "$T/planar_s.csv"; echo "ignore,1,3"; } >"$T/planar_sig.csv"
run "collision file ignore row" 0 "$S" fk -r "$T/planar.csv" --collision "$T/planar_sig.csv" 0 120 120
ok_if "$current: no pair" "$( [ "$(clearance)" = inf ] && echo ok || clearance)"
run "robot --spheres prints the model" 0 "$S" robot --spheres -r "$T/planar_ig.csv" --collision "$T/planar_s.csv"
ok_if "$current" "$(grep -v '^#' "$T/out" | awk 'NR == 1 && $0 == "frame,x,y,z,r" { h = 1 } /^ignore,1,3$/ { i = 1 } /^[0-9]/ { n++ } END { print (h && i && n == 3 ? "ok" : "bad") }')"
cp "$T/out" "$T/model.csv"
run "robot --spheres reads back" 0 "$S" fk -r "$T/planar.csv" --collision "$T/model.csv" 0 120 120
ok_if "$current: the ignore row too" "$( [ "$(clearance)" = inf ] && echo ok || clearance)"

# ---- URDF: link names, <collision> shapes, meshes, SRDF --------------------------------------
# base (a box), j1 about z -> l1 (a cylinder along z), j2 about z at z = 0.4 -> l2 (a capsule
# and a sphere), a fixed joint -> l3 (a box turned by rpy); l4 hangs behind a prismatic joint
# off the chain (its sphere is no part of the model).
cat >"$T/arm.urdf" <<'EOF'
<?xml version="1.0"?>
<robot name="two">
  <link name="base"><collision><origin xyz="0 0 -0.05"/><geometry><box size="0.3 0.2 0.1"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision></link>
  <link name="l2">
    <collision><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/><geometry><capsule radius="0.04" length="0.3"/></geometry></collision>
    <collision><origin xyz="0.3 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <link name="l3"><collision><origin xyz="0.05 0 0" rpy="0.3 0 0.2"/><geometry><box size="0.1 0.06 0.02"/></geometry></collision></link>
  <link name="l4"><collision><geometry><sphere radius="9"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/><limit lower="-3" upper="3"/></joint>
  <joint name="j3" type="fixed"><parent link="l2"/><child link="l3"/><origin xyz="0.35 0 0"/></joint>
  <joint name="j4" type="prismatic"><parent link="l1"/><child link="l4"/><axis xyz="1 0 0"/><limit lower="0" upper="1"/></joint>
</robot>
EOF
run "robot --spheres from <collision>" 0 "$S" robot --spheres -r "$T/arm.urdf" --tip l3
cp "$T/out" "$T/arm_model.csv"
ok_if "$current: every shape, its spheres" "$(awk -F, '/^# link/ { split($0, w, ": "); split(w[3], c, " "); shapes++; want += c[1] } /^[0-9]/ { n++ }
    END { print (shapes == 5 && n == want ? "ok" : shapes " shapes, " n " spheres, " want " stated") }' "$T/out")"
ok_if "$current: nothing of the link off the chain" "$(grep -q 'link l4' "$T/out" && echo "l4 is in" || echo ok)"
# The same shapes by hand in each frame: base and l1 in their own frames (frame 0 = the base
# link, frame 1 = l1: axes along z), l2 and l3 in frame 2 = the end effector (the tip l3:
# frame 2 is l3's frame, l2 = l3 moved back 0.35 along x), each shape's points in that frame.
# cover SHAPE-LINE-PATTERN FRAME KIND DIMS... CENTRE(x,y,z) AXES(9, rows): sampled points of
# the shape inside the union (within TOL); sampled points of each sphere within the stated
# overshoot of the shape.
cover() {
    awk -F, -v pat="$1" -v fr="$2" -v kind="$3" -v d1="$4" -v d2="$5" -v d3="$6" -v cen="$7" -v axes="$8" -v t="$TOL" '
    function dist_shape(px, py, pz,   lx, ly, lz, dx, dy, dz, h, r, m) {  # the shape, in its own coordinates
        px -= C[1]; py -= C[2]; pz -= C[3]
        lx = A[1] * px + A[4] * py + A[7] * pz; ly = A[2] * px + A[5] * py + A[8] * pz; lz = A[3] * px + A[6] * py + A[9] * pz
        if (kind == "box") { dx = ab(lx) - d1 / 2; dy = ab(ly) - d2 / 2; dz = ab(lz) - d3 / 2
            return sqrt(pos(dx) ^ 2 + pos(dy) ^ 2 + pos(dz) ^ 2) }
        r = sqrt(lx * lx + ly * ly)
        if (kind == "cylinder") { dx = r - d1; dz = ab(lz) - d2 / 2; return sqrt(pos(dx) ^ 2 + pos(dz) ^ 2) }
        if (kind == "capsule") { h = lz; if (h > d2 / 2) h = d2 / 2; if (h < -d2 / 2) h = -d2 / 2
            return pos(sqrt(r * r + (lz - h) ^ 2) - d1) }
        return pos(sqrt(r * r + lz * lz) - d1) }
    function ab(v) { return v < 0 ? -v : v }
    function pos(v) { return v > 0 ? v : 0 }
    function to_frame(lx, ly, lz) {  # a point of the shape (own coordinates) into the frame
        X = C[1] + A[1] * lx + A[2] * ly + A[3] * lz; Y = C[2] + A[4] * lx + A[5] * ly + A[6] * lz; Z = C[3] + A[7] * lx + A[8] * ly + A[9] * lz }
    function inside(x, y, z,   k, best, v) { best = 1e9
        for (k = 1; k <= n; k++) { v = sqrt((x - sx[k]) ^ 2 + (y - sy[k]) ^ 2 + (z - sz[k]) ^ 2) - sr[k]; if (v < best) best = v }
        return best }
    BEGIN { split(cen, C, " "); split(axes, A, " "); pi = atan2(0, -1) }
    $0 ~ "^# link " pat "[: ]" { on = 1; split($0, w, "overshoot "); over = w[2] + 0; next }
    /^#/ { on = 0 }
    on && /^[0-9]/ { if ($1 != fr) { print "frame " $1 " not " fr; bad = 1 } n++; sx[n] = $2; sy[n] = $3; sz[n] = $4; sr[n] = $5 }
    END {
        if (bad) exit
        if (n == 0) { print "no spheres for " pat; exit }
        worst = 0   # shape points: on its surface, a grid of them
        for (i = 0; i <= 20; i++) for (j = 0; j <= 20; j++) {
            u = i / 20; v = j / 20
            if (kind == "box") {
                for (f = 0; f < 6; f++) { a = (u - 0.5) * (f < 2 ? d2 : d1); b = (v - 0.5) * (f < 4 ? d3 : d2)
                    if (f < 2) to_frame((f ? 0.5 : -0.5) * d1, a, b); else if (f < 4) to_frame(a, (f == 3 ? 0.5 : -0.5) * d2, b)
                    else to_frame(a, b, (f == 5 ? 0.5 : -0.5) * d3)
                    e = inside(X, Y, Z); if (e > worst) worst = e } }
            else if (kind == "cylinder") { to_frame(d1 * cos(2 * pi * u), d1 * sin(2 * pi * u), (v - 0.5) * d2); e = inside(X, Y, Z); if (e > worst) worst = e
                to_frame(v * d1 * cos(2 * pi * u), v * d1 * sin(2 * pi * u), d2 / 2); e = inside(X, Y, Z); if (e > worst) worst = e }
            else if (kind == "capsule") { to_frame(d1 * cos(2 * pi * u), d1 * sin(2 * pi * u), (v - 0.5) * d2); e = inside(X, Y, Z); if (e > worst) worst = e
                th = v * pi / 2; to_frame(d1 * cos(th) * cos(2 * pi * u), d1 * cos(th) * sin(2 * pi * u), d2 / 2 + d1 * sin(th)); e = inside(X, Y, Z); if (e > worst) worst = e }
            else { th = (v - 0.5) * pi; to_frame(d1 * cos(th) * cos(2 * pi * u), d1 * cos(th) * sin(2 * pi * u), d1 * sin(th)); e = inside(X, Y, Z); if (e > worst) worst = e } }
        if (worst > t) { print pat ": a point of the shape " worst " m outside the spheres"; exit }
        far = 0     # sphere points: none farther from the shape than the overshoot
        for (k = 1; k <= n; k++) for (i = 0; i <= 24; i++) for (j = 0; j <= 12; j++) {
            th = (j / 12 - 0.5) * pi; ph = 2 * pi * i / 24
            e = dist_shape(sx[k] + sr[k] * cos(th) * cos(ph), sy[k] + sr[k] * cos(th) * sin(ph), sz[k] + sr[k] * sin(th)); if (e > far) far = e }
        if (far > over * 1.001 + t) { print pat ": a sphere point " far " m from the shape, overshoot says " over; exit }
        if (far < over * 0.9 - t) { print pat ": the overshoot " over " is not attained (" far ")"; exit }
        print "ok" }' "$T/arm_model.csv"
}
I="1 0 0 0 1 0 0 0 1"
ok_if "base box covered" "$(cover base 0 box 0.3 0.2 0.1 "0 0 -0.05" "$I")"
ok_if "l1 cylinder covered" "$(cover l1 1 cylinder 0.05 0.4 0 "0 0 0.2" "$I")"
# l2's capsule: turned by pitch pi/2 (its z along x), centre 0.15 along x, i.e. -0.2 in l3's frame
ok_if "l2 capsule covered" "$(cover "l2: capsule" 2 capsule 0.04 0.3 0 "-0.2 0 0" "0 0 1 0 1 0 -1 0 0")"
# l3's box: rpy (0.3, 0, 0.2), centre 0.05 along x; R = Rz(0.2) Ry(0) Rx(0.3)
R3=$(awk 'BEGIN { r = 0.3; y = 0.2; printf "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g", cos(y), -sin(y) * cos(r), sin(y) * sin(r), sin(y), cos(y) * cos(r), -cos(y) * sin(r), 0, sin(r), cos(r) }')
ok_if "l3 turned box covered" "$(cover l3 2 box 0.1 0.06 0.02 "0.05 0 0" "$R3")"
# The sphere of l2 (a sphere shape: itself), at x = 0.3 - 0.35 in frame 2
ok_if "l2 sphere is itself" "$(awk -F, -v t="$TOL" '/^# link l2: sphere/ { on = 1; next } on { d = ($2 + 0.05); if (d < 0) d = -d; e = $5 - 0.06; if (e < 0) e = -e; print ($1 == 2 && d <= t && $3 == 0 && $4 == 0 && e <= t ? "ok" : $0); exit }' "$T/arm_model.csv")"

# Link names and frame numbers: the same model.
printf 'l1,0,0,0.3,0.05\nl3,0,0,0,0.05\nbase,0.1,0,0,0.02\n' >"$T/by_name.csv"
printf '1,0,0,0.3,0.05\n2,0,0,0,0.05\n0,0.1,0,0,0.02\n' >"$T/by_number.csv"
echo "sphere,0.3,0.2,0.3,0.05" >"$T/ball.csv"
run "frames by link name" 0 "$S" fk -r "$T/arm.urdf" --tip l3 --collision "$T/by_name.csv" --obstacles "$T/ball.csv" 20 40
cp "$T/out" "$T/by_name.out"
run "frames by number" 0 "$S" fk -r "$T/arm.urdf" --tip l3 --collision "$T/by_number.csv" --obstacles "$T/ball.csv" 20 40
ok_if "link names are their frames" "$(cmp -s "$T/out" "$T/by_name.out" && echo ok || echo differ)"
# l2 and l3 are one frame (a fixed joint between): a sphere on l2 is a sphere on frame 2 moved by l3's offset
printf 'l2,0.35,0,0,0.05\n' >"$T/l2.csv"
printf 'l3,0,0,0,0.05\n' >"$T/l3.csv"
run "a link behind a fixed joint" 0 "$S" fk -r "$T/arm.urdf" --tip l3 --collision "$T/l2.csv" --obstacles "$T/ball.csv" 20 40
cp "$T/out" "$T/l2.out"
run "its child link" 0 "$S" fk -r "$T/arm.urdf" --tip l3 --collision "$T/l3.csv" --obstacles "$T/ball.csv" 20 40
ok_if "fixed joints carry the link's frame" "$(near "$(clearance)" "$(awk -F, 'NR == 2 { print $NF }' "$T/l2.out")")"
# SRDF: base and l3 (frames 0 and 2) never checked; a link off the chain is passed over
cat >"$T/arm.srdf" <<'EOF'
<?xml version="1.0"?>
<robot name="two">
  <group name="arm"><chain base_link="base" tip_link="l3"/></group>
  <disable_collisions link1="base" link2="l3" reason="Never"/>
  <disable_collisions link1="l4" link2="l3" reason="Adjacent"/>
</robot>
EOF
run "--srdf" 0 "$S" robot --spheres -r "$T/arm.urdf" --tip l3 --srdf "$T/arm.srdf"
ok_if "$current: its pair" "$(grep -c '^ignore,' "$T/out" | awk '{ print ($1 == 1 ? "ok" : $1 " ignore rows") }')"
out_has "ignore,0,2"
printf 'base,0,0,0,0.05\nl3,0,0,0,0.05\n' >"$T/two_s.csv"
run "--srdf drops the pair" 0 "$S" fk -r "$T/arm.urdf" --tip l3 --collision "$T/two_s.csv" --srdf "$T/arm.srdf" 0 0
ok_if "$current" "$( [ "$(clearance)" = inf ] && echo ok || clearance)"
run "without it the pair counts" 0 "$S" fk -r "$T/arm.urdf" --tip l3 --collision "$T/two_s.csv" 0 0
ok_if "$current" "$(near "$(clearance)" "$(awk 'BEGIN { printf "%.17g", sqrt(0.35 * 0.35 + 0.4 * 0.4) - 0.1 }')")"

# A mesh: one message per link of the chain, naming --collision; with a --collision file, fine.
sed -e 's|<cylinder radius="0.05" length="0.4"/>|<mesh filename="l1.stl"/>|' \
    -e 's|<box size="0.1 0.06 0.02"/>|<mesh filename="l3.dae"/>|' "$T/arm.urdf" >"$T/mesh.urdf"
run "mesh geometry" 65 "$S" fk -r "$T/mesh.urdf" --tip l3 --clearance 0 0
err_has "mesh.urdf:4: link 'l1': its <collision> is a mesh: give the link's spheres with --collision FILE"
err_has "mesh.urdf:9: link 'l3'"
run "mesh geometry with --collision" 0 "$S" fk -r "$T/mesh.urdf" --tip l3 --collision "$T/by_name.csv" 0 0

# ---- bad input: FILE:LINE: what, exit 65 -----------------------------------------------------
bad_case() { # NAME OPTION CONTENT MESSAGE [ROBOT-ARGS]
    printf '%b' "$3" >"$T/bad.csv"
    r="-r $T/planar.csv"
    [ "$2" = --obstacles ] && r="$r --collision $T/planar_s.csv"
    # shellcheck disable=SC2086 # robot arguments
    run "bad: $1" 65 "$S" fk ${5:-$r} "$2" "$T/bad.csv" 0 0 0
    err_has "bad.csv:$4"
}
bad_case "negative sphere radius" --collision '1,0,0,0,0.1\n2,0,0,0,-0.1\n' "2: radius -0.1 is negative"
bad_case "unknown frame" --collision '1,0,0,0,0.1\nelbow,0,0,0,0.1\n' "2: unknown frame 'elbow': a frame number 0..3 (fk --frames)"
bad_case "frame beyond the chain" --collision '# a comment\n\n4,0,0,0,0.1\n' "3: frame 4 is beyond the chain (frames 0..3, fk --frames)"
bad_case "sphere fields" --collision '1,0,0,0\n' "1: a sphere row has 5 fields (frame,x,y,z,r), not 4"
bad_case "sphere number" --collision '1,0,zero,0,0.1\n' "1: y: 'zero'"
bad_case "no spheres" --collision '# none\n' " no spheres (rows frame,x,y,z,r)"
bad_case "ignore frame" --collision '1,0,0,0,0.1\nignore,1,9\n' "2: frame 9 is beyond the chain"
awk 'BEGIN { for (i = 0; i < 65; i++) print "1,0,0," i / 100 ",0.01" }' >"$T/many.csv"
run "bad: more spheres than the build allows" 65 "$S" fk -r "$T/planar.csv" --collision "$T/many.csv" 0 0 0
err_has "many.csv:65: more than 64 spheres (SWARMIK_MAX_SPHERES of this build)"
bad_case "unknown link" --collision 'l1,0,0,0,0.1\nwrist,0,0,0,0.1\n' "2: unknown link 'wrist': not in" "-r $T/arm.urdf --tip l3"
bad_case "link off the chain" --collision 'l4,0,0,0,0.1\n' "1: link 'l4' is not fixed to the chain" "-r $T/arm.urdf --tip l3"
bad_case "negative obstacle radius" --obstacles 'sphere,1,0,0,0.1\ncapsule,0,0,0,1,0,0,-0.2\n' "2: radius -0.2 is negative"
bad_case "negative half size" --obstacles 'box,1,0,0,0.1,-0.1,0.1,0,0,0,1\n' "1: half size -0.1 is negative"
bad_case "box quaternion not unit" --obstacles 'box,1,0,0,0.1,0.1,0.1,0,0,0.5,0.5\n' "1: box quaternion (qx,qy,qz,qw) has length 0.707106781, not 1"
bad_case "empty obstacle file" --obstacles '' " no obstacles"
bad_case "obstacle file of comments" --obstacles '# only this\n\n' " no obstacles"
bad_case "unknown obstacle" --obstacles 'cone,0,0,0,1\n' "1: unknown obstacle 'cone' (sphere, capsule or box)"
bad_case "obstacle fields" --obstacles 'capsule,0,0,0,1,0,0\n' "1: a capsule row has 8 fields, not 7"
bad_case "obstacle number" --obstacles 'sphere,0,0,nan,1\n' "1: z: 'nan'"
awk 'BEGIN { for (i = 0; i < 17; i++) print "sphere," i ",5,5,0.1" }' >"$T/many_ob.csv"
run "bad: more obstacles than the build allows" 65 "$S" fk -r "$T/planar.csv" --collision "$T/planar_s.csv" --obstacles "$T/many_ob.csv" 0 0 0
err_has "many_ob.csv:17: more than 16 obstacles (SWARMIK_MAX_OBSTACLES of this build)"
bad_case "robot file ignore beyond the chain" -r '0.5,0,0,0,-180,180\nignore,0,2\n' "2: ignore: frame 2 is beyond the chain (frames 0..1)" " "
printf '<robot><disable_collisions link1="base" link2="l3"></robot>\n' >"$T/bad.srdf"
run "bad: malformed SRDF" 65 "$S" fk -r "$T/arm.urdf" --tip l3 --collision "$T/two_s.csv" --srdf "$T/bad.srdf" 0 0
err_has "bad.srdf:1: not well-formed XML"
printf '<robot>\n <disable_collisions link1="base" link2="elbow"/>\n</robot>\n' >"$T/bad.srdf"
run "bad: SRDF link" 65 "$S" fk -r "$T/arm.urdf" --tip l3 --collision "$T/two_s.csv" --srdf "$T/bad.srdf" 0 0
err_has "bad.srdf:2: <disable_collisions>: no link 'elbow' in"
printf '<robot>\n <disable_collisions link1="base"/>\n</robot>\n' >"$T/bad.srdf"
run "bad: SRDF pair" 65 "$S" fk -r "$T/arm.urdf" --tip l3 --collision "$T/two_s.csv" --srdf "$T/bad.srdf" 0 0
err_has "bad.srdf:2: <disable_collisions> needs link1 and link2"
sed 's|<cylinder radius="0.05" length="0.4"/>|<cylinder radius="-0.05" length="0.4"/>|' "$T/arm.urdf" >"$T/negcyl.urdf"
run "bad: URDF cylinder radius" 65 "$S" fk -r "$T/negcyl.urdf" --tip l3 --clearance 0 0
err_has "negcyl.urdf:4: <cylinder radius=\"-0.05\">: a negative radius"
run "bad: --srdf on a robot file" 2 "$S" fk -r "$T/planar.csv" --collision "$T/planar_s.csv" --srdf "$T/arm.srdf" 0 0 0
err_has "--srdf names the links of a URDF"
run "bad: a model with no spheres" 65 "$S" fk -r "$T/planar.csv" --obstacles "$T/ball.csv" 0 0 0
err_has "no collision spheres: give them with --collision FILE"
run "bad: missing file" 66 "$S" fk -r "$T/planar.csv" --collision "$T/nothing.csv" 0 0 0

# ---- the examples: they load, the ready poses are clear, a folded wrist is not --------------
# shellcheck disable=SC2086 # option lists
run "iiwa 14 example, upright" 0 "$S" fk -r "$ROOT/data/robots/iiwa14.urdf" --tip iiwa_link_ee --collision "$ROOT/examples/keepout/iiwa14_spheres.csv" --obstacles "$ROOT/examples/keepout/scene.csv" 0 30 0 -60 0 45 0
ok_if "$current: clear" "$(clearance | awk '{ print ($1 > 0 ? "ok" : $1) }')"
run "Panda example, ready pose" 0 "$S" fk -r "$ROOT/data/robots/panda.urdf" --tip panda_hand --collision "$ROOT/examples/keepout/panda_spheres.csv" 0 -45 0 -135 0 90 45
ok_if "$current: clear" "$(clearance | awk '{ print ($1 > 0 ? "ok" : $1) }')"
run "Panda example, hand folded onto the forearm" 0 "$S" fk -r "$ROOT/data/robots/panda.urdf" --tip panda_hand --collision "$ROOT/examples/keepout/panda_spheres.csv" 0 0 0 -5 0 0 0
ok_if "$current: self-collision" "$(clearance | awk '{ print ($1 < 0 ? "ok" : $1) }')"
cp "$T/out" "$T/folded.out"
# links below the tip behind fixed joints ride on the last frame: the hand with --tip panda_link8
run "Panda example, chain to panda_link8" 0 "$S" fk -r "$ROOT/data/robots/panda.urdf" --tip panda_link8 --collision "$ROOT/examples/keepout/panda_spheres.csv" 0 0 0 -5 0 0 0
ok_if "$current: the hand's spheres where they were" "$(near "$(clearance)" "$(awk -F, 'NR == 2 { print $NF }' "$T/folded.out")")"

# ---- solve: clearance_m and the status collision ----------------------------------------------
IIWA="-r $ROOT/data/robots/iiwa14.urdf --tip iiwa_link_ee"
KEEP="--collision $ROOT/examples/keepout/iiwa14_spheres.csv --obstacles $ROOT/examples/keepout/scene.csv"
# shellcheck disable=SC2086 # option lists
"$S" sample -n 20 --seed 5 $IIWA >"$T/targets.csv" 2>"$T/err"
# shellcheck disable=SC2086
run "solve with a model" 0 "$S" solve $IIWA $KEEP --solver hybrid --no-times "$T/targets.csv"
cp "$T/out" "$T/solved.csv"
ok_if "$current: clearance_m before status" "$(awk -F, 'NR == 1 { print ($(NF - 1) == "clearance_m" && $NF == "status" ? "ok" : $0); exit }' "$T/solved.csv")"
# each answer's clearance_m is what fk --clearance says of its joint values
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; printf "id"; for (j = 1; j <= 7; j++) printf ",q%d", j; print ""; next }
    { printf "%s", $c["id"]; for (j = 1; j <= 7; j++) printf ",%s", $c["q" j]; print "" }' "$T/solved.csv" >"$T/answers.csv"
# shellcheck disable=SC2086
run "fk --clearance of the answers" 0 "$S" fk $IIWA $KEEP "$T/answers.csv"
ok_if "solve's clearance_m is fk's" "$(awk -F, -v t="$TOL" 'NR == FNR { if (FNR > 1) w[$1] = $(NF - 1); next }
    FNR > 1 { d = $NF - w[$1]; if (d < 0) d = -d; if (d > t) { print "id " $1 ": " $NF " vs " w[$1]; bad = 1; exit } n++ }
    END { if (!bad) print (n == 20 ? "ok" : n " rows") }' "$T/solved.csv" "$T/out")"
# A clearance no answer keeps: no row is ok; within the tolerance is a collision, else not converged.
# shellcheck disable=SC2086
run "solve --clearance 10" 0 "$S" solve $IIWA $KEEP --clearance 10 --solver hybrid --no-times "$T/targets.csv"
ok_if "$current: collision or not_converged, never ok" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { e = $c["error_m"] + 0; s = $NF; if (s == "ok" || (s == "collision") != (e <= 1e-6) || $c["clearance_m"] >= 10) { print "row " NR ": " s " " e " " $c["clearance_m"]; bad = 1; exit } if (s == "collision") k++ }
    END { if (!bad) print (k > 0 ? "ok" : "no collision status") }' "$T/out")"
# --follow: the column on every row of the path
# shellcheck disable=SC2086
run "solve --follow with a model" 0 "$S" solve $IIWA $KEEP --clearance 0.01 --follow --solver hybrid --no-times "$T/targets.csv"
ok_if "$current" "$(awk -F, 'NR == 1 { n = NF; ok = $(NF - 1) == "clearance_m"; next } NF != n || $(NF - 1) == "" { ok = 0 } END { print (ok && NR == 21 ? "ok" : "bad rows") }' "$T/out")"
# solve without keep-out options: no column (the output of before)
# shellcheck disable=SC2086
run "solve without a model" 0 "$S" solve $IIWA --solver hybrid --no-times "$T/targets.csv"
ok_if "$current: no clearance_m" "$(head -1 "$T/out" | grep -q clearance_m && echo "has the column" || echo ok)"
run "bad: --clearance -1" 2 "$S" solve --clearance -1 "$T/targets.csv"
err_has "--clearance '-1': expected metres, 0 or more"
run "bad: --clearance x" 2 "$S" solve --clearance x "$T/targets.csv"

t_end
