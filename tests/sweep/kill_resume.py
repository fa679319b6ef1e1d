"""sweep_kill_resume: a sweep killed with SIGKILL and resumed ends identical to an
uninterrupted one.

Usage: kill_resume.py NM_EXE [MPIEXEC]

The Fig. 2a simplex at step 0.05 (231 points, 21 rows) at n = 60. The reference runs
uninterrupted on one rank. A second run (one rank) is killed with SIGKILL once its
journal holds at least 30 finished points, and a cut line (a crash in mid-write) is
appended to the journal. Then:
- the same command without -sweep_resume refuses to discard the journal;
- -sweep_resume with another scene (-n 61) refuses it as another sweep's;
- -sweep_resume (on 2 ranks when MPIEXEC is given) keeps the finished rows
  (resumed_points > 0), solves the rest, marks the journal complete and writes a file
  whose every dataset equals the reference's bit for bit (timings aside);
- a second -sweep_resume solves nothing and writes the same file again.
"""
import json
import os
import signal
import subprocess
import sys
import time

sys.dont_write_bytecode = True
from sweep_common import FAST, SCENE, Checker, TempDir, compare_sweeps, journal_records, mpi_argv, run, wait_for_records

EXE = sys.argv[1]
MPIEXEC = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] else None
ARGS = SCENE + FAST + ["-sweep_space", "simplex", "-sweep_step", "0.05", "-sweep_quiet", "-summary_format", "json"]
KILL_AFTER = 30  # finished points in the journal


def main():
    chk = Checker("sweep_kill_resume")
    with TempDir("nm_sweep_kill_") as d:
        ref = os.path.join(d, "ref.h5")
        rc, so, se = run([EXE, "sweep"] + ARGS + ["-sweep_output", ref])
        if not chk.check(rc == 0, "reference sweep exits 0 (rc %d): %s" % (rc, se[-2000:])):
            chk.finish()
        npoints = json.loads(so)["points"]
        chk.check(npoints == 231, "231 points at step 0.05 (got %d)" % npoints)

        out = os.path.join(d, "killed.h5")
        journal = out + ".journal"
        argv = [EXE, "sweep"] + ARGS + ["-sweep_output", out]
        print("+ " + " ".join(argv) + "  (to be killed)", flush=True)
        p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        t0 = time.time()
        wait_for_records(journal, KILL_AFTER, p)
        killed = p.poll() is None
        if killed:
            p.send_signal(signal.SIGKILL)
        p.wait()
        n = journal_records(journal)
        print("killed after %.1f s with %d finished points in the journal" % (time.time() - t0, n))
        if not chk.check(killed and p.returncode == -signal.SIGKILL, "the sweep was killed midway by SIGKILL (returncode %r)" % p.returncode):
            chk.finish()
        chk.check(KILL_AFTER <= n < npoints, "the journal holds part of the sweep (%d of %d points)" % (n, npoints))
        chk.check(not os.path.exists(out), "no output file from the killed run")
        with open(journal, "ab") as f:
            f.write(b'{"index":7,"row":0,"pos":7,"values":{"k1":0.3')  # a line cut in mid-write
        size = os.path.getsize(journal)

        rc, so, se = run(argv)
        chk.check(rc != 0 and "-sweep_resume" in se and "nemamorph: error:" in se, "without -sweep_resume the unfinished journal is not discarded: %s" % se.strip()[-300:])
        chk.check(os.path.getsize(journal) == size, "the journal is untouched by the refused run")
        rc, so, se = run(argv + ["-n", "61", "-sweep_resume"])
        chk.check(rc != 0 and "another sweep" in se, "-sweep_resume with another -n is refused: %s" % se.strip()[-300:])

        resume = (mpi_argv(MPIEXEC, 2, EXE) if MPIEXEC else [EXE]) + ["sweep"] + ARGS + ["-sweep_output", out, "-sweep_resume"]
        rc, so, se = run(resume)
        if not chk.check(rc == 0, "the resumed sweep exits 0 (rc %d): %s" % (rc, se[-2000:])):
            chk.finish()
        js = json.loads(so)
        chk.check(js["resumed_points"] > 0 and js["resumed_points"] <= n, "resumed %d points (the journal held %d)" % (js["resumed_points"], n))
        chk.check(js["solved_points"] + js["resumed_points"] == npoints and js["solved_points"] > 0, "the rest solved: %d + %d = %d" % (js["solved_points"], js["resumed_points"], npoints))
        with open(journal, "rb") as f:
            lines = f.read().split(b"\n")
        chk.check(lines[-1] == b"" and lines[-2].startswith(b'{"complete":true'), "the journal ends with the complete mark")
        chk.check(not any(l.startswith(b'{"index":7,"row":0,"pos":7,"values":{"k1":0.3') and not l.endswith(b"}") for l in lines), "the cut line was dropped")
        compare_sweeps(chk, ref, out, "resumed vs uninterrupted")

        os.rename(out, out + ".first")
        rc, so, se = run([EXE, "sweep"] + ARGS + ["-sweep_output", out, "-sweep_resume"])
        if chk.check(rc == 0, "a second resume exits 0 (rc %d): %s" % (rc, se[-500:])):
            js = json.loads(so)
            chk.check(js["solved_points"] == 0 and js["resumed_points"] == npoints, "the second resume solves nothing (%d solved)" % js["solved_points"])
            compare_sweeps(chk, ref, out, "second resume vs uninterrupted")
    chk.finish()


if __name__ == "__main__":
    main()
