# mk/cli.mk - the command line: its test driver and its man page.
#
#   cli-test       (in make test, both precisions) tests/cli/run.sh drives $(CLI):
#                  every subcommand, option and bad-input case, output and exit status
#   install-man    (in make install) swarmik.1 into $(MANDIR)/man1

MANDIR ?= $(PREFIX)/share/man

.PHONY: cli-test install-man uninstall-man

cli-test: $(CLI)
	@sh tests/cli/run.sh $(CLI) $(REAL)
	@sh tests/cli/urdf.sh $(CLI) $(REAL)

install: install-man
install-man:
	$(INSTALL) -d $(DESTDIR)$(MANDIR)/man1
	$(INSTALL) -m 644 swarmik.1 $(DESTDIR)$(MANDIR)/man1/swarmik.1

uninstall: uninstall-man
uninstall-man:
	rm -f $(DESTDIR)$(MANDIR)/man1/swarmik.1

# paths-test (in make test, both precisions): tests/cli/paths.sh, solve's
# --init, --row-starts, --follow, --prefer, --max-step.
.PHONY: paths-test
paths-test: $(CLI)
	@sh tests/cli/paths.sh $(CLI) $(REAL)

# solutions-test (in make test, both precisions): tests/cli/solutions.sh, solve --solutions
# on the UR5 against the UR family's closed form (tests/cli/urik.awk).
.PHONY: solutions-test
solutions-test: $(CLI)
	@sh tests/cli/solutions.sh $(CLI) $(REAL)

# keepout-cli-test (in make test, both precisions): tests/cli/keepout.sh, the collision
# model's files (--collision, --obstacles, --srdf, ignore rows, URDF <collision> shapes) and
# fk --clearance against distances worked apart; every bad input with its message.
.PHONY: keepout-cli-test
keepout-cli-test: $(CLI)
	@sh tests/cli/keepout.sh $(CLI) $(REAL)

# golden-test (in make test, both precisions): answers bit-identical to the
# files in tests/golden/.
.PHONY: golden-test
golden-test: $(CLI)
	@sh tests/golden/run.sh $(CLI) $(REAL)

# pose-cli-test (in make test, both precisions): 6-D and 5-D targets made and checked by
# tests/cli/pose.awk (FK and quaternions written apart), bad orientations refused.
.PHONY: pose-cli-test
pose-cli-test: $(CLI)
	@sh tests/cli/pose.sh $(CLI) $(REAL)

# reach-cli-test (in make test, both precisions): tests/cli/reach.sh, `swarmik reach`:
# the grid, the orientations, every answer by fk, parts against one process, bad input.
.PHONY: reach-cli-test
reach-cli-test: $(CLI)
	@sh tests/cli/reach.sh $(CLI) $(REAL)

# reach-ssh-test (once per make test): tests/cli/reach_ssh.sh, a map over two "machines"
# with GNU parallel -S and ssh to an sshd on 127.0.0.1 (openssh-server, rsync: mk/deps.sh
# ssh), the same bytes as one process; the double build, as the docs use it.
.PHONY: reach-ssh-test
reach-ssh-test:
	@$(MAKE) -s --no-print-directory REAL=double cli
	@sh mk/deps.sh ssh >/dev/null 2>&1 || true
	@sh tests/cli/reach_ssh.sh $(O)/swarmik
