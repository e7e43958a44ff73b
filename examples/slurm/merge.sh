#!/bin/sh
# merge.sh PART.csv... - the parts of `swarmik reach --part I/N` as one map:
# one header, every voxel row sorted by x, then y, then z (as one process writes them).
set -eu
[ $# -gt 0 ] || { echo "usage: merge.sh PART.csv..." >&2; exit 2; }
head -n 1 "$1"
for f in "$@"; do sed 1d "$f"; done | LC_ALL=C sort -t, -k1,1g -k2,2g -k3,3g
