# mk/faults.mk - the command line under faults.
#
#   faults-test    (in make test via mk/test.mk, both precisions; so also in
#                  make sanitize)
#                  tests/faults/run.sh drives $(CLI): closed descriptors, a
#                  full disk, signals, full and closed pipes, an input that is
#                  an output, endless and binary input, a BOM, a directory,
#                  absurd robot files, bounded messages; memcheck runs it too.

.PHONY: faults-test

faults-test: $(CLI)
	@sh tests/faults/run.sh $(CLI) $(REAL)
