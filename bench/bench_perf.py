#!/usr/bin/python3
"""Benchmark (not a test) of the performance issue's items 3-5: scaling of Newton
with n up to 1e6 and its peak memory, 1 against 2 MPI ranks, grid sequencing, the
prescribed-phase reduction, reuse of the TAO object across starts, and start-up.

Usage: /usr/bin/python3 bench/bench_perf.py [-r R] [--quick] [--only SECTION,...]
  -r R     repetitions of every configuration (default 3), interleaved: each round
           runs every configuration once, so slow drifts of the machine spread over all
  --quick  small sizes only (a smoke run of the script, not for quoting)
  --only   some of the sections scaling, sequencing, phase, reuse, startup
           (written to bench/results/bench_perf_<sections>.md)
Output: bench/results/bench_perf.md (markdown, with the command line, date, load
average and CPU) and the same on stdout.
Environment: NEMAMORPH overrides the executable (default build/nemamorph).

Times are medians of R runs: "solve" is the JSON solve_time (TAO solves of all
starts), "wall" the process from fork to exit; "peak" the largest resident set of a
rank (/usr/bin/time %M), and for 2 ranks also their sum.
"""
import json
import math
import os
import platform
import shlex
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.environ.get("NEMAMORPH", os.path.join(ROOT, "build", "nemamorph"))
OPTS = lambda scene: ["-options_file", os.path.join(ROOT, "options", scene + ".opts")]
MPIEXEC = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none"]
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def run(args, ranks=1, env=None):
    """One run: (summary dict, wall s, peak kB of a rank, sum of peaks kB)."""
    timed = ["/usr/bin/time", "-f", "NMPEAK %M", EXE, *args, "-summary_format", "json"]
    argv = timed if ranks == 1 else [*MPIEXEC, "-n", str(ranks), *timed]
    t0 = time.perf_counter()
    p = subprocess.run(argv, capture_output=True, text=True, env=dict(ENV, **(env or {})), timeout=3600)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(f"bench_perf: {shlex.join(argv)} failed ({p.returncode}): {p.stderr.strip()[-500:]}")
    peaks = [int(l.split()[1]) for l in p.stderr.splitlines() if l.startswith("NMPEAK")]
    return json.loads(p.stdout), wall, max(peaks), sum(peaks)


class Config:
    def __init__(self, key, args, ranks=1, env=None):
        self.key, self.args, self.ranks, self.env, self.runs = key, args, ranks, env, []

    def once(self):
        self.runs.append(run(self.args, self.ranks, self.env))

    def value(self, option):
        return self.args[self.args.index(option) + 1]

    def med(self, what):
        pick = {"solve": lambda r: r[0].get("solve_time", 0.0), "wall": lambda r: r[1], "peak": lambda r: r[2], "peaksum": lambda r: r[3]}[what]
        return statistics.median(pick(r) for r in self.runs)

    @property
    def summary(self):
        return self.runs[-1][0]


def interleave(configs, repeats):
    for k in range(repeats):
        for c in configs:
            print(f"  round {k + 1}/{repeats}: {c.key}", file=sys.stderr, flush=True)
            c.once()


def before_after(say, configs, cells):
    """Table rows of consecutive (before, after) pairs of configurations: cells(c) gives
    a row's leading cells, then its median solve time and its ratio to the pair's first."""
    for k in range(0, len(configs), 2):
        base = configs[k].med("solve")
        for c in configs[k:k + 2]:
            say("| " + " | ".join([*cells(c), fmt_t(c.med("solve")), f"{c.med('solve') / base:.3f}"]) + " |")


def fmt_t(s):
    return f"{s * 1e3:.1f} ms" if s < 1 else f"{s:.2f} s"


def fit_exponent(ns, ts):
    xs, ys = [math.log(n) for n in ns], [math.log(t) for t in ts]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def section_scaling(say, repeats, quick):
    # --- scaling: Newton on the exact Hessian, one start, no eigen-solve ---------------
    newton = [*OPTS("fig2c"), "-tao_type", "bnls", "-starts", "cone", "-start_phases", "0", "-solve_stability", "false"]
    sizes = [1000, 10000, 100000] if quick else [1000, 10000, 100000, 1000000]
    scaling = [Config(f"n={n} P={P}", ["solve", *newton, "-n", str(n)], P) for n in sizes for P in (1, 2)]
    interleave(scaling, repeats)
    say("### Scaling with n (bnls, exact Hessian, LU; Fig. 2c, one start `cone`, psi = 0, `-solve_stability false`)")
    say()
    say("| n | ranks | converged | iterations | gradient / floor | F | solve | wall | peak RSS (max rank) | peak RSS (sum) |")
    say("|---:|---:|---|---:|---|---:|---:|---:|---:|---:|")
    for c in scaling:
        s, m = c.summary, (c.summary["minima"] or c.summary["failed_starts"])[0]
        say(f"| {s['n']} | {c.ranks} | {'yes' if s['converged'] else 'NO'} | {m['iterations']} | {m['gradient_norm']:.1e} / {m['gradient_floor']:.1e} | "
            f"{s['energy']:.10f} | {fmt_t(c.med('solve'))} | {fmt_t(c.med('wall'))} | {c.med('peak') / 1024:.0f} MB | {c.med('peaksum') / 1024:.0f} MB |")
    say()
    one = [c for c in scaling if c.ranks == 1 and int(c.summary["n"]) >= 10000]
    two = [c for c in scaling if c.ranks == 2 and int(c.summary["n"]) >= 10000]
    e1 = fit_exponent([c.summary["n"] for c in one], [c.med("solve") for c in one])
    e2 = fit_exponent([c.summary["n"] for c in two], [c.med("solve") for c in two])
    say(f"Fitted exponent of the solve time, n = {one[0].summary['n']} to {one[-1].summary['n']}: **{e1:.2f}** on 1 rank, {e2:.2f} on 2 ranks "
        "(least squares of log time on log n).")
    for c1, c2 in zip(one, two):
        say(f"- n = {c1.summary['n']}: 2 ranks / 1 rank solve time {c2.med('solve') / c1.med('solve'):.2f} "
            f"(speed-up {c1.med('solve') / c2.med('solve'):.2f}); F agrees to {abs(c1.summary['energy'] - c2.summary['energy']) / c1.summary['energy']:.1e} relative.")
    say()



def section_sequencing(say, repeats, quick):
    # --- grid sequencing ---------------------------------------------------------------
    n_seq = 400 if quick else 1600
    seq = [Config(f"seq {k} blmvm", ["solve", *OPTS("fig2c"), "-n", str(n_seq), "-grid_sequence", str(k), "-solve_stability", "false"]) for k in (0, 3)]
    n_seq_newton = 6400 if quick else 102400
    seq += [Config(f"seq {k} bnls", ["solve", *OPTS("fig2c"), "-n", str(n_seq_newton), "-tao_type", "bnls", "-grid_sequence", str(k), "-solve_stability", "false"]) for k in (0, 4)]
    interleave(seq, repeats)
    say("### Grid sequencing (`-grid_sequence k`; Fig. 2c, the 15 default starts, `-solve_stability false`)")
    say()
    say("| tao | n | k | answer | F | distinct minima | iterations on the finest grid (answer) | solve (all starts) | ratio to k = 0 |")
    say("|---|---:|---:|---|---:|---:|---:|---:|---:|")
    before_after(say, seq, lambda c: [c.summary["tao_type"], str(c.summary["n"]), c.value("-grid_sequence"), c.summary["state"],
                                      f"{c.summary['energy']:.12f}", str(len(c.summary["minima"])), str(c.summary["iterations"])])
    say()



def section_phase(say, repeats, quick):
    # --- prescribed phase: only phi --------------------------------------------------------
    n_pp = 400 if quick else 3200
    pp = [Config(f"reduce {r} blmvm", ["solve", *OPTS("fig1d"), "-n", str(n_pp), "-solve_reduce_phase", r, "-solve_stability", "false"]) for r in ("false", "true")]
    n_pp_newton = 10000 if quick else 100000
    pp += [Config(f"reduce {r} bnls", ["solve", *OPTS("fig1d"), "-n", str(n_pp_newton), "-tao_type", "bnls", "-solve_reduce_phase", r, "-solve_stability", "false"]) for r in ("false", "true")]
    interleave(pp, repeats)
    say("### Prescribed phase: TAO on phi only (`-solve_reduce_phase`; Fig. 1d, psi = 0 prescribed, 5 starts, `-solve_stability false`)")
    say()
    say("| tao | n | reduce | TAO unknowns | F | iterations (answer) | solve | ratio to full space |")
    say("|---|---:|---|---:|---:|---:|---:|---:|")
    before_after(say, pp, lambda c: [c.summary["tao_type"], str(c.summary["n"]), c.value("-solve_reduce_phase"), str(c.summary["unknowns"]),
                                     f"{c.summary['energy']:.12f}", str(c.summary["iterations"])])
    say()



def section_reuse(say, repeats, quick):
    # --- one TAO object for every start ---------------------------------------------------
    reuse = []
    for n in (50, 200) if quick else (50, 200, 3200):
        reuse += [Config(f"reuse {r} n={n}", ["solve", *OPTS("fig2c"), "-n", str(n), "-tao_type", "bnls", "-solve_reuse_tao", r, "-solve_stability", "false"]) for r in ("false", "true")]
    interleave(reuse, max(repeats, 5))
    say("### One TAO object for every start (`-solve_reuse_tao`; Fig. 2c, bnls, the 15 default starts, `-solve_stability false`)")
    say()
    say("| n | reuse | F | solve (15 starts) | per start | ratio to a new TAO per start |")
    say("|---:|---|---:|---:|---:|---:|")
    for k in range(0, len(reuse), 2):
        base = reuse[k].med("solve")
        for c in reuse[k:k + 2]:
            s = c.summary
            say(f"| {s['n']} | {c.value('-solve_reuse_tao')} | {s['energy']:.12f} | {fmt_t(c.med('solve'))} | {fmt_t(c.med('solve') / s['starts'])} | {c.med('solve') / base:.3f} |")
    say()



def section_startup(say, repeats, quick):
    # --- start-up -----------------------------------------------------------------------------
    tiny = ["solve", *OPTS("fig2c"), "-n", "4", "-tao_type", "bnls", "-starts", "cone", "-start_phases", "0"]
    startup = [Config("startup plain", [*tiny, "-solve_stability", "false"]), Config("startup stability", tiny),
               Config("analytic", ["analytic", *OPTS("fig2c")]),
               Config("startup ompi", [*tiny, "-solve_stability", "false"], env={"NEMAMORPH_MPI_DEFAULTS": "0"}),
               Config("analytic ompi", ["analytic", *OPTS("fig2c")], env={"NEMAMORPH_MPI_DEFAULTS": "0"})]
    interleave(startup, max(repeats, 7))
    say("### Start-up (a one-start solve at n = 4: its wall time minus its solve time is process start, PetscInitialize/SlepcInitialize, options, set-up and exit)")
    say()
    say("| run | wall | solve | wall - solve |")
    say("|---|---:|---:|---:|")
    for c in startup:
        solve = c.med("solve")
        prefix = "".join(f"{k}={v} " for k, v in (c.env or {}).items())
        say(f"| `{prefix}nemamorph {' '.join(os.path.relpath(a, ROOT) if a.startswith('/') else a for a in c.args)}` | {fmt_t(c.med('wall'))} | {fmt_t(solve)} | {fmt_t(c.med('wall') - solve)} |")
    say()

SECTIONS = {"scaling": section_scaling, "sequencing": section_sequencing, "phase": section_phase, "reuse": section_reuse, "startup": section_startup}


def main():
    argv = sys.argv[1:]
    repeats, quick, only = 3, False, None
    while argv:
        a = argv.pop(0)
        if a == "-r" and argv:
            repeats = int(argv.pop(0))
        elif a == "--quick":
            quick = True
        elif a == "--only" and argv:
            only = argv.pop(0).split(",")
        else:
            sys.exit(__doc__)
    if repeats < 1:
        sys.exit("bench_perf: -r needs a positive integer")
    out = []
    say = lambda line="": out.append(line)
    cmd = "/usr/bin/python3 bench/bench_perf.py " + " ".join(sys.argv[1:])
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    load0 = os.getloadavg()
    t_start = time.time()
    unknown = [s for s in (only or []) if s not in SECTIONS]
    if unknown:
        sys.exit(f"bench_perf: unknown section(s) {unknown}; the sections are {', '.join(SECTIONS)}")
    say(f"Command: `{cmd.strip()}` (R = {repeats}, medians). Run on {time.strftime('%Y-%m-%d %H:%M:%S UTC', time.gmtime())}, "
        f"{os.cpu_count()} cores ({cpu}), load average {load0[0]:.2f} at the start.")
    say()

    for name, section in SECTIONS.items():
        if only is None or name in only:
            section(say, repeats, quick)
    load1 = os.getloadavg()
    say(f"Load average {load1[0]:.2f} at the end; the whole benchmark took {(time.time() - t_start) / 60:.1f} min.")
    text = "\n".join(out) + "\n"
    os.makedirs(os.path.join(ROOT, "bench", "results"), exist_ok=True)
    result = "bench_perf.md" if only is None else "bench_perf_" + "_".join(only) + ".md"
    with open(os.path.join(ROOT, "bench", "results", result), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
