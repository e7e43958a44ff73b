#!/bin/sh
# tests/cli/pose.sh SWARMIK [REAL] - pose (6-D) and tool-axis (5-D) targets through the binary.
#
# Targets are the poses of sampled joint vectors, computed by tests/cli/pose.awk (forward
# kinematics and quaternions written apart from the C code); every solver's answers are
# checked there too: position and rotation error, limits, and the status the rows report.
set -u
S=${1:?usage: pose.sh SWARMIK [double|float]}
REAL=${2:-double}
HERE=$(cd "$(dirname "$0")" && pwd)
ARM=$HERE/../../data/paper_arm.csv
. "$HERE/../lib.sh"
t_begin "pose-cli ($REAL)" pose
# TOL the acceptance tolerance; REL how closely a number survives the build's precision
if [ "$REAL" = float ]; then TOL=1e-5 REL=1e-4 ABS=1e-6 ECHO=1.2e-7; else TOL=1e-9 REL=1e-6 ABS=1e-9 ECHO=2.3e-16; fi

"$S" sample -n 25 --seed 5 >"$T/s" || ok_if "sample" "exit $?"
awk -v robot="$ARM" -v mode=target -f "$HERE/dh.awk" -f "$HERE/pose.awk" "$T/s" >"$T/pose.csv"
awk -v robot="$ARM" -v mode=target -v axis=1 -f "$HERE/dh.awk" -f "$HERE/pose.awk" "$T/s" >"$T/axis.csv"
sed 1d "$T/pose.csv" >"$T/pose.csv.body"

# judge FILE NAME: every row within TOL of its pose (by pose.awk), within limits, status ok,
# and the reported errors those pose.awk computes (to 1e-6 relative, plus the tolerance).
judge() {
    awk -v robot="$ARM" -v mode=check -f "$HERE/dh.awk" -f "$HERE/pose.awk" "$1" >"$T/judged"
    ok_if "$2" "$(awk -F, -v tol=$TOL 'NR > 1 { n++
        if ($2 + 0 > 1.01 * tol || $3 + 0 > 1.01 * tol) bad = "row " $1 " off: " $2 " m " $3 " rad"
        if ($4 != 1) bad = "row " $1 " outside the limits"
        if ($7 != "ok") bad = "row " $1 " status " $7
        if ($5 + 0 > 2 * tol || $6 + 0 > 2 * tol) bad = "row " $1 " reports " $5 " " $6 }
        END { print bad ? bad : (n == 25 ? "ok" : n " rows") }' "$T/judged")"
}

"$S" solve --solver hybrid --no-times "$T/pose.csv" >"$T/out" 2>"$T/err"
ok_if "6-D hybrid exit" "$( [ $? -eq 0 ] && echo ok || head -2 "$T/err")"
ok_if "6-D header" "$( [ "$(head -1 "$T/out")" = "id,solver,x,y,z,qx,qy,qz,qw,q1,q2,q3,q4,q5,q6,q7,error_m,rot_error_rad,iterations,best_iteration,evaluations,status" ] && echo ok || head -1 "$T/out")"
ok_if "6-D targets echoed" "$(cut -d, -f1,3-9 "$T/out" | sed 1d | paste -d, - "$T/pose.csv.body" | awk -F, -v echo=$ECHO '
    { for (i = 1; i <= 8; i++) if ($i != $(i + 8) && ($i - $(i + 8)) ^ 2 > (echo * ($i < 0 ? -$i : $i)) ^ 2) bad = "row " $1 " column " i }
    END { print bad ? bad : (NR == 25 ? "ok" : NR " rows") }')"
judge "$T/out" "6-D hybrid reaches every pose (FK written apart)"

"$S" solve --solver hybrid --no-times "$T/axis.csv" >"$T/out" 2>"$T/err"
ok_if "5-D hybrid exit" "$( [ $? -eq 0 ] && echo ok || head -2 "$T/err")"
ok_if "5-D header" "$( [ "$(head -1 "$T/out")" = "id,solver,x,y,z,ax,ay,az,q1,q2,q3,q4,q5,q6,q7,error_m,rot_error_rad,iterations,best_iteration,evaluations,status" ] && echo ok || head -1 "$T/out")"
judge "$T/out" "5-D hybrid reaches every axis target (FK written apart)"

# The swarm solvers (with a short budget, and with the final refinement, a local step that may
# stay in a wrong basin) are judged honestly: ok exactly when both errors are within tolerance.
"$S" solve --solver abc --iters 30 --refine --no-times "$T/pose.csv" >"$T/out" 2>"$T/err"
awk -v robot="$ARM" -v mode=check -f "$HERE/dh.awk" -f "$HERE/pose.awk" "$T/out" >"$T/judged"
ok_if "6-D abc --refine: status by both tolerances, most rows ok" "$(awk -F, -v tol=$TOL 'NR > 1 { n++
    want = ($2 + 0 <= 1.01 * tol && $3 + 0 <= 1.01 * tol) ? "ok" : "not_converged"
    if ($7 != want) bad = "row " $1 ": " $2 " " $3 " says " $7; ok += $7 == "ok" }
    END { print bad ? bad : (n == 25 && ok >= 15 ? "ok" : n " rows, " ok " ok") }' "$T/judged")"
"$S" solve --solver pso --pop 30 --iters 20 --no-times "$T/pose.csv" >"$T/out" 2>"$T/err"
awk -v robot="$ARM" -v mode=check -f "$HERE/dh.awk" -f "$HERE/pose.awk" "$T/out" >"$T/judged"
ok_if "6-D pso: status by both tolerances" "$(awk -F, -v tol=$TOL 'NR > 1 { n++
    want = ($2 + 0 <= tol && $3 + 0 <= tol) ? "ok" : "not_converged"
    if ($7 != want) bad = "row " $1 ": " $2 " " $3 " says " $7 }
    END { print bad ? bad : (n == 25 ? "ok" : n " rows") }' "$T/judged")"
ok_if "6-D pso: reported errors are the pose's" "$(awk -F, -v rel=$REL -v abs=$ABS 'NR > 1 {
    if (($5 - $2) ^ 2 > (rel * $2 + abs) ^ 2 || ($6 - $3) ^ 2 > (rel * $3 + abs) ^ 2) bad = "row " $1 ": " $0 }
    END { print bad ? bad : "ok" }' "$T/judged")"

# sample --pose and --axis write what pose.awk computes for the same joints, and round-trip.
"$S" sample -n 25 --seed 5 --pose >"$T/sp" || ok_if "sample --pose" "exit $?"
ok_if "sample --pose header" "$( [ "$(head -1 "$T/sp")" = "id,x,y,z,qx,qy,qz,qw,q1,q2,q3,q4,q5,q6,q7" ] && echo ok || head -1 "$T/sp")"
ok_if "sample --pose: the same joints as sample" "$(cut -d, -f9- "$T/sp" | cmp -s - "$(cut -d, -f5- "$T/s" >"$T/sq"; echo "$T/sq")" && echo ok || echo differ)"
ok_if "sample --pose: the pose of its joints (FK written apart)" "$(sed 1d "$T/sp" | cut -d, -f1-8 | paste -d, - "$T/pose.csv.body" | awk -F, -v e=$ABS '
    { s = ($5 * $13 + $6 * $14 + $7 * $15 + $8 * $16 < 0) ? -1 : 1   # q and -q: the same rotation
      for (i = 2; i <= 8; i++) { w = (i >= 5 ? s : 1) * $(i + 8); if (($i - w) ^ 2 > e * e) bad = "row " $1 " column " i }
      if ($8 < 0) bad = "row " $1 " qw < 0" }
    END { print bad ? bad : (NR == 25 ? "ok" : NR " rows") }')"
"$S" solve --solver hybrid --no-times "$T/sp" >"$T/out" 2>"$T/err"
judge "$T/out" "sample --pose | solve --solver hybrid"
"$S" sample -n 25 --seed 5 --axis | "$S" solve --solver hybrid --no-times >"$T/out" 2>"$T/err"
judge "$T/out" "sample --axis | solve --solver hybrid"
# fk --pose of the sampled joints -> solve: the round trip through the tool's own FK output
"$S" fk --pose "$T/s" >"$T/fkpose" || ok_if "fk --pose" "exit $?"
"$S" solve --solver hybrid --no-times "$T/fkpose" >"$T/out" 2>"$T/err"
judge "$T/out" "fk --pose | solve --solver hybrid"
"$S" sample --pose --axis >/dev/null 2>"$T/err"
ok_if "sample --pose --axis refused" "$( [ $? -eq 2 ] && grep -q "give one of them" "$T/err" && echo ok || cat "$T/err")"

# ---- preferences on pose and axis targets: steps in the null space of the 6- or 5-row task ----
# Each row starts 30 degrees off its sampled angles in every joint (towards 0: within the
# paper arm's limits); nearest never ends farther from the start than none (the distance
# computed here from the printed angles), ends nearer on most rows, and every answer is
# judged by pose.awk.  preference_value is that distance; manipulability's is > 0.
for kind in pose axis; do
    awk -F, 'BEGIN { OFS = "," } NR == FNR { if (FNR > 1) { s = ""; for (j = 5; j <= 11; j++) s = s "," ($j > 0 ? $j - 30 : $j + 30); st[FNR] = s }; next }
        FNR == 1 { h = $0; for (j = 1; j <= 7; j++) h = h ",q" j; print h; next } { print $0 st[FNR] }' "$T/s" "$T/$kind.csv" >"$T/st_$kind.csv"
    for p in none nearest; do
        if [ $p = nearest ]; then set -- --print-preference; else set --; fi
        "$S" solve --solver hybrid --no-times --row-starts --prefer $p "$@" \
            "$T/st_$kind.csv" >"$T/pref_$p" 2>"$T/err" || ok_if "$kind --prefer $p exit" "$(head -2 "$T/err")"
        judge "$T/pref_$p" "$kind --row-starts --prefer $p: every row within the tolerances (FK written apart)"
    done
    ok_if "$kind: nearest no farther from the start than none, nearer on most rows; preference_value its distance" \
        "$(awk -F, 'function d(   s, j, x) { s = 0; for (j = 1; j <= 7; j++) { x = $(c["q" j]) - st[$1, j]; s += x * x } return sqrt(s) }
        NR == FNR { if (FNR == 1) for (i = 1; i <= NF; i++) h[$i] = i; else for (j = 1; j <= 7; j++) st[$1, j] = $(h["q" j]); next }
        FNR == 1 { f++; delete c; for (i = 1; i <= NF; i++) c[$i] = i; next }
        f == 1 { d0[$1] = d(); next }
        { d1 = d(); n++; if (d1 > d0[$1] + 1e-6) bad = "row " $1 " farther: " d1 " > " d0[$1]; nearer += d1 < d0[$1] - 0.1
          v = $(c["preference_value"]); if ((v - d1) ^ 2 > (1e-6 * d1 + 1e-9) ^ 2) bad = "row " $1 " preference_value " v ", distance " d1 }
        END { print bad ? bad : (n == 25 && nearer >= 13 ? "ok" : n " rows, nearer on " nearer) }' \
            "$T/st_$kind.csv" "$T/pref_none" "$T/pref_nearest")"
    "$S" solve --solver hybrid --no-times --prefer manipulability --print-preference "$T/$kind.csv" >"$T/pref_m" 2>"$T/err"
    judge "$T/pref_m" "$kind --prefer manipulability: every row within the tolerances"
    ok_if "$kind: a preference_value column > 0 before status" "$(awk -F, 'NR == 1 { ok = $(NF - 1) == "preference_value"; next }
        !($(NF - 1) + 0 > 0) { ok = 0 } END { print ok ? "ok" : "bad column" }' "$T/pref_m")"
done
"$S" solve --solver hybrid --print-preference "$T/pose.csv" >"$T/out" 2>"$T/err"
rc=$?
ok_if "--print-preference without a preference refused" "$( [ $rc -eq 2 ] && grep -q -- "--print-preference: the solve prefers none" "$T/err" && echo ok || echo "exit $rc")"

# Bad orientations: the row is reported with file and line and skipped, exit 65.
printf 'id,x,y,z,qx,qy,qz,qw\n1,0.3,0.2,0.9,0,0,0,1\n2,0.3,0.2,0.9,0,0,0.1,1\n3,0.3,0.2,0.9,0,0,0,0\n4,0.3,0.2,0.9,0,0,x,1\n' >"$T/bad.csv"
"$S" solve --solver hybrid --iters 2 --no-times "$T/bad.csv" >"$T/out" 2>"$T/err"
rc=$?
ok_if "bad quaternions: exit 65" "$( [ $rc -eq 65 ] && echo ok || echo "exit $rc")"
ok_if "bad quaternions: one row out" "$( [ "$(sed 1d "$T/out" | cut -d, -f1)" = 1 ] && echo ok || cat "$T/out")"
ok_if "off unit length named with file and line" "$(grep -q 'bad.csv:3: the quaternion qx,qy,qz,qw has length 1.00498' "$T/err" && echo ok || cat "$T/err")"
ok_if "zero quaternion" "$(grep -q 'bad.csv:4: .*zero vector' "$T/err" && echo ok || cat "$T/err")"
ok_if "not a number" "$(grep -q "bad.csv:5: qz: 'x'" "$T/err" && echo ok || cat "$T/err")"
printf 'x,y,z,qx,qy,qz\n0.3,0.2,0.9,0,0,0\n' | "$S" solve --iters 2 >/dev/null 2>"$T/err"
rc=$?
ok_if "missing qw" "$( [ $rc -eq 65 ] && grep -q "missing column 'qw'" "$T/err" && echo ok || echo "exit $rc $(cat "$T/err")")"
printf 'x,y,z,qx,qy,qz,qw,ax,ay,az\n0.3,0.2,0.9,0,0,0,1,0,0,1\n' | "$S" solve --iters 2 >/dev/null 2>"$T/err"
rc=$?
ok_if "both quaternion and axis" "$( [ $rc -eq 65 ] && grep -q "give one of them" "$T/err" && echo ok || echo "exit $rc $(cat "$T/err")")"
printf 'x,y,z,ax,ay,az\n0.3,0.2,0.9,0,0,2\n' | "$S" solve --iters 2 >/dev/null 2>"$T/err"
rc=$?
ok_if "axis off unit length" "$( [ $rc -eq 65 ] && grep -q "the axis ax,ay,az has length 2" "$T/err" && echo ok || echo "exit $rc $(cat "$T/err")")"
"$S" solve --rot-weight 0 <"$T/pose.csv" >/dev/null 2>"$T/err"
rc=$?
ok_if "--rot-weight 0 refused" "$( [ $rc -eq 2 ] && grep -q -- "--rot-weight" "$T/err" && echo ok || echo "exit $rc")"
"$S" solve --tol-rot -1 <"$T/pose.csv" >/dev/null 2>"$T/err"
rc=$?
ok_if "--tol-rot -1 refused" "$( [ $rc -eq 2 ] && echo ok || echo "exit $rc")"

t_end
