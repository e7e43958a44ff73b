#!/bin/sh
# tests/cli/solutions.sh SWARMIK [REAL] - solve --solutions K, --distinct, --aliases.
#
# The UR5 (data/robots/ur5.urdf, base_link to tool0): its solution sets against the closed-form
# solution of the UR family written apart from the C code (tests/cli/urik.awk, on UR's DH table;
# the URDF's base_link is that base turned by 180 degrees about z).  Every answer must be one of
# the closed form's (within 1e-3 degrees, modulo 360), every closed-form answer must have a
# printed answer within --distinct of it (two closed-form answers nearer than that are one
# answer by the rule), and printed answers of one target must be --distinct apart.  The
# IRB 2400 (data/robots/irb2400.urdf) likewise against a spherical-wrist arm's closed form
# (tests/cli/irbik.awk, within its limits): every closed-form answer found.
set -u
S=${1:?usage: solutions.sh SWARMIK [double|float]}
REAL=${2:-double}
case $S in /*) ;; *) S=$(pwd)/$S ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
UR="-r $ROOT/data/robots/ur5.urdf --tip tool0"
T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-solutions.XXXXXX")
trap 'rm -rf "$T"' EXIT INT TERM
# MATCH: degrees between a printed answer and the closed form's (float prints 6-7 digits);
# CF: how near the closed form's FK must come to a target printed in this precision (m, rad)
if [ "$REAL" = float ]; then MATCH=0.05 CF=1e-3; else MATCH=1e-3 CF=1e-6; fi
passed=0 failed=0 current=""

fail() {
    failed=$((failed + 1))
    echo "FAIL: $current: $*" >&2
    if [ -s "$T/err" ]; then sed 's/^/    stderr: /' "$T/err" | head -3 >&2; fi
}
pass() { passed=$((passed + 1)); }
run() { # NAME WANT_RC CMD...
    current=$1 want=$2
    shift 2
    "$@" >"$T/out" 2>"$T/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then pass; else fail "exit $rc, expected $want"; fi
}
err_has() { if grep -qF -- "$1" "$T/err"; then pass; else fail "stderr lacks '$1'"; fi; }
check() { if [ "$2" = ok ]; then pass; else fail "$1: $2"; fi; }

# ---- bad input: usage errors, exit 2 ------------------------------------------------------
H="--solver hybrid"
for c in "--solutions 0|--solutions '0': expected a whole number from 1 to" \
         "--solutions 17|--solutions '17': expected a whole number from 1 to" \
         "--solutions x|--solutions 'x': expected" \
         "--solutions 4 --distinct 0|--distinct '0': expected a number of degrees > 0" \
         "--solutions 4 --distinct -1|--distinct '-1': expected" \
         "--solutions 4 --distinct nan|--distinct 'nan': expected" \
         "--distinct 5|--distinct needs --solutions K" \
         "--aliases|--aliases needs --solutions K"; do
    args=${c%%|*} reason=${c#*|}
    # shellcheck disable=SC2086
    run "solve $H $args" 2 "$S" solve $H $args </dev/null
    err_has "$reason"
done
run "--solutions with abc" 2 "$S" solve --solver abc --solutions 4 </dev/null
err_has "--solutions: distinct answers are exact ones"

# ---- the UR5 against its closed form --------------------------------------------------------
# shellcheck disable=SC2086 # UR is a word list on purpose
"$S" sample -n 30 --pose --seed 11 $UR >"$T/targets.csv" || fail "sample"
awk -v yaw=180 -v tol="$CF" -f "$HERE/urik.awk" "$T/targets.csv" >"$T/closed.csv"
# shellcheck disable=SC2086
run "ur5 --solutions 16" 0 "$S" solve $H $UR --no-times --solutions 16 "$T/targets.csv"
cp "$T/out" "$T/sets"
current="header"
if head -1 "$T/sets" | grep -q '^id,solution,solver,x,y,z,qx'; then pass; else fail "$(head -1 "$T/sets")"; fi
# compare CLOSED SETS DISTINCT MODULO: "ok T E" (targets, closed-form answers), else the first fault
compare() {
    awk -F, -v match_deg="$MATCH" -v dist="$3" -v modulo="$4" '
        function ad(a) { if (modulo) { a = a % 360; if (a > 180) a -= 360; if (a < -180) a += 360 } return a < 0 ? -a : a }
        function far(i, j, m, d, k) { m = 0; for (k = 1; k <= 6; k++) { d = ad(i[k] - j[k]); if (d > m) m = d } return m }
        function bad(m) { if (!msg) msg = m }
        FNR == 1 { f++; for (i = 1; i <= NF; i++) c[f, $i] = i; next }
        f == 1 { id = $1; n = ++ne[id]; for (k = 1; k <= 6; k++) E[id, n, k] = $(c[1, "q" k]); next }
        f == 2 { id = $(c[2, "id"]); n = ++ns[id]; ids[id] = 1
                 if ($(c[2, "solution"]) != n) bad("target " id ": solution " $(c[2, "solution"]) " in place " n)
                 if ($(c[2, "status"]) != "ok") bad("target " id " solution " n ": " $(c[2, "status"]))
                 for (k = 1; k <= 6; k++) F[id, n, k] = $(c[2, "q" k]) }
        END {
            for (id in ids) { t++
                for (b = 1; b <= ns[id]; b++) { best = 1e9
                    for (k = 1; k <= 6; k++) x[k] = F[id, b, k]
                    for (a = 1; a <= ne[id]; a++) { for (k = 1; k <= 6; k++) y[k] = E[id, a, k]; d = far(x, y); if (!modulo) { m = 0
                            for (k = 1; k <= 6; k++) { d2 = x[k] - y[k]; d2 = d2 % 360; if (d2 > 180) d2 -= 360; if (d2 < -180) d2 += 360; d2 = d2 < 0 ? -d2 : d2; if (d2 > m) m = d2 } d = m }
                        if (d < best) best = d }
                    if (best > match_deg) bad("target " id " solution " b ": no closed-form answer within " match_deg " deg (" best ")")
                    for (a = 1; a < b; a++) { for (k = 1; k <= 6; k++) y[k] = F[id, a, k]; if (far(x, y) < dist) bad("target " id ": solutions " a " and " b " closer than " dist " deg") } }
                for (a = 1; a <= ne[id]; a++) { hit = 0; ec++
                    for (k = 1; k <= 6; k++) y[k] = E[id, a, k]
                    for (b = 1; b <= ns[id]; b++) { for (k = 1; k <= 6; k++) x[k] = F[id, b, k]; m = 0
                        for (k = 1; k <= 6; k++) { d2 = x[k] - y[k]; d2 = d2 % 360; if (d2 > 180) d2 -= 360; if (d2 < -180) d2 += 360; d2 = d2 < 0 ? -d2 : d2; if (d2 > m) m = d2 }
                        if (m < dist) hit = 1 }
                    if (!hit) missing++ } }
            if (msg) print msg; else printf "ok %d %d %d\n", t, ec, missing + 0 }' "$1" "$2"
}
r=$(compare "$T/closed.csv" "$T/sets" 10 1)
current="ur5: every answer one of the closed form's, 10 degrees apart"
case $r in ok*) pass ;; *) fail "$r" ;; esac
# every closed-form answer found on nearly every target: at most 2 % missing
check "ur5: the closed form's answers found" "$(echo "$r" | awk '$1 == "ok" && $2 == 30 && $3 > 150 && $4 <= $3 * 0.02 { print "ok"; next } { print }')"
# ---- the IRB 2400 (a spherical wrist, limits that leave 2 or 4 branches) against its closed
# form (tests/cli/irbik.awk, within the limits): every answer one of its, every one of its found
IRB="-r $ROOT/data/robots/irb2400.urdf --tip tool0"
# shellcheck disable=SC2086 # IRB is a word list on purpose
"$S" sample -n 30 --pose --seed 12 $IRB >"$T/irbt.csv" || fail "sample"
awk -v tol="$CF" -f "$HERE/irbik.awk" "$T/irbt.csv" >"$T/irbclosed.csv"
# shellcheck disable=SC2086
run "irb2400 --solutions 16" 0 "$S" solve $H $IRB --no-times --solutions 16 "$T/irbt.csv"
r=$(compare "$T/irbclosed.csv" "$T/out" 10 1)
current="irb2400: every answer one of the closed form's, 10 degrees apart"
case $r in ok*) pass ;; *) fail "$r" ;; esac
check "irb2400: every closed-form answer found" "$(echo "$r" | awk '$1 == "ok" && $2 == 30 && $3 >= 60 && $4 == 0 { print "ok"; next } { print }')"
# every row's dq_deg is its change from the row's start (--init), whichever branch it is
IINIT=$(sed -n 2p "$T/irbt.csv" | cut -d, -f9-)
# shellcheck disable=SC2086
run "irb2400 --init" 0 "$S" solve $H $IRB --no-times --solutions 16 --init "$IINIT" "$T/irbt.csv"
check "dq_deg: the change from --init" "$(awk -F, -v init="$IINIT" 'BEGIN { split(init, q0, ",") }
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { m = 0; for (k = 1; k <= 6; k++) { d = $(c["q" k]) - q0[k]; d = d < 0 ? -d : d; if (d > m) m = d }
      d = m - $(c["dq_deg"]); if (d > 1e-3 || d < -1e-3) msg = "row " NR ": dq_deg " $(c["dq_deg"]) ", change " m }
    END { print msg ? msg : (NR > 60 ? "ok" : NR " rows") }' "$T/out")"
# --solutions 1: the single solve's answer
# shellcheck disable=SC2086
"$S" solve $H $UR --no-times --solutions 1 "$T/targets.csv" | cut -d, -f1,3- >"$T/one" 2>"$T/err"
# shellcheck disable=SC2086
"$S" solve $H $UR --no-times "$T/targets.csv" >"$T/plain" 2>>"$T/err"
current="--solutions 1 is the single solve (byte for byte, the solution column aside)"
if cmp -s "$T/one" "$T/plain"; then pass; else fail "differs"; fi
# --distinct 90: fewer answers, 90 degrees apart, each still the closed form's
# shellcheck disable=SC2086
run "ur5 --distinct 90" 0 "$S" solve $H $UR --no-times --solutions 16 --distinct 90 "$T/targets.csv"
r=$(compare "$T/closed.csv" "$T/out" 90 1)
current="--distinct 90: answers 90 degrees apart"
case $r in ok*) pass ;; *) fail "$r" ;; esac
check "--distinct 90: fewer rows" "$( [ "$(wc -l <"$T/out")" -lt "$(wc -l <"$T/sets")" ] && echo ok || echo "as many rows")"
# --aliases: the UR5's joints span +-360 degrees, so whole turns apart are answers too (16 of
# them per target at least), each still the closed form's modulo 360 and within the limits
head -6 "$T/targets.csv" >"$T/few.csv"
awk -v yaw=180 -v tol="$CF" -f "$HERE/urik.awk" "$T/few.csv" >"$T/fewclosed.csv"
# shellcheck disable=SC2086
run "ur5 --aliases" 0 "$S" solve $H $UR --no-times --solutions 16 --aliases "$T/few.csv"
r=$(compare "$T/fewclosed.csv" "$T/out" 10 0)
current="--aliases: closed-form answers modulo 360, 10 degrees apart without the modulo"
case $r in ok*) pass ;; *) fail "$r" ;; esac
check "--aliases: 16 answers per target, within +-360" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { n[$1]++; for (k = 1; k <= 6; k++) { v = $(c["q" k]); if (v > 360 + 1e-6 || v < -360 - 1e-6) msg = "row " NR ": q" k " " v } }
    END { for (id in n) if (n[id] != 16) msg = "target " id ": " n[id]; print msg ? msg : "ok" }' "$T/out")"
# nearest first with a start: dq_deg does not decrease within a target
INIT=$(sed -n 2p "$T/targets.csv" | cut -d, -f9-)
# shellcheck disable=SC2086
run "ur5 --init: nearest first" 0 "$S" solve $H $UR --no-times --solutions 16 --init "$INIT" "$T/few.csv"
check "nearest first (dq_deg)" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $1 == id && $(c["dq_deg"]) + 0 < last { msg = "target " id " row " NR } { id = $1; last = $(c["dq_deg"]) + 0 }
    END { print msg ? msg : "ok" }' "$T/out")"
# the first target starts at its own generating angles: its first answer is that one (dq_deg 0)
check "the start itself first" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    NR == 2 { print ($(c["dq_deg"]) + 0 < 1e-6 ? "ok" : "dq_deg " $(c["dq_deg"])) }' "$T/out")"
# deterministic, and shards of rows give the rows of one process
# shellcheck disable=SC2086
{ head -16 "$T/targets.csv" | "$S" solve $H $UR --no-times --solutions 16; sed 1,16d "$T/targets.csv" |
    { echo "id,x,y,z,qx,qy,qz,qw,q1,q2,q3,q4,q5,q6"; cat; } | "$S" solve $H $UR --no-times --solutions 16 | sed 1d; } >"$T/shards" 2>"$T/err"
current="shards = one process"
if cmp -s "$T/shards" "$T/sets"; then pass; else fail "answers differ"; fi

# best first by the preference: center from the middle of the limits (the smallest
# preference_value first), manipulability the largest first
head -9 "$T/targets.csv" >"$T/few.csv"
for p in center manipulability; do
    # shellcheck disable=SC2086
    run "ur5 --solutions 16 --prefer $p" 0 "$S" solve $H $UR --no-times --solutions 16 --prefer $p --print-preference "$T/few.csv"
    check "$p: the best first (preference_value)" "$(awk -F, -v p=$p 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { v = $(c["preference_value"]) + 0; n++
          if ($1 == id && (p == "center" ? v < last : v > last)) msg = "target " id " row " NR
          id = $1; last = v }
        END { print msg ? msg : (n > 16 ? "ok" : n " rows") }' "$T/out")"
done

# ---- a redundant arm: the answers spread over the self-motion --------------------------------
# The iiwa 14 (a spherical shoulder, an elbow, a spherical wrist): each pose's family of answers
# enumerated apart (tests/cli/srs.awk: joint 3 on a 0.5-degree grid, the other six in closed form
# from the URDF read there, each answer checked by that file's FK), against --solutions 8:
# every answer exact by the FK written apart and on the family, 10 degrees apart, and the
# covering radius (the largest distance from a family sample to its nearest answer) within
# Gonzalez's bound for farthest-point sampling, at most twice the least any 8 answers achieve
# (so at most twice the radius of farthest-point sampling on the enumeration itself, and 4
# times its lower bound: tests/cli/spread.awk; 1 degree allowed for the grid), and, since with
# the modulo no radius exceeds 180 degrees and that bound can hold for any 8 answers, within
# 10 degrees of farthest-point sampling on the enumeration (answers from seeds alone, without
# the spread, are 40 to 80 degrees worse on these targets).
IIWA="-r $ROOT/data/robots/iiwa14.urdf --tip iiwa_link_ee"
first_or_ok() { r=$(head -1); echo "${r:-ok}"; } # the first fault, or ok
if [ "$REAL" = float ]; then FKTOL=1e-4; else FKTOL=1e-8; fi
# shellcheck disable=SC2086
"$S" sample -n 4 --pose --seed 21 $IIWA | cut -d, -f1-8 >"$T/ip.csv" || fail "sample iiwa"
awk -v urdf="$ROOT/data/robots/iiwa14.urdf" -v tip=iiwa_link_ee -v mode=family -v grid=0.5 \
    -f "$HERE/srs.awk" "$T/ip.csv" >"$T/family.csv"
check "iiwa: the enumeration's answers exact, every target's family found" "$(awk -F, '/^bad/ { print; exit }
    NR > 1 { n[$1]++ } END { if (length(n) != 4) print length(n) " targets"; for (id in n) if (n[id] < 100) print "target " id ": " n[id] }' "$T/family.csv" | first_or_ok)"
# shellcheck disable=SC2086
run "iiwa --solutions 8" 0 "$S" solve $H $IIWA --no-times --solutions 8 "$T/ip.csv"
cp "$T/out" "$T/isets"
check "iiwa: 8 answers a target, each ok, exact by the FK written apart, within the limits" "$(
    awk -v urdf="$ROOT/data/robots/iiwa14.urdf" -v tip=iiwa_link_ee -v mode=check -f "$HERE/srs.awk" "$T/isets" |
    awk -F, -v tol="$FKTOL" 'NR > 1 { n[$1]++; if ($2 > tol || $3 > tol || $4 != 1) { print "target " $1 ": " $0; exit } }
        END { for (id in n) if (n[id] != 8) { print "target " id ": " n[id] " answers"; exit } }' | first_or_ok)"
check "iiwa: every answer ok" "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $(c["status"]) != "ok" { print "row " NR ": " $(c["status"]); exit }' "$T/isets" | first_or_ok)"
awk -F, -v n=7 -f "$HERE/spread.awk" "$T/family.csv" "$T/isets" >"$T/spread.csv"
check "iiwa: answers on the family, 10 degrees apart, covering as farthest-point sampling does" "$(awk -F, '
    NR > 1 { t++
             if ($2 != 8 || $3 < 10 || $4 > 1 || $5 > 2 * $6 + 1 || $5 > 4 * $7 + 1 || $5 > $6 + 10) { print "target " $0; exit } }
    END { if (t != 4) print t " targets" }' "$T/spread.csv" | first_or_ok)"
# --solutions 1 on a redundant arm: the single solve, as on the UR5
# shellcheck disable=SC2086
"$S" solve $H $IIWA --no-times --solutions 1 "$T/ip.csv" | cut -d, -f1,3- >"$T/one" 2>"$T/err"
# shellcheck disable=SC2086
"$S" solve $H $IIWA --no-times "$T/ip.csv" >"$T/plain" 2>>"$T/err"
current="iiwa: --solutions 1 is the single solve"
if cmp -s "$T/one" "$T/plain"; then pass; else fail "differs"; fi
# the first answer is the single solve's (the best by the preference: here the request's own)
check "iiwa: the first answer is the single solve's" "$(awk -F, 'NR == FNR { if (FNR > 1) one[$1] = $0; next }
    FNR > 1 && !seen[$1]++ { r = $0; sub(/^[^,]*,[^,]*,/, "", r); o = one[$1]; sub(/^[^,]*,/, "", o); if (r != o) { print "target " $1; exit } }' \
    "$T/plain" "$T/isets" | first_or_ok)"

echo "solutions tests ($REAL): $passed passed, $failed failed"
[ "$failed" -eq 0 ]
