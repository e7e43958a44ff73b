#!/bin/sh
# tests/cli/paths.sh SWARMIK [REAL] - solve's paths: --init, --row-starts,
# --follow, --prefer, --max-step, the dq_deg column and status jump.
#
# The path is a smooth joint motion written here (sines per joint, degrees);
# its targets come from `swarmik fk`, and every answer's angles go through
# tests/cli/fk.awk (forward kinematics written apart from the C code): on
# target and within the limits.  Continuity is measured from the printed
# angles themselves (row to row, and from each row's start for dq_deg).
set -u
S=${1:?usage: paths.sh SWARMIK [double|float]}
REAL=${2:-double}
case $S in /*) ;; *) S=$(pwd)/$S ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
ARM=$ROOT/data/paper_arm.csv
. "$ROOT/tests/lib.sh"
t_begin "paths tests ($REAL)" paths
# POS: FK of the printed angles against the target (m); DQ: degrees of slack; TOL: the
# default --tol and --tol-rot
if [ "$REAL" = float ]; then POS=1e-4 DQ=1e-3 TOL=1e-5; else POS=2e-9 DQ=1e-7 TOL=1e-9; fi
run() { # NAME WANT_RC CMD... (stdin from /dev/null unless redirected by the caller)
    current=$1 want=$2
    shift 2
    "$@" >"$T/out" 2>"$T/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then pass; else fail "exit $rc, expected $want"; fi
}

# ---- bad input: usage errors, exit 2, with the reason ------------------------
H="--solver hybrid"
for c in "--init 1,2,3|--init: 3 values for a robot of 7 joints" \
         "--init 1,2,3,4,5,6,7,8|--init: 8 values for a robot of 7 joints" \
         "--init 1,2,3,x,5,6,7|--init: q4 'x' is not a number" \
         "--init 1,2,3,4,5,6,|--init: q7 '' " \
         "--init 0,0,0,0,0,0,95|--init: q7 = 95 is outside the joint's limits" \
         "--init 0,nan,0,0,0,0,0|--init: q2 'nan'" \
         "--follow --max-step 0|--max-step '0': expected a number of degrees > 0" \
         "--follow --max-step -3|--max-step '-3': expected" \
         "--follow --max-step nan|--max-step 'nan': expected" \
         "--follow --max-step x|--max-step 'x': expected" \
         "--follow --prefer center|--prefer center with --follow" \
         "--follow --prefer manipulability|--prefer manipulability with --follow" \
         "--prefer nearest|--prefer nearest needs a start" \
         "--follow --prefer sideways|--prefer 'sideways': expected nearest, center, manipulability or none" \
         "--max-step 2|--max-step needs a start" \
         "--follow --row-starts|--row-starts and --follow both choose" \
         "--lookahead 8|--lookahead: only --follow holds rows" \
         "--follow --lookahead 1|--lookahead '1': expected 0 (none) or a whole number of rows from 2 to" \
         "--follow --lookahead 41|--lookahead '41': expected" \
         "--follow --lookahead x|--lookahead 'x': expected"; do
    args=${c%%|*} reason=${c#*|}
    # shellcheck disable=SC2086
    run "solve $H $args" 2 "$S" solve $H $args </dev/null
    err_has "$reason"
    if [ -s "$T/out" ]; then fail "stdout not empty"; else pass; fi
done
run "prefer without refinement" 2 "$S" solve --solver abc --init 0,0,0,0,0,0,0 --prefer center </dev/null
err_has "use --solver hybrid or --refine"
run "max-step without the hybrid" 2 "$S" solve --solver pso --follow --max-step 3 </dev/null
err_has "--max-step needs --solver hybrid"

# ---- the smooth joint path, its targets ------------------------------------------
# q_j(t) = c_j + 20 sin(2 pi t + j), 200 rows: a step of at most ~0.63 degrees
awk 'BEGIN { pi = atan2(0, -1); split("40 -30 40 20 30 20 30", c, " ")
    printf "id"; for (j = 1; j <= 7; j++) printf ",q%d", j; print ""
    for (i = 0; i < 200; i++) { printf "%d", i + 1
        for (j = 1; j <= 7; j++) printf ",%.9f", c[j] + 20 * sin(2 * pi * i / 200 + j); print "" } }' >"$T/qpath.csv"
"$S" fk "$T/qpath.csv" >"$T/path.csv" || fail "fk of the path"
INIT=$(sed -n 2p "$T/qpath.csv" | cut -d, -f2-)
GEN=$(awk -F, 'NR > 2 { for (j = 2; j <= 8; j++) { d = $j - p[j]; d = d < 0 ? -d : d; if (d > m) m = d } }
    NR > 1 { for (j = 2; j <= 8; j++) p[j] = $j } END { print m }' "$T/qpath.csv")

# rows FILE: every row ok, FK of its angles on target and within the limits
rows_ok() {
    awk -v robot="$ARM" -f "$HERE/dh.awk" -f "$HERE/fk.awk" "$1" >"$T/ref" || { echo "fk.awk failed"; return; }
    awk -F, -v pos="$POS" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        function bad(m) { if (!msg) msg = "row " NR - 1 ": " m }
        { if ($(c["status"]) != "ok") bad("status " $(c["status"]))
          dx = $(c["fx"]) - $(c["x"]); dy = $(c["fy"]) - $(c["y"]); dz = $(c["fz"]) - $(c["z"])
          if (sqrt(dx * dx + dy * dy + dz * dz) > pos + 0) bad("FK of the angles is off target")
          if ($(c["inlim"]) != 1) bad("outside the limits") }
        END { print msg ? msg : (NR > 1 ? "ok" : "no rows") }' "$T/ref"
}
# steps FILE: the largest row-to-row joint change of the answers (degrees)
steps() {
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { for (j = 1; j <= 7; j++) { v = $(c["q" j]); if (NR > 2) { d = v - p[j]; d = d < 0 ? -d : d
              if (d > m) m = d } p[j] = v } } END { print m + 0 }' "$1"
}

run "follow the path" 0 "$S" solve $H --no-times --follow --init "$INIT" "$T/path.csv"
cp "$T/out" "$T/followed"
ok_if "followed rows" "$(rows_ok "$T/followed")"
ok_if "followed: row-to-row change at most 3x the generating motion's ($GEN deg)" \
    "$(awk -v s="$(steps "$T/followed")" -v g="$GEN" 'BEGIN { print (s <= 3 * g ? "ok" : s " deg") }')"
# dq_deg is the largest change from the row's start: the previous answer (the first: --init)
ok_if "followed: dq_deg from the previous answer" "$(awk -F, -v init="$INIT" -v tol="$DQ" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; split(init, p, ","); next }
    { m = 0; for (j = 1; j <= 7; j++) { v = $(c["q" j]); d = v - p[j]; d = d < 0 ? -d : d
          if (d > m) m = d; p[j] = v }
      e = $(c["dq_deg"]) - m; if ((e < 0 ? -e : e) > tol + 0 && !msg) msg = "row " NR - 1 ": dq_deg " $(c["dq_deg"]) " vs " m }
    END { print msg ? msg : "ok" }' "$T/followed")"
current="followed: header"
if head -1 "$T/followed" | grep -q ',evaluations,dq_deg,status$'; then pass; else fail "$(head -1 "$T/followed")"; fi
# the same targets cold: the arm jumps (what --follow is for; the test can tell)
run "the path cold" 0 "$S" solve $H --no-times "$T/path.csv"
ok_if "cold rows" "$(rows_ok "$T/out")"
ok_if "cold: jumps of more than 30 deg" \
    "$(awk -v s="$(steps "$T/out")" 'BEGIN { print (s > 30 ? "ok" : "only " s " deg") }')"
current="cold: no dq_deg column"
if head -1 "$T/out" | grep -q ',evaluations,status$'; then pass; else fail "$(head -1 "$T/out")"; fi
# fewer evaluations warm than cold
ok_if "followed: fewer evaluations than cold" "$(awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; f++; next }
    { e[f] += $(c["evaluations"]) } END { print e[1] < e[2] ? "ok" : e[1] " vs " e[2] }' "$T/followed" "$T/out")"

# ---- starts from the rows' own q columns ---------------------------------------------
# sample writes id,x,y,z and the generating angles: started there, nothing moves
"$S" sample -n 20 --seed 5 >"$T/s20"
run "row-starts at the answers" 0 "$S" solve $H --no-times --row-starts "$T/s20"
ok_if "row-starts rows" "$(rows_ok "$T/out")"
ok_if "row-starts: dq_deg 0, one attempt" "$(awk -F, -v tol="$DQ" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $(c["dq_deg"]) + 0 > tol + 0 || $(c["iterations"]) != 1 { if (!msg) msg = "row " NR - 1 ": " $0 }
    END { print msg ? msg : "ok" }' "$T/out")"
# without --row-starts the q columns mean nothing (the demo's targets100.csv has them)
"$S" solve $H --no-times "$T/s20" >"$T/a" 2>/dev/null
cut -d, -f1-4 "$T/s20" | "$S" solve $H --no-times >"$T/b" 2>/dev/null
current="q columns ignored without --row-starts"
if cmp -s "$T/a" "$T/b"; then pass; else fail "answers differ"; fi
printf 'id,x,y,z\n1,0.3,0.2,0.6\n' >"$T/noq.csv"
run "row-starts without q columns" 65 "$S" solve $H --row-starts "$T/noq.csv"
err_has "missing column 'q1' (--row-starts reads q1..q7)"
{ head -2 "$T/s20"; sed -n 3p "$T/s20" | awk -F, 'BEGIN { OFS = "," } { $5 = "400"; print }'; sed -n 4p "$T/s20"; } >"$T/badq.csv"
run "row-starts: a start outside the limits" 65 "$S" solve $H --no-times --row-starts "$T/badq.csv"
err_has "badq.csv:3: start q1 = 400 is outside the joint's limits"
ok_if "the good rows still solved" "$( [ "$(wc -l <"$T/out")" -eq 3 ] && echo ok || echo "$(wc -l <"$T/out") lines")"

# ---- preferences: never less accurate, and they do what they say -------------------
printf 'id,x,y,z\n' >"$T/few.csv"; sed -n '2,11p' "$T/path.csv" | awk -F, 'BEGIN { OFS = "," } { print $1, $2, $3, $4 }' >>"$T/few.csv"
Z=0,0,0,0,0,0,0
for p in nearest none center; do
    "$S" solve $H --no-times --init "$Z" --prefer $p "$T/few.csv" >"$T/p_$p" 2>"$T/err" || fail "--prefer $p"
    current="--prefer $p rows"; ok_if "rows" "$(rows_ok "$T/p_$p")"
done
# cost COLUMN-FILE REF SCALE: per row, sum ((q - ref) / scale)^2
cost() {
    awk -F, -v ref="$2" -v sc="$3" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; split(ref, r, ","); split(sc, s, ","); next }
        { h = 0; for (j = 1; j <= 7; j++) { d = ($(c["q" j]) - r[j]) / s[j]; h += d * d } printf "%.12g\n", h }' "$1"
}
ONES=1,1,1,1,1,1,1 MID=0,-30,15,0,0,0,30 RANGE=360,120,210,180,180,180,120
cost "$T/p_nearest" "$Z" "$ONES" >"$T/hn"; cost "$T/p_none" "$Z" "$ONES" >"$T/h0"
ok_if "nearest: no farther from the start than none, nearer on some row" "$(paste -d, "$T/hn" "$T/h0" |
    awk -F, '$1 > $2 * (1 + 1e-9) + 1e-12 { bad = NR } $1 < $2 * 0.999 { better++ }
        END { print bad ? "row " bad " farther" : (better ? "ok" : "never nearer") }')"
cost "$T/p_center" "$MID" "$RANGE" >"$T/hc"; cost "$T/p_none" "$MID" "$RANGE" >"$T/h0"
ok_if "center: no farther from the middle than none, nearer on some row" "$(paste -d, "$T/hc" "$T/h0" |
    awk -F, '$1 > $2 * (1 + 1e-9) + 1e-12 { bad = NR } $1 < $2 * 0.999 { better++ }
        END { print bad ? "row " bad " farther" : (better ? "ok" : "never nearer") }')"

# ---- --max-step: retries, then status jump ---------------------------------------------------
# From all zeros the nearest answer to these targets is tens of degrees away.
run "max-step 2 from zeros" 0 "$S" solve $H --no-times --init "$Z" --max-step 2 "$T/few.csv"
ok_if "jump rows" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $(c["status"]) != "jump" || $(c["dq_deg"]) + 0 <= 2 || $(c["error_m"]) + 0 > 1e-5 { if (!msg) msg = "row " NR - 1 ": " $(c["status"]) " " $(c["dq_deg"]) }
    END { print msg ? msg : "ok" }' "$T/out")"
ok_if "jump rows keep their answer (FK on target)" "$(awk -F, 'BEGIN { OFS = "," } { sub(/,jump$/, ",ok") } 1' "$T/out" >"$T/j" && rows_ok "$T/j")"
run "max-step 90 from zeros" 0 "$S" solve $H --no-times --init "$Z" --max-step 90 "$T/few.csv"
ok_if "within 90: ok" "$(rows_ok "$T/out")"
run "followed with max-step 3" 0 "$S" solve $H --no-times --follow --init "$INIT" --max-step 3 "$T/path.csv"
ok_if "followed with max-step: every row ok" "$(rows_ok "$T/out")"

# ---- a path column: each path its own chain; shards of whole paths -------------------------
{ echo "path,id,x,y,z"; sed -n '2,6p' "$T/path.csv" | sed 's/^/a,/'; sed -n '101,105p' "$T/path.csv" | sed 's/^/b,/'; } >"$T/two.csv"
run "two paths" 0 "$S" solve $H --no-times --follow "$T/two.csv"
ok_if "each path starts cold (empty dq_deg), then follows" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { e = $(c["dq_deg"]) == ""; want = (NR == 2 || NR == 7); if (e != want && !msg) msg = "row " NR - 1 " dq_deg \"" $(c["dq_deg"]) "\"" }
    END { print msg ? msg : "ok" }' "$T/out")"
cp "$T/out" "$T/whole"
{ head -1 "$T/two.csv"; grep '^a,' "$T/two.csv"; } | "$S" solve $H --no-times --follow >"$T/sa"
{ head -1 "$T/two.csv"; grep '^b,' "$T/two.csv"; } | "$S" solve $H --no-times --follow | sed 1d >"$T/sb"
cat "$T/sa" "$T/sb" >"$T/shards"
current="shards of whole paths = one process"
if cmp -s "$T/shards" "$T/whole"; then pass; else fail "answers differ"; fi
# A path value that returns (a a b b a a): the chain restarts at every change
# of value, so rows 5-6 start cold in one process too, and shards split into
# runs of equal values (the docs' recipe) give the rows of one process; a
# split by value alone would put rows 5-6 behind rows 1-2 and change them.
{ echo "path,id,x,y,z"; sed -n '2,3p' "$T/path.csv" | sed 's/^/a,/'; sed -n '101,102p' "$T/path.csv" | sed 's/^/b,/'
  sed -n '4,5p' "$T/path.csv" | sed 's/^/a,/'; } >"$T/back.csv"
run "a path that returns" 0 "$S" solve $H --no-times --follow "$T/back.csv"
cp "$T/out" "$T/whole"
ok_if "a path that returns restarts at each change (rows 1, 3, 5 cold)" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { e = $(c["dq_deg"]) == ""; want = (NR == 2 || NR == 4 || NR == 6); if (e != want && !msg) msg = "row " NR - 1 " dq_deg \"" $(c["dq_deg"]) "\"" }
    END { print msg ? msg : "ok" }' "$T/whole")"
rm -f "$T"/run-*.csv
(cd "$T" && awk -F, 'NR == 1 { h = $0; next } $1 != p { n++; p = $1; f = "run-" n ".csv"; print h > f } { print > f }' back.csv)
for f in "$T"/run-1.csv "$T"/run-2.csv "$T"/run-3.csv; do
    "$S" solve $H --no-times --follow "$f" | sed 1d
done >"$T/runs"
current="shards of runs of equal path values = one process"
if [ "$(sed 1d "$T/whole")" = "$(cat "$T/runs")" ]; then pass; else fail "answers differ"; fi

# ---- other solvers: a warm start seeds one member ----------------------------------------------
run "abc --refine from the answers" 0 "$S" solve --solver abc --iters 5 --refine --no-times --row-starts "$T/s20"
ok_if "abc+refine rows from the answers" "$(awk -F, '{ sub(/,not_converged$/, ",ok") } 1' "$T/out" >"$T/j" && rows_ok "$T/j")"

# ---- --max-step per joint kind: degrees for revolute, metres for prismatic --------------------
# tests/kdl/prismatic.urdf: three prismatic joints, then two revolute.  The target is the start
# with the first prismatic joint 0.05 m farther: a 2-degree bound (2 m for a prismatic joint)
# lets that move through; 0.01 (degrees and metres) does not.
PR="-r $ROOT/tests/kdl/prismatic.urdf --tip wrist2"
# shellcheck disable=SC2086 # PR is a word list on purpose
"$S" fk $PR 1.05 0 0.5 10 20 | awk -F, 'NR == 1 { print "id," $0; next } { print "1," $0 }' >"$T/pr.csv"
# shellcheck disable=SC2086
run "prismatic: a 0.05 m move under --max-step 2" 0 "$S" solve --solver hybrid $PR --no-times \
    --init 1,0,0.5,10,20 --max-step 2 "$T/pr.csv"
ok_if "prismatic 0.05 m within 2 (metres): ok" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if ($(c["status"]) != "ok" || $(c["dq_deg"]) + 0 > 2) msg = $(c["status"]) " dq " $(c["dq_deg"]) }
    END { print msg ? msg : "ok" }' "$T/out")"
# shellcheck disable=SC2086
run "prismatic: a 0.05 m move under --max-step 0.01" 0 "$S" solve --solver hybrid $PR --no-times \
    --init 1,0,0.5,10,20 --max-step 0.01 "$T/pr.csv"
ok_if "0.05 m beyond 0.01 (metres and degrees): jump" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if ($(c["status"]) != "jump") msg = $(c["status"]) " dq " $(c["dq_deg"]) }
    END { print msg ? msg : "ok" }' "$T/out")"

# ---- --init on a continuous joint: wrapped (the same angle), never clamped ----------------------
# tests/kdl/mixed.urdf's third joint is continuous: 270 degrees is -90; the target is the FK of
# the start itself, so the start is the answer (a clamp to 180 would move the joint 90 degrees).
MX="-r $ROOT/tests/kdl/mixed.urdf --tip l5_flange"
# shellcheck disable=SC2086 # MX is a word list on purpose
"$S" fk $MX 10 0.1 -90 20 30 | awk -F, 'NR == 1 { print "id," $0; next } { print "1," $0 }' >"$T/mx.csv"
# shellcheck disable=SC2086
run "continuous joint: --init 270" 0 "$S" solve --solver hybrid $MX --no-times \
    --init 10,0.1,270,20,30 --max-step 2 "$T/mx.csv"
ok_if "270 wrapped to -90: ok, no move" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if ($(c["status"]) != "ok" || $(c["dq_deg"]) + 0 > 1e-3) msg = $(c["status"]) " dq " $(c["dq_deg"]) }
    END { print msg ? msg : "ok" }' "$T/out")"

# ---- timed paths: --dt or a t column, velocity limits, speed_ratio, too_fast ---------------------
# The paper's arm with a vmax column (degrees/s).  The smooth path above moves a joint by at most
# GEN (~0.63) degrees a row: at 0.01 s a row, at most ~63 degrees/s, within every limit here.
VMAX="70,75,80,85,90,95,100"
echo "$VMAX" | tr , '\n' >"$T/vm"
{ echo "a,alpha,d,theta,min,max,vmax"; grep -v '^#' "$ARM" | sed 1d | paste -d, - "$T/vm"; } >"$T/varm.csv"
# ratios FILE DT: per row, the largest |q_j - start_j| / (vmax_j DT) from the printed angles (the
# start: the previous answer, the first row's --init) against the printed speed_ratio and status
ratios() {
    awk -F, -v init="$INIT" -v vm="$VMAX" -v dt="$2" -v tol="$DQ" '
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; split(init, p, ","); split(vm, v, ","); next }
        function bad(m) { if (!msg) msg = "row " NR - 1 ": " m }
        { m = 0; for (j = 1; j <= 7; j++) { q = $(c["q" j]); d = q - p[j]; d = d < 0 ? -d : d
              r = d / (v[j] * dt); if (r > m) m = r; p[j] = q }
          s = $(c["speed_ratio"]); e = s - m; if ((e < 0 ? -e : e) > tol * 10 / (70 * dt)) bad("speed_ratio " s " vs " m)
          st = $(c["status"]); if (st == "ok" && m > 1 + 1e-9) bad("ok at " m)
          if (st == "too_fast" && m <= 1) bad("too_fast at " m)
          if (st != "ok" && st != "too_fast") bad("status " st)
          n[st]++; if (m > top) top = m }
        END { if (msg) print msg; else printf "ok %d %d %.6f\n", n["ok"], n["too_fast"], top }' "$1"
}
run "timed: --dt 0.01" 0 "$S" solve $H --no-times -r "$T/varm.csv" --follow --init "$INIT" --dt 0.01 "$T/path.csv"
cp "$T/out" "$T/timed"
current="timed: header"
if head -1 "$T/timed" | grep -q ',evaluations,dq_deg,speed_ratio,status$'; then pass; else fail "$(head -1 "$T/timed")"; fi
ok_if "timed rows (FK)" "$(rows_ok "$T/timed")"
r=$(ratios "$T/timed" 0.01)
ok_if "timed: within the limits, speed_ratio as recomputed" "$(echo "$r" | awk '$1 == "ok" && $2 == 200 && $3 == 0 && $4 > 0.3 && $4 <= 1 { print "ok"; next } { print }')"
# a quarter of the limits: the motion is faster than that, so rows are too_fast; each keeps its
# answer (on target) and the next row follows it
run "timed: --velocity-scale 0.25" 0 "$S" solve $H --no-times -r "$T/varm.csv" --follow --init "$INIT" \
    --dt 0.01 --velocity-scale 0.25 "$T/path.csv"
VMAX=$(echo "$VMAX" | awk -F, '{ for (j = 1; j <= NF; j++) printf "%s%.17g", (j > 1 ? "," : ""), $j * 0.25 }')
r=$(ratios "$T/out" 0.01)
ok_if "quarter limits: too_fast rows, ratios as recomputed" "$(echo "$r" | awk '$1 == "ok" && $3 > 0 && $4 > 1 { print "ok"; next } { print }')"
ok_if "too_fast rows keep their answer (FK on target)" "$(awk -F, '{ sub(/,too_fast$/, ",ok") } 1' "$T/out" >"$T/j" && rows_ok "$T/j")"
VMAX="70,75,80,85,90,95,100"
# a t column times the rows instead: 0.01 s apart, the same answers and statuses (the first row,
# from --init, has no time step: empty speed_ratio)
awk -F, 'BEGIN { OFS = "," } NR == 1 { print "t", $0; next } { printf "%.2f,%s\n", (NR - 2) * 0.01, $0 }' "$T/path.csv" >"$T/tpath.csv"
run "timed: a t column" 0 "$S" solve $H --no-times -r "$T/varm.csv" --follow --init "$INIT" "$T/tpath.csv"
current="t column: the same statuses and angles as --dt (to 1e-6 degrees)"
st=$(paste -d'|' "$T/timed" "$T/out" | awk -F'|' -v tol="$DQ" 'NR == 1 { n = split($1, h, ","); for (i = 1; i <= n; i++) c[h[i]] = i; next }
    { split($1, a, ","); split($2, b, ","); if (a[c["status"]] != b[c["status"]]) bad = NR
      for (j = 1; j <= 7; j++) { d = a[c["q" j]] - b[c["q" j]]; if ((d < 0 ? -d : d) > 1e-6) bad = NR } }
    NR == 2 && b[c["speed_ratio"]] != "" { bad = "first row has a speed_ratio" }
    END { print bad ? "row " bad : "ok" }')
ok_if "$current" "$st"
# t decreasing within a path: that row is bad (exit 65, FILE:LINE), the others are solved
awk -F, 'BEGIN { OFS = "," } NR == 5 { $1 = "0.001" } { print }' "$T/tpath.csv" >"$T/tback.csv"
run "timed: t goes back" 65 "$S" solve $H --no-times -r "$T/varm.csv" --follow --init "$INIT" "$T/tback.csv"
err_has "tback.csv:5: t 0.001 is not after the previous answer's t 0.02"
ok_if "the other rows solved" "$( [ "$(wc -l <"$T/out")" -eq 200 ] && echo ok || echo "$(wc -l <"$T/out") lines")"
# a new path restarts the clock: t may start over
{ echo "path,t,id,x,y,z"; sed -n '2,4p' "$T/path.csv" | awk '{ printf "a,%.2f,%s\n", NR * 0.01, $0 }'
  sed -n '5,7p' "$T/path.csv" | awk '{ printf "b,%.2f,%s\n", NR * 0.01, $0 }'; } >"$T/tpaths.csv"
run "timed: two paths, each its own clock" 0 "$S" solve $H --no-times -r "$T/varm.csv" --follow "$T/tpaths.csv"
ok_if "the first row of each path untimed" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { e = $(c["speed_ratio"]) == ""; want = (NR == 2 || NR == 5); if (e != want && !msg) msg = "row " NR - 1 }
    END { print msg ? msg : "ok" }' "$T/out")"
# bad input
for c in "--dt 0.01|--dt times a path that --follow follows: give --follow" \
         "--follow --dt 0|--dt '0': expected a finite number > 0" \
         "--follow --dt -1|--dt '-1': expected a finite number > 0" \
         "--follow --dt nan|--dt 'nan': expected a finite number > 0" \
         "--follow --dt 0.01 --velocity-scale 0|--velocity-scale '0': expected a finite number > 0" \
         "--velocity-scale 2|--velocity-scale times a path that --follow follows"; do
    args=${c%%|*} reason=${c#*|}
    # shellcheck disable=SC2086
    run "solve $H $args" 2 "$S" solve $H $args </dev/null
    err_has "$reason"
done
run "--dt with abc" 2 "$S" solve --solver abc --follow --dt 0.01 </dev/null
err_has "--dt needs --solver hybrid"
run "--dt on an arm without velocity limits" 65 "$S" solve $H --follow --dt 0.01 "$T/path.csv"
err_has "joint 1 has no velocity limit"
run "--velocity-scale on an untimed path" 65 "$S" solve $H --follow --velocity-scale 2 "$T/path.csv"
err_has "--velocity-scale: the path is not timed"
for v in 0 -5 x; do
    awk -F, -v v="$v" 'BEGIN { OFS = "," } NR == 4 { $7 = v } { print }' "$T/varm.csv" >"$T/badv.csv"
    run "robot file vmax $v" 65 "$S" solve $H --follow --dt 0.01 -r "$T/badv.csv" "$T/path.csv"
    err_has "badv.csv:4: robot column 'vmax': '$v'"
done
# a URDF's <limit velocity>: the iiwa 14 on a 1 kHz 6-D path (the limits read apart, from the file)
IIWA="-r $ROOT/data/robots/iiwa14.urdf --tip iiwa_link_ee"
awk 'BEGIN { pi = atan2(0, -1); split("10 40 -10 -60 20 50 30", c, " ")
    printf "id"; for (j = 1; j <= 7; j++) printf ",q%d", j; print ""
    for (i = 0; i < 300; i++) { printf "%d", i + 1
        for (j = 1; j <= 7; j++) printf ",%.9f", c[j] + 5 * sin(2 * pi * i / 1000 * (1 + j / 7) + j); print "" } }' >"$T/iq.csv"
# shellcheck disable=SC2086 # IIWA is a word list on purpose
"$S" fk $IIWA --pose "$T/iq.csv" >"$T/ip.csv" || fail "fk of the iiwa path"
INIT=$(sed -n 2p "$T/iq.csv" | cut -d, -f2-)
VMAX=$(awk '/<joint .*type="revolute"/ { on = 1 } on && /velocity=/ { match($0, /velocity="[^"]*"/)
    printf "%s%.17g", (n++ ? "," : ""), substr($0, RSTART + 10, RLENGTH - 11) * 45 / atan2(1, 1); on = 0 }' "$ROOT/data/robots/iiwa14.urdf")
# shellcheck disable=SC2086
run "timed: iiwa 14 at 1 kHz" 0 "$S" solve $H $IIWA --no-times --follow --init "$INIT" --dt 0.001 "$T/ip.csv"
r=$(ratios "$T/out" 0.001)
ok_if "iiwa: every row ok within the URDF's velocities ($VMAX deg/s)" "$(echo "$r" | awk '$1 == "ok" && $2 == 300 && $4 > 0.1 && $4 <= 1 { print "ok"; next } { print }')"
ok_if "iiwa: within --tol and --tol-rot ($TOL)" "$(awk -F, -v tol="$TOL" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $(c["error_m"]) > tol + 0 || $(c["rot_error_rad"]) > tol + 0 { if (!msg) msg = "row " NR - 1 } END { print msg ? msg : "ok" }' "$T/out")"


# ---- a 6-D path near the iiwa 14's upright stretched pose (mk/singular_path.sh) --------------------
# 100 rows of the motion's t in [0.5, 0.8]: the elbow nearly straight, the shoulder and the wrist
# through 0.  Followed from its first row, every row is within the tolerances; where a row would
# move a joint more than --max-step (3x the motion's largest step) from the previous answer, it
# says jump (an ok row never moves farther), and keeps an answer within the tolerances.
IIWA="-r $ROOT/data/robots/iiwa14.urdf --tip iiwa_link_ee"
sh "$ROOT/mk/singular_path.sh" 100 0.5 0.8 >"$T/sq.csv"
GEN=$(awk -F, 'NR > 2 { m = 0; for (j = 2; j <= 8; j++) { d = $j - p[j]; d = d < 0 ? -d : d; if (d > m) m = d } if (m > M) M = m }
    { for (j = 2; j <= 8; j++) p[j] = $j } END { printf "%.6f", M }' "$T/sq.csv")
ok_if "singular path: the generating motion's largest step ($GEN deg)" "$(awk -v g="$GEN" 'BEGIN { print (g > 0.9 && g < 1) ? "ok" : g }')"
# shellcheck disable=SC2086 # IIWA is a word list on purpose
"$S" fk $IIWA --pose "$T/sq.csv" >"$T/sp.csv" || ok_if "singular path: fk" "exit $?"
SINIT=$(sed -n 2p "$T/sq.csv" | cut -d, -f2-)
B=$(awk -v g="$GEN" 'BEGIN { printf "%.6f", 3 * g }')
# shellcheck disable=SC2086
run "singular path followed" 0 "$S" solve $H $IIWA --no-times --follow --init "$SINIT" "$T/sp.csv"
ok_if "singular path: every row ok within the tolerances" "$(awk -F, -v tol="$TOL" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $(c["status"]) != "ok" || $(c["error_m"]) > tol + 0 || $(c["rot_error_rad"]) > tol + 0 { if (!msg) msg = "row " NR - 1 " " $(c["status"]) }
    END { print msg ? msg : (NR == 101 ? "ok" : NR - 1 " rows") }' "$T/out")"
# shellcheck disable=SC2086
run "singular path followed with --max-step 3x" 0 "$S" solve $H $IIWA --no-times --follow --init "$SINIT" --max-step "$B" "$T/sp.csv"
ok_if "singular path: a row beyond --max-step $B says jump, an ok row stays within it" "$(awk -F, -v b="$B" -v tol="$TOL" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    function bad(m) { if (!msg) msg = "row " NR - 1 ": " m }
    { st = $(c["status"]); d = $(c["dq_deg"]) + 0
      if (st == "ok" && d > b * (1 + 1e-9)) bad("ok, but dq_deg " d)
      if (st == "jump" && !(d > b)) bad("jump, but dq_deg " d)
      if (st != "ok" && st != "jump") bad("status " st)
      if ($(c["error_m"]) > tol + 0 || $(c["rot_error_rad"]) > tol + 0) bad("off target") }
    END { print msg ? msg : (NR == 101 ? "ok" : NR - 1 " rows") }' "$T/out")"
# The default --follow holds 32 rows (--lookahead): where the nearest answer would jump, the held
# rows' answers move along the self-motion first (the bits of these rows change with it).  Judged from the printed angles alone: every
# answer on its pose by iiwa.awk (the URDF's chain typed in apart from the C code), within the
# URDF's limits, and no row (the first from --init) moving a joint more than 3x the motion's
# largest step; the follower alone (--lookahead 0) does here, so the check can fail; the same
# bytes on a second run.
# steps FILE: the largest joint change of the printed angles, row to row (the first from SINIT)
steps() {
    awk -F, -v init="$SINIT" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; split(init, p, ","); next }
        { for (j = 1; j <= 7; j++) { d = $(c["q" j]) - p[j]; d = d < 0 ? -d : d; if (d > M) M = d; p[j] = $(c["q" j]) } }
        END { printf "%.6f", M }' "$1"
}
# shellcheck disable=SC2086
run "singular path followed, the window" 0 "$S" solve $H $IIWA --no-times --follow --init "$SINIT" "$T/sp.csv"
cp "$T/out" "$T/la.csv"
awk -f "$HERE/iiwa.awk" "$T/la.csv" >"$T/la.fk"
ok_if "singular path, the window: every row ok, on its pose by iiwa.awk, within the limits" "$(awk -F, -v pos="$POS" -v tol="$TOL" '
    NR == FNR { if (FNR > 1) { pe[$1] = $2; re[$1] = $3 } next }
    FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; split("170 120 170 120 170 120 175", lim, " "); next }
    function bad(m) { if (!msg) msg = "row " FNR - 1 ": " m }
    { id = $(c["id"]); if ($(c["status"]) != "ok") bad($(c["status"]))
      if (!(pe[id] <= pos + 0) || !(re[id] <= 2 * tol)) bad("FK " pe[id] " m, " re[id])
      for (j = 1; j <= 7; j++) { q = $(c["q" j]); if (q > lim[j] || q < -lim[j]) bad("q" j " " q) } }
    END { print msg ? msg : (FNR == 101 ? "ok" : FNR - 1 " rows") }' "$T/la.fk" "$T/la.csv")"
# (double only: in single precision the follower leaves for the shoulder and wrist aliases and the
# window does not bring it back, docs/cli.md)
if [ "$REAL" = double ]; then
    ok_if "singular path, the window: the largest step $(steps "$T/la.csv") deg within 3x the motion's ($B)" \
        "$(awk -v d="$(steps "$T/la.csv")" -v b="$B" 'BEGIN { print (d <= b ? "ok" : d " > " b) }')"
fi
# shellcheck disable=SC2086
run "singular path followed, no window" 0 "$S" solve $H $IIWA --no-times --follow --init "$SINIT" --lookahead 0 "$T/sp.csv"
ok_if "singular path, no window: a step beyond 3x ($(steps "$T/out") deg)" \
    "$(awk -v d="$(steps "$T/out")" -v b="$B" 'BEGIN { print (d > b ? "ok" : d " <= " b) }')"
# shellcheck disable=SC2086
run "singular path followed, the window again" 0 "$S" solve $H $IIWA --no-times --follow --init "$SINIT" "$T/sp.csv"
ok_if "singular path, the window: the same bytes twice" "$(cmp -s "$T/out" "$T/la.csv" && echo ok || echo differ)"

t_end
