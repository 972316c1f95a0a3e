#!/usr/bin/python3
"""Wave height of a piston wave maker against Biesel's linear transfer function.

    biesel.py waveGauges.csv depth period stroke t0 t1 [column] [tol] [bias]

H is the first-harmonic height 2 A_1 of a least-squares fit of the mean,
the first and the second harmonic at the piston's omega = 2 pi/period to
the gauge record over [t0, t1] (at least one period, before reflections
return): the linear wave, free of the second-order crest/trough asymmetry
and of one surface spike, both of which crest minus trough (printed too,
max - min) reads. S is the full stroke. Linear theory:
    H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh),  omega^2 = g k tanh kh.
Exits 1 when |H/H_theory - 1 - bias| > tol (default tol 0.10, bias 0: the
band is centred on bias, the known damping of a coarse case).
"""
import math
import sys

from sphfoam.csvio import read_sampled
from sphfoam.series import harmonic_fit
from sphfoam.waves import biesel_ratio, wavenumber

def main(argv):
    csv, h, T, S, t0, t1 = argv[1], *map(float, argv[2:7])
    col = int(argv[7]) if len(argv) > 7 else 1
    tol = float(argv[8]) if len(argv) > 8 else 0.10
    bias = float(argv[9]) if len(argv) > 9 else 0.0
    rows = [v for v in read_sampled(csv)[2] if t0 <= v[0] <= t1]
    if len(rows) < 10:
        print('too few samples in [%g, %g]' % (t0, t1))
        return 1
    ts, eta = [v[0] for v in rows], [v[col] for v in rows]
    omega = 2*math.pi/T
    k = wavenumber(omega, h)
    kh = k*h
    ratio = biesel_ratio(kh)
    Hth = ratio*S
    (A1, A2), _ = harmonic_fit(ts, eta, omega)
    H = 2*A1
    Hmm = max(eta) - min(eta)
    err = H/Hth - 1
    print('kh %.4f  H/S theory %.4f  H theory %.5f m' % (kh, ratio, Hth))
    print('first harmonic: H %.5f m  H/S %.4f  ratio %.4f  error %+.2f %%'
          '  (second harmonic %.5f m)' % (H, H/S, H/Hth, 100*err, 2*A2))
    print('max - min:      H %.5f m  H/S %.4f  ratio %.4f  error %+.2f %%'
          % (Hmm, Hmm/S, Hmm/Hth, 100*(Hmm/Hth - 1)))
    print('band: first-harmonic error %+.1f %% +- %g %%' % (100*bias, 100*tol))
    return 0 if abs(err - bias) <= tol else 1

if __name__ == '__main__':
    sys.exit(main(sys.argv))
