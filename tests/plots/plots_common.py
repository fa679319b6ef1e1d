"""Helpers shared by the plots_* tests (run with NM_PYTHON, /usr/bin/python3).

Every test prints what it checked and exits non-zero when a check failed.
"""
import os
import struct
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPTS = os.path.join(ROOT, "scripts")
PLOT = os.path.join(SCRIPTS, "plot_surface.py")
OPTIONS = os.path.join(ROOT, "options")
RUN_TIMEOUT = 90  # s, one command; ctest's TIMEOUT (120 s) bounds the whole test

# A small solved state: Fig. 3c (pointy aster), Newton from one cone start.
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, mpi_argv, rel_diff  # noqa: E402,F401  (shared with the other test dirs)
import testlib  # noqa: E402


def run(argv, env=None, cwd=None):
    """Run argv headless; return (returncode, stdout, stderr) as text. A timeout is a failure."""
    return testlib.run(argv, cwd=cwd, env=dict({"MPLBACKEND": "Agg", "PYTHONDONTWRITEBYTECODE": "1"}, **(env or {})), timeout=RUN_TIMEOUT)


SMALL_SOLVE = ["-options_file", os.path.join(OPTIONS, "fig3c.opts"), "-n", "60", "-starts", "cone",
               "-start_phases", "0", "-tao_type", "bnls"]


def png_size(path):
    """(width, height) from the IHDR chunk of a PNG file, or None when it is not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])

