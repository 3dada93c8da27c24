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

PKG = petsc hdf5-openmpi inih jansson fftw3
# lazy: pkg-config runs after `make deps` installed the packages
CPPFLAGS = -Icsrc -DWETAD_ROOT='"$(ROOT)"' $(shell pkg-config --cflags $(PKG))
CFLAGS ?= -O2 -g
CFLAGS += -std=gnu11 -Wall -Wextra -Wshadow -Wno-unused-parameter
LDLIBS = $(shell pkg-config --libs $(PKG)) -lgmsh -llapack -lblas -lmvec -lm -lpthread
# the half-space ring kernel's loops call glibc's vector log (libmvec)
VECMATH = -fopenmp-simd -fno-math-errno
SAN := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
CHECK_LIBS = $(shell pkg-config --libs check)

# the library: every C file under csrc/ except the command's main
# (csrc/app/wetad.c); layers and what they may include: csrc/README.md
LIB_SRC := $(sort $(filter-out csrc/app/wetad.c,$(wildcard csrc/*/*.c csrc/*/*/*.c)))
HDR := $(wildcard csrc/*/*.h csrc/*/*/*.h)
LIB_OBJ := $(LIB_SRC:csrc/%.c=$(BUILD)/obj/%.o)
LIB_SAN_OBJ := $(LIB_SRC:csrc/%.c=$(BUILD)/san/%.o)
WETAD := $(BUILD)/wetad
PRO_SRC := $(wildcard pro/*.pro pro/lib/*.pro)

# the model formulations that open alone (make gui-<model>, tests/test_formulations.c)
GUI_MODELS := hemisphere_axi substrate_axi pillar_cell electroadhesion

# case -> thesis figure (make help)
CASES := hertz fig2_9 fig2_9_lattice soft_dewetting table5_1 axi3d axi3d_model_a fig2_4 fig2_12 fig2_13 fig2_12_model_a fig2_12_m2
SWEEPS := fig2_10 fig2_11 fig3_11 fig3_12 fig2_14 fig4_9 fig4_10 fig5_6 fig5_7 fig5_8 fig6_2
fig2_10_WHAT := r_cl(t) for (n, m) = (3,2), (4,3), (5,4) against Eqs 2.1-2.2, grid check (thesis Fig 2.10)
fig2_11_WHAT := v_cl(r0) against Y and |S|, <h>_crit against Eq. 2.26 (thesis Fig 2.11)
fig3_11_WHAT := contact line over a sinusoidal substrate: interface profiles (thesis Fig 3.11)
fig3_12_WHAT := v_avg over a sinusoidal substrate against A and lambda, entrapment (thesis Fig 3.12)
fig2_14_WHAT := squeeze film on a rigid and on a soft substrate, force ratio (thesis Fig 2.14)
soft_dewetting_WHAT := dewetting on the soft substrate of Fig 2.14 with disjoining pressure (beyond the thesis)
fig2_10_BASE := fig2_9
fig2_11_BASE := fig2_11_base
fig3_11_BASE := fig3_12_base
fig3_12_BASE := fig3_12_base
fig2_14_BASE := fig2_14_base
fig2_10_GEO := hemisphere_axi
fig2_11_GEO := hemisphere_axi
fig3_11_GEO := hemisphere_axi
fig3_12_GEO := hemisphere_axi
fig2_14_GEO := hemisphere_axi substrate_axi
fig4_9_WHAT := pillar unit cell, free surface: delta + Delta z vs gap at constant p_av (thesis Fig 4.9)
fig4_10_WHAT := pillar unit cell with penalty contact: s_cl vs F_p, F1 and F2 vs d_p (thesis Fig 4.10)
fig6_2_WHAT := thread breakup into droplets for three widths, the wavelength against the width, interferograms (thesis Fig 6.2)
fig6_2_BASE := fig6_2_base
fig4_9_BASE := fig4_base
fig4_10_BASE := fig4_base
fig4_9_GEO := pillar_cell
fig4_10_GEO := pillar_cell
fig5_6_BASE := fig5_base
fig5_7_BASE := fig5_base
fig5_8_BASE := fig5_base
fig5_6_GEO := electrode
fig5_7_GEO := electrode
fig5_8_GEO := electrode
fig5_6_WHAT := F_es vs V0: electrostatic, constant and field-dependent air conductivity (thesis Fig 5.6)
fig5_7_WHAT := F_es vs lens bulk and surface conductivity, Eq. 5.9 fits, lambda (thesis Fig 5.7)
fig5_8_WHAT := F_es vs sigma_air, sigma_e, eps_L, eps_e, w_a, h_e (thesis Fig 5.8)
hertz_WHAT := elastic surface operator of the hemisphere vs Hertz (thesis 2.2.3, 2.2.7; Hertz ref. 73)
fig2_9_WHAT := axisymmetric soft-EHL dewetting, (n,m) = (3,2), co-moving contact line at the resolution derived from its cohesive zone (thesis Fig 2.9, Fig 2.10)
fig2_9_lattice_WHAT := fig2_9 on the fixed 0.1 um lattice it used before issue 18 (for comparison; fig2_10's base)
table5_1_WHAT := electroadhesion force on the lens, Table 5.1, electrostatic, 2 kV (thesis 5.4-5.5)
axi3d_WHAT := fig2_9 on the 3-D film engine (90 degree sector) to a mean r_cl of 30 um, against model A (issue 19)
axi3d_model_a_WHAT := model A of axi3d: fig2_9 to r_cl = 30 um
fig2_12_WHAT := the spot nucleated at the edge of the contact spot, (5, 4), 12 mN/m, 10 nm, on the 3-D engine: maps of h (thesis Fig 2.12; days of wall at present: README, Model B)
fig2_13_WHAT := from fig2_12's run: s_a(t), s_r(t), their fits and local exponents, rim heights, outward volume: results/fig2_13/summary.json (thesis Fig 2.13)
fig2_12_model_a_WHAT := model A with Fig 2.12's isotherm (5, 4), 12 mN/m, 10 nm, to just before its rim ring ruptures (where cases/fig2_12.case puts the edge defect)
fig2_12_m2_WHAT := fig2_12 with m = 2, (3, 2), 12 mN/m, 10 nm, and no defect: the thesis's spontaneous dry spots all round the perimeter (L444), counted
fig2_4_WHAT := dewetting nucleated off the centre at 91 um on the 3-D engine: inward and outward r_cl(t) against Eqs 2.1 and 2.2 (thesis Fig 2.4; hours of wall)
PY := /usr/bin/python3

.PHONY: FORCE all deps build test bench bench-electro bench-pillar bench-sweeps report help clean $(CASES) $(SWEEPS) $(GUI_MODELS:%=gui-%)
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

$(BUILD)/obj/solid/halfspace.o $(BUILD)/san/solid/halfspace.o: CFLAGS += $(VECMATH)

$(BUILD)/libwetad.a: $(LIB_OBJ)
	ar rcs $@ $^

$(BUILD)/libwetad-san.a: $(LIB_SAN_OBJ)
	ar rcs $@ $^

# the revision the binary is linked from (summary.json build_revision,
# run.h5 wetad_build_revision; git_revision is the tree's at run time)
BUILD_REV = -DWETAD_BUILD_REV='"'"$$(git -C $(CURDIR) describe --always --dirty --abbrev=12 2>/dev/null || echo unknown)"'"'
$(WETAD): csrc/app/wetad.c $(BUILD)/libwetad.a
	$(CC) $(CPPFLAGS) $(CFLAGS) $(BUILD_REV) $< $(BUILD)/libwetad.a $(LDLIBS) -o $@

$(BUILD)/wetad-san: csrc/app/wetad.c $(BUILD)/libwetad-san.a
	$(CC) $(CPPFLAGS) $(CFLAGS) $(SAN) $(BUILD_REV) $< $(BUILD)/libwetad-san.a $(LDLIBS) -o $@

# ---- cases: results/<case>/summary.json from cases/<case>.case
# A case run alone (make without -j) gives OpenBLAS and the ring kernel
# every core (fig2_9: 46 s of wall against 51 s on one thread);
# under make -j each run keeps one thread (wetad's default), as the sweeps
# do.  WETAD_THREADS set by the caller wins.  --continue: a run stopped
# (Ctrl-C, SIGTERM) or killed after a checkpoint goes on from there, as long
# as its case file is the same; otherwise wetad stops with a message
# (--resume or --fresh by hand).
NPROC := $(shell nproc 2>/dev/null || echo 1)
CASE_THREADS = $(if $(filter -j%,$(MAKEFLAGS)),1,$(NPROC))
results/%/summary.json: cases/%.case $(WETAD) $(wildcard geo/*.geo) $(PRO_SRC)
ifeq ($(RUNNER),slurm)
	WETAD=$(WETAD) $(PY) scripts/slurm_sweep.py case $< $(@D)
else
	WETAD_THREADS=$${WETAD_THREADS:-$(CASE_THREADS)} $(WETAD) run $< --continue
endif

$(CASES): %: results/%/summary.json

# dewetting figures: the run, its Fig 2.9-style panels and the ParaView fields
fig2_9: results/fig2_9/fig2_9.png
results/fig2_9/fig2_9.png: results/fig2_9/summary.json scripts/plot_dewetting.py scripts/fields_xdmf.py
	$(PY) scripts/plot_dewetting.py results/fig2_9 $@
	$(PY) scripts/fields_xdmf.py results/fig2_9

# fig2_9 on the fixed lattice: the same panels
fig2_9_lattice: results/fig2_9_lattice/fig2_9_lattice.png
results/fig2_9_lattice/fig2_9_lattice.png: results/fig2_9_lattice/summary.json scripts/plot_dewetting.py
	$(PY) scripts/plot_dewetting.py results/fig2_9_lattice $@

# fig2_9 on the 3-D film engine (issue 19), against model A run to the same
# contact-line radius: the maps, film.xdmf, contact_lines.h5
axi3d: results/axi3d/axi3d.png
results/axi3d/summary.json: results/axi3d_model_a/summary.json
results/axi3d/axi3d.png: results/axi3d/summary.json scripts/plot_dewet3d.py
	$(PY) scripts/plot_dewet3d.py results/axi3d $@

# thesis Fig 2.4 on the 3-D film engine (issue 20): the spot off the axis,
# its inward and outward line with the fits of Eqs 2.1 and 2.2, and the maps
fig2_4: results/fig2_4/fig2_4.png
results/fig2_4/fig2_4.png: results/fig2_4/summary.json scripts/plot_fig2_4.py scripts/plot_dewet3d.py
	$(PY) scripts/plot_dewet3d.py results/fig2_4 results/fig2_4/maps.png
	$(PY) scripts/plot_fig2_4.py results/fig2_4 $@

# thesis Figs 2.12-2.13 on the 3-D film engine (issue 20): the edge spot's
# maps, then the extraction (scripts/fig2_13.py) into results/fig2_13
fig2_12: results/fig2_12/fig2_12.png
results/fig2_12/fig2_12.png: results/fig2_12/summary.json scripts/plot_dewet3d.py
	$(PY) scripts/plot_dewet3d.py results/fig2_12 $@
results/fig2_13/summary.json: results/fig2_12/summary.json scripts/fig2_13.py
	@mkdir -p $(@D)
	$(PY) scripts/fig2_13.py results/fig2_12 results/fig2_13/fig2_13.png $@

# synthetic interferograms of a case's run (issue 21; [optics], README
# "Synthetic interferograms"): make <case>-interferogram, e.g.
# make fig2_9-interferogram: frames, movie, kymograph in
# results/<case>/interferogram/
INTERFEROGRAM_CASES := fig2_9 fig2_9_lattice soft_dewetting axi3d
.PHONY: $(INTERFEROGRAM_CASES:%=%-interferogram)
.SECONDARY: $(INTERFEROGRAM_CASES:%=results/%/interferogram.h5)
$(INTERFEROGRAM_CASES:%=%-interferogram): %-interferogram: results/%/interferogram/kymograph.png
results/%/interferogram.h5: results/%/summary.json cases/%.case $(WETAD)
	$(WETAD) interferogram cases/$*.case
results/%/interferogram/kymograph.png: results/%/interferogram.h5 scripts/plot_interferogram.py
	$(PY) scripts/plot_interferogram.py results/$*

# dewetting on the soft substrate: the same panels
soft_dewetting: results/soft_dewetting/soft_dewetting.png
results/soft_dewetting/soft_dewetting.png: results/soft_dewetting/summary.json scripts/plot_dewetting.py
	$(PY) scripts/plot_dewetting.py results/soft_dewetting $@

# electroadhesion, Table 5.1: the force, the S_z map of Fig 5.5 and the fields
table5_1: results/table5_1/lens_stress.png
results/table5_1/lens_stress.png: results/table5_1/summary.json scripts/electro_post.py
	$(PY) scripts/electro_post.py results/table5_1

# electroadhesion sweeps (scripts/sweep.py): one case per point, run in
# parallel under make -j.  The first case of each mesh meshes it (the mesh is
# cached by its geometry); the cases that share that mesh wait for it.
# SWEEP_OUT moves the whole sweep (make bench runs fig5_6 in a fresh one).
SWEEP_OUT ?= results
export SWEEP_OUT
# RUNNER=local (default): make runs each case here, `make -j` side by side.
# RUNNER=slurm: scripts/slurm_sweep.py submits what make would run here
# (make -n RUNNER=local: the operator builds and the cases without an
# up-to-date result) as Slurm job arrays and waits; the rules below then only
# check that every result is there, and the collector runs as before
# (README, "Running on a cluster").
RUNNER ?= local
ifeq ($(filter $(RUNNER),local slurm),)
$(error RUNNER=$(RUNNER): local or slurm)
endif
define SWEEP_RUN_local
$(SWEEP_OUT)/$(1)/%/summary.json: $(SWEEP_OUT)/$(1)/cases/%.case $(WETAD) $(foreach g,$($(1)_GEO),geo/$(g).geo) $(PRO_SRC)
	@echo "$(1): $$* [$$$$(date +%T)]"
	@$(WETAD) run $$< -o $$(@D) --continue > $$(@D).log 2>&1 || (tail -3 $$(@D).log; exit 1)
$(SWEEP_OUT)/$(1)/.prep/%: $(SWEEP_OUT)/$(1)/cases/%.case $(WETAD) $(foreach g,$($(1)_GEO),geo/$(g).geo) $(PRO_SRC)
	@mkdir -p $$(@D)
	@$(WETAD) operator $$< -o $$@.d > $$@.log 2>&1 || (tail -3 $$@.log; exit 1)
	@touch $$@
endef
define SWEEP_RUN_slurm
$(SWEEP_OUT)/$(1)/.slurm-done: $$($(1)_CASES:%=$(SWEEP_OUT)/$(1)/cases/%.case) $(WETAD) FORCE
	@$(PY) scripts/slurm_sweep.py sweep $(1)
	@touch $$@
$(SWEEP_OUT)/$(1)/%/summary.json: $(SWEEP_OUT)/$(1)/.slurm-done
	@test -f $$@ || { echo "$(1): $$* has no result (see $$(@D).log)"; exit 1; }
$(SWEEP_OUT)/$(1)/.prep/%: $(SWEEP_OUT)/$(1)/.slurm-done
	@mkdir -p $$(@D); test -f $$@ || touch $$@
endef
define SWEEP_RULES
$(1)_CASES := $$(shell $(PY) scripts/sweep.py list $(1) 2>/dev/null)
.SECONDARY: $$($(1)_CASES:%=$(SWEEP_OUT)/$(1)/cases/%.case)
$(SWEEP_OUT)/$(1)/cases/%.case: cases/$($(1)_BASE).case scripts/sweep.py scripts/sweep_axi.py scripts/sweep_thread.py
	@$(PY) scripts/sweep.py case $(1) $$*
$$(eval $$(call SWEEP_RUN_$(RUNNER),$(1)))
.SECONDARY: $$($(1)_CASES:%=$(SWEEP_OUT)/$(1)/.prep/%)
$(SWEEP_OUT)/$(1)/summary.json: $$($(1)_CASES:%=$(SWEEP_OUT)/$(1)/%/summary.json) scripts/sweep.py scripts/sweep_axi.py \
  scripts/sweep_thread.py
	$(PY) scripts/sweep.py collect $(1)
$(1): $(SWEEP_OUT)/$(1)/summary.json
endef
$(foreach s,$(SWEEPS),$(eval $(call SWEEP_RULES,$(s))))
# fig6_2 (thread breakup): each width's synthetic interferograms too
# (frames, movie, kymograph along the thread; [optics] of the base case)
fig6_2: $(fig6_2_CASES:%=$(SWEEP_OUT)/fig6_2/%/interferogram/kymograph.png)
$(SWEEP_OUT)/fig6_2/%/interferogram/kymograph.png: $(SWEEP_OUT)/fig6_2/%/summary.json scripts/plot_interferogram.py
	$(WETAD) interferogram $(SWEEP_OUT)/fig6_2/cases/$*.case -o $(SWEEP_OUT)/fig6_2/$*
	$(PY) scripts/plot_interferogram.py $(SWEEP_OUT)/fig6_2/$*
# "sweep/case:sweep/leader": the case waits for the leader's mesh.  In the
# axisymmetric sweeps (PREP_SWEEPS) the leader and the cases that share its
# mesh wait only for `wetad operator` on the leader's case (mesh and elastic
# operator into the cache, .prep/<leader>), then run side by side; elsewhere
# they wait for the leader's whole run (its mesh is made inside the run).
PREP_SWEEPS := fig2_10 fig2_11 fig3_11 fig3_12 fig2_14
SWEEP_ORDER := $(shell $(PY) scripts/sweep.py order $(SWEEPS) 2>/dev/null)
sweep_of = $(word 1,$(subst /, ,$(1)))
# what a case of leader $(1) ("sweep/case") waits for
sweep_wait = $(if $(filter $(call sweep_of,$(1)),$(PREP_SWEEPS)),$(SWEEP_OUT)/$(call sweep_of,$(1))/.prep/$(notdir $(1)),$(SWEEP_OUT)/$(1)/summary.json)
$(foreach p,$(SWEEP_ORDER),$(eval $(SWEEP_OUT)/$(word 1,$(subst :, ,$(p)))/summary.json: | \
  $(call sweep_wait,$(word 2,$(subst :, ,$(p))))))
# and the leaders themselves
$(foreach l,$(sort $(foreach p,$(SWEEP_ORDER),$(word 2,$(subst :, ,$(p))))),$(if $(filter $(call sweep_of,$(l)),$(PREP_SWEEPS)),\
  $(eval $(SWEEP_OUT)/$(l)/summary.json: | $(call sweep_wait,$(l)))))

# ---- tests
TESTS := test_case test_analytic test_optics test_film test_trisurf test_thread test_elastic test_electro test_pillar test_formulations \
  test_dewet test_slurm
# The whole suite runs under AddressSanitizer + UBSan (library, tests, and
# the wetad command the tests execute).
$(BUILD)/tests/%: tests/%.c tests/check_main.h tests/run_case.h tests/run_spawn.h $(BUILD)/libwetad-san.a $(BUILD)/wetad-san
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(SAN) $(shell pkg-config --cflags check) $< $(BUILD)/libwetad-san.a $(CHECK_LIBS) $(LDLIBS) -o $@

# Leak checking is off where PETSc initialises Open MPI: its plugins leak at
# MPI_Init and are unloaded before LeakSanitizer can name them.  Memory
# errors and undefined behaviour are still checked there.
PETSC_TESTS := test_film test_dewet test_thread
# shell: lk = 1 (leak checking) unless test $$t is one of PETSC_TESTS
LEAK_CHECK = lk=1; case " $(PETSC_TESTS) " in *" $$t "*) lk=0;; esac;
# test_electro, test_pillar, test_formulations (gmsh and getdp, one core
# each), test_trisurf (the 3-D operator) and test_slurm (a private Slurm
# cluster) run beside the others; their output is printed at the end
# (test_case beside them too made the whole slower, 1006 s against 982 s:
# the suite is CPU-bound on 2 cores)
BG_TESTS := test_electro test_pillar test_formulations test_trisurf test_thread test_slurm
# test_slurm is a script (a private Slurm cluster, make RUNNER=slurm): tests/test_slurm.sh
$(BUILD)/tests/test_slurm: tests/test_slurm.sh $(WETAD)
	@mkdir -p $(@D)
	install -m 755 $< $@
test: deps $(WETAD) $(TESTS:%=$(BUILD)/tests/%)
	@rm -rf $(BUILD)/test-out && mkdir -p $(BUILD)/test-out
	@echo "== layers (scripts/check_layers.py: includes only downwards, folder notes, sizes)"
	@$(PY) scripts/check_layers.py > $(BUILD)/test-out/layers.out 2>&1; echo $$? > $(BUILD)/test-out/layers.rc; \
	cat $(BUILD)/test-out/layers.out; \
	for t in $(BG_TESTS); do \
	  $(LEAK_CHECK) \
	  (t0=$$(date +%s); WETAD_TEST_OUT=$(BUILD)/test-out ASAN_OPTIONS=detect_leaks=$$lk \
	    WETAD_BIN_SAN=$(BUILD)/wetad-san WETAD_BIN=$(abspath $(WETAD)) \
	    $(BUILD)/tests/$$t > $(BUILD)/test-out/$$t.out 2>&1; echo $$? > $(BUILD)/test-out/$$t.rc; \
	    echo "   ($$t: $$(( $$(date +%s) - t0 )) s of wall)" >> $(BUILD)/test-out/$$t.out) & \
	done; \
	for t in $(filter-out $(BG_TESTS),$(TESTS)); do \
	  $(LEAK_CHECK) \
	  echo "== $$t (leak check $$lk)"; t0=$$(date +%s); \
	  { WETAD_TEST_OUT=$(BUILD)/test-out WETAD_BIN_SAN=$(BUILD)/wetad-san WETAD_BIN=$(abspath $(WETAD)) \
	    ASAN_OPTIONS=detect_leaks=$$lk \
	    $(BUILD)/tests/$$t; echo $$? > $(BUILD)/test-out/$$t.rc; } 2>&1 | tee $(BUILD)/test-out/$$t.out; \
	  echo "   ($$t: $$(( $$(date +%s) - t0 )) s of wall)"; \
	done; \
	wait; \
	for t in $(BG_TESTS); do \
	  $(LEAK_CHECK) \
	  echo "== $$t (leak check $$lk, ran beside the others)"; cat $(BUILD)/test-out/$$t.out; \
	done; \
	bash scripts/test_summary.sh $(BUILD)/test-out layers $(TESTS) # its exit status: 0 when every rc file says 0

bench: deps $(WETAD)
	$(WETAD) bench cases/hertz.case
	@echo "fig2_9 (cases/fig2_9.case, co-moving nodes: the whole case, fresh results directory, cold operator cache, $(NPROC) threads):"
	@rm -rf $(BUILD)/bench-fig2_9 $(BUILD)/bench-cache && mkdir -p $(BUILD)/bench-cache && \
	  WETAD_THREADS=$(NPROC) WETAD_CACHE=$(abspath $(BUILD)/bench-cache) $(WETAD) run cases/fig2_9.case -o $(BUILD)/bench-fig2_9 2>/dev/null | tail -2
	@$(PY) -c "import json; s = json.load(open('$(BUILD)/bench-fig2_9/summary.json')); \
	  print('  fig2_9 wall %.1f s (goal 60 s, target 20 s): mesh %.2f, operator %.2f, film %.1f (%d steps, %d on moving nodes, %d regrids, %.4f s/step), post %.2f' % \
	  (s['wall_s'], s['wall_mesh_s'], s['wall_operator_s'], s['wall_film_s'], s['steps'], s['comoving_steps'], s['regrids'], s['wall_per_step_s'], s['wall_post_s']))"
	@echo "fig2_9 on the fixed 0.1 um lattice (cases/fig2_9_lattice.case, operator from results/cache):"
	@rm -rf $(BUILD)/bench-fig2_9l && $(WETAD) run cases/fig2_9_lattice.case -o $(BUILD)/bench-fig2_9l 2>/dev/null | tail -2
	@$(PY) -c "import json; s = json.load(open('$(BUILD)/bench-fig2_9l/summary.json')); f = json.load(open('$(BUILD)/bench-fig2_9/summary.json')); \
	  print('  fig2_9_lattice wall %.1f s: film %.1f (%d steps, %.4f s/step), post %.2f; co-moving against it: steps %.2f x, film wall %.2f x' % \
	  (s['wall_s'], s['wall_film_s'], s['steps'], s['wall_per_step_s'], s['wall_post_s'], \
	   f['steps'] / s['steps'], f['wall_film_s'] / s['wall_film_s']))"
	@$(WETAD) bench-surface 8 4 2 1 -o $(BUILD)/bench-surface
	@echo "axi3d to the dewetting onset (cases/axi3d.case with stop = td: model dewetting_3d, the H-matrix, the matrix-free solve):"
	@rm -rf $(BUILD)/bench-axi3d && mkdir -p $(BUILD)/bench-axi3d && \
	  sed -e 's/^stop .*/stop = td/' -e 's/^reference .*/reference = -/' cases/axi3d.case > $(BUILD)/bench-axi3d/axi3d_td.case && \
	  $(WETAD) run $(BUILD)/bench-axi3d/axi3d_td.case -o $(BUILD)/bench-axi3d/run 2>/dev/null | tail -2
	@$(PY) -c "import json; s = json.load(open('$(BUILD)/bench-axi3d/run/summary.json')); \
	  print('  axi3d to t_d: t_d %.4f s, %d nodes, H-matrix %.0f MB (%.3f of dense), wall %.0f s (mesh %.1f, operator %.1f, film %.0f; %d steps, %.1f GMRES a solve), peak RSS %.0f MB' % \
	  (s['t_d_s'], s['film_nodes_max'], s['hmat_bytes'] / 1e6, s['hmat_compression'], s['wall_s'], s['wall_mesh_s'], s['wall_operator_s'], s['wall_film_s'], s['steps'], s['gmres_per_solve'], s['peak_rss_bytes'] / 1e6))"
	@echo "axi3d to 30 um (results/axi3d/summary.json of the last \`make axi3d\`; hours of wall, so bench does not run it):"
	@$(PY) -c "import json, os; p = 'results/axi3d/summary.json'; s = json.load(open(p)) if os.path.exists(p) else None; \
	  print('  not run here: make axi3d' if not s or s.get('status') != 'done' else \
	  '  axi3d: wall %.0f s (goal 1800 s: %.1f x), %d steps, %d nodes at most, peak RSS %.2f GB (goal 8 GB); t_d %+.2f%%, t(30 um) - t_d %+.2f%% against model A' % \
	  (s['wall_s'], s['wall_s'] / 1800, s['steps'], s['film_nodes_max'], s['peak_rss_bytes'] / 1e9, 100 * s['t_d_vs_model_a'], 100 * s['t_r30_minus_td_vs_model_a']))"
	@echo "fig2_12 into the constant-speed regime (results/fig2_12/summary.json of the last \`make fig2_12\`; hours of wall, so bench does not run it):"
	@$(PY) -c "import json, os; p = 'results/fig2_12/summary.json'; s = json.load(open(p)) if os.path.exists(p) else None; \
	  print('  not run here: make fig2_12' if not s else \
	  '  fig2_12 (%s): wall %.0f s (goal 7200 s: %.1f x), %d steps, t_end %.4g s, %d nodes at most, peak RSS %.2f GB' % \
	  (s.get('status'), s['wall_s'], s['wall_s'] / 7200, s['steps'], s['t_end_s'], s['film_nodes_max'], s['peak_rss_bytes'] / 1e9))"
	@echo "thread breakup (cases/fig6_2_base.case, w = 0.5 um: model thread, the spectral operator, the displacement-Schur preconditioner):"
	@rm -rf $(BUILD)/bench-thread && $(WETAD) run cases/fig6_2_base.case -o $(BUILD)/bench-thread 2>/dev/null | tail -2
	@$(PY) -c "import json; s = json.load(open('$(BUILD)/bench-thread/summary.json')); \
	  print('  thread w = 0.5 um: %d nodes, %d steps, %.1f GMRES a solve, wall %.1f s (operator %.2f, film %.1f), peak RSS %.0f MB' % \
	  (s['film_nodes'], s['steps'], s['gmres_per_solve'], s['wall_s'], s['wall_operator_s'], s['wall_film_s'], s['peak_rss_bytes'] / 1e6))"
	@$(MAKE) --no-print-directory bench-pillar
	@$(MAKE) --no-print-directory bench-electro
	@$(MAKE) --no-print-directory bench-sweeps

# every sweep of BENCH_SWEEPS under make -j2 in a fresh results directory
# and a fresh operator/mesh cache: its wall time, its case count and the sum
# of the cases' own wall times (the parallel speed-up is their ratio)
BENCH_SWEEPS ?= fig2_14 fig2_11 fig3_11 fig3_12 fig2_10
BENCH_S := $(BUILD)/bench-sweeps
bench-sweeps: deps $(WETAD)
	@rm -rf $(BENCH_S) && mkdir -p $(BENCH_S)
	@for s in $(BENCH_SWEEPS); do \
	  echo "$$s (make -j2, fresh cache) ..."; \
	  t0=$$(date +%s.%N); \
	  WETAD_CACHE=$(abspath $(BENCH_S))/cache $(MAKE) --no-print-directory -j2 $$s SWEEP_OUT=$(BENCH_S) > $(BENCH_S)/$$s.log 2>&1 \
	    || { tail -5 $(BENCH_S)/$$s.log; exit 1; }; \
	  t1=$$(date +%s.%N); \
	  $(PY) -c "import glob, json; w = [json.load(open(f)).get('wall_s', 0) for f in glob.glob('$(BENCH_S)/$$s/*/summary.json')]; \
	    print('  %-8s wall %6.0f s for %2d cases (sum of case walls %6.0f s, ratio %.2f)' % \
	    ('$$s', $$t1 - $$t0, len(w), sum(w), sum(w) / ($$t1 - $$t0)))"; \
	done

# pillar unit cell (d_p = 17 um, fresh mesh cache): one load point of the free
# model (one solve) and of the contact model (tests/pillar_contact.case: 15
# steps to 3 delta1; per step = its wall time / 15)
BENCH_P := $(BUILD)/bench-pillar
bench-pillar: deps $(WETAD)
	@rm -rf $(BENCH_P) && mkdir -p $(BENCH_P)
	@echo "pillar cell (d_p = 17 um, P2):"
	@for c in cases/fig4_base.case tests/pillar_contact.case; do \
	  n=$$(basename $$c .case); \
	  WETAD_CACHE=$(abspath $(BENCH_P))/cache $(WETAD) run $$c -o $(BENCH_P)/$$n > $(BENCH_P)/$$n.log 2>&1 \
	    || { tail -3 $(BENCH_P)/$$n.log; exit 1; }; \
	  $(PY) -c "import json; s = json.load(open('$(BENCH_P)/$$n/summary.json')); n = s['steps']; \
	    print('  %-7s model: %5.1f s for %2d load step(s), %.1f s per step (mesh %.1f s)' % \
	    (s['model'], s['wall_solve_s'], n, s['wall_solve_s'] / n, s['wall_mesh_s']))"; \
	done

# electroadhesion: the whole fig5_6 sweep under make -j2 in a fresh directory
# (its one mesh included), then one 2 kV point per model, alone on the
# machine, on the cached mesh
BENCH_E := $(BUILD)/bench-electro
BENCH_POINTS := es_V2 cond_V2 field_Ec14p4_sL5_V2
bench-electro: deps $(WETAD)
	@rm -rf $(BENCH_E) && mkdir -p $(BENCH_E)
	@echo "fig5_6 (the whole sweep, make -j2, fresh mesh cache):"
	@t0=$$(date +%s.%N); \
	  WETAD_CACHE=$(abspath $(BENCH_E))/cache $(MAKE) --no-print-directory -j2 fig5_6 SWEEP_OUT=$(BENCH_E) > $(BENCH_E)/sweep.log 2>&1 \
	    || { tail -5 $(BENCH_E)/sweep.log; exit 1; }; \
	  t1=$$(date +%s.%N); \
	  echo "  fig5_6 wall $$(awk "BEGIN { printf \"%.0f\", $$t1 - $$t0 }") s for $(words $(fig5_6_CASES)) cases"
	@for c in $(BENCH_POINTS); do \
	  WETAD_CACHE=$(abspath $(BENCH_E))/cache $(WETAD) run $(BENCH_E)/fig5_6/cases/$$c.case -o $(BENCH_E)/point_$$c > /dev/null 2>&1 \
	    || { echo "bench: $$c failed"; exit 1; }; \
	  $(PY) -c "import json; s = json.load(open('$(BENCH_E)/point_$$c/summary.json')); \
	    print('  one point, %-13s 2 kV: solve + force %.1f s%s' % (s['model'], s['wall_solve_s'], \
	    ', %d Newton iterations' % s['newton_iterations'] if 'newton_iterations' in s else ''))"; \
	done

# results/REPORT.md from whatever summaries exist (the targets not run yet are
# listed); `make -j2 fig2_10 ... report` writes it after the other goals
report: $(filter $(CASES) $(SWEEPS),$(MAKECMDGOALS))
	$(PY) scripts/report.py $(SWEEP_OUT)

# ---- a formulation in the gmsh GUI (ONELAB): results/gui/<model>/ holds the
# pair <model>.geo / <model>.pro (one Include each of geo/ and pro/, so that
# gmsh finds the .geo next to the .pro, as ONELAB expects) and every output
$(GUI_MODELS:%=gui-%): gui-%: deps
	scripts/gui_pair.sh $* results/gui/$*
	gmsh results/gui/$*/$*.pro -setstring Solver.Executable0 getdp -setnumber Solver.Timeout 60

help:
	@echo "make            deps + build + default case ($(DEFAULT_CASE))"
	@echo "make report     results/REPORT.md: every reproduced number against the thesis's"
	@echo "make test       test suite;  make bench  timings;  make deps  Debian packages"
	@echo "make gui-MODEL  open pro/MODEL.pro with its .geo in the gmsh GUI (ONELAB; MODEL: $(GUI_MODELS))"
	@echo "make TARGET RUNNER=slurm   the same on a Slurm cluster (site file scripts/slurm.site or SLURM_SITE;"
	@echo "                 scripts/slurm_local.sh start|stop: a private one-node cluster here)"
	@echo "case targets (results/<case>/):"
	@$(foreach c,$(CASES) $(SWEEPS),printf "  make %-12s %s\n" "$(c)" "$($(c)_WHAT)";)

clean:
	rm -rf $(BUILD)
