#!/usr/bin/python3
"""Test of tools/report.py on a synthetic run directory with known values.

What it guards: that the report's table reproduces numbers put into the stage files by
construction (analytic references, not a second run of the report's own code):
  * decay: satellite A's height falls linearly at a known rate (100, 130, 150, 200 m/day) over
    a 2-day span, so the decay is rate x 2 d exactly and the extra decay against standard is
    the difference of the rates x 2 d; satellite B adds a wiggle common to all scenarios, which
    must cancel in the extra decay; a 5 km once-per-revolution oscillation must average out of
    the mean height per revolution, and a 40 m jump of the modified shapes' per-revolution
    maximum (two nearly equal maxima) must not enter the decay;
  * mean area: the diagnostics' mean_cross_section_area_m2 (1.16, 1.32, 1.47 m^2, Leipner et al.'s);
  * degree RMS: geoid_height_m = 1e-3 / n^2 m, so 1e-5 m at degree 10 and 1e-3/900 m at 30;
    degrees 60 and 90 are above max_degree 40 and must be blank (null);
  * sigma0 per iteration and the wall times (root attribute wall_time_s, summed per scenario);
  * a partial run: one scenario lacks noise.h5 and one gfr.h5 is truncated: the report must
    still be written, name the missing and unreadable files, skip only what needs them, and
    exit 1 because of the unreadable file (a missing file alone is not an error);
  * the figures (PNG signature) and index.html (images, provenance strings) exist, and no
    temporary file is left; a run directory that does not exist gives exit code 1.
Usage: test_report.py path/to/tools/report.py
"""
import json
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

# The dataset names come from the declared layout next to the report (tools/layout.json, the
# output of `graceloop layout --json`), so that a renamed dataset cannot pass this test silently.
sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else __file__)))
import graceloop_layout as layout  # noqa: E402


def O(key, s=None):  # noqa: E743
    return layout.path("orbit", key, s)


def NZ(key, s=None):
    return layout.path("noise", key, s)


def G(key):
    return layout.path("gfr", key)


def G_ATTR(key):
    return layout.attribute("gfr", key)[1]

DAY = 86400.0
SPAN_DAYS = 2
SCENARIOS = {  # name: shape, c_D, area [m^2], decay rate of A [m/day], wall times or None
    "standard": ("standard", 2.25, 1.16, 100.0, {"lut": 1.0, "orbit": 12.5, "noise": 2.5, "gfr": 30.0}),
    "single_top": ("single_top", 3.0, 1.32, 130.0, None),
    "double_top": ("double_top", 3.0, 1.47, 150.0, None),
    "double_top_cd4.5": ("double_top", 4.5, 1.47, 200.0, None),
    "single_bottom": ("single_bottom", 3.0, 1.32, 120.0, None),  # its gfr.h5 is truncated below
    "double_bottom": ("double_bottom", 3.0, 1.47, 160.0, None),  # with double_top: the family "double"
}
# A second campaign with names that are not Leipner et al.'s, the first scenario the reference:
# families by the part before the first underscore (box_wide, box_tall: "box"; plate: other
# shapes), box_wide at two epochs (the 2009 one only in the orbit file), W = 1361 W/m^2 in the
# reference's scenario.yaml, and the time-variable signal proxy s_n = 1e-3/n m for n = 2..30
# (zero above; max_degree 40) against true errors e_n = k n m, so that e_n < s_n <=> n^2 < 1e-3/k:
SHAPES = {  # name: shape, c_D, area, decay rate, epoch in scenario.yaml, epoch of the orbit file, k or None
    "box": ("box", 2.25, 1.2, 100.0, "2008-01-08T00:00:00", "2008-01-08T00:00:00.000", 1e-6),  # n^2 < 1000: to 31
    "box_wide": ("box_wide", 2.25, 1.3, 110.0, "2008-01-08T00:00:00", "2008-01-08T00:00:00.000", 4e-6),  # to 15
    "box_tall": ("box_tall", 2.25, 1.4, 120.0, None, None, None),  # a gfr file without the proxy
    "plate": ("plate", 2.25, 1.5, 130.0, "2008-01-08T00:00:00", None, 1e-3),  # above the proxy at n = 2
    "box_wide_2009": ("box_wide", 2.25, 1.3, 110.0, None, "2009-01-08T00:00:00.000", 2e-6),  # to 22
}
SIGNAL_DEGREE = 30  # the proxy's last nonzero degree
SHAPES_FLUX_W_M2 = 1361.0
FAILURES = []
CHECKS = []


def check(condition, what):
    CHECKS.append(what)
    if not condition:
        FAILURES.append(what)
        print("FAIL:", what)


def close(a, b, what, rtol=1e-9):
    check(a is not None and abs(a - b) <= rtol * abs(b), f"{what}: {a} != {b}")


def provenance(f, stage, wall):
    for key, value in (("graceloop_version", "0.1.0"), ("git_commit", "synthetic-commit"),
                       ("config_sha256", f"sha-{stage}-0123456789abcdef"), ("config", "synthetic: true\n"),
                       ("complete", layout.COMPLETE_YES)):
        f.attrs[layout.every_file(key)] = value
    if wall is not None:
        f.attrs[layout.attribute(stage, "wall_time_s")[1]] = wall


def write_lut(path, shape, scale, wall):
    theta = np.radians(np.arange(0, 181, 30.0))
    phi = np.radians(np.arange(0, 360, 30.0))
    th, ph = np.meshgrid(theta, phi, indexing="ij")
    force = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), 1.0 + 0.5 * np.cos(th)], axis=-1) * scale
    with h5py.File(path, "w") as f:
        provenance(f, "lut", wall)
        def lut(key):
            return layout.path("lut", key)
        f.attrs[layout.attribute("lut", "shape_name")[1]] = shape
        f[lut("theta_rad")], f[lut("phi_rad")] = theta, phi
        f[lut("srp_force")] = force
        f[lut("drag_force")] = force
        f[lut("projected_area")] = np.linalg.norm(force, axis=-1)
        f[lut("triangles")] = np.array([[[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 0], [0, 1, 0], [0, 0, 1]]], float)
        f[lut("triangle_facet")] = np.array([0, 1])
        f[lut("facet_names")] = np.array([b"nadir", b"front"])


def revolutions():
    start = np.arange(0.0, SPAN_DAYS * DAY - 5400.0, 5400.0)
    return start, start + 2700.0


def write_orbit(path, cd, area, rate, wall, epoch=None):
    t = np.arange(0.0, SPAN_DAYS * DAY + 1.0, 60.0)
    start, t_max = revolutions()
    wiggle = 300.0 * np.sin(2 * np.pi * t_max / (0.7 * DAY))  # common to all scenarios (satellite B)
    with h5py.File(path, "w") as f:
        provenance(f, "orbit", wall)
        f[O("t_tt_s")] = t
        if epoch is not None:
            obj, name = layout.attribute("orbit", "epoch_utc")
            f[obj].attrs[name] = epoch
        for s in ("A", "B"):
            f[O("cross_section_area_m2", s)] = area + 0.05 * np.sin(2 * np.pi * t / 5400.0)
            f[O("c_d", s)] = np.array([cd])
            f[O("revolution_start_t_s", s)] = start
            f[O("revolution_end_t_s", s)] = start + 5400.0
            f[O("max_height_t_s", s)] = t_max
            h = 500e3 - rate * t_max / DAY + (wiggle if s == "B" else 0.0)
            # The per-revolution maximum of a modified shape jumps by 40 m (two nearly equal maxima
            # in a revolution): the decay is measured on the mean height, which must not see it.
            f[O("max_height_m", s)] = h + (40.0 * (t_max > DAY) if rate != 100.0 else 0.0)
            # Height along the orbit: the linear decay, B's common wiggle, and a 5 km oscillation
            # once per revolution that averages to zero over each revolution (60 s samples).
            wig_t = 300.0 * np.sin(2 * np.pi * t / (0.7 * DAY)) if s == "B" else 0.0
            f[O("height_m", s)] = 500e3 - rate * t / DAY + wig_t + 5e3 * np.sin(2 * np.pi * t / 5400.0)
            f[O("mean_cross_section_area_m2", s)] = np.array([area])
        f[O("distance_revolution_start_t_s")] = start
        f[O("distance_min_m")] = 220e3 + start / DAY * 100.0
        f[O("distance_max_m")] = 240e3 + start / DAY * 100.0


def write_noise(path, level, wall):
    rng = np.random.default_rng(1)
    n, dt = int(SPAN_DAYS * DAY / 5), 5.0
    freq = np.logspace(-5, -1, 50)
    with h5py.File(path, "w") as f:
        provenance(f, "noise", wall)
        sampling = layout.attribute("noise", "sampling_s")[1]
        f.attrs[sampling] = dt
        f[NZ("target_frequency_hz")] = freq
        lri = f.create_dataset(NZ("lri"), data=1e-12 * rng.standard_normal(n))
        lri.attrs[sampling] = dt
        f[NZ("target_lri")] = np.full(50, 1e-12 * np.sqrt(2 * dt))
        for s in ("A", "B"):
            f[NZ("accelerometer", s)] = level * rng.standard_normal((n, 3))
            f[NZ("target_accelerometer", s)] = np.full(50, level * np.sqrt(2 * dt))
            if s == "A":  # per-axis targets, y with a budget of its own (the report draws it dashed)
                f[NZ("target_accelerometer_axes", s)] = level * np.sqrt(2 * dt) * np.tile([1.0, 2.0, 1.0], (50, 1))


def proxy_signal(deg):
    return np.where((deg >= 2) & (deg <= SIGNAL_DEGREE), 1e-3 / np.maximum(deg, 1), 0.0)


RADIUS = 6378136.3


def write_gfr(path, factor, wall, k=None, year=None):
    """Degree RMS 1e-3 factor / n^2 m; with k, true errors k n m and the signal proxy s_n of `year`."""
    lmax = 40
    deg = np.arange(lmax + 1)
    rms = np.where(deg >= 2, 1e-3 * factor / np.maximum(deg, 1) ** 2, 0.0) if k is None else np.where(deg >= 2, k * deg, 0.0)
    with h5py.File(path, "w") as f:
        provenance(f, "gfr", wall)
        f.attrs[G_ATTR("min_degree")], f.attrs[G_ATTR("max_degree")] = 2, lmax
        f.attrs[G_ATTR("functional_model")] = "with_centrifugal"
        f[G("degree")] = deg
        f[G("geoid_height_m")] = rms
        f[G("formal_geoid_height_m")] = 2 * rms
        f[G("reference_geoid_height_m")] = np.where(deg >= 2, 1.0 / np.maximum(deg, 1), 0.0)
        f[G("sigma0")] = np.array([3e-11, 2.5e-11, 2.4e-11]) * factor
        f.attrs[G_ATTR("reference_field")] = "/somewhere/gravity/eigen-6s.gfc"
        # the coefficient arrays behind the curves: dC_n0 = rms_n sqrt(2n+1)/R and dS_n1 = the same,
        # so that sum_m = 2 rms_n^2 (2n+1)/R^2 and the per-coefficient RMS of degree_curves.csv is sqrt(2) rms_n
        f.attrs[G_ATTR("gm_m3_s2")], f.attrs[G_ATTR("radius_m")] = 3.986004415e14, RADIUS
        dc, ds = np.zeros((lmax + 1, lmax + 1)), np.zeros((lmax + 1, lmax + 1))
        dc[:, 0] = rms * np.sqrt(2 * deg + 1) / RADIUS
        ds[1:, 1] = dc[1:, 0]
        f[G("difference_C")], f[G("difference_S")] = dc, ds
        if k is not None:
            f[G("monthly_signal_geoid_height_m")] = proxy_signal(deg)
            f[G("monthly_signal_geoid_height_m")].attrs[G_ATTR("signal_year")] = float(year)


def write_scenario(run, i, name, shape, cd, area, rate, walls, noise=True, epoch=None, orbit_epoch=None, flux=None,
                   k=None):
    """One scenario's folder with the names the run directory's declaration gives
    (layout.run_path, lib/io/layout.hpp), the lut table where the lut stage puts it and its
    statement lut/tables.yaml; the first scenario also holds a stale table of its shape, newer
    than the stated one, which the report must not take."""
    def at(key):
        return layout.run_path(key, run, name)
    os.makedirs(os.path.dirname(at("lut_tables")))
    walls = walls or {}
    with open(at("scenario"), "w") as f:
        f.write(f"name: {name}\n" + (f"epoch_utc: \"{epoch}\"\n" if epoch else "") + f"span_days: {SPAN_DAYS}\n"
                f"output_step_s: 5\nsatellites:\n"
                f"  A: {{shape: ../shapes/{shape}.yaml, c_d: {cd}}}\n  B: {{shape: ../shapes/{shape}.yaml, c_d: {cd}}}\n"
                + (f"forces:\n  srp: {{enabled: true, flux_w_m2: {flux:g}, eclipse: cylindrical}}\n" if flux else ""))
    table = at("lut_table").replace("{shape}", shape).replace("{hash12}", f"{i:012x}")
    write_lut(table, shape, 1.0 + 0.1 * i, walls.get("lut"))
    with open(at("lut_tables"), "w") as f:
        f.write("satellites:\n" + "".join(f"  {s}: {{shape: /shapes/{shape}.yaml, table: {os.path.abspath(table)}, "
                                          f"identity: {i:064x}}}\n" for s in ("A", "B")))
    if i == 0:
        write_lut(at("lut_table").replace("{shape}", shape).replace("{hash12}", "f" * 12), shape, 9.0, walls.get("lut"))
    write_orbit(at("orbit"), cd, area, rate, walls.get("orbit"), orbit_epoch)
    if noise:
        write_noise(at("noise"), 1e-11 * (1 + i), walls.get("noise"))
    year = (epoch or orbit_epoch or "2008")[:4]
    write_gfr(at("gfr"), 1.0 + i, walls.get("gfr"), k, year)


def write_campaign(run, name, scenarios):
    with open(layout.run_path("campaign", run), "w") as f:
        f.write(f"name: {name}\nscenarios:\n" + "".join(f"  - configs/scenarios/{n}.yaml\n" for n in scenarios))


def build(run):
    write_campaign(run, "synthetic", SCENARIOS)
    for i, (name, (shape, cd, area, rate, walls)) in enumerate(SCENARIOS.items()):
        write_scenario(run, i, name, shape, cd, area, rate, walls, noise=name != "double_top_cd4.5")
    # a gfr file cut short (as after a crash outside io::Writer): unreadable, must be reported
    gfr = os.path.join(run, "single_bottom", "gfr.h5")
    with open(gfr, "rb") as f:
        head = f.read(800)
    with open(gfr, "wb") as f:
        f.write(head)


def build_shapes(run):
    write_campaign(run, "shapes", SHAPES)
    for i, (name, (shape, cd, area, rate, epoch, orbit_epoch, k)) in enumerate(SHAPES.items()):
        write_scenario(run, i, name, shape, cd, area, rate, None, epoch=epoch, orbit_epoch=orbit_epoch, k=k,
                       flux=SHAPES_FLUX_W_M2 if name == "box" else None)
    add_platform(layout.run_path("orbit", run, "plate"))
    write_lifetime(layout.run_path("lifetime", run, "plate"), LIFETIME)
    write_lifetime(layout.run_path("lifetime", run, "box_wide"), LIFETIME_B_ONLY)


# plate's satellite A is drag compensated: thrust 0.1 mN varying by 10 % once per revolution
# (32 whole revolutions: the mean is 0.1 mN), propellant used at 0.5 kg per year, power
# 15 W + 40 W/mN; B flies free.
THRUST_N, PROPELLANT_KG_PER_YEAR = 1e-4, 0.5


# plate's lifetime file: A lives 9.5 years (8.0 and 12.0 at c_D x 1.2 and 0.8) on 4.75 kg of
# propellant, B 10.0 (8.5, 12.5): the table gives the shorter, A's, its propellant (A is
# compensated) and the range over all runs, 8.0 to 12.5. box_wide's file has B alone
# (lifetime.satellites: [B]), 7.0 years (8.0, 6.0), free: no propellant in the table.
LIFETIME = {"A": (9.5, [12.0, 8.0], 4.75), "B": (10.0, [12.5, 8.5], 0.0)}
LIFETIME_B_ONLY = {"B": (7.0, [8.0, 6.0], 0.0)}


def write_lifetime(path, runs):
    with h5py.File(path, "w") as f:
        provenance(f, "lifetime", 3.0)
        for s, (years, sens, propellant) in runs.items():
            def L(key):
                return layout.path("lifetime", key, s)
            t = np.linspace(0.0, years * 365.25 * DAY, 50)
            f[L("revolution_t_s")] = t
            f[L("mean_height_m")] = 480e3 - 330e3 * t / t[-1]
            f[L("years")] = np.array([years])
            f[L("end_t_s")] = np.array([t[-1]])
            f[L("c_d")] = np.array([2.25])
            f[L("propellant_used_kg")] = np.array([propellant])
            f[L("mean_thrust_N")] = np.array([0.0])
            f[L("sensitivity_c_d_factor")] = np.array([0.8, 1.2])
            f[L("sensitivity_years")] = np.array(sens)
            obj, name = layout.attribute("lifetime", "reason", s)
            f.require_group(obj).attrs[name] = "floor"


def add_platform(path):
    with h5py.File(path, "a") as f:
        t = f[O("t_tt_s")][:]
        obj, name = layout.attribute("orbit", "platform", "A")
        f.require_group(obj).attrs[name] = "drag_compensated"
        thrust = np.zeros((len(t), 3))
        thrust[:, 0] = -THRUST_N * (1 + 0.1 * np.sin(2 * np.pi * t / 5400.0))  # SRF x against the flight
        f[O("thrust_srf_N", "A")] = thrust
        f[O("propellant_used_kg", "A")] = PROPELLANT_KG_PER_YEAR * t / (365.25 * DAY)
        f[O("thruster_power_w", "A")] = 15.0 + 4e4 * np.abs(thrust[:, 0])


def check_degree_curves(out):
    """degree_curves.csv (issue 23's spectral conventions): standard's true-error curve has the
    per-coefficient RMS sqrt(2) 1e-3/n^2 put into its arrays (write_gfr), the degree amplitude
    sqrt(2n+1) times it, the gravity anomaly GM/R^2 (n-1)/R times the geoid amplitude, the water
    height at degree 2 R rho_e/(3 rho_w) 5/(1 - 0.303)/R times it (rho_e = 3 GM/(4 pi G R^3),
    k'_2 = -0.303 of Wahr et al. 1998), the cumulative curves the running root sum of squares;
    the unreadable single_bottom has no lines."""
    import csv
    with open(os.path.join(out, "degree_curves.csv")) as f:
        rows = list(csv.DictReader(f))
    check(not [r for r in rows if r["scenario"] == "single_bottom"], "degree_curves.csv has the unreadable single_bottom")
    std = {int(r["degree"]): r for r in rows if r["scenario"] == "standard" and r["curve"] == "true_error"}
    check(sorted(std) == list(range(41)), f"standard's true-error degrees {sorted(std)[:3]}...")
    rho_e = 3 * 3.986004415e14 / (4 * np.pi * 6.67430e-11 * RADIUS ** 3)
    cumulative = 0.0
    for n in range(2, 41):
        r = {k: float(v) for k, v in std[n].items() if k not in ("scenario", "curve")}
        rms = np.sqrt(2) * 1e-3 / n ** 2
        close(r["geoid_rms_per_coefficient_m"], rms, f"degree {n}: per-coefficient RMS", 1e-8)
        close(r["geoid_degree_amplitude_m"], np.sqrt(2 * n + 1) * rms, f"degree {n}: degree amplitude", 1e-8)
        close(r["gravity_anomaly_degree_amplitude_m_s2"], 3.986004415e14 / RADIUS ** 3 * (n - 1) * r["geoid_degree_amplitude_m"],
              f"degree {n}: gravity anomaly", 1e-8)
        cumulative = np.hypot(cumulative, r["geoid_degree_amplitude_m"])
        close(r["geoid_cumulative_m"], cumulative, f"degree {n}: cumulative", 1e-8)
    ewh2 = RADIUS * rho_e / (3 * 1000.0) * 5 / (1 - 0.303) / RADIUS * float(std[2]["geoid_degree_amplitude_m"])
    close(float(std[2]["ewh_degree_amplitude_m"]), ewh2, "degree 2: equivalent water height", 1e-8)


def check_no_machine_path(tmp, out, summary, base):
    """summary.json and index.html name the run directory by its base name only."""
    check(summary["run_dir"] == base, f"run_dir {summary['run_dir']!r}, expected the base name {base!r}")
    for name in ("summary.json", "index.html", "summary.csv"):
        with open(os.path.join(out, name)) as f:
            check(tmp not in f.read(), f"{name} holds the machine path {tmp}")


def check_shapes(tmp, report):
    """The campaign with other names: grouping, epochs, W and the signal crossing (SHAPES)."""
    run, out = os.path.join(tmp, "shapes"), os.path.join(tmp, "shapes-report")
    os.makedirs(run)
    build_shapes(run)
    r = subprocess.run([sys.executable, report, run, "-o", out], capture_output=True, text=True)
    print(r.stdout, r.stderr)
    check(r.returncode == 0, f"shapes campaign: exit code {r.returncode}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    rows = {s["scenario"]: s for s in summary["scenarios"]}
    by_file = {f["file"]: f for f in summary["figures"]}
    check(summary["reference_scenario"] == "box", f"shapes: reference {summary['reference_scenario']}")
    degree_rms = {k: v["scenarios"] for k, v in by_file.items() if k.startswith("degree_rms_")}
    check(degree_rms == {"degree_rms_box.png": ["box", "box_wide", "box_tall"],
                         "degree_rms_other_shapes.png": ["box", "plate"],
                         "degree_rms_epochs.png": ["box_wide", "box_wide_2009"]}, f"shapes: degree-RMS figures {degree_rms}")
    for name in degree_rms:
        with open(os.path.join(out, name), "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"shapes: {name} is not a PNG")
    inapplicable = {f["file"] for f in summary["not_applicable_figures"]}
    check("degree_rms_cd_study.png" in inapplicable, f"shapes: not applicable {sorted(inapplicable)}")
    skipped = [f["file"] for f in summary["skipped_figures"]]
    check(skipped == ["stochastic_model.png"], f"shapes: skipped {skipped} (only the stochastic model: no /stochastic)")
    check(by_file.get("degree_rms_box.png", {}).get("signal_proxy_years") == [2008.0], "shapes: proxy year of degree_rms_box.png")
    check(by_file.get("degree_rms_epochs.png", {}).get("signal_proxy_years") == [2008.0, 2009.0], "shapes: proxy years of epochs")
    # the epoch: scenario.yaml, else the orbit file (box_wide_2009), else the default (box_tall)
    for name, epoch in (("box", "2008-01-08T00:00:00"), ("box_wide_2009", "2009-01-08T00:00:00"),
                        ("box_tall", "2008-01-08T00:00:00")):
        check(rows[name]["epoch_utc"] == epoch, f"shapes: {name} epoch {rows[name]['epoch_utc']}, expected {epoch}")
    check("epoch 2008-01-08" in rows["box_wide"]["label"] and "epoch 2009-01-08" in rows["box_wide_2009"]["label"],
          f"shapes: labels without the epoch: {rows['box_wide']['label']!r}, {rows['box_wide_2009']['label']!r}")
    # the platform: plate's A compensated (its thrust and propellant rate), everything else free
    plate = rows["plate"]
    check(plate["platform"] == "drag_compensated/free" and rows["box"]["platform"] == "free",
          f"shapes: platform {plate['platform']!r} / {rows['box']['platform']!r}")
    check(abs(plate["mean_thrust_A_N"] / THRUST_N - 1) < 1e-9 and plate["mean_thrust_B_N"] is None,
          f"shapes: plate's mean thrust {plate['mean_thrust_A_N']} N, expected {THRUST_N}")
    check(abs(plate["propellant_A_kg_per_year"] / PROPELLANT_KG_PER_YEAR - 1) < 1e-9,
          f"shapes: plate's propellant {plate['propellant_A_kg_per_year']} kg/yr, expected {PROPELLANT_KG_PER_YEAR}")
    check(by_file.get("platform.png", {}).get("scenarios") == ["plate"], f"shapes: platform.png {by_file.get('platform.png')}")
    # the lifetime: plate's file (A the shorter, the range over all runs), nobody else's
    check((plate["lifetime_years"], plate["lifetime_years_low"], plate["lifetime_years_high"], plate["lifetime_reason"],
           plate["lifetime_propellant_kg"]) == (9.5, 8.0, 12.5, "floor", 4.75) and rows["box"]["lifetime_years"] is None,
          f"shapes: plate's lifetime {plate['lifetime_years']} ({plate['lifetime_years_low']}-{plate['lifetime_years_high']}), "
          f"{plate['lifetime_propellant_kg']} kg")
    wide = rows["box_wide"]  # B alone in its file, free
    check((wide["lifetime_years"], wide["lifetime_years_low"], wide["lifetime_years_high"], wide["lifetime_propellant_kg"])
          == (7.0, 6.0, 8.0, None), f"shapes: box_wide's lifetime of B alone {wide['lifetime_years']} "
          f"({wide['lifetime_years_low']}-{wide['lifetime_years_high']}), {wide['lifetime_propellant_kg']} kg")
    check(by_file.get("lifetime.png", {}).get("scenarios") == ["box_wide", "plate"],
          f"shapes: lifetime.png {by_file.get('lifetime.png')}")
    check("epoch" not in rows["box"]["label"] and "epoch" not in rows["plate"]["label"],
          f"shapes: epoch in a label that needs none: {rows['box']['label']!r}")
    # crossing degrees (SHAPES): to 30 limited by the proxy, to 15 and 22 by the error, none for plate
    for name, degree, limit in (("box", SIGNAL_DEGREE, "proxy"), ("box_wide", 15, "error"),
                                ("box_wide_2009", 22, "error"), ("plate", None, "error"), ("box_tall", None, None)):
        row = rows[name]
        check(row["signal_crossing_degree"] == degree and row["signal_crossing_limit"] == limit
              and row["signal_crossing_limited_by_proxy"] == (None if limit is None else limit == "proxy"),
              f"shapes: {name} crossing {row['signal_crossing_degree']} ({row['signal_crossing_limit']}), "
              f"expected {degree} ({limit})")
    check(rows["box_wide_2009"]["signal_proxy_year"] == 2009.0, "shapes: proxy year of box_wide_2009")
    # W from the reference's scenario.yaml
    for name in ("srp_standard.png", "srp_differences.png"):
        fig = by_file.get(name, {})
        check(fig.get("solar_flux_w_m2") == SHAPES_FLUX_W_M2 and "W = 1361 W/m" in fig.get("title", "")
              and "1361" in fig.get("caption", "") and "forces.srp.flux_w_m2 of box/scenario.yaml" in fig.get("caption", ""),
              f"shapes: {name} without W = 1361 from box/scenario.yaml: {fig}")
    with open(os.path.join(out, "index.html")) as f:
        page = f.read()
    for needle in ["Reference scenario: <b>box</b>", "30, limited by the proxy (zero above 30) (proxy of 2008)", "W = 1361 W/m<sup>2</sup>",
                   '<img src="degree_rms_epochs.png"']:
        check(needle in page, f"shapes: index.html lacks {needle!r}")
    check_no_machine_path(tmp, out, summary, "shapes")
    # the proxy line itself: dash-dot over degrees 2..30 with the values of the file, labelled with the year
    sys.path.insert(0, os.path.dirname(os.path.abspath(report)))
    import matplotlib.pyplot as plt
    import plot_gfr_degree_rms
    fig, ax = plt.subplots()
    plot_gfr_degree_rms.draw_degree_rms(ax, [("box", os.path.join(run, "box", "gfr.h5"))])
    lines = [ln for ln in ax.get_lines() if "time-variable signal proxy" in ln.get_label()]
    deg = np.arange(2, SIGNAL_DEGREE + 1)
    check(len(lines) == 1 and np.array_equal(lines[0].get_xdata(), deg)
          and np.allclose(lines[0].get_ydata(), 1e-3 / deg, rtol=1e-12, atol=0) and lines[0].get_linestyle() == "-."
          and "EIGEN-6S" in lines[0].get_label() and "2008" in lines[0].get_label(),
          f"proxy line: {[(ln.get_label(), ln.get_xdata()) for ln in lines]}")
    ax.cla()
    plot_gfr_degree_rms.draw_degree_rms(ax, [("box_tall", os.path.join(run, "box_tall", "gfr.h5"))])
    check(not [ln for ln in ax.get_lines() if "proxy" in ln.get_label()], "a proxy line for a file without one")
    plt.close(fig)


def check_functions(report):
    """signal_crossing's cases not in the campaigns: error below the proxy up to max_degree."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(report)))
    from graceloop_report.table import signal_crossing  # the package report.py runs
    deg = np.arange(11)
    gfr = {"degree": deg, "rms_m": 1e-6 * deg, "min_degree": 2, "max_degree": 10, "signal_m": 1e-3 / np.maximum(deg, 1)}
    check(signal_crossing(gfr) == (10, "max_degree"), f"crossing to max_degree: {signal_crossing(gfr)}")
    gfr["rms_m"] = np.where(deg == 7, 1.0, 1e-6 * deg)  # error above the proxy at 7 only: stops at 6
    check(signal_crossing(gfr) == (6, "error"), f"crossing stops at 6: {signal_crossing(gfr)}")
    check(signal_crossing(dict(gfr, signal_m=None)) == (None, None), "no proxy: no crossing")


def main():
    report = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="graceloop-report-test-") as tmp:
        run, out = os.path.join(tmp, "run"), os.path.join(tmp, "run", "report")
        os.makedirs(run)
        build(run)
        r = subprocess.run([sys.executable, report, run, "-o", out, "--title", "synthetic test"],
                           capture_output=True, text=True)
        print(r.stdout, r.stderr)
        # the truncated gfr.h5 makes the exit code 1 (issue 16: no silent success), report still written
        check(r.returncode == 1, f"exit code {r.returncode}, expected 1 for the truncated gfr.h5")
        check("single_bottom/gfr.h5" in r.stderr, "the truncated gfr.h5 is not named on stderr")
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        rows = {s["scenario"]: s for s in summary["scenarios"]}
        check(list(rows) == list(SCENARIOS), f"scenarios {list(rows)}")
        std = rows["standard"]
        for name, (shape, cd, area, rate, walls) in SCENARIOS.items():
            row = rows[name]
            check(row["shape"] == shape, f"{name}: shape {row['shape']}")
            close(row["c_d"], cd, f"{name}: c_D")
            close(row["area_A_m2"], area, f"{name}: area A")
            close(row["area_B_m2"], area, f"{name}: area B")
            close(row["decay_A_m"], rate * SPAN_DAYS, f"{name}: decay A")
            if name != "standard":
                close(row["extra_decay_A_m"], (rate - 100.0) * SPAN_DAYS, f"{name}: extra decay A")
                close(row["extra_decay_B_m"], (rate - 100.0) * SPAN_DAYS, f"{name}: extra decay B (wiggle cancels)")
        check(std["extra_decay_A_m"] is None, "standard: extra decay against itself should be blank")
        close(std["degree_rms_10_m"], 1e-5, "standard: degree RMS at 10")
        close(std["degree_rms_30_m"], 1e-3 / 900, "standard: degree RMS at 30")
        close(rows["double_top_cd4.5"]["degree_rms_30_m"], 4e-3 / 900, "double_top_cd4.5: degree RMS at 30")
        check(std["degree_rms_60_m"] is None and std["degree_rms_90_m"] is None, "degrees above max_degree not blank")
        close(std["sigma0_last_m_s2"], 2.4e-11, "standard: last sigma0")
        check(len(std["sigma0_m_s2"] or []) == 3, "standard: sigma0 per iteration")
        close(std["wall_time_total_s"], 46.0, "standard: total wall time")
        close(std["wall_time_gfr_s"], 30.0, "standard: gfr wall time")
        check(rows["single_top"]["wall_time_total_s"] is None, "single_top: wall total without wall_time_s")
        check(rows["single_bottom"]["degree_rms_10_m"] is None and rows["single_bottom"]["sigma0_m_s2"] is None,
              "single_bottom: truncated gfr.h5 should give blanks")
        check("double_top_cd4.5/noise.h5" in summary["missing_files"], f"missing files {summary['missing_files']}")
        check(any("single_bottom/gfr.h5" in p for p in rows["single_bottom"]["problems"]), "truncated gfr.h5 not reported")
        figures = {f["file"] for f in summary["figures"]}
        expected = {"srp_standard.png", "srp_differences.png", "altitude_standard.png", "altitude_differences.png",
                    "distance.png", "area.png", "asd_sgrs.png", "asd_lri.png", "degree_rms_single.png",
                    "degree_rms_double.png", "degree_rms_cd_study.png", "ratio_to_reference.png"}
        check(figures == expected, f"figures {sorted(figures)}")
        for name in expected:
            path = os.path.join(out, name)
            with open(path, "rb") if os.path.exists(path) else open(os.devnull, "rb") as f:
                check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{name} is missing or not a PNG")
        with open(os.path.join(out, "index.html")) as f:
            page = f.read()
        for needle in ['<img src="degree_rms_cd_study.png"', "double_top_cd4.5/noise.h5", "synthetic-commit",
                       "sha-orbit-0123456789abcdef", "single_bottom/gfr.h5: unreadable", "synthetic test", "Campaign: <b>synthetic</b>", "<table>"]:
            check(needle in page, f"index.html lacks {needle!r}")
        # the page's table fits the page (issue 23): at most 20 columns; true errors in nm and against the
        # reference (write_gfr's factor 1 + i: the second scenario's degree RMS is twice the reference's)
        table = page[page.index("<h2>Summary per scenario</h2>"):]
        table = table[:table.index("</table>")]
        header = table[:table.index("</tr>")]
        check(header.count("<th>") <= 20, f"index.html's table has {header.count('<th>')} columns")
        check("true error n=10 [nm geoid]" in header and "+100.0 %" in table,
              "index.html's table lacks the true error in nm or the second scenario's +100.0 % against the reference")
        # the table the lut stage stated, not the newer stale one beside it
        check("standard/lut/standard-000000000000.h5" in page and "standard-ffffffffffff.h5" not in page,
              "the report did not take the lut table that lut/tables.yaml states")
        with open(os.path.join(out, "summary.csv")) as f:
            lines = f.read().splitlines()
        check(len(lines) == 1 + len(SCENARIOS) and lines[0].startswith("scenario,shape,c_d"), "summary.csv rows")
        check_degree_curves(out)
        check(not [n for n in os.listdir(out) if n.startswith(".partial-")], "temporary files left")
        # Leipner et al.'s names: families single and double, the reference (first scenario) and the first of each shape
        by_file = {f["file"]: f for f in summary["figures"]}
        ratio = by_file.get("ratio_to_reference.png", {})
        check(ratio.get("reference") == "standard" and "single_top" in ratio.get("scenarios", [])
              and "standard" not in ratio.get("scenarios", []) and "single_bottom" not in ratio.get("scenarios", []),
              f"ratio_to_reference.png: {ratio} (every scenario with a readable gfr file but the reference)")
        check(by_file.get("degree_rms_single.png", {}).get("scenarios") == ["standard", "single_top"],
              f"degree_rms_single.png draws {by_file.get('degree_rms_single.png', {}).get('scenarios')} "
              "(single_bottom's gfr.h5 is unreadable)")
        check(by_file.get("degree_rms_double.png", {}).get("scenarios") == ["standard", "double_top", "double_bottom"],
              f"degree_rms_double.png draws {by_file.get('degree_rms_double.png', {}).get('scenarios')}")
        check(by_file.get("degree_rms_cd_study.png", {}).get("scenarios") == ["double_top", "double_top_cd4.5"],
              f"degree_rms_cd_study.png draws {by_file.get('degree_rms_cd_study.png', {}).get('scenarios')}")
        check(summary["reference_scenario"] == "standard", f"reference {summary['reference_scenario']}")
        inapplicable = {f["file"] for f in summary["not_applicable_figures"]}
        check("degree_rms_epochs.png" in inapplicable, f"not applicable {sorted(inapplicable)}")
        check(not any(f["file"] == "degree_rms_epochs.png" for f in summary["skipped_figures"]),
              "one epoch only: the epoch study is not applicable, not incomplete")
        # older gfr files without the signal proxy: no line, blank crossing
        check(all(not f.get("signal_proxy_years") for f in summary["figures"]), "a proxy line without a proxy")
        check(all(r["signal_crossing_degree"] is None and r["signal_crossing_limited_by_proxy"] is None
                  for r in rows.values()), "a crossing degree without a proxy")
        check("signal_crossing_degree" in lines[0].split(",") and "degree_rms_90_m" in lines[0].split(",")
              and "formal_rms_60_m" in lines[0].split(","), "summary.csv columns")
        # W: standard's scenario.yaml has no forces.srp.flux_w_m2: the default 1368, said so
        srp = by_file.get("srp_standard.png", {})
        check(srp.get("solar_flux_w_m2") == 1368.0 and "W = 1368 W/m" in srp.get("title", "")
              and "default" in srp.get("caption", ""), f"srp_standard.png without W = 1368 (default): {srp}")
        check_no_machine_path(tmp, out, summary, "run")
        r = subprocess.run([sys.executable, report, os.path.join(tmp, "nonexistent"), "-o", out], capture_output=True)
        check(r.returncode == 1, f"nonexistent run directory: exit code {r.returncode}")
        check_shapes(tmp, report)
    check_functions(report)
    print(f"report test: {len(FAILURES)} of {len(CHECKS)} checks failed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
