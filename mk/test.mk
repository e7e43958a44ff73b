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

.PHONY: test check check-one test-all deps-test registry-test unit-test abi-test cxx-test install-test

# test runs test-all with its output also in $(TEST_LOG), then prints one
# line from the suites' own summary lines there (mk/test_summary.sh):
# "make test: N suites, M checks, 0 failed".
TEST_LOG = $(O)/make-test.log
test:
	@mkdir -p $(O); rm -f $(TEST_LOG).rc
	@{ $(MAKE) --no-print-directory test-all; echo $$? >$(TEST_LOG).rc; } 2>&1 | tee $(TEST_LOG)
	@sh mk/test_summary.sh $(TEST_LOG) "$$(cat $(TEST_LOG).rc)"
check: test

test-all: deps-test registry-test
	@$(MAKE) --no-print-directory REAL=double check-one
	@$(MAKE) --no-print-directory REAL=float check-one
	@$(MAKE) --no-print-directory install-test

# First what make test needs and may install, one line per group, then the
# required group (the optional ones install or skip in their own suites).
deps-test:
	@sh mk/deps.sh plan test kdl fcl
	@sh mk/deps.sh test

# Keeps this file the one list: a suite registered elsewhere fails make test;
# and every shell suite uses the one harness, tests/lib.sh.
SHELL_SUITES = tests/cli/run.sh tests/cli/urdf.sh tests/cli/paths.sh tests/cli/pose.sh \
    tests/cli/refine.sh tests/demo/test_demo.sh tests/determinism/run.sh tests/faults/run.sh \
    tests/golden/run.sh tests/install/run.sh tests/kdl/run.sh tests/docs/run.sh tests/layout/run.sh \
    tests/fcl/run.sh tests/cli/keepout.sh
registry-test:
	@if grep -n '^\(check-one\|test\|test-all\) *:' Makefile $(filter-out mk/test.mk,$(wildcard mk/*.mk)); then \
	    echo "registry-test: FAIL: register the suites above in mk/test.mk instead" >&2; exit 1; fi
	@for f in $(SHELL_SUITES); do \
	    grep -q '^\. .*lib\.sh' $$f && grep -q '^t_begin ' $$f && grep -q '^t_end' $$f && \
	    ! grep -q '^\(passed\|failed\)=' $$f || \
	    { echo "registry-test: FAIL: $$f does not use tests/lib.sh (t_begin ... t_end)" >&2; exit 1; }; \
	done

# --- once per make test --------------------------------------------------------
test-all: firmware-test    # mk/firmware.mk: Cortex-M4F heap-free link, QEMU run, RISC-V
test-all: simd-test        # mk/simd.mk: the SSE2 and microcontroller paths against tests/golden
test-all: layout-test      # below: each folder includes only what its room may (tests/layout)
test-all: docs-test        # below: every example of README.md and docs/ as pasted (tests/docs)
test-all: fcl-test         # below: collision distances against FCL (tests/fcl; double)
test-all: reach-ssh-test   # mk/cli.mk: a reach map over ssh to two hosts on 127.0.0.1 with GNU parallel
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
check-one: keepout-cli-test  # mk/cli.mk: collision model files, fk --clearance (tests/cli/keepout.sh)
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
	@$(MAKE) -s --no-print-directory REAL=double lib cli
	@sh mk/deps.sh fcl >/dev/null || true
	@sh tests/fcl/run.sh '$(CXX)' $(O)/libswarmik.a $(O)/include $(O)/fcl/check $(O)/swarmik

unit-test: $(UNIT) $(CLI)
	@SWARMIK_CLI=$(CLI) $(UNIT)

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
	$(Q)$(CXX_OF_CC) -std=c++11 -Wall -Wextra -Wpedantic -Werror $(SWARMIK_CPPFLAGS) $(CPPFLAGS) \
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
