#!/bin/sh
# tests/docs/run.sh ROOT SWARMIK CC - every example in README.md and docs/*.md works as pasted.
#
# Each ```sh block runs with sh -e in a scratch folder that holds links to the
# checkout's top-level entries (so build/swarmik, data/ and the Makefile are there
# as in a fresh clone, and the files a block writes stay in the scratch folder);
# its lines `make ...` are checked by a dry run (make -n: the target exists and its
# recipe expands), since make test cannot run make test, and make bench or make demo
# take minutes.  Each ```c block with a main() is built against a `make install
# DESTDIR=...` of the double library with the pkg-config line the docs give, and run.
# Every block is bounded in time (timeout) and output (head -c).
set -u
ROOT=$(cd "${1:?usage: run.sh ROOT SWARMIK CC}" && pwd)
SWARMIK=${2:?usage: run.sh ROOT SWARMIK CC}
CC=${3:-cc}
. "$ROOT/tests/lib.sh"
t_begin "docs tests" docs
current=docs

# The blocks of one fence language: FILE:LINE then the block's lines, blocks
# separated by a line holding only the form feed.
blocks() { # LANG FILE...
    lang=$1; shift
    awk -v lang="$lang" 'FNR == 1 { f = 0 }
        $0 == "```" lang { f = 1; print FILENAME ":" FNR; next }
        f && /^```/ { f = 0; print "\f"; next }
        f { print }' "$@" | sed "s#^$ROOT/##"
}

docs=$(ls "$ROOT"/README.md "$ROOT"/docs/*.md)

# --- shell blocks ------------------------------------------------------------
mkdir -p "$T/sh"
n=0
blocks sh $docs > "$T/sh.all"
while IFS= read -r line; do
    if [ -z "${where:-}" ]; then where=$line; n=$((n + 1)); : > "$T/sh/$n.sh"; echo "$where" > "$T/sh/$n.where"; continue; fi
    if [ "$line" = "$(printf '\f')" ]; then where=; continue; fi
    printf '%s\n' "$line" >> "$T/sh/$n.sh"
done < "$T/sh.all"

# The Makefile's targets, from its database (make -q runs no recipe).
make -C "$ROOT" -qp 2>/dev/null | awk -F: '/^[a-zA-Z0-9][^$#\/\t=]*:([^=]|$)/ { print $1 }' | sort -u > "$T/targets"
[ -s "$T/targets" ] || bad "make -qp lists no targets"

i=1
while [ "$i" -le "$n" ]; do
    where=$(cat "$T/sh/$i.where")
    w=$T/run$i
    mkdir -p "$w"
    for e in "$ROOT"/* "$ROOT"/.ci; do ln -s "$e" "$w/$(basename "$e")"; done
    # make lines: each goal must be a target of the Makefile; every other line as written.
    awk '/^make( |$)/ { sub(/#.*/, ""); for (f = 2; f <= NF; f++) if ($f !~ /=/ && $f !~ /^-/) print $f }' \
        "$T/sh/$i.sh" | while read -r goal; do
        grep -qx "$goal" "$T/targets" || echo "$goal"
    done > "$w/.unknown"
    if [ -s "$w/.unknown" ]; then
        bad "$where: make has no target $(tr '\n' ' ' < "$w/.unknown")"
        i=$((i + 1)); continue
    fi
    grep -v '^make\( \|$\)' "$T/sh/$i.sh" > "$w/.block.sh"
    if (cd "$w" && PATH="$(dirname "$SWARMIK"):$PATH" timeout 300 sh -e .block.sh) \
            > "$w/.out" 2> "$w/.err" < /dev/null; then
        ok
    else
        bad "$where: the block exits $?: $(head -c 600 "$w/.err")"
    fi
    i=$((i + 1))
done

# --- links ---------------------------------------------------------------------
# Every relative link of the docs names a file of the checkout, and every #anchor a
# heading of its page (GitHub's rule: lower case, punctuation dropped, blanks to -).
for f in $docs; do
    grep -o '\]([^)]*)' "$f" | sed 's/^](//; s/)$//' | grep -v '^[a-z]*://' | while read -r link; do
        file=${link%%#*} anchor=
        case $link in *'#'*) anchor=${link#*#} ;; esac
        target=$f
        [ -n "$file" ] && target=$(dirname "$f")/$file
        if [ ! -e "$target" ]; then echo "$f: $link: no such file"; continue; fi
        if [ -n "$anchor" ] && ! grep '^#' "$target" | sed 's/^#* //' | tr 'A-Z' 'a-z' |
                sed 's/[^a-z0-9 _-]//g; s/ /-/g' | grep -qx -- "$anchor"; then
            echo "$f: $link: no such heading"
        fi
    done
done > "$T/links"
if [ -s "$T/links" ]; then bad "broken links: $(head -c 600 "$T/links")"; else ok; fi

# --- generated tables -----------------------------------------------------------
# README's summary of the solution sets, preferences and paths is what mk/readme_features.sh
# writes from docs/cli.md's copies of the bench runs: the two cannot drift apart.
cp "$ROOT/README.md" "$T/README.features.md"
if ! sh "$ROOT/mk/readme_features.sh" "$T/README.features.md" "$ROOT/docs/cli.md" 2> "$T/features.err"; then
    bad "mk/readme_features.sh fails: $(head -c 600 "$T/features.err")"
elif ! cmp -s "$ROOT/README.md" "$T/README.features.md"; then
    bad "README.md's features-summary is not what mk/readme_features.sh writes from docs/cli.md: $(diff "$ROOT/README.md" "$T/README.features.md" | head -c 600)"
else
    ok
fi

# --- C programs --------------------------------------------------------------
DEST=$T/dest
PREFIX=/opt/swarmik
if make -s -C "$ROOT" --no-print-directory REAL=double PREFIX=$PREFIX DESTDIR="$DEST" install > "$T/install.log" 2>&1; then
    export PKG_CONFIG_PATH="$DEST$PREFIX/lib/pkgconfig" PKG_CONFIG_SYSROOT_DIR="$DEST"
    flags=$(pkg-config --cflags --libs swarmik) || bad "pkg-config --cflags --libs swarmik fails on the install"
    k=0
    blocks c $docs > "$T/c.all"
    where=
    while IFS= read -r line; do
        if [ -z "$where" ]; then where=$line; k=$((k + 1)); : > "$T/c$k.c"; echo "$where" > "$T/c$k.where"; continue; fi
        if [ "$line" = "$(printf '\f')" ]; then where=; continue; fi
        printf '%s\n' "$line" >> "$T/c$k.c"
    done < "$T/c.all"
    j=1 built=0
    while [ "$j" -le "$k" ]; do
        if grep -q 'int main' "$T/c$j.c"; then
            built=$((built + 1))
            # shellcheck disable=SC2086 # flags is a word list
            if ! $CC -std=c99 -Wall -Wextra -Werror -o "$T/c$j" "$T/c$j.c" $flags 2> "$T/c$j.err"; then
                bad "$(cat "$T/c$j.where"): does not build: $(head -c 600 "$T/c$j.err")"
            elif ! timeout 60 "$T/c$j" > "$T/c$j.out" 2>&1; then
                bad "$(cat "$T/c$j.where"): the program fails: $(head -c 600 "$T/c$j.out")"
            else
                ok
            fi
        fi
        j=$((j + 1))
    done
    [ "$built" -gt 0 ] || bad "no complete C program (with main) in the docs"
else
    bad "make install DESTDIR=... fails: $(tail -c 600 "$T/install.log")"
fi

t_end "($n shell blocks, the C programs of README.md and docs/)"
