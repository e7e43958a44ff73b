# mk/firmware.mk - swarmik on microcontrollers: Cortex-M4F and RISC-V builds,
# sizes, a heap-free link check and an example image run under QEMU.
#
#   make firmware         library + example image for Cortex-M4F, float, the
#                         firmware limits below; under build/firmware/
#   make firmware-run     the image under qemu-system-arm -M mps2-an386 with
#                         semihosting; its exit status is the test's
#   make firmware-run ROBOT=FILE [BASE=LINK TIP=LINK]
#                         the same example for a robot file or a URDF chain
#                         (swarmik robot --format c): the hybrid solves a target
#   make firmware-check   heap-free link: the Cortex-M4F library linked with
#                         -nostdlib against libm and libgcc only
#   make firmware-riscv   the same sources for rv32imafc (riscv64-unknown-elf-)
#   make size             text/data/bss of the library and sizeof every state
#   make firmware-test    what `make test` runs: each of the above whose tools
#                         are installed, a "skipped" line for the others
#
# `make CROSS_COMPILE=arm-none-eabi- REAL=float lib` also builds for the
# Cortex-M4F (under build/arm-none-eabi-float/, default limits): the flags
# below are added for any arm-none-eabi- prefix.  Set FW_CPU for another core.
# make tracks files, not flags: after changing FW_CPU, FW_LIMITS or FW_OPT,
# build into a fresh O= (or make clean).

FW_CROSS ?= arm-none-eabi-
FW_CPU ?= -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
# Keep loops as loops: gcc would otherwise turn copy and clear loops into
# memmove/memset calls, which a libc-free image would have to provide.
# -fno-math-errno lets sqrtf be the FPU's vsqrt.f32 (correctly rounded, the
# same value) instead of newlib's sqrtf, which sets errno through libc's
# __errno; swarmik never reads errno.
FW_CODEGEN := -ffunction-sections -fdata-sections -fno-tree-loop-distribute-patterns \
              -fno-math-errno
# What a firmware user picks for the paper's arm and settings: 7 joints,
# PSO's 300 particles (ABC's colony of 100 fits too).  They change sizeof.
FW_LIMITS ?= -DSWARMIK_MAX_JOINTS=7 -DSWARMIK_MAX_DIM=7 -DSWARMIK_MAX_POP=300
FW_OPT ?= -O2 -g
# A hung image (a fault handler's endless loop) must not hang make test, yet a
# busy machine must not fail a good one: the guard is QEMU's CPU time, which
# load does not stretch (the run takes about 1 CPU second), with a wall-clock
# backstop far beyond any load for an image that hangs idle.
FW_CPU_SECONDS ?= 120
FW_TIMEOUT ?= 900

RV_CROSS ?= riscv64-unknown-elf-
RV_ARCH ?= -march=rv32imafc -mabi=ilp32f
# That toolchain comes without a C library: <stdint.h> needs -ffreestanding,
# and <math.h> is a header of C99 prototypes of our own (no code).
RV_FREESTANDING := -ffreestanding -isystem examples/firmware/freestanding

ifneq ($(filter %arm-none-eabi-,$(CROSS_COMPILE)),)
SWARMIK_CFLAGS += $(FW_CPU) $(FW_CODEGEN)
endif
ifneq ($(filter %riscv64-unknown-elf-,$(CROSS_COMPILE)),)
SWARMIK_CFLAGS += $(RV_ARCH) $(FW_CODEGEN) $(RV_FREESTANDING)
endif

FW_O := $(O)/firmware
FW_BUILD := $(FW_O)/$(patsubst %-,%,$(FW_CROSS))-float
FW_LIB := $(FW_BUILD)/libswarmik.a
FW_CC := $(FW_CROSS)gcc
FW_DIR := examples/firmware
# The build checks' own sources (heap-free link, sizes), apart from the example.
FW_CHECKS := tests/firmware
FW_SRC := $(FW_DIR)/startup.c $(FW_DIR)/semihost.c $(FW_DIR)/main.c
# make firmware-run ROBOT=FILE [BASE=LINK TIP=LINK]: the example for that robot
# (a robot file or a URDF), from `swarmik robot --format c` (the host CLI),
# in its own folder.
ROBOT ?=
FW_APP := $(FW_BUILD)$(if $(ROBOT),/robot)
FW_OBJ := $(FW_SRC:$(FW_DIR)/%.c=$(FW_APP)/obj/fw/%.o)
FW_IMAGE := $(FW_APP)/swarmik-fw.elf
# The example compiles against its library's generated build_config.h (the
# -D flags must agree with it, or config.h stops the compile).
FW_ALL_CFLAGS = -I$(FW_BUILD)/include -Iinclude -DSWARMIK_REAL_FLOAT $(FW_LIMITS) $(SWARMIK_WARN) \
                $(FW_CPU) $(FW_CODEGEN) $(FW_OPT)
# Our objects, the library, libm (sinf, cosf), newlib-nano's libc only for
# mem* should the compiler emit them (see firmware-check), and libgcc.
FW_LDFLAGS = $(FW_CPU) -nostdlib -T $(FW_DIR)/mps2-an386.ld -Wl,--gc-sections \
             -Wl,-Map=$(FW_APP)/swarmik-fw.map
FW_QEMU := qemu-system-arm -M mps2-an386 -icount shift=0 -display none -monitor none -serial null \
           -semihosting-config enable=on,target=native

RV_O := $(O)/firmware
RV_BUILD := $(RV_O)/$(patsubst %-,%,$(RV_CROSS))-float
RV_LIB := $(RV_BUILD)/libswarmik.a

.PHONY: firmware firmware-lib firmware-run firmware-check firmware-riscv size \
        firmware-test fw-force

firmware: $(FW_IMAGE)
firmware-lib: $(FW_LIB)

# The library is the main Makefile's, built by it with our settings; its own
# dependency tracking decides what to rebuild, so always ask it.
$(FW_LIB): fw-force
	@command -v $(FW_CC) >/dev/null 2>&1 || \
	    { echo "firmware: $(FW_CC) not installed (sh mk/deps.sh firmware)" >&2; exit 1; }
	@$(MAKE) --no-print-directory O=$(FW_O) CROSS_COMPILE=$(FW_CROSS) CC=$(FW_CC) \
	    AR=$(FW_CROSS)ar REAL=float CFLAGS='$(FW_OPT)' CPPFLAGS='$(FW_LIMITS)' lib

ifneq ($(ROBOT),)
FW_ALL_CFLAGS += -DSWARMIK_FW_ROBOT -I$(FW_APP)
$(FW_APP)/obj/fw/main.o: $(FW_APP)/robot_def.h
# Written every time, replaced only when it changed (then main.o is rebuilt).
$(FW_APP)/robot_def.h: fw-force $(CLI)
	@mkdir -p $(@D)
	$(CLI) robot --robot $(ROBOT) $(if $(BASE),--base $(BASE)) $(if $(TIP),--tip $(TIP)) --format c > $@.tmp
	@cmp -s $@.tmp $@ 2>/dev/null && rm -f $@.tmp || mv $@.tmp $@
endif

DEPFILES += $(FW_OBJ:.o=.d)
$(FW_APP)/obj/fw/%.o: $(FW_DIR)/%.c $(FW_APP)/obj/fw/%.d | $(FW_LIB)
	@mkdir -p $(@D)
	$(Q)$(FW_CC) -MMD -MP $(FW_ALL_CFLAGS) -c $< -o $@

$(FW_IMAGE): $(FW_OBJ) $(FW_LIB) $(FW_DIR)/mps2-an386.ld
	$(Q)$(FW_CC) $(FW_LDFLAGS) -o $@ $(FW_OBJ) $(FW_LIB) -lm -lc_nano -lgcc
	@$(FW_CROSS)size $@

# QEMU writes the semihosting console to its stderr: folded into stdout here.
firmware-run: $(FW_IMAGE)
	@command -v qemu-system-arm >/dev/null 2>&1 || \
	    { echo "firmware-run: qemu-system-arm not installed (sh mk/deps.sh firmware)" >&2; exit 1; }
	@echo "firmware-run: $(FW_QEMU) -kernel $(FW_IMAGE)"
	@(ulimit -t $(FW_CPU_SECONDS) && exec timeout $(FW_TIMEOUT) $(FW_QEMU) -kernel $(FW_IMAGE)) 2>&1

# Heap-free proof (mk/heapfree.sh says exactly what it checks): the
# library's external symbols must all come from libm or libgcc, and the whole
# library links with -nostdlib against those two alone.  The only symbols
# allowed to stay undefined are FW_ALLOW: memcpy, memmove, memset and memcmp,
# which GCC may emit for struct copies and initialisers and documents as
# required of every freestanding environment.  tests/firmware/heapfree.c gives the entry
# point and __errno, which newlib's libm itself calls (expf's range errors).
FW_ALLOW := memcpy memmove memset memcmp
firmware-check: $(FW_LIB)
	@$(FW_CC) $(FW_CPU) $(FW_OPT) $(SWARMIK_WARN) -c $(FW_CHECKS)/heapfree.c -o $(FW_BUILD)/heapfree.o
	@sh mk/heapfree.sh $(FW_CC) '$(FW_CPU)' $(FW_LIB) $(FW_BUILD)/heapfree \
	    '-lm -lgcc' '$(FW_ALLOW)' $(FW_BUILD)/heapfree.o

# RISC-V: no C library or libm for it here, so the C99 math functions stay
# undefined too; everything else must come from libgcc.
RV_MATH := atan2f cosf expf fabsf powf sinf sqrtf
firmware-riscv:
	@$(MAKE) --no-print-directory O=$(RV_O) CROSS_COMPILE=$(RV_CROSS) CC=$(RV_CROSS)gcc \
	    AR=$(RV_CROSS)ar REAL=float CFLAGS='$(FW_OPT)' CPPFLAGS='$(FW_LIMITS)' lib
	@$(RV_CROSS)gcc $(RV_ARCH) $(FW_OPT) $(SWARMIK_WARN) -c $(FW_CHECKS)/heapfree.c -o $(RV_BUILD)/heapfree.o
	@sh mk/heapfree.sh $(RV_CROSS)gcc '$(RV_ARCH)' $(RV_LIB) $(RV_BUILD)/heapfree \
	    '-lgcc' '$(FW_ALLOW) $(RV_MATH)' $(RV_BUILD)/heapfree.o

# Sizes: the library's sections; the example image's, by origin (its map);
# sizeof of each state, read from the symbol sizes of tests/firmware/sizes.c compiled for
# the target, at three sets of limits: the library's defaults, FW_LIMITS,
# and FW_LIMITS_ABC (ABC alone at the paper's NP = 100).
FW_LIMITS_ABC ?= -DSWARMIK_MAX_JOINTS=7 -DSWARMIK_MAX_DIM=7 -DSWARMIK_MAX_POP=100
size: $(FW_LIB) $(FW_IMAGE)
	@$(FW_CC) -Iinclude -DSWARMIK_REAL_FLOAT $(FW_CPU) -c $(FW_CHECKS)/sizes.c -o $(FW_BUILD)/sizes-1.o
	@$(FW_CC) -Iinclude -DSWARMIK_REAL_FLOAT $(FW_CPU) $(FW_LIMITS) -c $(FW_CHECKS)/sizes.c -o $(FW_BUILD)/sizes-2.o
	@$(FW_CC) -Iinclude -DSWARMIK_REAL_FLOAT $(FW_CPU) $(FW_LIMITS_ABC) -c $(FW_CHECKS)/sizes.c -o $(FW_BUILD)/sizes-3.o
	@echo "swarmik sizes: $(FW_CROSS)gcc $(FW_CPU) $(FW_OPT), float"
	@echo "library $(FW_LIB), every module (text includes constants):"
	@$(FW_CROSS)size -t $(FW_LIB) | awk '{ sub(/ \(ex .*/, ""); printf "  %7s %7s %7s  %s\n", $$1, $$2, $$3, $$6 }'
	@echo "example image $(FW_IMAGE), --gc-sections, by origin (stack not included):"
	@awk -f mk/mapsize.awk $(FW_APP)/swarmik-fw.map
	@echo "state sizes in bytes (sizeof), float, by limits:"
	@echo "  A: library defaults ($$(printf '#include "swarmik/config.h"\n' | $(FW_CC) -Iinclude -E -dM - | \
	    awk '$$2 ~ /^SWARMIK_MAX_(JOINTS|DIM|POP)$$/ { printf "%s%s=%s", sep, $$2, $$3; sep = " " }'))"
	@echo "  B: $(FW_LIMITS) (the example image's)"
	@echo "  C: $(FW_LIMITS_ABC) (ABC alone)"
	@for i in 1 2 3; do \
	    $(FW_CROSS)nm -S -t d $(FW_BUILD)/sizes-$$i.o | \
	        awk '$$4 ~ /^size_of_/ { sub(/^size_of_/, "", $$4); print $$4, $$2 + 0 }' | \
	        sort > $(FW_BUILD)/sizes-$$i.txt; \
	done
	@printf '  %-18s %9s %9s %9s\n' struct A B C
	@join $(FW_BUILD)/sizes-1.txt $(FW_BUILD)/sizes-2.txt | join - $(FW_BUILD)/sizes-3.txt | \
	    awk '{ printf "  %-18s %9d %9d %9d\n", $$1, $$2, $$3, $$4 }'

# In make test (mk/test.mk): whatever the installed tools allow; the rest
# says why it was skipped.
# The compiler alone is not enough: libm comes with libnewlib-arm-none-eabi.
FW_HAVE = command -v $(FW_CC) >/dev/null 2>&1 && \
          test -f "$$($(FW_CC) $(FW_CPU) -print-file-name=libm.a)"
firmware-test:
	@if $(FW_HAVE); then \
	    $(MAKE) -s --no-print-directory firmware-check || exit 1; \
	    if command -v qemu-system-arm >/dev/null 2>&1; then \
	        $(MAKE) -s --no-print-directory firmware-run || exit 1; \
	        $(MAKE) -s --no-print-directory firmware-run ROBOT=data/robots/panda.csv | \
	            sed -n 's/^swarmik-fw: /swarmik-fw (ROBOT=data\/robots\/panda.csv): /p' | grep PASS || exit 1; \
	    else echo "firmware-run: skipped, qemu-system-arm not installed (sh mk/deps.sh firmware)"; fi; \
	else echo "firmware: skipped, $(FW_CC) or its newlib not installed (sh mk/deps.sh firmware)"; fi
	@if command -v $(RV_CROSS)gcc >/dev/null 2>&1; then \
	    $(MAKE) -s --no-print-directory firmware-riscv || exit 1; \
	else echo "firmware-riscv: skipped, $(RV_CROSS)gcc not installed (package gcc-riscv64-unknown-elf: sh mk/deps.sh riscv)"; fi
