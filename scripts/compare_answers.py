#!/usr/bin/python3
"""The answers of every options file, normalized, for a before/after comparison.

    compare_answers.py record EXE DIR   run every options/*.opts, write DIR/<name>.<command>.json
    compare_answers.py diff DIR1 DIR2   compare two records; exit 1 on any difference
    compare_answers.py states DIR1 DIR2 the solves' answers and sets of states, side by side:
                                        a Markdown table of every solve whose answer, minima
                                        or saddles differ (energies to 1e-6), for a change of
                                        method where bit-identity is not expected

A single-scene file is run as `solve` and `stability` (JSON summaries); a sweep file as
a coarse `sweep` (-sweep_step 0.25 or 3 x 3 points, -n 40, so that the whole run takes
about a minute), whose HDF5 file is dumped dataset by dataset. What a refactoring may not
change is compared bit for bit (every number printed with 17 digits, every string);
what varies from run to run is dropped: wall and solve times, dates, command lines, and the sweep's
timing datasets, rates. Used for issue 11 ("the answers of all options files are bit-identical
before and after").
"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VOLATILE = ("time", "wall", "date", "load", "per_second", "command_line")


def volatile(key):
    return any(v in key for v in VOLATILE)


def strip(obj):
    if isinstance(obj, dict):
        return {k: strip(v) for k, v in obj.items() if not volatile(k)}
    if isinstance(obj, list):
        return [strip(v) for v in obj]
    return obj


def run(cmd, cwd):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    p = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def is_sweep(path):
    with open(path) as f:
        return any(line.startswith("-sweep_") for line in f)


def coarse_sweep_options(path):
    with open(path) as f:
        text = "".join(line for line in f if not line.lstrip().startswith("#"))
    if "-sweep_space simplex" in text or "-sweep_space triangle" in text:
        return ["-sweep_step", "0.25"]
    if "-sweep_space ratio" in text:
        return ["-sweep_points", "3", "-sweep_points2", "3"]
    if "-sweep_space" not in text:  # the closed-form panels name their space on the command line
        return ["-sweep_space", "simplex", "-sweep_step", "0.25"]
    return ["-sweep_points", "3"]


def dump_h5(path):
    import h5py
    import numpy as np

    out = {}

    def visit(name, obj):
        if volatile(name):
            return
        attrs = {k: (v.tolist() if hasattr(v, "tolist") else v) for k, v in obj.attrs.items() if not volatile(k)}
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in attrs.items()}
        entry = {"attrs": attrs}
        if isinstance(obj, h5py.Dataset):
            data = obj[()]
            if isinstance(data, bytes):
                data = data.decode()
            elif isinstance(data, np.ndarray):
                data = [x.decode() if isinstance(x, bytes) else x for x in data.ravel().tolist()]
            entry["data"] = data
        out[name] = entry

    with h5py.File(path, "r") as f:
        visit("/", f)
        f.visititems(visit)
    return json.loads(json.dumps(out, default=str))


def record(exe, outdir):
    os.makedirs(outdir, exist_ok=True)
    scratch = os.path.join(outdir, "scratch")
    os.makedirs(scratch, exist_ok=True)
    for name in sorted(os.listdir(os.path.join(ROOT, "options"))):
        if not name.endswith(".opts"):
            continue
        opts = os.path.join(ROOT, "options", name)
        base = name[:-5]
        if is_sweep(opts):
            h5 = os.path.join(scratch, base + ".h5")
            for f in (h5, h5 + ".journal"):
                if os.path.exists(f):
                    os.remove(f)
            # a relative output name: the summary and the file then do not depend on DIR
            cmd = [exe, "sweep", "-options_file", opts, "-n", "40", "-sweep_quiet", "-sweep_output", base + ".h5", "-summary_format", "json"] + coarse_sweep_options(opts)
            rc, out, err = run(cmd, scratch)
            result = {"returncode": rc, "summary": strip(json.loads(out)) if rc == 0 else err, "file": dump_h5(h5) if rc == 0 else None}
            write(outdir, base + ".sweep.json", result)
            print(f"{base}: sweep rc {rc}", flush=True)
        else:
            for command in ("solve", "stability"):
                rc, out, err = run([exe, command, "-options_file", opts, "-summary_format", "json"], scratch)
                result = {"returncode": rc, "summary": strip(json.loads(out)) if rc == 0 else err}
                write(outdir, f"{base}.{command}.json", result)
                print(f"{base}: {command} rc {rc}", flush=True)


def write(outdir, name, obj):
    with open(os.path.join(outdir, name), "w") as f:
        # repr of floats round-trips: equal text means bit-identical numbers
        json.dump(obj, f, indent=1, sort_keys=True)
        f.write("\n")


def diff(a, b):
    names = sorted(n for n in set(os.listdir(a)) | set(os.listdir(b)) if n.endswith(".json"))
    bad = 0
    for n in names:
        pa, pb = os.path.join(a, n), os.path.join(b, n)
        if not (os.path.exists(pa) and os.path.exists(pb)):
            print(f"{n}: only in {'first' if os.path.exists(pa) else 'second'}")
            bad += 1
            continue
        with open(pa) as fa, open(pb) as fb:
            same = fa.read() == fb.read()
        print(f"{n}: {'identical' if same else 'DIFFERENT'}")
        bad += not same
    print(f"{len(names) - bad} identical, {bad} different")
    return 1 if bad else 0


def states(a, b):
    def summary(path):
        with open(path) as f:
            return json.load(f)["summary"]

    def listed(d, key):
        return ", ".join("%s %.6f" % (m["state"], m["energy"]) for m in d[key]) or "none"

    print("| options file | answer (first) | answer (second) | iterations | minima (first) | minima (second) | saddles (first) | saddles (second) |")
    print("|---|---|---|---|---|---|---|---|")
    for n in sorted(n for n in os.listdir(a) if n.endswith(".solve.json")):
        if not os.path.exists(os.path.join(b, n)):
            continue
        da, db = summary(os.path.join(a, n)), summary(os.path.join(b, n))
        key = lambda d, k: [(m["state"], round(m["energy"], 6)) for m in d[k]]  # noqa: E731
        same_answer = da["state"] == db["state"] and round(da["energy"], 6) == round(db["energy"], 6) and da["converged"] == db["converged"]
        same_sets = key(da, "minima") == key(db, "minima") and key(da, "saddles") == key(db, "saddles")
        ans = lambda d: "%s %.7f%s%s" % (d["state"], d["energy"], "" if d["converged"] else " NOT CONVERGED", ", gauge-limited" if d.get("gauge_limited") else "")  # noqa: E731
        if same_answer and same_sets:
            print("| %s | %s | same | %d, %d | same | same | same | same |" % (n[: -len(".solve.json")], ans(da), da["iterations"], db["iterations"]))
        else:
            print("| %s | %s | %s | %d, %d | %s | %s | %s | %s |" % (n[: -len(".solve.json")], ans(da), "same" if same_answer else "**" + ans(db) + "**", da["iterations"], db["iterations"],
                                                               listed(da, "minima"), listed(db, "minima"), listed(da, "saddles"), listed(db, "saddles")))
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "record":
        record(os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3]))
    elif len(sys.argv) == 4 and sys.argv[1] == "diff":
        sys.exit(diff(sys.argv[2], sys.argv[3]))
    elif len(sys.argv) == 4 and sys.argv[1] == "states":
        sys.exit(states(sys.argv[2], sys.argv[3]))
    else:
        sys.exit(__doc__)
