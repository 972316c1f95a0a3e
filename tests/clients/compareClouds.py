"""Compare two ascii sphFoam clouds particle by particle (matched by origId):
max position difference must be below TOL (m).

    python3 compareClouds.py TIMEDIR_A TIMEDIR_B TOL"""
import re
import sys


def body(path):
    text = open(path).read()
    text = text[text.index('}', text.index('FoamFile')) + 1:]
    text = re.sub(r'//.*', '', text)
    return text


def read_positions(d):
    t = body(d + '/lagrangian/sphCloud/positions')
    return [tuple(map(float, m)) for m in re.findall(r'\(([^ ()]+) ([^ ()]+) ([^ ()]+)\)', t)]


def read_labels(d, name):
    t = body(d + '/lagrangian/sphCloud/' + name).split('(', 1)[1].rsplit(')', 1)[0]
    return list(map(int, t.split()))


def read_cloud(d):
    """Positions by origId"""
    return dict(zip(read_labels(d, 'origId'), read_positions(d)))


def differences(pa, pb):
    """Per-particle largest component difference; None if the particles differ"""
    if set(pa) != set(pb) or not pa:
        return None
    return [max(abs(x - y) for x, y in zip(pa[k], pb[k])) for k in pa]


if __name__ == '__main__':
    a, b, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    pa, pb = read_cloud(a), read_cloud(b)
    d = differences(pa, pb)
    if d is None:
        print('FAIL: different particles', len(pa), len(pb)); sys.exit(1)
    dmax = max(d)
    print('%d particles, max position difference %.3e m (tol %g)' % (len(pa), dmax, tol))
    sys.exit(0 if dmax <= tol else 1)
