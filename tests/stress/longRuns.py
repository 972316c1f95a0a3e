#!/usr/bin/python3
"""Health of the long runs of tests/stress/run -long, one row a run.

    longRuns.py OUT.csv NAME=CASE[:depth[:period]] ...

Per run: whether it ran through (sphFoam's End line, no divergence stop),
the last cloudStatistics row's time, the largest
|rho/rho0 - 1| and fluid speed over the run and over its last fifth, the
mass error, fluid outside the mesh and non-finite counts (cloudStatistics),
and the energy change E(end) - E(0) and largest rise over an earlier
minimum, in units of the initial potential energy above y = 0 (M g d/2 for
a tank of depth d at rest). For a
shaken tank (a period given) the largest wall elevation (waveGauges'
first gauge, about its still level) in each forcing period, which grows
at resonance. Writes OUT.csv and prints the table.
"""
import csv
import math
import os
import re
import sys

from sphfoam.csvio import read_dicts as rows
from sphfoam.foamcase import function_object_file
from sphfoam.series import largest_rise

G = 9.81


def main(argv):
    out, specs = argv[1], argv[2:]
    table = []
    for spec in specs:
        name, rest = spec.split('=', 1)
        parts = rest.split(':')
        case = parts[0]
        depth = float(parts[1]) if len(parts) > 1 else 1.0
        period = float(parts[2]) if len(parts) > 2 else 0.0
        log = open(os.path.join(case, 'log.sphFoam')).read()
        S = rows(function_object_file(case, r'cloudStatistics\.csv'))
        t = [float(r['t']) for r in S]
        late = [r for r in S if float(r['t']) >= 0.8*t[-1]]
        E = [float(r['energy']) for r in S]
        fail = re.search(r'SPH run diverged at time (\S+) \(step \d+[^)]*\): (.*)', log)
        rise = largest_rise(E)
        # The scale: the fluid's initial potential energy above y = 0 (the
        # floor): M g d/2 for a tank of depth d at rest
        PE0 = float(S[0]['potential'])
        r = dict(
            run=name, stable=fail is None and re.search(r'^End:', log, re.M) is not None,
            end=t[-1],
            failure=('t = %s s: %s' % fail.groups()) if fail else '',
            max_density_deviation=max(float(x['maxDensity']) for x in S),
            late_max_density_deviation=max(float(x['maxDensity']) for x in late),
            max_speed=max(float(x['maxSpeed']) for x in S),
            late_max_speed_sqrt_gd=max(float(x['maxSpeed']) for x in late)/math.sqrt(G*depth),
            mass_error=max(abs(float(x['massError'])) for x in S),
            max_outside=max(int(x['nOutside']) for x in S),
            max_non_finite=max(int(x['nNonFinite']) for x in S),
            energy_change_PE0=(E[-1] - E[0])/PE0,
            energy_rise_PE0=rise/PE0,
            wall_elevation_per_period='')
        if period > 0:
            g = rows(function_object_file(case, r'waveGauges\.csv'))
            key = [k for k in g[0] if k != 't'][0]
            eta0 = float(g[0][key])
            peaks = []
            k = 0
            while (k + 1)*period <= float(g[-1]['t']) + 1e-9:
                seg = [abs(float(x[key]) - eta0) for x in g if k*period <= float(x['t']) < (k + 1)*period]
                peaks.append(max(seg)/depth if seg else math.nan)
                k += 1
            r['wall_elevation_per_period'] = ' '.join('%.3f' % p for p in peaks)
        table.append(r)

    with open(out, 'w') as f:
        w = csv.DictWriter(f, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    for r in table:
        print('%s: %s to t = %g s%s' % (r['run'], 'stable' if r['stable'] else 'FAILED', r['end'],
                                         (' (' + r['failure'] + ')') if r['failure'] else ''))
        print('    max |rho/rho0-1| %.4f (last fifth %.4f), max speed %.3f m/s (last fifth %.4f sqrt(g d)),'
              ' mass error %.1e, outside %d, non-finite %d'
              % (r['max_density_deviation'], r['late_max_density_deviation'], r['max_speed'],
                 r['late_max_speed_sqrt_gd'], r['mass_error'], r['max_outside'], r['max_non_finite']))
        print('    energy change %.2e PE(0), largest rise %.2e PE(0)'
              % (r['energy_change_PE0'], r['energy_rise_PE0']))
        if r['wall_elevation_per_period']:
            print('    wall elevation / d, largest per period: ' + r['wall_elevation_per_period'])
    return 0 if all(r['stable'] for r in table) else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv))
