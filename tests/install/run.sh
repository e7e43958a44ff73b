#!/bin/sh
# tests/install/run.sh ROOT PREFIX CC - installed headers know their build.
#
# ROOT/float and ROOT/double are DESTDIRs that `make install PREFIX=PREFIX`
# filled with REAL=float and REAL=double (mk/test.mk's install-test does).
#   pkg-config  swarmik.pc, found through PKG_CONFIG_PATH, gives the flags
#   float       a program built against the float install with no -D flag
#               computes in float: sizeof(swarmik_real) 4, deg2rad(180) is pi
#               rounded to float (3.14159274, not double's 3.14159265)
#   mismatch    compiled against the double headers it does not link with the
#               float library (undefined tagged symbol), but does with double
#   -D          a -D that contradicts the installed build_config.h is a
#               compile #error; one that agrees is accepted
set -u
R=${1:?usage: run.sh ROOT PREFIX CC} P=${2:?} CC=${3:?}
case $R in /*) ;; *) R=$(pwd)/$R ;; esac
. "$(cd "$(dirname "$0")/.." && pwd)/lib.sh"
t_begin "install-test" install
rm -rf "$T"
T=$R/scratch
mkdir -p "$T"
SRC=$(dirname "$0")/prog.c

# pc REAL: the flags pkg-config gives for that install (sysroot = its DESTDIR)
pc() {
    PKG_CONFIG_PATH=$R/$1$P/lib/pkgconfig PKG_CONFIG_SYSROOT_DIR=$R/$1 \
        pkg-config --cflags --libs swarmik
}
for real in float double; do
    want="-I$R/$real$P/include -L$R/$real$P/lib -lswarmik -lm"
    got=$(pc $real 2>"$T/err") || got="(pkg-config failed: $(head -1 "$T/err"))"
    [ "$(echo $got)" = "$want" ] && ok || bad "pkg-config --cflags --libs swarmik ($real): '$got', expected '$want'"
    grep -q '^#define SWARMIK_BUILD_CONFIGURED 1$' "$R/$real$P/include/swarmik/build_config.h" 2>/dev/null &&
        ok || bad "$real: installed swarmik/build_config.h is not the generated one"
done

# build NAME REAL-of-headers REAL-of-library [CFLAGS...]: compile and link prog.c
build() {
    n=$1 h=$2 l=$3; shift 3
    $CC -std=c99 -Wall -Werror "$@" -I"$R/$h$P/include" -c "$SRC" -o "$T/$n.o" 2>"$T/$n.err" &&
        $CC -o "$T/$n" "$T/$n.o" -L"$R/$l$P/lib" -lswarmik -lm 2>>"$T/$n.err"
}

# float, through pkg-config exactly as a user would, no -D flag
if $CC -std=c99 -Wall -Werror "$SRC" -o "$T/float" $(pc float) 2>"$T/float.err"; then
    out=$("$T/float")
    [ "$out" = "float 4 3.14159274" ] && ok || bad "float install, no -D: printed '$out', expected 'float 4 3.14159274'"
else
    bad "float install: prog.c did not build: $(head -3 "$T/float.err")"
fi
if build double double double; then
    out=$("$T/double")
    [ "$out" = "double 8 3.14159265" ] && ok || bad "double install: printed '$out', expected 'double 8 3.14159265'"
else
    bad "double headers with the double library did not build: $(head -3 "$T/double.err")"
fi

# mismatch: double headers, float library (and the other way round)
for pair in "double float" "float double"; do
    set -- $pair
    if build mix-$1-$2 $1 $2; then
        bad "$1 headers linked with the $2 library (must not)"
    elif grep -q "undefined reference to .swarmik_deg2rad__" "$T/mix-$1-$2.err"; then ok
    else bad "$1 headers, $2 library: failed, but not at link time: $(head -3 "$T/mix-$1-$2.err")"; fi
done

# -D against the installed float configuration
for d in -DSWARMIK_REAL_DOUBLE -DSWARMIK_MAX_POP=100 -DSWARMIK_MAX_JOINTS=7 -DSWARMIK_ABC_INCREMENTAL=0; do
    if build d float float "$d"; then bad "float install accepted the contradicting $d"
    elif grep -q "#error" "$T/d.err"; then ok
    else bad "float install with $d: failed without an #error: $(head -3 "$T/d.err")"; fi
done
for d in -DSWARMIK_REAL_FLOAT -DSWARMIK_MAX_POP=320; do
    if build d float float "$d" && [ "$("$T/d")" = "float 4 3.14159274" ]; then ok
    else bad "float install refused the agreeing $d: $(head -3 "$T/d.err")"; fi
done

# The source tree's headers refuse limits whose counts could overflow a
# 32-bit long (config.h), and accept the largest that fit.
inc=$(cd "$(dirname "$0")/../../include" && pwd)
if $CC -std=c99 -fsyntax-only -I"$inc" -DSWARMIK_MAX_POP=2200 "$SRC" 2>"$T/big.err"; then
    bad "-DSWARMIK_MAX_POP=2200 (x 1000000 iterations) compiled"
elif grep -q "#error.*overflow a 32-bit long" "$T/big.err"; then ok
else bad "-DSWARMIK_MAX_POP=2200: failed without the overflow #error: $(head -2 "$T/big.err")"; fi
$CC -std=c99 -fsyntax-only -I"$inc" -DSWARMIK_MAX_POP=2100 "$SRC" 2>"$T/big.err" && ok ||
    bad "-DSWARMIK_MAX_POP=2100 (2101 x 1000001 < 2^31) refused: $(head -2 "$T/big.err")"

t_end
