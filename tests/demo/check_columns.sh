#!/bin/sh
# tests/demo/check_columns.sh RESULTS - check that the CSV files in RESULTS have
# every column the gnuplot scripts read.  Each scripts/fig*.gp declares its
# inputs in "# reads: FILE COLUMN..." lines; this checks
#  1. that every column the script names (column("x"), strcol("x"), "x" in a
#     using clause) is declared in one of its reads lines, so they cannot drift;
#  2. that each declared FILE exists in RESULTS with each declared COLUMN in its header.
# Prints one line per problem and exits 1 if there was any.
set -u
OUT=${1:-results}
bad=0
for g in scripts/fig*.gp; do
    declared=$(sed -n 's/^# reads: [^ ]* //p' "$g" | tr ' ' '\n' | sort -u)
    [ -n "$declared" ] || { echo "check_columns: $g has no '# reads:' lines"; bad=1; continue; }
    used=$(grep -v '^#' "$g" | grep -o -e 'column("[A-Za-z0-9_]*")' -e 'strcol("[A-Za-z0-9_]*")' \
               -e 'using "[A-Za-z0-9_]*"' -e ':"[A-Za-z0-9_]*"' |
           sed 's/.*"\([A-Za-z0-9_]*\)".*/\1/' | sort -u)
    for c in $used; do
        echo "$declared" | grep -qx "$c" || { echo "check_columns: $g reads column $c but does not declare it"; bad=1; }
    done
    sed -n 's/^# reads: //p' "$g" | while read -r file cols; do
        f="$OUT/$file"
        if [ ! -r "$f" ]; then echo "check_columns: $g: $f is missing"; exit 1; fi
        header=$(head -n 1 "$f" | tr -d '\r' | tr ',' '\n')
        for c in $cols; do
            echo "$header" | grep -qx "$c" || { echo "check_columns: $g: $f has no column $c"; exit 1; }
        done
        # A header alone would pass: insist on data.
        [ "$(wc -l < "$f")" -ge 2 ] || { echo "check_columns: $g: $f has no data rows"; exit 1; }
    done || bad=1
done
exit $bad
