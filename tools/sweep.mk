# tools/sweep.mk -- the tasks of a sweep deck as make targets, so that make's
# jobserver runs them in parallel; called by `make sweep DECK=... -j N` (see
# doc/batch.md) with RECIP (the binary), DECK, NTASKS (recip --list DECK)
# and OUT (the output folder; empty: recip's default output/<deck name>/).
# It also runs alone, from any folder, installed or not:
#
#   make -f PREFIX/share/recip/sweep.mk DECK=d.deck [OUT=dir] -j N
#
# (the installed recip-sweep does just this): RECIP defaults to the recip
# beside this file (../bin/recip from tools/, ../../bin/recip from
# PREFIX/share/recip/), else recip on PATH; NTASKS to `$(RECIP) --list DECK`.
#
# Every task target runs `recip --task K` (a failed task does not stop the
# others: the collect names it); `collect` runs when all of them are done
# and fails when a task failed.
HERE   := $(dir $(lastword $(MAKEFILE_LIST)))
RECIP  ?= $(firstword $(wildcard $(HERE)../bin/recip $(HERE)../../bin/recip) recip)
ifeq ($(DECK),)
$(error usage: make -f $(lastword $(MAKEFILE_LIST)) DECK=file.deck [OUT=dir] [-j N])
endif
ifeq ($(origin NTASKS),undefined)
NTASKS := $(shell $(RECIP) --list "$(DECK)")
endif
ifeq ($(NTASKS),)
$(error $(RECIP) --list $(DECK) failed (its message is above): no tasks to run)
endif
O      := $(if $(OUT),-o "$(OUT)")
TASKS  := $(shell i=0; while [ $$i -lt $(NTASKS) ]; do printf 'task-%04d ' $$i; i=$$((i+1)); done)

.PHONY: collect $(TASKS)
collect: $(TASKS)
	$(RECIP) -q --collect $(O) "$(DECK)"

$(TASKS):
	-$(RECIP) -q --task $(@:task-%=%) $(O) "$(DECK)"
