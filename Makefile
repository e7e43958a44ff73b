# swarmik - GNU Makefile.
#
#   make                 library build/libswarmik.a and tool build/swarmik (double)
#   make REAL=float      the same in single precision, under build/float/
#   make test            Check unit suites (and the other suites) in both precisions
#   make install         PREFIX=/usr/local DESTDIR= : library, headers, tool
#   make O=/tmp/out      build somewhere else than build/ (every output goes
#                        under O, and make clean removes O: give it its own folder)
#
# CC, CFLAGS, CPPFLAGS, LDFLAGS, LDLIBS, CROSS_COMPILE, PREFIX and DESTDIR are
# yours; the flags swarmik needs live in SWARMIK_* variables and are always
# added.  CFLAGS reach the link lines too (-fsanitize=..., -flto, -m32).

REAL ?= double
ifeq ($(filter $(REAL),double float),)
$(error REAL must be 'double' or 'float', not '$(REAL)')
endif

CROSS_COMPILE ?=
ifeq ($(origin CC),default)
CC = $(CROSS_COMPILE)gcc
endif
ifeq ($(origin AR),default)
AR = $(CROSS_COMPILE)ar
endif
CFLAGS ?= -O2 -g
ARFLAGS = rcs
PREFIX ?= /usr/local
DESTDIR ?=
INSTALL ?= install

# O is the output root; each precision and target gets its own folder in it.
O ?= build
ifeq ($(CROSS_COMPILE),)
BUILD := $(O)$(if $(filter float,$(REAL)),/float)
else
BUILD := $(O)/$(patsubst %-,%,$(CROSS_COMPILE))-$(REAL)
endif

SWARMIK_REALDEF := $(if $(filter float,$(REAL)),-DSWARMIK_REAL_FLOAT,-DSWARMIK_REAL_DOUBLE)
SWARMIK_WARN := -std=c99 -Wall -Wextra -Wpedantic -Werror -Wshadow -Wdouble-promotion \
                -Wstrict-prototypes -Wmissing-prototypes
SWARMIK_CPPFLAGS := -Iinclude $(SWARMIK_REALDEF)
SWARMIK_CFLAGS := $(SWARMIK_WARN)
SWARMIK_LDLIBS := -lm
ALL_CFLAGS = $(SWARMIK_CPPFLAGS) $(CPPFLAGS) $(SWARMIK_CFLAGS) $(CFLAGS)
# Each object also writes its header dependencies (OBJ.d, read at the end);
# every object rule lists its OBJ.d so that a missing one rebuilds the object.
COMPILE = $(CC) -MMD -MP $(ALL_CFLAGS)
# LINK objects... $(LINK_LIBS): the library's own needs, then the user's LDLIBS.
LINK = $(CC) $(SWARMIK_CFLAGS) $(CFLAGS) $(LDFLAGS)
LINK_LIBS = $(SWARMIK_LDLIBS) $(LDLIBS)

LIB_SRC := $(sort $(wildcard src/lib/*.c))
LIB_OBJ := $(LIB_SRC:src/lib/%.c=$(BUILD)/obj/lib/%.o)
LIB := $(BUILD)/libswarmik.a
CLI_SRC := $(sort $(wildcard src/cli/*.c))
CLI_OBJ := $(CLI_SRC:src/cli/%.c=$(BUILD)/obj/cli/%.o)
CLI := $(BUILD)/swarmik
HEADERS := include/swarmik.h $(wildcard include/swarmik/*.h)

UNIT_SRC := $(sort $(wildcard tests/unit/*.c))
UNIT_OBJ := $(UNIT_SRC:tests/unit/%.c=$(BUILD)/obj/unit/%.o)
UNIT := $(BUILD)/check_swarmik
CHECK_CFLAGS = $(shell pkg-config --cflags check 2>/dev/null)
CHECK_LIBS = $(shell pkg-config --libs check 2>/dev/null)

.PHONY: all lib cli test check check-one unit-test deps-test install uninstall clean
all: lib cli
lib: $(LIB)
cli: $(CLI)

$(BUILD)/obj/lib/%.o: src/lib/%.c $(BUILD)/obj/lib/%.d
	@mkdir -p $(@D)
	$(COMPILE) -c $< -o $@

$(LIB): $(LIB_OBJ)
	@mkdir -p $(@D)
	rm -f $@
	$(AR) $(ARFLAGS) $@ $^

$(BUILD)/obj/cli/%.o: src/cli/%.c $(BUILD)/obj/cli/%.d
	@mkdir -p $(@D)
	$(COMPILE) -c $< -o $@

$(CLI): $(CLI_OBJ) $(LIB)
	$(LINK) -o $@ $(CLI_OBJ) $(LIB) $(LINK_LIBS)

$(BUILD)/obj/unit/%.o: tests/unit/%.c $(BUILD)/obj/unit/%.d
	@mkdir -p $(@D)
	$(COMPILE) -Wno-missing-prototypes -Wno-double-promotion $(CHECK_CFLAGS) -c $< -o $@

$(UNIT): $(UNIT_OBJ) $(LIB)
	$(LINK) -o $@ $(UNIT_OBJ) $(LIB) $(CHECK_LIBS) $(LINK_LIBS)

# src/tools/*.c: one program each (bench, validate; mk/bench.mk, mk/demo.mk).
$(BUILD)/obj/tools/%.o: src/tools/%.c $(BUILD)/obj/tools/%.d
	@mkdir -p $(@D)
	$(COMPILE) -c $< -o $@

# make test: install what the tests need (once), then every suite in both precisions.
test: deps-test
	$(MAKE) --no-print-directory REAL=double check-one
	$(MAKE) --no-print-directory REAL=float check-one
check: test

deps-test:
	@sh scripts/deps.sh test

# The suites of one precision; mk/*.mk add theirs as prerequisites.
check-one: unit-test

unit-test: $(UNIT) $(CLI)
	$(UNIT)

install: all
	$(INSTALL) -d $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include/swarmik $(DESTDIR)$(PREFIX)/bin
	$(INSTALL) -m 644 $(LIB) $(DESTDIR)$(PREFIX)/lib/libswarmik.a
	$(INSTALL) -m 644 include/swarmik.h $(DESTDIR)$(PREFIX)/include/swarmik.h
	$(INSTALL) -m 644 $(wildcard include/swarmik/*.h) $(DESTDIR)$(PREFIX)/include/swarmik/
	$(INSTALL) -m 755 $(CLI) $(DESTDIR)$(PREFIX)/bin/swarmik

uninstall:
	rm -f $(DESTDIR)$(PREFIX)/lib/libswarmik.a $(DESTDIR)$(PREFIX)/include/swarmik.h \
	      $(DESTDIR)$(PREFIX)/bin/swarmik
	rm -rf $(DESTDIR)$(PREFIX)/include/swarmik

# clean removes the output root O whole, but never /, the home folder, or a
# folder that holds this source tree (a mistyped O= must not cost the work).
clean:
	@o=$$(cd '$(O)' 2>/dev/null && pwd -P) || exit 0; \
	case "$$(pwd -P)/" in "$$o"/*) bad=1 ;; *) bad= ;; esac; \
	if [ -n "$$bad" ] || [ "$$o" = / ] || [ "$$o" = "$$(cd ~ 2>/dev/null && pwd -P)" ]; then \
	    echo "clean: not removing O=$(O) ($$o): it holds the sources or is / or home" >&2; exit 1; fi
	rm -rf '$(O)'

# Each later area (cli, demo, firmware, bench, hardening) keeps its rules in mk/.
-include $(sort $(wildcard mk/*.mk))

# Header dependencies written by -MMD -MP (a deleted header is no error).
# Each area adds its objects' .d files to DEPFILES; a missing one is made by
# this empty rule, which makes its object out of date (so an object built
# before it had a .d file is rebuilt once, then tracked).
DEPFILES += $(LIB_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(UNIT_OBJ:.o=.d)
$(DEPFILES):
-include $(wildcard $(DEPFILES))
