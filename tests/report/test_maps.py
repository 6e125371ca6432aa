#!/usr/bin/python3
"""Maps of the recovered field's errors (tools/graceloop_report/maps.py, tools/gfr-maps).

Guards, each against a reference of its own:
  - Jekeli's Gaussian weights (the recursion) against the definition, the Legendre transform
    of the kernel W(psi) = b exp(-b (1 - cos psi)) / (1 - exp(-2b)) by numerical quadrature
    (scipy), for 300 and 500 km, to 1e-9 while the weights are above 1e-6; W_0 = 1;
  - the fully normalised Legendre functions against scipy.special.sph_harm (with its
    Condon-Shortley phase and 1/sqrt(4 pi) normalisation taken out) to degree 30;
  - the synthesis of one unit coefficient: its map is f_n P_nm cos(m lambda), and its
    area-weighted mean square over the sphere is f_n^2 (4 pi normalisation; 0.5 % on a 1 deg
    grid's quadrature);
  - the EWH factor at degree 10 against the value computed by hand from Wahr et al.'s eq. 14
    (R rho_e / (3 rho_w) 21 / (1 + k'_10), k'_10 = -0.069, GM 3.986004415e14, R 6378136.3 m:
    2.63514313e8 m);
  - the formal-error map against g^T Sigma g computed point by point for a random covariance;
  - tools/gfr-maps end to end on a synthetic gfr file with normals: the netCDF file (CF-1.8,
    lat/lon, one true and one formal grid per kind and radius) equals the module's values,
    the figure is a PNG, and without normals only the true-error grids are written.
Usage: test_maps.py TOOLS_DIR
"""
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np
from scipy import integrate, special

sys.path.insert(0, sys.argv[1])
import graceloop_layout as layout  # noqa: E402
from graceloop_report import maps  # noqa: E402

R = 6378136.3
GM = 3.986004415e14
FAILURES = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        FAILURES.append(what)


def weights_by_quadrature(radius_m, lmax):
    b = math.log(2.0) / (1.0 - math.cos(radius_m / R))
    kernel = lambda psi: b * math.exp(-b * (1 - math.cos(psi))) / (1 - math.exp(-2 * b))  # noqa: E731
    return np.array([integrate.quad(lambda psi: kernel(psi) * special.eval_legendre(n, math.cos(psi)) * math.sin(psi),
                                    0, math.pi, limit=400, points=[radius_m / R, 3 * radius_m / R])[0] for n in range(lmax + 1)])


def check_gaussian():
    for r_km in (300, 500):
        w = maps.gaussian_weights(r_km * 1e3, 90, R)
        q = weights_by_quadrature(r_km * 1e3, 90)
        big = q > 1e-6
        err = np.max(np.abs(w[big] - q[big]))
        check(w[0] == 1.0 and err < 1e-9, f"Gaussian {r_km} km: recursion against quadrature {err:.1e} over {big.sum()} degrees")
        check(np.all(np.diff(w[w > 0]) < 0) and np.all(w >= 0), f"Gaussian {r_km} km: weights decrease to 0")
    check(np.all(maps.gaussian_weights(0.0, 20, R) == 1.0), "radius 0: no filter")


def check_legendre():
    theta = np.radians(np.array([3.0, 37.5, 90.0, 121.0, 178.0]))
    p = maps.legendre(30, theta)
    worst = 0.0
    for n in range(31):
        for m in range(n + 1):
            y = special.sph_harm(m, n, 0.0, theta).real  # azimuth 0, polar theta
            ref = (-1) ** m * math.sqrt(4 * math.pi * (2 - (m == 0))) * y
            worst = max(worst, float(np.max(np.abs(p[n, m] - ref))))
    check(worst < 1e-11, f"Legendre to degree 30 against scipy's sph_harm: {worst:.1e}")


def check_synthesis():
    lat, lon = maps.grid(1.0)
    for n, m, which in ((2, 0, "C"), (7, 3, "C"), (12, 5, "S")):
        c, s = np.zeros((13, 13)), np.zeros((13, 13))
        (c if which == "C" else s)[n, m] = 1.0
        f = maps.degree_factors("geoid", 12, GM, R)
        g = maps.synthesis(c, s, f, lat, lon)
        p = maps.legendre(12, np.radians(90 - lat))[n, m]
        trig = np.cos(m * np.radians(lon)) if which == "C" else np.sin(m * np.radians(lon))
        exact = float(np.max(np.abs(g - R * np.outer(p, trig)))) / R
        wgt = np.cos(np.radians(lat))[:, None]
        ms = float(np.sum(g ** 2 * wgt) / np.sum(wgt * np.ones_like(g))) / R ** 2
        check(exact < 1e-12 and abs(ms - 1) < 5e-3, f"{which}_{n}_{m}: map f_n P_nm trig ({exact:.1e}), mean square {ms:.4f} of 1")
    ewh = maps.degree_factors("ewh", 10, GM, R)[10]
    check(abs(ewh / 2.63514313e8 - 1) < 1e-8, f"EWH factor at degree 10: {ewh:.8e} m against 2.63514313e8 by hand")


def check_formal():
    rng = np.random.default_rng(3)
    params = [(k, n, m) for n in range(2, 7) for m in range(n + 1) for k in (("C",) if m == 0 else ("C", "S"))]
    a = rng.standard_normal((len(params), len(params)))
    sigma = a @ a.T * 1e-20
    lat, lon = np.array([-61.5, 0.5, 44.5]), np.array([-170.5, 10.5, 99.5])
    f = maps.degree_factors("geoid", 6, GM, R) * maps.gaussian_weights(500e3, 6, R)
    got = maps.formal_map(sigma, params, f, lat, lon, band=2)
    p = maps.legendre(6, np.radians(90 - lat))
    worst = 0.0
    for i in range(len(lat)):
        for j in range(len(lon)):
            g = np.array([f[n] * p[n, m, i] * (math.cos(m * math.radians(lon[j])) if k == "C" else math.sin(m * math.radians(lon[j])))
                          for k, n, m in params])
            worst = max(worst, abs(got[i, j] - math.sqrt(g @ sigma @ g)) / math.sqrt(g @ sigma @ g))
    check(worst < 1e-12, f"formal map against g^T Sigma g point by point: {worst:.1e}")


def write_gfr(path, normals):
    L = 8
    ref_c, ref_s = np.zeros((L + 1, L + 1)), np.zeros((L + 1, L + 1))
    ref_c[2, 0] = -4.84e-4
    sol_c, sol_s = ref_c.copy(), ref_s.copy()
    sol_c[4, 2] += 2e-10
    sol_s[6, 3] -= 1e-10
    params = [f"{k}_{n}_{m}" for n in range(2, L + 1) for m in range(n + 1) for k in (("C",) if m == 0 else ("C", "S"))]
    with h5py.File(path, "w") as f:
        def put(key, value):
            f[layout.path("gfr", key)] = value
        put("solution_C", sol_c), put("solution_S", sol_s), put("reference_C", ref_c), put("reference_S", ref_s)
        put("sigma0", np.array([3e-11, 2e-11]))
        put("parameter_names", np.array([p.encode() for p in params]))
        for key, value in (("min_degree", 2), ("max_degree", L), ("gm_m3_s2", GM), ("radius_m", R)):
            obj, name = layout.attribute("gfr", key)
            f.require_group(obj).attrs[name] = value
        if normals:
            put("normals_N", np.triu(np.diag(np.linspace(1e20, 4e20, len(params)))))
    return params


def check_cli(tools):
    import netCDF4
    with tempfile.TemporaryDirectory() as tmp:
        gfr = os.path.join(tmp, "gfr.h5")
        params = write_gfr(gfr, True)
        out, png = os.path.join(tmp, "maps.nc"), os.path.join(tmp, "maps.png")
        r = subprocess.run([sys.executable, os.path.join(tools, "gfr-maps"), gfr, "-o", out, "--radius-km", "500", "--step-deg", "2",
                            "--png", png], capture_output=True, text=True)
        print(r.stdout, r.stderr)
        check(r.returncode == 0, f"gfr-maps exit {r.returncode}")
        with netCDF4.Dataset(out) as nc:
            names = sorted(v for v in nc.variables if v not in ("lat", "lon"))
            check(nc.Conventions == "CF-1.8" and nc["lat"].units == "degrees_north" and len(nc["lon"]) == 180,
                  f"netCDF: CF-1.8, lat/lon ({len(nc['lat'])} x {len(nc['lon'])})")
            check(names == ["formal_ewh_500km", "formal_geoid_500km", "true_ewh_500km", "true_geoid_500km"], f"netCDF grids {names}")
            lat, lon = nc["lat"][:], nc["lon"][:]
            dc, ds = np.zeros((9, 9)), np.zeros((9, 9))
            dc[4, 2], ds[6, 3] = 2e-10, -1e-10
            f = maps.gaussian_weights(500e3, 8, R) * maps.degree_factors("geoid", 8, GM, R)
            want = maps.synthesis(dc, ds, f, lat, lon)
            check(np.allclose(nc["true_geoid_500km"][:], want, rtol=1e-12, atol=0), "true geoid grid: the module's synthesis")
            sigma = 2e-11 ** 2 / np.linspace(1e20, 4e20, len(params))
            formal = maps.formal_map(np.diag(sigma), maps.parameter_index(params), f, lat, lon)
            check(np.allclose(nc["formal_geoid_500km"][:], formal, rtol=1e-9, atol=0), "formal geoid grid: sigma0^2 N^-1 of the last iteration")
        with open(png, "rb") as fh:
            check(fh.read(8) == b"\x89PNG\r\n\x1a\n", "the figure is a PNG")
        write_gfr(gfr, False)
        r = subprocess.run([sys.executable, os.path.join(tools, "gfr-maps"), gfr, "-o", out], capture_output=True, text=True)
        with netCDF4.Dataset(out) as nc:
            names = sorted(v for v in nc.variables if v.startswith(("true", "formal")))
        check(r.returncode == 0 and all(n.startswith("true") for n in names) and "no formal-error maps" in r.stdout,
              f"without normals: true-error grids only ({names})")


check_gaussian()
check_legendre()
check_synthesis()
check_formal()
check_cli(sys.argv[1])
print(f"maps test: {len(FAILURES)} failed")
sys.exit(1 if FAILURES else 0)
