"""The summary table: one row per scenario, as summary.csv and (with figures and provenance) summary.json."""
import csv
import io
import json

import numpy as np

from .decay import DECAY_METHOD, decay_m, extra_decay_m
from .load import STAGES

TABLE_DEGREES = (10, 30, 40, 60, 90)  # 40: the last degree of the reduced campaigns (paper-d40, tradeoff)


def degree_rms_at(gfr, n, key="rms_m"):
    if gfr is None or gfr.get(key) is None or n < gfr["min_degree"] or n > gfr["max_degree"]:
        return None
    idx = np.nonzero(gfr["degree"] == n)[0]
    return float(gfr[key][idx[0]]) if idx.size else None


def signal_crossing(gfr):
    """(degree, limit) of the true error against the time-variable signal proxy: the largest n
    such that the error is below the proxy at every estimated degree min_degree..n, and what
    ends the run of degrees: "error" (the error reaches the proxy at n + 1; degree None if it
    does already at min_degree), "proxy" (the proxy is zero from n + 1 on: the model has no
    time-variable terms there, so the real crossing is at n or above) or "max_degree" (the
    error is below the proxy up to the highest estimated degree). (None, None) without a proxy."""
    if gfr is None or gfr.get("signal_m") is None:
        return None, None
    signal = gfr["signal_m"]
    error = dict(zip(gfr["degree"].tolist(), gfr["rms_m"].tolist()))
    last = None
    for n in range(gfr["min_degree"], gfr["max_degree"] + 1):
        if n >= len(signal) or signal[n] <= 0:
            return last, "proxy"
        if n not in error or not error[n] < signal[n]:
            return last, "error"
        last = n
    return last, "max_degree"


def summary_row(sc, std):
    orbit, gfr = sc["data"].get("orbit"), sc["data"].get("gfr")
    row = {"scenario": sc["name"], "label": sc["label"], "shape": sc["shape"], "c_d": sc["c_d"],
           "epoch_utc": sc["epoch"].isoformat() if sc["epoch"] else None}
    for s in ("A", "B"):
        row[f"area_{s}_m2"] = orbit["sat"][s]["mean_area_m2"] if orbit else None
        row[f"decay_{s}_m"] = decay_m(orbit["sat"][s], sc["span_s"]) if orbit else None
    row["height_km"] = orbit["mean_height_m"] / 1e3 if orbit and "mean_height_m" in orbit else None
    row["inclination_deg"] = orbit["inclination_deg"] if orbit and "inclination_deg" in orbit else None
    modes = sorted({orbit["sat"][s]["platform"] for s in ("A", "B")}) if orbit else []
    row["platform"] = "/".join(modes) if modes else None
    life = sc["data"].get("lifetime")
    if life:  # the shorter-lived satellite, and the range over both satellites' sensitivity runs
        first = min(life["sat"].values(), key=lambda x: x["years"])
        row.update(lifetime_years=first["years"], lifetime_reason=first["reason"], lifetime_years_low=min(life["years_all"]),
                   lifetime_years_high=max(life["years_all"]),
                   lifetime_propellant_kg=first["propellant_used_kg"] if any(m != "free" for m in modes) else None)
    else:
        row.update(lifetime_years=None, lifetime_reason=None, lifetime_years_low=None, lifetime_years_high=None,
                   lifetime_propellant_kg=None)
    for s in ("A", "B"):
        sat = orbit["sat"][s] if orbit else {}
        row[f"mean_thrust_{s}_N"] = sat.get("mean_thrust_N")
        row[f"propellant_{s}_kg_per_year"] = sat.get("propellant_kg_per_year")
    std_orbit = std["data"].get("orbit") if std else None
    for s in ("A", "B"):
        row[f"extra_decay_{s}_m"] = (extra_decay_m(orbit["sat"][s], std_orbit["sat"][s], sc["span_s"])
                                     if orbit and std_orbit and sc is not std else None)
    row["sigma0_m_s2"] = gfr["sigma0"] if gfr else None
    row["sigma0_last_m_s2"] = gfr["sigma0"][-1] if gfr and gfr["sigma0"] else None
    row["stochastic_model"] = gfr["stochastic_model"] if gfr else None
    row["aliasing"] = gfr["aliasing"] if gfr else None
    row["pairs"] = gfr["pairs"] if gfr else None
    for n in TABLE_DEGREES:
        row[f"degree_rms_{n}_m"] = degree_rms_at(gfr, n)
        row[f"formal_rms_{n}_m"] = degree_rms_at(gfr, n, "formal_m")
    crossing, limit = signal_crossing(gfr)
    row["signal_proxy_year"] = gfr["signal_year"] if gfr else None
    row["signal_crossing_degree"] = crossing
    row["signal_crossing_limit"] = limit
    row["signal_crossing_limited_by_proxy"] = (limit == "proxy") if limit else None
    walls = {st: sc["provenance"].get(st, {}).get("wall_time_s") for st in STAGES}
    for st in STAGES:
        row[f"wall_time_{st}_s"] = walls[st]
    known = [w for w in walls.values() if w is not None]
    row["wall_time_total_s"] = float(sum(known)) if known else None
    return row


CSV_COLUMNS = ["scenario", "shape", "c_d", "epoch_utc", "area_A_m2", "area_B_m2", "decay_A_m", "decay_B_m", "extra_decay_A_m",
               "extra_decay_B_m", "height_km", "inclination_deg", "platform", "mean_thrust_A_N", "mean_thrust_B_N",
               "propellant_A_kg_per_year", "propellant_B_kg_per_year", "lifetime_years", "lifetime_years_low",
               "lifetime_years_high", "lifetime_reason", "lifetime_propellant_kg", "stochastic_model", "aliasing", "pairs", "sigma0_last_m_s2", "sigma0_m_s2"] \
    + [f"degree_rms_{n}_m" for n in TABLE_DEGREES] + [f"formal_rms_{n}_m" for n in TABLE_DEGREES] \
    + ["signal_proxy_year", "signal_crossing_degree", "signal_crossing_limit", "signal_crossing_limited_by_proxy"] \
    + [f"wall_time_{st}_s" for st in STAGES] + ["wall_time_total_s"]


def csv_text(rows):
    buf = io.StringIO()
    out = csv.writer(buf, lineterminator="\n")
    out.writerow(CSV_COLUMNS)
    for r in rows:
        cells = []
        for c in CSV_COLUMNS:
            v = r[c]
            cells.append("" if v is None else ";".join(repr(x) for x in v) if isinstance(v, list)
                         else str(v).lower() if isinstance(v, bool) else repr(v) if isinstance(v, float) else v)
        out.writerow(cells)
    return buf.getvalue()


def summary_of(title, campaign, run_name, generated, std, rows, scenarios, w):
    """summary.json's content: the rows with each scenario's missing files, problems and
    provenance, the figures drawn, skipped and not applicable, the decay method."""
    return {"title": title, "campaign": campaign, "run_dir": run_name, "generated_utc": generated,
            "reference_scenario": std["name"] if std else None,
            "standard_scenario": std["name"] if std else None, "decay_method": DECAY_METHOD,
            "scenarios": [dict(r, missing=sc["missing"], problems=sc["problems"], provenance=sc["provenance"])
                          for r, sc in zip(rows, scenarios)],
            "figures": w.figures, "skipped_figures": w.skipped, "not_applicable_figures": w.inapplicable,
            "missing_files": [m for sc in scenarios for m in sc["missing"]]}


def json_text(summary):
    return json.dumps(summary, indent=1) + "\n"
