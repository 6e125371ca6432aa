#!/usr/bin/python3
"""Damages a copy of an HDF5 file the way a careless user or a fault would (tests/faults).

  h5edit.py nan FILE DATASET FLAT_INDEX      set one value to NaN
  h5edit.py scale FILE DATASET FLAT_INDEX F  multiply one value by F
  h5edit.py attr FILE OBJECT NAME VALUE      set a string attribute
  h5edit.py delattr FILE OBJECT NAME         delete an attribute
  h5edit.py reseal FILE                      record the file's content checksum anew (as if
                                             graceloop had written it so: the cases of the
                                             checks behind the checksum)
"""
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import graceloop_layout as layout  # noqa: E402


def main(argv):
    op, path = argv[1], argv[2]
    with h5py.File(path, "r+") as f:
        if op in ("nan", "scale"):
            ds = f[argv[3]]
            flat = ds[...].reshape(-1)
            i = int(argv[4])
            old = flat[i]
            flat[i] = np.nan if op == "nan" else flat[i] * float(argv[5])
            if flat[i] == old:  # a damage that changes nothing would make its case pass untested
                raise SystemExit(f"h5edit.py: {argv[3]}[{i}] = {old!r} is not changed by {op}")
            ds[...] = flat.reshape(ds.shape)
        elif op == "attr":
            f[argv[3]].attrs[argv[4]] = np.bytes_(argv[5])
        elif op == "delattr":
            del f[argv[3]].attrs[argv[4]]
        elif op == "reseal":
            f.attrs[layout.CONTENT_ATTRIBUTE] = np.bytes_(layout.content_sha256(f))
        else:
            raise SystemExit(f"h5edit.py: unknown operation {op}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
