"""The page index.html: campaign, incomplete-run notes, the table, the figures with captions, the provenance."""
import html

from . import load
from .decay import DECAY_METHOD
from .labels import cd_text
from .load import STAGES
from .table import TABLE_DEGREES


def fmt(v, spec):
    return "" if v is None else format(v, spec)


def html_columns(rows):
    """The page's table: what a reader compares at a glance, one line per scenario; every column
    (both satellites, sigma0 of each iteration, formal errors, wall times per stage) is in
    summary.csv. Degrees of TABLE_DEGREES that no scenario estimated are left out, and 40 where
    60 or 90 are there (summary.csv keeps it)."""
    degrees = [n for n in TABLE_DEGREES if any(r.get(f"degree_rms_{n}_m") is not None for r in rows)]
    if 60 in degrees or 90 in degrees:
        degrees = [n for n in degrees if n != 40]
    return ([("scenario", "scenario", "s"), ("shape", "shape", "s"), ("c_d", "c<sub>D</sub>", "cd"),
             ("epoch_utc", "epoch", "date"), ("area_A_m2", "area A [m<sup>2</sup>]", ".3f"),
             ("decay_A_m", "decay A [m]", ".1f"), ("extra_decay_A_m", "extra decay A [m]", ".1f"),
             ("stochastic_model", "stochastic model", "s"), ("sigma0_m_s2", "&sigma;<sub>0</sub> [m/s<sup>2</sup>]", "sigma0")]
            + [(f"degree_rms_{n}_m", f"true error n={n} [nm geoid]", "nm") for n in degrees]
            + [(f"degree_rms_{n}_m", f"vs reference n={n}", "relative") for n in degrees]
            + [(f"formal_rms_{n}_m", f"formal / true n={n}", f"formal_ratio_{n}") for n in degrees[:1]]
            + [("signal_crossing_degree", "below the signal up to degree", "crossing"),
               ("wall_time_total_s", "wall [s]", ".0f")])


def html_cell(row, key, spec, std_row):
    v = row[key]
    if spec == "sigma0":  # the last iteration's (summary.csv has every iteration's)
        return f"{v[-1]:.2e}" if v else ""
    if key.startswith("extra_decay") and std_row is not None and row["scenario"] == std_row["scenario"]:
        return "reference"
    if spec == "cd":
        return cd_text(v) if v is not None else ""
    if spec == "crossing":
        return crossing_text(row)
    if spec == "date":
        return html.escape((v or "")[:10])
    if spec == "nm":
        return "" if v is None else f"{v * 1e9:#.3g}"
    if spec == "relative":  # in per cent of the reference scenario's
        ref = std_row.get(key) if std_row else None
        if v is None or not ref:
            return ""
        return "reference" if row["scenario"] == std_row["scenario"] else f"{100 * (v / ref - 1):+.1f} %"
    if spec.startswith("formal_ratio_"):
        true = row.get(key.replace("formal_rms", "degree_rms"))
        return "" if v is None or not true else f"{v / true:.2f}"
    return html.escape(fmt(v, spec)) if spec != "s" else html.escape(v or "")


def crossing_text(row):
    """The crossing degree with what limits it (signal_crossing)."""
    n, limit = row["signal_crossing_degree"], row["signal_crossing_limit"]
    year = f" (proxy of {row['signal_proxy_year']:.0f})" if row["signal_proxy_year"] is not None else ""
    if limit is None:
        return ""
    if n is None:
        return "none: error above the proxy from the lowest degree" + year
    return {"error": f"{n}", "proxy": f"{n}, limited by the proxy (zero above {n})",
            "max_degree": f"{n}, the highest estimated degree"}[limit] + year


def html_page(title, campaign, run_name, rows, scenarios, std, w, generated):
    e = html.escape
    p = [f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{e(title)}</title><style>",
         "body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}"
         "table{border-collapse:collapse;font-size:0.85em}td,th{border:1px solid #999;padding:3px 6px}"
         "td{text-align:right}td:first-child,td:nth-child(2){text-align:left}th{background:#eee}"
         "img{max-width:100%;border:1px solid #ccc}.warn{color:#a00}</style></head><body>",
         f"<h1>{e(title)}</h1>",
         f"<p>Campaign: <b>{e(campaign or 'unknown (no readable campaign.yaml)')}</b><br>Run directory: "
         f"<code>{e(run_name)}</code><br>Reference scenario: <b>{e(std['name'] if std else 'none')}</b> (the "
         "campaign's first scenario in campaign.yaml; the differences, extra decays and degree-RMS comparisons are "
         f"against it)<br>Report generated: {e(generated)}</p>"]
    missing = [m for sc in scenarios for m in sc["missing"]]
    problems = [m for sc in scenarios for m in sc["problems"]]
    if load.yaml is None:
        problems.insert(0, "python3-yaml is not installed: scenario.yaml and campaign.yaml were not read (shape and "
                           "c_D from the HDF5 files, scenarios in alphabetical order)")
    if missing or problems or w.skipped:
        p.append("<h2 class=\"warn\">Incomplete run</h2>")
        if missing:
            p.append("<p>Missing files (figures and columns that need them are left out):</p><ul>"
                     + "".join(f"<li><code>{e(m)}</code></li>" for m in missing) + "</ul>")
        if problems:
            p.append("<p>Problems:</p><ul>" + "".join(f"<li>{e(m)}</li>" for m in problems) + "</ul>")
        if w.skipped:
            p.append("<p>Figures not drawn:</p><ul>"
                     + "".join(f"<li><code>{e(s['file'])}</code>: {e(s['reason'])}</li>" for s in w.skipped) + "</ul>")
    if w.inapplicable:
        p.append("<p>Not applicable for this campaign:</p><ul>"
                 + "".join(f"<li><code>{e(s['file'])}</code>: {e(s['reason'])}</li>" for s in w.inapplicable) + "</ul>")
    columns = html_columns(rows)
    std_row = next((r for r in rows if std and r["scenario"] == std["name"]), None)
    p.append("<h2>Summary per scenario</h2><table><tr>" + "".join(f"<th>{h}</th>" for _, h, _ in columns) + "</tr>")
    for r in rows:
        p.append("<tr>" + "".join(f"<td>{html_cell(r, k, s, std_row)}</td>" for k, _, s in columns) + "</tr>")
    p.append("</table>")
    p.append("<p>Satellite A's values (B's, &sigma;<sub>0</sub> of every iteration, the formal errors at every degree of "
             "the table and the wall time of each stage are in <a href=\"summary.csv\">summary.csv</a>; every degree's "
             "curves in <a href=\"degree_curves.csv\">degree_curves.csv</a>). "
             "<b>Area</b>: /diagnostics/X/mean_cross_section_area_m2 of the orbit file, the mean of the "
             "area projected along the relative wind over the run (the monthly mean for a one-month run). "
             f"<b>Decay</b>: {e(DECAY_METHOD)} <b>&sigma;<sub>0</sub></b>: /sigma0 of the gfr file, its last "
             "iteration. <b>True error</b>: /degree_rms/geoid_height_m at that degree, the degree RMS per coefficient "
             "in geoid height, in nm (1e-9 m); <b>vs reference</b>: in per cent of the reference scenario's; "
             "<b>formal / true</b>: the formal errors' degree RMS over the true errors' (1 when the stochastic model "
             "tells the truth; one realisation scatters by ~1/sqrt(2n+1)). <b>Below the signal up to degree</b>: "
             "the largest n such that the true error (/degree_rms/geoid_height_m) is below the time-variable signal "
             "proxy (/degree_rms/monthly_signal_geoid_height_m: degree RMS of the reference model's monthly means "
             "minus their mean over the year of the orbit's epoch; trend, annual and semi-annual terms only) at every "
             "estimated degree from min_degree to n. The proxy stands in for Leipner et al.'s mean monthly HIS "
             "signal of the ESA Earth System Model, which it underestimates: no sub-seasonal or interannual "
             "variability and nothing above the model's time-variable degree (50 for EIGEN-6S). Where the proxy "
             "limits the value, the real crossing lies at or above it. Blank: the gfr file has no proxy. "
             "<b>Wall</b>: the sum of the root attributes wall_time_s of the stages' files that have one. Also in "
             "<a href=\"summary.json\">summary.json</a>.</p>")
    p.append("<h2>Figures</h2>")
    for fig in w.figures:
        p.append(f"<figure><img src=\"{e(fig['file'])}\" alt=\"{e(fig['file'])}\">"
                 f"<figcaption><code>{e(fig['file'])}</code>: {fig['caption']}</figcaption></figure>")
    p.append("<h2>Provenance</h2><table><tr><th>scenario</th><th>stage</th><th>file</th><th>graceloop version</th>"
             "<th>git commit</th><th>config SHA-256</th><th>created (UTC)</th><th>wall time [s]</th></tr>")
    for sc in scenarios:
        for st in STAGES:
            pv = sc["provenance"].get(st)
            if pv is None:
                cells = [sc["name"], st, sc["files"][st], "missing", "", "", "", ""]
            else:
                cells = [sc["name"], st, sc["files"][st], pv["graceloop_version"], pv["git_commit"],
                         pv["config_sha256"], pv["created_utc"], fmt(pv["wall_time_s"], ".2f")]
            p.append("<tr>" + "".join(f"<td>{e(c)}</td>" for c in cells) + "</tr>")
    p.append("</table></body></html>\n")
    return "\n".join(p)
