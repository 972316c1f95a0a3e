"""Are two sphFoam clouds the same, field by field and particle by particle
(matched by origId)? Ascii clouds (writePrecision 17 keeps every bit of a
double); per kind counts, unique ids and the largest differences printed.

    python3 sameClouds.py TIMEDIR_A TIMEDIR_B [TOL]

TOL (default 0: bitwise) bounds the largest difference of position (m),
velocity (m/s), density (kg/m^3) and pressure (Pa) alike."""
import sys

from sphfoam.foamcase import cloud_values as values

FIELDS = ['positions', 'U', 'rho', 'p', 'mass', 'kind', 'patch']


def cloud(d):
    ids = [int(v) for v in values(d, 'origId')]
    if len(set(ids)) != len(ids):
        sys.exit(d + ': an origId appears twice')
    fields = {f: values(d, f) for f in FIELDS}
    for f, v in fields.items():
        if len(v) != len(ids):
            sys.exit('%s: %s has %d values for %d particles' % (d, f, len(v), len(ids)))
    return {i: {f: fields[f][k] for f in FIELDS} for k, i in enumerate(ids)}


def diff(a, b):
    if isinstance(a, tuple):
        return max(abs(x - y) for x, y in zip(a, b))
    return abs(a - b)


def main():
    a, b = sys.argv[1], sys.argv[2]
    tol = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0
    ca, cb = cloud(a), cloud(b)
    kinds = lambda c: {k: sum(1 for p in c.values() if p['kind'] == k) for k in (0, 1, 2)}
    print('particles', len(ca), len(cb), 'per kind', kinds(ca), kinds(cb))
    if set(ca) != set(cb):
        sys.exit('the clouds hold different particles: %d only in A, %d only in B'
                 % (len(set(ca) - set(cb)), len(set(cb) - set(ca))))
    worst = {f: 0.0 for f in FIELDS}
    for i in ca:
        for f in FIELDS:
            worst[f] = max(worst[f], diff(ca[i][f], cb[i][f]))
    print('largest difference', ' '.join('%s %.3g' % (f, v) for f, v in worst.items()))
    bad = [f for f, v in worst.items() if v > tol]
    if bad:
        sys.exit('differ beyond %g in %s' % (tol, ' '.join(bad)))
    print('same' if tol == 0 else 'within %g' % tol)


main()
