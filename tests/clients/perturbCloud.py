#!/usr/bin/python3
"""Perturb the fluid particles of an ascii cloud in place: each fluid
particle's x and y move by amplitude*dx times a uniform number in [-1, 1]
(a fixed seed, so that runs compare), z is kept. For a perturbed start
(tests/suite/shiftingStillTank): the cloud is written once at the start
time (endTime = startTime, writeFormat ascii), perturbed, then run.

    perturbCloud.py CLOUD_DIR dx amplitude [seed]

CLOUD_DIR holds the v1706 'positions' ("(x y z) celli" per line in ascii)
and 'kind' (0 = fluid) files of one time.
"""
import os
import random
import re
import sys


def list_body(lines):
    """Index of the first and one past the last entry of an OpenFOAM list"""
    for i, l in enumerate(lines):
        if l.strip() == '(':
            start = i + 1
            break
    end = max(i for i, l in enumerate(lines) if l.strip() == ')')
    return start, end


def main(argv):
    cloud, dx, amp = argv[1], float(argv[2]), float(argv[3])
    rng = random.Random(int(argv[4]) if len(argv) > 4 else 1)
    with open(os.path.join(cloud, 'kind')) as f:
        klines = f.read().splitlines()
    k0, k1 = list_body(klines)
    kinds = [int(l) for l in klines[k0:k1]]
    with open(os.path.join(cloud, 'positions')) as f:
        plines = f.read().splitlines()
    p0, p1 = list_body(plines)
    if p1 - p0 != len(kinds):
        print('positions and kind differ in length: not an ascii cloud?')
        return 1
    entry = re.compile(r'^\(([^ ]+) ([^ ]+) ([^ ]+)\) (.*)$')
    moved = 0
    for i in range(p0, p1):
        m = entry.match(plines[i])
        if not m:
            print('cannot read %r' % plines[i])
            return 1
        if kinds[i - p0] != 0:
            continue
        x = float(m.group(1)) + amp*dx*rng.uniform(-1, 1)
        y = float(m.group(2)) + amp*dx*rng.uniform(-1, 1)
        plines[i] = '(%.17g %.17g %s) %s' % (x, y, m.group(3), m.group(4))
        moved += 1
    with open(os.path.join(cloud, 'positions'), 'w') as f:
        f.write('\n'.join(plines) + '\n')
    print('perturbed %d fluid particles by up to %g dx' % (moved, amp))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
