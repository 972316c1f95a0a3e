"""Compare two ascii sphFoam clouds particle by particle (matched by origId):
max position difference must be below TOL (m).

    python3 compareClouds.py TIMEDIR_A TIMEDIR_B TOL"""
import sys

from sphfoam.foamcase import cloud_positions, position_differences

if __name__ == '__main__':
    a, b, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    pa, pb = cloud_positions(a), cloud_positions(b)
    d = position_differences(pa, pb)
    if d is None:
        print('FAIL: different particles', len(pa), len(pb)); sys.exit(1)
    dmax = max(d)
    print('%d particles, max position difference %.3e m (tol %g)' % (len(pa), dmax, tol))
    sys.exit(0 if dmax <= tol else 1)
