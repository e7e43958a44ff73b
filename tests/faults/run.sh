#!/bin/sh
# tests/faults/run.sh SWARMIK [REAL] - the promises of the command line under faults.
#
# Closed standard descriptors, a full disk, signals in mid-stream,
# a full or closed pipe, an input that is also an output, endless and binary
# input, a BOM, a directory, absurd robot files, options that do nothing,
# bounded messages, and clear messages for the usual mistakes.  Each check
# runs the real binary and asserts its exit status, its output and its
# messages.  Signals are sent at an arbitrary moment; what is asserted (every
# line whole, the exit status) holds whenever they come.  Run from the top
# of the tree.  FAULTS_NO_SIGNALS=1 and FAULTS_NO_CLOSED_FDS=1 leave out the
# signal and the closed-descriptor checks (memcheck: see each section).
set -u
S=${1:?usage: run.sh SWARMIK [double|float]}
REAL=${2:-double}
case $S in /*) ;; *) S=$(pwd)/$S ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
. "$ROOT/tests/lib.sh"
t_begin "fault tests ($REAL)" faults

# run NAME WANT_RC STDIN CMD... : CMD with stdin from STDIN, into $T/out and $T/err.
run() {
    current=$1 want=$2 in=$3
    shift 3
    "$@" <"$in" >"$T/out" 2>"$T/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then ok; else fail "exit $rc, expected $want"; fi
}
# expect_rc WANT : the last status ($rc) is WANT.
expect_rc() {
    if [ "$rc" -eq "$1" ]; then ok; else fail "exit $rc, expected $1"; fi
}
# whole FILE FIELDS : every line of FILE ends with a newline and has FIELDS fields
# (the first line may be a header with the same count).
whole() {
    [ ! -s "$1" ] || [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" = '\n' ] || return 1
    awk -F, -v n="$2" 'NF != n { bad++ } END { exit bad ? 1 : 0 }' "$1"
}
# lines FILE : its number of lines.
lines() { wc -l <"$1" | tr -d ' '; }

current="the suite itself"
check "every file this suite writes is under a size limit (ulimit -f: $(ulimit -f))" \
    [ "$(ulimit -f)" != unlimited ]
NUL=/dev/null
J=7
SOLVE_FIELDS=$((5 + J + 5))           # with --no-times
TRACE_FIELDS=$((4 + J))               # with --no-times
SAMPLE_FIELDS=$((4 + J))
printf 'x,y,z\n0.3,0.2,0.6\n' >"$T/one.csv"
printf 'id,x,y,z\n1,0.3,0.2,0.6\n2,0.3,zero,0.6\n3,0.1,-0.4,0.5\n' >"$T/bad.csv"
"$S" sample -n 2000 >"$T/s2000.csv" 2>/dev/null

# ---- 1. a UTF-8 byte order mark is accepted and dropped ----------------------
printf '\357\273\277id,x,y,z\n7,0.3,0.2,0.6\n9,0.1,-0.4,0.5\n' >"$T/bom.csv"
run "BOM before the header (solve)" 0 "$T/bom.csv" "$S" solve --iters 2 --no-times
check "BOM: ids 7 and 9 kept" [ "$(cut -d, -f1 "$T/out" | tr '\n' ' ')" = "id 7 9 " ]
printf '\357\273\277id,q1,q2,q3,q4,q5,q6,q7\n5,0,0,0,0,0,0,0\n' >"$T/bomfk.csv"
run "BOM before the header (fk)" 0 "$T/bomfk.csv" "$S" fk
check "BOM: fk keeps id 5" [ "$(sed -n 2p "$T/out" | cut -d, -f1)" = 5 ]
printf '\357\273\277a,alpha,d,theta,min,max\n0.5,0,0,0,-90,90\n' >"$T/bomrobot.csv"
run "BOM before a robot file's header" 0 $NUL "$S" robot --robot "$T/bomrobot.csv"
out_has "a,alpha,d,theta,min,max"
printf 'x,y,z\n\357\273\2770.3,0.2,0.6\n' >"$T/bom2.csv"
run "a BOM later is data, not dropped" 65 "$T/bom2.csv" "$S" solve --iters 2
err_has "<stdin>:2: x:"

# ---- 2. closed standard descriptors, every combination ----------------------
# (FAULTS_NO_CLOSED_FDS=1 under memcheck: valgrind opens its log file before the
# program starts, on the lowest free descriptor, so the program never sees it closed.)
if [ "${FAULTS_NO_CLOSED_FDS:-0}" = 1 ]; then
    echo "faults: closed-descriptor checks skipped (FAULTS_NO_CLOSED_FDS=1: valgrind holds the closed descriptor)"
else
    # solve FILE --trace FILE with one bad row: the trace holds only trace lines,
    # whatever is closed; stdout closed is a write error (74); else 65.
    for c in 0 1 2 01 02 12 012; do
        redir=""
        case $c in *0*) redir="$redir <&-" ;; esac
        case $c in *1*) redir="$redir >&-" ;; esac
        case $c in *2*) redir="$redir 2>&-" ;; esac
        rm -f "$T/tr.csv"
        current="fds closed: $c"
        eval "\"\$S\" solve --iters 2 --no-times --trace \"\$T/tr.csv\" \"\$T/bad.csv\" $redir" \
            >"$T/out0" 2>"$T/err0"
        rc=$?
        case $c in *1*) expect_rc 74 ;; *) expect_rc 65 ;; esac
        check "fds closed $c: the trace holds only trace lines" whole "$T/tr.csv" $TRACE_FIELDS
        check "fds closed $c: no message in the trace" sh -c "! grep -q swarmik '$T/tr.csv'"
        case $c in *1*) ids="" ;; *) ids="1 3 " ;; esac
        check "fds closed $c: trace rows of ids '$ids'" \
            [ "$(cut -d, -f1 "$T/tr.csv" | sed 1d | sort -u | tr '\n' ' ')" = "$ids" ]
    done
    current="stdout closed: the message says so"
    "$S" sample -n 3 >&- 2>"$T/err"
    rc=$?
    expect_rc 74
    err_has "cannot write the output: it is closed"
    current="stdin closed, solve reads stdin"
    "$S" solve <&- >"$T/out" 2>"$T/err"
    rc=$?
    expect_rc 66
    err_has "<stdin>: cannot read: standard input is closed"
    current="stderr closed, stdout closed, --robot FILE: exit status still says it"
    "$S" fk --robot "$T/bomrobot.csv" 0 >&- 2>&-
    rc=$?
    expect_rc 74
    current="--help with stdout closed"
    "$S" --help >&- 2>"$T/err"
    rc=$?
    expect_rc 74
fi

# ---- 4. a full disk: every command, --help and --version ---------------------
full() {
    name=$1
    shift
    current="/dev/full: $name"
    "$@" >/dev/full 2>"$T/err"
    rc=$?
    expect_rc 74
    err_has "No space left on device"
}
full "--help" "$S" --help
full "-h" "$S" -h
full "--version" "$S" --version
full "help" "$S" help
full "help solve" "$S" help solve
for cmd in solve fk sample robot; do
    full "$cmd --help" "$S" $cmd --help
    full "$cmd --version" "$S" $cmd --version
done
full "solve" "$S" solve --iters 2 "$T/one.csv"
full "solve --trace" "$S" solve --iters 2 --trace "$T/tr.csv" "$T/one.csv"
full "fk Q..." "$S" fk 0 0 0 0 0 0 0
full "fk FILE" "$S" fk "$T/s2000.csv"
full "fk --frames FILE" "$S" fk --frames "$T/s2000.csv"
full "sample" "$S" sample -n 5
full "robot" "$S" robot
full "robot --exact" "$S" robot --exact
current="--trace /dev/full"
"$S" solve --iters 2 --trace /dev/full "$T/one.csv" >"$T/out" 2>"$T/err"
rc=$?
expect_rc 74
err_has "error writing /dev/full: No space left on device"

# ---- 4b. a file-size limit: the short write of a full disk ----------------------
# Under ulimit -f the write that reaches the limit goes out in part and the
# next one fails (EFBIG): the file must still end in a whole line, whether
# SIGXFSZ comes in ignored (as a full disk gives no signal) or not.
short_write() {
    name=$1 file=$2 fields=$3
    shift 3
    for xfsz in ignored default; do
        current="short write ($xfsz SIGXFSZ): $name"
        rm -f "$file"
        if [ $xfsz = ignored ]; then
            ( trap '' XFSZ; ulimit -f 64; exec "$@" ) 2>"$T/err"
        else
            ( ulimit -f 64; exec "$@" ) 2>"$T/err"
        fi
        rc=$?
        expect_rc 74
        err_has "File too large"
        check "$name ($xfsz SIGXFSZ): $(wc -c <"$file") bytes, not ending in a whole line" \
            whole "$file" "$fields"
        check "$name: some rows written" [ "$(lines "$file")" -gt 10 ]
    done
}
short_write "solve > FILE" "$T/sw1" $SOLVE_FIELDS \
    sh -c 'exec "$0" solve --iters 1 --pop 4 --no-times "$1" >"$2"' "$S" "$T/s2000.csv" "$T/sw1"
short_write "fk > FILE" "$T/sw2" 4 sh -c 'exec "$0" fk "$1" >"$2"' "$S" "$T/s2000.csv" "$T/sw2"
short_write "fk >> FILE" "$T/sw3" 4 sh -c 'exec "$0" fk "$1" >>"$2"' "$S" "$T/s2000.csv" "$T/sw3"
short_write "solve --trace FILE" "$T/sw4" $TRACE_FIELDS \
    sh -c 'exec "$0" solve --iters 3 --pop 4 --no-times --trace "$2" "$1" >/dev/null' \
    "$S" "$T/s2000.csv" "$T/sw4"

# ---- 8. fk stops at the first failed write -----------------------------------
# fk reads stdin from a file whose offset it shares with cat: what cat prints
# afterwards is what fk left unread.  All read means fk ran every row.
awk 'BEGIN { print "q1,q2,q3,q4,q5,q6,q7"; for (i = 0; i < 60000; i++) print "10,20,30,40,50,60,70" }' \
    >"$T/many.csv"
current="fk >/dev/full stops at the first failed write"
{ "$S" fk >/dev/full 2>"$T/err"; echo $? >"$T/rc"; cat >"$T/rest"; } <"$T/many.csv"
rc=$(cat "$T/rc")
expect_rc 74
check "fk read on after the failed write (left $(lines "$T/rest") of 60001 lines)" \
    [ "$(lines "$T/rest")" -gt 30000 ]

# ---- 6. signals in mid-stream: whole lines, exit 128 + signal ----------------
# The command runs in the foreground of this script (so SIGINT is not ignored
# as it would be in a background job), its pid in $T/pid; a watcher in the
# background sends the signal once the command is mid-stream (its output has
# rows, or it has filled a pipe), however slowly a loaded machine gets there:
# no fixed delay that load could make too short.  After 60 s of waiting it
# sends KILL instead (exit 137, a failure), and so it does when the command
# outlives the signal by 30 s, so a hung run still ends.  The command gets
# the default action of INT, TERM and HUP whatever this script inherited (a
# job started as `(cmd &)` ignores INT: the command would keep it ignored
# and never stop), where env can reset them; streams write at most 64 MiB.
if env --default-signal=INT true 2>/dev/null; then
    DEFAULT_SIGNALS="env --default-signal=INT,TERM,HUP"
else
    DEFAULT_SIGNALS=""
fi
# as_pid CMD...: CMD in this process, its pid written to $T/pid first.
as_pid() {
    # shellcheck disable=SC2086
    (ulimit -f 131072; exec sh -c 'echo $$ >"$0"; exec "$@"' "$T/pid" $DEFAULT_SIGNALS "$@")
}
# signal_when SIG TEST...: the watcher; touches $T/sent when it has signalled.
signal_when() {
    sig=$1
    shift
    rm -f "$T/pid" "$T/sent" "$T/killed"
    (
        start=$(date +%s)
        while [ $(($(date +%s) - start)) -lt 60 ]; do
            if [ -s "$T/pid" ] && "$@"; then
                pid=$(cat "$T/pid")
                kill -s "$sig" "$pid"
                touch "$T/sent"
                start=$(date +%s)
                while kill -0 "$pid" 2>/dev/null; do
                    if [ $(($(date +%s) - start)) -ge 30 ]; then
                        kill -s KILL "$pid"
                        touch "$T/killed"
                        break
                    fi
                    sleep 0.1
                done
                exit 0
            fi
            sleep 0.1
        done
        [ -s "$T/pid" ] && kill -s KILL "$(cat "$T/pid")"
        touch "$T/killed" "$T/sent"
    ) &
}
# lines_in FILE N: FILE has at least N lines.
lines_in() { [ -f "$1" ] && [ "$(wc -l <"$1")" -ge "$2" ]; }
# pipe_full: the command is blocked writing to a pipe nobody reads yet, after
# some rows (Linux /proc: its wait channel and the bytes it wrote; elsewhere,
# or where the wait channel is hidden: 32 KiB written, or a second).
pipe_full() {
    pid=$(cat "$T/pid")
    if [ -r "/proc/$pid/io" ]; then
        awk '$1 == "wchar:" { exit !($2 >= 16384) }' "/proc/$pid/io" || return 1
        case $(cat "/proc/$pid/wchan" 2>/dev/null) in
        *pipe*) return 0 ;;
        ''|0) awk '$1 == "wchar:" { exit !($2 >= 32768) }' "/proc/$pid/io" ;;
        *) return 1 ;;
        esac
    else
        sleep 1
    fi
}
if [ "${FAULTS_NO_SIGNALS:-0}" = 1 ]; then
    echo "faults: signal checks skipped (FAULTS_NO_SIGNALS=1: valgrind's start-up outlasts them)"
else
    current="SIGINT: sample to a file"
    signal_when INT lines_in "$T/sig1" 20
    as_pid "$S" sample -n 1000000000 >"$T/sig1" 2>"$T/err"
    rc=$?
    wait
    expect_rc 130
    check "SIGINT: every sample line whole" whole "$T/sig1" $SAMPLE_FIELDS
    check "SIGINT: some rows came out" [ "$(lines "$T/sig1")" -gt 1 ]

    current="SIGTERM: fk stream to a file"
    signal_when TERM lines_in "$T/sig2" 20
    "$S" sample -n 1000000000 2>/dev/null | as_pid "$S" fk >"$T/sig2" 2>"$T/err"
    rc=$?
    wait
    expect_rc 143
    check "SIGTERM: every fk line whole" whole "$T/sig2" 4

    current="SIGTERM: solve with --trace"
    awk 'BEGIN { print "x,y,z"; for (i = 0; i < 100000; i++) print "0.3,0.2,0.6" }' >"$T/targets.csv"
    signal_when TERM lines_in "$T/sig3t" 20
    as_pid "$S" solve --solver pso --pop 4 --iters 500 --no-times --trace "$T/sig3t" \
        "$T/targets.csv" >"$T/sig3" 2>"$T/err"
    rc=$?
    wait
    expect_rc 143
    check "SIGTERM: every result line whole" whole "$T/sig3" $SOLVE_FIELDS
    check "SIGTERM: every trace line whole" whole "$T/sig3t" $TRACE_FIELDS
    check "SIGTERM: the trace got rows" [ "$(lines "$T/sig3t")" -gt 1 ]

    current="SIGTERM: solve in the middle of one long row"
    # one row of PSO 300 x 1000000 (tens of seconds): the signal ends the
    # process after an iteration, not when the row ends
    started() { [ -s "$T/pid" ] && sleep 1; }
    signal_when TERM started
    t0=$(date +%s)
    as_pid "$S" solve --solver pso --iters 1000000 --no-times "$T/one.csv" >"$T/sig6" 2>"$T/err"
    rc=$?
    t1=$(date +%s)
    wait
    expect_rc 143
    check "long row: TERM acted on within 15 s, not at the row's end" [ $((t1 - t0)) -le 15 ]
    check "long row: no partial line (the header at most)" whole "$T/sig6" $SOLVE_FIELDS
    check "long row: the row was not written" [ "$(lines "$T/sig6")" -le 1 ]

    current="SIGTERM: sample blocked on a full pipe"
    # the reader holds off until the signal is sent, so sample blocks on the full pipe
    signal_when TERM pipe_full
    as_pid "$S" sample -n 1000000000 2>"$T/err" |
        { while [ ! -f "$T/sent" ]; do sleep 0.1; done; cat >"$T/sig4"; }
    wait
    check "full pipe: TERM came while sample was blocked, not the 60 s KILL" [ ! -f "$T/killed" ]
    check "full pipe: every line whole" whole "$T/sig4" $SAMPLE_FIELDS
    check "full pipe: rows came out" [ "$(lines "$T/sig4")" -gt 1 ]

    current="SIGHUP: solve from a pipe that never ends"
    # the input stays open until the signal has been sent
    signal_when HUP lines_in "$T/sig5" 2
    { cat "$T/one.csv"; while [ ! -f "$T/sent" ]; do sleep 0.1; done; } |
        as_pid "$S" solve --iters 2 --no-times >"$T/sig5" 2>"$T/err"
    rc=$?
    wait
    expect_rc 129
    check "SIGHUP: the row before it whole" [ "$(lines "$T/sig5")" -eq 2 ]
    check "SIGHUP: whole lines" whole "$T/sig5" $SOLVE_FIELDS

    current="SIGINT: solve --follow with rows held in its look-ahead window"
    # 6-D targets of the iiwa 14 followed with the window (each row comes out 32 rows
    # late); the input stays open after 5 rows.  Once solve waits on the pipe for more,
    # the signal ends the run with those 5 rows written, not lost with the window.
    IIWA="-r data/robots/iiwa14.urdf --tip iiwa_link_ee"
    # shellcheck disable=SC2086 # IIWA is a word list
    "$S" sample -n 5 --pose --seed 1 $IIWA | cut -d, -f1-8 >"$T/held.csv"
    held_bytes=$(wc -c <"$T/held.csv")
    waits_on_input() { # it blocks reading its input pipe, every byte of held.csv read
        pid=$(cat "$T/pid")
        if [ -r "/proc/$pid/io" ] && [ -r "/proc/$pid/wchan" ]; then
            case $(cat "/proc/$pid/wchan" 2>/dev/null) in
            *pipe*) awk -v n="$held_bytes" '$1 == "rchar:" { exit !($2 >= n) }' "/proc/$pid/io" ;;
            ''|0) sleep 3 ;;
            *) return 1 ;;
            esac
        else
            sleep 3
        fi
    }
    signal_when INT waits_on_input
    # shellcheck disable=SC2086
    { cat "$T/held.csv"; while [ ! -f "$T/sent" ]; do sleep 0.1; done; } |
        as_pid "$S" solve --solver hybrid $IIWA --follow --init 0,0,0,0,0,0,0 --no-times >"$T/sig7" 2>"$T/err"
    rc=$?
    wait
    expect_rc 130
    check "held rows: the 5 rows solved before the signal written" [ "$(lines "$T/sig7")" -eq 6 ]
    check "held rows: whole lines" whole "$T/sig7" "$(head -1 "$T/sig7" | awk -F, '{ print NF }')"

    current="closed pipe, SIGPIPE ignored: write error, stop"
    ( trap '' PIPE; "$S" sample -n 1000000000 2>"$T/err"; echo $? >"$T/rc" ) | head -c 1000 >/dev/null
    rc=$(cat "$T/rc")
    expect_rc 74
    err_has "Broken pipe"
fi

# ---- 12. URDFs: signals while reading, big trees, memory, blank lines, axes -------
# A plain binary (not a valgrind wrapper script) can be held to CPU and memory
# limits; ASan's shadow memory cannot live under ulimit -v.
plain_binary=1
case $(head -c 2 "$S") in '#!') plain_binary=0 ;; esac
asan=0
if grep -q __asan_init "$S" 2>/dev/null; then asan=1; fi
urdf_ok=1
printf '<robot name="r"><link name="a"/></robot>\n' >"$T/tiny.urdf"
"$S" robot --robot "$T/tiny.urdf" >/dev/null 2>"$T/err" || ! grep -q "built without URDF" "$T/err" || urdf_ok=0
if [ $urdf_ok = 0 ]; then
    echo "faults: URDF checks skipped (this swarmik was built with URDF=0)"
else
    if [ "${FAULTS_NO_SIGNALS:-0}" != 1 ]; then
        for sig in TERM INT; do
            current="SIG$sig while a URDF is read from a pipe"
            signal_when $sig started
            { printf '<robot name="r">\n<link name="a"/>\n'; while [ ! -f "$T/sent" ]; do sleep 0.1; done; } |
                as_pid "$S" robot --robot - >"$T/out" 2>"$T/err"
            rc=$?
            wait
            if [ $sig = TERM ]; then expect_rc 143; else expect_rc 130; fi
            err_lacks "read error"
        done
    fi
    # A spine of 50,000 links with a leaf on each, no --tip: the leaves are
    # found in one pass (a walk to the root per leaf took seconds of CPU).
    awk 'BEGIN { n = 49999; print "<robot name=\"tree\">"
        for (i = 0; i <= n; i++) print "<link name=\"s" i "\"/>"
        for (i = 0; i < 50000; i++) print "<link name=\"l" i "\"/>"
        for (i = 0; i < n; i++) printf "<joint name=\"js%d\" type=\"revolute\"><parent link=\"s%d\"/><child link=\"s%d\"/><limit lower=\"-1\" upper=\"1\"/></joint>\n", i, i, i + 1
        for (i = 0; i < 50000; i++) printf "<joint name=\"jl%d\" type=\"fixed\"><parent link=\"s%d\"/><child link=\"l%d\"/></joint>\n", i, (i < n ? i : n - 1), i
        print "</robot>" }' >"$T/leaves.urdf"
    current="50,000 leaves and no --tip"
    if [ $plain_binary = 1 ]; then
        ( ulimit -t 5; exec "$S" robot --robot "$T/leaves.urdf" ) >"$T/out" 2>"$T/err"
    else
        timeout 300 "$S" robot --robot "$T/leaves.urdf" >"$T/out" 2>"$T/err"
    fi
    rc=$?
    expect_rc 65
    err_has "50001 leaf links below 's0': give --tip ('s49999', 'l0', 'l1'"
    check "the list of leaves ends in one ', ...' ($(grep -o ', \.\.\.' "$T/err" | wc -l))" \
        [ "$(grep -o ', \.\.\.' "$T/err" | wc -l)" -eq 1 ]
    run "50,000 leaves, --tip given" 0 $NUL "$S" robot --robot "$T/leaves.urdf" --tip l7
    out_has "# 7 joints"
    if [ $plain_binary = 1 ] && [ $asan = 0 ]; then
        # expat's buffer for a 16 MB attribute does not fit in 40 MB of address space
        awk 'BEGIN { printf "<robot name=\"big\"><link name=\"a\" x=\""
            for (i = 0; i < 262144; i++) printf "0123456789012345678901234567890123456789012345678901234567890123"
            print "\"/>"; print "<link name=\"b\"/></robot>" }' >"$T/bigattr.urdf"
        current="out of memory while parsing a URDF"
        ( ulimit -v 40000; exec "$S" robot --robot "$T/bigattr.urdf" ) >"$T/out" 2>"$T/err"
        rc=$?
        expect_rc 71
        err_has "bigattr.urdf:1: out of memory while reading the XML"
        err_lacks "not well-formed"
    fi
    # The first non-blank byte decides, however many blank lines come first.
    sed 1d "$ROOT/data/robots/panda.urdf" >"$T/nodecl.urdf"
    { awk 'BEGIN { for (i = 0; i < 300; i++) print "" }'; cat "$T/nodecl.urdf"; } >"$T/blank300.urdf"
    run "a URDF (no declaration)" 0 $NUL "$S" robot --robot "$T/nodecl.urdf" --tip panda_link8
    cp "$T/out" "$T/nodecl.out"
    run "a URDF after 300 blank lines" 0 $NUL "$S" robot --robot "$T/blank300.urdf" --tip panda_link8
    check "300 blank lines: the same robot" cmp -s "$T/out" "$T/nodecl.out"
    { awk 'BEGIN { for (i = 0; i < 300; i++) print "" }'; printf '<robot name="r">\n<link name="a"/>\n<oops\n</robot>\n'; } >"$T/blankbad.urdf"
    run "a bad URDF after 300 blank lines" 65 $NUL "$S" robot --robot "$T/blankbad.urdf"
    err_has "blankbad.urdf:304: not well-formed XML"
    # Any finite nonzero axis is a direction (KDL normalises it too); a
    # fixed joint with a leftover <mimic> stays fixed.
    axis_urdf() {
        printf '<robot name="r"><link name="a"/><link name="b"/><link name="c"/>\n'
        printf '<joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.3"/>'
        printf '<axis xyz="%s"/><limit lower="-1" upper="1"/></joint>\n' "$1"
        printf '<joint name="f" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0.2 0 0"/>%s</joint>\n' "$2"
        printf '</robot>\n'
    }
    axis_urdf "1 0 0" "" >"$T/axis1.urdf"
    run "axis 1 0 0" 0 $NUL "$S" robot --exact --robot "$T/axis1.urdf"
    cp "$T/out" "$T/axis1.out"
    for a in "1e-13 0 0" "1e-300 0 0" "4e-320 0 0"; do
        axis_urdf "$a" "" >"$T/axis.urdf"
        run "axis $a" 0 $NUL "$S" robot --exact --robot "$T/axis.urdf"
        check "axis $a: the robot of axis 1 0 0" cmp -s "$T/out" "$T/axis1.out"
    done
    axis_urdf "0 0 0" "" >"$T/axis.urdf"
    run "axis 0 0 0 is refused" 65 $NUL "$S" robot --robot "$T/axis.urdf"
    err_has "axis.urdf:2: joint 'j': the axis has length 0"
    axis_urdf "1 0 0" '<mimic joint="j"/>' >"$T/mimic.urdf"
    run "a fixed joint with a <mimic>" 0 $NUL "$S" robot --exact --robot "$T/mimic.urdf"
    check "a fixed joint with a <mimic>: the robot without it" cmp -s "$T/out" "$T/axis1.out"
fi

# ---- 13. robot --format c: a file name cannot end or open the comment ------------
evil="x */ int injected = 1; /* \\"
mkdir -p "$T/$evil"
cp "$ROOT/data/paper_arm.csv" "$T/$evil/r.csv"
run "robot --format c, a path with */" 0 $NUL "$S" robot --format c --robot "$T/$evil/r.csv"
check "the path's comment opens once and closes once, at the end of line 1" \
    [ "$(head -1 "$T/out" | grep -o '/\*\|\*/' | tr '\n' ' ')" = "/* */ " ]
if command -v "${CC:-cc}" >/dev/null 2>&1; then
    cp "$T/out" "$T/robot.c"
    echo 'const void *swarmik_robot_use = &swarmik_robot_file;' >>"$T/robot.c"
    current="robot --format c with a crafted path compiles clean, without the injected code"
    if "${CC:-cc}" -std=c99 -Wall -Wextra -Werror -I"$ROOT/include" -c "$T/robot.c" -o "$T/robot.o" 2>"$T/err"; then
        ok
        check "no symbol 'injected'" sh -c "! nm '$T/robot.o' | grep -q injected"
    else
        fail "does not compile"
    fi
fi

# ---- 7. an input that is also an output is refused ---------------------------
# (timeout: reading what it appends, the unguarded tool never ends)
cp "$T/bad.csv" "$T/keep.csv"
run "--trace is the input" 2 $NUL "$S" solve --iters 2 --trace "$T/keep.csv" "$T/keep.csv"
err_has "--trace $T/keep.csv: the file is also an input of this command; refused"
check "the input survives" cmp -s "$T/bad.csv" "$T/keep.csv"
ln "$T/keep.csv" "$T/link.csv"
run "--trace is the input under another name (same inode)" 2 $NUL \
    "$S" solve --iters 2 --trace "$T/link.csv" "$T/keep.csv"
check "the input survives the hard link" cmp -s "$T/bad.csv" "$T/keep.csv"
run "--trace is stdin's file" 2 "$T/keep.csv" "$S" solve --iters 2 --trace "$T/keep.csv"
check "stdin's file survives" cmp -s "$T/bad.csv" "$T/keep.csv"
cp "$T/bomrobot.csv" "$T/robot.csv"
run "--trace is the robot file" 2 "$T/one.csv" "$S" solve --iters 2 --robot "$T/robot.csv" --trace "$T/robot.csv"
check "the robot file survives" cmp -s "$T/bomrobot.csv" "$T/robot.csv"
current="--trace is the standard output file"
"$S" solve --iters 2 --trace "$T/o.csv" "$T/one.csv" >"$T/o.csv" 2>"$T/err"
rc=$?
expect_rc 2
err_has "the file is also the standard output"
current="fk FILE >> FILE"
cp "$T/s2000.csv" "$T/self.csv"
timeout 30 "$S" fk "$T/self.csv" >>"$T/self.csv" 2>"$T/err"
rc=$?
expect_rc 2
err_has "refused: the file is also the standard output"
check "fk's input survives" cmp -s "$T/s2000.csv" "$T/self.csv"
current="fk < FILE >> FILE"
timeout 30 "$S" fk <"$T/self.csv" >>"$T/self.csv" 2>"$T/err"
rc=$?
expect_rc 2
check "fk's stdin file survives" cmp -s "$T/s2000.csv" "$T/self.csv"
current="solve FILE 2>> FILE"
cp "$T/bad.csv" "$T/self2.csv"
timeout 30 "$S" solve --iters 2 "$T/self2.csv" >"$T/out" 2>>"$T/self2.csv"
rc=$?
expect_rc 2
check "solve's input survives (the refusal is appended, as 2>> asks)" \
    cmp -s -n "$(wc -c <"$T/bad.csv")" "$T/bad.csv" "$T/self2.csv"
current="/dev/null as input and output is no clash"
"$S" fk </dev/null >/dev/null 2>"$T/err"
rc=$?
expect_rc 65
err_has "empty input"

# ---- 10. endless input, bounded messages --------------------------------------
current="solve /dev/zero ends"
timeout 30 "$S" solve /dev/zero >"$T/out" 2>"$T/err"
rc=$?
expect_rc 65
err_has "/dev/zero:1: no line end within 1048576 bytes"
current="robot --robot /dev/urandom ends, few messages"
timeout 30 "$S" robot --robot /dev/urandom >"$T/out" 2>"$T/err"
rc=$?
expect_rc 65
# (random bytes starting with '<' are read as a URDF and refused at once instead)
check "at most 21 messages ($(lines "$T/err"))" [ "$(lines "$T/err")" -le 21 ]
current="yes garbage | robot --robot - stops after 20 errors"
yes 'x,y' | timeout 30 "$S" robot --robot - >"$T/out" 2>"$T/err"
rc=$?
expect_rc 65
err_has "stopped reading after 20 errors: is this a robot file?"
check "at most 22 messages ($(lines "$T/err"))" [ "$(lines "$T/err")" -le 22 ]
current="yes | robot --robot - ends"
yes '0.1,0,0,0,-90,90' | timeout 30 "$S" robot --robot - >"$T/out" 2>"$T/err"
rc=$?
expect_rc 65
err_has "more than 16 joints"
awk 'BEGIN { print "x,y,z"; for (i = 0; i < 1000; i++) print "0.3,zero,0.6"; print "0.3,0.2,0.6" }' >"$T/many_bad.csv"
run "1000 bad rows: 100 messages and a count" 65 "$T/many_bad.csv" "$S" solve --iters 2 --no-times
check "at most 101 messages ($(lines "$T/err"))" [ "$(lines "$T/err")" -eq 101 ]
err_has "<stdin>: 900 more messages about this input not shown (at most 100 are)"
check "the good row still solved" [ "$(lines "$T/out")" -eq 2 ]
awk 'BEGIN { print "x,y,z"; for (i = 0; i < 2; i++) { s = ""; for (k = 0; k < 5000; k++) s = s "0"; print s } print "0.3,0.2,0.6" }' >"$T/long.csv"
run "long lines are still skipped" 65 "$T/long.csv" "$S" solve --iters 2 --no-times
check "the row after them solved" [ "$(lines "$T/out")" -eq 2 ]

# ---- 5. a directory, read errors -----------------------------------------------
run "a directory as input" 66 $NUL "$S" solve "$T"
err_has "$T: cannot open: Is a directory"
run "a directory as fk input" 66 $NUL "$S" fk "$T"
err_has "Is a directory"
run "a directory as the robot" 66 $NUL "$S" sample --robot "$T"
err_has "$T: cannot open: Is a directory"
run "a directory as stdin" 66 "$T" "$S" solve
err_has "<stdin>: cannot read: Is a directory"
if [ -r /proc/self/mem ]; then
    run "a read error says why" 65 $NUL "$S" solve /proc/self/mem
    err_has "/proc/self/mem:1: read error: Input/output error"
fi

# ---- 3. absurd robot files -------------------------------------------------------
if [ "$REAL" = float ]; then HUGE=3e38; else HUGE=1e308; fi
HUGE_G="${HUGE%e*}e+${HUGE#*e}"  # as %g prints it
printf 'a,alpha,d,theta,min,max\n0.1,0,0,0,-90,90\n%s,0,0,0,-90,90\n' $HUGE >"$T/huge_a.csv"
printf 'a,alpha,d,theta,min,max\n0.1,0,-%s,0,-90,90\n' $HUGE >"$T/huge_d.csv"
run "a huge link length (a)" 65 $NUL "$S" fk --robot "$T/huge_a.csv" 10 10
err_has "$T/huge_a.csv:3: joint 2: a = $HUGE_G m is beyond 1e+15 m"
run "a huge link length (d), solve" 65 "$T/one.csv" "$S" solve --iters 2 --robot "$T/huge_d.csv"
err_has "$T/huge_d.csv:2: joint 1: d = -$HUGE_G m is beyond 1e+15 m"
printf 'a,alpha,d,theta,min,max\nprismatic,0.1,0,0,0,0,%s\n' $HUGE >"$T/huge_p.csv"
run "a huge prismatic travel" 65 $NUL "$S" robot --robot "$T/huge_p.csv"
err_has "$T/huge_p.csv:2: joint 1: max = $HUGE_G m is beyond 1e+15 m"
printf 'frame,0,%s,0,0,0,0\n0.1,0,0,0,-90,90\n' $HUGE >"$T/huge_f.csv"
run "a huge frame offset" 65 $NUL "$S" robot --robot "$T/huge_f.csv"
err_has "$T/huge_f.csv:1: frame y = $HUGE_G m is beyond 1e+15 m"
run "a huge link length, sample" 65 $NUL "$S" sample --robot "$T/huge_a.csv"
check "no inf or nan in the output" sh -c "! grep -qi 'inf\|nan' '$T/out'"

# ---- 9. options that do nothing under the chosen variant -----------------------
run "--w-start under constriction" 2 "$T/one.csv" "$S" solve --solver pso --w-start 0.8
err_has "--w-start does nothing under --pso-variant constriction (the default)"
run "--w-end under constriction" 2 "$T/one.csv" "$S" solve --solver pso --pso-variant constriction --w-end 0.3
err_has "--w-end does nothing under --pso-variant constriction: it is a parameter of --pso-variant inertia"
run "--chi under inertia" 2 "$T/one.csv" "$S" solve --solver pso --pso-variant inertia --chi 0.7
err_has "--chi does nothing under --pso-variant inertia"
run "--w-start under inertia is taken" 0 "$T/one.csv" "$S" solve --solver pso --pso-variant inertia --w-start 0.8 --iters 2
run "--chi under constriction is taken" 0 "$T/one.csv" "$S" solve --solver pso --chi 0.7 --iters 2

run "--row-starts with --init" 2 "$T/one.csv" "$S" solve --solver hybrid --row-starts --init 0,0,0,0,0,0,0
err_has "--init does nothing with --row-starts"
run "--stop-at-tol under the hybrid" 2 "$T/one.csv" "$S" solve --solver hybrid --stop-at-tol
err_has "--stop-at-tol does nothing under --solver hybrid"
run "--stop-at-tol under abc is taken" 0 "$T/one.csv" "$S" solve --stop-at-tol --iters 2

# ---- 9b. values that do not survive conversion to the build's real ---------------
# (read as 0 they would switch a criterion off: rows far from the target 'ok')
if [ "$REAL" = float ]; then TINY=1e-50; else TINY=1e-400; fi
for o in "tol|--tol $TINY" "tol-rot|--tol-rot $TINY" "rot-weight|--rot-weight $TINY" \
         "chi|--solver pso --chi $TINY" "max-step|--solver hybrid --init 0,0,0,0,0,0,0 --max-step 1e-322"; do
    name=${o%%|*} args=${o#*|}
    # shellcheck disable=SC2086
    run "$args is refused" 2 "$T/one.csv" "$S" solve $args --iters 1 --pop 4
    err_has "--$name '"
    err_has "too small for this build's $REAL"
done
run "--tol 0 is still no criterion" 0 "$T/one.csv" "$S" solve --tol 0 --iters 1 --pop 4
run "--tol 0e-999 is 0" 0 "$T/one.csv" "$S" solve --tol 0e-999 --iters 1 --pop 4
run "--tol 1e-30 is taken" 0 "$T/one.csv" "$S" solve --tol 1e-30 --iters 1 --pop 4 --no-times
check "--tol 1e-30: a row 0.6 m away is not ok" [ "$(sed -n 2p "$T/out" | awk -F, '{ print $NF }')" = not_converged ]

# ---- 11. CFLAGS reach the link line ---------------------------------------------
if command -v make >/dev/null 2>&1; then
    current="CFLAGS on the link line"
    MAKEFLAGS= make -s -C "$ROOT" -n -B O="$T/mk" REAL=double CFLAGS=-DSWARMIK_LINK_MARK cli >"$T/mk.txt" 2>&1
    check "the link of swarmik lacks CFLAGS" \
        sh -c "grep -- '-o $T/mk/swarmik ' '$T/mk.txt' | grep -q -- -DSWARMIK_LINK_MARK"
    # compile lines: quiet by default, shown with V=1
    current="make: compile lines quiet, V=1 shows them"
    MAKEFLAGS= make --no-print-directory -C "$ROOT" O="$T/mq" REAL=double "$T/mq/obj/lib/rng.o" >"$T/mq.txt" 2>&1
    check "a compile line shown without V=1: $(head -c 200 "$T/mq.txt")" sh -c "! grep -q 'rng\.c' '$T/mq.txt'"
    check "the object was built" [ -s "$T/mq/obj/lib/rng.o" ]
    rm -f "$T/mq/obj/lib/rng.o"
    MAKEFLAGS= make --no-print-directory -C "$ROOT" O="$T/mq" REAL=double V=1 "$T/mq/obj/lib/rng.o" >"$T/mq.txt" 2>&1
    check "V=1 shows the compile line" grep -q -- '-c src/lib/rng\.c' "$T/mq.txt"
fi
# make test says first what it may install, one line per group, and ends with one line
current="mk/deps.sh plan"
sh "$ROOT/mk/deps.sh" plan test kdl >"$T/out" 2>"$T/err"
check "one line per group, saying why ($(head -c 200 "$T/out"))" \
    [ "$(grep -c '^deps: \(test\|kdl\) - .*: \(installed\|missing\)' "$T/out")" -eq 2 ]
printf 'a (double): 3 passed, 0 failed\n100%%: Checks: 5, Failures: 0, Errors: 0\nb: 2 passed, 1 failed\n' >"$T/log"
current="make test's summary line"
check "all passed: $(sh "$ROOT/mk/test_summary.sh" "$T/log" 0)" \
    [ "$(sh "$ROOT/mk/test_summary.sh" "$T/log" 0)" = "make test: FAILED (exit 0): 3 suites ran, 11 checks, 1 failed (the FAIL lines above)" ]
sed '$d' "$T/log" >"$T/log2"
check "the one line" [ "$(sh "$ROOT/mk/test_summary.sh" "$T/log2" 0)" = "make test: 2 suites, 8 checks, 0 failed" ]

# ---- unclear messages -------------------------------------------------------------
printf 'x,y,z\n0.3\r,0.2,0.6\n' >"$T/cr.csv"
run "a stray CR is shown" 65 "$T/cr.csv" "$S" solve --iters 2
err_has "x: '0.3\\r' is not a number"
printf 'x,y,z\r0.3,0.2,0.6\r' >"$T/cronly.csv"
run "CR-only line ends" 65 "$T/cronly.csv" "$S" solve --iters 2
err_has "carriage return (CR): are the line ends CR only?"
printf '\377\376x\000,\000y\000,\000z\000\n\0000\000.\0003\000,\0000\000,\0000\000\n\000' >"$T/utf16.csv"
run "UTF-16 input" 65 "$T/utf16.csv" "$S" solve --iters 2
err_has "the input looks like UTF-16"
check "UTF-16: one message" [ "$(lines "$T/err")" -eq 1 ]
printf '#id,x,y,z\n1,0.3,0.2,0.6\n' >"$T/hash.csv"
run "a header starting with #" 65 "$T/hash.csv" "$S" solve --iters 2
err_has "<stdin>:1: this line names 'x' but starts with '#': it is a comment, not the header"
printf '# q1,q2,q3,q4,q5,q6,q7\n0,0,0,0,0,0,0\n' >"$T/hashfk.csv"
run "a header starting with # (fk)" 65 "$T/hashfk.csv" "$S" fk
err_has "<stdin>:1: this line names 'q1' but starts with '#'"
printf 'x,y,z\n1e39,0,0\n' >"$T/e39.csv"
if [ "$REAL" = float ]; then
    run "1e39 in float" 65 "$T/e39.csv" "$S" solve --iters 2
    err_has "x: '1e39' is out of range for float (at most 3.40282347e+38)"
else
    run "1e39 in double" 65 "$T/e39.csv" "$S" solve --iters 2
    err_has "x: '1e39' is beyond 1e+15 m"
fi
run "help solve extra" 2 $NUL "$S" help solve extra
err_has "help takes one COMMAND, got 'extra' after 'solve'"
err_lacks "unknown command"
for cmd in fk sample robot solve; do
    run "$cmd --version" 0 $NUL "$S" $cmd --version
    out_has "swarmik "
    run "$cmd -V" 0 $NUL "$S" $cmd -V
done
printf 'x,y,z\n\033[2J\033]0;pwned\007,0.2,0.6\n' >"$T/esc.csv"
run "escape bytes are not echoed raw" 65 "$T/esc.csv" "$S" solve --iters 2
err_has "x: '\\x1b[2J\\x1b]0;pwned\\x07' is not a number"
check "no ESC byte on stderr" sh -c "! grep -q \"$(printf '\033')\" '$T/err'"
awk 'BEGIN { print "x,y,z"; s = ""; for (k = 0; k < 5000; k++) s = s "0"; print s; print "0.3,0.2,0.6" }' >"$T/long1.csv"
run "--strict does not say skipped" 65 "$T/long1.csv" "$S" solve --iters 2 --strict
err_has "line longer than 4096 bytes, stopped (--strict)"
err_lacks "skipped"
run "--trace into a missing folder says why" 2 "$T/one.csv" "$S" solve --trace "$T/no/such/t.csv"
err_has "cannot open for writing: No such file or directory"

# RFC 4180 accepted except line breaks inside quotes (section 2.6), refused by name
printf 'id,x,y,z,note\n1,0.3,0.2,0.6,"a ""b"", c"\n2,0.3,0.2,0.6,"two\nlines"\n3,0.1,-0.4,0.5,x\n' >"$T/rfc.csv"
run "a line break inside quotes" 65 "$T/rfc.csv" "$S" solve --iters 2 --no-times
err_has "<stdin>:3: unterminated quoted field: a line break inside quotes (RFC 4180 section 2.6) is not read"
check "the rows around it solved (ids 1 and 3)" [ "$(cut -d, -f1 "$T/out" | tr '\n' ' ')" = "id 1 3 " ]

# ---- newcomer friction ----------------------------------------------------------
# fk --frames prints the tip with the bits of fk (and --pose those of fk --pose).
"$S" sample -n 300 --seed 4 >"$T/s300.csv" 2>/dev/null
for p in "" --pose; do
    current="fk --frames $p: the tip row is fk $p's row"
    "$S" fk $p "$T/s300.csv" >"$T/plain.csv" 2>"$T/err"
    "$S" fk --frames $p "$T/s300.csv" 2>>"$T/err" | awk -F, -v n=$J 'NR == 1 || $2 == n' |
        cut -d, -f1,3- >"$T/tips.csv"
    check "fk --frames $p tip rows differ from fk $p ($(cmp "$T/plain.csv" "$T/tips.csv" 2>&1 | head -1))" \
        cmp -s "$T/plain.csv" "$T/tips.csv"
done

t_end
