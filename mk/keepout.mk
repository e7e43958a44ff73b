# mk/keepout.mk - the keep-out figure.
#
#   make keepout-demo   the KUKA iiwa 14 (examples/keepout's spheres) solves one target
#                       among the obstacles of examples/keepout/scene.csv; its spheres drawn
#                       among them, from the side and from above (scripts/keepout.gp), into
#                       $(RESULTS)/keepout_iiwa14.png (KEEPOUT_TARGET=x,y,z another target;
#                       KEEPOUT_FIGURE=docs/keepout_iiwa14.png also where docs/cli.md shows it)

KEEPOUT_FIGURE ?=
KEEPOUT_TARGET ?= 0.5,0.3,0.7

.PHONY: keepout-demo
keepout-demo: $(CLI)
	@sh mk/deps.sh plots >/dev/null 2>&1 || true
	@KEEPOUT_TARGET=$(KEEPOUT_TARGET) sh scripts/keepout_demo.sh $(CLI) $(RESULTS) $(KEEPOUT_FIGURE)
