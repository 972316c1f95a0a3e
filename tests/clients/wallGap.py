#!/usr/bin/python3
"""Distance from a wall plane to the first fluid row, from a cloud .vtp:
the fluid particles are binned by dx along the wall; in each bin the one
nearest the wall gives a gap; the median over bins is printed, in dx,
for the floor (y = floor) and the left wall (x = wall), with the count of
fluid particles past either plane (leaks). Adami walls keep the water
where it was generated, dx/2 off the wall; dynamic walls with
Lennard-Jones hold it about 1.5 dx off.

    wallGap.py cloud.vtp dx [floor wall xmax ymax] [--check lo hi]

--check: exit 1 unless both median gaps lie in [lo, hi] dx and nothing
leaked. Bins are used only up to xmax along the floor and ymax up the wall
(where there is water over the floor / beside the wall).
"""
import sys
import statistics

from sphfoam.foamcase import read_vtp


def main(argv):
    args = [a for a in argv[1:]]
    check = None
    if '--check' in args:
        i = args.index('--check')
        check = (float(args[i + 1]), float(args[i + 2]))
        del args[i:i + 3]
    path, dx = args[0], float(args[1])
    floor, wall, xmax, ymax = (list(map(float, args[2:6])) + [0, 0, 1e30, 1e30])[:4] \
        if len(args) > 2 else (0.0, 0.0, 1e30, 1e30)
    x, arrays = read_vtp(path)
    kind = arrays['kind']
    fluid = [p for p, k in zip(x, kind) if k == 0]
    gaps = {}
    for name, along, across, plane, limit in (
            ('floor', 0, 1, floor, xmax), ('left wall', 1, 0, wall, ymax)):
        bins = {}
        for p in fluid:
            if p[along] > limit:
                continue
            b = int(p[along]//dx)
            d = p[across] - plane
            bins[b] = min(bins.get(b, 1e30), d)
        gaps[name] = statistics.median(bins.values())/dx if bins else float('nan')
    leaks = sum(1 for p in fluid if p[0] < wall or p[1] < floor)
    print('first fluid row: floor %.3f dx, left wall %.3f dx (median over bins of dx);'
          ' fluid past the planes: %d' % (gaps['floor'], gaps['left wall'], leaks))
    if check:
        ok = all(check[0] <= g <= check[1] for g in gaps.values()) and leaks == 0
        print('gaps within [%g, %g] dx and no leak: %s' % (check[0], check[1], 'yes' if ok else 'NO'))
        return 0 if ok else 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
