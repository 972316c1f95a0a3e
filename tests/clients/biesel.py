#!/usr/bin/python3
"""Wave height of a piston wave maker against Biesel's linear transfer function.

    biesel.py waveGauges.csv depth period stroke t0 t1 [column] [tol]

H is crest minus trough of the gauge record over [t0, t1] (at least one
period, before reflections return); S the full stroke. Linear theory:
    H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh),  omega^2 = g k tanh kh.
Exits 1 when |H/H_theory - 1| > tol (default 0.10).
"""
import math
import sys

from sphfoam.csvio import read_sampled

def wavenumber(omega, h, g=9.81):
    k = omega**2/g
    for _ in range(100):
        f = g*k*math.tanh(k*h) - omega**2
        df = g*math.tanh(k*h) + g*k*h/math.cosh(k*h)**2
        k -= f/df
    return k

def main(argv):
    csv, h, T, S, t0, t1 = argv[1], *map(float, argv[2:7])
    col = int(argv[7]) if len(argv) > 7 else 1
    tol = float(argv[8]) if len(argv) > 8 else 0.10
    eta = [v[col] for v in read_sampled(csv)[2] if t0 <= v[0] <= t1]
    if len(eta) < 10:
        print('too few samples in [%g, %g]' % (t0, t1))
        return 1
    k = wavenumber(2*math.pi/T, h)
    kh = k*h
    ratio = 2*(math.cosh(2*kh) - 1)/(math.sinh(2*kh) + 2*kh)
    H = max(eta) - min(eta)
    Hth = ratio*S
    err = H/Hth - 1
    print('kh %.4f  H/S theory %.4f  H theory %.5f m  H measured %.5f m'
          '  H/S measured %.4f  ratio %.4f  error %+.2f %% (tol %g %%)'
          % (kh, ratio, Hth, H, H/S, H/Hth, 100*err, 100*tol))
    return 0 if abs(err) <= tol else 1

if __name__ == '__main__':
    sys.exit(main(sys.argv))
