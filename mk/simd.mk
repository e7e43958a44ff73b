# mk/simd.mk - simd-test (in make test, once): the SSE2 copy of the lane loops.
#
# On x86-64 the batch FK and PSO's block moves run in an AVX2 copy when the CPU
# has it (src/lib/simd.h), so on such a machine the other suites check that copy
# only.  This builds the CLI with -DSWARMIK_NO_DISPATCH (the SSE2 copy alone)
# under $(O)/nodispatch and checks its answers against tests/golden, both
# precisions: the two copies and the scalar path give the same bits.
SIMD_O := $(O)/nodispatch

.PHONY: simd-test
simd-test:
	@for r in double float; do \
	    $(MAKE) --no-print-directory O=$(SIMD_O) REAL=$$r URDF=0 \
	        CPPFLAGS="$(CPPFLAGS) -DSWARMIK_NO_DISPATCH" cli >/dev/null || exit 1; \
	    cli=$(SIMD_O)$$([ $$r = float ] && echo /float)/nourdf/swarmik; \
	    out=$$(sh tests/golden/run.sh $$cli $$r); st=$$?; \
	    echo "$$out" | sed 's/^golden/simd-test: SSE2 copy, golden/'; [ $$st -eq 0 ] || exit 1; \
	done
