"""Maps of a recovered field's errors: Gaussian-filtered grids of the true errors (estimated
minus reference coefficients) and of the formal errors propagated from the solution's
covariance, in geoid height and equivalent water height (EWH), written as netCDF (CF-1.8)
and drawn as map figures (tools/gfr-maps).

  geoid height   N(theta, lambda) = R sum_n W_n sum_m (dC_nm cos m lambda + dS_nm sin m lambda) P_nm(cos theta)
  EWH            the same with R rho_e / (3 rho_w) (2n + 1) / (1 + k'_n) for R (spectra.py:
                 Wahr, Molenaar & Bryan 1998, eq. 14, k'_n of their Table 1)
  formal error   sigma(theta, lambda) = sqrt(g^T Sigma g), g the map's synthesis row, Sigma =
                 sigma0^2 N^-1 of the last iteration (the gfr file's /normals: write_normals)

P_nm are fully normalised (4 pi) associated Legendre functions without the Condon-Shortley
phase, by the standard column recursion (e.g. Holmes & Featherstone 2002, eqs. 11-13), exact
to round-off to d/o ~1500 on a grid that avoids the poles. W_n are Jekeli's Gaussian weights
(Jekeli 1981, OSU report 327; the recursion as in Wahr et al. 1998, eqs. 32-34) for an
averaging radius r (the distance on the sphere where the weight falls to half):
b = ln 2 / (1 - cos(r / R)), W_0 = 1, W_1 = (1 + e^-2b) / (1 - e^-2b) - 1 / b,
W_(n+1) = -(2n + 1) / b W_n + W_(n-1), normalised to W_0 = 1; the recursion loses accuracy
where W_n is tiny (small radii, high degrees), so it stops there (W_n < 1e-10 or no longer
decreasing) and the rest are 0.
"""
import math

import numpy as np

from . import spectra


def gaussian_weights(radius_m, lmax, earth_radius_m):
    """Jekeli's Gaussian weights W_0..W_lmax (W_0 = 1) for the averaging radius; all 1 for radius 0."""
    w = np.zeros(lmax + 1)
    if radius_m <= 0:
        return np.ones(lmax + 1)
    b = math.log(2.0) / (1.0 - math.cos(radius_m / earth_radius_m))
    w[0] = 1.0
    if lmax >= 1:
        w[1] = (1 + math.exp(-2 * b)) / (1 - math.exp(-2 * b)) - 1 / b
    for n in range(1, lmax):
        nxt = -(2 * n + 1) / b * w[n] + w[n - 1]
        if not (0 < nxt < w[n]) or nxt < 1e-10:  # the recursion's round-off has taken over
            break
        w[n + 1] = nxt
    return w


def legendre(lmax, colatitude_rad):
    """Fully normalised P_nm(cos theta) for n, m <= lmax at each colatitude: array [n, m, k]."""
    t = np.cos(colatitude_rad)
    u = np.sin(colatitude_rad)
    p = np.zeros((lmax + 1, lmax + 1, len(t)))
    p[0, 0] = 1.0
    for m in range(1, lmax + 1):  # the sectorials
        p[m, m] = (math.sqrt(3.0) if m == 1 else math.sqrt((2 * m + 1) / (2 * m))) * u * p[m - 1, m - 1]
    for m in range(0, lmax):
        p[m + 1, m] = math.sqrt(2 * m + 3) * t * p[m, m]
        for n in range(m + 2, lmax + 1):
            a = math.sqrt((2 * n - 1) * (2 * n + 1) / ((n - m) * (n + m)))
            b = math.sqrt((2 * n + 1) * (n + m - 1) * (n - m - 1) / ((n - m) * (n + m) * (2 * n - 3)))
            p[n, m] = a * t * p[n - 1, m] - b * p[n - 2, m]
    return p


def grid(step_deg):
    """Cell-centred latitudes (south to north) and longitudes (from -180) of a global grid [deg]."""
    lat = np.arange(-90 + step_deg / 2, 90, step_deg)
    lon = np.arange(-180 + step_deg / 2, 180, step_deg)
    return lat, lon


def degree_factors(kind, lmax, gm, radius):
    """Per degree, what turns a fully normalised coefficient into the map's unit: R (geoid height)
    or the EWH factor [m]."""
    return np.full(lmax + 1, radius) if kind == "geoid" else spectra.ewh_factors(lmax, gm, radius)


def synthesis(c, s, factors, lat_deg, lon_deg, p=None):
    """sum_n f_n sum_m (C_nm cos m lambda + S_nm sin m lambda) P_nm on the grid: array [lat, lon]."""
    lmax = c.shape[0] - 1
    p = legendre(lmax, np.radians(90 - lat_deg)) if p is None else p
    lam = np.radians(lon_deg)
    m = np.arange(lmax + 1)
    cos_m, sin_m = np.cos(np.outer(m, lam)), np.sin(np.outer(m, lam))
    # per order m: a_m(theta) = sum_n f_n C_nm P_nm(theta), then sum_m a_m cos + b_m sin
    fc = (factors[:, None] * np.tril(c))[:, :, None] * p
    fs = (factors[:, None] * np.tril(s))[:, :, None] * p
    a, b = fc.sum(axis=0), fs.sum(axis=0)  # [m, lat]
    return a.T @ cos_m + b.T @ sin_m


def parameter_index(names):
    """(kind, n, m) of each /parameters/names entry 'C_n_m' or 'S_n_m'."""
    out = []
    for raw in names:
        kind, n, m = (raw.decode() if isinstance(raw, bytes) else raw).split("_")
        out.append((kind, int(n), int(m)))
    return out


def formal_map(covariance, params, factors, lat_deg, lon_deg, p=None, band=None):
    """sqrt(g^T Sigma g) on the grid, g the synthesis row of each point over the parameters;
    `band` latitudes at a time (default: G's rows of a band within ~50 MB)."""
    lmax = max(n for _, n, _ in params)
    p = legendre(lmax, np.radians(90 - lat_deg)) if p is None else p
    lam = np.radians(lon_deg)
    out = np.zeros((len(lat_deg), len(lon_deg)))
    n_idx = np.array([n for _, n, _ in params])
    m_idx = np.array([m for _, _, m in params])
    is_c = np.array([k == "C" for k, _, _ in params])
    trig_c, trig_s = np.cos(np.outer(lam, m_idx)), np.sin(np.outer(lam, m_idx))  # [lon, P]
    trig = np.where(is_c[None, :], trig_c, trig_s)
    band = band or max(1, int(6e6 / (len(lon_deg) * len(params))))
    for i0 in range(0, len(lat_deg), band):  # a band of latitudes at a time: rows of G, then G Sigma
        rows = []
        for i in range(i0, min(i0 + band, len(lat_deg))):
            rows.append((factors[n_idx] * p[n_idx, m_idx, i])[None, :] * trig)  # [lon, P]
        g = np.concatenate(rows)
        variance = np.einsum("ij,ij->i", g @ covariance, g)
        out[i0:i0 + len(rows)] = np.sqrt(np.maximum(variance, 0)).reshape(len(rows), len(lon_deg))
    return out


def write_netcdf(path, lat, lon, fields, attributes):
    """A CF-1.8 netCDF-4 file of 2-D fields {name: (array [lat, lon], units, long_name)}, written
    to a temporary name and renamed when complete."""
    import os
    import netCDF4
    tmp = f"{path}.tmp{os.getpid()}"
    with netCDF4.Dataset(tmp, "w", format="NETCDF4") as nc:
        nc.Conventions = "CF-1.8"
        for k, v in attributes.items():
            setattr(nc, k, v)
        nc.createDimension("lat", len(lat))
        nc.createDimension("lon", len(lon))
        y = nc.createVariable("lat", "f8", ("lat",))
        y.units, y.standard_name, y.long_name = "degrees_north", "latitude", "latitude (cell centre)"
        y[:] = lat
        x = nc.createVariable("lon", "f8", ("lon",))
        x.units, x.standard_name, x.long_name = "degrees_east", "longitude", "longitude (cell centre)"
        x[:] = lon
        for name, (values, units, long_name) in fields.items():
            v = nc.createVariable(name, "f8", ("lat", "lon"), zlib=True)
            v.units, v.long_name = units, long_name
            v[:] = values
    os.replace(tmp, path)
