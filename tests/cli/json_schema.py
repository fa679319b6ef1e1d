"""cli_json_schema: every -summary_format json summary validates against the JSON Schema
its "format" names (docs/schemas), the schemas are not vacuous, and the key tables of
docs/output.md name exactly the keys of the schemas, each printed by some scene.

Usage: json_schema.py NM_EXE SOURCE_DIR

- the scenes (n = 40, each well under a second): solve with minima and a saddle (Fig. 2d
  from flat and cone, psi 0), solve with -solve_richardson -solve_richardson_observed_order
  and a polished start on a clamped edge with a fixed edge phase, solve where no start
  converges with a prescribed phase, stability of the flat state with -stability_modes and
  of a solved state, threshold with one core radius, with two and -solve_richardson,
  threshold -threshold_scan, analytic with -bio_*, a numeric line sweep of 2 points and a
  closed-form simplex sweep; together they print every key of every schema; threshold
  (-fe_order 2), its scan (-quadrature midpoint) and the sweep (-fe_order 2) report the
  discretization they were given;
- each summary: "format" is nemamorph-X-summary-1, docs/schemas/X-summary.schema.json
  exists, is a valid draft 2020-12 schema and the summary validates against it;
  "nemamorph_version" is the version `nemamorph -version` prints, "command" the command;
- not vacuous: for every object of every summary, removing a key the schema requires
  there, adding an unknown key, and giving any key a value of another JSON type must each
  fail validation; and a few conditional keys: `slope` without `bc_slope clamped` (and
  the reverse), `primary_reason` without `polished`, `energy_4n` without the other 4n
  keys, `richardson` without `energy_2n`, a `by_core_radius` entry without its 2n keys
  under -solve_richardson, the modes keys without `modes`;
- docs/output.md: the first column of each table after a `<!-- json-keys: PATH -->` line
  names exactly the keys of the schemas at PATH (PATH "FORMAT", "FORMAT KEY" for an object
  member, "FORMAT KEY[]" for the objects of an array; "*" for the three keys every
  summary begins with, "* parameters" for the scene every summary has), every PATH of the
  schemas has its table, and every key of the schemas was printed by some scene;
  `parameters` and the three first keys are the same in every schema; each schema
  requires every key of each PATH but those docs/output.md calls optional (OPTIONAL).
"""
import copy
import json
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, run

try:
    import jsonschema
except ImportError:
    print("cli_json_schema: FAILED: python3-jsonschema is missing (scripts/install-deps.sh installs it)")
    sys.exit(1)

EXE, SRC = sys.argv[1], sys.argv[2]
SCHEMAS = os.path.join(SRC, "docs", "schemas")
OUTPUT_MD = os.path.join(SRC, "docs", "output.md")
FIG2D = ["-k1", "0.65", "-k2", "0.1", "-k3", "0.25"]
FIG2C = ["-options_file", os.path.join(SRC, "options", "fig2c.opts")]
FIGS1 = ["-options_file", os.path.join(SRC, "options", "figS1.opts")]
N = ["-n", "40"]
THRESHOLD = ["-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0"]
HEAD = ("format", "nemamorph_version", "command")
# the entries of these arrays share one schema (#/$defs/minimum) and one table
ALIASES = {"solve saddles[]": "solve minima[]", "solve failed_starts[]": "solve minima[]"}
# the keys docs/output.md says are printed only in some runs ("with ... only", "only
# when"); every other key of a PATH must be required by its schema
OPTIONAL = {
    "solve": {"energy_2n", "energy_extrapolated", "error_estimate", "richardson"},
    "solve minima[]": {"primary_reason", "modes_verdict", "modes_lambda_min", "modes_m_min", "modes_remark"},
    "solve richardson": {"energy_4n", "observed_order", "field_change_4n", "iterations_4n"},
    "* parameters": {"slope", "phase_edge", "phase"},
    "stability": {"core_model", "modes_state", "modes_verdict", "modes_converged", "modes_time", "modes"},
    "threshold": {"richardson_order", "status_2n", "critical_2n", "critical_extrapolated", "critical_error_estimate", "by_core_radius", "extrapolated_value",
                  "core_model", "critical_by_mode", "first_mode", "first_critical_value", "modes_converged"},
    "threshold by_core_radius[]": {"critical_2n", "critical_extrapolated", "critical_error_estimate"},
    "analytic": {"biological_estimate"},
    "sweep": {"core_model", "stability_modes", "modes_unstable"},
}


def scenes(tmp):
    """(name, command, argv, expected format, what the scene must show)"""
    sw = os.path.join(tmp, "sweep.h5")
    swa = os.path.join(tmp, "sweep_analytic.h5")
    return [
        ("solve minima and saddle", "solve", FIG2D + N + ["-starts", "flat,cone", "-start_phases", "0"], "solve",
         lambda d: len(d["minima"]) >= 1 and len(d["saddles"]) >= 1),
        ("solve richardson", "solve", FIG2C + N + ["-starts", "cone", "-start_phases", "0", "-tao_max_it", "5", "-solve_richardson", "-solve_richardson_observed_order",
                                                   "-bc_slope", "clamped", "-slope", "0", "-bc_phase", "fixed", "-phase_edge", "0"], "solve",
         lambda d: "energy_4n" in d["richardson"] and d["minima"][0]["polished"]),
        ("solve no start converges", "solve", N + ["-starts", "cone", "-start_phases", "0", "-tao_max_it", "1", "-solve_polish", "false", "-phase_mode", "prescribed", "-phase", "0.3"],
         "solve", lambda d: not d["minima"] and len(d["failed_starts"]) == 1),
        ("solve modes", "solve", FIG2C + N + ["-starts", "cone", "-start_phases", "0", "-stability_modes", "0:1"], "solve",
         lambda d: d["minima"] and d["minima"][0]["modes_m_min"] is not None and not d["minima"][0]["stable"]),
        ("stability flat modes", "stability", N + ["-stability_modes", "0,1"], "stability", lambda d: len(d["modes"]) >= 2),
        ("stability solved", "stability", N + ["-stability_state", "solved", "-starts", "cone", "-start_phases", "0"], "stability", lambda d: d["stability_state"] == "solved"),
        ("threshold", "threshold", THRESHOLD + N + ["-fe_order", "2"], "threshold", lambda d: d["converged"] and d["fe_order"] == 2),
        ("threshold radii richardson", "threshold", THRESHOLD + N + ["-threshold_core_radii", "1e-2,1e-4", "-solve_richardson", "-threshold_tol", "1e-12"], "threshold",
         lambda d: len(d["by_core_radius"]) == 2),
        ("threshold modes", "threshold", THRESHOLD + N + ["-stability_modes", "0:2"], "threshold", lambda d: len(d["critical_by_mode"]) == 3 and d["modes_converged"]),
        ("threshold scan", "threshold", THRESHOLD + N + ["-threshold_scan", "k1:0:1:3", "-quadrature", "midpoint"], "threshold-scan",
         lambda d: len(d["values"]) == 3 and d["quadrature"] == "midpoint"),
        ("analytic bio", "analytic", ["-bio_kB", "1", "-bio_sigma", "1", "-bio_k", "1", "-bio_h", "1", "-bio_R", "10"], "analytic", lambda d: "biological_estimate" in d),
        ("sweep", "sweep", N + ["-sweep_param", "k1", "-sweep_range", "0.3,0.5", "-sweep_points", "2", "-sweep_output", sw, "-sweep_quiet", "-fe_order", "2"], "sweep",
         lambda d: d["points"] == 2 and d["fe_order"] == 2),
        ("sweep modes", "sweep", FIG2C + N + ["-sweep_param", "k1", "-sweep_range", "0.4,0.5", "-sweep_points", "2", "-sweep_output", os.path.join(tmp, "sweep_modes.h5"), "-sweep_quiet", "-starts", "cone",
                                             "-start_phases", "0", "-stability_modes", "0:1"], "sweep", lambda d: d["modes_unstable"] == 2 and d["stable"] == 0),
        ("sweep analytic", "sweep", FIGS1 + ["-sweep_space", "simplex", "-sweep_step", "0.25", "-sweep_output", swa], "sweep-analytic", lambda d: d["points"] == 15),
    ]


def load_schema(kind):
    path = os.path.join(SCHEMAS, kind + "-summary.schema.json")
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def resolve(root, node):
    while "$ref" in node:
        node = root["$defs"][node["$ref"].split("/")[-1]]
    return node


def schema_keys(kind, root):
    """{PATH: set of keys} of one schema, and {PATH: set of the keys it requires}."""
    keys, required = {}, {}

    def walk(node, path):
        node = resolve(root, node)
        for key, sub in node.get("properties", {}).items():
            here = "*" if path == kind and key in HEAD else path
            keys.setdefault(here, set()).add(key)
            if key in node.get("required", []):
                required.setdefault(here, set()).add(key)
            sub = resolve(root, sub)
            if key == "parameters":
                walk(sub, "* parameters")
            elif sub.get("type") == "object" and "properties" in sub:
                walk(sub, path + " " + key)
            elif sub.get("type") == "array" and "items" in sub and "properties" in resolve(root, sub["items"]):
                name = ALIASES.get(path + " " + key + "[]", path + " " + key + "[]")
                walk(sub["items"], name)

    walk(root, kind)
    return keys, required


def printed_keys(kind, summary, schema_root, out):
    """Add the keys of a summary, by PATH, to out (objects the schema leaves open skipped)."""

    def walk(value, node, path):
        node = resolve(schema_root, node)
        if not isinstance(value, dict) or "properties" not in node:
            return
        for key, sub in value.items():
            here = "*" if path == kind and key in HEAD else path
            out.setdefault(here, set()).add(key)
            subschema = resolve(schema_root, node["properties"].get(key, {}))
            if key == "parameters":
                walk(sub, subschema, "* parameters")
            elif isinstance(sub, dict):
                walk(sub, subschema, path + " " + key)
            elif isinstance(sub, list) and "items" in subschema:
                name = ALIASES.get(path + " " + key + "[]", path + " " + key + "[]")
                for item in sub:
                    walk(item, subschema["items"], name)

    walk(summary, schema_root, kind)


def documented_keys(path):
    """{PATH: set of keys} from the tables after <!-- json-keys: PATH --> in docs/output.md,
    and the PATHs that have more than one table."""
    tables, twice, current, row = {}, [], None, 0
    for line in open(path, encoding="utf-8"):
        m = re.match(r"^<!-- json-keys: (.+?) -->\s*$", line)
        if m:
            current, row = m.group(1), 0
            if current in tables:
                twice.append(current)
            tables[current] = set()
            continue
        if current is None:
            continue
        if not line.startswith("|"):
            if row > 0:
                current = None
            continue
        row += 1
        if row <= 2:  # header and separator
            continue
        tables[current].update(re.findall(r"`([A-Za-z0-9_]+)`", line.split("|")[1]))
    return tables, twice


OTHER_TYPE = {str: 12345, bool: "yes", int: "12", float: "1.5", type(None): "null", list: {}, dict: []}


def mutants(value, node, root, where):
    """(description, mutated copy) of a summary: at every object the schema closes, each
    required key removed, an unknown key added, each key's value of another JSON type."""
    out = []

    def objects(v, node, where, trail):
        node = resolve(root, node)
        if isinstance(v, dict) and "properties" in node:
            yield trail, v, node, where
            for key, sub in v.items():
                subschema = resolve(root, node["properties"].get(key, {}))
                if isinstance(sub, dict):
                    yield from objects(sub, subschema, where + "." + key, trail + [key])
                elif isinstance(sub, list) and "items" in subschema:
                    for i, item in enumerate(sub):
                        yield from objects(item, subschema["items"], "%s.%s[%d]" % (where, key, i), trail + [key, i])

    for trail, obj, node, place in objects(value, node, where, []):
        def at(doc, trail=trail):  # the object in a copy of the summary
            for step in trail:
                doc = doc[step]
            return doc

        for key in obj:
            if key in node.get("required", []):
                doc = copy.deepcopy(value)
                del at(doc)[key]
                out.append(("%s without %s" % (place, key), doc))
            doc = copy.deepcopy(value)
            at(doc)[key] = OTHER_TYPE[type(obj[key])]
            out.append(("%s.%s of another type (%r)" % (place, key, OTHER_TYPE[type(obj[key])]), doc))
        doc = copy.deepcopy(value)
        at(doc)["no_such_key"] = 1
        out.append(("%s with an unknown key" % place, doc))
    return out


def conditional_mutants(kind, d):
    """(description, mutated copy) of the keys the schemas tie together."""
    out = []

    def mutant(text, change):
        doc = copy.deepcopy(d)
        change(doc)
        out.append((text, doc))

    p = d["parameters"]
    if p["bc_slope"] == "clamped":
        mutant("parameters: bc_slope clamped without slope", lambda x: x["parameters"].pop("slope"))
        mutant("parameters: slope with bc_slope free", lambda x: x["parameters"].update(bc_slope="free"))
    if p["bc_phase"] == "fixed":
        mutant("parameters: bc_phase fixed without phase_edge", lambda x: x["parameters"].pop("phase_edge"))
    if p["phase_mode"] == "prescribed":
        mutant("parameters: phase with phase_mode field", lambda x: x["parameters"].update(phase_mode="field"))
    if kind == "solve":
        if d["minima"] and d["minima"][0]["polished"]:
            mutant("minima[0]: polished without primary_reason", lambda x: x["minima"][0].pop("primary_reason"))
            mutant("minima[0]: primary_reason, not polished", lambda x: x["minima"][0].update(polished=False))
        if "richardson" in d:
            mutant("richardson without energy_2n", lambda x: x.pop("energy_2n"))
            mutant("energy_2n without richardson", lambda x: x.pop("richardson"))
            if "energy_4n" in d["richardson"]:
                mutant("richardson: observed_order without energy_4n", lambda x: x["richardson"].pop("energy_4n"))
    if kind == "solve" and d["minima"] and "modes_verdict" in d["minima"][0]:
        mutant("minima[0]: modes_verdict without modes_lambda_min", lambda x: x["minima"][0].pop("modes_lambda_min"))
        mutant("minima[0]: modes_m_min without modes_verdict", lambda x: x["minima"][0].pop("modes_verdict"))
    if kind == "threshold" and "richardson_order" in d and "by_core_radius" in d:
        mutant("by_core_radius[1] without critical_2n under -solve_richardson", lambda x: x["by_core_radius"][1].pop("critical_2n"))
        mutant("by_core_radius without extrapolated_value", lambda x: x.pop("extrapolated_value"))
    if kind == "sweep" and "stability_modes" in d:
        mutant("sweep: stability_modes without modes_unstable", lambda x: x.pop("modes_unstable"))
    if kind == "stability" and "modes" in d:
        mutant("modes_verdict without modes", lambda x: x.pop("modes"))
    return out


def main():
    chk = Checker("cli_json_schema")
    rc, so, se = run([EXE, "-version"])
    m = re.match(r"^nemamorph (\S+) ", so)
    chk.check(rc == 0 and m, "nemamorph -version prints its version: %r" % so)
    version = m.group(1) if m else None
    schemas, printed, covered = {}, {}, set()
    with TempDir("nm_json_schema_") as tmp:
        for name, command, argv, kind, shows in scenes(tmp):
            rc, so, se = run([EXE, command] + argv + ["-summary_format", "json"])
            if not chk.check(rc == 0, "%s: exit 0, got %d: %s" % (name, rc, se[-1500:])):
                continue
            try:
                d = json.loads(so)
            except ValueError as e:
                chk.check(False, "%s: stdout is one JSON object (%s): %r" % (name, e, so[:500]))
                continue
            fmt = d.get("format") if isinstance(d, dict) else None
            if not chk.check(fmt == "nemamorph-%s-summary-1" % kind, "%s: format is nemamorph-%s-summary-1: %r" % (name, kind, fmt)):
                continue
            chk.check(d.get("nemamorph_version") == version, "%s: nemamorph_version %r is -version's %r" % (name, d.get("nemamorph_version"), version))
            chk.check(d.get("command") == command, "%s: command %r" % (name, d.get("command")))
            if kind not in schemas:
                schemas[kind] = load_schema(kind)
                try:
                    jsonschema.Draft202012Validator.check_schema(schemas[kind])
                except jsonschema.SchemaError as e:
                    chk.check(False, "%s-summary.schema.json is a valid draft 2020-12 schema: %s" % (kind, e.message))
                    continue
            validator = jsonschema.Draft202012Validator(schemas[kind])
            errors = sorted(validator.iter_errors(d), key=lambda e: list(e.path))
            chk.check(not errors, "%s: validates against %s-summary.schema.json%s" % (name, kind, "".join("\n    %s: %s" % (list(e.path), e.message) for e in errors[:5])))
            chk.check(bool(shows(d)), "%s: the scene shows what it is for" % name)
            covered.add(kind)
            printed_keys(kind, d, schemas[kind], printed)
            cases = mutants(d, schemas[kind], schemas[kind], kind) + conditional_mutants(kind, d)
            passed = [text for text, doc in cases if validator.is_valid(doc)]
            chk.check(not passed, "%s: all %d mutated summaries fail validation%s" % (name, len(cases), "".join("\n    passed: " + t for t in passed[:8])))
    if chk.failures:
        chk.finish()

    files = sorted(f[: -len("-summary.schema.json")] for f in os.listdir(SCHEMAS) if f.endswith("-summary.schema.json"))
    chk.check(files == sorted(covered), "every schema of docs/schemas is checked by a scene: files %s, scenes %s" % (files, sorted(covered)))
    first = next(iter(schemas.values()))
    for kind, root in schemas.items():
        chk.check(root["$defs"]["parameters"] == first["$defs"]["parameters"], "%s: parameters as in the other schemas" % kind)
        chk.check({k: root["properties"][k] for k in HEAD if k != "format" and k != "command"} == {k: first["properties"][k] for k in HEAD if k != "format" and k != "command"},
                  "%s: nemamorph_version as in the other schemas" % kind)

    in_schemas = {}
    for kind, root in schemas.items():
        keys, required = schema_keys(kind, root)
        for path in keys:
            in_schemas.setdefault(path, set()).update(keys[path])
            want = keys[path] - OPTIONAL.get(path, set())
            got = required.get(path, set())
            chk.check(got == want, "%s-summary.schema.json %s: requires every key but the optional ones; not required %s, required but optional %s" % (kind, path, sorted(want - got), sorted(got - want)))
    docs, twice = documented_keys(OUTPUT_MD)
    chk.check(not twice, "docs/output.md has one table of each PATH; twice: %s" % twice)
    for path in sorted(set(in_schemas) | set(docs)):
        have, doc, seen = in_schemas.get(path, set()), docs.get(path), printed.get(path, set())
        if not chk.check(doc is not None, "docs/output.md has a table <!-- json-keys: %s --> (keys %s)" % (path, sorted(have))):
            continue
        chk.check(not have - doc, "docs/output.md %s: documents every key of the schemas; missing %s" % (path, sorted(have - doc)))
        chk.check(not doc - have, "docs/output.md %s: documents only keys of the schemas; not in them %s" % (path, sorted(doc - have)))
        chk.check(not have - seen, "%s: every key of the schemas printed by some scene; never printed %s" % (path, sorted(have - seen)))
        chk.check(not seen - have, "%s: every printed key is in the schemas; not in them %s" % (path, sorted(seen - have)))
    chk.finish()


if __name__ == "__main__":
    main()
