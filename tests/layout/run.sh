#!/bin/sh
# tests/layout/run.sh ROOT - the folders show the architecture and the includes keep it:
#   src/lib        the library: includes only include/ and its own headers
#   src/io         text and files: includes only src/io and include/
#   src/robotdesc  robot description readers: src/robotdesc, src/io and include/
#   src/cli        the commands: any of the above
# and no two source files include each other's headers (no circles).
set -u
ROOT=$(cd "${1:?usage: run.sh ROOT}" && pwd)
cd "$ROOT" || exit 1
pass=0 fail=0
bad() { fail=$((fail + 1)); echo "layout: FAIL: $*" >&2; }

# Which folder a quoted include resolves to (as the Makefile's -I order finds it).
where() { # DIR HEADER
    for d in "$1" src/io src/robotdesc src/cli include; do
        [ -e "$d/$2" ] && { echo "$d"; return; }
    done
    echo "?"
}

allowed() { # FROM-DIR TO-DIR
    case "$1:$2" in
    src/lib:src/lib | src/lib:include) return 0 ;;
    src/io:src/io | src/io:include) return 0 ;;
    src/robotdesc:src/robotdesc | src/robotdesc:src/io | src/robotdesc:include) return 0 ;;
    src/cli:*) return 0 ;;
    esac
    return 1
}

for f in src/lib/*.[ch] src/io/*.[ch] src/robotdesc/*.[ch] src/cli/*.[ch]; do
    d=$(dirname "$f")
    for h in $(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$f"); do
        to=$(where "$d" "$h")
        if allowed "$d" "$to"; then pass=$((pass + 1)); else bad "$f includes $h ($to)"; fi
    done
done

# Circles: X.c includes Y.h while Y.c includes X.h.
for c in src/*/*.c; do
    b=$(basename "$c" .c)
    for h in $(sed -n 's/^#include "\([a-z_0-9]*\)\.h".*/\1/p' "$c"); do
        [ "$h" = "$b" ] && continue
        for y in src/*/"$h".c; do
            [ -e "$y" ] || continue
            if grep -q "^#include \"$b.h\"" "$y"; then bad "$c and $y include each other"; else pass=$((pass + 1)); fi
        done
    done
done

echo "layout tests: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
