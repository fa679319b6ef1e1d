#!/bin/bash
# Regenerate the gallery: solve every single-scene options file (options/fig1d ...
# fig4f, -tao_type bnls -n $N), render each answer with scripts/plot_surface.py
# --profile into docs/figures/<panel>.png (and, where the lowest state is not the
# state the paper pictures, that state too, into docs/figures/<panel>-paper.png), and
# write docs/gallery.md: the paper's description of each panel beside what nemamorph
# found, with every distinct minimum of the JSON summary. Fig. 4b and 4c are drawn twice:
# as the SI table gives them (options/fig4b.opts, fig4c.opts: the scenes of Fig. 3c, 3d)
# and as the main text describes them (options/fig4b-text.opts, fig4c-text.opts; the
# decision and its reasons are in those files). The panels whose Monge answer
# presses on the gauge's bound (ARCLENGTH: fig3d, fig4c, fig4c-text, fig4e) are solved again with
# -gauge arclength (the default solver: bnls fails starts there) and drawn into
# docs/figures/<panel>-arclength.png (and <panel>-arclength-paper.png when the lowest
# state is not the paper's), with the two gauges' answers side by side.
#
#   scripts/gallery.sh            # needs build/nemamorph (cmake --build build)
#
# Environment: NEMAMORPH (the executable, default build/nemamorph), PYTHON (a python3
# with h5py, numpy, matplotlib; default /usr/bin/python3), N (cells, default 400),
# SIZE (pixels of each image, default 1600x800), JOBS (solves at a time, default 2).
set -eu

ROOT=$(cd "$(dirname "$0")/.." && pwd)
EXE=${NEMAMORPH:-$ROOT/build/nemamorph}
PY=${PYTHON:-/usr/bin/python3}
N=${N:-400}
SIZE=${SIZE:-1600x800}
JOBS=${JOBS:-2}
PANELS="fig1d fig1e fig2c fig2d fig3c fig3d fig3e fig4b fig4b-text fig4c fig4c-text fig4d fig4e fig4f"
ARCLENGTH="fig3d fig4c fig4c-text fig4e"

if [ ! -x "$EXE" ]; then
  echo "gallery.sh: $EXE is not an executable (build first, or set NEMAMORPH)" >&2
  exit 2
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/nemamorph-gallery.XXXXXX")
trap 'rm -rf "$TMP"' EXIT INT TERM
export MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1
mkdir -p "$ROOT/docs/figures"

# the solves, $JOBS at a time, the slow ones first (fig4e takes minutes at n 400). A job
# is <panel>:<gauge>; the Monge gauge (the paper's method) with bnls, the arclength gauge
# with the default solver (bnls stops with DIVERGED_LS_FAILURE on the psi = 1.5 starts).
solve() {
  local p=${1%%:*} gauge=${1#*:} stem=${1%%:*} extra
  if [ "$gauge" = arclength ]; then
    stem=$p-arclength extra="-gauge arclength"
  else
    extra="-tao_type bnls"
  fi
  echo "gallery.sh: solving $p (n $N, $gauge gauge)" >&2
  # shellcheck disable=SC2086 # $extra is two words
  if "$EXE" solve -options_file "$ROOT/options/$p.opts" $extra -n "$N" \
    -summary_format json -output "$TMP/$stem.h5" > "$TMP/$stem.json" 2> "$TMP/$stem.err"; then
    : > "$TMP/$stem.ok"
  fi
}
ORDER="fig4e:monge fig3d:monge fig4c:monge"
for p in $PANELS; do
  case " $ORDER " in *" $p:monge "*) ;; *) ORDER="$ORDER $p:monge" ;; esac
done
for p in $ARCLENGTH; do ORDER="$ORDER $p:arclength"; done
for job in $ORDER; do
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || true; done
  solve "$job" &
done
wait
for job in $ORDER; do
  stem=${job%%:*}
  [ "${job#*:}" = arclength ] && stem=$stem-arclength
  if [ ! -e "$TMP/$stem.ok" ]; then
    echo "gallery.sh: nemamorph solve failed on options/${job%%:*}.opts (${job#*:} gauge):" >&2
    cat "$TMP/$stem.err" >&2
    exit 1
  fi
done

"$PY" - "$ROOT" "$TMP" "$N" "$SIZE" "$PANELS" "$JOBS" "$ARCLENGTH" <<'EOF'
"""Render the panels and write docs/gallery.md (run by scripts/gallery.sh)."""
import json
import math
import os
import re
import subprocess
import sys

import h5py
import numpy as np

ROOT, TMP, N, SIZE, PANELS, JOBS = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5].split(), int(sys.argv[6])
ARCLENGTH = sys.argv[7].split()
PLOT = os.path.join(ROOT, "scripts", "plot_surface.py")

# What the paper shows in each panel (Pearce et al.: main-text captions and text, SI
# table of parameters), and a pattern of the state label (docs/model.md "State
# labels") that the paper's state has; `up`: its apex points up (zeta(0) > 0).
PAPER = {
    "fig1d": dict(title="Fig. 1d: an aster on a conical surface",
                  caption="“(d) An aster on a conical surface” (white star of Fig. 1c: k1 = k3, ψ = 0 prescribed).",
                  want=r"^conical aster$", up=True),
    "fig1e": dict(title="Fig. 1e: a spiral on a concave surface",
                  caption="“(e) a spiral on a concave surface” (red star of Fig. 1c: k3 = 1, ψ = π/8 prescribed); "
                          "the text: when k3 ≫ k1 the maximal deformation occurs near ψ ~ π/8.",
                  want=r"^concave spiral$", up=True),
    "fig2c": dict(title="Fig. 2c: a conical aster surface",
                  caption="“(c) shows a conical aster surface” (green star of Fig. 2a-b).",
                  want=r"^conical aster$", up=True),
    "fig2d": dict(title="Fig. 2d: a concave surface, aster at the centre, spiral at the boundary",
                  caption="“(d) features a concave surface with an aster at the center and spiral at the boundary” "
                          "(blue star); the text: “a conical aster close to the core combined with a negative "
                          "Gaussian curvature spiral region near the boundary”.",
                  want=r"spiral-to-aster$", up=True),
    "fig3c": dict(title="Fig. 3c: pointy with an aster",
                  caption="“(c) pointy with an aster” (black star of Fig. 3a, ζ'(R) = 0, ψ_R = 0).",
                  want=r"^pointy aster$", up=True),
    "fig3d": dict(title="Fig. 3d: domed with an aster-to-vortex transition",
                  caption="“(d) domed with an aster-to-vortex transition” (turquoise star); the text: “close to the "
                          "boundary, the surface sharply deforms toward a cylindrical shape … the director field "
                          "transitions from an aster to a vortex … The surface flattens toward the top featuring a vortex.”",
                  want=r"^domed", up=True),
    "fig3e": dict(title="Fig. 3e: pointy with a vortex-to-aster transition",
                  caption="“(e) pointy with a vortex-to-aster transition” (pink star, ψ_R = π/2); the text: “the "
                          "transition in the phase is localized to a ring of negative Gaussian curvature”.",
                  want=r"^pointy vortex-to-aster$", up=True,
                  remark="**Not converged in n:** the order of the two lowest states depends on n and on the "
                         "quadrature. With the Gauss rule the pointy vortex-to-aster is the lowest at n = 200 and "
                         "400 and the flat state is the lowest at n = 800; extrapolated in n, both rules put the "
                         "flat state 0.011 below the pointy one (docs/validation.md, “The quadrature: every "
                         "verdict with both rules”). The converged answer is the flat state; the picture below "
                         "is the n = 400 lowest state."),
    "fig4b": dict(title="Fig. 4b: the pointy aster mode (black curve of Fig. 4a)",
                  caption="The text: “when k2 is reduced to near zero, the director will locally distort to reduce "
                          "splay and introduce twist, Fig. 4b”. The SI table gives Fig. 4b the parameters of Fig. 3c "
                          "(k2 = 1/3), which options/fig4b.opts follows: the same scene as Fig. 3c. The text's panel "
                          "is [fig4b-text](#fig4b-text).",
                  want=r"^pointy aster$", up=True),
    "fig4b-text": dict(title="Fig. 4b as the text describes it: the pointy aster mode at k2 near zero",
                       caption="The text: “the conical aster deformation, Fig. 3c, … is approximately unaffected by "
                               "increasing k2, black curve Fig. 4a. In fact, when k2 is reduced to near zero, the director "
                               "will locally distort to reduce splay and introduce twist, Fig. 4b”. options/fig4b-text.opts: "
                               "the SI row's k1, k3 and boundary conditions, k2 = 0.01 (the text gives no value; the first "
                               "point after 0 of Fig. 4a's black curve); the decision and its reasons are in that file.",
                       want=r"^pointy aster-to-spiral$", up=True),
    "fig4c": dict(title="Fig. 4c: the domed mode (cyan curve of Fig. 4a)",
                  caption="The text: “when k2 is increased the cylindrical area is reduced and the spiral is pushed "
                          "into the positive Gaussian curvature, Fig. 4a&c”. The SI table gives Fig. 4c the "
                          "parameters of Fig. 3d (k2 = 1/3), which options/fig4c.opts follows: the same scene as Fig. 3d. "
                          "The text's panel is [fig4c-text](#fig4c-text).",
                  want=r"^domed", up=True),
    "fig4c-text": dict(title="Fig. 4c as the text describes it: the domed mode at large k2",
                       caption="The text: “when k2 is increased the cylindrical area is reduced and the spiral is pushed "
                               "into the positive Gaussian curvature, Fig. 4a&c. This reduces the induced twist and the "
                               "height of the deformation reduces asymptotically toward a finite value, cyan curve Fig. 4a”. "
                               "options/fig4c-text.opts: the SI row's k1, k3 and boundary conditions, k2 = 1 (the text gives "
                               "no value; the last point of Fig. 4a's cyan curve); the decision and its reasons are in that file.",
                       want=r"^domed", up=True),
    "fig4d": dict(title="Fig. 4d: inverted pointy aster, ζ'(R) = 1",
                  caption="“(d-e) Examples of inverted versions for the three main deformation modes with ζ'(R)=1”: "
                          "the mode of Fig. 3c with the slope at the edge clamped to +1, so that ζ' changes sign.",
                  want=r"^inverted aster$", up=True),
    "fig4e": dict(title="Fig. 4e: inverted domed mode, ζ'(R) = 1",
                  caption="“(d-e) Examples of inverted versions for the three main deformation modes with ζ'(R)=1”: "
                          "the mode of Fig. 3d with the slope at the edge clamped to +1.",
                  want=r"^inverted aster$", up=True),
    "fig4f": dict(title="Fig. 4f: inverted pointy vortex-to-aster mode, ζ'(R) = 1",
                  caption="“(d-e) Examples of inverted versions for the three main deformation modes with ζ'(R)=1”: "
                          "the mode of Fig. 3e with the slope at the edge clamped to +1.",
                  want=r"^inverted vortex-to-aster$", up=True),
}


# The paper's state in the arclength gauge (docs/validation.md "The arclength gauge"):
# the dome of Fig. 3d/4c overhangs with a neck; Fig. 4e's inverted dome is the apex-up
# state labelled "inverted ...", overhanging (`overhang`: the meridian turns back).
ARC_PAPER = {
    "fig3d": dict(want=r"^domed", up=True),
    "fig4c": dict(want=r"^domed", up=True),
    "fig4c-text": dict(want=r"^domed", up=True),
    "fig4e": dict(want=r"^inverted", up=True, overhang=True),
}


def matches(m, spec):
    label = re.sub(r" \(saddle\)$", "", m["state"] or "")
    return (re.search(spec["want"], label) is not None and (not spec["up"] or m["apex_height"] > 0)
            and (not spec.get("overhang") or bool(m.get("overhang"))))


def cell_area(g):
    """Area of each cell per radian of theta: r_mid times the meridian's chord (as
    scripts/plot_surface.py; an overhanging cell has dr < 0)."""
    return g["r_mid"][:] * np.hypot(np.diff(g["r"][:]), np.diff(g["zeta"][:]))


def profile_facts(h5, group):
    """A line of numbers read off the fields: the range of psi and where K < 0."""
    with h5py.File(h5, "r") as f:
        g = f[group]
        r, psi, K = g["r"][:], g["psi"][:], g["K"][:]
        area = cell_area(g)
    neg = K < -1e-3
    out = [f"ψ between {psi.min():.3f} and {psi.max():.3f} rad (ψ(Δ) = {psi[0]:.3f}, ψ(1) = {psi[-1]:.3f})"]
    if neg.any():
        # the widest run of cells with K < 0
        runs, start = [], None
        for i, v in enumerate(np.append(neg, False)):
            if v and start is None:
                start = i
            elif not v and start is not None:
                runs.append((area[start:i].sum(), start, i - 1))
                start = None
        _, a, b = max(runs)
        frac = area[neg].sum() / area.sum()
        out.append(f"K < 0 on {100 * frac:.0f}% of the area, widest band r = {r[a]:.2f} to {r[b + 1]:.2f}")
    else:
        out.append("K ≥ 0 everywhere" if (K > 1e-3).any() else "K = 0 (flat)")
    return "; ".join(out)


RENDERS = []  # (h5, png, minimum), run JOBS at a time at the end


def caveats(h5, group, m, minima):
    """Sentences on what the label and the energy do not say, computed from the fields."""
    out = []
    with h5py.File(h5, "r") as f:
        g = f[group]
        psi = g["psi"][:]
        area = cell_area(g)
    psim = 0.5 * (psi[1:] + psi[:-1])
    words = (m["state"] or "").split()
    if words and words[-1] == "aster" and psi.max() > 1.0:
        frac = area[psim > 1.0].sum() / area.sum()
        out.append(f"The label says *aster* because ψ = {psi[0]:.3f} at the core node and {psi[-1]:.3f} at the edge, "
                   f"but ψ exceeds 1 rad (towards the vortex, π/2) on {100 * frac:.0f}% of the area "
                   f"(at most {psi.max():.3f}): the director turns from aster to nearly vortex and back inside the "
                   "membrane, seen as circumferential segments in the picture.")
    if m.get("gauge_limited"):
        ng = sum(1 for x in minima if x.get("gauge_limited"))
        out.append(f"This state is gauge-limited: |φ| reaches the bound π/2 − gauge_margin (max |φ| = "
                   f"{m['max_abs_phi']:.4f}), i.e. it wants a vertical wall the Monge gauge cannot represent "
                   f"(docs/model.md); {ng} of the {len(minima)} minima are gauge-limited.")
    return out


def render(h5, png, minimum=None, saddle=None):
    RENDERS.append((h5, png, minimum, saddle))


def run_render(job):
    h5, png, minimum, saddle = job
    argv = [sys.executable, PLOT, h5, "-o", png, "--profile", "--size", SIZE]
    if minimum is not None:
        argv += ["--minimum", str(minimum)]
    if saddle is not None:
        argv += ["--saddle", str(saddle)]
    print("gallery.sh: rendering " + os.path.relpath(png, ROOT), file=sys.stderr)
    subprocess.run(argv, check=True)


def flags(m):
    f = []
    if not m.get("converged", True):
        f.append("not converged")
    if m.get("gauge_limited"):
        f.append("gauge-limited")
    return ", ".join(f)


def minima_table(minima, mark):
    rows = ["| # | state | energy F | ζ(0) | ψ(Δ) | ψ(1) | notes |", "|---|---|---|---|---|---|---|"]
    for k, m in enumerate(minima):
        note = []
        if k == 0:
            note.append("lowest (the answer)")
        if k in mark:
            note.append(mark[k])
        if flags(m):
            note.append(flags(m))
        rows.append(f"| {k} | {m['state']} | {m['energy']:.6f} | {m['apex_height']:.4f} | "
                    f"{m['psi_center']:.3f} | {m['psi_edge']:.3f} | {'; '.join(note)} |")
    return "\n".join(rows)


def params_line(js):
    p = js["parameters"]
    bc = []
    bc.append("free slope" if p["bc_slope"] == "free" else "slope clamped")
    if p["phase_mode"] == "prescribed":
        bc.append("ψ prescribed uniform")
    else:
        bc.append("free edge phase" if p["bc_phase"] == "free" else "edge phase fixed")
    return (f"kB = {p['kB']:.4g}, σ = {p['sigma']:.4g}, k1 = {p['k1']:.4g}, k2 = {p['k2']:.4g}, "
            f"k3 = {p['k3']:.4g}, Δ = {js['core_radius']:.3g}; " + ", ".join(bc))


def degrees(m):
    return math.degrees(m["max_abs_phi"])


def angle_note(m):
    if m.get("overhang"):
        return "overhang"
    if m.get("gauge_limited"):
        return "gauge-limited"
    if m.get("near_gauge_bound"):
        return "`near_gauge_bound`: within 5° of 90°"
    return ""


def neck(m, js):
    return f"{m['min_radius']:.4f}" if m["min_radius"] > js["core_radius"] * (1 + 1e-9) else f"none (Δ = {js['core_radius']:.3g})"


def arc_minima_table(minima, js, mark):
    rows = ["| # | state | energy F | ζ(0) | largest angle | neck | λ_min | notes |",
            "|---|---|---|---|---|---|---|---|"]
    for k, m in enumerate(minima):
        note = (["lowest (the answer)"] if k == 0 else []) + ([mark[k]] if k in mark else [])
        note += [x for x in (angle_note(m), "" if m.get("converged", True) else "not converged") if x]
        rows.append(f"| {k} | {m['state']} | {m['energy']:.6f} | {m['apex_height']:.4f} | {degrees(m):.1f}° | "
                    f"{neck(m, js)} | {m.get('lambda_min', float('nan')):.3g} | {'; '.join(note)} |")
    return "\n".join(rows)


def percent(new, old):
    return 100.0 * (new - old) / abs(old)


def arclength_section(p, js_monge):
    """The arclength gauge's answer beside the Monge one, its pictures queued; returns the
    markdown lines and the summary table's cell."""
    js = json.load(open(os.path.join(TMP, p + "-arclength.json")))
    h5 = os.path.join(TMP, p + "-arclength.h5")
    minima, spec = js["minima"], ARC_PAPER[p]
    mon = js_monge["minima"][0] if js_monge["minima"] else None
    png = os.path.join(ROOT, "docs", "figures", p + "-arclength.png")
    paper_png = os.path.join(ROOT, "docs", "figures", p + "-arclength-paper.png")
    s = ["", "### The same scene in the arclength gauge", "",
         f"`nemamorph solve -options_file options/{p}.opts -gauge arclength -n {N}` (the default solver, "
         f"{js['tao_type']}, see the note under the table at the top); the "
         "meridian is parametrized along itself, so the surface may turn past the vertical (docs/model.md "
         "“The C implementation”, docs/validation.md “The arclength gauge”). The Monge picture above is the "
         "paper's method and stays."]
    if not minima:
        s += ["", "No start converged in the arclength gauge."]
        return s, "no start converged"
    ans = minima[0]
    render(h5, png)
    rows = [("lowest state", lambda m, j: f"**{m['state']}**"),
            ("energy F", lambda m, j: f"{m['energy']:.6f}"),
            ("ζ(0)", lambda m, j: f"{m['apex_height']:.4f}"),
            ("largest tangent angle", lambda m, j: f"{degrees(m):.1f}°"
             + (f" ({angle_note(m)})" if angle_note(m) else "")),
            ("neck radius (`min_radius`)", lambda m, j: neck(m, j)),
            ("distinct minima / saddles / starts", lambda m, j: f"{len(j['minima'])} / "
             f"{len(j.get('saddles', []))} / {j['starts']}"),
            ("starts that did not converge", lambda m, j: str(len(j.get("failed_starts", []))))]
    s += ["", f"| n = {N} | Monge gauge (`-tao_type bnls`, above) | arclength gauge (`-gauge arclength`) |",
          "|---|---|---|"]
    for name, cell in rows:
        s.append(f"| {name} | {cell(mon, js_monge) if mon else '-'} | {cell(ans, js)} |")
    dF = percent(ans["energy"], mon["energy"]) if mon else float("nan")
    s.append("")
    if mon and (mon.get("near_gauge_bound") or mon.get("gauge_limited")) and ans.get("overhang"):
        s.append(f"What changed, and why: the Monge answer presses on its gauge's bound (max |φ| = {degrees(mon):.1f}°, "
                 "the gauge ζ(r) cannot pass the vertical 90°); in the arclength gauge the lowest state "
                 f"overhangs (max |φ| = {degrees(ans):.1f}°, a neck at r = {ans['min_radius']:.4f}) and F is "
                 f"{'lower' if dF < 0 else 'higher'} by {abs(dF):.1f} %.")
    elif mon:
        s.append(f"What changed: the Monge answer reaches max |φ| = {degrees(mon):.1f}°, the arclength one "
                 f"{degrees(ans):.1f}°; F differs by {dF:+.1f} %.")
    s += ["", f"Its fields: {profile_facts(h5, '/state')}.",
          "", f"![{p}: lowest state, arclength gauge](figures/{p}-arclength.png)", ""]
    cell = f"{ans['state']}, {degrees(ans):.1f}°" + (" (overhang)" if ans.get("overhang") else "") + f", F {dF:+.1f} %"
    paper_k = None if matches(ans, spec) else next((k for k, m in enumerate(minima) if matches(m, spec)), None)
    if matches(ans, spec):
        cell += "; the paper's kind"
        if os.path.exists(paper_png):
            os.remove(paper_png)
    elif paper_k is not None:
        m = minima[paper_k]
        render(h5, paper_png, paper_k)
        cell += f"; the paper's state: minimum #{paper_k} (ΔF = +{m['energy'] - ans['energy']:.4f})"
        mon_k = next((k for k, x in enumerate(js_monge["minima"]) if matches(x, dict(spec, overhang=False))), None)
        cmp = ""
        if mon_k is not None:
            x = js_monge["minima"][mon_k]
            cmp = (f" In the Monge gauge the lowest minimum of that label and apex up is #{mon_k}, the {x['state']} "
                   f"at F = {x['energy']:.6f} (max |φ| = {degrees(x):.1f}°"
                   + (f", {angle_note(x)}" if angle_note(x) else "") + f"); the arclength one is "
                   f"{abs(percent(m['energy'], x['energy'])):.1f} % {'lower' if m['energy'] < x['energy'] else 'higher'}.")
        s += [f"The paper's state (label matching `{spec['want']}`, apex up"
              + (", overhanging" if spec.get("overhang") else "") + f") is minimum #{paper_k}: **{m['state']}**, "
              f"F = {m['energy']:.6f} ({m['energy'] - ans['energy']:.4f} above the lowest), ζ(0) = "
              f"{m['apex_height']:.4f}, max |φ| = {degrees(m):.1f}°, neck r = {neck(m, js)}, λ_min = "
              f"{m.get('lambda_min', float('nan')):.3g}"
              + (" (a stable minimum)" if (m.get("lambda_min") or 0) > 0 else "") + "." + cmp,
              "", f"Its fields: {profile_facts(h5, f'/minima/{paper_k}')}.",
              "", f"![{p}: the paper's state in the arclength gauge, minimum #{paper_k}](figures/{p}-arclength-paper.png)", ""]
    else:
        cell += "; the paper's state not found"
        s += [f"No minimum of the paper's kind (label matching `{spec['want']}`, apex up) in this gauge.", ""]
        if os.path.exists(paper_png):
            os.remove(paper_png)
    mark = {paper_k: "the paper's state (drawn)"} if paper_k is not None else {}
    s += ["Every distinct minimum in the arclength gauge (JSON summary):", "", arc_minima_table(minima, js, mark), ""]
    if js.get("failed_starts"):
        s += [f"{len(js['failed_starts'])} start(s) did not converge: "
              + ", ".join(f"{m['start']} ({m['tao_reason']})" for m in js["failed_starts"]) + ".", ""]
    return s, cell


md = ["# Gallery: the paper's pictured states, as nemamorph finds them", "",
      "Generated by `scripts/gallery.sh` (do not edit by hand; it needs `build/nemamorph` and takes a few",
      "minutes on two cores): each single-scene options file is solved with",
      f"`nemamorph solve -options_file options/<panel>.opts -tao_type bnls -n {N}` from every default start, the",
      "answer (the lowest converged minimum) is drawn with `scripts/plot_surface.py --profile`, and where that",
      "is not the state the paper pictures, the paper's state (the lowest minimum of the matching kind) is",
      "drawn as well. The surface is coloured by Gaussian curvature (blue negative, red positive, symmetric",
      "limits at the 98th area-weighted percentile of |K|: the core, where K ~ 1/r², is clipped); black segments",
      "are the director n = cos ψ e_s + sin ψ e_θ. The right-hand panel is the profile ζ(r) (red) with the",
      "director as dashes of length ∝ cos ψ (a dot is a vortex, ψ = π/2), as in the paper's Fig. 1a.",
      "", "Labels follow docs/model.md (“State labels”): the director part names ψ at the core node (Δ) and at",
      "the edge, so a state whose ψ changes inside the membrane but returns to the same value at both ends",
      "keeps a one-word label (see the ψ range given for each state).", ""]
summary_rows = ["| panel | paper | nemamorph's lowest state | paper's state found | arclength gauge: lowest state, largest angle, F against Monge |",
                "|---|---|---|---|---|"]
sections = []

for p in PANELS:
    spec = PAPER[p]
    js = json.load(open(os.path.join(TMP, p + ".json")))
    h5 = os.path.join(TMP, p + ".h5")
    minima = js["minima"]
    with h5py.File(h5, "r") as f:  # the HDF5 minima are the JSON minima, in the same order
        for k, m in enumerate(minima):
            e = float(f[f"minima/{k}"].attrs["energy"])
            assert abs(e - m["energy"]) <= 1e-9 * abs(m["energy"]), (p, k, e, m["energy"])
    png = os.path.join(ROOT, "docs", "figures", p + ".png")
    render(h5, png)
    answer = minima[0] if minima else None
    paper_k = None
    if answer is not None and not matches(answer, spec):
        paper_k = next((k for k, m in enumerate(minima) if matches(m, spec)), None)
    paper_png = os.path.join(ROOT, "docs", "figures", p + "-paper.png")
    if paper_k is not None:
        render(h5, paper_png, paper_k)
    elif os.path.exists(paper_png):
        os.remove(paper_png)  # drawn again below when the paper's state is a saddle

    s = [f'<a id="{p}"></a>', "", f"## {spec['title']}", "", "| the paper | nemamorph |", "|---|---|"]
    if answer is None:
        ours = "no start converged"
    else:
        ours = (f"lowest state: **{answer['state']}**, ζ(0) = {answer['apex_height']:.4f}, F = {answer['energy']:.6f}"
                + (f" ({flags(answer)})" if flags(answer) else "") + f"; {len(minima)} distinct minim"
                + ("um" if len(minima) == 1 else "a") + f" and {len(js.get('saddles', []))} saddle(s) "
                + f"from {js['starts']} starts.<br>"
                + profile_facts(h5, "/state"))
    s.append(f"| {spec['caption']}<br>Parameters: {params_line(js)} | {ours} |")
    s.append("")
    if answer is not None and matches(answer, spec):
        verdict = "the lowest state"
        s.append("The lowest state is of the kind the paper pictures.")
    elif paper_k is not None:
        m = minima[paper_k]
        verdict = f"minimum #{paper_k} (ΔF = +{m['energy'] - answer['energy']:.4f})"
        s.append(f"**Differs from the paper's picture:** nemamorph's lowest state is the {answer['state']} "
                 f"(ζ(0) = {answer['apex_height']:.4f}); the state the paper pictures is minimum #{paper_k}, "
                 f"the {m['state']}, ζ(0) = {m['apex_height']:.4f}, F = {m['energy']:.6f}, "
                 f"{m['energy'] - answer['energy']:.4f} above the lowest. Both are shown.")
    else:
        verdict = "not found"
        s.append("**Differs from the paper's picture:** no minimum of the kind the paper pictures "
                 f"(label matching `{spec['want']}`, apex up) was found from the default starts.")
    saddles = [m for m in js.get("saddles", []) if matches(m, spec)]
    saddle_k = None
    if saddles and paper_k is None and not (answer is not None and matches(answer, spec)):
        saddle_k = js["saddles"].index(saddles[0])  # the JSON and HDF5 saddles share their order
        render(h5, paper_png, saddle=saddle_k)
    if saddles and not (answer is not None and matches(answer, spec)):
        verdict += "; as a saddle (drawn)" if paper_k is None else ""
        s.append("")
        s.append("Stationary states of that kind that are saddles (a negative Hessian eigenvalue, so not "
                 "minima" + ("; the first is drawn below" if saddle_k is not None else "") + "): " + "; ".join(
                     f"{m['state']}, ζ(0) = {m['apex_height']:.4f}, F = {m['energy']:.6f}, "
                     f"λ_min = {m.get('lambda_min', float('nan')):.3g}" for m in saddles[:4])
                 + (f" (and {len(saddles) - 4} more)" if len(saddles) > 4 else "") + ".")
    if spec.get("remark"):
        s += ["", spec["remark"]]
    if answer is not None:
        s += [""] + caveats(h5, "/state", answer, minima)
    s += ["", f"![{p}: lowest state](figures/{p}.png)", ""]
    if paper_k is not None:
        s += [f"The paper's state, minimum #{paper_k}: {profile_facts(h5, f'/minima/{paper_k}')}."]
        s += caveats(h5, f"/minima/{paper_k}", minima[paper_k], minima)
        s += ["", f"![{p}: the paper's state, minimum #{paper_k}](figures/{p}-paper.png)", ""]
    if saddle_k is not None:
        s += [f"The paper's kind of state as found here, a saddle (saddle #{saddle_k}, λ_min = "
              f"{js['saddles'][saddle_k].get('lambda_min', float('nan')):.3g}): {profile_facts(h5, f'/saddles/{saddle_k}')}.",
              "", f"![{p}: the paper's kind of state, a saddle here](figures/{p}-paper.png)", ""]
    mark = {paper_k: "the paper's state (drawn)"} if paper_k is not None else {}
    s += ["Every distinct minimum (JSON summary):", "", minima_table(minima, mark), ""]
    if js.get("failed_starts"):
        s += [f"{len(js['failed_starts'])} start(s) did not converge: "
              + ", ".join(f"{m['start']} ({m['tao_reason']})" for m in js["failed_starts"]) + ".", ""]
    arc_cell = "-"
    if p in ARCLENGTH:
        lines, arc_cell = arclength_section(p, js)
        s += lines
    sections.append("\n".join(s))
    summary_rows.append(f"| [{p}](#{p}) | "
                        f"{spec['title'].split(': ', 1)[1]} | "
                        f"{answer['state'] if answer else '-'} | {verdict} | {arc_cell} |")

from concurrent.futures import ThreadPoolExecutor

with ThreadPoolExecutor(max_workers=max(1, JOBS)) as pool:
    list(pool.map(run_render, RENDERS))

md += summary_rows + ["", "The last column is filled for the panels whose Monge answer presses on the gauge's bound "
                       f"({', '.join(ARCLENGTH)}): they are solved again with `-gauge arclength` (issue 16), drawn "
                       "beside the Monge picture in their sections; “-”: not solved in that gauge. The arclength "
                       "solves use the default solver (BLMVM), not bnls: with `-tao_type bnls` at n = 400 two "
                       "ψ = 1.5 starts of each of Fig. 3d, 4c and 4e stop with DIVERGED_LS_FAILURE, and one start of "
                       "Fig. 3d takes 4363 iterations (28 s); the default converges every start, to the same "
                       "lowest states.", ""] + sections
with open(os.path.join(ROOT, "docs", "gallery.md"), "w") as f:
    f.write("\n".join(md))
print("gallery.sh: wrote docs/gallery.md and docs/figures/", file=sys.stderr)
EOF
