# mk/hardening.mk - sanitizers, valgrind, fuzzing, static analysis, stack use.
#
#   make sanitize   every per-precision suite of `make test` (check-one) built
#                   with ASan + UBSan in each precision of SANITIZE_REALS
#                   (default double float), any report fatal; output under
#                   $(O)/sanitize
#   make analyze    cppcheck and clang-tidy (.clang-tidy), both precisions;
#                   any finding fails
#   make stack      -fstack-usage/-fcallgraph-info table of every public
#                   function: x86-64 double and float, Cortex-M4F float
#
# None of these is part of `make test`; CI (.ci/run) runs them after it.

.PHONY: sanitize analyze loops cppcheck clang-tidy stack

# --- sanitizers -----------------------------------------------------------
# Every report also goes to a file under $(SANITIZE_O)/reports, and any file
# there fails the target: a test that ignores an exit status (a pipe, a
# 2>/dev/null) cannot hide a report.  exitcode 86 keeps a sanitizer's exit
# apart from the CLI's own statuses.  clang by default: gcc 12's combined
# ASan+UBSan runtime ignores log_path for UBSan reports (SANITIZE_CC=gcc
# works too, then a UBSan report is seen only through the exit status).
# float-cast-overflow is named because gcc's "undefined" group lacks it.
SANITIZE_O ?= $(O)/sanitize
SANITIZE_CC ?= clang
SANITIZE_FLAGS := -O1 -g -fno-omit-frame-pointer \
    -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
SANITIZE_LOG = $(abspath $(SANITIZE_O))/reports/report
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:exitcode=86:log_path=$(SANITIZE_LOG) \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=86:log_path=$(SANITIZE_LOG)

# SANITIZE_REALS: the precisions to run (CI runs double only, as it does for
# memcheck and fuzz: make test runs every one of these suites in float too,
# without the sanitizers).
SANITIZE_REALS ?= double float

sanitize: deps-test
	@sh mk/deps.sh plan fuzz && sh mk/deps.sh fuzz
	@rm -rf $(SANITIZE_O)/reports && mkdir -p $(SANITIZE_O)/reports
	@for r in $(SANITIZE_REALS); do \
	    case $$r in double|float) ;; *) echo "sanitize: SANITIZE_REALS: '$$r' is not double or float"; exit 2;; esac; \
	    echo "sanitize: check-one (REAL=$$r) under ASan+UBSan"; \
	    $(SANITIZE_ENV) $(MAKE) --no-print-directory O=$(SANITIZE_O) REAL=$$r CC=$(SANITIZE_CC) \
	        CFLAGS='$(SANITIZE_FLAGS)' LDFLAGS='$(SANITIZE_FLAGS)' check-one || exit 1; \
	done
	@if [ -n "$$(ls $(SANITIZE_O)/reports)" ]; then \
	    cat $(SANITIZE_O)/reports/*; echo "sanitize: reports above"; exit 1; fi
	@echo "sanitize: all suites clean under ASan+UBSan ($(SANITIZE_REALS))"

# --- static analysis ------------------------------------------------------
# Shipped code and the fuzz targets; the unit tests too for cppcheck (its
# suppressions file says which false positives Check's macros cause).
ANALYZE_SRC = $(wildcard src/lib/*.c src/cli/*.c src/io/*.c src/robotdesc/*.c src/tools/*.c tests/fuzz/*.c tests/limits/*.c)
ANALYZE_INC := -Iinclude -Isrc/lib $(CLI_INC)
CPPCHECK_FLAGS := --enable=warning,style,performance,portability --std=c99 \
    --inline-suppr --suppressions-list=mk/cppcheck-suppressions.txt \
    --error-exitcode=1 --quiet

analyze: loops cppcheck clang-tidy

# Every library loop with its condition; fails on while/do/goto or a for without one.
loops:
	@mkdir -p $(O); awk -f mk/loop_bounds.awk src/lib/*.c > $(O)/loops.txt || { cat $(O)/loops.txt; exit 1; }
	@tail -1 $(O)/loops.txt; echo "loops: the list is in $(O)/loops.txt"

cppcheck:
	@sh mk/deps.sh plan analyze && sh mk/deps.sh analyze
	@for r in DOUBLE FLOAT; do \
	    echo "cppcheck (SWARMIK_REAL_$$r)"; \
	    cppcheck $(CPPCHECK_FLAGS) $(ANALYZE_INC) -DSWARMIK_REAL_$$r \
	        $(ANALYZE_SRC) tests/unit/*.c || exit 1; \
	done

# One clang-tidy process per file: clang-tidy 14 given several files reports
# a false "uninitialized va_list" in a later one (valist checker state leaks
# between translation units).  It prints "N warnings generated" for the
# suppressed system-header noise; drop those lines, keep its exit status.
clang-tidy:
	@sh mk/deps.sh plan analyze && sh mk/deps.sh analyze
	@for r in DOUBLE FLOAT; do \
	    echo "clang-tidy (SWARMIK_REAL_$$r)"; \
	    for f in $(ANALYZE_SRC); do \
	        out=$$(clang-tidy --quiet $$f -- -std=c99 $(ANALYZE_INC) -DSWARMIK_REAL_$$r 2>&1); \
	        rc=$$?; \
	        printf '%s\n' "$$out" | grep -v '^[0-9]* warnings* generated\.$$' | grep . ; \
	        [ $$rc = 0 ] || exit 1; \
	    done; \
	done

# --- stack use ------------------------------------------------------------
# Own frame and worst chain below each public function (mk/stack_usage.awk
# says what it counts).  -O2 as the default build; the Cortex-M4F column
# appears when arm-none-eabi-gcc is installed.
STACK_O ?= $(O)/stack
STACK_FLAGS := -O2 -fstack-usage -fcallgraph-info=su
STACK_M4 := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16

stack:
	@rm -rf $(STACK_O)
	@$(MAKE) -s --no-print-directory O=$(STACK_O)/x86-64-double REAL=double \
	    CFLAGS='$(STACK_FLAGS)' lib
	@$(MAKE) -s --no-print-directory O=$(STACK_O)/x86-64-float REAL=float \
	    CFLAGS='$(STACK_FLAGS)' lib
	@if command -v arm-none-eabi-gcc >/dev/null 2>&1; then \
	    $(MAKE) -s --no-print-directory O=$(STACK_O)/cortex-m4f REAL=float \
	        CROSS_COMPILE=arm-none-eabi- CFLAGS='$(STACK_FLAGS) $(STACK_M4)' lib; \
	else echo "stack: arm-none-eabi-gcc not installed, Cortex-M4F column skipped"; fi
	@grep -ho 'swarmik_[a-z0-9_]*(' include/swarmik/*.h | tr -d '(' | sort -u \
	    > $(STACK_O)/public.txt
	@awk -v root=$(STACK_O) -f mk/stack_usage.awk $(STACK_O)/public.txt \
	    $$(find $(STACK_O) -name '*.ci' | sort)

# --- fuzzing ----------------------------------------------------------------
# tests/fuzz/fuzz_*.c: one libFuzzer target per parser of outside input and one
# for the library API (fuzz_solve); the parser targets link
# with the CLI's objects except main.o.  Two ways to run them:
#   make fuzz        clang + libFuzzer + ASan/UBSan, each target FUZZ_SECONDS
#                    (default 60) in each precision from tests/fuzz/corpus/NAME,
#                    new inputs kept in $(O)/fuzz[/float]/corpus/NAME, crashes
#                    in $(O)/fuzz[/float]/crash-NAME-*
#   fuzz-replay      part of `make test` (both precisions) and so of
#                    `make sanitize` (SANITIZE_REALS): every seed and every past crash
#                    (tests/fuzz/regress/NAME) replayed by tests/fuzz/replay.c
FUZZ_NAMES := $(patsubst tests/fuzz/%.c,%,$(sort $(wildcard tests/fuzz/fuzz_*.c)))
FUZZ_O ?= $(O)/fuzz
FUZZ_SECONDS ?= 60
FUZZ_MAXLEN ?= 8192
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all
# The CLI without main.o, as an archive: each target links only the parts it calls.
CLI_PARTS = $(BUILD)/fuzz/libcli.a

.PHONY: fuzz fuzz-bins fuzz-replay
.PRECIOUS: $(BUILD)/obj/fuzz/%.o

$(BUILD)/fuzz/libcli.a: $(filter-out $(BUILD)/obj/cli/main.o,$(CLI_OBJ))
	@mkdir -p $(@D)
	$(Q)rm -f $@
	$(Q)$(AR) $(ARFLAGS) $@ $^

DEPFILES += $(FUZZ_NAMES:%=$(BUILD)/obj/fuzz/%.d) $(BUILD)/obj/fuzz/replay.d
$(BUILD)/obj/fuzz/%.o: tests/fuzz/%.c $(BUILD)/obj/fuzz/%.d $(BUILD_CONFIG)
	@mkdir -p $(@D)
	$(Q)$(COMPILE) $(CLI_INC) -c $< -o $@

$(BUILD)/fuzz/replay/%: $(BUILD)/obj/fuzz/%.o $(BUILD)/obj/fuzz/replay.o $(CLI_PARTS) $(LIB)
	@mkdir -p $(@D)
	$(Q)$(LINK) -o $@ $^ $(CLI_LIBS) $(LINK_LIBS)

fuzz-replay: $(FUZZ_NAMES:%=$(BUILD)/fuzz/replay/%)
	@for t in $(FUZZ_NAMES); do \
	    $(BUILD)/fuzz/replay/$$t tests/fuzz/corpus/$$t tests/fuzz/regress/$$t || exit 1; \
	done

$(BUILD)/fuzz/libfuzzer/%: $(BUILD)/obj/fuzz/%.o $(CLI_PARTS) $(LIB)
	@mkdir -p $(@D)
	$(Q)$(LINK) -fsanitize=fuzzer -o $@ $^ $(CLI_LIBS) $(LINK_LIBS)

fuzz-bins: $(FUZZ_NAMES:%=$(BUILD)/fuzz/libfuzzer/%)

# FUZZ_REALS: the precisions to fuzz (CI fuzzes double only; make test replays
# every corpus in both, and make sanitize in each of SANITIZE_REALS).
FUZZ_REALS ?= double float

fuzz:
	@sh mk/deps.sh plan fuzz && sh mk/deps.sh fuzz
	@for r in $(FUZZ_REALS); do \
	    case $$r in double|float) ;; *) echo "fuzz: FUZZ_REALS: '$$r' is not double or float"; exit 2;; esac; \
	    $(MAKE) --no-print-directory O=$(FUZZ_O) REAL=$$r CC=clang \
	        CFLAGS='-O1 -g $(FUZZ_SAN) -fsanitize=fuzzer-no-link' fuzz-bins || exit 1; \
	done
	@for r in $(FUZZ_REALS); do \
	  b=$(FUZZ_O); [ $$r = float ] && b=$(FUZZ_O)/float; \
	  for t in $(FUZZ_NAMES); do \
	    mkdir -p $$b/corpus/$$t; \
	    echo "fuzz: $$t ($$r) for $(FUZZ_SECONDS) s"; \
	    $$b/fuzz/libfuzzer/$$t -max_total_time=$(FUZZ_SECONDS) -max_len=$(FUZZ_MAXLEN) \
	        -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
	        $$( [ -f tests/fuzz/$$t.dict ] && echo -dict=tests/fuzz/$$t.dict ) \
	        -artifact_prefix=$$b/crash-$$t- \
	        $$b/corpus/$$t tests/fuzz/corpus/$$t tests/fuzz/regress/$$t \
	        > $$b/$$t.log 2>&1 \
	    || { tail -40 $$b/$$t.log; echo "fuzz: $$t ($$r) FAILED, input in $$b/crash-$$t-*"; exit 1; }; \
	    awk '/stat::number_of_executed_units/ { e = $$2 } /stat::peak_rss_mb/ { m = $$2 } \
	        END { printf "  %s runs, peak RSS %s MB, no crash; ", e, m }' $$b/$$t.log; \
	    echo "corpus $$(ls $$b/corpus/$$t | wc -l) files"; \
	  done; \
	done

# --- valgrind ---------------------------------------------------------------
# The CLI tests (tests/cli/run.sh) and the fault tests (tests/faults/run.sh,
# without its signal checks, which valgrind's start-up outlasts, and its
# closed-descriptor checks: valgrind's log file takes the closed descriptor)
# drive a wrapper that runs the real binary under memcheck; the fuzz replays
# run under it too.  Any memcheck error, or a definite or indirect leak,
# fails.  Both precisions; output under $(O)/memcheck.  The binary is built
# -O1 -g so reports point at lines.
MEMCHECK_O ?= $(O)/memcheck
VALGRIND = valgrind -q --tool=memcheck --error-exitcode=99 --leak-check=full \
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect \
    --log-file=$(abspath $(BUILD))/vg/%p.log

.PHONY: memcheck memcheck-one

# MEMCHECK_REALS: the precisions to run (CI runs double only: valgrind is the
# slowest stage, and make test runs these suites in float too).
MEMCHECK_REALS ?= double float

memcheck:
	@sh mk/deps.sh plan memcheck && sh mk/deps.sh memcheck
	@for r in $(MEMCHECK_REALS); do \
	    case $$r in double|float) ;; *) echo "memcheck: MEMCHECK_REALS: '$$r' is not double or float"; exit 2;; esac; \
	    $(MAKE) --no-print-directory O=$(MEMCHECK_O) REAL=$$r CFLAGS='-O1 -g' memcheck-one || exit 1; \
	done
	@echo "memcheck: CLI tests, fault tests and fuzz replays clean under valgrind ($(MEMCHECK_REALS))"

memcheck-one: $(CLI) $(FUZZ_NAMES:%=$(BUILD)/fuzz/replay/%)
	@rm -rf $(BUILD)/vg && mkdir -p $(BUILD)/vg
	@printf '#!/bin/sh\nexec %s %s "$$@"\n' '$(VALGRIND)' '$(abspath $(CLI))' > $(BUILD)/vg/swarmik
	@chmod +x $(BUILD)/vg/swarmik
	@sh tests/cli/run.sh $(BUILD)/vg/swarmik $(REAL)
	@FAULTS_NO_SIGNALS=1 FAULTS_NO_CLOSED_FDS=1 sh tests/faults/run.sh $(BUILD)/vg/swarmik $(REAL)
	@for t in $(FUZZ_NAMES); do \
	    $(VALGRIND) $(BUILD)/fuzz/replay/$$t tests/fuzz/corpus/$$t tests/fuzz/regress/$$t \
	        >/dev/null || exit 1; \
	done
	@bad=0; for f in $(BUILD)/vg/*.log; do \
	    if [ -s "$$f" ]; then bad=1; cat "$$f"; fi; \
	done; \
	n=$$(ls $(BUILD)/vg/*.log | wc -l); \
	if [ $$bad = 0 ]; then echo "memcheck ($(REAL)): $$n processes, no errors, no leaks"; \
	else echo "memcheck ($(REAL)): errors above"; exit 1; fi

# --- determinism ------------------------------------------------------------
# In make test (both precisions) and so also under the sanitizers.
.PHONY: determinism-test
determinism-test: $(CLI)
	@sh tests/determinism/run.sh $(CLI) $(REAL)

# --- bounded work -------------------------------------------------------------
# tests/limits/limits.c: settings past the compile-time limits, or whose work
# would overflow a 32-bit long, are refused at init (in make test).
.PHONY: limits-test
DEPFILES += $(BUILD)/obj/limits/limits.d
$(BUILD)/obj/limits/%.o: tests/limits/%.c $(BUILD)/obj/limits/%.d $(BUILD_CONFIG)
	@mkdir -p $(@D)
	$(Q)$(COMPILE) -c $< -o $@
$(BUILD)/limits: $(BUILD)/obj/limits/limits.o $(LIB)
	$(Q)$(LINK) -o $@ $^ $(LINK_LIBS)
limits-test: $(BUILD)/limits
	@$(BUILD)/limits
