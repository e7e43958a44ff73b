#!/bin/sh
# tests/cli/reach.sh SWARMIK [REAL] - `swarmik reach`, the real binary.
#
# The grid against one computed here (awk, from the reach bound `swarmik robot`
# prints), the orientations against the Fibonacci sphere written here, every
# answer through `swarmik fk --pose`, parts merged against one process, the bad
# command lines, and a small map of every preset arm.  Bounded: small maps, a
# timeout on each run, output kept in files.
set -u
S=${1:?usage: reach.sh SWARMIK [double|float]}
REAL=${2:-double}
case $S in /*) ;; *) S=$(pwd)/$S ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-reach.XXXXXX")
trap 'rm -rf "$T"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
if [ "$REAL" = float ]; then TOL=2e-4; else TOL=1e-8; fi
IIWA="--robot $ROOT/data/robots/iiwa14.urdf --tip iiwa_link_ee"
passed=0
failed=0
current=""

fail() {
    failed=$((failed + 1))
    echo "FAIL: reach: $current: $*" >&2
    if [ -s "$T/err" ]; then sed 's/^/    stderr: /' "$T/err" | head -5 >&2; fi
}
ok_if() { # TEXT RESULT: RESULT is "ok"
    if [ "$2" = ok ]; then passed=$((passed + 1)); else fail "$1 ($2)"; fi
}
# run NAME WANT_RC CMD... : stdout in $T/out, stderr in $T/err, at most 120 s.
run() {
    current=$1 want=$2
    shift 2
    timeout 120 "$@" </dev/null >"$T/out" 2>"$T/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then passed=$((passed + 1)); else fail "exit $rc, expected $want"; fi
}
err_has() {
    if grep -qF -- "$1" "$T/err"; then passed=$((passed + 1)); else fail "stderr lacks '$1'"; fi
}
same() {
    if cmp -s "$1" "$2"; then passed=$((passed + 1)); else fail "$3 differ"; diff "$1" "$2" | head -6 >&2; fi
}

# ---- help ---------------------------------------------------------------------
run "--help" 0 "$S" reach --help
for o in --box --step --orientations --rolls --axis --part --answers --poses --iters; do
    if grep -qF -- "$o" "$T/out"; then passed=$((passed + 1)); else fail "--help lacks $o"; fi
done
run "help reach" 0 "$S" help reach
run "top-level help names reach" 0 "$S" --help
if grep -q '^  reach ' "$T/out"; then passed=$((passed + 1)); else fail "not in swarmik --help"; fi

# ---- bad command lines: exit 2, the option named --------------------------------
bad() { # NAME TEXT ARGS...: exit 2 and TEXT on stderr, nothing on stdout
    name=$1 text=$2
    shift 2
    run "$name" 2 "$S" reach "$@"
    err_has "$text"
    if [ -s "$T/out" ]; then fail "stdout not empty"; else passed=$((passed + 1)); fi
}
bad "box min = max" "--box '0,0,0,1,0,1': Y0 = 0 is not below Y1 = 0" --box 0,0,0,1,0,1
bad "box min > max" "X0 = 1 is not below X1 = -1" --box 1,0,0,-1,1,1
bad "box of five" "--box '0,0,0,1,1': expected six numbers" --box 0,0,0,1,1
bad "box of seven" "expected six numbers" --box 0,0,0,1,1,1,1
bad "box not numbers" "expected six numbers" --box 0,0,0,1,1,x
bad "box nan" "expected six numbers" --box 0,0,0,1,1,nan
bad "step 0" "--step '0': expected a voxel size > 0" --step 0
bad "step < 0" "--step '-0.1': expected a voxel size > 0" --step -0.1
bad "step too small" "--step 0.0001: " --step 0.0001
err_has "voxels (25237 x 25237 x 25237): at most 1e+09"
bad "step absurdly small" "--step 1e-300: the box is" --step 1e-300
bad "empty grid" "--box: the box holds no point of the 0.5 m grid" --box 0.1,0.1,0.1,0.2,0.2,0.2 --step 0.5
bad "orientations 0" "-k '0': expected a count from 1 to 10000" -k 0
bad "orientations 0 (long)" "--orientations '0'" --orientations 0
bad "rolls 0" "--rolls '0'" --rolls 0
bad "too many poses" "--orientations 200 times --rolls 100 is 20000 poses per voxel" --orientations 200 --rolls 100
bad "part 0/4" "--part '0/4': expected I/N with 1 <= I <= N" --part 0/4
bad "part 5/4" "--part '5/4'" --part 5/4
bad "part without N" "--part '3'" --part 3
bad "part 1/0" "--part '1/0'" --part 1/0
bad "axis with rolls" "--rolls with --axis" --axis --rolls 2
bad "a solve-only option" "--follow does not apply to reach" --follow
bad "another" "--trace does not apply to reach" --trace "$T/tr"
bad "an operand" "reach reads no input (got 'targets.csv')" targets.csv
bad "a bad solver option" "--solver 'nope'" --solver nope
bad "a bad budget" "--iters" --iters -1
run "answers onto the robot file" 2 "$S" reach --robot "$ROOT/data/paper_arm.csv" --answers "$ROOT/data/paper_arm.csv"
err_has "--answers"
run "robot file missing" 66 "$S" reach --robot "$T/none.csv"

# ---- the grid: every multiple of the step in the reach bound's cube -------------
run "paper arm map" 0 "$S" reach --step 0.25 -k 4 --iters 1
cp "$T/out" "$T/paper.csv"
"$S" robot >"$T/robot.txt"
current="grid as computed apart"
awk -F, -v step=0.25 '
    FNR == 1 && FILENAME ~ /robot/ { match($0, /within [0-9.e+-]+ m of \([^)]*\)/); s = substr($0, RSTART, RLENGTH)
        gsub(/within | m of \(|\)/, " ", s); split(s, w, /[ ,]+/); R = w[2]; c[1] = w[3]; c[2] = w[4]; c[3] = w[5]; next }
    FILENAME ~ /robot/ { next }
    FNR == 1 { if ($0 != "x,y,z,reached,tried,index") bad = bad " header"; next }
    { rows++; d = sqrt(($1 - c[1])^2 + ($2 - c[2])^2 + ($3 - c[3])^2)
      if (d > R + 1e-6 && $5 != 0) bad = bad " solved-outside"
      if (d < R - 1e-6 && $5 != 4) bad = bad " skipped-inside"
      if ($4 > $5 || ($5 > 0 && ($6 - $4 / $5 > 1e-15 || $4 / $5 - $6 > 1e-15)) || ($5 == 0 && $6 != 0)) bad = bad " index"
      for (k = 1; k <= 3; k++) { q = $k / step; if (q - int(q) > 1e-9 && int(q) - q > -1 + 1e-9 && q - int(q) < 1 - 1e-9) bad = bad " off-grid" } }
    END { n = 1; for (k = 1; k <= 3; k++) { lo = c[k] - R; hi = c[k] + R
              a = lo / step; a = (a == int(a)) ? a : (a > 0 ? int(a) + 1 : int(a))
              b = hi / step; b = (b == int(b)) ? b : (b > 0 ? int(b) : int(b) - 1); n *= b - a + 1 }
          if (rows != n) bad = bad " rows " rows " not " n
          print bad == "" ? "ok" : bad }' "$T/robot.txt" "$T/paper.csv" >"$T/v"
ok_if "$current" "$(cat "$T/v")"
current="sorted by x, y, z"
{ head -1 "$T/paper.csv"; sed 1d "$T/paper.csv" | LC_ALL=C sort -t, -k1,1g -k2,2g -k3,3g; } >"$T/sorted"
same "$T/sorted" "$T/paper.csv" "the map and its sort"
current="some voxels reached, not all poses"
ok_if "$current" "$(awk -F, 'NR > 1 { r += $4; t += $5 } END { print (r > 0 && r < t) ? "ok" : r " of " t }' "$T/paper.csv")"
current="grid points print as decimals"
if grep -q '0000000\|9999999' "$T/paper.csv"; then fail "$(grep -m1 '0000000\|9999999' "$T/paper.csv")"; else passed=$((passed + 1)); fi

# ---- poses: the Fibonacci sphere, every pose's tool axis along its direction ------
run "poses and answers" 0 "$S" reach $IIWA --box -0.3,-0.3,0.2,0.3,0.3,0.8 --step 0.3 -k 7 --rolls 2 \
    --poses "$T/poses.csv" --answers "$T/answers.csv"
cp "$T/out" "$T/iiwa.csv"
current="poses are the Fibonacci directions times the rolls"
awk -F, -v K=7 -v R=2 -v tol="$TOL" 'BEGIN { pi = atan2(0, -1); ga = pi * (3 - sqrt(5)) }
    NR == 1 { if ($0 != "id,x,y,z,qx,qy,qz,qw") bad = bad " header"; next }
    { o = ($1 - 1) % (K * R); i = int(o / R); r = o % R
      z = 1 - (2 * i + 1) / K; rad = sqrt(1 - z * z); dx = rad * cos(i * ga); dy = rad * sin(i * ga)
      x = $5; y = $6; zq = $7; w = $8
      # the quaternion'"'"'s z column (the tool axis) and its norm
      ax = 2 * (x * zq + y * w); ay = 2 * (y * zq - x * w); az = 1 - 2 * (x * x + y * y)
      e = (ax - dx)^2 + (ay - dy)^2 + (az - z)^2; nq = x * x + y * y + zq * zq + w * w
      if (e > tol || nq - 1 > tol || 1 - nq > tol || w < 0) bad = bad " pose" $1
      if (r > 0) { # the roll: the x axis turned by 2 pi / R about the axis from the previous roll
          cx = 1 - 2 * (y * y + zq * zq); cy = 2 * (x * y + zq * w); cz = 2 * (x * zq - y * w)
          c = px * cx + py * cy + pz * cz; if ((c - cos(2 * pi / R))^2 > tol) bad = bad " roll" $1 }
      px = 1 - 2 * (y * y + zq * zq); py = 2 * (x * y + zq * w); pz = 2 * (x * zq - y * w)
      }
    END { print bad == "" ? "ok" : bad }' "$T/poses.csv" >"$T/v"
ok_if "$current" "$(cat "$T/v")"
current="poses: one row per pose tried"
ok_if "$current" "$(awk -F, 'NR == FNR { if (FNR > 1) t += $5; next } FNR > 1 { n++ } END { print n == t ? "ok" : n " rows, tried " t }' "$T/iiwa.csv" "$T/poses.csv")"
current="answers: one row per pose reached, in the right voxel"
awk -F, 'NR == FNR { if (FNR > 1) want[$1 "," $2 "," $3] = $4; next }
    FNR > 1 { got[$2 "," $3 "," $4]++ }
    END { for (v in want) if (want[v] != got[v] + 0) bad = bad " " v; for (v in got) if (!(v in want)) bad = bad " extra " v
          print bad == "" ? "ok" : bad }' "$T/iiwa.csv" "$T/answers.csv" >"$T/v"
ok_if "$current" "$(cat "$T/v")"
current="every answer reaches its pose (swarmik fk --pose)"
"$S" fk --pose $IIWA "$T/answers.csv" >"$T/fk.csv" 2>"$T/err"
awk -F, -v tol="$TOL" 'NR == FNR { if (FNR > 1) for (k = 2; k <= 8; k++) want[$1, k] = $k; next }
    FNR == 1 { next }
    { n++; d = 0; for (k = 2; k <= 4; k++) d += ($k - want[$1, k])^2
      dot = 0; for (k = 5; k <= 8; k++) dot += $k * want[$1, k + 0]; if (dot < 0) dot = -dot
      if (sqrt(d) > tol || 1 - dot > tol) bad = bad " " $1 }
    END { print (bad == "" && n > 0) ? "ok" : (n == 0 ? "no answers" : bad) }' "$T/answers.csv" "$T/fk.csv" >"$T/v"
ok_if "$current" "$(cat "$T/v")"

# ---- 5-D: tool axes -----------------------------------------------------------------
run "axis map" 0 "$S" reach $IIWA --box -0.3,-0.3,0.2,0.3,0.3,0.8 --step 0.3 -k 5 --axis --answers "$T/ax.csv"
current="axis answers point the tool along their axis"
"$S" fk --pose $IIWA "$T/ax.csv" >"$T/fk.csv" 2>"$T/err"
awk -F, -v tol="$TOL" 'NR == FNR { if (FNR == 1) { if ($5 != "ax") bad = " header " $0; next } for (k = 2; k <= 7; k++) want[$1, k] = $k; next }
    FNR == 1 { next }
    { n++; x = $5; y = $6; z = $7; w = $8
      ax = 2 * (x * z + y * w); ay = 2 * (y * z - x * w); az = 1 - 2 * (x * x + y * y)
      d = ($2 - want[$1, 2])^2 + ($3 - want[$1, 3])^2 + ($4 - want[$1, 4])^2
      e = (ax - want[$1, 5])^2 + (ay - want[$1, 6])^2 + (az - want[$1, 7])^2
      if (sqrt(d) > tol || sqrt(e) > 10 * tol) bad = bad " " $1 }
    END { print (bad == "" && n > 0) ? "ok" : (n == 0 ? "no answers" : bad) }' "$T/ax.csv" "$T/fk.csv" >"$T/v"
ok_if "$current" "$(cat "$T/v")"

# ---- parts: merged and sorted, the whole map's bytes ------------------------------------
m="--step 0.3 -k 5 --rolls 2 --seed 7"
"$S" reach $IIWA $m --answers "$T/whole-a.csv" >"$T/whole.csv" 2>"$T/err"
for i in 1 2 3 4; do
    "$S" reach $IIWA $m --part $i/4 --answers "$T/a$i.csv" >"$T/p$i.csv" 2>>"$T/err"
done
current="4 parts and one process"
{ head -1 "$T/whole.csv"; for i in 1 2 3 4; do sed 1d "$T/p$i.csv"; done | LC_ALL=C sort -t, -k1,1g -k2,2g -k3,3g; } >"$T/merged"
same "$T/merged" "$T/whole.csv" "the merged parts and the map"
current="the parts' answers and one process's"
{ head -1 "$T/whole-a.csv"; for i in 1 2 3 4; do sed 1d "$T/a$i.csv"; done | LC_ALL=C sort -t, -k1,1n; } >"$T/merged"
same "$T/merged" "$T/whole-a.csv" "the parts' answers"
current="the same seed, the same bytes"
"$S" reach $IIWA $m >"$T/again.csv" 2>"$T/err"
same "$T/again.csv" "$T/whole.csv" "two runs"

# ---- the Slurm job array of examples/slurm, each task run as Slurm would ------------------
mkdir -p "$T/slurm"
current="examples/slurm: 4 array tasks (1-4), merged, and one process"
(cd "$T/slurm" && for id in 1 2 3 4; do
    SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=1 SWARMIK="$S" \
        REACH_ARGS="$IIWA $m" timeout 120 sh "$ROOT/examples/slurm/reach.sbatch" || echo "task $id failed" >&2
done; sh "$ROOT/examples/slurm/merge.sh" reach-part.*.csv >merged.csv) 2>"$T/err"
same "$T/slurm/merged.csv" "$T/whole.csv" "the array's merged parts and the map"
current="examples/slurm: an array from 0 (0-3)"
(cd "$T/slurm" && rm -f reach-part.* && for id in 0 1 2 3; do
    SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=0 SWARMIK="$S" \
        REACH_ARGS="$IIWA $m" timeout 120 sh "$ROOT/examples/slurm/reach.sbatch" || echo "task $id failed" >&2
done; sh "$ROOT/examples/slurm/merge.sh" reach-part.*.csv >merged.csv) 2>"$T/err"
same "$T/slurm/merged.csv" "$T/whole.csv" "the 0-based array's merged parts and the map"
current="examples/slurm: outside an array"
(cd "$T/slurm" && SWARMIK="$S" sh "$ROOT/examples/slurm/reach.sbatch") >/dev/null 2>"$T/err"
rc=$?
if [ $rc -ne 0 ] && grep -q "job array" "$T/err"; then passed=$((passed + 1)); else fail "exit $rc"; fi

# ---- faults: a full disk, a signal mid-map ------------------------------------------------
for target in "" --answers --poses; do
    current="reach ${target:-stdout} on /dev/full"
    if [ -n "$target" ]; then "$S" reach --step 0.5 -k 2 "$target" /dev/full >/dev/null 2>"$T/err"; rc=$?
    else "$S" reach --step 0.5 -k 2 >/dev/full 2>"$T/err"; rc=$?; fi
    if [ $rc -eq 74 ]; then passed=$((passed + 1)); else fail "exit $rc, expected 74"; fi
    err_has "No space left on device"
done
current="SIGTERM mid-map: whole lines, exit 143"
"$S" reach $IIWA --step 0.05 -k 50 >"$T/sig.csv" 2>"$T/err" &
pid=$!
sleep 1
kill -TERM $pid 2>/dev/null
{ wait $pid; } 2>/dev/null
rc=$?
if [ $rc -eq 143 ]; then passed=$((passed + 1)); else fail "exit $rc, expected 143"; fi
ok_if "$current: every line whole" "$(awk -F, 'NF != 6 { bad = 1 } END { print (NR > 0 && !bad) ? "ok" : "a partial line" }' "$T/sig.csv")"
if [ -z "$(tail -c 1 "$T/sig.csv")" ]; then passed=$((passed + 1)); else fail "the output does not end in a newline"; fi

# ---- every preset arm ---------------------------------------------------------------------
while IFS='|' read -r urdf base tip csv; do
    case $urdf in data/robots/*) ;; *) continue ;; esac
    run "preset $(basename "$urdf") $tip" 0 "$S" reach --robot "$ROOT/$urdf" --base "$base" --tip "$tip" --step 0.4 -k 3
    ok_if "$current: some poses reached" "$(awk -F, 'NR > 1 { r += $4; t += $5; n++ } END { print (n > 1 && r > 0) ? "ok" : r " of " t }' "$T/out")"
done <"$ROOT/tests/kdl/chains"
for f in "$ROOT"/data/robots/*.csv "$ROOT/data/paper_arm.csv"; do
    run "preset $(basename "$f")" 0 "$S" reach --robot "$f" --step 0.4 -k 3
    ok_if "$current: some poses reached" "$(awk -F, 'NR > 1 { r += $4; t += $5; n++ } END { print (n > 1 && r > 0) ? "ok" : r " of " t }' "$T/out")"
done

echo "reach tests ($REAL): $passed passed, $failed failed"
[ "$failed" -eq 0 ]
