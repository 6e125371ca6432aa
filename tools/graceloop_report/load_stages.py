"""Reading the stage files (lut, orbit, noise, gfr) into plain arrays, by the declared layout."""
import h5py
import numpy as np
import scipy.signal

import graceloop_layout as layout
import plot_gfr_degree_rms
import plot_lut

from . import spectra
from .decay import window_means


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def scalar(dataset):
    return float(np.asarray(dataset[()]).reshape(-1)[0])


def finite(f, name):
    """The dataset's values; a ValueError naming it and the first bad index when one is NaN or infinite."""
    v = f[name][:]
    bad = np.flatnonzero(~np.isfinite(np.asarray(v, dtype=float)))
    if bad.size:
        raise ValueError(f"dataset {name} has a non-finite value at index {int(bad[0])}")
    return v


def provenance(f, stage):
    """The provenance attributes of `stage`'s file (layout.every_file) and its wall time."""
    a = f.attrs
    out = {k: text(a.get(layout.every_file(k), "")) for k in ("graceloop_version", "git_commit", "config_sha256", "created_utc")}
    wall = layout.attribute(stage, "wall_time_s")[1]
    out["wall_time_s"] = float(a[wall]) if wall in a else None
    return out


def load_lut(path):
    t = plot_lut.load(path)
    return {"table": t}


def load_orbit(path):
    with h5py.File(path, "r") as f:
        def orbit(key, s=None):
            return layout.path("orbit", key, s)
        out = {"t_s": finite(f, orbit("t_tt_s")), "sat": {}}
        for s in ("A", "B"):
            area = finite(f, orbit("cross_section_area_m2", s))
            if orbit("r_gcrf_m", s) in f:
                finite(f, orbit("r_gcrf_m", s))
            mean = f[orbit("mean_cross_section_area_m2", s)]
            # FALLBACK: an empty mean_cross_section_area_m2 gives the mean of the area series.
            per_rev = mean_height_per_revolution(f, s, out["t_s"])
            if per_rev:  # the area's mean over the same revolution windows (the figure's thick line)
                a_int = np.concatenate([[0.0], np.cumsum(0.5 * (area[1:] + area[:-1]) * np.diff(out["t_s"]))])
                per_rev["mean_area_per_revolution_m2"] = window_means(out["t_s"], a_int, per_rev["windows"])
            out["sat"][s] = {"max_height_m": f[orbit("max_height_m", s)][:], "max_height_t_s": f[orbit("max_height_t_s", s)][:],
                             **per_rev, **load_platform(f, s, out["t_s"]),
                             "area_m2": area, "mean_area_m2": scalar(mean) if mean.size else float(area.mean()),
                             "c_d": scalar(f[orbit("c_d", s)]) if orbit("c_d", s) in f else None}
        out["distance"] = {k: f[orbit("distance_" + k)][:] for k in ("revolution_start_t_s", "min_m", "max_m")}
        out["config"] = text(f.attrs.get(layout.every_file("config"), ""))
        if orbit("r_gcrf_m", "A") in f and orbit("v_gcrf_m_s", "A") in f:  # the pair's orbit: A at the epoch
            r0, v0 = f[orbit("r_gcrf_m", "A")][0], f[orbit("v_gcrf_m_s", "A")][0]
            h = np.cross(r0, v0)
            out["inclination_deg"] = float(np.degrees(np.arccos(h[2] / np.linalg.norm(h))))
        out["mean_height_m"] = float(f[orbit("height_m", "A")][:].mean())
        epoch = layout.attribute("orbit", "epoch_utc")
        out["epoch_utc"] = text(f[epoch[0]].attrs[epoch[1]]) if epoch[1] in f[epoch[0]].attrs else None
    return out


def load_platform(f, s, t_s):
    """Satellite s's platform: {"platform": free | drag_compensated, and when compensated the
    thrust |F| [N], propellant used [kg] and power [W] series with their means}. FALLBACK: an
    orbit file without the platform attribute (written before drag compensation) is free."""
    obj, name = layout.attribute("orbit", "platform", s)
    mode = text(f[obj].attrs[name]) if obj in f and name in f[obj].attrs else "free"
    if mode == "free":
        return {"platform": mode}
    thrust = np.linalg.norm(finite(f, layout.path("orbit", "thrust_srf_N", s)), axis=1)
    used = finite(f, layout.path("orbit", "propellant_used_kg", s))
    power = finite(f, layout.path("orbit", "thruster_power_w", s))
    span = float(t_s[-1] - t_s[0]) if len(t_s) > 1 else 0.0
    return {"platform": mode, "thrust_N": thrust, "propellant_used_kg": used, "thruster_power_w": power,
            "mean_thrust_N": float(thrust.mean()), "mean_thruster_power_w": float(power.mean()),
            "propellant_kg_per_year": float(used[-1] / span * 365.25 * 86400.0) if span > 0 else None}


def mean_height_per_revolution(f, s, t_s):
    """{"mean_height_m", "mean_height_t_s"} per revolution from the orbit's height_m of
    satellite s and its revolution bounds, or {} when the file lacks them."""
    names = tuple(layout.path("orbit", k, s) for k in ("height_m", "revolution_start_t_s", "revolution_end_t_s"))
    if not all(n in f for n in names):
        return {}
    h, start, end = (f[n][:] for n in names)
    integral = np.concatenate([[0.0], np.cumsum(0.5 * (h[1:] + h[:-1]) * np.diff(t_s))])
    keep = (start >= t_s[0]) & (end <= t_s[-1]) & (end > start)
    windows = (start[keep], end[keep])
    return {"mean_height_m": window_means(t_s, integral, windows), "mean_height_t_s": 0.5 * (windows[0] + windows[1]),
            "height_t_s": t_s, "height_integral": integral, "windows": windows}


def welch_asd(x, dt_s):
    """One-sided ASD by Welch (Hann, 50 % overlap, mean removed); segments of the largest power
    of two <= N/4, at most 2^16 samples."""
    n = 2 ** int(np.floor(np.log2(max(len(x) // 4, 16))))
    f, p = scipy.signal.welch(x, fs=1.0 / dt_s, window="hann", nperseg=min(n, 2 ** 16), detrend="constant")
    return f[1:], np.sqrt(p[1:])


def load_noise(path):
    with h5py.File(path, "r") as f:
        lri = f[layout.path("noise", "lri")]
        sampling = layout.attribute("noise", "sampling_s")[1]
        # FALLBACK: the sampling of the LRI series, else the file's root attribute.
        dt = float(lri.attrs[sampling]) if sampling in lri.attrs else float(f.attrs[sampling])
        out = {"frequency_hz": f[layout.path("noise", "target_frequency_hz")][:], "sat": {},
               "lri_target": f[layout.path("noise", "target_lri")][:], "lri_welch": welch_asd(lri[:], dt)}
        for s in ("A", "B"):
            series = layout.path("noise", "accelerometer", s)
            axes = layout.path("noise", "target_accelerometer_axes", s)
            # FALLBACK: a noise file from before per-axis budgets has x's target only (every axis alike).
            out["sat"][s] = {"target": f[layout.path("noise", "target_accelerometer", s)][:],
                             "target_axes": f[axes][:] if axes in f else None,
                             "welch_x": welch_asd(f[series][:, 0], dt)}
    return out


SIGNAL = plot_gfr_degree_rms.SIGNAL_DATASET  # time-variable signal proxy, one value per degree 0..max


def load_gfr(path):
    with h5py.File(path, "r") as f:
        def gfr(key):
            return layout.path("gfr", key)

        def root(key):
            return layout.attribute("gfr", key)[1]
        year = layout.attribute("gfr", "signal_year")[1]
        formal = gfr("formal_geoid_height_m")
        stochastic = {"frequency_hz": "stochastic_frequency_hz", "model_asd": "model_asd", "residual_asd": "residual_asd",
                      "target_asd": "target_asd"}
        # FALLBACK: a gfr file from before the stochastic models has no stochastic_model: "paper".
        return {"degree": f[gfr("degree")][:].astype(int), "rms_m": finite(f, gfr("geoid_height_m")),
                "min_degree": int(f.attrs[root("min_degree")]), "max_degree": int(f.attrs[root("max_degree")]),
                "sigma0": [float(v) for v in np.atleast_1d(finite(f, gfr("sigma0")))],
                "formal_m": f[formal][:] if formal in f else None,
                "model": text(f.attrs.get(root("functional_model"), "")),
                "stochastic_model": text(f.attrs.get(root("stochastic_model"), "paper")),
                # FALLBACK: files from before truth and background, and before several pairs.
                "aliasing": text(f.attrs.get(root("aliasing"), "none")),
                "pairs": int(f.attrs.get(root("pairs"), 1)),
                "signal_m": finite(f, SIGNAL) if SIGNAL in f else None,
                "signal_year": float(f[SIGNAL].attrs[year]) if SIGNAL in f and year in f[SIGNAL].attrs else None,
                "stochastic": {k: f[gfr(key)][:] for k, key in stochastic.items() if gfr(key) in f},
                "curves": spectral_curves(f, gfr, root)}


def spectral_curves(f, gfr, root):
    """The true error, formal error and reference curves in every convention of spectra.py,
    from the coefficient arrays; None for a file without them (FALLBACK: synthetic or slimmed files)."""
    pairs = {"true_error": ("difference_C", "difference_S"), "formal_error": ("formal_C", "formal_S"),
             "reference": ("reference_C", "reference_S")}
    gm, radius = root("gm_m3_s2"), root("radius_m")
    if gm not in f.attrs or radius not in f.attrs:
        return None
    lmax = int(f.attrs[root("max_degree")])
    out = {}
    for curve, (c, s) in pairs.items():
        if gfr(c) in f and gfr(s) in f:
            sums = spectra.degree_sums(f[gfr(c)][:], f[gfr(s)][:], lmax)
            out[curve] = spectra.curves(sums, float(f.attrs[gm]), float(f.attrs[radius]))
    return out or None


def load_lifetime(path):
    """Per satellite: years, reason, the mean height per revolution and the sensitivity runs'
    years (graceloop lifetime's file: the satellites its settings ran, A, B or both);
    "years_all": every run's years, all its satellites."""
    out = {"sat": {}}
    with h5py.File(path, "r") as f:
        for s in ("A", "B"):
            def d(key):
                return f[layout.path("lifetime", key, s)][:]
            if layout.path("lifetime", "years", s) not in f:
                continue
            obj, name = layout.attribute("lifetime", "reason", s)
            out["sat"][s] = {"years": float(d("years")[0]), "reason": text(f[obj].attrs[name]),
                             "revolution_t_s": d("revolution_t_s"), "mean_height_m": d("mean_height_m"),
                             "sensitivity_years": d("sensitivity_years").tolist(),
                             "propellant_used_kg": float(d("propellant_used_kg")[0])}
    out["years_all"] = [y for x in out["sat"].values() for y in [x["years"]] + x["sensitivity_years"]]
    return out


LOADERS = {"lut": load_lut, "orbit": load_orbit, "noise": load_noise, "gfr": load_gfr, "lifetime": load_lifetime}
