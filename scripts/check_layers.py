#!/usr/bin/env python3
"""check_layers.py -- no lower layer of csrc/ includes a higher one.

The layers, lowest first (csrc/README.md): analytic, base, tools, solid,
film, models, app.  A file may include its own layer and the ones below;
a model's folder (csrc/models/<model>/) may include models/model.h, the
shared models/common/ and itself, never another model's folder.  Also
checks that every folder has its opening comment (README.md) and that no
C file is longer than 700 lines nor any function longer than 120 unless
it says, in a comment on the line that opens it, "one mathematical
object".  Prints what is wrong; exit 1 if anything is.

    /usr/bin/python3 scripts/check_layers.py      (run by make test)
"""
import os
import re
import sys

RANK = {"analytic": 0, "base": 1, "tools": 2, "solid": 3, "film": 4, "models": 5, "app": 6}
MAX_FILE, MAX_FUNC = 700, 120
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "csrc")
bad = []


def layer_of(rel):
    return rel.split("/")[0]


def model_of(rel):
    p = rel.split("/")
    return p[1] if p[0] == "models" and len(p) > 2 else None


def long_functions(path, text):
    """top-level function definitions: a signature opening in column 0
    (possibly over several lines) whose line ends with '{', its body closed
    by '}' in column 0"""
    lines = text.split("\n")
    out, i = [], 0
    while i < len(lines):
        l = lines[i]
        if re.match(r"^[A-Za-z_][\w\s\*]*\b\w+\(", l) and not l.startswith(("typedef", "#")):
            k = i
            while k < len(lines) and not lines[k].rstrip().endswith(("{", ";")) and k < i + 6:
                k += 1
            if k < len(lines) and lines[k].rstrip().endswith("{") and "=" not in lines[i].split("(")[0]:
                e = k + 1
                while e < len(lines) and not lines[e].startswith("}"):
                    e += 1
                n = e - i + 1
                note = " ".join(lines[max(0, i - 3):k + 1])
                if n > MAX_FUNC and "one mathematical object" not in note:
                    out.append("%s:%d: function of %d lines (> %d): %s" % (path, i + 1, n, MAX_FUNC, l.strip()))
                i = e
        i += 1
    return out


for dirpath, dirs, files in os.walk(root):
    rel_dir = os.path.relpath(dirpath, root)
    if rel_dir != "." and "README.md" not in files:
        bad.append("csrc/%s: no README.md (what lives here, what it may include)" % rel_dir)
    for f in files:
        if not f.endswith((".c", ".h")):
            continue
        rel = os.path.relpath(os.path.join(dirpath, f), root)
        text = open(os.path.join(dirpath, f)).read()
        me = layer_of(rel)
        if me not in RANK:
            bad.append("csrc/%s: not in a layer folder" % rel)
            continue
        for m in re.finditer(r'^#include "([^"]+)"', text, re.M):
            inc = m.group(1)
            if "/" not in inc:
                bad.append("csrc/%s: #include \"%s\" names no layer folder" % (rel, inc))
                continue
            it = layer_of(inc)
            if it not in RANK:
                bad.append("csrc/%s: #include \"%s\": unknown layer" % (rel, inc))
            elif RANK[it] > RANK[me]:
                bad.append("csrc/%s (%s) includes the higher layer %s: \"%s\"" % (rel, me, it, inc))
            elif me == "models" and it == "models":
                mine, theirs = model_of(rel), model_of(inc)
                if theirs and theirs != "common" and mine != theirs:
                    bad.append("csrc/%s includes another model's \"%s\"" % (rel, inc))
        n = text.count("\n")
        if n > MAX_FILE and "one mathematical object" not in text[:2000]:
            bad.append("csrc/%s: %d lines (> %d)" % (rel, n, MAX_FILE))
        if f.endswith(".c"):
            bad.extend("csrc/" + s for s in long_functions(rel, text))

for b in bad:
    print(b)
print("check_layers: %d problem(s)" % len(bad))
sys.exit(1 if bad else 0)
