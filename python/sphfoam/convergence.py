"""Convergence of a series with resolution: observed orders, Richardson
extrapolation, and a deviation split into mean bias and fluctuating part.

A run at spacing h gives a series f_h(t) = f(t) + C(t) h^p + ...; three runs
at h, h/r, h/r^2 give the order p and the extrapolated f (Richardson 1911,
Roache 1998 ch. 5). The order is taken from the whole series (the RMS of the
differences of successive runs), not point by point: a point-by-point order
is undefined where two differences change sign, which a moving front does
everywhere.

Series are plain lists of floats, as in sphfoam.series.
"""

import math

from .series import NAN, interp, rms


def observed_order(e_coarse, e_fine, ratio=2.0):
    """p = log(e(h)/e(h/ratio))/log(ratio) from the errors at two spacings;
    nan unless both are positive and finite"""
    if not (e_coarse > 0 and e_fine > 0 and math.isfinite(e_coarse) and math.isfinite(e_fine)):
        return NAN
    return math.log(e_coarse/e_fine)/math.log(ratio)


def global_order(coarse, medium, fine, ratio=2.0):
    """Observed order of three series on the same samples (spacings h,
    h/ratio, h/ratio^2): log(||medium - coarse||/||fine - medium||)/log(ratio),
    || || the RMS; nan where the differences do not shrink to a finite order"""
    return observed_order(rms([m - c for c, m in zip(coarse, medium)]),
                          rms([f - m for m, f in zip(medium, fine)]), ratio)


def richardson(medium, fine, order, ratio=2.0):
    """Extrapolation to zero spacing, sample by sample, of the two finest
    series: fine + (fine - medium)/(ratio^order - 1)"""
    k = 1.0/(ratio**order - 1.0)
    return [f + k*(f - m) for m, f in zip(medium, fine)]


def resample(ts, ys, grid):
    """ys at the times of grid (linear interpolation); None outside ts"""
    return [interp(t, ts, ys) for t in grid]


def extrapolate(series, ratio=2.0, orders=(0.5, 4.0), fallback=1.0):
    """Richardson extrapolation of three runs [(ts, ys)], coarse to fine,
    on the finest run's times that all three cover. The observed global
    order is used where it lies in orders (inclusive); otherwise fallback
    (the scheme's formal order). Returns (times, values, observed order,
    order used)."""
    (tc, yc), (tm, ym), (tf, yf) = series
    grid = [t for t in tf if interp(t, tc, yc) is not None and interp(t, tm, ym) is not None]
    c, m, f = resample(tc, yc, grid), resample(tm, ym, grid), resample(tf, yf, grid)
    p = global_order(c, m, f, ratio)
    used = p if math.isfinite(p) and orders[0] <= p <= orders[1] else fallback
    return grid, richardson(m, f, used, ratio), p, used


def deviation_split(simT, simY, refT, refY, tmax=math.inf):
    """(RMS, mean bias, fluctuating part) of sim - ref at the reference's
    times t <= tmax that the simulation covers (interpolated there): the
    bias is the mean difference, the fluctuating part the RMS about it, so
    RMS^2 = bias^2 + fluctuating^2; nans for no common time"""
    d = [interp(t, simT, simY) - y for t, y in zip(refT, refY)
         if t <= tmax and interp(t, simT, simY) is not None]
    if not d:
        return NAN, NAN, NAN
    bias = sum(d)/len(d)
    return rms(d), bias, rms([x - bias for x in d])
