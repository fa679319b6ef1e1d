"""cli_feedback: what `solve` tells while it runs (docs/output.md, "Progress and -info").

Usage: feedback.py NM_EXE

- -tao_monitor: one header "Start s/N: name" per start, in the order of the starts,
  each before that start's TAO lines (the names are the summary's start names, which
  the JSON lists per minimum); without a monitor stdout has no header, and the JSON
  summary with -tao_monitor FILE stays one object on stdout (the headers go to FILE);
- a short solve (n = 50, well under a second) prints nothing on stderr;
- a solve longer than a second (n = 6000, 15 starts, bnls: about 3 s on the 2-core
  machine) prints one progress line per start on stderr, numbered 1..15 in order,
  with each start's name, and none with -quiet; the test reads the solve's own
  solve_time from the JSON and decides from it which case it is in (a machine fast
  enough to finish in less than 1.1 s fails the test: raise N_LONG);
- -info shows nemamorph's decisions: the rounding-floor stop (-tao_gatol 0, so that
  only the floor can converge), the Newton polish (-tao_max_it 3), the deduplication
  (two starts that reach the flat state) and the saddle escape (Fig. 2d at n = 100:
  the flat start with psi 0 ends on a saddle, tests/test_threshold.py);
- -log_view lists the stages Set-up, Starts, Stability and Output, the minimizations'
  and the saddle check's flops in Starts and Stability, and NMEnergyGrad and NMHessian
  with nonzero flops.
"""
import json
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, run

EXE = sys.argv[1]
c = Checker("cli_feedback")
SHORT = [EXE, "solve", "-n", "50"]
N_LONG = 6000
STARTS = ["flat", "cone", "dome"]
PHASES = ["0", "0.8"]
NAMES = ["flat/psi=0", "flat/psi=0.8", "cone+/psi=0", "cone+/psi=0.8", "dome+/psi=0", "dome+/psi=0.8"]


def monitor():
    rc, out, err = run(SHORT + ["-starts", ",".join(STARTS), "-start_phases", ",".join(PHASES), "-tao_monitor"])
    c.check(rc == 0, "-tao_monitor: exit 0 (rc %d, %s)" % (rc, err.strip()))
    lines = out.splitlines()
    heads = [(k, ln) for k, ln in enumerate(lines) if ln.startswith("Start ")]
    want = ["Start %d/%d: %s" % (s + 1, len(NAMES), name) for s, name in enumerate(NAMES)]
    c.check([ln for _, ln in heads] == want, "-tao_monitor: one header per start, in order: %r" % [ln for _, ln in heads])
    # each header is followed by that start's TAO lines (iteration 0 first)
    c.check(all(k + 1 < len(lines) and re.match(r"\s*0 TAO,", lines[k + 1]) for k, _ in heads), "-tao_monitor: each header right before a start's iteration 0")
    rc, out, err = run(SHORT + ["-starts", ",".join(STARTS), "-start_phases", ",".join(PHASES)])
    c.check(rc == 0 and "Start " not in out and "TAO," not in out, "no monitor: no header on stdout")
    with TempDir("nm_feedback_") as tmp:
        mon = tmp + "/monitor.txt"
        rc, out, err = run(SHORT + ["-starts", "cone,dome", "-start_phases", "0", "-tao_monitor", mon, "-summary_format", "json"])
        try:
            js = json.loads(out)
        except ValueError:
            js = None
        c.check(rc == 0 and isinstance(js, dict), "-tao_monitor FILE -summary_format json: stdout is one JSON object")
        with open(mon) as f:
            heads = [ln.strip() for ln in f if ln.startswith("Start ")]
        c.check(heads == ["Start 1/2: cone+/psi=0", "Start 2/2: dome+/psi=0"], "-tao_monitor FILE: the headers in FILE: %r" % heads)


def progress_lines(err):
    return [ln for ln in err.splitlines() if ln.startswith("nemamorph: start ")]


def progress():
    rc, out, err = run(SHORT)
    c.check(rc == 0 and err == "", "short solve: stderr empty (got %r)" % err[:300])
    base = [EXE, "solve", "-n", str(N_LONG), "-tao_type", "bnls", "-solve_stability", "false", "-summary_format", "json"]
    rc, out, err = run(base)
    js = json.loads(out) if rc == 0 else {}
    took, nstarts = js.get("solve_time", 0.0), js.get("starts", 0)
    c.check(rc == 0 and took > 1.1, "long solve: runs longer than 1.1 s (solve_time %r s; raise N_LONG if the machine is faster)" % took)
    lines = progress_lines(err)
    c.check(nstarts == 15 and len(lines) == nstarts, "long solve: one progress line per start (%d lines, %r starts): %r" % (len(lines), nstarts, lines[:3]))
    numbered = [re.match(r"nemamorph: start (\d+)/(\d+) \((\S+)\): F = \S+, (converged in|not converged)", ln) for ln in lines]
    c.check(all(numbered) and [int(m.group(1)) for m in numbered] == list(range(1, len(lines) + 1)), "long solve: lines numbered 1..N in order: %r" % lines[:3])
    c.check(all(numbered) and {m.group(3) for m in numbered} >= {mn["start"] for mn in js.get("minima", [])}, "long solve: the lines name the starts of the minima")
    c.check(err.strip() == "\n".join(lines), "long solve: nothing else on stderr: %r" % err[:300])
    rc, out, err = run(base + ["-quiet"])
    c.check(rc == 0 and err == "", "long solve -quiet: stderr empty (got %r)" % err[:300])


def info():
    cases = (
        (SHORT + ["-starts", "cone", "-start_phases", "0", "-tao_gatol", "0"], "at its rounding floor", "the rounding-floor stop"),
        (SHORT + ["-starts", "cone", "-start_phases", "0", "-tao_max_it", "3"], "the Newton polish runs", "the polish"),
        (SHORT + ["-starts", "flat,cone", "-start_phases", "0"], "the same state as that of start flat/psi=0", "the deduplication"),
        ([EXE, "solve", "-k1", "0.65", "-k2", "0.1", "-k3", "0.25", "-n", "100", "-starts", "flat", "-start_phases", "0"], "escaping along its unstable mode", "the saddle escape"),
    )
    for argv, text, what in cases:
        rc, out, err = run(argv + ["-info"])
        mine = [ln for ln in out.splitlines() if "nemamorph: " in ln]
        c.check(rc == 0 and any(text in ln for ln in mine), "-info: %s (%r) among nemamorph's messages: %r" % (what, text, mine[:4]))


def log_view():
    rc, out, err = run(SHORT + ["-log_view"])
    c.check(rc == 0, "-log_view: exit 0")
    stages = re.findall(r"^\s*\d+:\s+(\S+): ", out, re.M)
    c.check(all(s in stages for s in ("Set-up", "Starts", "Stability", "Output")), "-log_view: the four stages: %r" % stages)
    # the work is inside the stages pushed around it: the minimizations and the saddle check have flops
    stage_flops = {m.group(1): float(m.group(2)) for m in re.finditer(r"^\s*\d+:\s+(\S+): \S+\s+\S+\s+(\S+)", out, re.M)}
    c.check(stage_flops.get("Starts", 0) > 0 and stage_flops.get("Stability", 0) > 0, "-log_view: flops in the stages Starts and Stability: %r" % stage_flops)
    for event in ("NMEnergyGrad", "NMHessian"):
        flops = [float(ln.split()[5]) for ln in out.splitlines() if ln.startswith(event + " ")]
        c.check(flops and max(flops) > 0, "-log_view: %s has nonzero flops: %r" % (event, flops))


monitor()
progress()
info()
log_view()
c.finish()
