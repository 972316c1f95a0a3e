#!/usr/bin/python3
"""Piston-wave height along a flume against linear piston theory, and its
decay rate.

    decay.py waveGauges.csv depth period stroke t0 [x0 x1]

Each gauge's record over one period from t0 is fitted by least squares with
the mean, the first and the second harmonic at the piston's omega = 2 pi /
period (sphfoam.series.harmonic_fit); H = 2 A_1 is divided by linear theory
at the gauge's distance from the piston's mean position (Biesel plus the
evanescent modes, sphfoam.waves.piston_height). The decay rate is minus the
slope of ln(H/H_theory) against x, least squares over the gauges in
[x0, x1] (default 0.25-2.45 m): the fraction of the wave lost per metre.
Prints one line per gauge and a last line 'decay RATE per m'.
"""
import math
import sys

from sphfoam.csvio import read_sampled
from sphfoam.series import harmonic_fit
from sphfoam.waves import piston_height


def gauge_positions(header):
    """x of each eta column from the '# eta_i at (x y z)' lines"""
    xs = []
    for line in header:
        if ' at (' in line:
            xs.append(float(line.split(' at (')[1].split()[0]))
    return xs


def main(argv):
    csv = argv[1]
    h, T, S, t0 = map(float, argv[2:6])
    x0 = float(argv[6]) if len(argv) > 6 else 0.25
    x1 = float(argv[7]) if len(argv) > 7 else 2.45
    header, names, rows = read_sampled(csv)
    xs = gauge_positions(header)
    rows = [r for r in rows if t0 <= r[0] <= t0 + T]
    if len(rows) < 10 or len(xs) != len(names) - 1:
        print('too few samples from %g, or gauges without positions' % t0)
        return 1
    omega = 2*math.pi/T
    ts = [r[0] for r in rows]
    fit_x, fit_y = [], []
    print('%8s %10s %10s %8s' % ('x', 'H', 'H_theory', 'error'))
    for j, x in enumerate(xs):
        (A1, _), _ = harmonic_fit(ts, [r[j + 1] for r in rows], omega)
        Hth = piston_height(x - S/2, h, omega, S)
        ratio = 2*A1/Hth
        print('%8.3f %10.5f %10.5f %+7.2f%%' % (x, 2*A1, Hth, 100*(ratio - 1)))
        if x0 <= x <= x1:
            fit_x.append(x)
            fit_y.append(math.log(ratio))
    n = len(fit_x)
    if n < 2:
        print('fewer than two gauges in [%g, %g]' % (x0, x1))
        return 1
    mx, my = sum(fit_x)/n, sum(fit_y)/n
    slope = sum((a - mx)*(b - my) for a, b in zip(fit_x, fit_y)) \
        / sum((a - mx)**2 for a in fit_x)
    print('decay %.4f per m' % -slope)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
