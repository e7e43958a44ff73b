#!/bin/sh
# tests/cli/refine.sh SWARMIK [REAL] - `solve --solver hybrid` and `solve --refine`.
#
# Reachable targets from `swarmik sample`; each answer's angles are run
# through tests/cli/fk.awk (forward kinematics written apart from the C code)
# and must land on the target, within the joint limits.  The printed angles
# read back exactly, so the check is 2e-9 m in double (the library's own
# error_m column must be <= 1e-9) and 1e-4 m in float.
set -u
S=${1:?usage: refine.sh SWARMIK [double|float]}
REAL=${2:-double}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
ARM=$ROOT/data/paper_arm.csv
. "$ROOT/tests/lib.sh"
t_begin "refine-cli ($REAL)" refine
if [ "$REAL" = float ]; then TOL=2e-5 POS=1e-4; else TOL=1e-9 POS=2e-9; fi

# answers FILE SOLVER: every row ok, error_m <= TOL, FK of the angles on target, within limits.
answers() {
    awk -v robot="$ARM" -f "$HERE/dh.awk" -f "$HERE/fk.awk" "$1" >"$T/ref" || { ok_if "$2 fk.awk" "awk failed"; return; }
    ok_if "$2 rows" "$(awk -F, -v s="$2" -v tol="$TOL" -v pos="$POS" '
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        function bad(m) { if (!msg) msg = "row " n ": " m }
        { n++
          if ($(c["solver"]) != s) bad("solver " $(c["solver"]))
          if ($(c["status"]) != "ok") bad("status " $(c["status"]))
          if ($(c["error_m"]) + 0 > tol + 0) bad("error_m " $(c["error_m"]))
          dx = $(c["fx"]) - $(c["x"]); dy = $(c["fy"]) - $(c["y"]); dz = $(c["fz"]) - $(c["z"])
          if (sqrt(dx * dx + dy * dy + dz * dz) > pos + 0) bad("FK of the angles is off target")
          if ($(c["inlim"]) != 1) bad("outside the limits") }
        END { print msg ? msg : (n ? "ok" : "no rows") }' "$T/ref")"
    ok_if "$2 row count" "$( [ "$(($(wc -l <"$1") - 1))" -eq 25 ] && echo ok || echo "$(wc -l <"$1") lines")"
}

"$S" sample -n 25 --seed 3 >"$T/targets" || ok_if "sample" "exit $?"
cut -d, -f1-4 "$T/targets" >"$T/xyz"

"$S" solve --solver hybrid --no-times "$T/xyz" >"$T/hybrid" 2>"$T/err"
ok_if "hybrid exit" "$( [ $? -eq 0 ] && echo ok || echo "exit status; $(head -2 "$T/err")")"
answers "$T/hybrid" hybrid

"$S" solve --solver hybrid --no-times "$T/xyz" >"$T/hybrid2" 2>/dev/null
ok_if "hybrid same seed same bytes" "$(cmp -s "$T/hybrid" "$T/hybrid2" && echo ok || echo differ)"
"$S" solve --solver hybrid --no-times --seed 9 --pop 20 --iters 50 "$T/xyz" >"$T/hybrid3" 2>/dev/null
answers "$T/hybrid3" hybrid

# status follows each solver's own tolerance.  The hybrid stops at 1e-9 m (1e-5 m in float) even
# without --tol; one attempt (--iters 1) leaves some of these targets above it (1 of 25 with seed 2
# in both precisions), and those rows, and only those, must say not_converged after their one attempt.
# ABC is judged by the same default tolerance: one cycle leaves every row above it, so all say
# not_converged; --tol 0 asks for no criterion, and then every row says ok.
if [ "$REAL" = float ]; then HTOL=9.99999974737875e-06; else HTOL=1e-9; fi
"$S" solve --solver hybrid --iters 1 --seed 2 --no-times "$T/xyz" >"$T/hybrid1" 2>"$T/err"
ok_if "hybrid --iters 1 exit" "$( [ $? -eq 0 ] && echo ok || echo "exit status; $(head -2 "$T/err")")"
ok_if "hybrid --iters 1 status by its tolerance" "$(awk -F, -v tol="$HTOL" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { n++; e = $(c["error_m"]) + 0; st = $(c["status"])
      if (e > tol + 0 && (st != "not_converged" || $(c["iterations"]) != 1)) bad = "row " n ": " e " " st
      if (e <= tol + 0 && st != "ok") bad = "row " n ": " e " " st
      if (st == "ok") ok++; else if (st == "not_converged") nc++ }
    END { print bad ? bad : (n == 25 && ok > 0 && nc > 0 ? "ok" : "n=" n " ok=" ok " not_converged=" nc) }' \
    "$T/hybrid1")"
"$S" solve --solver abc --iters 1 --pop 4 --no-times "$T/xyz" >"$T/abc1" 2>/dev/null
ok_if "abc: not_converged above the default --tol" "$(awk -F, -v tol="$HTOL" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { n++; e = $(c["error_m"]) + 0; st = $(c["status"])
      if ((e > tol + 0 && st != "not_converged") || (e <= tol + 0 && st != "ok")) bad = "row " n " " e " " st
      if (e > 1e-3) far++ }
    END { print bad ? bad : (n == 25 && far > 0 ? "ok" : "n=" n " far=" far) }' "$T/abc1")"
"$S" solve --solver abc --iters 1 --pop 4 --tol 0 --no-times "$T/xyz" >"$T/abc0" 2>/dev/null
ok_if "abc --tol 0: no criterion, always ok" "$(awk -F, '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { n++; if ($(c["status"]) != "ok") bad = "row " n " " $(c["status"]) }
    END { print bad ? bad : (n == 25 ? "ok" : "n=" n) }' "$T/abc0")"

"$S" solve --solver abc --iters 30 --refine --no-times "$T/xyz" >"$T/refined" 2>"$T/err"
ok_if "refine exit" "$( [ $? -eq 0 ] && echo ok || echo "exit status; $(head -2 "$T/err")")"
answers "$T/refined" abc+refine

# --refine never makes an answer worse, and keeps it within the limits (a local method:
# from a poor swarm answer it need not reach the target; the hybrid restarts for that).
"$S" solve --solver pso --pop 20 --iters 10 --no-times "$T/xyz" >"$T/raw" 2>/dev/null
"$S" solve --solver pso --pop 20 --iters 10 --refine --no-times "$T/xyz" >"$T/refined" 2>/dev/null
awk -v robot="$ARM" -f "$HERE/dh.awk" -f "$HERE/fk.awk" "$T/refined" >"$T/ref"
ok_if "pso+refine no worse, within limits" "$(awk -F, '
    FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    FILENAME == ARGV[1] { raw[$1] = $(c["error_m"]); next }
    { n++; if ($(c["error_m"]) + 0 > raw[$1] + 0) bad = "row " n " worse"
      if ($(c["inlim"]) != 1) bad = "row " n " outside the limits"
      if ($(c["error_m"]) + 0 < raw[$1] / 1000) better++ }
    END { print bad ? bad : (n == 25 && better > 0 ? "ok" : "n=" n " better=" better) }' "$T/raw" "$T/ref")"

"$S" solve --solver hybrid --limit 3 "$T/xyz" >/dev/null 2>"$T/err"
ok_if "hybrid --limit refused" "$( [ $? -eq 2 ] && grep -q 'limit' "$T/err" && echo ok || echo "$(cat "$T/err")")"
"$S" solve --solver hybrid --pop 5 "$T/xyz" >/dev/null 2>"$T/err"
ok_if "hybrid odd --pop refused" "$( [ $? -eq 2 ] && grep -q 'even' "$T/err" && echo ok || echo "$(cat "$T/err")")"
# --budget N: a row's FK passes; a target out of reach spends them all, then the attempt
# under way finishes (a position attempt: at most 3 + 3 + 1 swarm evaluations and 60 + 2 LM
# passes); 0: no budget, --iters attempts alone.
printf 'id,x,y,z\n1,3,0,0\n' >"$T/far"
"$S" solve --solver hybrid --budget 100 --no-times "$T/far" >"$T/b100" 2>"$T/err"
ok_if "hybrid --budget 100" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { e = $(c["evaluations"]); st = $(c["status"]) }
    END { print (e >= 100 && e <= 169 && st != "ok") ? "ok" : "evaluations " e " status " st }' "$T/b100")"
"$S" solve --solver hybrid --budget 0 --iters 3 --no-times "$T/far" >"$T/b0" 2>"$T/err"
ok_if "hybrid --budget 0: --iters attempts" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { a = $(c["iterations"]); e = $(c["evaluations"]) }
    END { print (a == 3 && e < 3 * 69) ? "ok" : "attempts " a " evaluations " e }' "$T/b0")"
"$S" solve --solver hybrid --budget -1 "$T/far" >/dev/null 2>"$T/err"
ok_if "hybrid --budget -1 refused" "$( [ $? -eq 2 ] && grep -q 'budget' "$T/err" && echo ok || echo "$(cat "$T/err")")"
"$S" solve --solver abc --budget 100 "$T/far" >/dev/null 2>"$T/err"
ok_if "abc --budget refused" "$( [ $? -eq 2 ] && grep -q 'budget' "$T/err" && echo ok || echo "$(cat "$T/err")")"
"$S" solve --help >"$T/help" 2>&1
ok_if "help lists hybrid and --refine" "$(grep -q hybrid "$T/help" && grep -q -- --refine "$T/help" && echo ok || echo missing)"

t_end
