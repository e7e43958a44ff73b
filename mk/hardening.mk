# mk/hardening.mk - sanitizers, valgrind, fuzzing, static analysis, stack use.
#
#   make sanitize   every suite of `make test` (both precisions) built with
#                   ASan + UBSan, any report fatal; output under build/sanitize
#   make analyze    cppcheck and clang-tidy (.clang-tidy), both precisions;
#                   any finding fails
#   make stack      -fstack-usage/-fcallgraph-info table of every public
#                   function: x86-64 double and float, Cortex-M4F float
#
# None of these is part of `make test`; CI (.ci/run) runs them after it.

.PHONY: sanitize analyze cppcheck clang-tidy stack

# --- sanitizers -----------------------------------------------------------
# float-cast-overflow is not in gcc's "undefined" group; a real converted to
# an integer out of range is undefined behaviour we want to hear about.
SANITIZE_O ?= build/sanitize
SANITIZE_FLAGS := -O1 -g -fno-omit-frame-pointer \
    -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
SANITIZE_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

sanitize: deps-test
	$(SANITIZE_ENV) $(MAKE) --no-print-directory O=$(SANITIZE_O) REAL=double \
	    CFLAGS='$(SANITIZE_FLAGS)' LDFLAGS='$(SANITIZE_FLAGS)' check-one
	$(SANITIZE_ENV) $(MAKE) --no-print-directory O=$(SANITIZE_O) REAL=float \
	    CFLAGS='$(SANITIZE_FLAGS)' LDFLAGS='$(SANITIZE_FLAGS)' check-one
	@echo "sanitize: all suites clean under ASan+UBSan, double and float"

# --- static analysis ------------------------------------------------------
# Shipped code and the fuzz targets; the unit tests too for cppcheck (its
# suppressions file says which false positives Check's macros cause).
ANALYZE_SRC = $(wildcard src/lib/*.c src/cli/*.c src/tools/*.c tests/fuzz/*.c)
ANALYZE_INC := -Iinclude -Isrc/lib -Isrc/cli
CPPCHECK_FLAGS := --enable=warning,style,performance,portability --std=c99 \
    --inline-suppr --suppressions-list=mk/cppcheck-suppressions.txt \
    --error-exitcode=1 --quiet

analyze: cppcheck clang-tidy

cppcheck:
	@sh scripts/deps.sh analyze
	@for r in DOUBLE FLOAT; do \
	    echo "cppcheck (SWARMIK_REAL_$$r)"; \
	    cppcheck $(CPPCHECK_FLAGS) $(ANALYZE_INC) -DSWARMIK_REAL_$$r \
	        $(ANALYZE_SRC) tests/unit/*.c || exit 1; \
	done

# clang-tidy prints "N warnings generated" for the suppressed system-header
# noise; drop those lines, keep its exit status.
clang-tidy:
	@sh scripts/deps.sh analyze
	@for r in DOUBLE FLOAT; do \
	    echo "clang-tidy (SWARMIK_REAL_$$r)"; \
	    out=$$(clang-tidy --quiet $(ANALYZE_SRC) -- -std=c99 $(ANALYZE_INC) \
	        -DSWARMIK_REAL_$$r 2>&1); rc=$$?; \
	    printf '%s\n' "$$out" | grep -v '^[0-9]* warnings* generated\.$$'; \
	    [ $$rc = 0 ] || exit 1; \
	done

# --- stack use ------------------------------------------------------------
# Own frame and worst chain below each public function (scripts/stack_usage.awk
# says what it counts).  -O2 as the default build; the Cortex-M4F column
# appears when arm-none-eabi-gcc is installed.
STACK_O ?= build/stack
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
	@awk -v root=$(STACK_O) -f scripts/stack_usage.awk $(STACK_O)/public.txt \
	    $$(find $(STACK_O) -name '*.ci' | sort)
