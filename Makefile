# wetadhesion -- wet adhesion at soft interfaces (M. Chudak, TU/e 2020)
#
#   make            install missing Debian packages, build, run the default case
#   make test       run the test suite (parser tests under ASan + UBSan)
#   make bench      wall times of the main phases
#   make help       every target, with the thesis figure it reproduces
#
# Every case target writes results/<case>/ (git-ignored, regenerable).

SHELL := /bin/bash
CC ?= gcc
BUILD := build
ROOT := $(CURDIR)
DEFAULT_CASE := fig2_9

PKG = petsc hdf5-openmpi inih jansson
# lazy: pkg-config runs after `make deps` installed the packages
CPPFLAGS = -Icsrc -DWETAD_ROOT='"$(ROOT)"' $(shell pkg-config --cflags $(PKG))
CFLAGS ?= -O2 -g
CFLAGS += -std=gnu11 -Wall -Wextra -Wshadow -Wno-unused-parameter
LDLIBS = $(shell pkg-config --libs $(PKG)) -lgmsh -lm
SAN := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
CHECK_LIBS = $(shell pkg-config --libs check)

LIB_SRC := $(addprefix csrc/,units.c case.c case_schema.c proc.c h5out.c mesh.c \
             elastic.c analytic.c hertz.c film.c filmts.c dewet.c halfspace.c filmop.c electro.c electro_model.c)
HDR := $(wildcard csrc/*.h)
LIB_OBJ := $(LIB_SRC:csrc/%.c=$(BUILD)/obj/%.o)
LIB_SAN_OBJ := $(LIB_SRC:csrc/%.c=$(BUILD)/san/%.o)
WETAD := $(BUILD)/wetad
PRO_SRC := $(wildcard pro/*.pro pro/lib/*.pro)

# case -> thesis figure (make help)
CASES := hertz fig2_9 table5_1
SWEEPS := fig5_6
fig5_6_WHAT := F_es vs V0: electrostatic, constant and field-dependent air conductivity (thesis Fig 5.6)
hertz_WHAT := elastic surface operator of the hemisphere vs Hertz (thesis 2.2.3, 2.2.7; Hertz ref. 73)
fig2_9_WHAT := axisymmetric soft-EHL dewetting, (n,m) = (3,2) (thesis Fig 2.9, Fig 2.10)
table5_1_WHAT := electroadhesion force on the lens, Table 5.1, electrostatic, 2 kV (thesis 5.4-5.5)
PY := /usr/bin/python3

.PHONY: all deps build test bench help clean $(CASES) $(SWEEPS)
.DELETE_ON_ERROR:

all: deps build $(DEFAULT_CASE)
	@echo "default case done: results/$(DEFAULT_CASE)/"

deps:
	@bash scripts/deps.sh

build: $(WETAD)

$(BUILD)/obj/%.o: csrc/%.c $(HDR) | deps
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(BUILD)/san/%.o: csrc/%.c $(HDR) | deps
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(SAN) -c $< -o $@

$(BUILD)/libwetad.a: $(LIB_OBJ)
	ar rcs $@ $^

$(BUILD)/libwetad-san.a: $(LIB_SAN_OBJ)
	ar rcs $@ $^

$(WETAD): csrc/wetad.c $(BUILD)/libwetad.a
	$(CC) $(CPPFLAGS) $(CFLAGS) $< $(BUILD)/libwetad.a $(LDLIBS) -o $@

$(BUILD)/wetad-san: csrc/wetad.c $(BUILD)/libwetad-san.a
	$(CC) $(CPPFLAGS) $(CFLAGS) $(SAN) $< $(BUILD)/libwetad-san.a $(LDLIBS) -o $@

# ---- cases: results/<case>/summary.json from cases/<case>.case
results/%/summary.json: cases/%.case $(WETAD) $(wildcard geo/*.geo) $(PRO_SRC)
	$(WETAD) run $<

$(CASES): %: results/%/summary.json

# dewetting figures: the run, its Fig 2.9-style panels and the ParaView fields
fig2_9: results/fig2_9/fig2_9.png
results/fig2_9/fig2_9.png: results/fig2_9/summary.json scripts/plot_dewetting.py scripts/fields_xdmf.py
	$(PY) scripts/plot_dewetting.py results/fig2_9 $@
	$(PY) scripts/fields_xdmf.py results/fig2_9

# electroadhesion sweeps (scripts/sweep.py): one case per point, run in
# parallel under make -j; the first case meshes (the mesh is cached), the
# others wait for it
FIG5_6_CASES := $(shell $(PY) scripts/sweep.py list fig5_6 2>/dev/null)
.SECONDARY: $(FIG5_6_CASES:%=results/fig5_6/cases/%.case)
results/fig5_6/cases/%.case: cases/fig5_base.case scripts/sweep.py
	@$(PY) scripts/sweep.py case fig5_6 $*
results/fig5_6/es_1kV/summary.json: results/fig5_6/cases/es_1kV.case $(WETAD) geo/electrode.geo $(PRO_SRC)
	@echo "fig5_6: es_1kV"
	@$(WETAD) run $< -o $(@D)
results/fig5_6/%/summary.json: results/fig5_6/cases/%.case $(WETAD) geo/electrode.geo $(PRO_SRC) | results/fig5_6/es_1kV/summary.json
	@echo "fig5_6: $*"
	@$(WETAD) run $< -o $(@D) > $(@D).log 2>&1 || (tail -3 $(@D).log; exit 1)
results/fig5_6/summary.json: $(FIG5_6_CASES:%=results/fig5_6/%/summary.json) scripts/sweep.py
	$(PY) scripts/sweep.py collect fig5_6
fig5_6: results/fig5_6/summary.json

# ---- tests
TESTS := test_case test_analytic test_film test_elastic test_electro test_dewet
# The whole suite runs under AddressSanitizer + UBSan (library, tests, and
# the wetad command the tests execute).
$(BUILD)/tests/%: tests/%.c tests/check_main.h $(BUILD)/libwetad-san.a $(BUILD)/wetad-san
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(SAN) $(shell pkg-config --cflags check) $< $(BUILD)/libwetad-san.a $(CHECK_LIBS) $(LDLIBS) -o $@

# Leak checking is off where PETSc initialises Open MPI: its plugins leak at
# MPI_Init and are unloaded before LeakSanitizer can name them.  Memory
# errors and undefined behaviour are still checked there.
PETSC_TESTS := test_film test_dewet
# test_electro (gmsh and getdp, one core) runs beside the others; its
# output is printed at the end
BG_TESTS := test_electro
test: deps $(TESTS:%=$(BUILD)/tests/%)
	@rm -rf $(BUILD)/test-out && mkdir -p $(BUILD)/test-out
	@fail=0; \
	for t in $(BG_TESTS); do \
	  (WETAD_TEST_OUT=$(BUILD)/test-out ASAN_OPTIONS=detect_leaks=1 \
	    $(BUILD)/tests/$$t > $(BUILD)/test-out/$$t.out 2>&1; echo $$? > $(BUILD)/test-out/$$t.rc) & \
	done; \
	for t in $(filter-out $(BG_TESTS),$(TESTS)); do \
	  lk=1; case " $(PETSC_TESTS) " in *" $$t "*) lk=0;; esac; \
	  echo "== $$t (leak check $$lk)"; \
	  WETAD_TEST_OUT=$(BUILD)/test-out WETAD_BIN_SAN=$(BUILD)/wetad-san \
	    ASAN_OPTIONS=detect_leaks=$$lk \
	    $(BUILD)/tests/$$t || fail=1; \
	done; \
	wait; \
	for t in $(BG_TESTS); do \
	  echo "== $$t (leak check 1, ran beside the others)"; cat $(BUILD)/test-out/$$t.out; \
	  [ "$$(cat $(BUILD)/test-out/$$t.rc)" = 0 ] || fail=1; \
	done; exit $$fail

bench: deps $(WETAD)
	$(WETAD) bench cases/hertz.case
	@echo "fig2_9 (the whole case, fresh results directory):"
	@rm -rf $(BUILD)/bench-fig2_9 && $(WETAD) run cases/fig2_9.case -o $(BUILD)/bench-fig2_9 2>/dev/null | tail -2
	@$(PY) -c "import json; s = json.load(open('$(BUILD)/bench-fig2_9/summary.json')); \
	  print('  fig2_9 wall %.1f s: mesh %.2f, operator %.2f, film %.1f (%d steps, %.4f s/step), post %.2f' % \
	  (s['wall_s'], s['wall_mesh_s'], s['wall_operator_s'], s['wall_film_s'], s['steps'], s['wall_per_step_s'], s['wall_post_s']))"

help:
	@echo "make            deps + build + default case ($(DEFAULT_CASE))"
	@echo "make test       test suite;  make bench  timings;  make deps  Debian packages"
	@echo "case targets (results/<case>/):"
	@$(foreach c,$(CASES) $(SWEEPS),printf "  make %-12s %s\n" "$(c)" "$($(c)_WHAT)";)

clean:
	rm -rf $(BUILD)
