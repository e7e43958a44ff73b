#!/bin/sh
# tests/cli/reach_ssh.sh SWARMIK - a reachability map over two "machines" with GNU
# parallel and ssh, for real: the same bytes as one process.
#
# An sshd from openssh-server listens on a free loopback port with a host key and a
# user key made here (nothing outside the scratch folder is read or kept; as root,
# sshd's privilege separation directory /run/sshd is made when missing and removed
# again; MaxStartups above the connections parallel opens at once, which sshd's
# default of 10 unauthenticated ones drops at random on a loaded machine); an ssh
# config names two hosts, ssh-a and ssh-b, both 127.0.0.1.  Then the
# recipe of docs/reach.md: parallel -S 2/ssh-a,2/ssh-b sends the binary (--basefile)
# and the robot (--transferfile), runs one --part per job in a work folder per host
# (--wd .../{host}), brings each part back (--return) and removes what it sent
# (--cleanup); and the stdout recipe (parts on parallel's stdout).  Both merged
# must be the bytes of one process.  Skipped, with the reason, where sshd, ssh,
# rsync or parallel is missing or sshd cannot start.  Bounded: every command under
# timeout, sshd killed on exit.
set -u
S=${1:?usage: reach_ssh.sh SWARMIK}
case $S in /*) ;; *) S=$(pwd)/$S ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
SSHD=$(command -v sshd || echo /usr/sbin/sshd)
skip() { echo "reach ssh test: skipped: $*"; exit 0; }
for tool in parallel ssh ssh-keygen rsync; do
    command -v "$tool" >/dev/null 2>&1 || skip "$tool is not installed"
done
[ -x "$SSHD" ] || skip "sshd is not installed (openssh-server)"

T=$(mktemp -d "${TMPDIR:-/tmp}/swarmik-ssh.XXXXXX")
made_run_sshd=""
sshd_pid=""
cleanup() {
    [ -n "$sshd_pid" ] && kill "$sshd_pid" 2>/dev/null
    [ -n "$made_run_sshd" ] && rmdir /run/sshd 2>/dev/null
    rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

if [ "$(id -u)" = 0 ] && [ ! -d /run/sshd ]; then
    mkdir -m 755 /run/sshd 2>/dev/null || skip "sshd as root needs /run/sshd, which cannot be made"
    made_run_sshd=1
fi
ssh-keygen -q -t ed25519 -N '' -C swarmik-test-host -f "$T/host_key" || skip "ssh-keygen failed"
ssh-keygen -q -t ed25519 -N '' -C swarmik-test-user -f "$T/user_key" || skip "ssh-keygen failed"
cp "$T/user_key.pub" "$T/authorized_keys"
user=$(id -un)

# A free port: try a few, sshd says when it cannot bind.
started=""
for try in 1 2 3 4 5; do
    port=$(awk -v s="$$$try" 'BEGIN { srand(s); print 20000 + int(rand() * 40000) }')
    cat >"$T/sshd_config" <<EOF
Port $port
ListenAddress 127.0.0.1
HostKey $T/host_key
PidFile $T/sshd.pid
AuthorizedKeysFile $T/authorized_keys
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
StrictModes no
PermitRootLogin prohibit-password
AllowUsers $user
MaxStartups 100
MaxSessions 100
LogLevel ERROR
EOF
    "$SSHD" -D -e -f "$T/sshd_config" 2>"$T/sshd.log" &
    sshd_pid=$!
    printf '[127.0.0.1]:%s %s\n' "$port" "$(cut -d' ' -f1,2 "$T/host_key.pub")" >"$T/known_hosts"
    cat >"$T/ssh_config" <<EOF
Host ssh-a ssh-b
    HostName 127.0.0.1
    Port $port
    User $user
    IdentityFile $T/user_key
    IdentitiesOnly yes
    UserKnownHostsFile $T/known_hosts
    StrictHostKeyChecking yes
    BatchMode yes
    ConnectTimeout 5
    LogLevel ERROR
EOF
    i=0
    while [ $i -lt 30 ]; do
        if timeout 10 ssh -F "$T/ssh_config" ssh-a true </dev/null 2>"$T/ssh.err"; then started=1; break; fi
        kill -0 "$sshd_pid" 2>/dev/null || break
        sleep 0.2
        i=$((i + 1))
    done
    [ -n "$started" ] && break
    kill "$sshd_pid" 2>/dev/null
    wait "$sshd_pid" 2>/dev/null
    sshd_pid=""
done
[ -n "$started" ] || skip "sshd could not start on a loopback port: $(head -c 300 "$T/sshd.log" "$T/ssh.err" 2>/dev/null | tr '\n' ' ')"

passed=0
failed=0
check() { # WHAT A B
    if cmp -s "$2" "$3"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: reach ssh: $1 differ" >&2; diff "$2" "$3" | head -5 >&2; fi
}
merge() { # PARTS... : one header, the rows sorted by voxel
    { head -1 "$1"; for f in "$@"; do sed 1d "$f"; done | LC_ALL=C sort -t, -k1,1g -k2,2g -k3,3g; }
}

mkdir -p "$T/local" "$T/remote"
cp "$S" "$T/local/swarmik"
cp "$ROOT/data/robots/iiwa14.urdf" "$T/local/"
cd "$T/local" || exit 1
MAP="--robot iiwa14.urdf --tip iiwa_link_ee --step 0.4 -k 4 --rolls 2 --seed 5"
./swarmik reach $MAP >one.csv 2>"$T/err" || { echo "FAIL: reach ssh: one process: $(head -c 300 "$T/err")" >&2; exit 1; }
P="parallel --will-cite --ssh 'ssh -F $T/ssh_config' -S 2/ssh-a,2/ssh-b"

# Files: the binary and the robot sent, each part returned as a file.
timeout 300 sh -c "$P --plus --wd '$T/remote/{host}' --basefile swarmik --transferfile iiwa14.urdf \
    --return part.{}.csv --cleanup \
    './swarmik reach $MAP --part {}/4 > part.{}.csv' ::: 1 2 3 4" </dev/null 2>"$T/err"
rc=$?
if [ $rc -eq 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: reach ssh: parallel --return exits $rc: $(head -c 300 "$T/err")" >&2; fi
merge part.*.csv >files.csv
check "4 returned parts and one process" files.csv one.csv
# Every job ran on one of the two hosts, and --cleanup left nothing there.
left=$(find "$T/remote" -type f 2>/dev/null | wc -l)
if [ "$left" -eq 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: reach ssh: --cleanup left $left files" >&2; fi

# Stdout: the parts come back on parallel's standard output.
timeout 300 sh -c "$P --plus --wd '$T/remote/{host}' --basefile swarmik --transferfile iiwa14.urdf --cleanup \
    './swarmik reach $MAP --part {}/3' ::: 1 2 3" </dev/null >stdout.csv 2>"$T/err"
rc=$?
if [ $rc -eq 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: reach ssh: parallel stdout exits $rc: $(head -c 300 "$T/err")" >&2; fi
{ head -1 one.csv; grep -v '^x,' stdout.csv | LC_ALL=C sort -t, -k1,1g -k2,2g -k3,3g; } >merged.csv
check "3 parts on stdout and one process" merged.csv one.csv

echo "reach ssh tests: $passed passed, $failed failed (GNU parallel -S 2/ssh-a,2/ssh-b over sshd on 127.0.0.1:$port)"
[ "$failed" -eq 0 ]
