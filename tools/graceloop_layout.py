"""The declared layout of graceloop's HDF5 files, for the Python tools.

tools/layout.json is the output of `graceloop layout --json` (the declarations of
lib/io/layout.hpp), committed next to this module and installed with it; a CTest fails when
it is stale. A dataset is named by its kind and key, e.g. path("orbit", "height_m", "A")
gives /satellites/A/height_m: a renamed dataset changes here with its writer, a renamed key
fails with a KeyError instead of reading the wrong data.
"""
import json
import os

LAYOUT_JSON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "layout.json")

with open(LAYOUT_JSON, encoding="utf-8") as _f:
    LAYOUT = json.load(_f)

VERSION = LAYOUT["layout_version"]


def dataset(kind, key):
    """The declaration {path, units, shape, width, description} of dataset `key` of `kind`."""
    return LAYOUT["kinds"][kind]["datasets"][key]


def path(kind, key, sat=None):
    """The HDF5 path of dataset `key` of `kind`; `sat` fills {sat} (required exactly when the path repeats per satellite)."""
    p = dataset(kind, key)["path"]
    if ("{sat}" in p) != (sat is not None):
        raise ValueError(f"layout {kind}/{key}: {p} " + ("needs a satellite" if sat is None else "does not repeat per satellite"))
    return p.replace("{sat}", sat) if sat is not None else p


def attribute(kind, key, sat=None):
    """(object, name) of attribute `key` of `kind`."""
    a = LAYOUT["kinds"][kind]["attributes"][key]
    obj = a["object"].replace("{sat}", sat) if sat is not None else a["object"]
    return obj, a["name"]


def run_path(key, run_dir, scenario=None):
    """The path of run-directory entry `key` (lib/io/layout.hpp, layout::run) in `run_dir`;
    `scenario` names the scenario's folder (required exactly for the scenario's entries)."""
    r = LAYOUT["run_directory"][key]
    if (r["scope"] == "scenario") != (scenario is not None):
        raise ValueError(f"run directory {key}: {r['path']} " + ("needs a scenario" if scenario is None else "is not a scenario's"))
    return os.path.join(run_dir, scenario, r["path"]) if scenario is not None else os.path.join(run_dir, r["path"])
