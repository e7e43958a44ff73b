#!/bin/sh
# tests/fcl/run.sh CXX LIB BUILD_INCLUDE OUT [SWARMIK] - the collision distances against FCL.
# Builds tests/fcl/check.cpp against the double library LIB and FCL (libfcl-dev),
# and runs it on 3000 seeded sphere-obstacle pairs; then tests/fcl/scene.cpp, keep-out
# answers of every solver on a scene of the paper's arm, each re-checked by FCL; with the
# double SWARMIK, builds tests/fcl/clearance.cpp and compares `fk --clearance` with FCL on
# 400 random joint vectors of the iiwa 14 (examples/keepout's spheres, in its cell and in a
# tighter one).
# Skipped, with the reason, where FCL or the C++ compiler is not installed.
set -u
CXX=${1:?usage: run.sh CXX LIB BUILD_INCLUDE OUT [SWARMIK]}
LIB=${2:?} INC=${3:?} OUT=${4:?} S=${5:-}
ROOT=$(pwd)
. "$ROOT/tests/lib.sh"
t_begin "fcl tests" fcl
if ! command -v "$CXX" >/dev/null 2>&1 || ! pkg-config --exists fcl 2>/dev/null; then
    echo "fcl tests: skipped: FCL (libfcl-dev) or $CXX is not installed: sh mk/deps.sh fcl"
    exit 0
fi
mkdir -p "$(dirname "$OUT")"
current="check.cpp builds against FCL and the library"
# shellcheck disable=SC2046 # pkg-config prints word lists
check "$current" "$CXX" -std=c++14 -O2 -Wall -Wextra -Werror -Iinclude -I"$INC" \
    $(pkg-config --cflags fcl) -o "$OUT" tests/fcl/check.cpp "$LIB" $(pkg-config --libs fcl)
current="sphere-obstacle distances agree with FCL's"
if [ -x "$OUT" ] && timeout 120 "$OUT" 3000 > "$T/out" 2> "$T/err"; then pass; else fail "check.cpp: $(tail -c 400 "$T/out")"; fi
head -c 400 "$T/out"
current="scene.cpp builds against FCL and the library"
# shellcheck disable=SC2046 # pkg-config prints word lists
check "$current" "$CXX" -std=c++14 -O2 -Wall -Wextra -Werror -Iinclude -I"$INC" \
    $(pkg-config --cflags fcl) -o "$OUT-scene" tests/fcl/scene.cpp "$LIB" $(pkg-config --libs fcl)
current="keep-out answers of every solver clear by FCL's distances"
if [ -x "$OUT-scene" ] && timeout 300 "$OUT-scene" 200 > "$T/out" 2> "$T/err"; then pass; else fail "scene.cpp: $(tail -c 600 "$T/out") $(tail -c 300 "$T/err")"; fi
head -c 1200 "$T/out"
if [ -n "$S" ]; then
    current="clearance.cpp builds against FCL"
    # shellcheck disable=SC2046 # pkg-config prints word lists
    check "$current" "$CXX" -std=c++14 -O2 -Wall -Wextra -Werror $(pkg-config --cflags fcl) \
        -o "$OUT-clearance" tests/fcl/clearance.cpp $(pkg-config --libs fcl)
    IIWA="-r data/robots/iiwa14.urdf --tip iiwa_link_ee"
    # the cell, and a tighter one (obstacles in the arm's way: many vectors in contact)
    cp examples/keepout/scene.csv "$T/cell.csv"
    { cat "$T/cell.csv"; echo "sphere,0.3,0.1,0.6,0.2"; echo "box,-0.2,-0.3,0.5,0.1,0.3,0.2,0.2,0.1,0.3,0.9273618495495704"; } >"$T/tight.csv"
    # shellcheck disable=SC2086 # option lists
    "$S" sample -n 200 --seed 11 $IIWA >"$T/q.csv" &&
        "$S" robot --spheres $IIWA --collision examples/keepout/iiwa14_spheres.csv >"$T/spheres.csv" || fail "sample, robot --spheres"
    for cell in cell tight; do
        current="fk --clearance agrees with FCL ($cell)"
        # shellcheck disable=SC2086
        if "$S" fk --frames --pose $IIWA --collision examples/keepout/iiwa14_spheres.csv --obstacles "$T/$cell.csv" \
                "$T/q.csv" >"$T/fk.csv" 2>"$T/err" &&
            timeout 300 "$OUT-clearance" "$T/spheres.csv" "$T/$cell.csv" "$T/fk.csv" >"$T/out" 2>"$T/err"; then
            pass
        else
            fail "$(tail -c 400 "$T/out")"
        fi
        cat "$T/out"
    done
fi
t_end
