"""Helpers shared by the plots_* tests (run with NM_PYTHON, /usr/bin/python3).

Every test prints what it checked and exits non-zero when a check failed.
"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPTS = os.path.join(ROOT, "scripts")
PLOT = os.path.join(SCRIPTS, "plot_surface.py")
OPTIONS = os.path.join(ROOT, "options")
RUN_TIMEOUT = 90  # s, one command; ctest's TIMEOUT (120 s) bounds the whole test

# A small solved state: Fig. 3c (pointy aster), Newton from one cone start.
SMALL_SOLVE = ["-options_file", os.path.join(OPTIONS, "fig3c.opts"), "-n", "60", "-starts", "cone",
               "-start_phases", "0", "-tao_type", "bnls"]


class Checker:
    def __init__(self, name):
        self.name, self.failures, self.nchecks = name, [], 0

    def check(self, ok, what):
        self.nchecks += 1
        if not ok:
            self.failures.append(what)
            print("FAIL: " + what, flush=True)
        return ok

    def finish(self):
        if self.failures:
            print("%s: %d of %d checks failed" % (self.name, len(self.failures), self.nchecks))
            sys.exit(1)
        print("%s: all %d checks passed" % (self.name, self.nchecks))
        sys.exit(0)


def run(argv, env=None, cwd=None):
    """Run argv; return (returncode, stdout, stderr) as text. A timeout is a failure."""
    print("+ " + " ".join(argv), flush=True)
    e = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    e.update(env or {})
    try:
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=RUN_TIMEOUT, env=e, cwd=cwd)
    except subprocess.TimeoutExpired:
        print("FAIL: timed out after %d s" % RUN_TIMEOUT)
        sys.exit(1)
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def png_size(path):
    """(width, height) from the IHDR chunk of a PNG file, or None when it is not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


class TempDir:
    """A fresh directory, removed at exit unless NM_KEEP_TMP is set."""

    def __init__(self, prefix):
        self.path = tempfile.mkdtemp(prefix=prefix)

    def __enter__(self):
        return self.path

    def __exit__(self, *exc):
        if os.environ.get("NM_KEEP_TMP"):
            print("kept " + self.path)
        else:
            shutil.rmtree(self.path, ignore_errors=True)
