#!/usr/bin/python3
"""Still tank: wall pressures and the horizontal force on the slope against
hydrostatics, time-averaged over [t0, t1].

    hydrostatic.py wallPressure.csv wallForces.csv H t0 t1 [tol] [dmin]

Probe depths d = H - y from the probe positions in the csv header; each
probe at d >= dmin (default 0.1 m, away from the free surface) must be
within tol (default 0.03) of rho0 g d (rho0 1000, g 9.81); the first force column
(the slope's Fx) within tol of rho0 g H^2/2 (per unit width).
"""
import re
import sys

from sphfoam.csvio import read_sampled

def series(csv, t0, t1):
    """The '#' lines and each column's mean over t0 <= t <= t1"""
    header, _, rows = read_sampled(csv)
    rows = [v for v in rows if t0 <= v[0] <= t1]
    means = [sum(r[i] for r in rows)/len(rows) for i in range(1, len(rows[0]))]
    return header, means

def main(argv):
    pcsv, fcsv = argv[1], argv[2]
    H, t0, t1 = map(float, argv[3:6])
    tol = float(argv[6]) if len(argv) > 6 else 0.03
    dmin = float(argv[7]) if len(argv) > 7 else 0.1
    rho0, g = 1000.0, 9.81
    ok = True
    header, p = series(pcsv, t0, t1)
    ys = [float(m.group(2)) for m in
          (re.search(r'at \(([^ ]+) ([^ ]+) ', l) for l in header) if m]
    for y, pm in zip(ys, p):
        if H - y < dmin - 1e-12:
            print('probe y %.3f depth %.3f: p %.1f Pa (near the surface, not checked)'
                  % (y, H - y, pm))
            continue
        pth = rho0*g*(H - y)
        err = pm/pth - 1
        good = abs(err) <= tol
        ok = ok and good
        print('probe y %.3f depth %.3f: p %.1f Pa, rho0 g d %.1f Pa, error %+.2f %%%s'
              % (y, H - y, pm, pth, 100*err, '' if good else '  FAIL'))
    _, F = series(fcsv, t0, t1)
    Fth = 0.5*rho0*g*H*H
    err = F[0]/Fth - 1
    good = abs(err) <= tol
    ok = ok and good
    print('slope Fx %.2f N/m, rho0 g H^2/2 %.2f N/m, error %+.2f %% (tol %g %%)%s'
          % (F[0], Fth, 100*err, 100*tol, '' if good else '  FAIL'))
    return 0 if ok else 1

if __name__ == '__main__':
    sys.exit(main(sys.argv))
