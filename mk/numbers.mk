# mk/numbers.mk - the CLI's number text (src/cli/shortest.c) against printf/strtod.
#
#   numbers-test        (in make test, both precisions) tests/numbers/numbers.c:
#                       the 128-bit table, the exact scaling, edge cases and
#                       NUMBERS_COUNT x 8 random values, byte for byte against the
#                       former printf/strtod code, every text read back
#   make numbers-long   the same with NUMBERS_LONG_COUNT values (a few minutes)
#   mk/gen_pow10.py regenerates src/cli/pow10_table.h (python3; not needed to build)

NUMBERS := $(BUILD)/check_numbers
NUMBERS_COUNT ?= 150000
NUMBERS_LONG_COUNT ?= 20000000
NUMBERS_PORTABLE_COUNT ?= 20000

.PHONY: numbers-test numbers-long

DEPFILES += $(BUILD)/obj/numbers/numbers.d
$(BUILD)/obj/numbers/%.o: tests/numbers/%.c $(BUILD)/obj/numbers/%.d $(BUILD_CONFIG)
	@mkdir -p $(@D)
	$(COMPILE) -Isrc/cli -c $< -o $@

# shortest.o is the CLI's own object.
$(NUMBERS): $(BUILD)/obj/numbers/numbers.o $(BUILD)/obj/cli/shortest.o
	$(LINK) -o $@ $^ $(LINK_LIBS)

# the same tests on the 32-bit-product path of compilers without a 128-bit type
$(NUMBERS)-portable: tests/numbers/numbers.c src/cli/shortest.c src/cli/shortest.h src/cli/pow10_table.h
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -DSHORTEST_PORTABLE -Isrc/cli $(LDFLAGS) -o $@ tests/numbers/numbers.c src/cli/shortest.c $(LINK_LIBS)

numbers-test: $(NUMBERS) $(NUMBERS)-portable
	$(NUMBERS) $(NUMBERS_COUNT)
	$(NUMBERS)-portable $(NUMBERS_PORTABLE_COUNT)

numbers-long: $(NUMBERS)
	$(NUMBERS) $(NUMBERS_LONG_COUNT)
