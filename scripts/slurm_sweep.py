#!/usr/bin/python3
"""slurm_sweep.py -- run a sweep's cases (or one case) as Slurm jobs.

`make <sweep> RUNNER=slurm` calls

    slurm_sweep.py sweep <sweep>        (the Makefile, after writing the case files)
    slurm_sweep.py case <case> <dir>    (a single case: make <case> RUNNER=slurm)

What runs is what `make` would run locally: the sweep's plan is make's own
(`make -n RUNNER=local`, the same targets): the `wetad operator` commands
that fill the mesh/operator cache (.prep stamps of the cases that share a
mesh) and the `wetad run` commands of the cases without an up-to-date
result.  They are submitted as Slurm job arrays, one task per command:
first the operators, then the runs that others wait for (the leaders of the
sweeps whose leader makes the mesh inside its run), then the rest, each
array depending on the ones before (afterok).  Resources come from the site
file (SLURM_SITE, default scripts/slurm.site; per model).  The script waits
for the arrays with one updating progress line, then names every task that
did not finish with its log; the Makefile then runs the collector, the same
as the local path.

A task (slurm_sweep.py task <list> under sbatch) runs its command with
srun, so that `scancel --signal=TERM` and the time limit's SIGTERM (sbatch
--signal, the site file's `grace` seconds before the limit) reach wetad,
which writes a checkpoint and exits 75; the task then requeues itself
(scontrol requeue) and its rerun continues with --resume from that
checkpoint.  A run.h5 left by a killed task (status "running" or
"interrupted") is always resumed; every other case starts afresh, as the
local path does.  Rerunning the make command after a failure submits only
what make still finds to do: the cases without a finished result.

While waiting, a requeued task of this sweep that Slurm holds back by its
requeue delay (reason BeginTime, ~2 minutes) is released to start 3 s
later (scontrol update StartTime=now+3; at once, an attempt can land in
the second in which slurmd revoked the killed one's credential, and is
killed): on a busy cluster it still queues like any job.
"""
import configparser
import os
import re
import shlex
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EX_INTERRUPTED = 75  # wetad: stopped by a signal after a checkpoint (resumable)


def die(msg):
    sys.stderr.write("slurm_sweep.py: %s\n" % msg)
    sys.exit(1)


# ---- the site file ------------------------------------------------------

def site():
    path = os.environ.get("SLURM_SITE") or os.path.join(ROOT, "scripts", "slurm.site")
    cp = configparser.ConfigParser(inline_comment_prefixes=("#",))
    try:
        with open(path) as f:
            cp.read_file(f)
    except OSError as e:
        die("site file %s: %s" % (path, e))
    except configparser.Error as e:
        die("site file %s: %s" % (path, e))
    if "slurm" not in cp:
        die("site file %s: no [slurm] section" % path)
    return path, cp


def resources(cp, model):
    """sbatch options for a case of this model: [slurm], then [model <name>]"""
    r = dict(cp["slurm"])
    sec = "model " + model
    if sec in cp:
        r.update(cp[sec])
    opts = []
    for key, opt in (("partition", "--partition"), ("time", "--time"), ("mem", "--mem"),
                     ("cpus", "--cpus-per-task"), ("account", "--account"), ("qos", "--qos")):
        v = r.get(key, "").strip()
        if v:
            opts.append("%s=%s" % (opt, v))
    grace = r.get("grace", "120").strip()
    if not re.fullmatch(r"\d+", grace):
        die("site file: grace = %r is not a number of seconds" % grace)
    opts.append("--signal=TERM@%s" % grace)  # to the job steps (srun): wetad checkpoints
    extra = r.get("sbatch", "").strip()
    if extra:
        opts += shlex.split(extra)
    return tuple(opts)


def case_model(path):
    try:
        with open(path) as f:
            for line in f:
                m = re.match(r"\s*model\s*=\s*(\S+)", line)
                if m:
                    return m.group(1)
    except OSError:
        pass
    return "default"


# ---- make's plan --------------------------------------------------------

RUN_RE = re.compile(r"(\S*wetad) run (\S+) -o (\S+)(?: --continue)? >")  # (the local rule continues an unfinished run: so does this runner)
OP_RE = re.compile(r"(\S*wetad) operator (\S+) -o (\S+)\.d >")


def plan(target):
    """the wetad commands make would run for target: [(kind, wetad, case, out)]"""
    cmd = ["make", "-n", "--no-print-directory", "RUNNER=local", target]
    p = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode:
        die("`%s` failed:\n%s" % (" ".join(cmd), p.stderr[-2000:]))
    tasks = []
    for line in p.stdout.splitlines():
        m = OP_RE.search(line)
        if m:
            tasks.append(("prep", m.group(1), m.group(2), m.group(3)))
            continue
        m = RUN_RE.search(line)
        if m:
            tasks.append(("run", m.group(1), m.group(2), m.group(3)))
    return tasks


def leaders(sweep):
    """the cases other cases of the sweep wait for (sweep.py order)"""
    p = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "sweep.py"), "order", sweep],
                       cwd=ROOT, stdout=subprocess.PIPE, text=True)
    return {pair.split(":")[1].split("/", 1)[1] for pair in p.stdout.split() if ":" in pair}


# ---- submission and waiting ----------------------------------------------

def submit(name, tasks, opts, after, logdir):
    """one array for tasks (same resources); its job id"""
    os.makedirs(logdir, exist_ok=True)
    lst = os.path.join(logdir, "%s.tasks" % name)
    with open(lst + ".tmp", "w") as f:
        for kind, wetad, case, out in tasks:
            f.write("%s\t%s\t%s\t%s\n" % (kind, os.path.abspath(os.path.join(ROOT, wetad)),
                                          os.path.abspath(os.path.join(ROOT, case)),
                                          os.path.abspath(os.path.join(ROOT, out))))
    os.replace(lst + ".tmp", lst)
    cmd = ["sbatch", "--parsable", "--requeue", "--open-mode=append", "--job-name=wetad-" + name,
           "--array=0-%d" % (len(tasks) - 1), "--output=" + os.path.join(logdir, "%x-%A_%a.out"),
           "--chdir=" + ROOT]
    cmd += list(opts)
    if after:  # a failed dependency ends the dependent tasks (they are reported as not finished)
        cmd += ["--dependency=afterok:" + ":".join(after), "--kill-on-invalid-dep=yes"]
    cmd.append("--wrap=" + " ".join(shlex.quote(a) for a in ["/usr/bin/python3", os.path.abspath(__file__),
                                                                "task", lst]))
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode:
        die("sbatch failed: %s" % p.stderr.strip())
    return p.stdout.strip().split(";")[0]


def squeue(jobs):
    """[id, state, start time, reason] of each task still known"""
    p = subprocess.run(["squeue", "-h", "-r", "-j", ",".join(jobs), "-o", "%i %T %S %r"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode:  # ids no longer known: all done
        return []
    return [line.split(None, 3) for line in p.stdout.splitlines() if line.strip()]


def epoch(stamp):
    """squeue's start time (2026-12-22T00:16:47) in seconds, or None (N/A)"""
    try:
        return time.mktime(time.strptime(stamp, "%Y-%m-%dT%H:%M:%S"))
    except (TypeError, ValueError):
        return None


RELEASE_S = 3  # a requeued task starts this long after its release (wait)


def wait(label, jobs, total):
    tty = sys.stderr.isatty()
    last = ""
    while True:
        rows = squeue(jobs)
        for r in rows:  # a requeued task held back by Slurm's requeue delay
            # released to start RELEASE_S from now, not at once: slurmd
            # revokes the killed attempt's credential with a resolution of
            # a second, and an attempt launched within that second is
            # killed ("Job credential revoked", seen in a CI run: the
            # release 0.6 s after the requeue, the launch 0.1 s later)
            if len(r) < 4 or r[1] != "PENDING" or r[3].strip() != "BeginTime":
                continue
            start = epoch(r[2])
            if start is not None and start > time.time() + RELEASE_S + 2:
                subprocess.run(["scontrol", "update", "JobId=" + r[0], "StartTime=now+%d" % RELEASE_S],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        running = sum(r[1] == "RUNNING" for r in rows)
        pending = sum(r[1] == "PENDING" for r in rows)
        msg = "%s on Slurm (jobs %s): %d tasks, %d running, %d pending, %d ended" % (
            label, ",".join(jobs), total, running, pending, total - running - pending)
        if msg != last:
            sys.stderr.write(("\r%s\033[K" if tty else "%s\n") % msg)
            sys.stderr.flush()
            last = msg
        if not rows:
            break
        time.sleep(2)
    if tty:
        sys.stderr.write("\n")


def status_of(h5):
    try:
        import h5py
        with h5py.File(h5, "r") as f:
            s = f.attrs.get("status", b"")
            return s.decode() if isinstance(s, bytes) else str(s)
    except Exception:
        return ""


def report(label, tasks, logdir, t0):
    """the tasks without their result: named with their logs; their count"""
    bad = 0
    for kind, wetad, case, out in tasks:
        res = out if kind == "prep" else os.path.join(out, "summary.json")
        res = os.path.join(ROOT, res)
        if os.path.exists(res) and os.path.getmtime(res) >= t0 - 1:
            continue
        bad += 1
        log = os.path.join(ROOT, out + ".log")  # the task's wetad log (cmd_task)
        sys.stderr.write("%s: %s %s did not finish on Slurm; its log: %s (Slurm's: %s/wetad-*.out)\n" % (
            label, "operator for" if kind == "prep" else "case", os.path.basename(out), log, logdir))
        try:
            with open(log) as f:
                tail = f.read()[-600:].strip().splitlines()[-3:]
            for line in tail:
                sys.stderr.write("    %s\n" % line.strip()[-300:])
        except OSError:
            pass
    return bad


def run_tasks(label, stages, logdir):
    """stages: [(name, tasks)], each a list of arrays' worth; submit, wait, report"""
    path, cp = site()
    t0 = time.time()
    jobs, after, all_tasks = [], [], []
    for name, tasks in stages:
        if not tasks:
            continue
        groups = {}
        for t in tasks:  # one array per resource class
            groups.setdefault(resources(cp, case_model(os.path.join(ROOT, t[2]))), []).append(t)
        ids = []
        for i, (opts, ts) in enumerate(sorted(groups.items())):
            ids.append(submit("%s-%s%s" % (label.replace("/", "-"), name, "" if i == 0 else str(i)), ts, opts,
                              after, logdir))
        after = after + ids
        jobs += ids
        all_tasks += tasks
    if not jobs:
        sys.stderr.write("%s: nothing to run on Slurm (every result is up to date)\n" % label)
        return 0
    sys.stderr.write("%s: %d tasks submitted to Slurm (site file %s)\n" % (label, len(all_tasks), path))
    wait(label, jobs, len(all_tasks))
    return report(label, all_tasks, logdir, t0)


def cmd_sweep(sweep):
    out = os.environ.get("SWEEP_OUT", "results")
    target = "%s/%s/summary.json" % (out, sweep)
    tasks = plan(target)
    lead = leaders(sweep)
    preps = [t for t in tasks if t[0] == "prep"]
    runs = [t for t in tasks if t[0] == "run"]
    first = [t for t in runs if not preps and os.path.basename(t[3]) in lead]
    rest = [t for t in runs if t not in first]
    bad = run_tasks(sweep, [("prep", preps), ("lead", first), ("cases", rest)],
                    os.path.join(ROOT, out, sweep, ".slurm"))
    if bad:
        die("%s: %d task(s) failed; rerun the same make command to submit only those" % (sweep, bad))


def cmd_case(case, outdir):
    wetad = os.environ.get("WETAD", "build/wetad")
    bad = run_tasks(os.path.basename(outdir), [("case", [("run", wetad, case, outdir)])],
                    os.path.join(ROOT, os.path.dirname(outdir) or ".", ".slurm"))
    if bad:
        die("%s failed on Slurm; rerun the same make command to resubmit it" % case)


# ---- one task -----------------------------------------------------------

def cmd_task(lst):
    i = int(os.environ.get("SLURM_ARRAY_TASK_ID", "0"))
    with open(lst) as f:
        lines = [l.rstrip("\n").split("\t") for l in f if l.strip()]
    if i >= len(lines):
        die("task %d: %s has %d tasks" % (i, lst, len(lines)))
    kind, wetad, case, out = lines[i]
    sys.stdout.write("wetad task %d (%s %s), job %s, attempt %d, %s\n" % (
        i, kind, case, os.environ.get("SLURM_JOB_ID", "?"), int(os.environ.get("SLURM_RESTART_COUNT", "0")) + 1,
        time.strftime("%F %T")))
    sys.stdout.flush()
    if kind == "prep":
        os.makedirs(os.path.dirname(out), exist_ok=True)
        argv = [wetad, "operator", case, "-o", out + ".d"]
        log = out + ".log"
    else:
        argv = [wetad, "run", case, "-o", out]
        h5 = os.path.join(out, "run.h5")
        if os.path.exists(h5) and status_of(h5) in ("running", "interrupted"):
            argv.append("--resume")  # a killed or stopped attempt's checkpoint
        log = out + ".log"
    with open(log, "a" if "--resume" in argv else "w") as lf:
        # srun: the job step that scancel --signal and the time limit's signal reach.  Inside it
        # wetad starts without the step's SLURM_* / PMI* variables: PETSc's MPI (Open MPI, not built
        # with Slurm's PMI) would take them for a direct launch by srun and abort in MPI_Init.
        clean = 'for v in $(env | sed -n "s/^\\(SLURM[A-Z_0-9]*\\|PMIX*_[A-Z_0-9]*\\)=.*/\\1/p"); do unset $v; done; exec "$@"'
        rc = subprocess.run(["srun", "--ntasks=1", "/bin/sh", "-c", clean, "wetad"] + argv, stdout=lf,
                            stderr=subprocess.STDOUT).returncode
    sys.stdout.write("%s exited %d\n" % (" ".join(argv), rc))
    sys.stdout.flush()
    if rc == EX_INTERRUPTED:  # checkpointed on SIGTERM: again, from there
        job = os.environ.get("SLURM_JOB_ID")
        sys.stdout.write("requeueing job %s to resume from the checkpoint\n" % job)
        sys.stdout.flush()
        subprocess.run(["scontrol", "requeue", job])
        sys.exit(rc)
    if rc == 0 and kind == "prep":
        with open(out, "w"):
            pass
    sys.exit(rc)


def main(argv):
    if len(argv) >= 2 and argv[0] == "sweep":
        cmd_sweep(argv[1])
    elif len(argv) >= 3 and argv[0] == "case":
        cmd_case(argv[1], argv[2])
    elif len(argv) >= 2 and argv[0] == "task":
        cmd_task(argv[1])
    else:
        die("usage: slurm_sweep.py sweep <sweep> | case <case> <dir> | task <list>")


if __name__ == "__main__":
    main(sys.argv[1:])
