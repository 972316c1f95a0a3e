#!/usr/bin/python3
"""Gauges on a known surface: the water was generated below the circle
y = yc + sqrt(R^2 - (x - xc)^2) (tests/cases/gaugeSurface), so the particles
fill each lattice column (centres at (i + 1/2) dx) up to the last row whose
centre is under the circle: the particles' own surface is that staircase,
top(x) = (k + 1) dx. For the first row of waveGauges.csv (each gauge's x
from the header):
  - where the staircase is flat over the kernel's support (two columns
    either side), the gauge reads it within tol dx (default 0.05);
  - everywhere, it lies within half a step of the circle (it smooths the
    staircase, never adds to it);
  - on the walls (x = 0 and the right wall) it reads the same as in the
    open: the wall correction (a fluid-only kernel sum would be halved);
and damBreak.csv's kernel-sum column height at the left wall likewise.

    gaugeSurface.py waveGauges.csv damBreak.csv dx a [tol]
"""
import math
import re
import sys

from sphfoam.csvio import read_sampled as read  # header, names, rows

XC, YC, R = 0.4, -1.6, 2.0


def surface(x):
    return YC + math.sqrt(R*R - (x - XC)**2)


def stair(x, dx):
    i = min(int(x/dx), int(0.8/dx) - 1)
    xi = (i + 0.5)*dx
    return (math.floor(surface(xi)/dx - 0.5) + 1)*dx


def flat(x, dx):
    return len(set(round(stair(x + j*dx, dx)/dx) for j in (-2, -1, 0, 1, 2)
                   if 0 <= x + j*dx < 0.8)) == 1


def main(argv):
    gcsv, dcsv = argv[1], argv[2]
    dx, a = float(argv[3]), float(argv[4])
    tol = float(argv[5]) if len(argv) > 5 else 0.05
    header, names, data = read(gcsv)
    xs = [float(m.group(1)) for m in
          (re.search(r'eta_\d+ at \(([^ ]+) ', l) for l in header) if m]
    first = data[0]
    ok = True
    worst = 0.0
    print('   x (m)  circle (m)  stair (m)  gauge (m)  vs circle/dx  vs stair/dx')
    for k, x in enumerate(xs):
        eta, exact, st = first[1 + k], surface(x), stair(x, dx)
        err, errS = (eta - exact)/dx, (eta - st)/dx
        good = abs(err) <= 0.5 and (abs(errS) <= tol or not flat(x, dx))
        print('%8.4f  %10.5f  %9.5f  %9.5f  %+12.3f  %+11.3f%s  %s'
              % (x, exact, st, eta, err, errS, ' (flat)' if flat(x, dx) else '',
                 '' if good else 'FAILED'))
        if flat(x, dx):
            worst = max(worst, abs(errS))
        ok = ok and good
    _, dn, dd = read(dcsv)
    r = dd[0]
    top = r[dn.index('H_2a')]*2*a
    topHighest = r[dn.index('H_2a_highest')]*2*a
    errTop = (top - stair(0, dx))/dx
    print('column height at the wall: kernel sum %.5f (error %+.3f dx),'
          ' highest particle %.5f (error %+.3f dx), staircase %.5f'
          % (top, errTop, topHighest, (topHighest - stair(0, dx))/dx, stair(0, dx)))
    ok = ok and abs(errTop) <= tol
    print('largest error where the staircase is flat %.3f dx (tolerance %g dx): %s'
          % (worst, tol, 'ok' if ok else 'FAILED'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv))
