#!/usr/bin/python3
"""Mutation testing of nemamorph: apply one realistic one-line bug at a time to a scratch
copy of the source tree, rebuild incrementally, and run the default ctest suite (fastest
tests first) until the first failure. docs/validation.md, "Mutation testing".

Usage (from the repository root, or with --source):

    /usr/bin/python3 scripts/mutation.py                 # every mutant of scripts/mutants.txt
    /usr/bin/python3 scripts/mutation.py --only M01,M17  # some of them
    /usr/bin/python3 scripts/mutation.py --list          # the list, and whether each applies

A mutant is identified by a file, an exact snippet of its original text (which must occur
exactly once in the file) and the replacement of that snippet, never by a line number: a
mutant whose code moved or changed is reported "NOT FOUND" (re-target it in
scripts/mutants.txt), one whose snippet occurs several times "AMBIGUOUS".

Per mutant one line:  KILLED by <test> | SURVIVED | NOT FOUND | AMBIGUOUS | BUILD FAILED
(a mutant that does not compile is not a kill and does not count in the score). The
last line is `mutation score: K of N killed` over the mutants that built and ran.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_LIST = os.path.join(HERE, "mutants.txt")

FIELDS = ["id", "file", "original", "replacement", "layer", "breaks"]


TARGET = ["file", "original", "replacement"]


def parse_mutants(path):
    """scripts/mutants.txt: blocks of `key: value` lines separated by blank lines, keys
    id, file, original, replacement, layer, breaks. Values are taken verbatim after
    `key: ` (so leading spaces of a snippet are kept after the one separating space);
    `\\n` in original/replacement stands for a newline. Lines starting with # are
    comments. A block may repeat the triple file, original, replacement: alternative
    places of the same bug (e.g. before and after a restructure); the first whose
    snippet occurs exactly once is mutated."""
    mutants, cur = [], {}

    def flush():
        if cur:
            missing = [k for k in FIELDS if k not in cur]
            if missing:
                sys.exit("%s: mutant %s lacks %s" % (path, cur.get("id", "?"), ", ".join(missing)))
            if len({len(cur[k]) for k in TARGET}) != 1:
                sys.exit("%s: mutant %s: each file needs one original and one replacement" % (path, cur["id"]))
            m = {k: cur[k] for k in FIELDS if k not in TARGET}
            m["targets"] = [dict(zip(TARGET, t)) for t in zip(*(cur[k] for k in TARGET))]
            mutants.append(m)
            cur.clear()

    with open(path, encoding="utf-8") as fp:
        for lineno, line in enumerate(fp, 1):
            line = line.rstrip("\n")
            if line.startswith("#"):
                continue
            if not line.strip():
                flush()
                continue
            m = re.match(r"([a-z]+): ?(.*)$", line)
            if not m or m.group(1) not in FIELDS:
                sys.exit("%s:%d: expected `key: value` with key one of %s" % (path, lineno, ", ".join(FIELDS)))
            key, value = m.group(1), m.group(2)
            if key in TARGET:
                cur.setdefault(key, []).append(value.replace("\\n", "\n"))
            elif key in cur:
                sys.exit("%s:%d: %s given twice" % (path, lineno, key))
            else:
                cur[key] = value
    flush()
    ids = [m["id"] for m in mutants]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        sys.exit("%s: duplicate ids %s" % (path, ", ".join(dup)))
    for m in mutants:
        if any(t["original"] == t["replacement"] for t in m["targets"]):
            sys.exit("%s: mutant %s changes nothing" % (path, m["id"]))
    return mutants


def locate(tree, m):
    """(status, why, target): status 'ok' for the first target whose snippet occurs once
    in its file, else 'NOT FOUND' (file missing or snippet absent everywhere) or
    'AMBIGUOUS' (some snippet occurs several times, none once)."""
    why, status = [], "NOT FOUND"
    for t in m["targets"]:
        path = os.path.join(tree, t["file"])
        if not os.path.isfile(path):
            why.append("file %s does not exist" % t["file"])
            continue
        with open(path, encoding="utf-8") as fp:
            count = fp.read().count(t["original"])
        if count == 1:
            return "ok", "", t
        if count == 0:
            why.append("original text not found in %s" % t["file"])
        else:
            status = "AMBIGUOUS"
            why.append("original text occurs %d times in %s" % (count, t["file"]))
    return status, "; ".join(why), None


def sh(argv, cwd=None, log=None, timeout=None):
    with open(log, "a") if log else open(os.devnull, "w") as out:
        return subprocess.run(argv, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, timeout=timeout).returncode


def copy_tree(source, scratch):
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=source,
                           check=True, capture_output=True).stdout.decode().split("\0")
    src = os.path.join(scratch, "src-tree")
    for f in filter(None, files):
        if not os.path.exists(os.path.join(source, f)):
            continue  # deleted in the work tree
        dst = os.path.join(src, f)
        with open(os.path.join(source, f), "rb") as fp:
            data = fp.read()
        if os.path.exists(dst):
            with open(dst, "rb") as fp:
                if fp.read() == data:
                    continue  # unchanged: keep its time stamp, the build stays incremental
        # new or different (e.g. a mutant left by an interrupted run of a kept scratch):
        # written now, so it is newer than any object built from another content
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        with open(dst, "wb") as fp:
            fp.write(data)
        shutil.copymode(os.path.join(source, f), dst)
    return src


def list_tests(build):
    out = subprocess.run(["ctest", "--test-dir", build, "-N"], check=True, capture_output=True, text=True).stdout
    return [m.group(1) for m in re.finditer(r"Test +#\d+: (\S+)", out)]


def run_tests(build, order, jobs, log):
    """Run the tests in `order`, up to `jobs` at once; stop at the first failure.
    Returns (name of the failing test or None, {name: seconds})."""
    times, running, queue = {}, {}, list(order)
    failed = None
    try:
        failed = _run_queue(build, queue, jobs, log, times, running)
    finally:  # interrupted: no test left running
        for q in running:
            try:
                os.killpg(q.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
    return failed, times


def _run_queue(build, queue, jobs, log, times, running):
    """Each test through `ctest -R ^name$`, so that its TIMEOUT applies."""
    failed = None
    while (queue and failed is None) or running:
        while queue and failed is None and len(running) < jobs:
            name = queue.pop(0)
            tlog = log + "." + name
            fp = open(tlog, "w")
            p = subprocess.Popen(["ctest", "--test-dir", build, "-R", "^%s$" % re.escape(name), "--output-on-failure"],
                                 stdout=fp, stderr=subprocess.STDOUT, start_new_session=True)
            running[p] = (name, time.time(), fp, tlog)
        time.sleep(0.05)
        for p in list(running):
            if p.poll() is None:
                continue
            name, t0, fp, tlog = running.pop(p)
            fp.close()
            times[name] = time.time() - t0
            with open(tlog) as src, open(log, "a") as dst:
                dst.write(src.read())
            os.remove(tlog)
            if p.returncode != 0 and failed is None:
                failed = name
                for q in running:  # the mutant is killed: stop the others
                    try:
                        os.killpg(q.pid, signal.SIGTERM)
                    except ProcessLookupError:
                        pass
    return failed


def build(tree_build, jobs, log):
    return sh(["cmake", "--build", tree_build, "-j%d" % jobs], log=log) == 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--source", default=os.path.dirname(HERE), help="repository to copy (default: this script's)")
    ap.add_argument("--mutants", default=DEFAULT_LIST, help="mutant list (default scripts/mutants.txt)")
    ap.add_argument("--only", help="comma-separated mutant ids")
    ap.add_argument("--list", action="store_true", help="list the mutants and whether each applies; run nothing")
    ap.add_argument("--jobs", type=int, default=1, help="build jobs and tests run at once (default 1)")
    ap.add_argument("--keep", action="store_true", help="keep the scratch directory (its path is printed)")
    ap.add_argument("--scratch", help="scratch directory to use (default: a new one under $TMPDIR)")
    ap.add_argument("--skip-baseline", action="store_true",
                    help="do not run the unmutated suite first (tests then run in ctest's order)")
    args = ap.parse_args()

    mutants = parse_mutants(args.mutants)
    if args.only:
        want = args.only.split(",")
        unknown = [i for i in want if i not in {m["id"] for m in mutants}]
        if unknown:
            sys.exit("--only: unknown mutant ids %s" % ", ".join(unknown))
        mutants = [m for m in mutants if m["id"] in want]

    if args.list:
        for m in mutants:
            status, why, t = locate(args.source, m)
            print("%-5s %-28s %-10s %s%s" % (m["id"], (t or m["targets"][0])["file"], m["layer"], m["breaks"],
                                             "" if status == "ok" else "   [%s: %s]" % (status, why)))
        print("%d mutants" % len(mutants))
        return 0

    scratch = args.scratch or tempfile.mkdtemp(prefix="nm-mutation-")
    os.makedirs(scratch, exist_ok=True)
    log = os.path.join(scratch, "mutation.log")
    print("scratch %s (log %s)" % (scratch, log), flush=True)
    tree = copy_tree(args.source, scratch)
    # files mutated since the kept build last matched the tree (an interrupted run):
    # touched, so that the build recompiles them
    touched = os.path.join(scratch, "mutated-files.txt")
    if os.path.exists(touched):
        with open(touched) as fp:
            for f in filter(None, fp.read().split("\n")):
                if os.path.exists(os.path.join(tree, f)):
                    os.utime(os.path.join(tree, f))
    bdir = os.path.join(scratch, "build")
    t0 = time.time()
    if sh(["cmake", "-S", tree, "-B", bdir, "-DCMAKE_BUILD_TYPE=Release"], log=log) or not build(bdir, args.jobs, log):
        sys.exit("the unmutated tree does not configure or build (see %s)" % log)
    print("configured and built in %.0f s" % (time.time() - t0), flush=True)
    tests = list_tests(bdir)
    order = tests
    times_file = os.path.join(scratch, "times.txt")
    if args.skip_baseline and os.path.exists(times_file):  # a kept scratch's baseline
        with open(times_file) as fp:
            times = {k: float(v) for k, v in (l.split() for l in fp)}
        order = sorted(tests, key=lambda t: times.get(t, 1e9))
    elif not args.skip_baseline:
        t0 = time.time()
        failed, times = run_tests(bdir, tests, args.jobs, log)
        if failed:
            sys.exit("the unmutated suite fails (%s): fix that first (see %s)" % (failed, log))
        order = sorted(tests, key=lambda t: times[t])
        with open(times_file, "w") as fp:
            fp.writelines("%s %.2f\n" % kv for kv in times.items())
        print("baseline: %d tests pass in %.0f s; order: %s" % (len(tests), time.time() - t0, " ".join(order)), flush=True)

    # SIGTERM/SIGHUP restore the mutated file too (the finally below), like Ctrl-C
    def stop(signum, frame):
        raise KeyboardInterrupt("signal %d" % signum)
    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGHUP, stop)

    killed = ran = 0
    summary = []
    for m in mutants:
        status, why, target = locate(tree, m)
        t0 = time.time()
        if status != "ok":
            line = "%s %s (%s)" % (status, why, m["breaks"])
        else:
            path = os.path.join(tree, target["file"])
            with open(path, encoding="utf-8") as fp:
                original = fp.read()
            with open(touched, "a") as fp:
                fp.write(target["file"] + "\n")
            try:
                with open(path, "w", encoding="utf-8") as fp:
                    fp.write(original.replace(target["original"], target["replacement"], 1))
                with open(log, "a") as fp:
                    fp.write("\n==== mutant %s: %s\n" % (m["id"], m["breaks"]))
                if not build(bdir, args.jobs, log):
                    line = "BUILD FAILED (not a kill; not counted)"
                else:
                    failed, _ = run_tests(bdir, order, args.jobs, log)
                    ran += 1
                    if failed:
                        killed += 1
                        line = "KILLED by %s" % failed
                    else:
                        line = "SURVIVED"
            finally:
                with open(path, "w", encoding="utf-8") as fp:
                    fp.write(original)
                os.utime(path)  # newer than the mutated object: the next build recompiles it
        msg = "%-5s %-44s %s  [%s, %.0f s]" % (m["id"], line, (target or m["targets"][0])["file"], m["layer"], time.time() - t0)
        summary.append(msg)
        print(msg, flush=True)
    if build(bdir, args.jobs, log):  # the kept build is the unmutated tree again
        if os.path.exists(touched):
            os.remove(touched)
    else:
        print("warning: the restored tree does not build (see %s)" % log)
    if not args.keep and not args.scratch:
        shutil.rmtree(scratch, ignore_errors=True)
    elif args.keep:
        print("kept %s" % scratch)
    print("mutation score: %d of %d killed" % (killed, ran))
    return 0


if __name__ == "__main__":
    sys.exit(main())
