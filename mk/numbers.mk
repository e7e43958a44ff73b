# mk/numbers.mk - the CLI's number text (src/io/shortest.c) against printf/strtod,
# and its number reading (src/io/decimal.c) against strtod.
#
#   numbers-test        (in make test, both precisions) tests/numbers/numbers.c:
#                       the 128-bit table, the exact scaling, edge cases and
#                       NUMBERS_COUNT x 8 random values, byte for byte against the
#                       former printf/strtod code, every text read back, the digit
#                       code on all 10^8 8-digit groups
#                       tests/numbers/parse.c: PARSE_COUNT x ~9 strings (digit
#                       strings, printed doubles, half-way points, edges) read by
#                       the fast path and by strtod, to the same bits
#   make numbers-long   the same with NUMBERS_LONG_COUNT values, and every 8-digit
#                       group of the digit code (a few minutes)
#   make parse-long     the reading with PARSE_LONG_COUNT x ~9 strings (a few minutes)
#   make bench-numbers  ns per number of cli_real_text on a `solve --solver hybrid`
#                       output's reals, random bit patterns and the CLI's range,
#                       beside the same function at NUMBERS_REF (tests/numbers/bench.c;
#                       the reference is left out where git cannot give it); part of make bench
#   mk/gen_pow10.py regenerates src/io/pow10_table.h (python3; not needed to build)

NUMBERS := $(BUILD)/check_numbers
NUMBERS_COUNT ?= 150000
NUMBERS_LONG_COUNT ?= 20000000
NUMBERS_PORTABLE_COUNT ?= 20000
PARSE := $(BUILD)/check_parse
PARSE_COUNT ?= 100000
PARSE_LONG_COUNT ?= 10000000

.PHONY: numbers-test numbers-long

DEPFILES += $(BUILD)/obj/numbers/numbers.d
$(BUILD)/obj/numbers/%.o: tests/numbers/%.c $(BUILD)/obj/numbers/%.d $(BUILD_CONFIG)
	@mkdir -p $(@D)
	$(COMPILE) $(CLI_INC) -c $< -o $@

# shortest.o is the CLI's own object.
$(NUMBERS): $(BUILD)/obj/numbers/numbers.o $(BUILD)/obj/io/shortest.o
	$(LINK) -o $@ $^ $(LINK_LIBS)

# the same tests on the 32-bit-product path of compilers without a 128-bit type
$(NUMBERS)-portable: tests/numbers/numbers.c tests/numbers/splitmix64.h src/io/shortest.c src/io/shortest.h src/io/pow10_table.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -DSHORTEST_PORTABLE $(CLI_INC) $(LDFLAGS) -o $@ tests/numbers/numbers.c src/io/shortest.c $(LINK_LIBS)

numbers-test: $(NUMBERS) $(NUMBERS)-portable $(PARSE) $(PARSE)-portable
	$(NUMBERS) $(NUMBERS_COUNT)
	$(NUMBERS)-portable $(NUMBERS_PORTABLE_COUNT)
	$(PARSE) $(PARSE_COUNT)
	$(PARSE)-portable $(NUMBERS_PORTABLE_COUNT)

numbers-long: $(NUMBERS)
	$(NUMBERS) $(NUMBERS_LONG_COUNT)

# tests/numbers/parse.c: the CLI's number reading (src/io/decimal.c) against strtod
.PHONY: parse-long
DEPFILES += $(BUILD)/obj/numbers/parse.d
$(PARSE): $(BUILD)/obj/numbers/parse.o $(BUILD)/obj/io/decimal.o $(BUILD)/obj/io/shortest.o
	$(LINK) -o $@ $^ $(LINK_LIBS)
$(PARSE)-portable: tests/numbers/parse.c tests/numbers/splitmix64.h src/io/decimal.c src/io/decimal.h src/io/shortest.c src/io/shortest.h src/io/pow10_table.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -DSHORTEST_PORTABLE $(CLI_INC) $(LDFLAGS) -o $@ tests/numbers/parse.c src/io/decimal.c src/io/shortest.c $(LINK_LIBS)
parse-long: $(PARSE)
	$(PARSE) $(PARSE_LONG_COUNT)

# tests/numbers/bench.c: ns per number, this tree's cli_real_text beside NUMBERS_REF's
# (default: the last commit before the formatting was made faster), whose shortest.c
# is compiled with every public name prefixed "ref_" so both link into one program.
NUMBERS_REF ?= 72663e05ff0c40f83652afdffd67a37ed09bb0a8
NUMBERS_REF_DIR = $(BUILD)/numbers-ref/$(NUMBERS_REF)
NUMBERS_REF_NAMES = cli_real_text cli_scaled_floor cli_scaled_floor_slow cli_pow10_min \
    cli_pow10_max cli_pow10_entry cli_mul64
BENCH_NUMBERS = $(NUMBERS_REF_DIR)/bench_numbers
.PHONY: bench-numbers
$(NUMBERS_REF_DIR)/shortest.o:
	@rm -rf $(@D) && mkdir -p $(@D)
	@for d in src/io src/cli; do \
	    if git archive $(NUMBERS_REF) $$d/shortest.c $$d/shortest.h $$d/pow10_table.h 2>/dev/null | \
	        tar -x -C $(@D); then \
	        $(CC) $(ALL_CFLAGS) $(foreach f,$(NUMBERS_REF_NAMES),-D$(f)=ref_$(f)) \
	            -c $(@D)/$$d/shortest.c -o $@; break; fi; \
	done; test -e $@ || echo "bench-numbers: no reference: git cannot give $(NUMBERS_REF)"
$(BENCH_NUMBERS): tests/numbers/bench.c tests/numbers/splitmix64.h src/io/shortest.h $(BUILD)/obj/io/shortest.o $(NUMBERS_REF_DIR)/shortest.o
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(CLI_INC) $(if $(wildcard $(NUMBERS_REF_DIR)/shortest.o),-DBENCH_REF) $(LDFLAGS) \
	    -o $@ tests/numbers/bench.c $(BUILD)/obj/io/shortest.o $(wildcard $(NUMBERS_REF_DIR)/shortest.o) $(LINK_LIBS)
bench-numbers: $(BENCH_NUMBERS) $(CLI)
	@$(CLI) sample -n 2000 --seed 11 | cut -d, -f1-4 | $(CLI) solve --solver hybrid --seed 5 -q \
	    > $(BUILD)/bench-numbers-solve.csv
	@echo "== numbers: ns per number of cli_real_text, fastest of $(BENCH_NUMBERS_REPS) passes; speedup: the median ratio over the passes, vs $(NUMBERS_REF)"
	@$(BENCH_NUMBERS) -r $(BENCH_NUMBERS_REPS) $(BUILD)/bench-numbers-solve.csv | tee $(BUILD)/bench-numbers.out
BENCH_NUMBERS_REPS ?= 11
bench: bench-numbers
