"""Errors and table of the damBreakPressureTimeVsError benchmark.

    errors.py runs.csv PREFIX [--validation DIR]

runs.csv: solver,resolution,elements,cores,wall_s,status,case (one row per run of
tutorials/damBreakPressure). Each run's downstream-wall sensor (interFoam's
probes, sphFoam's `sensor` face mean) through the figures of
sphfoam.validation.damBreakPressure (bin/sphPressureCompare), plus the first
peak's 5 ms centred average, against Buchner P1: the impact time (tau),
the 5 ms peak and the quasi-static mean (relative), and the noise (p/(rho g
H)). Writes PREFIX.csv and PREFIX.txt (the table, and each figure's error
against the issue's target: arrival +-0.05, peak +-30 %, mean +-10 %,
noise <= 0.05; the observed orders of the errors between runs a factor 2
apart in resolution)."""

import argparse
import csv
import math
import sys

from sphfoam.convergence import observed_order
from sphfoam.series import NAN, moving_average
from sphfoam.validation import damBreakPressure as dbp

H, G, RHO, RHO_AIR = 0.6, 9.81, 1000.0, 1.0
PEAK_AVERAGE = 0.005            # the peak's centred average, s
TARGETS = {'arrival': 0.05, 'peak5': 0.30, 'plateau': 0.10, 'noise': 0.05}


def figures(case, label):
    """The sensor's figures of a case: damBreakPressure's, plus peak5"""
    tref = math.sqrt(H/G)
    pressures, _ = dbp.read_run(label, case, G, RHO_AIR)
    pr = dict(pressures).get(label)
    if pr is None:
        return None
    ts, ps, ys = pr
    T, P = [t/tref for t in ts], [p/(RHO*G*H) for p in ps]
    f = dbp.pressure_figures(T, P, True, tref)
    f['peak5'] = NAN
    if math.isfinite(f['impact']):
        t0 = f['impact'] if math.isnan(f['touch']) else min(f['touch'], f['impact'])
        A = moving_average(T, P, PEAK_AVERAGE/tref)
        span = [a for t, a in zip(T, A) if t0 <= t <= f['impact'] + dbp.PEAK_SPAN]
        f['peak5'] = max(span) if span else NAN
    return f


def resolution(r):
    """Resolution as a number that doubles with refinement: 1/cell size
    (interFoam, '0.02m') or N (sphFoam, 'H/40')"""
    res = r['resolution']
    return float(res[2:]) if res.startswith('H/') else 1/float(res.rstrip('m'))


def fmt(v, f='%.3f'):
    return f % v if isinstance(v, float) and math.isfinite(v) else '-'


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('runs')
    ap.add_argument('prefix')
    ap.add_argument('--validation', required=True)
    args = ap.parse_args()

    exp = dbp.Experiments(args.validation, H, G, RHO).figures(math.sqrt(H/G))[0]   # Buchner P1
    rows = list(csv.DictReader(open(args.runs)))
    for r in rows:
        f = figures(r['case'], r['solver']) or {}
        r.update({k: f.get(k, NAN) for k in ('impact', 'peak', 'peak5', 'plateau', 'noise')})
        r['e_arrival'] = r['impact'] - exp['impact']
        r['e_peak5'] = r['peak5']/exp['peak'] - 1
        r['e_plateau'] = r['plateau']/exp['plateau'] - 1
        r['e_noise'] = r['noise']
        r['passes'] = sum(1 for k, lim in TARGETS.items() if abs(r['e_' + k]) <= lim)

    cols = ['solver', 'resolution', 'elements', 'cores', 'wall_s', 'status', 'impact', 'peak',
            'peak5', 'plateau', 'noise', 'e_arrival', 'e_peak5', 'e_plateau', 'e_noise', 'passes']
    with open(args.prefix + '.csv', 'w') as fh:
        fh.write('# Buchner P1: impact %.4f tau, peak %.4f, plateau %.4f (p/(rho g H), '
                 'tau = t sqrt(g/H), H %g m)\n' % (exp['impact'], exp['peak'], exp['plateau'], H))
        fh.write(','.join(cols) + '\n')
        for r in rows:
            fh.write(','.join(r[c] if isinstance(r[c], str) else '%.5g' % r[c] for c in cols) + '\n')

    lines = ['| solver | resolution | cells / particles | cores | wall s | arrival - P1 (tau) '
             '| 5 ms peak (vs P1) | quasi-static mean (vs P1) | noise | targets met |',
             '|---|---|---|---|---|---|---|---|---|---|',
             '| Buchner P1 | experiment | | | | %s | %s (raw) | %s | - | |'
             % (fmt(exp['impact']), fmt(exp['peak']), fmt(exp['plateau']))]
    for r in rows:
        lines.append('| %s | %s | %s | %s | %.1f | %s | %s (%s %%) | %s (%s %%) | %s | %d of 4 |' % (
            r['solver'], r['resolution'] + ('' if r['status'] == 'completed' else ' (stopped)'),
            r['elements'], r['cores'], float(r['wall_s']),
            fmt(r['e_arrival'], '%+.3f'), fmt(r['peak5']), fmt(100*r['e_peak5'], '%+.0f'),
            fmt(r['plateau']), fmt(100*r['e_plateau'], '%+.1f'), fmt(r['noise'], '%.4f'),
            r['passes']))
    # Observed orders of |error| between runs a factor 2 apart in resolution
    lines += ['', 'Observed orders p = log2(|e(N)|/|e(2N)|) against Buchner P1 (noise: '
              'against 0):', '', '| solver | N to 2N | arrival | 5 ms peak | mean | noise |',
              '|---|---|---|---|---|---|']
    for solver in ('interFoam', 'sphFoam'):
        byN = {resolution(r): r for r in rows if r['solver'] == solver}
        for n in sorted(byN):
            m = [k for k in byN if abs(k/n - 2) < 1e-6]
            if m:
                a, b = byN[n], byN[m[0]]
                lines.append('| %s | %s to %s | %s |' % (solver, a['resolution'], b['resolution'],
                             ' | '.join(fmt(observed_order(abs(a['e_' + k]), abs(b['e_' + k])),
                                            '%.2f') for k in TARGETS)))
    lines.append('')
    lines.append('Impact: p > %g rho g H held on average %g ms; peak: %g ms centred average, '
                 'from the touch to %g tau after the impact (P1: its raw peak); mean over tau '
                 '%g-%g; noise: std about the %g ms average there. Targets: arrival +-%g tau, '
                 'peak +-%.0f %%, mean +-%.0f %%, noise <= %g.'
                 % (dbp.THRESHOLD, 1e3*dbp.PERSIST, 1e3*PEAK_AVERAGE, dbp.PEAK_SPAN,
                    dbp.WINDOW[0], dbp.WINDOW[1], 1e3*dbp.NOISE_AVERAGE, TARGETS['arrival'],
                    100*TARGETS['peak5'], 100*TARGETS['plateau'], TARGETS['noise']))
    text = '\n'.join(lines)
    print(text)
    open(args.prefix + '.txt', 'w').write(text + '\n')
    print('wrote %s.csv and %s.txt' % (args.prefix, args.prefix))


if __name__ == '__main__':
    sys.exit(main())
