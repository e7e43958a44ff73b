# mk/simd.mk - simd-test (in make test, once): the paths this machine does not take.
#
# src/lib/simd.h picks code paths by the core: on x86-64 the batch FK and PSO's
# block moves run in an AVX2 copy when the CPU has it, and ABC's moves redo the
# whole chain (SWARMIK_BIG_CORE); a microcontroller takes the SSE2-free scalar
# paths (one particle after the other, joints j..0 from the cached prefix).  The
# other suites check only what this machine runs, so this builds the CLI twice
# more under $(O)/paths and checks both against tests/golden (same bits):
#   sse2   -DSWARMIK_NO_DISPATCH, double and float: the SSE2 copy of the lanes
#   small  -DSWARMIK_BIG_CORE=0 -DSWARMIK_PSO_BATCHED=0, float (the Cortex-M4F's
#          precision): the microcontroller's paths
SIMD_O := $(O)/paths

.PHONY: simd-test
simd-test:
	@for v in sse2:double sse2:float small:float; do \
	    name=$${v%%:*}; r=$${v#*:}; \
	    case $$name in \
	    sse2) defs=-DSWARMIK_NO_DISPATCH ;; \
	    *) defs="-DSWARMIK_BIG_CORE=0 -DSWARMIK_PSO_BATCHED=0" ;; \
	    esac; \
	    $(MAKE) --no-print-directory O=$(SIMD_O)/$$name REAL=$$r URDF=0 \
	        CPPFLAGS="$(CPPFLAGS) $$defs" cli >/dev/null || exit 1; \
	    cli=$(SIMD_O)/$$name$$([ $$r = float ] && echo /float)/nourdf/swarmik; \
	    out=$$(sh tests/golden/run.sh $$cli $$r); st=$$?; \
	    echo "$$out" | sed "s/^golden/simd-test: $$name paths ($$defs), golden/"; \
	    [ $$st -eq 0 ] || exit 1; \
	done
