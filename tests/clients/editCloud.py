#!/usr/bin/python3
"""Damage one fluid particle of a written cloud, to provoke a failure.

    editCloud.py TIMEDIR intoWall X Y Z   move the first fluid particle to
                                          (X Y Z) (ascii positions)
    editCloud.py TIMEDIR jitter A SEED    move every fluid particle by a
                                          uniform random offset in [-A, A]
                                          along x and y (ascii positions)
    editCloud.py TIMEDIR nan FIELD N      set the first component of FIELD
                                          of the N-th fluid particle to NaN
                                          (binary fields: an ascii file
                                          cannot hold a NaN)

TIMEDIR is a time directory holding lagrangian/sphCloud/. Prints what it
changed; exits non-zero when the file is not in the expected format.
"""
import math
import random
import re
import struct
import sys

SIZES = {'labelField': ('i', 1), 'scalarField': ('d', 1), 'vectorField': ('d', 3)}


def read(path):
    data = open(path, 'rb').read()
    cls = re.search(rb'class\s+(\w+);', data).group(1).decode()
    binary = re.search(rb'format\s+binary;', data) is not None
    head_end = data.index(b'}', data.index(b'FoamFile')) + 1
    m = re.compile(rb'\n(\d+)\n\(').search(data, head_end)
    if m is None:
        sys.exit('%s: no list of values (a uniform list?)' % path)
    return data, cls, binary, int(m.group(1)), m.end()


def fluid_indices(cloud):
    data, cls, binary, n, start = read(cloud + '/kind')
    if binary:
        kinds = struct.unpack_from('<%di' % n, data, start)
    else:
        kinds = [int(v) for v in data[start:].split(b')')[0].split()]
    return [i for i, k in enumerate(kinds) if k == 0]


def main():
    time_dir, what = sys.argv[1], sys.argv[2]
    cloud = time_dir + '/lagrangian/sphCloud'
    fluid = fluid_indices(cloud)
    if what in ('intoWall', 'jitter'):
        path = cloud + '/positions'
        text = open(path).read()
        head_end = text.index('}', text.index('FoamFile')) + 1
        m = re.compile(r'\n(\d+)\n\(\n').search(text, head_end)
        if m is None:
            sys.exit('%s: not an ascii list of positions' % path)
        lines = text[m.end():].split('\n')
        if what == 'intoWall':
            i = fluid[0]
            old = lines[i]
            lines[i] = re.sub(r'^\([^)]*\)', '(%s %s %s)' % tuple(sys.argv[3:6]), old)
            print('particle %d: %s -> %s' % (i, old, lines[i]))
        else:
            amplitude, rng = float(sys.argv[3]), random.Random(int(sys.argv[4]))
            for i in fluid:
                p = re.match(r'^\(([^)]*)\)(.*)$', lines[i])
                x, y, z = map(float, p.group(1).split())
                x += rng.uniform(-amplitude, amplitude)
                y += rng.uniform(-amplitude, amplitude)
                lines[i] = '(%r %r %r)%s' % (x, y, z, p.group(2))
            print('%d fluid particles moved by up to %g' % (len(fluid), amplitude))
        open(path, 'w').write(text[:m.end()] + '\n'.join(lines))
    elif what == 'nan':
        field, nth = sys.argv[3], int(sys.argv[4])
        path = cloud + '/' + field
        data, cls, binary, n, start = read(path)
        if not binary or cls not in SIZES:
            sys.exit('%s: need a binary scalar or vector field, found %s %s'
                     % (path, 'binary' if binary else 'ascii', cls))
        fmt, ncmpt = SIZES[cls]
        i = fluid[nth]
        offset = start + 8*ncmpt*i
        old = struct.unpack_from('<d', data, offset)[0]
        data = data[:offset] + struct.pack('<d', math.nan) + data[offset + 8:]
        open(path, 'wb').write(data)
        print('particle %d: %s %g -> nan' % (i, field, old))
    else:
        sys.exit('unknown edit ' + what)


if __name__ == '__main__':
    main()
