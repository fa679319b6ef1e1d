"""Helpers shared by the python tests of tests/cli, tests/plots and tests/sweep
(run with NM_PYTHON, /usr/bin/python3): a checker that reports every failed check,
a subprocess runner with a time limit, MPI command lines, temporary directories."""
import os
import shutil
import subprocess
import sys
import tempfile
import threading


class Checker:
    """Collects failed checks so that one run reports all of them (thread-safe)."""

    def __init__(self, name):
        self.name = name
        self.failures = []
        self.nchecks = 0
        self.lock = threading.Lock()  # cases may run in threads

    def check(self, ok, what):
        with self.lock:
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


def run(argv, cwd=None, env=None, timeout=90):
    """Run argv (with env added to the environment); return (returncode, stdout, stderr)
    as text. A timeout is a failure of the test."""
    print("+ " + " ".join(argv), flush=True)
    e = dict(os.environ)
    e.update(env or {})
    try:
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=cwd, timeout=timeout, env=e)
    except subprocess.TimeoutExpired:
        print("FAIL: timed out after %d s" % timeout)
        sys.exit(1)
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def mpi_argv(mpiexec, nranks, exe):
    return [mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", str(nranks), exe]


class TempDir:
    """A fresh directory, removed at exit unless NM_KEEP_TMP is set."""

    def __init__(self, prefix):
        self.path = tempfile.mkdtemp(prefix=prefix)

    def __enter__(self):
        return self.path

    def __exit__(self, *exc):
        if not os.environ.get("NM_KEEP_TMP"):
            shutil.rmtree(self.path, ignore_errors=True)
        return False


def rel_diff(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)
