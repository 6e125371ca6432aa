"""The field's spectral conventions, per degree n, from fully normalized coefficient differences.

With s_n = sum_m (dC_nm^2 + dS_nm^2) (true errors: estimated minus reference; formal errors:
their sigmas; the reference signal: its coefficients):

  degree RMS per coefficient (graceloop's figures):   R sqrt(s_n / (2n + 1))
  degree amplitude (per degree, pyshtools' 'per_l'):   R sqrt(s_n)          [geoid height, m]
  gravity anomaly degree amplitude:                    GM/R^2 (n - 1) sqrt(s_n)   [m/s^2]
  equivalent water height degree amplitude:            R rho_e / (3 rho_w) (2n + 1)/(1 + k'_n) sqrt(s_n)   [m]
  cumulative (any of the amplitudes):                  sqrt(sum_{k <= n} a_k^2)

(Wahr, Molenaar & Bryan 1998, J. Geophys. Res. 103(B12):30205, eq. 14 for the water height;
Heiskanen & Moritz 1967, eq. 2-157 for gravity anomalies.) rho_w = 1000 kg/m^3, rho_e the
Earth's mean density 3 GM / (4 pi G R^3); the load Love numbers k'_n are Wahr et al.'s Table 1
(from Farrell 1972's Gutenberg-Bullen Earth), linear in n between its entries, and
k'_n ~ -1.4/n beyond 200.
"""
import math

import numpy as np

G_NEWTON = 6.67430e-11  # CODATA 2018 [m^3/(kg s^2)]
RHO_WATER = 1000.0      # [kg/m^3]

# Wahr et al. 1998, Table 1: degree n and k'_n.
LOAD_LOVE = ((0, 0.0), (1, 0.027), (2, -0.303), (3, -0.194), (4, -0.132), (5, -0.104), (6, -0.089), (7, -0.081),
             (8, -0.076), (9, -0.072), (10, -0.069), (12, -0.064), (15, -0.058), (20, -0.051), (30, -0.040),
             (40, -0.033), (50, -0.027), (70, -0.020), (100, -0.014), (150, -0.010), (200, -0.007))

CURVES = ("true_error", "formal_error", "reference")
COLUMNS = ("scenario", "curve", "degree", "geoid_rms_per_coefficient_m", "geoid_degree_amplitude_m",
           "geoid_cumulative_m", "gravity_anomaly_degree_amplitude_m_s2", "gravity_anomaly_cumulative_m_s2",
           "ewh_degree_amplitude_m", "ewh_cumulative_m")


def load_love(n):
    """k'_n of Wahr et al.'s Table 1, linearly interpolated; -1.4/n above degree 200."""
    if n > LOAD_LOVE[-1][0]:
        return -1.4 / n
    ns, ks = zip(*LOAD_LOVE)
    return float(np.interp(n, ns, ks))


def ewh_factors(lmax, gm, radius):
    """Per degree n = 0..lmax, the factor R rho_e / (3 rho_w) (2n + 1) / (1 + k'_n) that turns a
    fully normalised coefficient into equivalent water height [m] (Wahr et al. 1998, eq. 14)."""
    rho_e = 3 * gm / (4 * math.pi * G_NEWTON * radius ** 3)
    return np.array([radius * rho_e / (3 * RHO_WATER) * (2 * k + 1) / (1 + load_love(k)) for k in range(lmax + 1)])


def degree_sums(c, s, lmax):
    """s_n = sum_m (C_nm^2 + S_nm^2) of (L+1) x (L+1) [n][m] arrays, n = 0..lmax."""
    c, s = np.asarray(c, float), np.asarray(s, float)
    return np.array([float(np.sum(c[n, :n + 1] ** 2) + np.sum(s[n, :n + 1] ** 2)) for n in range(lmax + 1)])


def curves(sums, gm, radius):
    """Every convention of the module's docstring for one curve's s_n: a dict of arrays by
    COLUMNS' names (n = 0..L)."""
    n = np.arange(len(sums))
    root = np.sqrt(sums)
    ewh_factor = ewh_factors(len(sums) - 1, gm, radius)
    amplitude = radius * root
    anomaly = gm / radius ** 2 * np.abs(n - 1) * root
    ewh = ewh_factor * root
    cumulative = lambda a: np.sqrt(np.cumsum(a ** 2))  # noqa: E731
    return {"degree": n, "geoid_rms_per_coefficient_m": radius * np.sqrt(sums / (2 * n + 1)),
            "geoid_degree_amplitude_m": amplitude, "geoid_cumulative_m": cumulative(amplitude),
            "gravity_anomaly_degree_amplitude_m_s2": anomaly, "gravity_anomaly_cumulative_m_s2": cumulative(anomaly),
            "ewh_degree_amplitude_m": ewh, "ewh_cumulative_m": cumulative(ewh)}


def csv_text(scenarios):
    """degree_curves.csv: one line per scenario, curve and degree with every convention, for the
    scenarios whose gfr file holds the coefficient arrays."""
    lines = [",".join(COLUMNS)]
    for sc in scenarios:
        for curve, table in (sc.get("data", {}).get("gfr", {}).get("curves") or {}).items():
            for i, n in enumerate(table["degree"]):
                values = [f"{table[k][i]:.9e}" for k in COLUMNS[3:]]
                lines.append(",".join([sc["name"], curve, str(int(n))] + values))
    return "\n".join(lines) + "\n"
