#!/bin/sh
# mk/deps.sh GROUP - install the Debian packages a make target needs.
#
#   test      check pkg-config libexpat1-dev (make test; required)
#   urdf      pkg-config libexpat1-dev (URDF reading in the CLI: make demo
#                                    installs it, or builds without URDF)
#   plots     gnuplot-nox            (make demo/plots; optional)
#   firmware  gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
#                                    (make firmware, firmware-run; optional)
#   riscv     gcc-riscv64-unknown-elf (the RISC-V build of firmware-test; optional)
#   parallel  parallel               (GNU parallel: the docs' sharding, its check
#                                    in make test; optional)
#   ssh       openssh-server openssh-client rsync parallel
#                                    (the many-machine reach test over ssh to
#                                    127.0.0.1 in make test; optional)
#   fuzz      clang libclang-rt-14-dev (make fuzz; optional)
#   bench     liborocos-kdl-dev g++  (the KDL peer in make bench; optional)
#   kdl       liborocos-kdl-dev libkdl-parser-dev liburdfdom-dev g++
#                                    (the KDL check of URDF chains in make test; optional)
#   fcl       libfcl-dev g++         (the FCL check of collision distances in make test; optional)
#   analyze   cppcheck clang-tidy    (make analyze; optional)
#   memcheck  valgrind               (make memcheck; optional)
#
# apt-get runs with --no-install-recommends (gnuplot-nox alone, not 95
# packages) and its progress shows on stderr.
# Installs with apt-get as root, or through sudo when it needs no password.
# Where it can do neither it prints the one command to run and exits 1.
#
#   mk/deps.sh plan GROUP...   says first, one line per group, what each
#                              needs, why, and whether it is there or will be
#                              installed (make test and make demo start so).
set -u

# info GROUP: sets pkgs, probe and why for GROUP; 1 for an unknown group.
info() {
    case $1 in
    test)     pkgs="check pkg-config libexpat1-dev"; why="the unit tests (Check) and URDF reading (expat)"
              probe='pkg-config --exists check && pkg-config --exists expat' ;;
    urdf)     pkgs="pkg-config libexpat1-dev"; why="URDF reading in the command line (expat)"
              probe='pkg-config --exists expat' ;;
    plots)    pkgs="gnuplot-nox"; why="the figures"; probe='command -v gnuplot' ;;
    riscv)    pkgs="gcc-riscv64-unknown-elf"; why="the RISC-V build of the firmware check"
              probe='command -v riscv64-unknown-elf-gcc' ;;
    parallel) pkgs="parallel"; why="GNU parallel, for the sharding check"
              probe='parallel --version 2>/dev/null | grep -q "GNU parallel"' ;;
    ssh)      pkgs="openssh-server openssh-client rsync parallel"; why="the reach map over ssh (GNU parallel -S)"
              probe='test -x /usr/sbin/sshd && command -v ssh && command -v rsync && parallel --version 2>/dev/null | grep -q "GNU parallel"' ;;
    firmware) pkgs="gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm"
              why="the Cortex-M4F image and its QEMU run"
              probe='command -v arm-none-eabi-gcc && command -v qemu-system-arm' ;;
    fuzz)     pkgs="clang libclang-rt-14-dev"; why="the sanitizer and fuzzer builds (clang)"
              probe='echo "int LLVMFuzzerTestOneInput(const char *d, unsigned long n) { return d[0] * (int)n; }" | clang -fsanitize=fuzzer -x c - -o /dev/null' ;;
    bench)    pkgs="liborocos-kdl-dev g++"; why="the Orocos KDL peer in the benchmarks"
              probe='pkg-config --exists orocos-kdl' ;;
    kdl)      pkgs="liborocos-kdl-dev libkdl-parser-dev liburdfdom-dev g++"
              why="the check of URDF chains against Orocos KDL (optional; pulls in ROS libraries, boost and cmake)"
              probe='pkg-config --exists orocos-kdl && test -e /usr/include/kdl_parser/kdl_parser.hpp && command -v g++' ;;
    fcl)      pkgs="libfcl-dev g++"; why="the check of collision distances against FCL"
              probe='pkg-config --exists fcl && command -v g++' ;;
    analyze)  pkgs="cppcheck clang-tidy"; why="the static analysis"; probe='command -v cppcheck && command -v clang-tidy' ;;
    memcheck) pkgs="valgrind"; why="the valgrind run"; probe='command -v valgrind' ;;
    *) return 1 ;;
    esac
}

# can_install: sets sudo; 1 when this user cannot run apt-get as root.
can_install() {
    if [ "$(id -u)" = 0 ]; then
        sudo=""
    elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
        sudo="sudo -n"
    else
        return 1
    fi
    command -v apt-get >/dev/null 2>&1
}

# DEPS_ABSENT="GROUP ...": take these groups as missing and not installable
# here (to try what a fresh machine without them does: make demo's fallbacks).
absent() {
    case " ${DEPS_ABSENT:-} " in *" $1 "*) return 0 ;; esac
    return 1
}
present() {
    ! absent "$1" && sh -c "$probe" >/dev/null 2>&1
}

group=${1:-test}
if [ "$group" = plan ]; then
    shift
    for g in "$@"; do
        info "$g" || { echo "deps.sh: unknown group '$g'" >&2; exit 2; }
        if present "$g"; then
            state="installed"
        elif ! absent "$g" && can_install; then
            state="missing: will be installed with apt-get"
        else
            state="missing (cannot install here: sudo apt-get install $pkgs)"
        fi
        echo "deps: $g - $why: $pkgs: $state"
    done
    exit 0
fi
info "$group" || { echo "deps.sh: unknown group '$group' (test, urdf, plots, firmware, riscv, parallel, ssh, fuzz, bench, kdl, fcl, analyze, memcheck)" >&2; exit 2; }

present "$group" && exit 0
if absent "$group"; then
    echo "deps.sh: $group needs: $pkgs (taken as missing: DEPS_ABSENT)" >&2
    exit 1
fi

if ! command -v apt-get >/dev/null 2>&1; then
    echo "deps.sh: $group needs: $pkgs, and this system has no apt-get; install them with its package manager" >&2
    exit 1
fi
if ! can_install; then
    echo "deps.sh: $group needs: $pkgs. Run: sudo apt-get install -y --no-install-recommends $pkgs" >&2
    exit 1
fi

echo "deps.sh: installing $pkgs (for $group) with apt-get" >&2
export DEBIAN_FRONTEND=noninteractive
# Progress on stderr (stdout may be a make recipe's output someone reads).
$sudo apt-get install -y --no-install-recommends $pkgs >&2 ||
    { $sudo apt-get update >&2 && $sudo apt-get install -y --no-install-recommends $pkgs >&2; }
if sh -c "$probe" >/dev/null 2>&1; then
    exit 0
fi
echo "deps.sh: could not install $pkgs. Run: sudo apt-get update && sudo apt-get install -y --no-install-recommends $pkgs" >&2
exit 1
