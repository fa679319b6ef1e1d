"""cli_yaml_options: examples/fig2c.yaml (-options_file_yaml) is options/fig2c.opts in
YAML: the same options and values, and the same answer.

Usage: yaml_options.py NM_EXE SOURCE_DIR

- the YAML file's keys and values are the .opts file's options and values (read
  independently: PyYAML for one, the option lines for the other);
- solve with either file prints the same JSON summary (wall-clock times aside);
- the nesting docs/options.md describes: "tao: {type: bnls, max_it: 7}" in a YAML file
  gives the summary of -tao_type bnls -tao_max_it 7 on the command line.
"""
import json
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import yaml
from cli_common import Checker, TempDir, run

EXE, SRC = sys.argv[1:3]
YAML = os.path.join(SRC, "examples", "fig2c.yaml")
OPTS = os.path.join(SRC, "options", "fig2c.opts")
c = Checker("cli_yaml_options")


def untimed(j):
    if isinstance(j, dict):
        return {k: untimed(v) for k, v in j.items() if not k.endswith("time")}
    if isinstance(j, list):
        return [untimed(v) for v in j]
    return j


def opts_file(path):
    out = {}
    for line in open(path, encoding="utf-8"):
        words = line.split("#", 1)[0].split()
        if words:
            out[words[0].lstrip("-")] = words[1] if len(words) > 1 else None
    return out


def solve(args, cwd):
    rc, out, err = run([EXE, "solve", "-summary_format", "json"] + args, cwd=cwd)
    if not c.check(rc == 0, "solve %s exits 0 (got %d): %s" % (" ".join(args), rc, err[-300:])):
        return None
    c.check(not err.strip(), "solve %s: nothing on stderr (no unused option): %r" % (" ".join(args), err[-300:]))
    return untimed(json.loads(out))


y = {k: str(v) for k, v in yaml.safe_load(open(YAML, encoding="utf-8")).items()}
o = opts_file(OPTS)
c.check(y == o, "the YAML file holds the .opts file's options and values: only in YAML %s, only in .opts %s" % (sorted(set(y.items()) - set(o.items())), sorted(set(o.items()) - set(y.items()))))

with TempDir("nm_yaml_") as tmp:
    a = solve(["-options_file", OPTS], tmp)
    b = solve(["-options_file_yaml", YAML], tmp)
    if a and b:
        c.check(a == b, "the same summary from both files (energy %r vs %r, state %r vs %r)" % (a.get("energy"), b.get("energy"), a.get("state"), b.get("state")))
        c.check(a.get("parameters", {}).get("k1") == 0.5, "the answer is Fig. 2c's scene (k1 = 0.5)")
    nested = os.path.join(tmp, "nested.yaml")
    with open(nested, "w") as f:
        f.write("n: 40\nstarts: flat\ntao:\n  type: bnls\n  max_it: 7\n")
    a = solve(["-options_file_yaml", nested], tmp)
    b = solve(["-n", "40", "-starts", "flat", "-tao_type", "bnls", "-tao_max_it", "7"], tmp)
    if a and b:
        c.check(a == b and a.get("tao_type") == "bnls", "a nested tao: mapping is the -tao_ prefix (tao_type %r, iterations %r vs %r)" % (a.get("tao_type"), a.get("iterations"), b.get("iterations")))
c.finish()
