"""Legend labels and colours per scenario, c_D as text, and which scenarios a figure draws."""
import matplotlib.pyplot as plt

import plot_lut

from .load import epoch_text


def cd_text(cd):
    """2.25, 3.0, 4.5: at least one decimal, as Leipner et al. write c_D."""
    t = f"{cd:.6f}".rstrip("0")
    return t + "0" if t.endswith(".") else t


def label_of(sc):
    return sc["label"]


def set_labels(scenarios):
    """Legend text of each scenario: shape and c_D; the epoch where two share those but differ in
    epoch; the scenario name where two still share the text."""
    for sc in scenarios:
        shape = plot_lut.TITLES.get(sc["shape"], sc["shape"] or "unknown shape")
        sc["label"] = shape + (f", $c_D$ {cd_text(sc['c_d'])}" if sc["c_d"] is not None else "")
    for sc in scenarios:
        same = [o for o in scenarios if o["label"] == sc["label"]]
        if len({o["epoch"] for o in same}) > 1:
            sc["epoch_label"] = True
    for sc in scenarios:
        if sc.pop("epoch_label", False):
            sc["label"] += ", epoch " + (epoch_text(sc["epoch"]) if sc["epoch"] else "unknown")
    for sc in scenarios:
        if sum(o["label"] == sc["label"] for o in scenarios) > 1:
            sc["label"] += f" [{sc['name']}]"


def colours(scenarios, ref):
    """Colour per scenario, fixed across figures: the reference black, the others tab10 in order."""
    palette = plt.get_cmap("tab10")
    out, k = {}, 0
    for sc in scenarios:
        if sc is ref:
            out[sc["name"]] = "black"
        else:
            out[sc["name"]] = palette(k % 10)
            k += 1
    return out


def with_data(scenarios, stage):
    return [sc for sc in scenarios if stage in sc["data"]]


def first_per_shape(scenarios):
    seen, out = set(), []
    for sc in scenarios:
        if sc["shape"] not in seen:
            seen.add(sc["shape"])
            out.append(sc)
    return out
