# mk/bench.mk - make bench: speed and precision on this machine, beside Orocos KDL.
#
#   make bench                  everything in one run (about 25 s): FK ns, paper-setting
#                               solves and the baseline (BASELINE_SRC=FILE, when
#                               there) beside them, the 100-point study, refined/hybrid on
#                               1000 targets, rows/s through the CLI beside the library alone
#                               (mk/bench_cli.sh), then the KDL peer on the same targets
#                               when KDL is installed
#   make bench BENCH_REPS=9     more repetitions (every figure is a median over them)
#
# The KDL peer (src/tools/kdl_peer.cpp) needs liborocos-kdl-dev and g++
# (mk/deps.sh bench); without them it is skipped with a message.

BENCH := $(BUILD)/bench
KDL_PEER := $(BUILD)/kdl_peer
BENCH_REPS ?= 5
BENCH_TARGETS ?= 1000
BENCH_SEED ?= 1
CXX ?= g++
KDL_CXXFLAGS ?= -O2

.PHONY: bench

DEPFILES += $(BUILD)/obj/tools/bench.d
$(BENCH): $(BUILD)/obj/tools/bench.o $(LIB)
	$(Q)$(LINK) -o $@ $^ $(LINK_LIBS)

# The sampled targets and their files, shared by keepout_bench and solutions_bench
# (src/tools/bench_targets.c).
BENCH_TARGETS_OBJ := $(BUILD)/obj/tools/bench_targets.o
DEPFILES += $(BUILD)/obj/tools/bench_targets.d

# mk/bench_cli.sh's timer of whole processes (src/tools/walltime.c)
WALLTIME := $(BUILD)/walltime
DEPFILES += $(BUILD)/obj/tools/walltime.d
$(WALLTIME): $(BUILD)/obj/tools/walltime.o
	$(Q)$(LINK) -o $@ $^

$(KDL_PEER): src/tools/kdl_peer.cpp
	@mkdir -p $(@D)
	$(Q)$(CXX) $(KDL_CXXFLAGS) -std=c++14 -Wall -Wextra $$(pkg-config --cflags orocos-kdl) \
	    -o $@ src/tools/kdl_peer.cpp $$(pkg-config --libs orocos-kdl)

# The yardstick of the speed ratios: a plain C port of the paper kept outside the
# project (naive 4x4 FK, Karaboga's ABC, standard PSO), given as BASELINE_SRC=FILE.
BASELINE_SRC ?=
BASELINE := $(BUILD)/baseline
BASELINE_CC ?= gcc
$(BASELINE): $(BASELINE_SRC)
	@mkdir -p $(@D)
	$(BASELINE_CC) -O2 -std=c99 -D_DEFAULT_SOURCE $(BASELINE_SRC) -o $@ -lm

bench: $(BENCH) $(CLI) $(WALLTIME)
	@mkdir -p $(BUILD) && echo "make bench: $$(date -u '+%Y-%m-%d %H:%M UTC'), $$(uname -m), $$(nproc) cores, $$(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //'), $$($(CC) --version | head -1), CFLAGS $(CFLAGS), load $$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)" | tee $(BUILD)/bench-env.out
	@if [ -f "$(BASELINE_SRC)" ]; then $(MAKE) --no-print-directory $(BASELINE) >/dev/null; fi
	$(BENCH) --reps $(BENCH_REPS) --targets $(BENCH_TARGETS) --seed $(BENCH_SEED) \
	    --targets-out $(BUILD)/bench-targets.csv \
	    $$([ -f "$(BASELINE_SRC)" ] && echo --baseline $(BASELINE)) | tee $(BUILD)/bench.out
	@[ -f "$(BASELINE_SRC)" ] || { echo; echo "== baseline: skipped: no BASELINE_SRC=FILE given (a plain C port of the paper)"; }
	@echo; echo "== cli: rows per second through $(CLI) (files in and out, median of 3), beside the library alone"
	@WALLTIME=$(WALLTIME) sh mk/bench_cli.sh $(CLI) $(BUILD)/bench.out | tee $(BUILD)/bench-cli.out
	@if sh mk/deps.sh bench >/dev/null 2>&1 && command -v $(CXX) >/dev/null 2>&1; then \
	    $(MAKE) --no-print-directory $(KDL_PEER) >/dev/null && \
	    echo && echo "== peer: Orocos KDL ChainIkSolverPos_LMA, position-only weights, random restarts, same targets" && \
	    echo "mode,targets,ok_1e-6,ok_1e-9,within_limits,median_us,mean_us,p99_us" && \
	    $(KDL_PEER) $(BUILD)/bench-targets.csv --reps $(BENCH_REPS) --seed $(BENCH_SEED) | tee $(BUILD)/bench-kdl.out && \
	    awk -F, '/^hybrid,/ { h = $$6; ok = $$4 } /^kdl_lma_restarts,/ { k = $$6 } \
	        END { if (h > 0 && k > 0) printf "\nhybrid vs KDL: median %.2f us vs %.2f us (%.1fx faster), hybrid ok at 1e-9: %s\n", h, k, k / h, ok }' \
	        $(BUILD)/bench.out $(BUILD)/bench-kdl.out; \
	else \
	    echo; echo "== peer: skipped: Orocos KDL (liborocos-kdl-dev) or $(CXX) is not installed (sh mk/deps.sh bench)"; \
	fi

# 6-D pose targets: swarmik's hybrid beside KDL's LMA with all six weights,
# on the paper's arm and each preset (mk/bench_pose.sh); part of make bench.
KDL_POSE := $(BUILD)/kdl_pose
$(KDL_POSE): src/tools/kdl_pose.cpp src/tools/kdl_restarts.hpp src/tools/kdl_stats.hpp
	@mkdir -p $(@D)
	$(Q)$(CXX) $(KDL_CXXFLAGS) -std=c++14 -Wall -Wextra -Werror $$(pkg-config --cflags orocos-kdl) \
	    -o $@ src/tools/kdl_pose.cpp -lkdl_parser -lurdfdom_model $$(pkg-config --libs orocos-kdl)

.PHONY: bench-pose
bench-pose: $(CLI)
	@echo; echo "== pose: $(BENCH_TARGETS) random reachable 6-D targets per arm; ok = 1e-9 m and 1e-9 rad within limits"
	@if sh mk/deps.sh kdl >/dev/null 2>&1 && command -v $(CXX) >/dev/null 2>&1 && \
	    $(MAKE) --no-print-directory $(KDL_POSE) >/dev/null; then \
	    sh mk/bench_pose.sh $(CLI) $(KDL_POSE) $(BENCH_TARGETS) $(BENCH_SEED) | tee $(BUILD)/bench-pose.out; \
	else \
	    echo "(KDL rows skipped: Orocos KDL, kdl_parser or $(CXX) not installed: sh mk/deps.sh kdl)"; \
	    sh mk/bench_pose.sh $(CLI) "" $(BENCH_TARGETS) $(BENCH_SEED) | tee $(BUILD)/bench-pose.out; \
	fi

bench: bench-pose

# make bench-tail (part of make bench): every preset arm, 6-D, near-limit and position
# targets, swarmik beside KDL with the whole tail (median, mean, p99, max of time and FK
# passes; mk/bench_arms.sh), written into docs/performance.md and its 6-D summary into
# README.md (mk/perf_doc.sh).
BENCH_ARMS_REPS ?= 5
.PHONY: bench-tail
bench-tail: $(CLI)
	@echo "$$(date -u '+%Y-%m-%d %H:%M UTC'), $$(uname -m), $$(nproc) cores, load $$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null), $(BENCH_ARMS_REPS) repeats per target" > $(BUILD)/bench-arms.env
	@if sh mk/deps.sh kdl >/dev/null 2>&1 && command -v $(CXX) >/dev/null 2>&1 && \
	    $(MAKE) --no-print-directory $(KDL_POSE) >/dev/null; then \
	    sh mk/bench_arms.sh $(CLI) $(KDL_POSE) $(BENCH_TARGETS) $(BENCH_SEED) $(BENCH_ARMS_REPS) > $(BUILD)/bench-arms.out; \
	else \
	    echo "(KDL rows skipped: Orocos KDL, kdl_parser or $(CXX) not installed: sh mk/deps.sh kdl)"; \
	    sh mk/bench_arms.sh $(CLI) "" $(BENCH_TARGETS) $(BENCH_SEED) $(BENCH_ARMS_REPS) > $(BUILD)/bench-arms.out; \
	fi
	@cat $(BUILD)/bench-arms.out
	sh mk/perf_doc.sh $(BUILD)/bench-arms.out docs/performance.md README.md

bench: bench-tail

# The command line's hybrid solver and --refine (in make test, both precisions).
.PHONY: refine-cli-test
refine-cli-test: $(CLI)
	@sh tests/cli/refine.sh $(CLI) $(REAL)

# make bench-callgrind: instructions per solve under valgrind's callgrind, which do not
# depend on the load of a shared machine (the way to compare two versions of the code).
BENCH_SOLVES ?= fk fk-fast abc abc-libm abc-full gabc pso pso-libm hybrid refine
.PHONY: bench-callgrind
bench-callgrind: $(BENCH)
	@if ! command -v valgrind >/dev/null 2>&1; then \
	    echo "bench-callgrind: skipped: valgrind is not installed"; exit 0; fi; \
	base=$$(valgrind --tool=callgrind --callgrind-out-file=/dev/null $(BENCH) --solve none 2>&1 | \
	    awk '/refs:/ { gsub(",", "", $$NF); print $$NF }'); \
	echo "solve,instructions (callgrind Ir, minus the $$base of an empty run)"; \
	for s in $(BENCH_SOLVES); do \
	    n=$$(valgrind --tool=callgrind --callgrind-out-file=/dev/null $(BENCH) --solve $$s 2>&1 | \
	        awk '/refs:/ { gsub(",", "", $$NF); print $$NF }'); \
	    echo "$$s,$$((n - base))"; \
	done

# make bench-cli-ref REF=COMMIT: the CLI's rows/s at COMMIT beside this tree's, measured
# one after the other in one call (the ratio is the figure; the machine may be shared).
# COMMIT is built from `git archive` under $(O)/ref.  Needs $(BUILD)/bench.out (make bench)
# only for the library-rate columns.
REF ?= HEAD
.PHONY: bench-cli-ref
bench-cli-ref: $(CLI) $(WALLTIME)
	rm -rf $(O)/ref && mkdir -p $(O)/ref
	git archive $(REF) | tar -x -C $(O)/ref
	$(MAKE) --no-print-directory -C $(O)/ref cli >/dev/null
	@touch $(BUILD)/bench.out
	@WALLTIME=$(WALLTIME) sh mk/bench_cli.sh $(O)/ref/build/swarmik $(BUILD)/bench.out > $(BUILD)/bench-cli-ref.out
	@WALLTIME=$(WALLTIME) sh mk/bench_cli.sh $(CLI) $(BUILD)/bench.out > $(BUILD)/bench-cli-new.out
	@echo "== cli vs $(REF) ($$(git rev-parse --short $(REF))): rows per second, each a median of 3 runs"
	@awk -F, 'NR == FNR { if (FNR > 1) ref[$$1] = $$4; next } FNR > 1 && ($$1 in ref) { \
	    printf "%s,%s,%s,%.2f\n", $$1, ref[$$1], $$4, $$4 / ref[$$1] }' \
	    $(BUILD)/bench-cli-ref.out $(BUILD)/bench-cli-new.out | \
	    { echo "job,ref_rows_per_s,rows_per_s,speedup"; cat; } | tee $(BUILD)/bench-cli-vs-ref.out

# make bench-readme: make bench, then the README's generated performance block
# (between the bench:begin and bench:end marks) rewritten from its output (mk/readme_perf.sh).
.PHONY: bench-readme
bench-readme: bench
	sh mk/readme_perf.sh $(BUILD) docs/performance.md

# make bench-solutions (part of make bench): solve --solutions 16 on the UR5 (against the
# closed form), the IRB 2400 and the iiwa 14, and timed 1 kHz paths (mk/bench_solutions.sh).
.PHONY: bench-solutions
bench: bench-solutions
bench-solutions: $(CLI) $(WALLTIME)
	@sh mk/bench_solutions.sh $(CLI) $(WALLTIME) $(BENCH_TARGETS)

# make bench-prefer (part of make bench): --prefer nearest against none on 6-D targets of
# the iiwa 14 and the Panda started 30 degrees off (mk/bench_prefer.sh); the docs' copy by
# mk/readme_prefer_block.sh.
.PHONY: bench-prefer
bench: bench-prefer
bench-prefer: $(CLI)
	@sh mk/bench_prefer.sh $(CLI) $(BENCH_TARGETS)

# make bench-singular (part of make bench): a smooth 6-D path of the iiwa 14 near its
# upright stretched pose followed with --follow (mk/bench_singular.sh, mk/singular_path.sh);
# the docs' copy by mk/readme_singular_block.sh.
.PHONY: bench-singular
bench: bench-singular
bench-singular: $(CLI)
	@sh mk/bench_singular.sh $(CLI)

# make bench-paths (part of make bench): warm starts on a smooth joint path of
# BENCH_TARGETS points: cold against --follow (mk/path_bench.sh), once with steps up to
# 0.126 degrees between rows and once 5.57 times as fast (steps up to 0.7 degrees).
.PHONY: bench-paths
bench: bench-paths
KDL_PATH := $(BUILD)/kdl_path
$(KDL_PATH): src/tools/kdl_path.cpp src/tools/kdl_stats.hpp
	@mkdir -p $(@D)
	$(Q)$(CXX) $(KDL_CXXFLAGS) -std=c++14 -Wall -Wextra -Werror $$(pkg-config --cflags orocos-kdl) \
	    -o $@ src/tools/kdl_path.cpp $$(pkg-config --libs orocos-kdl)
bench-paths: $(CLI)
	@if sh mk/deps.sh bench >/dev/null 2>&1 && command -v $(CXX) >/dev/null 2>&1 && \
	    $(MAKE) --no-print-directory $(KDL_PATH) >/dev/null; then \
	    SWARMIK=$(CLI) KDL_PATH=$(KDL_PATH) sh mk/path_bench.sh $(BENCH_TARGETS) && \
	    PATH_CYCLES=5.57 SWARMIK=$(CLI) KDL_PATH=$(KDL_PATH) sh mk/path_bench.sh $(BENCH_TARGETS); \
	else \
	    echo "(the KDL warm-start row is skipped: Orocos KDL or $(CXX) not installed: sh mk/deps.sh bench)"; \
	    SWARMIK=$(CLI) sh mk/path_bench.sh $(BENCH_TARGETS) && \
	    PATH_CYCLES=5.57 SWARMIK=$(CLI) sh mk/path_bench.sh $(BENCH_TARGETS); \
	fi
