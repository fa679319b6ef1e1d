"""Run nemamorph from Python: `run(command, options)` -> the parsed JSON summary."""
import json
import os
import shutil
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))


class NemamorphError(RuntimeError):
    """nemamorph failed: `message` is its one-line error ("nemamorph: error: ..."), or its
    last line on stderr; `returncode`, `stderr`, `argv` as run."""

    def __init__(self, message, returncode, stderr, argv):
        super().__init__(message)
        self.message, self.returncode, self.stderr, self.argv = message, returncode, stderr, argv


def find_exe(exe=None):
    """The program: `exe`, else $NEMAMORPH, else ./build/nemamorph, else the build tree
    of the checkout this module lies in (<repo>/build/nemamorph), else the bin/ of the
    prefix it is installed in, else `nemamorph` on PATH."""
    if exe:
        return exe
    if os.environ.get("NEMAMORPH"):
        return os.environ["NEMAMORPH"]
    candidates = [os.path.join("build", "nemamorph"),
                  os.path.join(HERE, "..", "..", "build", "nemamorph"),  # <repo>/python/nemamorph
                  os.path.join(HERE, "..", "..", "..", "..", "bin", "nemamorph")]  # <prefix>/lib/python3.X/dist-packages/nemamorph
    for c in candidates:
        if os.access(c, os.X_OK) and os.path.isfile(c):
            return os.path.abspath(c)
    found = shutil.which("nemamorph")
    if found:
        return found
    raise NemamorphError("nemamorph: no program found (give exe=, set NEMAMORPH, or build into ./build)", None, "", [])


def option_args(options):
    """{"k1": 0.5, "-starts": ["flat", "cone"], "strict": True, "tao_monitor": None} ->
    ["-k1", "0.5", "-starts", "flat,cone", "-strict", "true", "-tao_monitor"]: a key gets a
    leading '-' when it has none; None gives the option alone; True/False give true/false;
    a list or tuple is joined with commas; a float is written with repr (17 digits)."""
    argv = []
    for key, val in options.items():
        argv.append(key if key.startswith("-") else "-" + key)
        if val is None:
            continue
        if isinstance(val, bool):
            argv.append("true" if val else "false")
        elif isinstance(val, (list, tuple)):
            argv.append(",".join(repr(v) if isinstance(v, float) else str(v) for v in val))
        elif isinstance(val, float):
            argv.append(repr(val))
        else:
            argv.append(str(val))
    return argv


def error_line(stderr):
    lines = [l for l in stderr.splitlines() if l.strip()]
    for l in lines:
        if l.startswith("nemamorph: error:"):
            return l
    return lines[-1] if lines else ""


def command_line(command, options=None, exe=None, mpiexec=None, ranks=1, args=()):
    """The argv run() runs (mpiexec: a program name or a list such as ["mpiexec",
    "--oversubscribe"]; used when given or when ranks > 1)."""
    argv = [find_exe(exe), command] + option_args(options or {}) + list(args) + ["-summary_format", "json"]
    if mpiexec is not None or ranks > 1:
        launcher = [mpiexec] if isinstance(mpiexec, str) else list(mpiexec or ["mpiexec"])
        argv = launcher + ["-n", str(ranks)] + argv
    return argv


def run(command, options=None, exe=None, mpiexec=None, ranks=1, args=(), cwd=None, timeout=None, env=None):
    """Run `nemamorph COMMAND -opt value ... -summary_format json` and return the parsed
    JSON summary (a dict). options: a dict (option_args); args: further argv words; env:
    variables added to the environment. Raises NemamorphError with nemamorph's one-line
    error when it exits non-zero or prints no JSON object."""
    argv = command_line(command, options, exe, mpiexec, ranks, args)
    e = dict(os.environ)
    e.update(env or {})
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=cwd, timeout=timeout, env=e)
    out, err = p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")
    if p.returncode != 0:
        raise NemamorphError(error_line(err) or "nemamorph exited with status %d" % p.returncode, p.returncode, err, argv)
    try:
        summary = json.loads(out)
    except ValueError as x:
        raise NemamorphError("nemamorph printed no JSON summary (%s): %r" % (x, out[:200]), p.returncode, err, argv)
    if not isinstance(summary, dict):
        raise NemamorphError("nemamorph printed no JSON object: %r" % out[:200], p.returncode, err, argv)
    return summary
