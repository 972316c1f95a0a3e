"""Time integrators converge to one another as the step shrinks: clouds of
the same case run with several schemes and acoustic coefficients Ca, against
a reference run with a small Ca. For every scheme the RMS position
difference to the reference must fall by at least FACTOR when Ca halves,
and be below TOL (in particle spacings) at the smallest Ca.

    python3 integratorConvergence.py REFDIR DX FACTOR TOL SCHEME:CA:DIR ...

(DIR are time directories with ascii clouds; CA values of one scheme are
listed from large to small, each half the one before.)"""
import sys

from sphfoam.foamcase import cloud_positions as read_cloud, position_differences
from sphfoam import series

ref, dx, factor, tol = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
pref = read_cloud(ref)
runs = {}
for arg in sys.argv[5:]:
    scheme, ca, d = arg.split(':', 2)
    diff = position_differences(pref, read_cloud(d))
    if diff is None:
        print('FAIL: %s has other particles than the reference' % d); sys.exit(1)
    runs.setdefault(scheme, []).append((float(ca), series.rms(diff)/dx))

ok = True
for scheme, rows in runs.items():
    line = '%-22s' % scheme
    for i, (ca, rms) in enumerate(rows):
        line += '  Ca %-5g rms %.2e dx' % (ca, rms)
        if i > 0:
            ratio = rows[i - 1][1]/max(rms, 1e-300)
            line += ' (ratio %.2f)' % ratio
            ok = ok and ratio >= factor
    ok = ok and rows[-1][1] < tol
    print(line)
print('PASS' if ok else 'FAIL: ratio below %g or finest above %g dx' % (factor, tol))
sys.exit(0 if ok else 1)
