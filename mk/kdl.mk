# mk/kdl.mk - the outside check of the robot model: Orocos KDL (in make test).
#
#   kdl-test    (in make test) tests/kdl/run.sh: for every chain of
#               tests/kdl/chains, `swarmik fk --pose` on 1000 random joint
#               vectors against KDL's FK of the same URDF (src/tools/kdl_check.cpp,
#               kdl_parser + urdfdom), and the same for the chain printed by
#               `swarmik robot` and for the preset robot files; 1e-12 m and
#               1e-12 rad.  Double precision only (a float build prints that it
#               is skipped).  Needs g++, liborocos-kdl-dev, libkdl-parser-dev and
#               liburdfdom-dev (mk/deps.sh kdl); skipped with a message without.
#   make kdl-table   the README's table of worst differences (mk/kdl_table.sh)

KDL_CHECK := $(BUILD)/kdl_check
CXX ?= g++
KDL_CXXFLAGS ?= -O2
KDL_LIBS = -lkdl_parser -lurdfdom_model $$(pkg-config --libs orocos-kdl)

.PHONY: kdl-test kdl-table

$(KDL_CHECK): src/tools/kdl_check.cpp
	@mkdir -p $(@D)
	$(Q)$(CXX) $(KDL_CXXFLAGS) -std=c++14 -Wall -Wextra -Werror $$(pkg-config --cflags orocos-kdl) \
	    -o $@ src/tools/kdl_check.cpp $(KDL_LIBS)

kdl-test: $(CLI)
	@if [ "$(REAL)" != double ] || [ "$(URDF)" != 1 ]; then \
	    echo "kdl-test ($(REAL)): skipped: the 1e-12 check is for the double build with URDF=1"; \
	elif sh mk/deps.sh kdl >/dev/null; then \
	    $(MAKE) --no-print-directory -s $(KDL_CHECK) && sh tests/kdl/run.sh $(CLI) $(KDL_CHECK) $(BUILD)/kdl-check.txt; \
	else \
	    echo "kdl-test: skipped: Orocos KDL, kdl_parser, urdfdom or g++ is not installed (sh mk/deps.sh kdl)"; \
	fi

kdl-table:
	@$(MAKE) --no-print-directory REAL=double kdl-test >/dev/null
	@sh mk/kdl_table.sh $(BUILD)/kdl-check.txt
