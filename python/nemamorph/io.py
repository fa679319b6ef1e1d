"""Readers of nemamorph's output files (layouts: docs/output.md, docs/sweep.md).

    read_solve(path)      the file of `nemamorph solve -output`
    read_stability(path)  the file of `nemamorph stability -output`
    read_sweep(path)      the file of `nemamorph sweep -sweep_output`
    read_journal(path)    a sweep's journal (JSON lines with checksums)
    read_surface(path)    the surface file of `solve -output_xdmf` (FILE.xmf or FILE.surface.h5)
    read(path)            any of the HDF5 files above, by its `format` attribute

Every reader reads the whole file into numpy arrays and plain Python values and closes
it. String attributes and datasets come back as str whether they were written as
fixed-length bytes or as variable-length UTF-8; attributes other than the ones a reader
names (units, descriptions) are kept in `attrs` and do no harm. A file that is not what
it was read as raises FormatError with one line naming the file.
"""
import json

import numpy as np

from ._h5 import FormatError, attributes, check_format, column, open_file, text

# the nodal fields every solve state has (length n + 1)
NODE_FIELDS = ("r", "zeta", "phi", "psi")


class Record:
    """Arrays and attributes of one HDF5 group. `rec.name` gives the array `name` if there
    is one, else the attribute; `rec[name]` likewise; `rec.arrays`, `rec.attrs` hold them."""

    def __init__(self, group_name, arrays, attrs):
        self.group = group_name
        self.arrays = arrays
        self.attrs = attrs

    def __getattr__(self, name):
        if name.startswith("__") or name in ("arrays", "attrs", "group"):
            raise AttributeError(name)
        try:
            return self[name]
        except KeyError:
            raise AttributeError("%s has no dataset or attribute %r" % (self.group, name)) from None

    def __getitem__(self, name):
        if name in self.arrays:
            return self.arrays[name]
        return self.attrs[name]

    def __contains__(self, name):
        return name in self.arrays or name in self.attrs

    def get(self, name, default=None):
        return self[name] if name in self else default

    def __repr__(self):
        return "<%s %s: %s>" % (type(self).__name__, self.group, ", ".join(sorted(self.arrays)))


class State(Record):
    """One state of a solve file: nodal arrays r, zeta, phi, psi (n + 1), cell arrays
    r_mid, H, K, the energy terms (n), and the attributes (energy, apex_height, state, ...)."""

    @property
    def n(self):
        return self.arrays["r"].size - 1

    @property
    def label(self):
        return self.attrs.get("state")


def _record(cls, f, name, path, need=()):
    if name not in f:
        raise FormatError("%s: no group %s" % (path, name))
    g = f[name]
    missing = [d for d in need if d not in g]
    if missing:
        raise FormatError("%s: group %s lacks dataset(s) %s" % (path, name, ", ".join(missing)))
    arrays = {k: column(g[k]) for k, v in g.items() if hasattr(v, "dtype")}
    return cls(name, arrays, attributes(g))


def _numbered(f, group):
    """The names /group/0, /group/1, ... in numeric order."""
    if group not in f:
        return []
    return ["/%s/%s" % (group, k) for k in sorted(f[group].keys(), key=int)]


def _check_state(s, path):
    n = s.n
    for d in NODE_FIELDS:
        if s.arrays[d].size != n + 1:
            raise FormatError("%s: %s/%s has %d values, expected %d" % (path, s.group, d, s.arrays[d].size, n + 1))
    for d in ("r_mid", "H", "K"):
        if d in s.arrays and s.arrays[d].size != n:
            raise FormatError("%s: %s/%s has %d values, expected %d" % (path, s.group, d, s.arrays[d].size, n))
    return s


class SolveFile:
    """`nemamorph solve -output`: `attrs` (root), `parameters` (dict), `minima` and
    `saddles` (lists of State, lowest energy first), `answer` (the State of /state, the
    lowest converged minimum), `path`, `format`."""

    def __init__(self, path):
        with open_file(path, "solve") as f:
            self.format = check_format(f, path, "nemamorph-solve-", "solve")
            self.path = path
            self.attrs = attributes(f)
            self.parameters = attributes(f["parameters"]) if "parameters" in f else {}
            state = lambda name: _check_state(_record(State, f, name, path, NODE_FIELDS), path)  # noqa: E731
            self.minima = [state(g) for g in _numbered(f, "minima")]
            self.saddles = [state(g) for g in _numbered(f, "saddles")]
            # /state is a group or a link to /minima/0: h5py resolves both
            self.answer = state("/state") if "state" in f else (self.minima[0] if self.minima else None)

    @property
    def n(self):
        return int(self.parameters["n"]) if "n" in self.parameters else self.answer.n

    def __repr__(self):
        return "<SolveFile %s: %d minima, %d saddles>" % (self.path, len(self.minima), len(self.saddles))


class Mode(Record):
    """One eigenvector of a stability file on the nodes: phi, psi; attributes lambda, block."""


class StabilityFile:
    """`nemamorph stability -output`: `attrs`, `parameters`, `stability` (a Record of
    /stability: r, phi, psi, eigenvalues, residuals, blocks; nconv, verdict, converged,
    lambda_min, coupling_norm), `modes` (list of Mode), `angular_modes` (with
    -stability_modes: a Record per m and block, its `eigenvalues` and attributes m, block,
    verdict, ...; by m, then block; [] without), and as shortcuts `r`, `phi`, `psi`,
    `eigenvalues`, `residuals`, `blocks` (int: 0 shape, 1 director, 2 mixed), `verdict`,
    `converged`, `lambda_min`."""

    def __init__(self, path):
        with open_file(path, "stability") as f:
            self.format = check_format(f, path, "nemamorph-stability-", "stability")
            self.path = path
            self.attrs = attributes(f)
            self.parameters = attributes(f["parameters"]) if "parameters" in f else {}
            self.stability = _record(Record, f, "/stability", path, ("r", "phi", "psi"))
            self.modes = [_record(Mode, f, g, path, ("phi", "psi")) for g in _numbered(f, "stability/modes")]
            # -stability_modes: one group per angular mode m and block (m<M>_<block>)
            angular = f["angular_modes"] if "angular_modes" in f else {}
            self.angular_modes = sorted((_record(Record, f, "/angular_modes/" + k, path, ("eigenvalues",)) for k in angular),
                                        key=lambda b: (int(b.attrs["m"]), str(b.attrs["block"])))
        st = self.stability
        self.r, self.phi, self.psi = (np.asarray(st.arrays[k], dtype=float) for k in ("r", "phi", "psi"))
        empty = np.zeros(0)
        self.eigenvalues = np.asarray(st.arrays.get("eigenvalues", empty), dtype=float)
        self.residuals = np.asarray(st.arrays.get("residuals", empty), dtype=float)
        self.blocks = np.asarray(st.arrays.get("blocks", empty)).astype(int)
        self.verdict = st.attrs.get("verdict")
        self.converged = bool(st.attrs.get("converged", 0))
        self.lambda_min = float(st.attrs.get("lambda_min", float("nan")))

    @property
    def n(self):
        return self.r.size - 1


class SweepFile:
    """`nemamorph sweep -sweep_output`: `attrs` (root: format, space, description, axis0,
    axis1, solve, ...), `parameters` (the base scene and options), `points` (dict of the
    /sweep datasets: one entry per point; strings as numpy str arrays), `minima` (dict of the
    /minima datasets, {} for an analytic sweep), `fields` (with -sweep_store_fields: {K: the
    State of point K's answer}, the points that have them; {} without). `space`, `kind`
    ("numeric", "analytic",
    "analytic_delta0"), `npoints`, `analytic`; `rows()` and `minima_of(p)`."""

    def __init__(self, path):
        with open_file(path, "sweep") as f:
            self.format = check_format(f, path, "nemamorph-sweep-", "sweep")
            if "sweep" not in f:
                raise FormatError("%s: not a nemamorph sweep file (format %r)" % (path, self.format))
            self.path = path
            self.attrs = attributes(f)
            self.parameters = attributes(f["parameters"]) if "parameters" in f else {}
            self.points = {k: column(v) for k, v in f["sweep"].items()}
            self.minima = {k: column(v) for k, v in f["minima"].items()} if "minima" in f else {}
            # -sweep_store_fields: the answer's state group of point K at /fields/K
            self.fields = {int(g.rsplit("/", 1)[1]): _check_state(_record(State, f, g, path, NODE_FIELDS), path) for g in _numbered(f, "fields")}
        self.space = self.attrs.get("space")
        self.kind = self.attrs.get("solve", "numeric")

    @property
    def analytic(self):
        return self.kind != "numeric"

    @property
    def npoints(self):
        return int(self.attrs["npoints"]) if "npoints" in self.attrs else len(self.points["axis0"])

    def __getitem__(self, key):
        return self.points[key]

    def __contains__(self, key):
        return key in self.points

    def rows(self):
        """The point indices of every row, in continuation order (from /sweep/row_start)."""
        rs = self.points["row_start"].astype(int)
        return [np.arange(rs[r], rs[r + 1]) for r in range(rs.size - 1)]

    def minima_of(self, p):
        """The minima of point p as a dict of arrays (lowest energy first)."""
        off = self.minima["offset"].astype(int)
        return {k: v[off[p]:off[p + 1]] for k, v in self.minima.items() if k != "offset"}

    def __repr__(self):
        return "<SweepFile %s: %s, %d points>" % (self.path, self.space, self.npoints)


# ---- the journal ----

FNV_OFFSET, FNV_PRIME = 0xCBF29CE484222325, 0x100000001B3
CHECK_KEY = b',"check":'


def fnv1a64(data):
    h = FNV_OFFSET
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


class Journal:
    """A sweep journal: `header` (dict: journal, fingerprint, points, rows, description,
    options), `writers` (list of {pid, host}), `records` (one dict per finished point, in
    file order; JSON null, a NaN, as None), `complete` (the end mark is there), `cut` (the
    last line had no line feed and was dropped, as nemamorph drops it)."""

    def __init__(self, path, verify=True):
        with open(path, "rb") as f:
            data = f.read()
        self.path = path
        lines = data.split(b"\n")
        self.cut = lines[-1] != b""
        lines = lines[:-1]  # a complete file ends in LF; a cut tail is dropped
        self.header, self.writers, self.records, self.complete = None, [], [], False
        for number, line in enumerate(lines, 1):
            obj = self._parse(line, number, verify)
            if number == 1:
                if "journal" not in obj:
                    raise FormatError("%s: line 1 is no journal header" % path)
                self.header = obj
            elif "writer" in obj:
                self.writers.append(obj["writer"])
            elif obj.get("complete"):
                self.complete = True
            elif "index" in obj:
                self.records.append(obj)
        if self.header is None:
            raise FormatError("%s: an empty journal" % path)

    def _parse(self, line, number, verify):
        at = line.rfind(CHECK_KEY)
        if at < 0:
            raise FormatError("%s: line %d has no checksum" % (self.path, number))
        try:
            obj = json.loads(line.decode("utf-8"))
        except ValueError as e:
            raise FormatError("%s: line %d is no JSON object (%s)" % (self.path, number, e))
        if verify and obj.get("check") != "%016x" % fnv1a64(line[:at]):
            raise FormatError("%s: line %d does not match its checksum" % (self.path, number))
        obj.pop("check", None)
        return obj

    @property
    def format(self):
        return self.header["journal"]

    def values(self, key):
        """A record field over the records as a float array (None, a NaN, as nan)."""
        return np.array([np.nan if r.get(key) is None else r[key] for r in self.records], dtype=float)


# ---- the XDMF surface ----

class Surface(Record):
    """The surface of `solve -output_xdmf`: geometry and director as (nodes, 3) arrays,
    K, H, zeta, phi, psi per node, connectivity (the quadrilaterals' node indices);
    attributes format, state, energy, nr, ntheta."""


def read_surface(path):
    """FILE.xmf (its heavy-data file FILE.surface.h5 is read) or FILE.surface.h5 itself."""
    if path.endswith(".xmf"):
        path = path[: -len(".xmf")] + ".surface.h5"
    with open_file(path, "surface") as f:
        check_format(f, path, "nemamorph-surface-", "surface")
        arrays = {k: column(v) for k, v in f.items() if hasattr(v, "dtype")}
        attrs = attributes(f)
    for k, width in (("geometry", 3), ("director", 3), ("connectivity", 4)):
        if k in arrays:
            arrays[k] = arrays[k].reshape(-1, width)
    return Surface("/", arrays, attrs)


def read_solve(path):
    return SolveFile(path)


def read_stability(path):
    return StabilityFile(path)


def read_sweep(path):
    return SweepFile(path)


def read_journal(path, verify=True):
    """verify: check every line's FNV-1a 64 checksum (FormatError on a mismatch)."""
    return Journal(path, verify)


def read(path):
    """Any nemamorph HDF5 output file, by its root attribute `format`."""
    with open_file(path, "nemamorph") as f:
        fmt = text(f.attrs.get("format", "none"))
    for prefix, reader in (("nemamorph-solve-", read_solve), ("nemamorph-stability-", read_stability),
                           ("nemamorph-sweep-", read_sweep), ("nemamorph-surface-", read_surface)):
        if fmt.startswith(prefix):
            return reader(path)
    raise FormatError("%s: not a nemamorph output file (format %r)" % (path, fmt))
