"""sweep_journal_hardening: the sweep journal cannot be raced or damaged unnoticed
(docs/robustness.md "Hardening: the sweep journal", classes 5, 6 and 11 of issue 14).

Usage: journal_hardening.py NM_EXE

Format (checked independently of the program): every line is a JSON object ending in
,"check":"<16 hex>"}, the FNV-1a 64 hash of the line's bytes before ,"check": ; the
header names the format nemamorph-sweep-2; a writer line names the pid and host of
each run that opened the journal; the end mark comes last.

Class 5 (races):
- two sweeps of the same output started together: exactly one runs; the other exits
  non-zero at once with one line naming the holder (the winner's pid and this host);
  the winner's journal is intact (one writer line, complete) and resumes fine;
- while a sweep runs, a -sweep_resume, a plain rerun and a -sweep_overwrite of the same
  output are each refused naming the running process, and leave its journal growing;
  it finishes, its journal is intact and a resume solves nothing.
Class 6 (damage): an unfinished journal (two rows and a torn last line) damaged in
eight ways -- CRLF line endings, a header digit, a header cut short, a NUL byte in a
record, a flag edited, a digit edited, a key renamed, a checksum removed -- and a
complete journal with an edited digit: each refused with and without -sweep_resume,
with the damaged line's number, the journal byte for byte untouched, no output
written; -sweep_overwrite replaces one. A journal of the older format
nemamorph-sweep-1 is refused by name. The undamaged journal with its torn last line
still resumes (the torn line dropped) to a file identical to an uninterrupted run's.
Class 11: every refusal is one line "nemamorph: error: Option -sweep_journal: ..." or
"Option -sweep_resume: ...", no PETSc traceback.
"""
import json
import os
import re
import socket
import subprocess
import sys

sys.dont_write_bytecode = True
from sweep_common import SCENE, Checker, TempDir, compare_sweeps, run, wait_for_records

EXE = sys.argv[1]
BASE = SCENE + ["-n", "40", "-starts", "cone,flat", "-start_phases", "0,1.5", "-tao_type", "bnls", "-sweep_space", "simplex", "-sweep_quiet", "-summary_format", "json"]
SMALL = BASE + ["-sweep_step", "0.25"]  # 15 points in 5 rows of 5, 4, 3, 2, 1
MEDIUM = BASE + ["-sweep_step", "0.1"]  # 66 points, about a second
LONG = BASE + ["-sweep_step", "0.05"]  # 231 points, several seconds
SEAL = re.compile(rb'^(.*),"check":"([0-9a-f]{16})"\}$')


def fnv1a64(data):
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def journal_lines(path):
    with open(path, "rb") as f:
        return f.read().split(b"\n")[:-1]


def sealed(line):
    """The line carries its checksum and the checksum matches (computed here)."""
    m = SEAL.match(line)
    return bool(m) and int(m.group(2), 16) == fnv1a64(m.group(1))


def check_intact(chk, path, npoints, writers, tag):
    """Every line sealed and JSON; header of format 2; `writers` writer lines; the
    records name each point at least once; the end mark last."""
    lines = journal_lines(path)
    bad = [i + 1 for i, l in enumerate(lines) if not sealed(l)]
    chk.check(lines and not bad, "%s: every line of the journal carries a matching checksum (lines without: %s)" % (tag, bad[:5]))
    try:
        objs = [json.loads(l) for l in lines]
    except ValueError as e:
        chk.check(False, "%s: every line is JSON (%s)" % (tag, e))
        return []
    chk.check(objs and objs[0].get("journal") == "nemamorph-sweep-2", "%s: the header names the format nemamorph-sweep-2" % tag)
    w = [o["writer"] for o in objs if "writer" in o]
    chk.check(len(w) == writers, "%s: %d writer line(s) (got %d: %s)" % (tag, writers, len(w), w))
    idx = {o["index"] for o in objs if "index" in o}
    chk.check(idx == set(range(npoints)), "%s: records of all %d points (got %d)" % (tag, npoints, len(idx)))
    chk.check(objs and objs[-1].get("complete") is True and objs[-1].get("points") == npoints, "%s: the end mark comes last" % tag)
    return w


def one_line(chk, se, option, tag, lineno=None, text=None):
    """A refusal: one line "nemamorph: error: Option <option>: ...", naming the line."""
    lines = se.strip().splitlines()
    ok = len(lines) == 1 and lines[0].startswith("nemamorph: error: Option %s: " % option) and "PETSC ERROR" not in se
    if lineno is not None:
        ok = ok and ("line %d of the journal" % lineno) in se
    if text is not None:
        ok = ok and text in se
    return chk.check(ok, "%s: refused in one line naming %s%s%s: %s" % (tag, option, "" if lineno is None else " and line %d" % lineno, "" if text is None else " and \"%s\"" % text, se.strip()[-400:]))


def record_lines(lines):
    return [i for i, l in enumerate(lines) if l.startswith(b'{"index":')]


def strip_seal(line):
    m = SEAL.match(line)
    return m.group(1) + b"}" if m else line


# ---- class 6: the damages, each a function of the journal's lines -> (lines, 1-based line) ----

def d_crlf(lines):
    return [l + b"\r" for l in lines], 1


def d_header_digit(lines):
    out = list(lines)
    out[0] = out[0].replace(b'"points":15', b'"points":16', 1)
    return (out, 1) if out[0] != lines[0] else (None, 1)


def d_header_cut(lines):
    out = list(lines)
    out[0] = out[0][:-25]
    return out, 1


def d_nul(lines):
    out, i = list(lines), record_lines(lines)[1]
    out[i] = out[i][:40] + b"\0" + out[i][41:]
    return out, i + 1


def d_flag(lines):
    out = list(lines)
    for i in record_lines(lines)[2:]:
        if b'"stable":true' in out[i]:
            out[i] = out[i].replace(b'"stable":true', b'"stable":false', 1)
            return out, i + 1
    return None, 0


def d_digit(lines):
    out, i = list(lines), record_lines(lines)[3]
    k = out[i].index(b'"energy":') + 12
    d = out[i][k:k + 1]
    if not d.isdigit():
        return None, 0
    out[i] = out[i][:k] + str((int(d) + 1) % 10).encode() + out[i][k + 1:]
    return out, i + 1


def d_key(lines):
    out, i = list(lines), record_lines(lines)[1]
    out[i] = out[i].replace(b'"apex_height"', b'"apex_heigth"', 1)
    return out, i + 1


def d_check_removed(lines):
    out, i = list(lines), record_lines(lines)[4]
    out[i] = strip_seal(out[i])
    return (out, i + 1) if out[i] != lines[i] else (None, 0)


DAMAGES = [("CRLF line endings", d_crlf), ("a header digit edited", d_header_digit), ("the header cut short", d_header_cut), ("a NUL byte in a record", d_nul),
           ("a flag edited", d_flag), ("a digit edited", d_digit), ("a key renamed", d_key), ("a checksum removed", d_check_removed)]


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def write_bytes(path, data):
    with open(path, "wb") as f:
        f.write(data)


def refused_untouched(chk, argv, journal, out, data, option, lineno, tag, text=None):
    """argv is refused in one line naming option (and the line), the journal keeps its
    bytes, no output is written."""
    write_bytes(journal, data)
    if os.path.exists(out):
        os.remove(out)
    rc, so, se = run(argv)
    chk.check(rc != 0, "%s: exits non-zero (rc %d)" % (tag, rc))
    one_line(chk, se, option, tag, lineno, text)
    chk.check(read_bytes(journal) == data, "%s: the journal is byte for byte untouched" % tag)
    chk.check(not os.path.exists(out), "%s: no output written" % tag)


def class6(chk, d):
    ref = os.path.join(d, "ref.h5")
    rc, so, se = run([EXE, "sweep"] + SMALL + ["-sweep_output", ref])
    if not chk.check(rc == 0, "reference sweep exits 0 (rc %d): %s" % (rc, se[-500:])):
        return
    npoints = json.loads(so)["points"]
    chk.check(npoints == 15, "15 points at step 0.25 (got %d)" % npoints)
    full = journal_lines(ref + ".journal")
    check_intact(chk, ref + ".journal", npoints, 1, "fresh journal")
    # unfinished: the header, the writer line, the records of rows 0 and 1 (9 points), a torn line
    recs = record_lines(full)
    if not chk.check(len(recs) == npoints, "the reference journal has %d record lines (got %d)" % (npoints, len(recs))):
        return
    unfinished = full[:recs[8] + 1]
    torn = full[recs[9]][:60]

    out = os.path.join(d, "run.h5")
    journal = out + ".journal"
    plain = [EXE, "sweep"] + SMALL + ["-sweep_output", out]
    resume = plain + ["-sweep_resume"]
    for name, damage in DAMAGES:
        lines, lineno = damage(unfinished)
        if not chk.check(lines is not None, "%s: the damage can be made in this journal" % name):
            continue
        data = b"".join(l + b"\n" for l in lines) + torn
        refused_untouched(chk, plain, journal, out, data, "-sweep_journal", lineno, name + ", without -sweep_resume")
        refused_untouched(chk, resume, journal, out, data, "-sweep_resume", lineno, name + ", -sweep_resume")

    # a complete journal, damaged: not replaced without -sweep_overwrite either
    lines, lineno = d_digit(full)
    data = b"".join(l + b"\n" for l in lines)
    refused_untouched(chk, plain, journal, out, data, "-sweep_journal", lineno, "complete journal with a digit edited, without -sweep_resume")
    # -sweep_overwrite replaces a damaged journal
    write_bytes(journal, data)
    rc, so, se = run(plain + ["-sweep_overwrite"])
    if chk.check(rc == 0, "-sweep_overwrite replaces the damaged journal (rc %d): %s" % (rc, se[-300:])):
        check_intact(chk, journal, npoints, 1, "overwritten journal")

    # the older format, nemamorph-sweep-1 (no checksums, no writer lines): refused by name
    old = [strip_seal(l).replace(b'"journal":"nemamorph-sweep-2"', b'"journal":"nemamorph-sweep-1"', 1) for l in unfinished if not l.startswith(b'{"writer":')]
    data = b"".join(l + b"\n" for l in old)
    refused_untouched(chk, plain, journal, out, data, "-sweep_journal", None, "a journal of format nemamorph-sweep-1, without -sweep_resume", "nemamorph-sweep-1")
    refused_untouched(chk, resume, journal, out, data, "-sweep_resume", None, "a journal of format nemamorph-sweep-1, -sweep_resume", "nemamorph-sweep-1")

    # the undamaged unfinished journal with its torn last line resumes as before
    write_bytes(journal, b"".join(l + b"\n" for l in unfinished) + torn)
    rc, so, se = run(resume)
    if chk.check(rc == 0, "the unfinished journal with a torn last line resumes (rc %d): %s" % (rc, se[-500:])):
        js = json.loads(so)
        chk.check(js["resumed_points"] == 9 and js["solved_points"] == 6, "resumed the 9 points of rows 0 and 1, solved 6 (got %d, %d)" % (js["resumed_points"], js["solved_points"]))
        check_intact(chk, journal, npoints, 2, "resumed journal")
        chk.check(torn not in journal_lines(journal), "the torn line was dropped")
        compare_sweeps(chk, ref, out, "resumed vs uninterrupted")


def class5(chk, d):
    host = socket.gethostname()
    # two sweeps of the same output started together
    out = os.path.join(d, "twin.h5")
    argv = [EXE, "sweep"] + MEDIUM + ["-sweep_output", out]
    print("+ 2 x " + " ".join(argv), flush=True)
    ps = [subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE) for _ in range(2)]
    res = [p.communicate(timeout=120) for p in ps]
    rcs = [p.returncode for p in ps]
    won = [i for i in range(2) if rcs[i] == 0]
    if chk.check(len(won) == 1, "two sweeps started together: exactly one runs to the end (return codes %s)" % rcs):
        w, l = won[0], 1 - won[0]
        se = res[l][1].decode("utf-8", "replace")
        chk.check(rcs[l] != 0, "the other exits non-zero (rc %d)" % rcs[l])
        one_line(chk, se, "-sweep_journal", "the second writer", None, "in use by another sweep (process %d on host %s)" % (ps[w].pid, host))
        npoints = json.loads(res[w][0])["points"]
        writers = check_intact(chk, out + ".journal", npoints, 1, "the winner's journal")
        chk.check(writers and writers[0] == {"pid": ps[w].pid, "host": host}, "its writer line names the winner (%s; pid %d)" % (writers, ps[w].pid))
        rc, so, se = run(argv + ["-sweep_resume"])
        chk.check(rc == 0 and json.loads(so)["solved_points"] == 0, "the winner's journal resumes: nothing to solve (rc %d): %s" % (rc, se[-300:]))

    # a resume, a rerun and an overwrite while a sweep still runs
    out = os.path.join(d, "long.h5")
    journal = out + ".journal"
    argv = [EXE, "sweep"] + LONG + ["-sweep_output", out]
    print("+ " + " ".join(argv) + "  (in the background)", flush=True)
    first = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    wait_for_records(journal, 10, first)
    head = read_bytes(journal)
    for extra, option, text in [(["-sweep_resume"], "-sweep_resume", "still being written by another sweep"), ([], "-sweep_journal", "in use by another sweep"),
                                (["-sweep_overwrite"], "-sweep_journal", "in use by another sweep")]:
        tag = "while the first sweep runs, %s" % (" ".join(extra) or "a rerun")
        rc, so, se = run(argv + extra)
        running = first.poll() is None
        chk.check(running, "%s: the first sweep was still running" % tag)
        chk.check(rc != 0, "%s: exits non-zero (rc %d)" % (tag, rc))
        one_line(chk, se, option, tag, None, "%s (process %d on host %s)" % (text, first.pid, host))
        now = read_bytes(journal)
        chk.check(now.startswith(head), "%s: the running sweep's journal is not cut (%d bytes before, %d now)" % (tag, len(head), len(now)))
        head = now
    so, se = first.communicate(timeout=120)
    if chk.check(first.returncode == 0, "the first sweep finishes (rc %d): %s" % (first.returncode, se[-300:].decode("utf-8", "replace"))):
        npoints = json.loads(so)["points"]
        writers = check_intact(chk, journal, npoints, 1, "the first sweep's journal")
        chk.check(writers and writers[0]["pid"] == first.pid, "its only writer line is the first sweep's (%s)" % writers)
        rc, so, se = run(argv + ["-sweep_resume"])
        chk.check(rc == 0 and json.loads(so)["solved_points"] == 0, "it resumes: nothing to solve (rc %d): %s" % (rc, se[-300:]))


def main():
    chk = Checker("sweep_journal_hardening")
    with TempDir("nm_sweep_journal_") as d:
        class6(chk, d)
        class5(chk, d)
    chk.finish()


if __name__ == "__main__":
    main()
