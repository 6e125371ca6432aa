#!/usr/bin/python3
"""The tables of docs/tradeoff/README.md, from the trade-off campaign's summary.csv (the report's
table of jobs/tradeoff.yaml): every number of the answer is printed here from that table, so
the README and the table cannot disagree. Scenario names are SHAPE_ORBIT-VARIANT
(configs/scenarios/tradeoff/: ORBIT paper | 400 | inclined, VARIANT free | compensated).

Usage: tools/tradeoff_tables.py docs/tradeoff/summary.csv > tables.md
       tools/tradeoff_tables.py --figure docs/tradeoff/degree_curves.csv docs/tradeoff/penalty.png
(the second: each shape's formal degree RMS over the standard shape's, per degree, free and
compensated, one panel per orbit; degree_curves.csv is the report's)
"""
import csv
import sys

ORBITS = (("paper", "paper's states (polar)"), ("400", "400 km polar"), ("inclined", "420 km, 70 deg"))
SHAPES = ("standard", "single_top", "double_top", "double_top_cd4.5")


def number(text):
    return float(text) if text not in ("", None) else None


def load(path):
    rows = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            stem, variant = r["scenario"].rsplit("-", 1)
            shape, orbit = stem.rsplit("_", 1)
            rows[(shape, orbit, variant)] = r
    return rows


def fmt(v, spec, scale=1.0):
    return "" if v is None else format(v * scale, spec)


def lifetime_table(rows):
    out = ["| orbit | shape | c_D | height [km] | free: lifetime [a] (c_D x1.2 .. x0.8) | free: decay in the month [m] (extra vs standard) "
           "| compensated: mean thrust [mN] | propellant in the month [kg/a] | propellant over the 12-year run [kg] (per year) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for orbit, label in ORBITS:
        for shape in SHAPES:
            free, comp = rows.get((shape, orbit, "free")), rows.get((shape, orbit, "compensated"))
            if not free or not comp:
                continue
            life = number(free["lifetime_years"])
            low, high = number(free["lifetime_years_low"]), number(free["lifetime_years_high"])
            # the extra decay against the standard shape of the same orbit (the report's column is
            # against the campaign's first scenario)
            std = rows.get(("standard", orbit, "free"))
            decay = number(free["decay_A_m"])
            extra = decay - number(std["decay_A_m"]) if std and shape != "standard" else None
            kg = number(comp["lifetime_propellant_kg"])
            years = number(comp["lifetime_years"])
            out.append(f"| {label} | {shape} | {fmt(number(free['c_d']), '.2f')} | {fmt(number(free['height_km']), '.1f')} "
                       f"| {fmt(life, '.2f')} ({fmt(low, '.2f')} .. {fmt(high, '.2f')}), {free['lifetime_reason']} "
                       f"| {fmt(decay, '.0f')}{'' if extra is None else ' (+' + format(extra, '.0f') + ')'} "
                       f"| {fmt(number(comp['mean_thrust_A_N']), '.3f', 1e3)} | {fmt(number(comp['propellant_A_kg_per_year']), '.3f')} "
                       f"| {fmt(kg, '.2f')} ({fmt(kg / years if kg is not None and years else None, '.3f')}), {comp['lifetime_reason']} |")
    return "\n".join(out)


def recovery_table(rows):
    """True and formal degree RMS (geoid, nm) at n = 10, 30, 40, and the formal errors' ratios:
    to the standard shape of the same orbit and platform, and compensated over free."""
    out = ["| orbit | shape | platform | true n=10 | true n=30 | true n=40 | formal n=10 | formal n=30 | formal n=40 "
           "| formal vs standard n=30 | formal vs standard n=40 | formal compensated / free n=40 |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for orbit, label in ORBITS:
        for shape in SHAPES:
            for variant in ("free", "compensated"):
                r = rows.get((shape, orbit, variant))
                if not r:
                    continue
                std = rows.get(("standard", orbit, variant))
                free = rows.get((shape, orbit, "free"))
                val = lambda row, kind, n: number(row[f"{kind}_rms_{n}_m"]) if row else None  # noqa: E731
                ratio = lambda x, y: x / y if x is not None and y else None  # noqa: E731
                cells = [fmt(val(r, "degree", n), ".3f", 1e9) for n in (10, 30, 40)] + \
                        [fmt(val(r, "formal", n), ".3f", 1e9) for n in (10, 30, 40)]
                cells += [fmt(ratio(val(r, "formal", 30), val(std, "formal", 30)), ".3f"),
                          fmt(ratio(val(r, "formal", 40), val(std, "formal", 40)), ".3f"),
                          fmt(ratio(val(r, "formal", 40), val(free, "formal", 40)) if variant == "compensated" else None, ".3f")]
                out.append(f"| {label} | {shape} | {r['platform']} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def penalty_figure(curves_csv, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    formal = {}
    with open(curves_csv, newline="") as f:
        for r in csv.DictReader(f):
            if r["curve"] == "formal_error":
                formal.setdefault(r["scenario"], {})[int(r["degree"])] = float(r["geoid_rms_per_coefficient_m"])
    fig, axes = plt.subplots(1, len(ORBITS), figsize=(15, 4.6), sharey=True)
    colours = {"single_top": "tab:orange", "double_top": "tab:red", "double_top_cd4.5": "tab:purple"}
    for ax, (orbit, label) in zip(axes, ORBITS):
        for variant, style in (("free", "-"), ("compensated", "--")):
            std = formal.get(f"standard_{orbit}-{variant}")
            for shape, colour in colours.items():
                mine = formal.get(f"{shape}_{orbit}-{variant}")
                if not std or not mine:
                    continue
                n = np.array(sorted(k for k in mine if k >= 2 and std.get(k)))
                ax.plot(n, [mine[k] / std[k] for k in n], color=colour, ls=style, lw=1.4, label=f"{shape}, {variant}")
        ax.axhline(1.0, color="black", lw=0.8)
        ax.set_title(label, fontsize=10)
        ax.set_xlabel("degree")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("formal degree RMS / standard shape's")
    axes[1].legend(fontsize=8, loc="upper left")  # the panel with every shape
    fig.suptitle("What the panels cost the recovery (one month, d/o 40): free (solid) and drag compensated (dashed)", fontsize=11)
    fig.tight_layout()
    fig.savefig(png, dpi=100)


def main(path):
    rows = load(path)
    print("## Lifetime, decay and propellant\n")
    print(lifetime_table(rows))
    print("\n## Recovery (d/o 40, one month; degree RMS of the geoid errors per coefficient, nm)\n")
    print(recovery_table(rows))


if __name__ == "__main__":
    if sys.argv[1] == "--figure":
        penalty_figure(sys.argv[2], sys.argv[3])
    else:
        main(sys.argv[1])
