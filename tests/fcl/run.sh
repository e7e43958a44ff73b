#!/bin/sh
# tests/fcl/run.sh CXX LIB BUILD_INCLUDE OUT - the collision distances against FCL.
# Builds tests/fcl/check.cpp against the double library LIB and FCL (libfcl-dev),
# and runs it on 3000 seeded sphere-obstacle pairs; then tests/fcl/scene.cpp, keep-out
# answers of every solver on a scene of the paper's arm, each re-checked by FCL.
# Skipped, with the reason, where FCL or the C++ compiler is not installed.
set -u
CXX=${1:?usage: run.sh CXX LIB BUILD_INCLUDE OUT}
LIB=${2:?} INC=${3:?} OUT=${4:?}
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
t_end
