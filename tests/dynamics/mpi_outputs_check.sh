#!/usr/bin/env bash
# Checks the outputs of `mpirun -np 2 graceloop orbit mpi_a.yaml mpi_b.yaml` (CTest fixture
# orbit_mpi): each rank's file is complete (root attribute complete = yes), names its
# scenario, has the 433 epochs 0, 10, ..., 4320 s of span_days 0.05 at output_step_s 10,
# finite values with positions at orbit radii; and its time and satellite datasets equal bit
# for bit those of a 1-process run of the same scenario file (mpi_b differs from mpi_a only by
# its name, so both equal the 1-process run of mpi_a).
# Usage: mpi_outputs_check.sh GRACELOOP PYTHON SCENARIO_DIR MPI_OUTPUT_DIR WORKDIR
set -euo pipefail
exe=$1 py=$2 src=$3 mpi=$4 work=$5
rm -rf "$work"
mkdir -p "$work"
"$exe" orbit "$src/mpi_a.yaml" -o "$work" >"$work/log" 2>&1 || { cat "$work/log"; exit 1; }
"$py" - "$work/mpi_a.orbit.h5" "$mpi/mpi_a.orbit.h5" "$mpi/mpi_b.orbit.h5" <<'PY'
import sys, h5py, numpy as np
serial_path, *rank_paths = sys.argv[1:]
def datasets(f):
    names = []
    f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) and n.split("/")[0] in ("time", "satellites") else None)
    return sorted(names)
with h5py.File(serial_path) as s:
    ref_names = datasets(s)
    assert len(ref_names) > 40, ref_names
    for path, name in zip(rank_paths, ("mpi_a", "mpi_b")):
        with h5py.File(path) as f:
            assert f.attrs["complete"] == b"yes", (path, f.attrs["complete"])
            assert f.attrs["scenario"] == name.encode(), (path, f.attrs["scenario"])
            t = f["time/t_tt_s"][...]
            assert np.array_equal(t, 10.0 * np.arange(433)), (path, t.shape, t[:3], t[-3:])
            assert datasets(f) == ref_names, (path, set(datasets(f)) ^ set(ref_names))
            for n in ref_names:
                x, y = f[n][...], s[n][...]
                assert np.all(np.isfinite(x)), f"{path}: {n} has non-finite values"
                assert x.shape == y.shape and x.tobytes() == y.tobytes(), f"{path}: {n} differs from the 1-process run"
            for sat in ("A", "B"):
                r = np.linalg.norm(f[f"satellites/{sat}/r_gcrf_m"][...], axis=1)
                assert r.min() > 6.6e6 and r.max() < 7.1e6, (path, sat, r.min(), r.max())
print(f"mpi outputs: 2 files, {len(ref_names)} datasets each, equal to the 1-process run")
PY
