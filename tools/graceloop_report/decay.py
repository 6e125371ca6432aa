"""The decay and the extra decay against the reference, from the heights per revolution (DECAY_METHOD)."""
import numpy as np

DECAY_METHOD = ("For each satellite, a straight line h(t) = a + b t is fitted by least squares to the mean "
                "geodetic height per revolution (/satellites/X/height_m averaged between /diagnostics/X/"
                "revolution_start_t_s and revolution_end_t_s of the orbit file, at the revolutions' mid "
                "times); the decay over the span is -b T, with T the scenario's span (span_days, else the "
                "orbit file's time span). The extra decay of a scenario is -b' T for the line through the "
                "difference of its mean heights and the reference scenario's (the campaign's first), both "
                "averaged over the reference's revolution windows (positive: it lost more height). The mean rather than the maximum "
                "per revolution: the height profile of a revolution has two nearly equal maxima, and the "
                "maximum jumps between them at slightly different revolutions in different scenarios (a "
                "30-40 m artefact in the differences); the maximum is still drawn for the reference scenario, "
                "as in Leipner et al. Orbit files without height_m fall back to the maximum per revolution.")


def window_means(t_s, integral, windows):
    """Time averages of the height over exactly [start, end] of each window: the trapezoid
    integral interpolated at the bounds (a plain mean of the samples inside would gain or lose a
    sample at the ends: ~10 m for a revolution whose height varies by +-10 km)."""
    start, end = windows
    return (np.interp(end, t_s, integral) - np.interp(start, t_s, integral)) / (end - start)


def height_difference(own, ref):
    """(t, own - ref): mean heights per revolution of both runs over the reference run's
    revolution windows (the same time windows, so the boundary quantisation to the output step
    cancels), else the per-revolution maxima revolution by revolution."""
    if "windows" in own and "windows" in ref:
        w = ref["windows"]
        inside = (w[0] >= own["height_t_s"][0]) & (w[1] <= own["height_t_s"][-1])
        w = (w[0][inside], w[1][inside])
        d = window_means(own["height_t_s"], own["height_integral"], w) - window_means(
            ref["height_t_s"], ref["height_integral"], w)
        return 0.5 * (w[0] + w[1]), d
    n = min(len(own["max_height_m"]), len(ref["max_height_m"]))
    return ref["max_height_t_s"][:n], own["max_height_m"][:n] - ref["max_height_m"][:n]


def extra_decay_m(own, ref, span_s):
    """Height lost over the span beyond the reference run: minus the slope of the least-squares
    line through height_difference, times the span."""
    t, d = height_difference(own, ref)
    if len(t) < 2 or span_s is None:
        return None
    return float(-np.polyfit(t, d, 1)[0] * span_s)


def height_series(sat):
    """The series the decay is measured on: mean height per revolution, else the maximum."""
    if "mean_height_m" in sat:
        return sat["mean_height_t_s"], sat["mean_height_m"]
    return sat["max_height_t_s"], sat["max_height_m"]


def decay_m(sat, span_s):
    """Height lost over the span from the least-squares line through the per-revolution heights
    (DECAY_METHOD)."""
    t, h = height_series(sat)
    if len(t) < 2 or span_s is None:
        return None
    slope = np.polyfit(t, h, 1)[0]
    return float(-slope * span_s)
