#!/usr/bin/python3
"""Still tank: pressures at rest against hydrostatics, their noise, and the
spurious speed, over [t0, t1].

    stillTank.py wallPressure.csv cloudStatistics.csv d t0 t1 \
        [meanTol noiseTol speedTol]

For each probe (depth from its position in the csv header: d - y):
  mean error   time mean of p against rho0 g depth, relative (<= meanTol,
               default 0.01);
  noise        standard deviation of p about its 10 ms centred moving
               average (of the samples), in rho0 g d (<= noiseTol, default 0.01);
and the largest fluid speed of cloudStatistics' rows in the window, in
sqrt(g d) (<= speedTol, default 0.01). Prints a table; exits 1 on a
figure out of bounds.
"""
import math
import re
import sys

from sphfoam.csvio import read_sampled as read
from sphfoam.series import sample_average

RHO0, G = 1000.0, 9.81


def main(argv):
    pcsv, scsv = argv[1], argv[2]
    d, t0, t1 = map(float, argv[3:6])
    meanTol, noiseTol, speedTol = (list(map(float, argv[6:9])) + [0.01, 0.01, 0.01])[:3] \
        if len(argv) > 6 else (0.01, 0.01, 0.01)
    header, names, rows = read(pcsv)
    ys = [float(m.group(2)) for m in
          (re.search(r'_\d+ at \(([^ ]+) ([^ ]+) ', l) for l in header) if m]
    t = [r[0] for r in rows]
    ok = True
    print('probe  depth(m)  mean(Pa)  rho0 g depth  mean error  noise/(rho g d)')
    for k, y in enumerate(ys):
        p = [r[1 + k] for r in rows]
        avg = sample_average(t, p, 0.01)
        sel = [i for i in range(len(t)) if t0 <= t[i] <= t1]
        depth = d - y
        mean = sum(p[i] for i in sel)/len(sel)
        ref = RHO0*G*depth
        err = mean/ref - 1
        noise = math.sqrt(sum((p[i] - avg[i])**2 for i in sel)/len(sel))/(RHO0*G*d)
        good = abs(err) <= meanTol and noise <= noiseTol
        ok = ok and good
        print('%5d  %8.3f  %8.1f  %12.1f  %+10.4f  %15.5f  %s'
              % (k, depth, mean, ref, err, noise, '' if good else 'OUT OF BOUNDS'))
    _, snames, srows = read(scsv)
    iU = snames.index('maxSpeed')
    umax = max(r[iU] for r in srows if t0 <= r[0] <= t1)
    speed = umax/math.sqrt(G*d)
    print('max fluid speed in [%g, %g] s: %.5f m/s = %.5f sqrt(g d)' % (t0, t1, umax, speed))
    print('max fluid speed over the run: %.5f m/s' % max(r[iU] for r in srows))
    if speed > speedTol:
        print('spurious speed OUT OF BOUNDS (limit %g sqrt(g d))' % speedTol)
        ok = False
    print('bounds: mean %g, noise %g rho g d, speed %g sqrt(g d): %s'
          % (meanTol, noiseTol, speedTol, 'met' if ok else 'NOT met'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv))
