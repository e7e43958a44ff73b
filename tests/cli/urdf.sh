#!/bin/sh
# tests/cli/urdf.sh SWARMIK [REAL] - robots beyond the paper's, through the real binary.
#
# Robot-file rows (frame, prismatic, continuous, dh,modified, comments after
# a row), each checked against an independent equivalent (the paper's arm
# rewritten in Craig's convention, a tool frame as an extra DH row, values
# worked out by hand); URDFs (the presets and tests/kdl's own) and every
# bad-URDF case with its FILE:LINE message and exit 65;
# fk --pose; sample | solve --solver hybrid on every URDF chain: every
# target ok (1e-9 m in double) within the limits, checked again with fk.
set -u
S=${1:?usage: urdf.sh SWARMIK [double|float]}
REAL=${2:-double}
case $S in /*) ;; *) S=$(pwd)/$S ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
ARM=$ROOT/data/paper_arm.csv
. "$ROOT/tests/lib.sh"
t_begin "urdf cli tests ($REAL)" urdf
if [ "$REAL" = float ]; then TOL=2e-5; SOLVE_TOL=1e-5; FKTOL=2e-5; else TOL=1e-12; SOLVE_TOL=1e-9; FKTOL=2e-9; fi
run() {
    current=$1 want=$2; shift 2
    "$@" </dev/null >"$T/out" 2>"$T/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then passed=$((passed + 1)); else fail "exit $rc, expected $want"; fi
}
# close FILE_A FILE_B TOL : same shape, every numeric field within TOL (absolute)
close() {
    awk -F, -v t="$3" 'NR == FNR { a[FNR] = $0; n = FNR; next }
        { if (!(FNR in a)) { print "extra row " FNR; bad = 1; exit }
          split(a[FNR], f, ","); if (length(f) != NF) { print "row " FNR " fields"; bad = 1; exit }
          for (i = 1; i <= NF; i++) { d = f[i] - $i; if (d < 0) d = -d; if (d > t) { print "row " FNR " col " i ": " f[i] " vs " $i; bad = 1; exit } } }
        END { if (!bad && FNR != n) print "rows " FNR " vs " n; else if (!bad) print "ok" }' "$1" "$2"
}

# ---- robot files: the new rows ---------------------------------------------
# '#' after a row: the paper's arm with comments everywhere is the same arm.
sed -e 's/$/  # a comment/' -e 's/^#.*  # a comment$/# plain/' "$ARM" >"$T/commented.csv"
printf 'q1,q2,q3,q4,q5,q6,q7\n45,0,45,0,45,0,0\n-30,-45,100,-60,20,-80,85\n10,20,30,40,50,60,70\n' >"$T/q7.csv"
run "comments after rows" 0 "$S" fk --pose --robot "$T/commented.csv" "$T/q7.csv"
cp "$T/out" "$T/commented.out"
run "paper arm pose" 0 "$S" fk --pose "$T/q7.csv"
ok_if "comments after rows read as before" "$(close "$T/out" "$T/commented.out" 0)"

# The paper's arm in Craig's convention: row i holds a_{i-1}, alpha_{i-1}, d_i,
# and the last a, alpha move into a tool frame (Tx(a7) Rx(alpha7)).
{ echo "dh,modified"; awk -F, 'BEGIN { pa = 0; pl = 0 } /^[-0-9]/ { print pa "," pl "," $3 "," $4 "," $5 "," $6; pa = $1; pl = $2 }
      END { print "frame," pa ",0,0," pl ",0,0" }' "$ARM"; } >"$T/craig.csv"
run "modified DH" 0 "$S" fk --pose --robot "$T/craig.csv" "$T/q7.csv"
ok_if "the paper's arm in Craig's convention gives its poses" "$(close "$T/out" "$T/commented.out" "$TOL")"
run "modified DH typed as standard is another arm" 0 "$S" fk --robot "$T/craig.csv" 45 0 45 0 45 0 0
grep -v '^dh,' "$T/craig.csv" >"$T/craig_as_std.csv"
run "fk craig rows as standard" 0 "$S" fk --robot "$T/craig_as_std.csv" 45 0 45 0 45 0 0
# A tool frame equals an eighth, locked DH row with the same offset (d = 0.15).
{ cat "$ARM"; echo "frame,0,0,0.15,0,0,0"; } >"$T/tool.csv"
{ cat "$ARM"; echo "0,0,0.15,0,0,0"; } >"$T/eight.csv"
run "tool frame" 0 "$S" fk --robot "$T/tool.csv" "$T/q7.csv"
cp "$T/out" "$T/tool.out"
sed '1s/$/,q8/; 2,$s/$/,0/' "$T/q7.csv" >"$T/q8.csv"
run "eighth row" 0 "$S" fk --robot "$T/eight.csv" "$T/q8.csv"
ok_if "tool frame = an eighth locked row" "$(close "$T/out" "$T/tool.out" "$TOL")"
# A base frame: a translation moves every point by it.
{ echo "frame,1,-2,0.5,0,0,0"; cat "$ARM"; } >"$T/base.csv"
run "base frame" 0 "$S" fk --robot "$T/base.csv" "$T/q7.csv"
awk -F, 'NR == 1 { print; next } { printf "%.17g,%.17g,%.17g\n", $1 - 1, $2 + 2, $3 - 0.5 }' "$T/out" >"$T/base.back"
run "paper fk" 0 "$S" fk "$T/q7.csv"
ok_if "base translation" "$(close "$T/out" "$T/base.back" "$TOL")"
# Prismatic: q adds to d (metres); continuous: no limits.  By hand.
printf 'frame,0,0,0,90,0,0\nprismatic,0,0,0.1,0,-0.2,0.5\ncontinuous,1,0,0,0\n' >"$T/pc.csv"
run "prismatic + continuous" 0 "$S" fk --robot "$T/pc.csv" 0.25 90
# base Rx(90) maps z to -y... joint 1 moves 0.35 along base z -> (0,-0.35,0); joint 2 a = 1 along x turned 90 about z -> y
ok_if "prismatic + continuous x" "$(awk -F, -v t="$TOL" 'NR == 2 { d = $1; print (d < t && d > -t) ? "ok" : $0 }' "$T/out")"
ok_if "prismatic + continuous y" "$(awk -F, -v t="$TOL" 'NR == 2 { d = $2 + 0.35; print (d < t && d > -t) ? "ok" : $0 }' "$T/out")"
ok_if "prismatic + continuous z" "$(awk -F, -v t="$TOL" 'NR == 2 { d = $3 - 1; print (d < t && d > -t) ? "ok" : $0 }' "$T/out")"
run "continuous: any angle" 0 "$S" fk --robot "$T/pc.csv" 0.25 450
run "prismatic: metres, limits in metres" 65 "$S" fk --robot "$T/pc.csv" 0.6 0
err_has "q1 = 0.6 is outside the joint's limits [-0.2"; err_has ", 0.5] metres"
run "sample: metres and degrees" 0 "$S" sample -n 200 --robot "$T/pc.csv"
ok_if "sample ranges" "$(awk -F, 'NR > 1 && ($5 < -0.2 || $5 > 0.5 || $6 < -180 || $6 > 180) { bad = 1 } END { print bad ? "out of range" : "ok" }' "$T/out")"
# A twist read exactly: 90.00005 degrees is not 90 (8.7e-7 m on a 1 m link).
printf '0,90.00005,0,0,-1,1\n0,0,1,0,-1,1\n' >"$T/twist.csv"
run "twist near 90" 0 "$S" fk --robot "$T/twist.csv" 0 0
if [ "$REAL" = double ]; then
    ok_if "twist 90.00005 used as given" "$(awk -F, 'NR == 2 { w = -sin(90.00005 * atan2(0, -1) / 180); d = $2 - w; z = cos(90.00005 * atan2(0, -1) / 180) - $3;
        print (d < 1e-15 && d > -1e-15 && z < 1e-15 && z > -1e-15 && $3 < -8e-7) ? "ok" : $0 }' "$T/out")"
fi
# robot prints what reads back to the same poses.
for f in "$T/craig.csv" "$T/pc.csv" "$T/base.csv"; do
    run "robot $(basename "$f")" 0 "$S" robot --robot "$f"
    cp "$T/out" "$T/printed.csv"
    n=$(grep -c '^[-0-9]\|^prismatic\|^continuous' "$T/printed.csv")
    qs=$(awk -v n="$n" 'BEGIN { for (i = 1; i <= n; i++) printf "%s%d ", "", 10 * i }')
    # shellcheck disable=SC2086
    run "fk printed $(basename "$f") again" 0 "$S" fk --pose --no-limits --robot "$T/printed.csv" $qs
    cp "$T/out" "$T/a.out"
    # shellcheck disable=SC2086
    run "fk original $(basename "$f")" 0 "$S" fk --pose --no-limits --robot "$f" $qs
    ok_if "robot output of $(basename "$f") gives the same pose" "$(close "$T/out" "$T/a.out" "$TOL")"
done
# Bad rows.
for case in "frame,1,2|a frame row has 6 numbers" "dh,sideways|a dh row is 'dh,standard' or 'dh,modified'" \
            "continuous,0,0,0,0,-1,1|a continuous joint has no limits" "prismatic,0,0,0,0,1,0|joint 2: min 1 is above max 0" \
            "frame,0,0,0,0,0,0,0|frame quaternion has length 0" "frame,0,0,x,0,0,0|frame value 3: 'x' is not a number"; do
    row=${case%%|*} msg=${case#*|}
    { echo "0,0,1,0,-1,1"; echo "$row"; } >"$T/bad.csv"
    run "bad row $row" 65 "$S" fk --robot "$T/bad.csv" 0
    err_has "bad.csv:2: $msg"
done

# ---- URDFs -------------------------------------------------------------------
PANDA=$ROOT/data/robots/panda.urdf
IIWA=$ROOT/data/robots/iiwa14.urdf
run "fk --pose panda" 0 "$S" fk --pose --no-limits --robot "$PANDA" --tip panda_link8 0 0 0 0 0 0 0
# Panda at zero, by hand from its URDF: the flange points down at x = 0.0825 - 0.0825 + 0.088,
# z = 0.333 + 0.316 + 0.384 - 0.107 = 0.926, turned Rx(180): quaternion (1, 0, 0, 0).
# (1e-5: the URDF writes pi/2 as 1.5708.)
ok_if "panda flange position" "$(awk -F, -v t=1e-5 'NR == 2 { d1 = $1 - 0.088; d3 = $3 - 0.926; if (d1 < 0) d1 = -d1; if (d3 < 0) d3 = -d3; print (d1 < t && d3 < t && $2 * $2 < t * t) ? "ok" : $0 }' "$T/out")"
ok_if "panda flange quaternion" "$(awk -F, -v t=1e-5 'NR == 2 { a = $4 - 1; print (a * a + $5 * $5 + $6 * $6 + $7 * $7 < t * t && $7 >= 0) ? "ok" : $0 }' "$T/out")"
# Franka's published Craig table (data/robots/panda_dh.csv) against the URDF's chain: the
# same arm, up to the URDF's 1.5708 for pi/2 (measured 1e-11 in double).
run "sample panda" 0 "$S" sample -n 200 --seed 3 --robot "$PANDA" --tip panda_link8
cp "$T/out" "$T/pq.csv"
run "fk --pose panda_dh.csv" 0 "$S" fk --pose --no-limits --robot "$ROOT/data/robots/panda_dh.csv" "$T/pq.csv"
cp "$T/out" "$T/craig.out"
run "fk --pose panda.urdf" 0 "$S" fk --pose --robot "$PANDA" --tip panda_link8 "$T/pq.csv"
if [ "$REAL" = float ]; then CT=2e-5; else CT=1e-10; fi
ok_if "Franka's modified DH table gives panda.urdf's poses" "$(close "$T/out" "$T/craig.out" "$CT")"
run "fk --frames --pose" 0 "$S" fk --frames --pose --robot "$IIWA" --base iiwa_link_0 --tip iiwa_link_ee_kuka 0 0 0 0 0 0 0
ok_if "frames --pose rows" "$(awk -F, 'NR == 1 && $0 != "frame,x,y,z,qx,qy,qz,qw" { print "header " $0; exit } END { print NR == 9 ? "ok" : NR " lines" }' "$T/out")"
# iiwa straight up: flange at 0.1575 + 0.2025 + 0.2045 + 0.2155 + 0.1845 + 0.2155 + 0.081 + 0.045 = 1.306
ok_if "iiwa straight up" "$(awk -F, 'NR == 9 { d = $4 - 1.306; print (d < 1e-5 && d > -1e-5) ? "ok" : $0 }' "$T/out")"
# robot writes the URDF's velocity limits as the vmax column (degrees/s), and they read back:
# a timed solve from the printed file moves as the URDF's limits allow.
run "robot iiwa14 with vmax" 0 "$S" robot --robot "$IIWA" --tip iiwa_link_ee
cp "$T/out" "$T/iiwa_v.csv"
grep -o 'velocity="[^"]*"' "$IIWA" | sed 's/[^0-9.]//g' >"$T/urdf_v"
ok_if "vmax column: the URDF's limits in degrees/s" "$(grep -v '^#' "$T/iiwa_v.csv" | grep -v '^frame' |
    awk -F, -v f="$T/urdf_v" -v rel="$FKTOL" 'NR == 1 { if ($7 != "vmax") { print "header " $0; exit }; next }
        { getline v <f; d = $7 - v * 45 / atan2(1, 1); if (d < 0) d = -d; if (d > rel * v * 57.3) { print "row " NR ": " $7 " vs " v " rad/s"; bad = 1; exit }; n++ }
        END { if (!bad) print n == 7 ? "ok" : n " joints" }')"
printf 'q1,q2,q3,q4,q5,q6,q7\n0,10,20,30,40,50,60\n0.05,10,20,30,40,50,60.1\n0.1,10,20,30,40,50,60.2\n' >"$T/vq.csv"
run "fk the timed path" 0 "$S" fk --robot "$IIWA" --tip iiwa_link_ee "$T/vq.csv"
cp "$T/out" "$T/vpath.csv"
k=0
for r in "$T/iiwa_v.csv" "$IIWA --tip iiwa_link_ee"; do
    # shellcheck disable=SC2086
    run "timed solve ($r)" 0 "$S" solve --solver hybrid --no-times -r $r --follow \
        --init 0,10,20,30,40,50,60 --dt 0.001 "$T/vpath.csv"
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { print $c["speed_ratio"], $c["status"] }' "$T/out" >"$T/v.$k"
    k=$((k + 1))
done
# Each row moves within 1 ms at most as far as the limits allow (speed_ratio in (0, 1]).
ok_if "the printed file's limits act as the URDF's" "$(awk -v f="$T/v.1" '{ getline o <f; split(o, a, " ")
    d = a[1] - $1; if (d < 0) d = -d; if (d > 1e-6 || a[2] != $2 || $2 != "ok") { print "row " NR ": " o " vs " $0; bad = 1; exit }
    if (NR > 1 && !($1 > 0 && $1 <= 1)) { print "row " NR " speed_ratio " $1; bad = 1; exit } }
    END { if (!bad) print NR == 3 ? "ok" : NR " rows" }' "$T/v.0")"
run "two leaves" 65 "$S" fk --robot "$PANDA" 0 0 0 0 0 0 0
err_has "panda.urdf:6: 2 leaf links below 'panda_link0': give --tip ('panda_leftfinger', 'panda_rightfinger')"
run "no such base" 65 "$S" fk --robot "$PANDA" --base nowhere 0
err_has "--base: no link named 'nowhere'"
run "no such tip" 65 "$S" fk --robot "$PANDA" --tip nowhere 0
err_has "--tip: no link named 'nowhere'"
run "tip not below base" 65 "$S" fk --robot "$PANDA" --base panda_link5 --tip panda_link2 0
err_has "tip link 'panda_link2' is not below base link 'panda_link5'"
run "--tip on a robot file" 2 "$S" fk --robot "$ARM" --tip x 0 0 0 0 0 0 0
err_has "--base and --tip need a URDF"
# The bad-input cases, each a file of tests/fuzz/corpus/fuzz_urdf.
C=$ROOT/tests/fuzz/corpus/fuzz_urdf
for case in "trunc|:68: not well-formed XML: no element found" "nolimit|:1: revolute joint 'j' has no <limit lower upper>" \
            "floating|:4: joint 'j' is floating" "mimic|:5: joint 'k' mimics another joint" \
            "lowup|:5: joint 'j': limit lower 1 is above upper 0" "nan|:5: <origin xyz=\"0 nan 0\">: not a finite number" \
            "axis0|:5: joint 'j': the axis has length 0" "twoparents|:6: link 'b' has a second parent" \
            "loop|:6: the joints form a loop through link 'a'" "toomany|:36: joint 'j17' is moving joint 17: more than SWARMIK_MAX_JOINTS"; do
    name=${case%%|*} msg=${case#*|}
    run "bad urdf $name" 65 "$S" fk --robot "$C/$name.urdf" 0
    err_has "$name.urdf$msg"
done
printf '<robot name="r">\n<link name="a"/>\n<link name="b"/>\n<joint name="j" type="revolute"><parent link="a"/><child link="b"/>\n<origin xyz="0 1e300 0"/><limit lower="0" upper="1"/></joint>\n</robot>\n' >"$T/huge.urdf"
run "bad urdf huge" 65 "$S" fk --robot "$T/huge.urdf" 0
err_has "huge.urdf:5: <origin xyz=\"0 1e300 0\">: a number beyond 1e6"
printf '  \n\n<html><body/></html>\n' >"$T/html.urdf"
run "bad urdf not a robot" 65 "$S" fk --robot "$T/html.urdf" 0
err_has "html.urdf:3: the root element is not <robot>"
printf '<robot><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1"/></joint><unclosed></robot>' >"$T/mismatch.urdf"
run "bad urdf mismatched tag" 65 "$S" fk --robot "$T/mismatch.urdf" 0
err_has "mismatch.urdf:1: not well-formed XML"

# ---- solve on every URDF chain ------------------------------------------------
while IFS='|' read -r urdf base tip csv; do
    case $urdf in ''|'#'*) continue ;; esac
    chain="--robot $ROOT/$urdf --base $base --tip $tip"
    # shellcheck disable=SC2086
    run "sample $urdf" 0 "$S" sample -n 100 --seed 4 $chain
    cp "$T/out" "$T/targets.csv"
    # shellcheck disable=SC2086
    "$S" solve $chain --solver hybrid --no-times -q "$T/targets.csv" >"$T/answers.csv" 2>"$T/err"
    ok_if "solve hybrid $urdf exit" "$([ $? -eq 0 ] && echo ok || echo "exit $?")"
    ok_if "hybrid on $urdf: every target ok at $SOLVE_TOL m" "$(awk -F, -v t="$SOLVE_TOL" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { n++; if ($(c["status"]) != "ok" || $(c["error_m"]) > t) bad++ } END { print (n == 100 && !bad) ? "ok" : bad + 0 " of " n " not ok" }' "$T/answers.csv")"
    # The answers again through fk (its own limit check): within the limits, and at the targets.
    # shellcheck disable=SC2086
    "$S" fk $chain "$T/answers.csv" >"$T/reached.csv" 2>"$T/err"
    ok_if "hybrid answers on $urdf within the limits" "$([ $? -eq 0 ] && echo ok || head -1 "$T/err")"
    ok_if "hybrid answers on $urdf reach the targets" "$(awk -F, -v t="$SOLVE_TOL" 'NR == FNR { if (FNR > 1) { x[FNR] = $2; y[FNR] = $3; z[FNR] = $4 }; next }
        FNR > 1 { dx = $2 - x[FNR]; dy = $3 - y[FNR]; dz = $4 - z[FNR]; if (sqrt(dx * dx + dy * dy + dz * dz) > 2 * t) bad++ }
        END { print bad ? bad " off" : "ok" }' "$T/targets.csv" "$T/reached.csv")"
done <"$ROOT/tests/kdl/chains"

# ---- --units rad: joint values in and out in radians -------------------------------------
# fk --units rad against tests/cli/fk.awk (degrees, written apart) on the same angles
"$S" sample -n 20 --seed 9 --units rad >"$T/srad.csv" 2>"$T/err"
ok_if "sample --units rad" "$([ $? -eq 0 ] && echo ok || echo "exit $?")"
awk -F, 'BEGIN { OFS = ","; pi = atan2(0, -1) } NR == 1 { print; next }
    { for (i = 5; i <= NF; i++) $i = sprintf("%.17g", $i * 180 / pi); print }' "$T/srad.csv" >"$T/sdeg.csv"
run "fk --units rad" 0 "$S" fk --units rad "$T/srad.csv"
awk -v robot="$ARM" -f "$HERE/dh.awk" -f "$HERE/fk.awk" "$T/sdeg.csv" | cut -d, -f1,12-14 >"$T/fkawk.csv"
ok_if "fk --units rad is fk.awk's FK of the angles in degrees" "$(close "$T/out" "$T/fkawk.csv" "$FKTOL")"
ok_if "sample --units rad: its x,y,z are the FK of its printed radians" "$(cut -d, -f1-4 "$T/srad.csv" | close - "$T/out" 0)"
run "--units grad" 2 "$S" fk --units grad 0 0 0 0 0 0 0
err_has "--units 'grad': expected deg or rad"
# A chain with a limit that is not a whole number of degrees (3.8223 rad = 219.0016... deg):
# solved with --units rad, every printed answer reads back within the URDF's limits.
printf '<robot name="r"><link name="a"/><link name="b"/><link name="c"/>\n<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-0.5" upper="3.8223"/></joint>\n<joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit lower="-1.2" upper="1.2"/></joint>\n</robot>\n' >"$T/lim.urdf"
"$S" fk --units rad --robot "$T/lim.urdf" 3.8223 1.2 >"$T/limpos" 2>"$T/err"
ok_if "fk --units rad at the limits themselves" "$([ $? -eq 0 ] && echo ok || head -1 "$T/err")"
{ echo "id,x,y,z"; sed 1d "$T/limpos" | sed 's/^/1,/'; "$S" sample -n 30 --seed 2 --units rad --robot "$T/lim.urdf" | sed 1d | cut -d, -f1-4 | awk -F, 'BEGIN { OFS = "," } { $1 += 1; print }'; } >"$T/limt.csv"
run "solve --units rad on the chain" 0 "$S" solve --solver hybrid --units rad --no-times --robot "$T/lim.urdf" "$T/limt.csv"
ok_if "every answer read back lies within the URDF's limits (radians)" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { q1 = $(c["q1"]) + 0; q2 = $(c["q2"]) + 0; if (q1 < -0.5 || q1 > 3.8223 || q2 < -1.2 || q2 > 1.2) { print "row " NR - 1 ": " q1 ", " q2; bad = 1; exit } }
    END { if (!bad) print (NR == 32 ? "ok" : NR " lines") }' "$T/out")"
ok_if "and reaches its target" "$(cut -d, -f1,6,7 "$T/out" | "$S" fk --units rad --robot "$T/lim.urdf" 2>&1 | close - "$T/limt.csv" "$FKTOL")"
# --init, start columns and --max-step in radians; the dq column in radians
"$S" sample -n 1 --seed 3 --units rad >"$T/one.csv"
INIT=$(sed -n 2p "$T/one.csv" | cut -d, -f5-)
run "--init and --max-step in radians" 0 "$S" solve --solver hybrid --units rad --no-times --init "$INIT" \
    --max-step 0.001 "$T/one.csv"
ok_if "the start is the answer: ok, dq_rad ~ 0" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; if (!("dq_rad" in c)) { print "no dq_rad column"; exit } next }
    { if ($(c["status"]) != "ok" || $(c["dq_rad"]) + 0 > 1e-3) print $(c["status"]) " dq " $(c["dq_rad"]); else print "ok" }' "$T/out")"
run "--init in radians is checked against the limits in radians" 2 "$S" solve --solver hybrid --units rad --init 9,0,0,0,0,0,0 "$T/one.csv"
err_has "outside the joint's limits"
err_has "radians"

t_end
