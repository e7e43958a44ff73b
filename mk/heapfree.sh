#!/bin/sh
# mk/heapfree.sh - prove a cross-built libswarmik.a needs no C library.
#
#   heapfree.sh CC "FLAGS" LIB OUTDIR "LIBS" "ALLOW" [OBJ...]
#
# CC/FLAGS: the cross compiler and its CPU flags; LIB: the library; LIBS:
# the only libraries allowed (e.g. "-lm -lgcc"); ALLOW: symbols that may stay
# undefined (the mem* functions GCC requires of every freestanding
# environment); OBJ: extra objects for the link (entry point, ...).
#
# 1. Every symbol the library takes from outside itself must be defined by
#    one of LIBS or be in ALLOW.  So a call to malloc, printf, exit, errno
#    (newlib's __errno), ... fails here, whatever the other objects supply.
# 2. The whole library (--whole-archive) is linked with -nostdlib against
#    LIBS and OBJ; what is still undefined after the link (the closure,
#    including what LIBS themselves need) must be in ALLOW.
# Prints the symbols of step 1 and exits 1 on any violation.
set -u
cc=$1 flags=$2 lib=$3 out=$4 libs=$5 allow=$6
shift 6
nm=$(echo "$cc" | sed 's/gcc$/nm/')
mkdir -p "$out" || exit 1

# Archives behind -lNAME, as this compiler with these flags resolves them.
archives=""
for l in $libs; do
    name=${l#-l}
    # shellcheck disable=SC2086
    a=$($cc $flags -print-file-name="lib$name.a")
    [ -f "$a" ] || { echo "heapfree: $l: lib$name.a not found for $cc $flags" >&2; exit 1; }
    archives="$archives $a"
done

$nm -u "$lib" | awk '$1 == "U" { print $2 }' | sort -u > "$out/refs.txt"
$nm --defined-only "$lib" | awk 'NF == 3 && $2 ~ /[TDBRC]/ { print $3 }' | sort -u > "$out/own.txt"
comm -23 "$out/refs.txt" "$out/own.txt" > "$out/external.txt"
: > "$out/provided.txt"
for a in $archives; do
    $nm --defined-only "$a" 2>/dev/null | awk 'NF == 3 && $2 ~ /[TDBRCW]/ { print $3 }'
done | sort -u > "$out/provided.txt"

bad=""
for s in $(cat "$out/external.txt"); do
    case " $allow " in *" $s "*) continue ;; esac
    grep -qx "$s" "$out/provided.txt" || bad="$bad $s"
done
echo "heapfree: $lib takes from outside itself:" $(cat "$out/external.txt")
if [ -n "$bad" ]; then
    echo "heapfree: FAIL: not in $libs and not allowed:$bad" >&2
    exit 1
fi

# --warn-unresolved-symbols: the linker names every undefined reference
# (as a warning, so that it names them all) and still writes its output.
# shellcheck disable=SC2086
$cc $flags -nostdlib -Wl,--warn-unresolved-symbols -Wl,--no-warn-rwx-segments \
    -o "$out/heapfree.elf" "$@" -Wl,--whole-archive "$lib" -Wl,--no-whole-archive $libs \
    > "$out/link.txt" 2>&1 || { cat "$out/link.txt" >&2; exit 1; }
left=$(sed -n "s/.*undefined references\{0,1\} to \`\([^']*\)'.*/\1/p" "$out/link.txt" | sort -u)
other=$(grep -v 'undefined references\{0,1\} to\|in function' "$out/link.txt")
if [ -n "$other" ]; then
    echo "heapfree: FAIL: the link said more than expected:" >&2
    echo "$other" >&2
    exit 1
fi
bad=""
for s in $left; do
    case " $allow " in *" $s "*) ;; *) bad="$bad $s" ;; esac
done
if [ -n "$bad" ]; then
    echo "heapfree: FAIL: undefined after linking with -nostdlib $libs:$bad" >&2
    exit 1
fi
echo "heapfree: ok: links with -nostdlib $libs; left undefined (allowed):" ${left:-none}
