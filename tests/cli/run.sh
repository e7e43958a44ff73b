#!/bin/sh
# tests/cli/run.sh SWARMIK [REAL] - drive the real swarmik binary.
#
# Every subcommand, option and bad-input case of the command line: each
# check runs the binary and asserts its stdout, its stderr message and its
# exit status.  Numbers are checked against tests/cli/fk.awk, a forward
# kinematics written apart from the C code.  REAL (double or float) sets
# the tolerance of those comparisons.  Run from the top of the tree.
set -u
S=${1:?usage: run.sh SWARMIK [double|float]}
REAL=${2:-double}
case $S in /*) ;; *) S=$(pwd)/$S ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
ARM=$ROOT/data/paper_arm.csv
FK_AWK=$HERE/fk.awk
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-cli.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
if [ "$REAL" = float ]; then TOL=2e-5; else TOL=1e-8; fi

passed=0
failed=0
current=""

fail() {
    failed=$((failed + 1))
    echo "FAIL: $current: $*" >&2
    if [ -s "$T/err" ]; then sed 's/^/    stderr: /' "$T/err" | head -5 >&2; fi
}

# run NAME WANT_RC STDIN CMD... : run CMD (stdin from the file STDIN) into $T/out, $T/err.
run() {
    current=$1 want=$2 in=$3
    shift 3
    "$@" <"$in" >"$T/out" 2>"$T/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then passed=$((passed + 1)); else fail "exit $rc, expected $want"; fi
}

# err_has TEXT : stderr contains TEXT (a fixed string).
err_has() {
    if grep -qF -- "$1" "$T/err"; then passed=$((passed + 1)); else fail "stderr lacks '$1'"; fi
}
err_empty() {
    if [ -s "$T/err" ]; then fail "stderr not empty"; else passed=$((passed + 1)); fi
}
out_has() {
    if grep -qF -- "$1" "$T/out"; then passed=$((passed + 1)); else fail "stdout lacks '$1'"; fi
}
out_empty() {
    if [ -s "$T/out" ]; then fail "stdout not empty"; else passed=$((passed + 1)); fi
}
# out_lines N : stdout has N lines.
out_lines() {
    n=$(wc -l <"$T/out" | tr -d ' ')
    if [ "$n" -eq "$1" ]; then passed=$((passed + 1)); else fail "stdout has $n lines, expected $1"; fi
}
# line_is N TEXT : line N of stdout is TEXT.
line_is() {
    got=$(sed -n "$1p" "$T/out")
    if [ "$got" = "$2" ]; then passed=$((passed + 1)); else fail "line $1 is '$got', expected '$2'"; fi
}
# same A B WHAT : files A and B are identical.
same() {
    if cmp -s "$1" "$2"; then passed=$((passed + 1)); else fail "$3 differ"; diff "$1" "$2" | head -6 >&2; fi
}
# ok_if CONDITION_TEXT RESULT : RESULT is "ok", else a failure saying CONDITION_TEXT.
ok_if() {
    if [ "$2" = ok ]; then passed=$((passed + 1)); else fail "$1 ($2)"; fi
}
# near A B : |A - B| <= TOL (scaled by max(1, |B|)).
near() {
    awk -v a="$1" -v b="$2" -v t="$TOL" 'BEGIN { d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b;
        if (m < 1) m = 1; print (d <= t * m) ? "ok" : "off by " d }'
}

printf '' >"$T/empty"
NUL=/dev/null
J=7

# ---- help, version, usage ------------------------------------------------
run "--help" 0 $NUL "$S" --help
out_has "usage: swarmik COMMAND"; out_has "solve"; err_empty
run "help solve" 0 $NUL "$S" help solve
out_has "--solver"; err_empty
for c in solve fk sample robot reach; do
    run "$c --help" 0 $NUL "$S" $c --help
    out_has "usage: swarmik $c"; err_empty
done
run "-h" 0 $NUL "$S" solve -h
out_has "usage: swarmik solve"
run "--version" 0 $NUL "$S" --version
out_has "swarmik "; out_has "$REAL"; err_empty
run "solve --version" 0 $NUL "$S" solve --version
out_has "swarmik "
run "no command" 2 $NUL "$S"
err_has "usage: swarmik"; out_empty
run "unknown command" 2 $NUL "$S" frobnicate
err_has "swarmik: unknown command 'frobnicate'"; out_empty
run "help unknown" 2 $NUL "$S" help frobnicate
err_has "unknown command"
run "unknown option" 2 $NUL "$S" solve --frobnicate
err_has "swarmik: solve: unknown option '--frobnicate'"; err_has "usage:"; out_empty
run "option without value" 2 $NUL "$S" solve --seed
err_has "needs a value"
run "flag with value" 2 $NUL "$S" solve --strict=yes
err_has "takes no value"
run "bad seed" 2 $NUL "$S" solve --seed -1
err_has "--seed"
run "two inputs" 2 $NUL "$S" solve a.csv b.csv
err_has "one FILE"
run "missing input file" 66 $NUL "$S" solve "$T/nonexistent.csv"
err_has "nonexistent.csv: cannot open"

# ---- fk from arguments ---------------------------------------------------
printf 'q1,q2,q3,q4,q5,q6,q7\n45,0,45,0,45,0,0\n0,0,0,0,0,0,0\n-30,-45,100,-60,20,-80,85\n' >"$T/poses.csv"
awk -v robot="$ARM" -f "$HERE/dh.awk" -f "$FK_AWK" "$T/poses.csv" >"$T/poses.ref"
i=2
for pose in "45 0 45 0 45 0 0" "0 0 0 0 0 0 0" "-30 -45 100 -60 20 -80 85"; do
    # shellcheck disable=SC2086
    run "fk $pose" 0 $NUL "$S" fk $pose
    line_is 1 "x,y,z"; out_lines 2; err_empty
    set -- $(sed -n 2p "$T/out" | tr ',' ' ')
    ref=$(sed -n "${i}p" "$T/poses.ref" | awk -F, '{ print $8, $9, $10 }')
    set -- "$@" $ref
    ok_if "x" "$(near "$1" "$4")"; ok_if "y" "$(near "$2" "$5")"; ok_if "z" "$(near "$3" "$6")"
    i=$((i + 1))
done
# The paper's manual pose, by hand from Table 1: (-0.35/sqrt2, 0.25 + 0.75/sqrt2 + ..., 0.5).
run "fk paper pose" 0 $NUL "$S" fk 45 0 45 0 45 0 0
ok_if "paper pose x" "$(near "$(sed -n 2p "$T/out" | cut -d, -f1)" -0.247487373415)"
ok_if "paper pose z" "$(near "$(sed -n 2p "$T/out" | cut -d, -f3)" 0.5)"
run "fk too few angles" 2 $NUL "$S" fk 1 2 3
err_has "expected 7 joint angles"
run "fk not a number" 2 $NUL "$S" fk 45 0 45 0 4x5 0 0
err_has "q5: '4x5' is not a number"
run "fk nan argument" 2 $NUL "$S" fk 45 0 nan 0 45 0 0
err_has "q3: 'nan' is not a finite number"
run "fk angle above limit" 65 $NUL "$S" fk 45 31 45 0 45 0 0
err_has "q2 = 31 is outside the joint's limits [-90, 30]"; out_empty
run "fk --no-limits" 0 $NUL "$S" fk --no-limits 45 31 45 0 45 0 0
out_lines 2
run "fk --frames" 0 $NUL "$S" fk --frames 45 0 45 0 45 0 0
line_is 1 "frame,x,y,z"; out_lines 9; line_is 2 "0,0,0,0"; line_is 3 "1,0,0,0.5"
end=$(sed -n 9p "$T/out" | cut -d, -f2-)
"$S" fk 45 0 45 0 45 0 0 | sed -n 2p >"$T/pos"
# frames multiply forward, fk chains backward: equal to rounding, not to the bit
for k in 1 2 3; do
    ok_if "last frame is the end effector ($k)" \
        "$(near "$(echo "$end" | cut -d, -f$k)" "$(cut -d, -f$k "$T/pos")")"
done

# ---- fk from CSV ---------------------------------------------------------
run "fk csv" 0 "$T/poses.csv" "$S" fk
line_is 1 "x,y,z"; out_lines 4; err_empty
printf 'q7,id,q6,q5,q4,q3,q2,q1,note\n0,12,0,45,0,45,0,45,hello\n' >"$T/reordered.csv"
run "fk csv columns in any order, id kept" 0 "$T/reordered.csv" "$S" fk -
line_is 1 "id,x,y,z"; line_is 2 "12,$(cat "$T/pos")"
run "fk csv file operand" 0 $NUL "$S" fk "$T/reordered.csv"
line_is 2 "12,$(cat "$T/pos")"
run "fk csv --frames" 0 "$T/poses.csv" "$S" fk --frames
line_is 1 "id,frame,x,y,z"; out_lines $((3 * 8 + 1)); line_is 2 "1,0,0,0,0"; line_is 18 "3,0,0,0,0"
printf 'id,q1,q2,q3,q4,q5,q6\n1,0,0,0,0,0,0\n' >"$T/noq7.csv"
run "fk missing column" 65 "$T/noq7.csv" "$S" fk
err_has "swarmik: <stdin>:1: missing column 'q7'"; out_empty
printf 'q1,q2,q3,q4,q5,q6,q7,q8\n0,0,0,0,0,0,0,0\n' >"$T/q8.csv"
run "fk unknown column" 65 "$T/q8.csv" "$S" fk "$T/q8.csv"
err_has "$T/q8.csv:1: unknown column 'q8'"
printf 'q1,q2,q3,q4,q5,q6,q7\n45,0,45,0,45,0,0\n0,0,200,0,0,0,0\n0,0,0,0,0,0,0\n' >"$T/lim.csv"
run "fk row outside limits" 65 "$T/lim.csv" "$S" fk
err_has "swarmik: <stdin>:3: q3 = 200 is outside the joint's limits [-90, 120] degrees"
out_lines 3; line_is 2 "$(cat "$T/pos")"

# ---- sample --------------------------------------------------------------
run "sample" 0 $NUL "$S" sample -n 20 --seed 5
line_is 1 "id,x,y,z,q1,q2,q3,q4,q5,q6,q7"; out_lines 21; err_empty
cp "$T/out" "$T/s5"
ok_if "ids 1..20" "$(awk -F, 'NR > 1 && $1 != NR - 1 { bad = 1 } END { print bad ? "bad" : "ok" }' "$T/s5")"
awk -v robot="$ARM" -f "$HERE/dh.awk" -f "$FK_AWK" "$T/s5" >"$T/s5.ref"
ok_if "sample angles within limits" "$(awk -F, 'NR > 1 && $NF != 1 { bad++ } END { print bad ? bad " rows out" : "ok" }' "$T/s5.ref")"
ok_if "sample x,y,z are the FK of its angles" "$(awk -F, -v t="$TOL" 'NR > 1 {
    for (k = 2; k <= 4; k++) { d = $k - $(k + 10); if (d < 0) d = -d; if (d > t) bad++ } }
    END { print bad ? bad " coordinates off" : "ok" }' "$T/s5.ref")"
run "sample is seeded" 0 $NUL "$S" sample --count=20 -s 5
same "$T/out" "$T/s5" "two runs with one seed"
run "sample: another seed" 0 $NUL "$S" sample -n 20 --seed 6
ok_if "another seed, other rows" "$(cmp -s "$T/out" "$T/s5" && echo same || echo ok)"
run "sample: rows do not depend on -n" 0 $NUL "$S" sample -n 5 --seed 5
same "$T/out" "$(head -6 "$T/s5" >"$T/s5.head"; echo "$T/s5.head")" "sample -n 5 and the head of -n 20"
run "sample -n 0" 0 $NUL "$S" sample -n 0
out_lines 1
run "sample bad -n" 2 $NUL "$S" sample -n lots
err_has "-n 'lots'"
run "sample operand" 2 $NUL "$S" sample 12
err_has "no operands"
"$S" sample -n 20 --seed 5 | "$S" fk >"$T/sfk"
cut -d, -f1-4 "$T/s5" >"$T/s5.xyz"
current="sample | fk"; same "$T/sfk" "$T/s5.xyz" "sample | fk and sample's own x,y,z"

# ---- solve ---------------------------------------------------------------
HDR="id,solver,x,y,z,q1,q2,q3,q4,q5,q6,q7,error_m,iterations,best_iteration,evaluations"
head -6 "$T/s5" >"$T/t5"
run "solve" 0 "$T/t5" "$S" solve --iters 30
line_is 1 "$HDR,solution_time_s,compute_time_s,status"; out_lines 6; err_empty
# status: ok exactly when error_m <= the default --tol (1e-9 m; 1e-5 m in float)
if [ "$REAL" = float ]; then DTOL=1e-5; else DTOL=1e-9; fi
ok_if "19 columns, status by the default tolerance, times >= 0" "$(awk -F, -v tol=$DTOL 'NR > 1 && (NF != 19 || ($19 == "ok") != ($13 + 0 <= tol + 0) || ($19 != "ok" && $19 != "not_converged") || $17 < 0 || $18 < $17 || $14 != 30) { bad++ }
    END { print bad ? bad " bad rows" : "ok" }' "$T/out")"
ok_if "targets copied" "$(cut -d, -f1,3-5 "$T/out" | sed 1d | cmp -s - "$(sed 1d "$T/s5.xyz" | head -5 >"$T/x5"; echo "$T/x5")" && echo ok || echo differ)"
run "solve --no-times" 0 "$T/t5" "$S" solve --iters 30 --no-times
line_is 1 "$HDR,status"; cp "$T/out" "$T/solved"
# error_m is the distance between the target and the FK of the printed angles.
cut -d, -f1,3-12 "$T/solved" | awk -v robot="$ARM" -f "$HERE/dh.awk" -f "$FK_AWK" >"$T/solved.ref"
paste -d, "$T/solved.ref" "$T/solved" >"$T/both"
ok_if "error_m = |FK(q) - target|" "$(awk -F, -v t="$TOL" 'NR > 1 {
    dx = $12 - $2; dy = $13 - $3; dz = $14 - $4; e = sqrt(dx * dx + dy * dy + dz * dz);
    d = e - $28; if (d < 0) d = -d; if (d > 1e-6 + t) bad++; if ($15 != 1) lim++ }
    END { print bad ? bad " rows off" : (lim ? lim " rows outside limits" : "ok") }' "$T/both")"
run "solve is deterministic" 0 "$T/t5" "$S" solve --iters 30 --no-times
same "$T/out" "$T/solved" "two runs"
run "solve --seed changes the answer" 0 "$T/t5" "$S" solve --iters 30 --no-times --seed 2
ok_if "other seed" "$(cmp -s "$T/out" "$T/solved" && echo same || echo ok)"
# A row's answer does not depend on the rows around it (the seed comes from its id).
sed -n '1p;4p' "$T/t5" >"$T/row3"
run "one row alone" 0 "$T/row3" "$S" solve --iters 30 --no-times
line_is 2 "$(sed -n 4p "$T/solved")"
run "paper budget reaches the target" 0 "$T/t5" "$S" solve --no-times --iters 500
ok_if "error below 1 cm" "$(awk -F, 'NR > 1 && $13 > 0.01 { bad++ } END { print bad ? bad " rows" : "ok" }' "$T/out")"
printf 'x,y,z\n0.3,0.2,0.6\n0.1,-0.4,0.5\n' >"$T/noid.csv"
run "solve without id" 0 "$T/noid.csv" "$S" solve --iters 5 --no-times
ok_if "ids 1 and 2" "$( [ "$(cut -d, -f1 "$T/out" | sed 1d | tr '\n' ' ')" = "1 2 " ] && echo ok || echo bad)"
run "solve file operand" 0 $NUL "$S" solve --iters 5 --no-times "$T/noid.csv"
out_lines 3
for solver in pso gabc; do
    run "solve --solver $solver" 0 "$T/t5" "$S" solve --solver $solver --iters 10 --pop 20 --no-times
    ok_if "solver column" "$(awk -F, -v s=$solver 'NR > 1 && $2 != s { bad++ } END { print bad ? "bad" : "ok" }' "$T/out")"
done
run "pso evaluations" 0 "$T/row3" "$S" solve -a pso -p 12 -i 4 --no-times
ok_if "12 particles x (1 + 4 iterations)" "$( [ "$(sed -n 2p "$T/out" | cut -d, -f16)" = 60 ] && echo ok || echo bad)"
run "abc options" 0 "$T/row3" "$S" solve --pop 10 --iters 4 --limit 3 --selection roulette --no-times
out_lines 2
run "pso options" 0 "$T/row3" "$S" solve --solver pso --pso-variant inertia --c1 1.5 --c2 1.5 --w-start 0.8 --w-end 0.3 --vmax 0.2 --iters 4 --no-times
out_lines 2
run "pso constriction options" 0 "$T/row3" "$S" solve --solver=pso --pso-variant=constriction --chi 0.7 --iters 4 --no-times
out_lines 2
run "--limit with pso" 2 "$T/row3" "$S" solve --solver pso --limit 3
err_has "--limit does not apply to --solver pso"
run "--chi with abc" 2 "$T/row3" "$S" solve --chi 0.7
err_has "--chi does not apply to --solver abc"
run "unknown solver" 2 "$T/row3" "$S" solve --solver ga
err_has "--solver 'ga'"
run "bad selection" 2 "$T/row3" "$S" solve --selection best
err_has "--selection 'best'"
run "bad variant" 2 "$T/row3" "$S" solve --solver pso --pso-variant fast
err_has "--pso-variant 'fast'"
run "huge --pop" 2 "$T/row3" "$S" solve --pop 1000000000
err_has "SWARMIK_MAX_POP"
run "huge --iters" 2 "$T/row3" "$S" solve --iters 2000000000
err_has "SWARMIK_MAX_ITERATIONS"
run "--iters beyond a long" 2 "$T/row3" "$S" solve --iters 99999999999999999999999
err_has "--iters"
run "odd ABC colony" 2 "$T/row3" "$S" solve --pop 11
err_has "must be even"
run "negative tol" 2 "$T/row3" "$S" solve --tol -1
err_has "--tol"
run "nan tol" 2 "$T/row3" "$S" solve --tol nan
err_has "--tol"

# ---- status and tolerance ------------------------------------------------
run "--tol early stop" 0 "$T/row3" "$S" solve --tol 0.05 --stop-at-tol --iters 400 --no-times
ok_if "stopped early with status ok" "$(awk -F, 'NR == 2 { print ($14 < 400 && $13 <= 0.05 && $17 == "ok") ? "ok" : $14 " " $13 " " $17 }' "$T/out")"
run "--tol not reached" 0 "$T/row3" "$S" solve --tol 1e-12 --iters 3 --no-times
ok_if "not_converged" "$(awk -F, 'NR == 2 { print ($17 == "not_converged" && $14 == 3) ? "ok" : $17 }' "$T/out")"
# Reach of Table 1 from (0,0,0.5): 0 + 0.2 + 0.25 + 0.3 + 0.2 + 0.2 + sqrt(0.1^2+0.05^2) = 1.2618 m.
printf 'id,x,y,z\n1,1.27,0,0.5\n2,0,0,1.77\n3,0.5,0.5,0.5\n' >"$T/far.csv"
run "unreachable" 0 "$T/far.csv" "$S" solve --iters 10 --no-times --tol 1e-3
ok_if "unreachable flagged, others not" "$( [ "$(cut -d, -f17 "$T/out" | sed 1d | sed -n '1p;2p' | tr '\n' ' ')" = "unreachable unreachable " ] && [ "$(sed -n 4p "$T/out" | cut -d, -f17)" != unreachable ] && echo ok || echo bad)"
ok_if "unreachable still solved: error >= distance beyond reach" "$(awk -F, 'NR == 2 { print ($13 >= 1.27 - 1.2618034 - 1e-6) ? "ok" : $13 }' "$T/out")"

# ---- trace ---------------------------------------------------------------
head -3 "$T/t5" >"$T/t2"
run "--trace" 0 "$T/t2" "$S" solve --iters 12 --trace "$T/trace.csv"
line="$(head -1 "$T/trace.csv")"
ok_if "trace header" "$( [ "$line" = "id,solver,iteration,best_error_m,q1,q2,q3,q4,q5,q6,q7,elapsed_s" ] && echo ok || echo "$line")"
ok_if "trace rows: 2 x (12 + 1)" "$( [ "$(wc -l <"$T/trace.csv" | tr -d ' ')" -eq 27 ] && echo ok || echo bad)"
ok_if "trace from iteration 0, error never rises" "$(awk -F, 'NR > 1 { if ($1 != id) { id = $1; if ($3 != 0) bad++; prev = 1e300 }
    if ($4 > prev) bad++; prev = $4 } END { print bad ? bad " bad rows" : "ok" }' "$T/trace.csv")"
ok_if "last trace row is the answer" "$(awk -F, 'NR == FNR { if ($3 == 12 && $1 == 2) e = $4; next } FNR == 3 { print ($13 == e) ? "ok" : $13 " vs " e }' "$T/trace.csv" "$T/out")"
run "--trace --no-times" 0 "$T/t2" "$S" solve --iters 3 --trace "$T/trace2.csv" --no-times
ok_if "no elapsed_s" "$(head -1 "$T/trace2.csv" | grep -q elapsed && echo bad || echo ok)"
run "--trace unwritable" 2 "$T/t2" "$S" solve --trace "$T/no/such/dir/t.csv"
err_has "cannot open for writing"

# ---- progress ------------------------------------------------------------
run "no progress when stderr is a file" 0 "$T/t5" "$S" solve --iters 3
err_empty
run "--progress" 0 "$T/t5" "$S" solve --iters 3 --progress
err_has "5 rows"
run "--quiet" 0 "$T/t5" "$S" solve --iters 3 --progress --quiet
err_empty
if command -v script >/dev/null 2>&1 && script -qec true /dev/null >/dev/null 2>&1; then
    # util-linux script(1) gives the command a terminal: progress shows there by itself.
    run "progress on a terminal" 0 $NUL script -qec "'$S' solve --iters 3 '$T/t5' >/dev/null" /dev/null
    out_has "5 rows"; out_has "rows/s"; out_has "s left"
    run "--quiet on a terminal" 0 $NUL script -qec "'$S' solve --quiet --iters 3 '$T/t5' >/dev/null" /dev/null
    out_empty
else
    echo "cli tests: script(1) not found: the terminal progress check skipped"
fi

# ---- bad input -------------------------------------------------------------
run "empty input" 65 "$T/empty" "$S" solve
err_has "swarmik: <stdin>: empty input: no header line"; out_empty
run "empty file" 65 $NUL "$S" fk "$T/empty"
err_has "$T/empty: empty input"
printf 'id,x,y,z\n' >"$T/header.csv"
run "header only" 65 "$T/header.csv" "$S" solve --iters 3
err_has "<stdin>:1: no data rows after the header"; out_lines 1
printf 'id,x,z\n1,0.3,0.5\n' >"$T/nox.csv"
run "missing column" 65 "$T/nox.csv" "$S" solve
err_has "swarmik: <stdin>:1: missing column 'y'"; out_empty
printf 'id,x,y,z,x\n1,0.3,0.2,0.5,0\n' >"$T/twice.csv"
run "column twice" 65 "$T/twice.csv" "$S" solve
err_has "<stdin>:1: header: column 'x' appears twice"
printf 'id,x,,z\n1,0.3,0.2,0.5\n' >"$T/noname.csv"
run "column without a name" 65 "$T/noname.csv" "$S" solve
err_has "<stdin>:1: header: column 3 has no name"
printf 'id,x,y,z,comment\n1,0.3,0.2,0.6,first\n2,0.3,zero,0.6,bad\n3,0.3,0.2,nan,bad\n4,inf,0.2,0.6,bad\n5,0.1,-0.4,0.5,ok\n6,0.3,0.2\n7,0.3,0.2,0.6,x,extra\n8,,0.2,0.6,empty\n9,1e999,0,0,huge\n-1,0.3,0.2,0.6,neg id\n11,0.3,0.2,0.6,last\n' >"$T/bad.csv"
run "bad rows" 65 "$T/bad.csv" "$S" solve --iters 3 --no-times
err_has "swarmik: <stdin>:3: y: 'zero' is not a number"
err_has "swarmik: <stdin>:4: z: 'nan' is not a finite number"
err_has "swarmik: <stdin>:5: x: 'inf' is not a finite number"
err_has "swarmik: <stdin>:7: too few fields: 3, the header has 5"
err_has "swarmik: <stdin>:8: too many fields: 6, the header has 5"
err_has "swarmik: <stdin>:9: x: '' is empty"
err_has "swarmik: <stdin>:10: x: '1e999' is not a finite number"
err_has "swarmik: <stdin>:11: id '-1' is not a non-negative integer"
ok_if "good rows solved, bad rows absent" "$( [ "$(cut -d, -f1 "$T/out" | sed 1d | tr '\n' ' ')" = "1 5 11 " ] && echo ok || echo "$(cut -d, -f1 "$T/out" | tr '\n' ' ')")"
ok_if "no garbled rows" "$(awk -F, 'NF != 17 { bad++ } END { print bad ? bad : "ok" }' "$T/out")"
run "bad rows, named file" 65 $NUL "$S" solve --iters 3 --no-times "$T/bad.csv"
err_has "swarmik: $T/bad.csv:3: y: 'zero' is not a number"
run "--strict" 65 "$T/bad.csv" "$S" solve --iters 3 --no-times --strict
out_lines 2; err_has "<stdin>:3:"
ok_if "strict stops at the first" "$(grep -c 'swarmik:' "$T/err" | awk '{ print $1 == 1 ? "ok" : $1 " messages" }')"
# CRLF line ends read exactly like LF ones.
sed 's/$/\r/' "$T/t5" >"$T/t5.crlf"
run "CRLF" 0 "$T/t5.crlf" "$S" solve --iters 30 --no-times
same "$T/out" "$T/solved" "CRLF and LF results"
sed 's/$/\r/' "$T/poses.csv" >"$T/poses.crlf"
"$S" fk <"$T/poses.csv" >"$T/poses.out"
run "CRLF, the last column used" 0 "$T/poses.crlf" "$S" fk
same "$T/out" "$T/poses.out" "fk of CRLF and LF input"
# A line longer than the reader's buffer (4096 bytes) is reported and skipped whole.
{
    echo "id,x,y,z,pad"
    echo "1,0.3,0.2,0.6,short"
    printf '2,0.3,0.2,0.6,'; awk 'BEGIN { for (i = 0; i < 5000; i++) printf "7"; print "" }'
    echo "3,0.1,-0.4,0.5,short"
} >"$T/long.csv"
run "long line" 65 "$T/long.csv" "$S" solve --iters 3 --no-times
err_has "swarmik: <stdin>:3: line longer than 4096 bytes, skipped"
ok_if "rows around the long line solved, nothing from it" "$( [ "$(cut -d, -f1 "$T/out" | sed 1d | tr '\n' ' ')" = "1 3 " ] && echo ok || echo bad)"
# The buffer's edge: 4096 bytes are a line (with LF or CRLF), 4097 are too many.
pad() { awk -v n="$1" 'BEGIN { printf "1,0.3,0.2,0.6,"; for (i = 14; i < n; i++) printf "7" }'; }
{ echo "id,x,y,z,pad"; pad 4096; echo; } >"$T/edge.csv"
run "a line of 4096 bytes" 0 "$T/edge.csv" "$S" solve --iters 3 --no-times
out_lines 2; err_empty
{ echo "id,x,y,z,pad"; pad 4096; printf '\r\n'; } >"$T/edge_crlf.csv"
run "a line of 4096 bytes and CRLF" 0 "$T/edge_crlf.csv" "$S" solve --iters 3 --no-times
out_lines 2; err_empty
{ echo "id,x,y,z,pad"; pad 4097; echo; } >"$T/edge1.csv"
run "a line of 4097 bytes" 65 "$T/edge1.csv" "$S" solve --iters 3 --no-times
out_lines 1; err_has "<stdin>:2: line longer than 4096 bytes"
# The reader takes its input in blocks: lines of every length (1..5000 bytes,
# LF or CRLF) fall across the block edges at every offset.  awk writes the
# file and, apart, the ids that must come out and the lines that must be
# reported (longer than 4096 bytes, the CR not counted before its LF); every
# row has the same angles, so every answer is the same.  Read from a file
# and through a pipe (other block edges).
awk -v ids="$T/blocks.ids" -v long="$T/blocks.long" 'BEGIN { srand(7); line = 1
    print "id,q1,q2,q3,q4,q5,q6,q7,pad"
    for (id = 1; id <= 400; id++) {
        r = rand(); n = r < 0.1 ? 4096 : r < 0.15 ? 4097 : r < 0.2 ? 4095 : int(1 + rand() * 5000)
        row = id ",10,20,30,40,50,60,70,"; pad = n - length(row)
        if (pad < 0) pad = 0
        printf "%s", row; for (k = 0; k < pad; k++) printf "p"; printf (rand() < 0.5 ? "\r\n" : "\n")
        line++
        if (length(row) + pad > 4096) print line > long; else print id > ids
    } }' >"$T/blocks.csv"
"$S" fk 10 20 30 40 50 60 70 | sed -n 2p >"$T/blocks.pos"
for how in file pipe; do
    if [ $how = file ]; then
        run "lines across the read blocks ($how)" 65 $NUL "$S" fk "$T/blocks.csv"
        name=$T/blocks.csv
    else
        current="lines across the read blocks ($how)"
        cat "$T/blocks.csv" | "$S" fk >"$T/out" 2>"$T/err"
        rc=$?
        if [ "$rc" -eq 65 ]; then passed=$((passed + 1)); else fail "exit $rc, expected 65"; fi
        name="<stdin>"
    fi
    sed 1d "$T/out" | cut -d, -f1 >"$T/blocks.got"
    same "$T/blocks.got" "$T/blocks.ids" "ids of the rows that fit ($how)"
    ok_if "every answer the same ($how)" "$(sed 1d "$T/out" | cut -d, -f2- | sort -u |
        { read -r a; read -r b; [ -z "${b:-}" ] && [ "$a" = "$(cat "$T/blocks.pos")" ] && echo ok || echo "differ: $a"; })"
    awk -v f="$name" '{ print "swarmik: " f ":" $1 ": line longer than 4096 bytes, skipped" }' \
        "$T/blocks.long" >"$T/blocks.msg"
    same "$T/err" "$T/blocks.msg" "messages about the long lines ($how)"
done
# Input that comes in pieces (a row cut in two by a pause): read whole.
current="a row in two pieces"
{ printf 'q1,q2,q3,q4,q5,q6,q7\n10,20,'; sleep 0.3; printf '30,40,50,60,70\n'; } | "$S" fk >"$T/out" 2>"$T/err"
rc=$?
if [ "$rc" -eq 0 ]; then passed=$((passed + 1)); else fail "exit $rc, expected 0"; fi
line_is 2 "$(cat "$T/blocks.pos")"
printf 'id,x,y,z\n1,1e300,0,0\n2,0.3,0.2,0.6\n' >"$T/huge.csv"
run "a target beyond 1e15 m" 65 "$T/huge.csv" "$S" solve --iters 3 --no-times
err_has "<stdin>:2: x: '1e300'"; out_lines 2
# Comments and blank lines are skipped; quoted fields are read (RFC 4180).
printf '# targets\n"id","x",y,z,"note"\n\n1,0.3,"0.2",0.6,"a, ""quoted"" note"\n# done\n2, 0.1 ,-0.4,0.5,plain\n' >"$T/quoted.csv"
run "quotes, comments, blanks" 0 "$T/quoted.csv" "$S" solve --iters 3 --no-times
out_lines 3; err_empty; ok_if "quoted y" "$(near "$(sed -n 2p "$T/out" | cut -d, -f4)" 0.2)"
printf 'id,x,y,z\n1,0.3,"0.2,0.6\n2,0.1,-0.4,0.5\n' >"$T/unterminated.csv"
run "unterminated quote" 65 "$T/unterminated.csv" "$S" solve --iters 3 --no-times
err_has "<stdin>:2: unterminated quoted field"; out_lines 2
printf 'x,y,z\n0.3,0.2,0.6\n0.1,\0,0.5\n' >"$T/nul.csv"
run "NUL byte" 65 "$T/nul.csv" "$S" solve --iters 3 --no-times
err_has "<stdin>:3: line holds a NUL byte"; out_lines 2
# NUL bytes in two lines of one block, good lines between and after: each one found.
printf 'x,y,z\n0.3,0.2,0.6\n0.1,\0,0.5\n0.3,0.2,0.5\n\0\0,0.2,0.5\n0.3,0.1,0.6\n' >"$T/nul2.csv"
run "NUL bytes in two lines" 65 "$T/nul2.csv" "$S" solve --iters 3 --no-times
err_has "<stdin>:3: line holds a NUL byte"; err_has "<stdin>:5: line holds a NUL byte"; out_lines 4
# Blanks (spaces, tabs) around fields are dropped, plain or quoted: the same answers as
# the clean rows; a field of blanks only is empty; junk after a closing quote, or a
# trailing comma, is a bad row.
printf 'id,x,y,z\n1,0.3,0.2,0.6\n2,-0.1,0.4,0.5\n' >"$T/clean.csv"
printf 'id,x,y,z\n\t1 , 0.3\t,\t"0.2"  ,0.6 \n 2,"-0.1"\t,0.4,  0.5\t\t\n' >"$T/blanks.csv"
"$S" solve --iters 3 --no-times <"$T/clean.csv" >"$T/clean.out" 2>/dev/null
run "blanks and tabs around fields" 0 "$T/blanks.csv" "$S" solve --iters 3 --no-times
err_empty; same "$T/out" "$T/clean.out" "answers of the blank-padded and the clean rows"
printf 'id,x,y,z\n1, \t ,0.2,0.6\n2,"0.3" x,0.2,0.6\n3,0.3,0.2,0.6,\n4,0.3,0.2,0.6\n' >"$T/blankbad.csv"
run "blank field, junk after a quote, trailing comma" 65 "$T/blankbad.csv" "$S" solve --iters 3 --no-times
err_has "<stdin>:2: x: '' is empty"; err_has "<stdin>:3: unterminated quoted field"
err_has "<stdin>:4: too many fields: 5, the header has 4"; out_lines 2; out_has "4,"
# Ids: every digit read, leading zeros and blanks allowed, 2^64-1 the largest.
printf 'id,x,y,z\n18446744073709551615,0.3,0.2,0.6\n18446744073709551616,0.3,0.2,0.6\n000000000000000000000042 ,0.3,0.2,0.6\n99999999999999999999,0.3,0.2,0.6\n+5,0.3,0.2,0.6\n' >"$T/ids.csv"
run "ids at the ends of the range" 65 "$T/ids.csv" "$S" solve --iters 3 --no-times
err_has "<stdin>:3: id '18446744073709551616' is not a non-negative integer"
err_has "<stdin>:5: id '99999999999999999999' is not a non-negative integer"
err_has "<stdin>:6: id '+5' is not a non-negative integer"
ok_if "ids 2^64-1 and 42 solved" "$( [ "$(cut -d, -f1 "$T/out" | sed 1d | tr '\n' ' ')" = "18446744073709551615 42 " ] && echo ok || echo "$(cut -d, -f1 "$T/out" | tr '\n' ' ')")"

# ---- robot files -----------------------------------------------------------
run "robot" 0 $NUL "$S" robot
line_is 4 "0,-90,0.5,0,-180,180"; out_lines 10
"$S" robot --exact >"$T/builtin.exact"
run "data/paper_arm.csv is the built-in arm, to the bit" 0 $NUL "$S" robot --exact --robot "$ARM"
same "$T/out" "$T/builtin.exact" "robot --exact of the file and of the built-in"
run "robot output reads back" 0 $NUL sh -c "'$S' robot > '$T/arm2.csv' && '$S' robot --exact --robot '$T/arm2.csv'"
same "$T/out" "$T/builtin.exact" "robot's own output read back"
run "sample with the file" 0 $NUL "$S" sample -n 20 --seed 5 --robot "$ARM"
same "$T/out" "$T/s5" "sample with --robot data/paper_arm.csv and the built-in"
run "solve with the file" 0 "$T/t5" "$S" solve --iters 30 --no-times -r "$ARM"
same "$T/out" "$T/solved" "solve with --robot data/paper_arm.csv and the built-in"
printf '# a planar 2-link arm, no header\n1,0,0,0,-180,180\n1,0,0,0,-180,180\n' >"$T/planar.csv"
run "planar robot" 0 $NUL "$S" fk --robot "$T/planar.csv" 90 -90
line_is 1 "x,y,z"; ok_if "planar x" "$(near "$(sed -n 2p "$T/out" | cut -d, -f1)" 1)"; ok_if "planar y" "$(near "$(sed -n 2p "$T/out" | cut -d, -f2)" 1)"
printf 'x,y,z\n1,1,0\n3,0,0\n' >"$T/planar_t.csv"
run "planar solve" 0 "$T/planar_t.csv" "$S" solve --robot "$T/planar.csv" --iters 200 --no-times
line_is 1 "id,solver,x,y,z,q1,q2,error_m,iterations,best_iteration,evaluations,status"
ok_if "planar target reached" "$(sed -n 2p "$T/out" | awk -F, '{ print $8 < 1e-3 ? "ok" : $8 }')"
ok_if "planar 3,0,0 beyond reach 2" "$(sed -n 3p "$T/out" | awk -F, '{ print $12 == "unreachable" ? "ok" : $12 }')"
printf 'd,a,max,min,theta,alpha\n0,1,180,-180,0,0\n' >"$T/cols.csv"
run "robot header in any order" 0 $NUL "$S" robot --robot "$T/cols.csv"
line_is 4 "1,0,0,0,-180,180"
printf '# nothing but comments\n\n' >"$T/zero.csv"
run "robot with zero joints" 65 $NUL "$S" sample --robot "$T/zero.csv"
err_has "$T/zero.csv: robot file has no joints"; out_empty
printf 'a,alpha,d,theta,min,max\n' >"$T/zero2.csv"
run "robot header only" 65 $NUL "$S" fk --robot "$T/zero2.csv" 0
err_has "robot file has no joints"
awk 'BEGIN { print "a,alpha,d,theta,min,max"; for (i = 0; i < 17; i++) print "0.1,0,0,0,-90,90" }' >"$T/many.csv"
run "robot with too many joints" 65 $NUL "$S" solve --robot "$T/many.csv"
err_has "$T/many.csv:18: more than 16 joints (SWARMIK_MAX_JOINTS of this build)"; out_empty
printf 'a,alpha,d,theta,min,max\n0.1,0,0,0,90,-90\n' >"$T/minmax.csv"
run "robot min above max" 65 $NUL "$S" sample --robot "$T/minmax.csv"
err_has "$T/minmax.csv:2: joint 1: min 90 is above max -90"
printf 'a,alpha,d,theta,min,max\n0.1,0,0,0,-1e308,1e308\n' >"$T/wide.csv"
run "robot range overflows" 65 $NUL "$S" sample --robot "$T/wide.csv"
if [ "$REAL" = float ]; then # beyond float already: refused as a number
    err_has "$T/wide.csv:2: robot column 'min': '-1e308' is out of range for float"
else
    err_has "$T/wide.csv:2: joint 1: the range from min -1e+308 to max 1e+308 is too large"
fi
out_empty
printf 'a,alpha,d,theta,min,max\n0.1,0,zero,0,-90,90\n0.1,0,0,0,-90\n0.1,0,0,0,-90,inf\n' >"$T/badrobot.csv"
run "robot bad rows" 65 $NUL "$S" fk --robot "$T/badrobot.csv" 0 0 0
err_has "$T/badrobot.csv:2: robot column 'd': 'zero' is not a number"
err_has "$T/badrobot.csv:3: too few fields in a robot row: 5, expected 6"
err_has "$T/badrobot.csv:4: robot column 'max': 'inf' is not a finite number"
printf 'a,alpha,d,offset,min,max\n0.1,0,0,0,-90,90\n' >"$T/badhead.csv"
run "robot unknown column" 65 $NUL "$S" robot --robot "$T/badhead.csv"
err_has "unknown robot column 'offset'"
run "robot file missing" 66 $NUL "$S" robot --robot "$T/nonexistent.csv"
err_has "cannot open"

# ---- sharding --------------------------------------------------------------
# A sharded run equals one process: rows are solved with seeds from their ids.
"$S" sample -n 12 --seed 9 >"$T/t12"
"$S" solve --iters 20 --no-times <"$T/t12" >"$T/single"
{ head -1 "$T/t12"; sed -n '2,5p' "$T/t12"; } | "$S" solve --iters 20 --no-times >"$T/shard1"
{ head -1 "$T/t12"; sed -n '6,13p' "$T/t12"; } | "$S" solve --iters 20 --no-times | sed 1d >"$T/shard2"
cat "$T/shard1" "$T/shard2" >"$T/sharded"
current="hand-made shards"; same "$T/sharded" "$T/single" "two shards and one process"
if command -v parallel >/dev/null 2>&1; then
    parallel --will-cite --pipe --header : -N 5 -k "$S" solve --iters 20 --no-times <"$T/t12" |
        awk 'NR == 1 || !/^id,/' >"$T/parallel"
    current="GNU parallel shards"; same "$T/parallel" "$T/single" "parallel --pipe and one process"
else
    echo "cli tests: GNU parallel not installed: its sharding check skipped"
fi

# ---- the man page is in step with --help -----------------------------------
sed 's/\\//g' "$ROOT/swarmik.1" >"$T/man.txt"
for c in solve fk sample robot reach; do
    for opt in $("$S" $c --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u); do
        current="man page lists $c $opt"; : >"$T/err"
        if grep -qF -- "$opt" "$T/man.txt"; then passed=$((passed + 1)); else fail "not in swarmik.1"; fi
    done
done

# The version --version prints is the top entry of CHANGELOG.md.
current="--version is CHANGELOG.md's top version"; : >"$T/err"
top=$(sed -n 's/^## \([0-9][0-9.]*\) .*/\1/p' "$ROOT/CHANGELOG.md" | head -1)
if [ -n "$top" ] && "$S" --version | grep -q "^swarmik $top "; then passed=$((passed + 1)); else fail "CHANGELOG.md says '$top'"; fi

# ... and back: every option the man page names is one some --help lists, except
# GNU parallel's, which it names in its sharding advice.
{ "$S" --help; for c in solve fk sample robot reach; do "$S" $c --help; done; } |
    grep -o -- '--[a-z][a-z0-9-]*' | sort -u >"$T/help-opts"
sed 's/\\f[BIRP]//g; s/\\//g' "$ROOT/swarmik.1" | grep -o -- '--[a-z][a-z0-9-]*' | sort -u |
    grep -vx -e --pipe -e --header -e --group-by -e --block >"$T/man-opts"
for opt in $(cat "$T/man-opts"); do
    current="--help lists the man page's $opt"; : >"$T/err"
    if grep -qx -- "$opt" "$T/help-opts"; then passed=$((passed + 1)); else fail "in swarmik.1 but no --help lists it"; fi
done

echo "cli tests ($REAL): $passed passed, $failed failed"
[ "$failed" -eq 0 ]
