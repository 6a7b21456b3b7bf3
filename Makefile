# recip -- adhesive viscoelastic reciprocating contact (plane strain FE)
#
# Settings
CC       ?= cc
STD      := -std=c99 -D_XOPEN_SOURCE=700
WARN     := -Wall -Wextra -Wshadow -Wconversion -Wpedantic
OPT      ?= -O2 -g
LAPACK   ?= -llapack -lblas
LIBS     := $(LAPACK) -lm
SANITIZE ?= 0
PREFIX   ?= /usr/local
# the code version: the commit (git describe); a tree with changes, or
# one outside git, adds a hash of its sources, so that two builds of
# different sources never share a version (the compliance cache, the
# loaded-start cache and the checkpoints are keyed by it)
SRCSUM   := $(shell cat $$(LC_ALL=C ls src/*.c src/*.h) | sha1sum | cut -c1-8)
VERSION  := $(shell v=$$(git describe --always --dirty 2>/dev/null || echo unknown); \
              case "$$v" in (*-dirty|unknown) v="$$v-$(SRCSUM)" ;; esac; echo "$$v")
# the release date for the man page: the commit's date
DATE     := $(shell git log -1 --format=%cd --date=short 2>/dev/null || echo unknown)

# SANITIZE=1: AddressSanitizer and UBSan (a UB report ends the run: no
# recovery), objects in build/san, the binary bin/recip-san (bin/recip stays
# the optimized one); `make test SANITIZE=1` runs the suite with it, ASan's
# and LSan's reports going to build/san/sanitizer.PID (tests/run.sh fails on
# any, even from a run whose exit status a check ignores); UBSan's go to
# stderr (with ASan its log_path is not honoured) and end the run, status 1.
ifeq ($(SANITIZE),1)
OPT      := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
BUILD    := build/san
BIN      := bin/recip-san
SANLOG   := $(CURDIR)/$(BUILD)/sanitizer
TESTENV  := ASAN_OPTIONS=$${ASAN_OPTIONS:-detect_leaks=1:log_path=$(SANLOG)} \
            UBSAN_OPTIONS=$${UBSAN_OPTIONS:-print_stacktrace=1}
else
BUILD    := build/opt
BIN      := bin/recip
TESTENV  :=
endif

# recip-prony (doc/prony.md): a Prony series fitted to measured moduli,
# tools/recip-prony.c on src/prony.c
ifeq ($(SANITIZE),1)
PRONY    := bin/recip-prony-san
else
PRONY    := bin/recip-prony
endif

CFLAGS   := $(STD) $(WARN) $(OPT) -DRECIP_VERSION='"$(VERSION)"'
LDFLAGS  := $(OPT)

# Debian packages the build and the tests need (installed by `make deps`).
DEBS     := libopenblas-dev liblapack-dev libcmocka-dev numdiff gnuplot-nox valgrind groff-base
SUDO     := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

SRC      := $(filter-out src/main.c,$(wildcard src/*.c))
OBJ      := $(SRC:src/%.c=$(BUILD)/%.o)
TESTSRC  := $(wildcard tests/test_*.c)
TESTBIN  := $(TESTSRC:tests/%.c=$(BUILD)/%)

.PHONY: all deps run test check test-kernels bench figures clean install sweep slurm plot fuzz version FORCE
.DEFAULT_GOAL := all

all: deps $(BIN) $(PRONY)

# Install what is missing (quietly when everything is there).
deps:
	@missing=""; for p in $(DEBS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing >/dev/null; \
	fi

$(BIN): $(BUILD)/main.o $(OBJ) | bin
	$(CC) $(LDFLAGS) -o $@ $^ $(LIBS)

$(PRONY): tools/recip-prony.c $(BUILD)/prony.o src/prony.h | bin
	$(CC) $(CFLAGS) -Isrc -o $@ tools/recip-prony.c $(BUILD)/prony.o $(LIBS)

$(BUILD)/%.o: src/%.c src/*.h | $(BUILD)
	$(CC) $(CFLAGS) -c -o $@ $<

# The objects that write RECIP_VERSION (table headers, run.info, --version)
# are rebuilt when `git describe` changes: $(BUILD)/version holds the one
# they were built with.
VERSIONED := $(patsubst src/%.c,$(BUILD)/%.o,$(shell grep -l RECIP_VERSION src/*.c))
$(VERSIONED): $(BUILD)/version
$(BUILD)/version: FORCE | $(BUILD)
	@echo '$(VERSION)' | cmp -s - $@ 2>/dev/null || echo '$(VERSION)' >$@
FORCE:

$(BUILD)/test_%: tests/test_%.c $(OBJ) tests/*.h src/*.h | $(BUILD)
	$(CC) $(CFLAGS) -Isrc -o $@ $< $(OBJ) -lcmocka $(LIBS)

# The programs the checks, the bench and the studies run besides recip
# (tests/README.md, tools/README.md), built with fixed flags, never
# sanitized (under SANITIZE=1 too: they are references and probes, not the
# code under test).  The reference solvers share no code with recip:
# Hunter's steady-sliding oracle (check_hunter, tools/verif/hunter.sh),
# the LJ half-space solver and the 2D Maugis-Dugdale model (tools/verif;
# built without $(WARN): lj2d.c has sign conversions).  G's structure from
# a cache file (check_gcache) is compiled with src/gtoe*.c, the products it
# checks, and the two modules they call (lowrank, big); the BLAS-rate probe
# (make bench) links recip's objects.
REFOPT   := -O2 -g
REFBIN   := $(BUILD)/hunter $(BUILD)/gstruct
$(BUILD)/hunter: tests/hunter.c | $(BUILD)
	$(CC) $(STD) $(WARN) $(REFOPT) -o $@ $< $(LIBS)
$(BUILD)/lj2d $(BUILD)/md2d: $(BUILD)/%: tools/verif/%.c | $(BUILD)
	$(CC) $(STD) $(REFOPT) -o $@ $< $(LIBS)
$(BUILD)/gstruct: tools/gstruct.c src/gtoe.c src/gtoe_make.c src/gtoe_build.c src/gtoe_peel.c src/gtoe_hbs.c src/lowrank.c src/big.c src/gtoe.h src/gtoe_impl.h src/lowrank.h src/big.h | $(BUILD)
	$(CC) $(STD) $(WARN) $(REFOPT) -Isrc -o $@ tools/gstruct.c src/gtoe.c src/gtoe_make.c src/gtoe_build.c src/gtoe_peel.c src/gtoe_hbs.c src/lowrank.c src/big.c $(LIBS)
$(BUILD)/blasrate: tools/blasrate.c $(OBJ) src/*.h | $(BUILD)
	$(CC) $(CFLAGS) -Isrc -o $@ $< $(OBJ) $(LIBS)

bin $(BUILD) build/fuzz:
	mkdir -p $@

run: all
	$(BIN) input/default.deck

# Unit tests (cmocka), the checks, the bad decks, then the regression decks
# (numdiff against .ref tables): tests/run.sh, tests/README.md.
test: all $(TESTBIN) $(REFBIN)
	@$(TESTENV) tests/run.sh $(BUILD) $(BIN)

# One part of the suite, or a few (tests/README.md): T names them as
# tests/run.sh does, a check (check_hertz), a unit test (test_fe), regress
# or bad-decks: `make check T=check_restart`, `make check T="test_fe regress"`.
check: all $(TESTBIN) $(REFBIN)
	@test -n "$(T)" || { echo "usage: make check T=NAME (check_hertz, test_fe, regress, bad-decks...; tests/README.md)" >&2; exit 2; }
	@for t in $(T); do \
	  case $$t in regress|bad-decks) ;; test_*) test -f tests/$$t.c ;; *) test -f tests/$$t.sh ;; esac || \
	  { echo "make check: no part $$t (the parts: tests/README.md)" >&2; exit 2; }; \
	done
	@$(TESTENV) RECIP_PARTS="$(T)" tests/run.sh $(BUILD) $(BIN)

# The numerical checks again under other OpenBLAS kernels (Haswell, Prescott,
# SkylakeX where the CPU has AVX-512): results must not hang on BLAS's last
# bits (tests/kernels.sh; RECIP_KERNELS="..." to choose).
test-kernels: all $(TESTBIN) $(REFBIN)
	@$(TESTENV) tests/kernels.sh $(BUILD) $(BIN)

# The deck reader under libFuzzer (tests/fuzz_deck.c; tools/fuzz.sh SECONDS
# runs it): clang with its fuzzer runtime (Debian: clang libclang-rt-14-dev).
FUZZCC   ?= clang
FUZZFLAGS := -g -O1 -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all
# the deck modules (src/deck*.c) and what the reader uses
FUZZSRC  := $(wildcard src/deck*.c) src/hash.c src/suggest.c
fuzz: build/fuzz/fuzz_deck

build/fuzz/fuzz_deck: tests/fuzz_deck.c $(FUZZSRC) src/*.h | build/fuzz
	$(FUZZCC) $(STD) $(FUZZFLAGS) -Isrc -o $@ tests/fuzz_deck.c $(FUZZSRC) -lm

bench: all $(BUILD)/blasrate
	@BLASRATE=$(BUILD)/blasrate tools/bench.sh $(SCENES)

# A sweep deck's tasks (doc/batch.md): `make sweep DECK=d.deck [OUT=dir] -j N`
# runs them in parallel under make's jobserver (tools/sweep.mk, one target
# per task), then collects; `make slurm DECK=...` submits a job array and a
# dependent collect job (tools/recip.sbatch).
sweep: all
	@test -n "$(DECK)" || { echo "usage: make sweep DECK=file.deck [OUT=dir] [-j N]" >&2; exit 2; }
	@n=$$($(BIN) --list "$(DECK)") && \
	$(MAKE) --no-print-directory -f tools/sweep.mk RECIP=$(BIN) DECK="$(DECK)" OUT="$(OUT)" NTASKS=$$n

# The paper's figures (doc/figures.md): tools/figures/figures.sh runs each
# input/fig*.deck sweep that is not complete and up to date into output/figN/
# (2 tasks at a time; JOBS=N to change), then draws output/figures/figN.png.
# (the sub-make is passed as $(SUBMAKE): a recipe line naming MAKE itself
# would run even under `make -n`)
SUBMAKE   = $(MAKE)
figures: all
	@MAKE="$(SUBMAKE)" sh tools/figures/figures.sh

slurm: all
	@test -n "$(DECK)" || { echo "usage: make slurm DECK=file.deck [OUT=dir]" >&2; exit 2; }
	@RECIP=$(BIN) sh tools/recip.sbatch --submit "$(DECK)" $(OUT)

# A run folder drawn into DIR/<kind>.png with gnuplot (doc/tutorial.md):
# the kind (static, approach, sliding, a collected sweep) is told from the
# files in DIR (tools/plot/recip-plot; installed as recip-plot); FORMAT=pdf
# or FORMAT=svg for vector pictures (gnuplot's pdfcairo and svg terminals).
FORMAT   ?= png
plot: deps
	@test -n "$(DIR)" || { echo "usage: make plot DIR=output/run [FORMAT=png|pdf|svg]" >&2; exit 2; }
	@sh tools/plot/recip-plot --$(FORMAT) $(DIR)

clean:
	rm -rf build bin

# The version this tree builds (tests/check_install.sh).
version:
	@echo '$(VERSION)'

# The program, its helpers (recip-prony, recip-sweep, recip-slurm,
# recip-plot and what they run, in share/recip/), the example decks, the docs (share/doc/recip)
# and the man page with the version and date filled in: an installed recip
# needs no source tree (tests/check_install.sh).
DOCDIR   := $(PREFIX)/share/doc/recip
DOCS     := README.md doc/tutorial.md doc/deck.md doc/output.md doc/interface.md doc/theory.md doc/batch.md \
            doc/prony.md doc/limitations.md
install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/recip/input \
	  $(DESTDIR)$(PREFIX)/share/recip/plot $(DESTDIR)$(DOCDIR)/fig $(DESTDIR)$(PREFIX)/share/man/man1
	install -m 755 $(BIN) $(DESTDIR)$(PREFIX)/bin/recip
	install -m 755 $(PRONY) $(DESTDIR)$(PREFIX)/bin/recip-prony
	install -m 755 tools/recip-sweep tools/recip-slurm tools/plot/recip-plot $(DESTDIR)$(PREFIX)/bin/
	install -m 644 input/*.deck $(DESTDIR)$(PREFIX)/share/recip/input/
	install -m 644 tools/sweep.mk tools/recip.sbatch $(DESTDIR)$(PREFIX)/share/recip/
	install -m 644 tools/plot/*.gp tools/plot/*.awk $(DESTDIR)$(PREFIX)/share/recip/plot/
	install -m 644 $(DOCS) $(DESTDIR)$(DOCDIR)/
	install -m 644 doc/fig/tutorial-*.png doc/fig/prony-example.png $(DESTDIR)$(DOCDIR)/fig/
	sed -e 's|@VERSION@|$(VERSION)|g' -e 's|@DATE@|$(DATE)|g' -e 's|@PREFIX@|$(PREFIX)|g' \
	  doc/recip.1 >$(DESTDIR)$(PREFIX)/share/man/man1/recip.1
	chmod 644 $(DESTDIR)$(PREFIX)/share/man/man1/recip.1
