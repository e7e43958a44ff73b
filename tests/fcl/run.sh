#!/bin/sh
# tests/fcl/run.sh CXX LIB BUILD_INCLUDE OUT - the collision distances against FCL.
# Builds tests/fcl/check.cpp against the double library LIB and FCL (libfcl-dev),
# and runs it on 3000 seeded sphere-obstacle pairs.  Skipped, with the reason,
# where FCL or the C++ compiler is not installed.
set -u
CXX=${1:?usage: run.sh CXX LIB BUILD_INCLUDE OUT}
LIB=${2:?} INC=${3:?} OUT=${4:?}
if ! command -v "$CXX" >/dev/null 2>&1 || ! pkg-config --exists fcl 2>/dev/null; then
    echo "fcl-test: skipped: FCL (libfcl-dev) or $CXX is not installed: sh mk/deps.sh fcl"
    exit 0
fi
mkdir -p "$(dirname "$OUT")"
# shellcheck disable=SC2046 # pkg-config prints word lists
"$CXX" -std=c++14 -O2 -Wall -Wextra -Werror -Iinclude -I"$INC" $(pkg-config --cflags fcl) \
    -o "$OUT" tests/fcl/check.cpp "$LIB" $(pkg-config --libs fcl) || exit 1
timeout 120 "$OUT" 3000
