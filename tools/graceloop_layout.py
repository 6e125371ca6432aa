"""The declared layout of graceloop's HDF5 files, for the Python tools.

tools/layout.json is the output of `graceloop layout --json` (the declarations of
lib/io/layout.hpp), committed next to this module and installed with it; a CTest fails when
it is stale. A dataset is named by its kind and key, e.g. path("orbit", "height_m", "A")
gives /satellites/A/height_m: a renamed dataset changes here with its writer, a renamed key
fails with a KeyError instead of reading the wrong data. A path's placeholder in braces
({sat}, {model}, {component}) is filled by the third argument. The attributes every file
carries (provenance, `complete`) are every_file(key).
"""
import re
import json
import os

LAYOUT_JSON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "layout.json")

with open(LAYOUT_JSON, encoding="utf-8") as _f:
    LAYOUT = json.load(_f)

VERSION = LAYOUT["layout_version"]


def dataset(kind, key):
    """The declaration {path, units, shape, width, description} of dataset `key` of `kind`."""
    return LAYOUT["kinds"][kind]["datasets"][key]


_PLACEHOLDER = re.compile(r"\{[^{}]*\}")


def _fill(p, at):
    return _PLACEHOLDER.sub(lambda _: at, p, count=1)


def path(kind, key, at=None):
    """The HDF5 path of dataset `key` of `kind`; `at` fills its placeholder ({sat}, {model},
    {component}, {pair}; required exactly when the path has one)."""
    p = dataset(kind, key)["path"]
    if bool(_PLACEHOLDER.search(p)) != (at is not None):
        raise ValueError(f"layout {kind}/{key}: {p} " + ("needs a value for its placeholder" if at is None else "does not repeat"))
    return _fill(p, at) if at is not None else p


def attribute(kind, key, at=None):
    """(object, name) of attribute `key` of `kind`; `at` fills a placeholder of the object."""
    a = LAYOUT["kinds"][kind]["attributes"][key]
    obj = _fill(a["object"], at) if at is not None else a["object"]
    return obj, a["name"]


def every_file(key):
    """The name of attribute `key` that every file carries (provenance, `complete`; on the root
    or, for units and description, on each dataset)."""
    return LAYOUT["every_file"]["attributes"][key]["name"]


COMPLETE_YES = LAYOUT["every_file"]["complete_yes"]


def run_path(key, run_dir, scenario=None):
    """The path of run-directory entry `key` (lib/io/layout.hpp, layout::run) in `run_dir`;
    `scenario` names the scenario's folder (required exactly for the scenario's entries)."""
    r = LAYOUT["run_directory"][key]
    if (r["scope"] == "scenario") != (scenario is not None):
        raise ValueError(f"run directory {key}: {r['path']} " + ("needs a scenario" if scenario is None else "is not a scenario's"))
    return os.path.join(run_dir, scenario, r["path"]) if scenario is not None else os.path.join(run_dir, r["path"])


# ---------------------------------------------------------------- content checksum

CONTENT_ATTRIBUTE = LAYOUT["content_attribute"]
_CONTENT_HEADER = b"graceloop content sha256 v1\n"
_UNHASHED_ROOT_ATTRIBUTES = (every_file("complete"), CONTENT_ATTRIBUTE)
_ROWS_PER_READ = 1 << 21  # values per read of a large dataset


def _extent(space):
    """'null', 'scalar' or the dimensions joined by 'x' (as lib/io/content.cpp writes them)."""
    import h5py
    kind = space.get_simple_extent_type()
    if kind == h5py.h5s.NULL:
        return "null"
    if kind == h5py.h5s.SCALAR:
        return "scalar"
    return "x".join(str(d) for d in space.shape)


def _kind(dtype):
    """The type word of the checksum: f<size>, i<size>, u<size>, s (any string) or raw<size>."""
    import h5py
    if h5py.check_string_dtype(dtype) is not None or dtype.kind in "SUO":
        return "s"
    if dtype.kind in "fiu":
        return f"{dtype.kind}{dtype.itemsize}"
    return f"raw{dtype.itemsize}"


def _value_bytes(kind, values):
    """The canonical bytes of an array of values: floats as little-endian binary64, integers as
    little-endian 64-bit, strings as LENGTH:BYTES each (up to a first NUL), other types raw."""
    import numpy as np
    a = np.asarray(values)
    if kind.startswith("f"):
        return np.ascontiguousarray(a, dtype="<f8").tobytes()
    if kind.startswith("i"):
        return np.ascontiguousarray(a, dtype="<i8").tobytes()
    if kind.startswith("u"):
        return np.ascontiguousarray(a, dtype="<u8").tobytes()
    if kind == "s":
        out = []
        for x in a.reshape(-1):
            b = x if isinstance(x, bytes) else str(x).encode()
            b = b.split(b"\0", 1)[0]
            out.append(str(len(b)).encode() + b":" + b)
        return b"".join(out)
    return np.ascontiguousarray(a).tobytes()


def content_sha256(f):
    """The content checksum of an open h5py.File, as graceloop records it in the root attribute
    CONTENT_ATTRIBUTE (lib/io/content.hpp): SHA-256 over every group, dataset (path, type,
    shape, values) and attribute (name, type, shape, value) in byte order of their paths and
    names; the root attributes `complete` and CONTENT_ATTRIBUTE themselves are left out."""
    import hashlib
    import h5py
    h = hashlib.sha256(_CONTENT_HEADER)
    paths = ["/"]
    f.visit(lambda name: paths.append("/" + name))
    for p in sorted(set(paths), key=lambda s: s.encode()):
        obj = f[p]
        if isinstance(obj, h5py.Dataset):
            kind, extent = _kind(obj.dtype), _extent(obj.id.get_space())
            h.update(b"dataset " + p.encode() + b"\n" + f"{kind} {extent}\n".encode())
            if extent == "scalar":
                h.update(_value_bytes(kind, obj[()]))
            elif extent != "null":
                row = obj.size // obj.shape[0] if obj.shape[0] else 1
                step = max(1, _ROWS_PER_READ // max(1, row))
                for i in range(0, obj.shape[0], step):
                    h.update(_value_bytes(kind, obj[i:i + step]))
        else:
            h.update(b"group " + p.encode() + b"\n")
        for name in sorted(obj.attrs.keys(), key=lambda s: s.encode()):
            if p == "/" and name in _UNHASHED_ROOT_ATTRIBUTES:
                continue
            aid = obj.attrs.get_id(name)
            kind, extent = _kind(aid.dtype), _extent(aid.get_space())
            h.update(b"attribute " + name.encode() + b"\n" + f"{kind} {extent}\n".encode())
            if extent != "null":
                h.update(_value_bytes(kind, obj.attrs[name]))
    return h.hexdigest()


def content_problem(f):
    """None when the file's recorded checksum matches its content; otherwise what is wrong. A
    file without CONTENT_ATTRIBUTE (written before graceloop recorded one) gives 'no checksum'."""
    recorded = f.attrs.get(CONTENT_ATTRIBUTE)
    if recorded is None:
        return "no checksum"
    recorded = recorded.decode() if isinstance(recorded, bytes) else str(recorded)
    actual = content_sha256(f)
    if actual != recorded:
        return (f"content checksum does not match: the file was changed after it was written "
                f"(recorded {recorded[:12]}..., content {actual[:12]}...)")
    return None
