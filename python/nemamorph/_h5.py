"""Small helpers shared by the readers: attribute values as plain Python values, whatever
the writer's string type (fixed-length bytes or variable-length UTF-8) or shape (a
scalar or an array of one element)."""
import numpy as np


class FormatError(ValueError):
    """A file that is not the nemamorph file it was read as (missing group, dataset, or
    another format); the message names the file and what is wrong, in one line."""


def text(value):
    """A string attribute or dataset element as str (bytes decoded as UTF-8, the NUL
    padding of fixed-length strings removed)."""
    if isinstance(value, np.ndarray) and value.size == 1:
        value = value.reshape(-1)[0]
    if isinstance(value, (bytes, np.bytes_)):
        return bytes(value).decode("utf-8", "replace").rstrip("\x00")
    return str(value)


def is_text(value):
    return np.asarray(value).dtype.kind in "SUO"


def value(v):
    """An attribute as a Python scalar (str, int or float), or a list for a longer array."""
    if is_text(v):
        return text(v)
    a = np.asarray(v)
    if a.size == 1:
        return a.reshape(-1)[0].item()
    return a.tolist()


def attributes(obj):
    """Every attribute of an h5py object as {name: value}."""
    return {k: value(v) for k, v in obj.attrs.items()}


def strings(dataset):
    """A dataset of strings (fixed-length bytes or vlen str) as a numpy array of str."""
    return np.array([text(x) for x in dataset[()].reshape(-1)], dtype=str)


def column(dataset):
    """A dataset as a 1-D numpy array: strings as str, numbers in their own type."""
    if dataset.dtype.kind in "SUO":
        return strings(dataset)
    return np.asarray(dataset[()]).reshape(-1)


def reals(dataset):
    return np.asarray(dataset[()], dtype=float).reshape(-1)


def open_file(path, kind):
    """h5py.File(path) for reading, with a one-line FormatError for a missing or non-HDF5 file."""
    import os

    import h5py

    if not os.path.exists(path):
        raise FormatError("%s: no such file" % path)
    try:
        return h5py.File(path, "r")
    except OSError as e:
        raise FormatError("%s: not an HDF5 file (%s)" % (path, e))


def check_format(f, path, prefix, kind):
    fmt = text(f.attrs.get("format", "none"))
    if not fmt.startswith(prefix):
        raise FormatError("%s: not a nemamorph %s file (format %r)" % (path, kind, fmt))
    return fmt
