"""Small helpers shared by the cli_* tests (run with NM_PYTHON, /usr/bin/python3).

Every test prints what it checked and exits non-zero on the first list of failures.
"""
import os
import sys

# Wall-clock limit of one nemamorph run; ctest's TIMEOUT (120 s) bounds the whole test.
RUN_TIMEOUT = 90

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, mpi_argv, rel_diff  # noqa: E402,F401  (shared with the other test dirs)
import testlib  # noqa: E402


def run(argv, cwd=None):
    """Run argv; return (returncode, stdout, stderr) as text. A timeout is a failure."""
    return testlib.run(argv, cwd=cwd, timeout=RUN_TIMEOUT)

