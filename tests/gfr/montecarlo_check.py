#!/usr/bin/python3
"""Checks a `graceloop montecarlo` summary against issue 12's acceptance (montecarlo_test.sh)."""
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import graceloop_layout as layout  # noqa: E402

PER_MODEL = ("degree", "true_geoid_height_m", "formal_geoid_height_m", "formal_over_true", "pooled_true_over_formal")


def main(path):
    failures = []
    with h5py.File(path, "r") as f:
        models = [m.decode() if isinstance(m, bytes) else m for m in f[layout.path("montecarlo", "models")][:]]
        res = {m: {k: f[layout.path("montecarlo", k, m)][:] for k in PER_MODEL} for m in models}
    deg = res[models[0]]["degree"].astype(int)
    band = deg >= 2
    for m in models:
        r = res[m]["formal_over_true"][band]
        pooled = float(res[m]["pooled_true_over_formal"][0])
        ok = r.min() >= 0.67 and r.max() <= 1.5 and 0.8 <= pooled <= 1.25
        print(f"{m}: formal/MC true {r.min():.3f} .. {r.max():.3f}, pooled RMS(true/formal) {pooled:.3f}: "
              + ("within" if ok else "outside") + " [0.67, 1.5] / [0.8, 1.25]")
        if m in ("welch", "budget") and not ok:
            failures.append(f"{m} formal errors do not tell the truth")
        if m == "paper" and ok:
            failures.append("paper passes the formal-error check: the test lost its power to fail")
    t = {m: res[m]["true_geoid_height_m"][band] for m in models}
    if "budget" in t:
        worst = float((t["welch"] / t["budget"]).max())
        print(f"welch / budget MC true error: max {worst:.3f} (bound 1.15)")
        if worst > 1.15:
            failures.append("welch is more than 1.15x budget's true errors")
    if "paper" in t:
        ratio = t["welch"] / t["paper"]
        print(f"welch / paper MC true error: max {ratio.max():.3f} (bound < 1)")
        if ratio.max() >= 1:
            failures.append("welch is not below paper's true errors at every degree")
    for fl in failures:
        print("FAIL:", fl)
    print("montecarlo check: ok" if not failures else "montecarlo check: FAILED")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
