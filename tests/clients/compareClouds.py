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


a, b, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
pa = dict(zip(read_labels(a, 'origId'), read_positions(a)))
pb = dict(zip(read_labels(b, 'origId'), read_positions(b)))
if set(pa) != set(pb) or not pa:
    print('FAIL: different particles', len(pa), len(pb)); sys.exit(1)
dmax = max(max(abs(x - y) for x, y in zip(pa[k], pb[k])) for k in pa)
print('%d particles, max position difference %.3e m (tol %g)' % (len(pa), dmax, tol))
sys.exit(0 if dmax <= tol else 1)
