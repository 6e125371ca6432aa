#!/usr/bin/python3
"""The tables of docs/tradeoff/README.md, from the trade-off campaign's summary.csv (the report's
table of jobs/tradeoff.yaml): every number of the answer is printed here from that table, so
the README and the table cannot disagree. Scenario names are SHAPE_ORBIT-VARIANT
(configs/scenarios/tradeoff/: ORBIT paper | 400 | inclined, VARIANT free | compensated).

Usage: tools/tradeoff_tables.py docs/tradeoff/summary.csv > tables.md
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
            decay, extra = number(free["decay_A_m"]), number(free["extra_decay_A_m"])
            kg = number(comp["lifetime_propellant_kg"])
            years = number(comp["lifetime_years"])
            out.append(f"| {label} | {shape} | {fmt(number(free['c_d']), '.2f')} | {fmt(number(free['height_km']), '.1f')} "
                       f"| {fmt(life, '.2f')} ({fmt(low, '.2f')} .. {fmt(high, '.2f')}), {free['lifetime_reason']} "
                       f"| {fmt(decay, '.0f')}{'' if extra is None else ' (+' + format(extra, '.0f') + ')'} "
                       f"| {fmt(number(comp['mean_thrust_A_N']), '.3f', 1e3)} | {fmt(number(comp['propellant_A_kg_per_year']), '.3f')} "
                       f"| {fmt(kg, '.2f')} ({fmt(kg / years if kg is not None and years else None, '.3f')}), {comp['lifetime_reason']} |")
    return "\n".join(out)


def recovery_table(rows, degrees=(10, 30, 40)):
    head = " | ".join(f"n={n} [nm]" for n in degrees)
    out = [f"| orbit | shape | platform | degree RMS of the true errors, geoid: {head} | vs standard, same orbit and platform, n={degrees[-1]} "
           f"| compensated / free, n={degrees[-1]} | sigma0 [m/s^2] |",
           "|---|---|---|" + "---|" * len(degrees) + "---|---|---|"]
    for orbit, label in ORBITS:
        for shape in SHAPES:
            for variant in ("free", "compensated"):
                r = rows.get((shape, orbit, variant))
                std = rows.get(("standard", orbit, variant))
                other = rows.get((shape, orbit, "compensated" if variant == "free" else "free"))
                if not r:
                    continue
                top = f"degree_rms_{degrees[-1]}_m"
                vs = number(r[top]) / number(std[top]) if std and number(std[top]) else None
                cf = number(r[top]) / number(other[top]) if variant == "compensated" and other and number(other[top]) else None
                cells = " | ".join(fmt(number(r[f"degree_rms_{n}_m"]), ".3f", 1e9) for n in degrees)
                out.append(f"| {label} | {shape} | {r['platform']} | {cells} | {fmt(vs, '.3f')} | {fmt(cf, '.3f')} "
                           f"| {fmt(number(r['sigma0_last_m_s2']), '.3e')} |")
    return "\n".join(out)


def main(path):
    rows = load(path)
    print("## Lifetime, decay and propellant\n")
    print(lifetime_table(rows))
    print("\n## Recovery (d/o 40, one month)\n")
    print(recovery_table(rows))


if __name__ == "__main__":
    main(sys.argv[1])
