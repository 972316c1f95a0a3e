"""foamToVTK's conversion of the cloud holds every particle.

    python3 vtpPointCount.py CASE     (after foamToVTK -latestTime in CASE)"""
import glob
import os
import re
import sys

from sphfoam.foamcase import logged_particle_count

case = sys.argv[1]
expected = logged_particle_count(case)
files = sorted(glob.glob(os.path.join(case, 'VTK', 'lagrangian', 'sphCloud', '*.vtp')))
if not files:
    print('FAIL: foamToVTK wrote no cloud file'); sys.exit(1)
head = open(files[-1], 'rb').read(4000).decode('latin1')
n = int(re.search(r'NumberOfPoints=[\'"](\d+)[\'"]', head).group(1))
print(files[-1], 'points', n, 'expected', expected)
sys.exit(0 if n == expected else 1)
