"""Compares graceloop's Welch output with scipy.signal.welch on the same series (reference:
scipy, a second implementation). Fails unless every PSD value agrees to 1e-6 relative."""
import os
import sys

import h5py
import numpy as np
from scipy import signal

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import graceloop_layout as layout  # noqa: E402

series_file, spectrum_file, name, nperseg, noverlap = sys.argv[1:6]
with h5py.File(series_file) as f:
    x = f[name][...]
    dt = f[name].attrs[layout.attribute("noise", "sampling_s")[1]]
with h5py.File(spectrum_file) as f:
    freq = f[layout.path("spectrum", "frequency_hz")][...]
    psd = f[layout.path("spectrum", "psd")][...]
x = x.reshape(len(x), -1)
psd = psd.reshape(len(freq), -1)
worst = 0.0
for c in range(x.shape[1]):
    fr, p = signal.welch(x[:, c], fs=1.0 / dt, window="hann", nperseg=int(nperseg), noverlap=int(noverlap),
                         detrend="constant", scaling="density", average="mean")
    assert np.allclose(fr, freq, rtol=1e-12, atol=0), "frequency axes differ"
    rel = np.abs(psd[1:, c] - p[1:]) / p[1:]
    worst = max(worst, rel.max())
print(f"{name}: max relative difference to scipy.signal.welch {worst:.2e}")
sys.exit(0 if worst < 1e-6 else 1)
