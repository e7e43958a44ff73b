# mk/test.mk - make test: every suite is registered here, and only here.
#
#   make test        deps-test, then every per-precision suite (check-one) in
#                    REAL=double and REAL=float, then the suites that run once
#   make check       the same
#   make check-one   the per-precision suites of one REAL (make sanitize runs
#                    them under ASan+UBSan); make -j check-one runs them at once
#
# A suite prints one summary line; anything it cannot run (a missing tool)
# prints "skipped" and why.  No suite measures time (make bench does).  Each
# suite's rule sits with its area (mk/cli.mk, ...); new suites: one line here.

.PHONY: test check check-one deps-test registry-test unit-test abi-test cxx-test install-test

test: deps-test registry-test
	$(MAKE) --no-print-directory REAL=double check-one
	$(MAKE) --no-print-directory REAL=float check-one
	$(MAKE) --no-print-directory install-test
check: test

deps-test:
	@sh mk/deps.sh test

# Keeps this file the one list: a suite registered elsewhere fails make test.
registry-test:
	@if grep -n '^\(check-one\|test\) *:' Makefile $(filter-out mk/test.mk,$(wildcard mk/*.mk)); then \
	    echo "registry-test: FAIL: register the suites above in mk/test.mk instead" >&2; exit 1; fi

# --- once per make test --------------------------------------------------------
test: firmware-test        # mk/firmware.mk: Cortex-M4F heap-free link, QEMU run, RISC-V
test: simd-test            # mk/simd.mk: the SSE2 and microcontroller paths against tests/golden
test: layout-test          # below: each folder includes only what its room may (tests/layout)
test: docs-test            # below: every example of README.md and docs/ as pasted (tests/docs)
test: fcl-test             # below: collision distances against FCL (tests/fcl; double)
test: reach-ssh-test       # mk/cli.mk: a reach map over ssh to two hosts on 127.0.0.1 with GNU parallel
#     install-test         # below: run by the recipe above, after both precisions

# --- per precision (check-one) -------------------------------------------------
check-one: unit-test         # below: the Check unit suites (tests/unit)
check-one: abi-test          # below: every exported symbol carries the ABI tag
check-one: cxx-test          # below: a C++ program on the headers and the library
check-one: cli-test          # mk/cli.mk: tests/cli/run.sh drives the binary
check-one: golden-test       # mk/cli.mk: answers bit-identical to tests/golden
check-one: paths-test        # mk/cli.mk: tests/cli/paths.sh, warm starts and continuity
check-one: solutions-test    # mk/cli.mk: tests/cli/solutions.sh, --solutions vs a closed form
check-one: refine-cli-test   # mk/bench.mk: the hybrid solver and --refine
check-one: pose-cli-test     # mk/cli.mk: pose and tool-axis targets (tests/cli/pose.sh)
check-one: reach-cli-test    # mk/cli.mk: reachability maps (tests/cli/reach.sh)
check-one: demo-test         # mk/demo.mk: a small make demo run
check-one: determinism-test  # mk/hardening.mk: same seed, same bits; shards
check-one: limits-test       # mk/hardening.mk: bounded work (tests/limits)
check-one: fuzz-replay       # mk/hardening.mk: fuzz seeds and past crashes
check-one: faults-test       # mk/faults.mk: closed fds, full disk, signals, input = output, ...
check-one: numbers-test      # mk/numbers.mk: number text byte for byte vs printf/strtod
check-one: kdl-test          # mk/kdl.mk: the robot model against Orocos KDL (double, URDF=1)

.PHONY: layout-test docs-test
layout-test:
	@sh tests/layout/run.sh .

# The docs name build/swarmik: the double build, whatever REAL this make has.
docs-test:
	@$(MAKE) -s --no-print-directory REAL=double cli
	@sh tests/docs/run.sh . $(O)/swarmik '$(CC)'

# SWARMIK_CLI: the session suite runs the binary as the independent side.
# The collision module's distances against FCL, in double whatever REAL this make has.
.PHONY: fcl-test
fcl-test:
	@$(MAKE) -s --no-print-directory REAL=double lib
	@sh mk/deps.sh fcl >/dev/null || true
	@sh tests/fcl/run.sh '$(CXX)' $(O)/libswarmik.a $(O)/include $(O)/fcl/check

unit-test: $(UNIT) $(CLI)
	SWARMIK_CLI=$(CLI) $(UNIT)

# Every function the library exports ends in this build's configuration tag
# (include/swarmik/abi.h); the tag is what SWARMIK_ABI appends here.
abi-test: $(LIB)
	@tag=$$(printf '#include "swarmik/config.h"\nSWARMIK_ABI(x)\n' | \
	    $(CC) $(SWARMIK_CPPFLAGS) $(CPPFLAGS) -E -P -x c - | tail -1); \
	sh tests/abi/nm.sh '$(NM)' $(LIB) $(REAL) "$${tag#x}"

# A C++ consumer (tests/cxx/consumer.cpp): every public header compiled as C++
# with all warnings, linked with the C library (extern "C", the ABI names),
# run.  The C++ compiler of the C compiler's family (clang -> clang++), so that
# a sanitizer build's runtime matches; CFLAGS and LDFLAGS as for C.
CXX_CONSUMER := $(BUILD)/cxx_consumer
CXX_OF_CC = $(if $(findstring clang,$(notdir $(CC))),$(subst clang,clang++,$(CC)),$(CXX))
$(CXX_CONSUMER): tests/cxx/consumer.cpp $(LIB) $(HEADERS) $(BUILD_CONFIG)
	$(CXX_OF_CC) -std=c++11 -Wall -Wextra -Wpedantic -Werror $(SWARMIK_CPPFLAGS) $(CPPFLAGS) \
	    $(CFLAGS) $(LDFLAGS) -o $@ $< $(LIB) $(LINK_LIBS)
cxx-test: $(LIB)
	@for h in $(filter-out %/abi.h %/build_config.h,$(wildcard include/swarmik/*.h)); do \
	    grep -q 'extern "C"' $$h || { echo "cxx-test: FAIL: $$h has no extern \"C\" guards" >&2; exit 1; }; \
	done
	@if command -v $(firstword $(CXX_OF_CC)) >/dev/null 2>&1; then \
	    $(MAKE) -s --no-print-directory $(CXX_CONSUMER) && $(CXX_CONSUMER); \
	else echo "cxx-test: skipped, $(firstword $(CXX_OF_CC)) not installed"; fi

# make install of each precision into its own DESTDIR under $(O)/install-test,
# then programs built against them (tests/install/run.sh).
INSTALL_TEST_O = $(abspath $(O))/install-test
INSTALL_TEST_PREFIX = /opt/swarmik
install-test:
	@rm -rf $(INSTALL_TEST_O)
	@for r in float double; do \
	    $(MAKE) -s --no-print-directory REAL=$$r PREFIX=$(INSTALL_TEST_PREFIX) \
	        DESTDIR=$(INSTALL_TEST_O)/$$r install >/dev/null || exit 1; \
	done
	@sh tests/install/run.sh $(INSTALL_TEST_O) $(INSTALL_TEST_PREFIX) '$(CC)'
