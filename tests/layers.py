#!/usr/bin/env python3
"""The layer order of the library (docs/architecture.md, "Layers"): every file under
src/ and include/ belongs to one layer, and each `#include "..."` names a header of
its own layer or of a lower one. Fails, naming the file and line, on an include of a
higher layer, of a header this table does not know, of the umbrella header
nemamorph.h in library code, or of a private header from a public one; and on a
file under src/ or include/ that belongs to no layer.

Usage: layers.py [source root] (default: the repository holding this script).
"""
import os
import re
import sys

# level, layer, source folders, headers (paths under include/, or under src/ for a
# layer's own local headers): the table of docs/architecture.md.
LAYERS = [
    (0, "model", ["src/model", "src/analytic"], ["nemamorph/model.h", "nemamorph/analytic.h", "src/model/jet.h"]),
    (1, "tao", ["src/tao"], ["nemamorph/tao.h"]),
    (2, "sys", ["src/sys"], ["nemamorph/sys.h", "nemamorph/version.h", "nemamorph/private/sysimpl.h", "nemamorph/private/output.h", "nemamorph/private/optionstable.h"]),
    (3, "problem", ["src/problem"], ["nemamorph/problem.h", "nemamorph/private/problemimpl.h", "nemamorph/private/paramsimpl.h"]),
    (4, "stability", ["src/stability"], ["nemamorph/stability.h", "nemamorph/private/stabilityimpl.h"]),
    (5, "solve", ["src/solve"], ["nemamorph/solve.h", "nemamorph/private/solveimpl.h"]),
    (6, "io", ["src/io"], ["nemamorph/io.h", "nemamorph/private/ioimpl.h", "nemamorph/private/io.h"]),
    (7, "sweep", ["src/sweep"], ["nemamorph/sweep.h", "nemamorph/private/sweepimpl.h"]),
    (8, "cli", ["src/cli"], ["src/cli/commands.h"]),
]
UMBRELLA = "nemamorph.h"
UMBRELLA_USERS = {"cli"}  # and tests and user programs, which are not library code

# Known violations waiting for another branch of issue 11, each with its reason.
# Remove an entry when its branch is merged: the test fails on an entry whose file
# no longer has the include, and notes one whose file is gone.
PENDING: dict = {}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def header_key(root, path):
    """The name an include uses for a header file: under include/, or its src/ path."""
    rel = os.path.relpath(path, root)
    return rel[len("include/"):] if rel.startswith("include/") else rel


def build_tables():
    header_layer, folder_layer = {}, {}
    for level, name, folders, headers in LAYERS:
        for f in folders:
            folder_layer[f] = (level, name)
        for h in headers:
            header_layer[h] = (level, name)
    return header_layer, folder_layer


def resolve(include, including_rel):
    """Candidates for the key of an included header: next to the including file, then under include/."""
    local = os.path.normpath(os.path.join(os.path.dirname(including_rel), include))
    return [local, include]


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
    header_layer, folder_layer = build_tables()
    problems, used_pending, nfiles, nincludes = [], set(), 0, 0
    for top in ("src", "include"):
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            for fname in sorted(names):
                if not fname.endswith((".c", ".h")):
                    continue
                path = os.path.join(dirpath, fname)
                rel = os.path.relpath(path, root)
                key = header_key(root, path)
                if key == UMBRELLA:
                    continue  # includes every public header
                if fname.endswith(".h") and key in header_layer:
                    level, layer = header_layer[key]
                elif rel.startswith("src/") and os.path.dirname(rel) in folder_layer and fname.endswith(".c"):
                    level, layer = folder_layer[os.path.dirname(rel)]
                else:
                    problems.append(f"{rel}: belongs to no layer (add it to the table of tests/layers.py and docs/architecture.md)")
                    continue
                nfiles += 1
                public = rel.startswith("include/") and "/private/" not in rel
                with open(path, encoding="utf-8") as fp:
                    for lineno, line in enumerate(fp, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        nincludes += 1
                        inc = m.group(1)
                        where = f"{rel}:{lineno}: #include \"{inc}\""
                        if inc == UMBRELLA:
                            if layer not in UMBRELLA_USERS:
                                problems.append(f"{where}: the umbrella header in library code ({layer}); include the headers of the layers it needs")
                            continue
                        target = next((c for c in resolve(inc, rel) if c in header_layer), None)
                        if target is None:
                            problems.append(f"{where}: unknown header (not in the layer table)")
                            continue
                        tlevel, tlayer = header_layer[target]
                        if public and "/private/" in target:
                            problems.append(f"{where}: a public header includes a private one")
                        if tlevel > level:
                            if (rel, target) in PENDING:
                                used_pending.add((rel, target))
                                continue
                            problems.append(f"{where}: layer {layer} ({level}) includes the higher layer {tlayer} ({tlevel})")
    for entry, reason in PENDING.items():
        if entry in used_pending:
            continue
        message = f"tests/layers.py: PENDING entry {entry} ({reason}) no longer occurs; remove it"
        if os.path.exists(os.path.join(root, entry[0])):
            problems.append(message)
        else:
            print(f"layers: note: {message}")
    for entry in sorted(used_pending):
        print(f"layers: pending: {entry[0]} includes {entry[1]}: {PENDING[entry]}")
    for p in problems:
        print(f"layers: error: {p}")
    print(f"layers: {nfiles} files, {nincludes} includes, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
