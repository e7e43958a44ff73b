#!/bin/sh
# tests/abi/nm.sh NM LIB REAL TAG - every symbol LIB exports carries the
# configuration tag of its build (swarmik/abi.h), so that headers of another
# configuration cannot link with it.  TAG is what SWARMIK_ABI(x) appends for
# this build (the Makefile asks the preprocessor); its precision letter must
# be REAL's.  A function added without its abi.h line is named here, with the
# line to add.  (In make test, both precisions.)
set -u
NM=${1:?usage: nm.sh NM LIB REAL TAG} LIB=${2:?} REAL=${3:?} TAG=${4:-}
case $REAL in double) r=d ;; float) r=f ;; *) echo "abi: REAL '$REAL'?" >&2; exit 2 ;; esac
if ! printf '%s\n' "$TAG" | grep -Eq "^__${r}_j[0-9]+_d[0-9]+_p[0-9]+_i[01]\$"; then
    echo "abi ($REAL): FAIL: SWARMIK_ABI gives the tag '$TAG', not __${r}_jN_dN_pN_iN" >&2
    exit 1
fi
syms=$($NM -g --defined-only "$LIB" | awk 'NF >= 3 && $NF ~ /^swarmik_/ { print $NF }' | sort -u) ||
    { echo "abi ($REAL): FAIL: $NM $LIB" >&2; exit 1; }
total=$(printf '%s\n' "$syms" | grep -c .)
bad=$(printf '%s\n' "$syms" | grep . | grep -v -- "$TAG\$")
if [ "$total" -lt 10 ]; then
    echo "abi ($REAL): FAIL: only $total swarmik_ symbols in $LIB" >&2
    exit 1
fi
if [ -n "$bad" ]; then
    echo "abi ($REAL): FAIL: $LIB exports swarmik_ symbols without the tag $TAG;" >&2
    echo "add to include/swarmik/abi.h (alphabetical):" >&2
    printf '%s\n' "$bad" | sed -E 's/__[df]_j[0-9]+_d[0-9]+_p[0-9]+_i[01]$//' |
        awk '{ printf "#define %s SWARMIK_ABI(%s)\n", $1, $1 }' >&2
    exit 1
fi
echo "abi ($REAL): all $total exported swarmik_ symbols end in $TAG"
