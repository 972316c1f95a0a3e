#!/usr/bin/python3
"""Still tank's free surface from a cloud .vtp: the highest fluid particle
and the number of fluid particles above the level 'top' (splashed or
spread from the surface), in dx.

    stillSurface.py cloud.vtp dx top [--max LEVEL]

--max: exit 1 when the highest fluid particle is above LEVEL (m) or any
fluid particle is above top + dx.
"""
import sys

from sphfoam.foamcase import read_vtp


def main(argv):
    args = argv[1:]
    level = None
    if '--max' in args:
        i = args.index('--max')
        level = float(args[i + 1])
        del args[i:i + 2]
    path, dx, top = args[0], float(args[1]), float(args[2])
    x, arrays = read_vtp(path)
    ys = [p[1] for p, k in zip(x, arrays['kind']) if k == 0]
    highest = max(ys)
    above = sum(1 for y in ys if y > top + dx)
    print('highest fluid particle %.6f m (%+.3f dx from %g); fluid above'
          ' it + dx: %d' % (highest, (highest - top)/dx, top, above))
    if level is not None:
        ok = highest <= level and above == 0
        print('surface below %g m and nothing above: %s' % (level, 'yes' if ok else 'NO'))
        return 0 if ok else 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
