#!/usr/bin/python3
"""Output targets (issue 14, classes 1, 7, 8, 9, 12; docs/robustness.md, "Hardening:
outputs"). Every output option: solve -output and -output_xdmf, stability -output,
sweep -sweep_output and -sweep_journal.

1. A target that exists and is not a regular file (FIFO, directory, socket, character
   device when root, symbolic link to a file, to a device or FIFO, dangling) is refused
   before any work (nothing on stdout) in one stderr line naming the option; the target
   is left as it was (a link still a link, its file unchanged); nothing hangs. A target
   made a symlink or a FIFO during the solve is refused at the rename.
7. A full disk (a small tmpfs in the temporary directory, filled to several levels;
   skipped with a message when it cannot be mounted): one line naming the option and
   "No space left on device", no traceback, no HDF5 error stack, no crash, the old
   file byte-identical and no temporary file left.
8. Long paths (a deep directory tree): an HDF5 output longer than 232 characters is
   refused before the work (absolute or relative, the surface file of -output_xdmf
   too); 232 is written; a long journal path (stdio) is written.
9. Aliased outputs, by the files they name: derived names (X.surface.h5 of
   -output_xdmf), "d/./F" and "d/F", a hard link, a symbolic link to the directory:
   refused before any work; distinct outputs run.
12. SIGTERM and SIGINT during a solve's write leave no NAME.tmp-* (an ignored one is
   ignored: the run goes on and writes its file); a later run removes
   the NAME.tmp-<pid> of dead processes and nothing else (a live pid, other names,
   other outputs' temporaries, a directory or link so named).
"""
import glob
import hashlib
import os
import signal
import socket
import stat
import subprocess
import sys
import time

sys.dont_write_bytecode = True
from testlib import Checker, TempDir

EXE = os.path.abspath(sys.argv[1])
CLASSES = sys.argv[2].split(",") if len(sys.argv) > 2 else ["1", "7", "8", "9", "12"]  # a subset, e.g. "1,9"
SOLVE = ["solve", "-n", "20", "-starts", "cone", "-start_phases", "0", "-tao_type", "bnls"]
STABILITY = ["stability", "-n", "20"]
SWEEP = ["sweep", "-n", "20", "-starts", "cone", "-start_phases", "0", "-tao_type", "bnls", "-sweep_param", "k1", "-sweep_range", "0.1,0.2", "-sweep_points", "2", "-sweep_quiet"]
IS_ROOT = os.geteuid() == 0
chk = Checker("output_targets")


def run(argv, cwd=None, timeout=60):
    """(returncode, stdout, stderr); returncode None when it had to be killed (a hang)."""
    print("+ " + " ".join(a if len(a) < 80 else a[:40] + "..." + a[-30:] for a in argv), flush=True)
    p = subprocess.Popen([EXE] + argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=cwd)
    try:
        so, se = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        so, se = p.communicate()
        return None, so.decode("utf-8", "replace"), se.decode("utf-8", "replace")
    return p.returncode, so.decode("utf-8", "replace"), se.decode("utf-8", "replace")


def lines(text):
    return [l for l in text.splitlines() if l.strip()]


def refused(label, res, option, before_work=True, words=()):
    """A refusal: exit status 1, one stderr line 'nemamorph: error: ...' naming the
    option (and words), and, before any work, nothing on stdout."""
    rc, so, se = res
    err = lines(se)
    ok = chk.check(rc == 1, "%s: exit status 1 (got %s%s)" % (label, rc, ", killed after a hang" if rc is None else ""))
    ok &= chk.check(len(err) == 1 and err[0].startswith("nemamorph: error:") and option in err[0], "%s: one stderr line naming %s: %r" % (label, option, se[-400:]))
    for w in words:
        ok &= chk.check(w in se, "%s: the line says %r: %r" % (label, w, se[-300:]))
    if before_work:
        ok &= chk.check(so.strip() == "", "%s: refused before any work (stdout empty): %r" % (label, so[:200]))
    return ok


def temporaries(d):
    return sorted(n for n in os.listdir(d) if ".tmp-" in n)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def snapshot(path):
    """What is at path, without following a link: kind, link target, content digest."""
    st = os.lstat(path)
    if stat.S_ISLNK(st.st_mode):
        return ("link", os.readlink(path))
    if stat.S_ISREG(st.st_mode):
        return ("file", digest(path))
    return (stat.S_IFMT(st.st_mode), st.st_ino, st.st_rdev)


def dead_pid():
    p = subprocess.Popen(["true"])
    p.wait()
    return p.pid


# --- every output option, and how a run writes it -------------------------------------

def argv_for(option, target, d):
    """The command line that writes `target` through `option` (other outputs in d)."""
    if option == "solve -output":
        return SOLVE + ["-output", target]
    if option == "solve -output_xdmf":
        return SOLVE + ["-output_xdmf", target]
    if option == "stability -output":
        return STABILITY + ["-output", target]
    if option == "sweep -sweep_output":
        return SWEEP + ["-sweep_output", target, "-sweep_journal", os.path.join(d, "j.journal")]
    if option == "sweep -sweep_journal":
        return SWEEP + ["-sweep_output", os.path.join(d, "s.h5"), "-sweep_journal", target]
    raise ValueError(option)


OPTIONS = ["solve -output", "solve -output_xdmf", "stability -output", "sweep -sweep_output", "sweep -sweep_journal"]


def class1(top):
    """Targets that are not regular files."""
    for option in OPTIONS:
        flag = option.split()[1]
        with TempDir("nm_targets_") as d:
            real = os.path.join(d, "real.dat")
            with open(real, "w") as f:
                f.write("precious\n")
            targets = {}
            targets["fifo"] = os.path.join(d, "fifo")
            os.mkfifo(targets["fifo"])
            targets["directory"] = os.path.join(d, "dir")
            os.mkdir(targets["directory"])
            targets["socket"] = os.path.join(d, "sock")
            s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            s.bind(targets["socket"])
            targets["symlink to a file"] = os.path.join(d, "link_file")
            os.symlink(real, targets["symlink to a file"])
            targets["symlink to a FIFO"] = os.path.join(d, "link_fifo")
            os.symlink(targets["fifo"], targets["symlink to a FIFO"])
            targets["dangling symlink"] = os.path.join(d, "link_none")
            os.symlink(os.path.join(d, "nothing"), targets["dangling symlink"])
            if IS_ROOT:
                targets["character device"] = os.path.join(d, "null")
                os.mknod(targets["character device"], 0o666 | stat.S_IFCHR, os.makedev(1, 3))  # /dev/null's numbers, in d
                targets["symlink to a character device"] = os.path.join(d, "link_null")
                os.symlink(targets["character device"], targets["symlink to a character device"])
            elif option == OPTIONS[0]:
                print("SKIP: character devices need root (mknod)")
            for kind, target in targets.items():
                before = snapshot(target)
                real_before = digest(real)
                res = run(argv_for(option, target, d), timeout=30)
                label = "%s %s" % (option, kind)
                refused(label, res, flag, words=("symbolic link",) if "symlink" in kind else ("not a regular file",))
                chk.check(snapshot(target) == before, "%s: the target is left as it was" % label)
                chk.check(digest(real) == real_before, "%s: the file behind the link is unchanged" % label)
                chk.check(not os.path.exists(os.path.join(d, "nothing")), "%s: a dangling link is not followed" % label)
                chk.check(not temporaries(d), "%s: no temporary left: %s" % (label, temporaries(d)))
            s.close()


# --- 7: disk full ------------------------------------------------------------------------

def mount_small(d, size):
    mnt = os.path.join(d, "small")
    os.mkdir(mnt)
    p = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%s" % size, "tmpfs", mnt], capture_output=True)
    return mnt if p.returncode == 0 else None


def fill(mnt, free):
    """Leave about `free` bytes on the file system of mnt (the filler file grows)."""
    filler = os.path.join(mnt, "filler")
    st = os.statvfs(mnt)
    have = st.f_bavail * st.f_frsize
    if have > free:
        with open(filler, "ab") as f:
            f.write(b"\0" * (have - free))


def class7(top):
    if not IS_ROOT:
        print("SKIP: disk full: mounting a small tmpfs needs root")
        return
    with TempDir("nm_full_") as d:
        mnt = mount_small(d, "400k")
        if not mnt:
            print("SKIP: disk full: mount -t tmpfs failed here")
            return
        try:
            cases = [
                ("solve -output", ["solve", "-n", "2000", "-starts", "cone", "-start_phases", "0", "-tao_type", "bnls"], "-output", "out.h5", [0, 8000, 40000, 120000]),
                ("solve -output_xdmf", ["solve", "-n", "200", "-starts", "cone", "-start_phases", "0", "-tao_type", "bnls"], "-output_xdmf", "out.xmf", [0, 20000, 100000]),
                ("stability -output", ["stability", "-n", "2000", "-stability_nev", "4"], "-output", "st.h5", [0, 20000, 100000]),
                ("sweep -sweep_output", ["sweep", "-n", "20", "-sweep_param", "k1", "-sweep_range", "0.1,0.5", "-sweep_points", "40", "-sweep_solve", "analytic"], "-sweep_output", "sw.h5", [0, 4000]),
            ]
            for label, argv, flag, name, levels in cases:
                target = os.path.join(mnt, name)
                for free in levels:
                    for n in os.listdir(mnt):
                        os.remove(os.path.join(mnt, n))
                    with open(target, "w") as f:
                        f.write("old file\n")
                    old = digest(target)
                    fill(mnt, free)
                    rc, so, se = run(argv + [flag, target], timeout=120)
                    what = "%s, disk full with %d bytes free" % (label, free)
                    err = lines(se)
                    ours = [l for l in err if l.startswith("nemamorph: error:")]
                    # Open MPI prints its own "mca_fbtl_posix_pwritev: error in (p)write(v)" line; nothing else may appear
                    other = [l for l in err if not l.startswith("nemamorph: error:") and "mca_fbtl_posix_pwritev" not in l]
                    chk.check(rc == 1, "%s: exit status 1, no crash (got %s)" % (what, rc))
                    chk.check(len(ours) == 1 and flag in ours[0] and "No space left on device" in ours[0], "%s: one line naming %s and the full disk: %r" % (what, flag, ours))
                    chk.check(not other, "%s: no traceback, no HDF5 error stack: %r" % (what, "\n".join(other)[:400]))
                    chk.check(digest(target) == old, "%s: the old file is intact" % what)
                    chk.check(not temporaries(mnt), "%s: the temporary file is removed: %s" % (what, temporaries(mnt)))
        finally:
            subprocess.run(["umount", mnt])


# --- 8: long paths -----------------------------------------------------------------------

def deep_dir(base, length):
    """A directory under base whose absolute path is `length` characters long."""
    path = base
    while len(path) < length:
        rest = length - len(path) - 1  # characters after the next "/"
        step = rest if rest <= 50 else min(50, rest - 2)  # never leave a single character
        path = os.path.join(path, "d" * step)
    assert len(path) == length, (len(path), length)
    os.makedirs(path, exist_ok=True)
    return path


def class8(top):
    with TempDir("nm_long_") as d:
        d = os.path.realpath(d)
        for total in (233, 240, 300, 1000):
            target = os.path.join(deep_dir(d, total - 7), "out.h5")
            assert len(target) == total
            for option in ("solve -output", "stability -output", "sweep -sweep_output"):
                res = run(argv_for(option, target, d))
                label = "%s, an absolute path of %d characters" % (option, total)
                refused(label, res, option.split()[1], words=("232",))
                chk.check(not os.path.exists(target) and not temporaries(os.path.dirname(target)), "%s: nothing written" % label)
        # a relative path counts as given
        sub = deep_dir(d, len(d) + 200)
        rel = os.path.relpath(sub, d) + "/" + "r" * 40 + ".h5"
        refused("solve -output, a relative path of %d characters" % len(rel), run(argv_for("solve -output", rel, d), cwd=d), "-output", words=("232",))
        # the surface file of -output_xdmf is 7 characters longer than the .xmf
        xmf = os.path.join(deep_dir(d, 229 - 8), "out.xmf")
        refused("solve -output_xdmf whose surface file has %d characters" % (len(xmf) + 7), run(argv_for("solve -output_xdmf", xmf, d)), "surface file", words=("232",))
        # 232 characters are written (the limit is not too strict), the journal takes long paths
        ok232 = os.path.join(deep_dir(d, 232 - 7), "out.h5")
        rc, so, se = run(argv_for("solve -output", ok232, d))
        chk.check(rc == 0 and os.path.isfile(ok232), "solve -output, 232 characters: written (rc %s): %s" % (rc, se[-300:]))
        journal = os.path.join(deep_dir(d, 600), "sweep.journal")
        rc, so, se = run(SWEEP + ["-sweep_output", os.path.join(d, "short.h5"), "-sweep_journal", journal])
        chk.check(rc == 0 and os.path.isfile(journal), "sweep -sweep_journal of %d characters: written (rc %s): %s" % (len(journal), rc, se[-300:]))


# --- 9: aliases --------------------------------------------------------------------------

def class9(top):
    with TempDir("nm_alias_") as d:
        sub = os.path.join(d, "d")
        os.mkdir(sub)
        os.symlink(sub, os.path.join(d, "dirlink"))
        existing = os.path.join(sub, "existing.h5")
        with open(existing, "w") as f:
            f.write("old\n")
        os.link(existing, os.path.join(sub, "hard.surface.h5"))
        os.link(existing, os.path.join(sub, "hard.journal"))
        cases = [
            ("derived surface name", SOLVE + ["-output_xdmf", "X.xmf", "-output", "X.surface.h5"], "-output_xdmf"),
            ("derived name through d/./", SOLVE + ["-output_xdmf", "d/X.xmf", "-output", "d/./X.surface.h5"], "-output_xdmf"),
            ("derived name through a linked directory", SOLVE + ["-output_xdmf", "dirlink/X.xmf", "-output", "d/X.surface.h5"], "-output_xdmf"),
            ("-output and -output_xdmf one file", SOLVE + ["-output", "d/F", "-output_xdmf", "d/../d/F"], "-output_xdmf"),
            ("surface file a hard link of -output", SOLVE + ["-output", "d/existing.h5", "-output_xdmf", "d/hard.xmf"], "-output_xdmf"),
            ("journal d/./F and output d/F", SWEEP + ["-sweep_journal", "d/./F.h5", "-sweep_output", "d/F.h5"], "-sweep_journal"),
            ("journal ./F and output F", SWEEP + ["-sweep_journal", "./F.h5", "-sweep_output", "F.h5"], "-sweep_journal"),
            ("journal through a linked directory", SWEEP + ["-sweep_journal", "dirlink/F.h5", "-sweep_output", d + "/d/F.h5"], "-sweep_journal"),
            ("journal a hard link of the output", SWEEP + ["-sweep_journal", "d/hard.journal", "-sweep_output", "d/existing.h5"], "-sweep_journal"),
        ]
        for label, argv, flag in cases:
            before = digest(existing)
            res = run(argv, cwd=d)
            refused("aliased outputs, " + label, res, flag, words=("same file",))
            chk.check(digest(existing) == before, "aliased outputs, %s: the existing file is unchanged" % label)
            chk.check(not os.path.exists(os.path.join(sub, "X.surface.h5")) and not os.path.exists(os.path.join(sub, "F.h5")), "aliased outputs, %s: nothing written" % label)
        # distinct outputs still run
        rc, so, se = run(SOLVE + ["-output", "d/a.h5", "-output_xdmf", "d/a.xmf"], cwd=d)
        chk.check(rc == 0 and os.path.isfile(os.path.join(sub, "a.h5")) and os.path.isfile(os.path.join(sub, "a.surface.h5")), "distinct -output and -output_xdmf run (rc %s): %s" % (rc, se[-300:]))
        rc, so, se = run(SWEEP + ["-sweep_journal", "d/j.journal", "-sweep_output", "d/s.h5"], cwd=d)
        chk.check(rc == 0, "a distinct journal runs (rc %s): %s" % (rc, se[-300:]))


# --- 12: signals and stale temporaries ----------------------------------------------------

# -quiet: the solve takes more than a second, and its progress line would come before the one line checked
SLOW = ["solve", "-n", "200000", "-starts", "cone", "-start_phases", "0", "-tao_max_it", "0", "-solve_polish", "false", "-solve_stability", "false", "-quiet"]


def dispositions(ignored):
    """For Popen's preexec_fn: SIGINT and SIGTERM at their default action in the child
    (whatever this test inherited: a shell script's background job starts with SIGINT
    ignored), or ignored when `ignored`, as such a job's child would inherit them."""
    def set_them():
        for s in (signal.SIGINT, signal.SIGTERM):
            signal.signal(s, signal.SIG_IGN if ignored else signal.SIG_DFL)
    return set_them


def writing(out):
    """The temporary files of out that hold data (the check's probe is empty)."""
    return [t for t in glob.glob(out + ".tmp-*") if os.path.exists(t) and os.path.getsize(t) > 0]


def wait_for_write(p, out, timeout=60):
    """Wait until p writes out's temporary file (or ends): its name, or None."""
    t0 = time.time()
    while time.time() - t0 < timeout and p.poll() is None:
        tmps = writing(out)
        if tmps:
            return tmps[0]
        time.sleep(0.001)
    return None


def class12_ignored():
    """A signal ignored from the start stays ignored: the run goes on, writes its file
    whole and leaves no temporary (it used to remove the temporary and fail at the rename)."""
    for sig in (signal.SIGINT, signal.SIGTERM):
        with TempDir("nm_ignored_") as d:
            out = os.path.join(d, "out.h5")
            with open(out, "w") as f:
                f.write("old\n")
            print("+ %s -output %s, %s ignored, sent while it writes" % (" ".join(SLOW), out, sig.name), flush=True)
            p = subprocess.Popen([EXE] + SLOW + ["-output", out], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=dispositions(True))
            sent = wait_for_write(p, out) is not None
            if sent:
                p.send_signal(sig)
            se = p.communicate(timeout=120)[1].decode("utf-8", "replace")
            chk.check(sent, "%s ignored: sent while the temporary file was written" % sig.name)
            chk.check(p.returncode == 0 and not se.strip(), "%s ignored: the run goes on and succeeds (rc %s): %s" % (sig.name, p.returncode, se[-300:]))
            with open(out, "rb") as f:
                chk.check(f.read(4) == b"\x89HDF", "%s ignored: the new file replaces the old one" % sig.name)
            chk.check(not temporaries(d), "%s ignored: no NAME.tmp-* left: %s" % (sig.name, temporaries(d)))


def class12(top):
    class12_ignored()
    for sig in (signal.SIGTERM, signal.SIGINT):
        for attempt in range(3):  # a write can be over before it is caught: try again
            with TempDir("nm_signal_") as d:
                out = os.path.join(d, "out.h5")
                with open(out, "w") as f:
                    f.write("old\n")
                print("+ %s -output %s, %s while it writes" % (" ".join(SLOW), out, sig.name), flush=True)
                p = subprocess.Popen([EXE] + SLOW + ["-output", out], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=dispositions(False))
                tmp, seen = wait_for_write(p, out), False
                if tmp:
                    p.send_signal(signal.SIGSTOP)  # hold it in the write, then make sure it is still there
                    seen = os.path.exists(tmp)
                p.send_signal(sig)
                p.send_signal(signal.SIGCONT)
                se = p.communicate(timeout=60)[1].decode("utf-8", "replace")
                if not seen and attempt < 2:
                    continue
                chk.check(seen, "%s: the signal came while the temporary file was written" % sig.name)
                chk.check(p.returncode == -sig, "%s: the run ends by the signal (got %s): %s" % (sig.name, p.returncode, se[-300:]))
                chk.check(not temporaries(d), "%s during the write: no NAME.tmp-* left: %s" % (sig.name, temporaries(d)))
                with open(out, "rb") as f:
                    chk.check(f.read() == b"old\n", "%s: the old file is intact" % sig.name)
                break
    # stale temporaries of dead processes, for every output
    for option in OPTIONS:
        with TempDir("nm_stale_") as d:
            target = os.path.join(d, "out.xmf" if "xdmf" in option else ("out.journal" if "journal" in option else "out.h5"))
            names = [target]
            if "xdmf" in option:
                names.append(os.path.join(d, "out.surface.h5"))
            dead = dead_pid()
            stale = [n + ".tmp-%d" % dead for n in names]
            keep = [target + ".tmp-%d" % os.getpid(), target + ".tmp-%dx" % dead, target + ".tmp-", os.path.join(d, "other.h5.tmp-%d" % dead), target + ".tmp-%d.bak" % dead]
            for n in stale + keep:
                with open(n, "w") as f:
                    f.write("x")
            # a directory and a link so named, with pids above any pid_max (4194304 at most): not files, kept
            kept_dir, link = target + ".tmp-4194999", target + ".tmp-4194998"
            os.mkdir(kept_dir)
            os.symlink(os.path.join(d, "keep_me"), link)
            rc, so, se = run(argv_for(option, target, d))
            chk.check(rc == 0, "%s with stale temporaries: runs (rc %s): %s" % (option, rc, se[-300:]))
            for n in stale:
                chk.check(not os.path.lexists(n), "%s: the stale %s of a dead process is removed" % (option, os.path.basename(n)))
            for n in keep + [kept_dir, link]:
                chk.check(os.path.lexists(n), "%s: %s is kept (a live pid, another name, not a file)" % (option, os.path.basename(n)))


def class1_rename(top):
    """The check is repeated at the rename: a target replaced by a symlink or a FIFO
    while the solve runs is not replaced."""
    for kind in ("symlink", "fifo"):
        with TempDir("nm_rename_") as d:
            out = os.path.join(d, "out.h5")
            with open(out, "w") as f:
                f.write("old\n")
            print("+ %s -output %s, the target made a %s during the solve" % (" ".join(SLOW), out, kind), flush=True)
            p = subprocess.Popen([EXE] + SLOW + ["-output", out], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            wait_for_write(p, out)  # and hold it there
            p.send_signal(signal.SIGSTOP)
            chk.check(p.poll() is None and glob.glob(out + ".tmp-*"), "target made a %s after the check: caught while writing" % kind)
            os.remove(out)
            if kind == "symlink":
                os.symlink(os.path.join(d, "elsewhere"), out)
            else:
                os.mkfifo(out)
            before = snapshot(out)
            p.send_signal(signal.SIGCONT)
            se = p.communicate(timeout=120)[1].decode("utf-8", "replace")
            err = lines(se)
            chk.check(p.returncode == 1 and len(err) == 1 and "-output" in err[0] and "not a regular file" in err[0], "target made a %s after the check: refused at the rename in one line (rc %s): %r" % (kind, p.returncode, se[-300:]))
            chk.check(snapshot(out) == before and not os.path.lexists(os.path.join(d, "elsewhere")), "target made a %s after the check: not replaced, not followed" % kind)
            chk.check(not temporaries(d), "target made a %s after the check: no temporary left: %s" % (kind, temporaries(d)))


with TempDir("nm_outputs_") as top:
    if "1" in CLASSES:
        class1(top)
        class1_rename(top)
    if "7" in CLASSES:
        class7(top)
    if "8" in CLASSES:
        class8(top)
    if "9" in CLASSES:
        class9(top)
    if "12" in CLASSES:
        class12(top)
chk.finish()
