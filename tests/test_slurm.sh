#!/bin/bash
# test_slurm -- sweeps on a real Slurm (issue 22), run by `make test`.
#
# Starts a private single-node Slurm cluster (scripts/slurm_local.sh; make
# deps installs slurm-wlm and munge), then:
#  1. fig2_14 (two cases) locally with make -j2, and with RUNNER=slurm, the
#     second time with one case deliberately broken (a bad key appended to
#     soft.case): the make command fails and names that case's log, the
#     other case finished; with the case file repaired, the same make
#     command submits only that case (one task; rigid's summary untouched)
#     and ends.  Every number of both cases' summaries and of the sweep's
#     summary equals the local run's to the printed digits (the same
#     computation: tolerance 0).
#  2. A dewetting case (tests/dewet_tcs43.case to r_cl = 15 um, checkpoints
#     every 1 s) as a single Slurm task, sent SIGTERM with `scancel
#     --signal=TERM` half-way between t_d and its end (taken from an
#     uninterrupted local run of the same case): wetad checkpoints and exits
#     75, the task requeues itself, the rerun resumes from the checkpoint
#     (its log says so, with or without the integrator's history: below;
#     Slurm counts one restart), and its summary equals
#     the uninterrupted run's: t_d to 1e-6 relative and every other number
#     to the printed digits (measured: equal).
# The cluster is stopped at the end, also when a check fails.
set -u
unset MAKEFLAGS MFLAGS MAKELEVEL
ROOT=$PWD
[ -f "$ROOT/Makefile" ] && [ -f "$ROOT/scripts/slurm_local.sh" ] || { echo "test_slurm: run from the repository root"; exit 1; }
OUT=$(realpath -m "${WETAD_TEST_OUT:-/tmp}/slurm")
rm -rf "$OUT" && mkdir -p "$OUT"
export WETAD_CACHE=$OUT/cache
export WETAD_SLURM_PORT=${WETAD_SLURM_PORT:-6827}
PY=/usr/bin/python3
WETAD=$ROOT/build/wetad
CL=$OUT/cluster
fails=0
ok() { echo "  ok: $*"; }
bad() { echo "  FAIL: $*"; fails=$((fails + 1)); }
stop_cluster() { bash "$ROOT/scripts/slurm_local.sh" stop "$CL" > /dev/null 2>&1; }
trap stop_cluster EXIT

echo "test_slurm: private cluster in $CL (port $WETAD_SLURM_PORT)"
if ! bash "$ROOT/scripts/slurm_local.sh" start "$CL" > "$OUT/cluster.log" 2>&1; then
  cat "$OUT/cluster.log"; tail -5 "$CL"/*.log 2>/dev/null
  echo "test_slurm: FAIL: the local cluster did not start"; exit 1
fi
export SLURM_CONF=$CL/slurm.conf

# the numbers of two summaries: the worst relative difference and its key
cmp_summary() {
  "$PY" - "$1" "$2" <<'EOF'
import json, math, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
def nums(d, pre=""):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from nums(v, pre + k + ".")
        elif isinstance(v, (int, float)) and not isinstance(v, bool) and "wall" not in k and "rss" not in k:
            yield pre + k, float(v)
na, nb = dict(nums(a)), dict(nums(b))
worst, key = 0.0, "none"
for k, x in na.items():
    y = nb.get(k)
    d = math.inf if y is None else 0.0 if (x == y or (math.isnan(x) and math.isnan(y))) else abs(y - x) / max(abs(x), 1e-300)
    if d > worst or (d == math.inf and worst != math.inf):
        worst, key = d, "%s: %r against %r" % (k, y, x)
print("%.3g %d %s" % (worst, len(na), key))
EOF
}

# ---- 1. fig2_14: local, then on Slurm with a deliberate failure ----------
L=$OUT/local S=$OUT/slurm
t0=$(date +%s)
make --no-print-directory -j2 fig2_14 SWEEP_OUT="$L" > "$OUT/local.log" 2>&1 || { tail -5 "$OUT/local.log"; bad "the local fig2_14 failed"; }
echo "  fig2_14 locally: $(( $(date +%s) - t0 )) s"
make --no-print-directory SWEEP_OUT="$S" "$S/fig2_14/cases/rigid.case" "$S/fig2_14/cases/soft.case" > /dev/null 2>&1
printf '\n[solver]\nnot_a_key = 1\n' >> "$S/fig2_14/cases/soft.case"   # a case error: wetad exits 2
t0=$(date +%s)
make --no-print-directory -j2 fig2_14 RUNNER=slurm SWEEP_OUT="$S" > "$OUT/slurm1.log" 2>&1
rc=$?
echo "  fig2_14 on Slurm, soft.case broken: $(( $(date +%s) - t0 )) s, make exit $rc"
if [ $rc -ne 0 ] && grep -q "soft did not finish on Slurm; its log: $S/fig2_14/soft.log" "$OUT/slurm1.log" &&
   [ -f "$S/fig2_14/rigid/summary.json" ] && [ ! -f "$S/fig2_14/soft/summary.json" ]; then
  ok "the broken case failed the make command, named with its log; the other case finished"
else
  tail -8 "$OUT/slurm1.log"; bad "a failed task was not reported as it should be (make exit $rc)"
fi
m_rigid=$(stat -c %Y.%y "$S/fig2_14/rigid/summary.json" 2>/dev/null)
rm -f "$S/fig2_14/cases/soft.case"   # repaired: make writes it again
t0=$(date +%s)
make --no-print-directory -j2 fig2_14 RUNNER=slurm SWEEP_OUT="$S" > "$OUT/slurm2.log" 2>&1
rc=$?
echo "  the same make command again: $(( $(date +%s) - t0 )) s, make exit $rc"
tasks=$(cat "$S"/fig2_14/.slurm/fig2_14-*.tasks 2>/dev/null | grep -c . )
if [ $rc -eq 0 ] && grep -q "fig2_14: 1 tasks submitted" "$OUT/slurm2.log" && grep -q "/soft$" "$S/fig2_14/.slurm/fig2_14-cases.tasks" &&
   [ "$(stat -c %Y.%y "$S/fig2_14/rigid/summary.json")" = "$m_rigid" ]; then
  ok "the rerun submitted only the failed case (1 task; rigid's result untouched)"
else
  tail -8 "$OUT/slurm2.log"; bad "the rerun did not resubmit only the failed case (exit $rc, task lists: $tasks lines)"
fi
for f in rigid/summary.json soft/summary.json summary.json; do
  if [ -f "$L/fig2_14/$f" ] && [ -f "$S/fig2_14/$f" ]; then
    read -r worst n key <<< "$(cmp_summary "$L/fig2_14/$f" "$S/fig2_14/$f")"
    if [ "$worst" = 0 ]; then ok "fig2_14/$f: its $n numbers equal the local run's (tolerance 0)"
    else bad "fig2_14/$f differs from the local run's: $key (relative $worst, tolerance 0)"; fi
  else
    bad "fig2_14/$f missing"
  fi
done

# ---- 2. a task killed with scancel --signal=TERM resumes -----------------
K=$OUT/kill.case
{ sed -e 's/^r_stop *=.*/r_stop = 15 um/' "$ROOT/tests/dewet_tcs43.case"; printf '\ncheckpoint_s = 1 s\n'; } > "$K"
t0=$(date +%s)
"$WETAD" run "$K" -o "$OUT/kill_ref" > "$OUT/kill_ref.log" 2>&1 || bad "the uninterrupted run failed (see $OUT/kill_ref.log)"
echo "  the uninterrupted run: $(( $(date +%s) - t0 )) s"
read -r t_sig t_d_ref <<< "$("$PY" -c "
import json, h5py
s = json.load(open('$OUT/kill_ref/summary.json'))
t = h5py.File('$OUT/kill_ref/run.h5')['series/t'][:]
print(0.5 * (s['t_d_s'] + t[-1]), s['t_d_s'])")"
t0=$(date +%s)
"$PY" "$ROOT/scripts/slurm_sweep.py" case "$K" "$OUT/kill_slurm" > "$OUT/kill_slurm.run.log" 2>&1 &
runner=$!
job="" last=""
for _ in $(seq 600); do
  [ -n "$job" ] || job=$(squeue -h -n wetad-kill_slurm-case -o %A 2>/dev/null | head -1)
  last=$("$PY" -c "
import h5py
try: print(h5py.File('$OUT/kill_slurm/run.h5')['series/t'][-1])
except Exception: print('nan')" 2>/dev/null)
  if [ -n "$job" ] && "$PY" -c "import sys; sys.exit(0 if float('$last') >= $t_sig else 1)"; then break; fi
  sleep 0.2
done
if [ -n "$job" ]; then
  scancel --signal=TERM "$job"
  echo "  scancel --signal=TERM $job at a checkpoint at t = $last s (t_d $t_d_ref s, target $t_sig s)"
else
  bad "the task was not seen running"
fi
wait $runner
rc=$?
echo "  the killed task's runner: $(( $(date +%s) - t0 )) s, exit $rc"
restarts=$(scontrol show job "$job" 2>/dev/null | sed -n 's/.*Restarts=\([0-9]*\).*/\1/p' | head -1)
# each part of the check on its own, so that a failure says which one
why=""
[ $rc -eq 0 ] || why="$why; the runner exited $rc"
grep -q "exited 75" "$OUT"/.slurm/wetad-kill_slurm-case-*.out 2>/dev/null ||
  why="$why; the task's Slurm log has no 'exited 75' (wetad did not checkpoint and exit on SIGTERM)"
# the resume itself: "resuming at t = ... (the integrator's history kept: as if
# not stopped)", or, when the signal's checkpoint is the state at which the run
# itself started its integrator afresh on a new grid, "(no integrator history:
# BDF2 restarts)", as the uninterrupted run did there (seen here: the kill at
# t = 6.01003 s, step 1304, a regrid of tests/dewet_tcs43.case; all 22 numbers
# equal).  Either way the summary's equality below (tolerance 0) is the proof.
resumed=$(grep -o "resuming at t = [^)]*)" "$OUT/kill_slurm.log" 2>/dev/null | tail -n 1)
[ -n "$resumed" ] || why="$why; wetad's log has no resume ('resuming at t = ...')"
[ "${restarts:-0}" -ge 1 ] || why="$why; Slurm counts ${restarts:-no} restarts"
if [ -z "$why" ]; then
  ok "the task checkpointed on SIGTERM (exit 75), was requeued (restarts $restarts) and resumed from its checkpoint (wetad: '$resumed')"
else
  for f in "$OUT/kill_slurm.run.log" "$OUT/kill_slurm.log" "$OUT"/.slurm/wetad-kill_slurm-case-*.out; do
    [ -f "$f" ] || { echo "  | $f: missing"; continue; }
    echo "  | $f (its last 12 lines):"
    tail -n 12 "$f" | tr '\r' '\n' | tail -n 12 | sed 's/^/  |   /'
  done
  # what Slurm itself did with the job (a requeue it made, a node it lost, a launch it failed)
  for f in "$CL/slurmctld.log" "$CL/slurmd.log"; do
    [ -f "$f" ] || continue
    echo "  | $f (the job's and the node's lines, the last 15):"
    grep -iE "JobId=${job:-none}[^0-9]|job ${job:-none}[^0-9]|requeue|not responding|credential|node_fail|launch" "$f" |
      tail -n 15 | sed 's/^/  |   /'
  done
  bad "the killed task did not requeue and resume${why}"
fi
if [ -f "$OUT/kill_slurm/summary.json" ]; then
  read -r worst n key <<< "$(cmp_summary "$OUT/kill_ref/summary.json" "$OUT/kill_slurm/summary.json")"
  dtd=$("$PY" -c "
import json
a, b = (json.load(open(p))['t_d_s'] for p in ('$OUT/kill_ref/summary.json', '$OUT/kill_slurm/summary.json'))
print('%.3g %.10g %.10g' % (abs(b / a - 1), b, a))")
  read -r dtd_rel td1 td0 <<< "$dtd"
  if "$PY" -c "import sys; sys.exit(0 if $dtd_rel <= 1e-6 else 1)"; then ok "resumed t_d $td1 s against $td0 s uninterrupted (relative $dtd_rel, tolerance 1e-6)"
  else bad "resumed t_d $td1 s against $td0 s (relative $dtd_rel, tolerance 1e-6)"; fi
  if [ "$worst" = 0 ]; then ok "all $n numbers of the resumed run's summary equal the uninterrupted run's (tolerance 0)"
  else bad "the resumed run's summary differs: $key (relative $worst, tolerance 0)"; fi
else
  bad "the killed task left no summary"
fi

if [ $fails -eq 0 ]; then echo "test_slurm: 100%: all checks passed"; exit 0; fi
echo "test_slurm: $fails check(s) failed"
exit 1
