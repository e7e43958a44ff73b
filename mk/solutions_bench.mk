# mk/solutions_bench.mk - every solution of 6-D poses beside KDL's LMA from many seeds (part of
# make bench).
#   make bench-solutions-kdl   on the UR5 and the IRB 2400, BENCH_TARGETS random 6-D targets
#                              (the FK of joint samples within the limits): swarmik's solution
#                              set (at most 16) and a single solve timed per target
#                              (src/tools/solutions_bench.c), against KDL's LMA from
#                              SOLUTIONS_KDL_SEEDS random seeds per target, its answers within
#                              1e-9 m and rad and within the limits clustered by the same rule
#                              (src/tools/kdl_pose.cpp --all); mk/bench_solutions_kdl.sh, written into
#                              docs/cli.md by mk/solutions_doc.sh.
SOLUTIONS_BENCH := $(BUILD)/solutions_bench
SOLUTIONS_REPS ?= 3
SOLUTIONS_KDL_SEEDS ?= 50

DEPFILES += $(BUILD)/obj/solbench/solutions_bench.d
$(BUILD)/obj/solbench/solutions_bench.o: src/tools/solutions_bench.c $(BUILD)/obj/solbench/solutions_bench.d $(BUILD_CONFIG)
	@mkdir -p $(@D)
	$(Q)$(COMPILE) $(CLI_INC) $(CLI_CPPFLAGS) -c $< -o $@

$(SOLUTIONS_BENCH): $(BUILD)/obj/solbench/solutions_bench.o $(BENCH_TARGETS_OBJ) $(CLI_PARTS) $(LIB)
	$(Q)$(LINK) -o $@ $^ $(CLI_LIBS) $(LINK_LIBS)

.PHONY: bench-solutions-kdl
bench: bench-solutions-kdl
bench-solutions-kdl: $(SOLUTIONS_BENCH)
	@if sh mk/deps.sh kdl >/dev/null 2>&1 && command -v $(CXX) >/dev/null 2>&1 && \
	    $(MAKE) --no-print-directory $(KDL_POSE) >/dev/null; then \
	    sh mk/bench_solutions_kdl.sh $(SOLUTIONS_BENCH) $(KDL_POSE) $(BENCH_TARGETS) $(SOLUTIONS_REPS) \
	        $(SOLUTIONS_KDL_SEEDS) | tee $(BUILD)/bench-solutions-kdl.out && \
	    sh mk/solutions_doc.sh $(BUILD)/bench-solutions-kdl.out docs/cli.md; \
	else \
	    echo "== solutions vs KDL: skipped: Orocos KDL (liborocos-kdl-dev) or $(CXX) is not installed (sh mk/deps.sh bench)"; \
	fi
