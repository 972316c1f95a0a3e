"""Errors, table and plot of the damBreakTimeVsError benchmark.

    errors.py runs.csv PREFIX [--validation DIR] [--tmax 3]

runs.csv: solver,resolution,elements,cores,wall_s_median,wall_s_all,csv (one
row per configuration, csv = its damBreakGauges output). Writes PREFIX.csv,
PREFIX.png (log-log error against median wall time, one line per solver and
core count) and PREFIX.txt (table, and for every interFoam point whether a
sphFoam run on the same cores has a lower column-height error in less
time)."""

import argparse
import csv
import math
import sys

from sphfoam.csvio import read_columns
from sphfoam.series import rms_deviation
from sphfoam.validation import damBreak


def deviation(run, ref, key, tmax):
    """RMS of run - ref at the reference's times T <= tmax (run interpolated)."""
    return rms_deviation(run['T'], run[key], ref['T'], ref[key], tmax)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('runs')
    ap.add_argument('prefix')
    ap.add_argument('--validation', required=True)
    ap.add_argument('--tmax', type=float, default=3.0)
    args = ap.parse_args()

    mmZ, mmH = damBreak.martin_moyce(args.validation)

    rows = list(csv.DictReader(open(args.runs)))
    for r in rows:
        r['data'] = read_columns(r['csv'])
        r['wall'] = float(r['wall_s_median'])
        r['n'] = int(r['resolution'].replace('a/', '').split('x')[0])
        r['rms_front'], r['rms_height'] = damBreak.deviations(r['data'], mmZ, mmH, args.tmax)

    # Finest interFoam run, most cores: the self-consistency reference
    inter = [r for r in rows if r['solver'] == 'interFoam']
    ref = max(inter, key=lambda r: (r['n'], int(r['cores']))) if inter else None
    for r in rows:
        if ref is None or r is ref:
            r['ref_front'] = r['ref_height'] = float('nan') if ref is None else 0.0
        else:
            r['ref_front'] = deviation(r['data'], ref['data'], 'Z_a', args.tmax)
            r['ref_height'] = deviation(r['data'], ref['data'], 'H_2a', args.tmax)

    cols = ['solver', 'resolution', 'elements', 'cores', 'wall_s_median', 'wall_s_all',
            'rms_front', 'rms_height', 'ref_front', 'ref_height']
    with open(args.prefix + '.csv', 'w') as f:
        f.write(','.join(cols) + '\n')
        for r in rows:
            f.write(','.join(r[c] if isinstance(r[c], str) else '%.5g' % r[c] for c in cols) + '\n')

    lines = []
    lines.append('| solver | resolution | cells / particles | cores | wall s (median) '
                 '| RMS Z/a | RMS H/(2a) | Z/a vs finest interFoam | H/(2a) vs finest interFoam |')
    lines.append('|---|---|---|---|---|---|---|---|---|')
    for r in rows:
        lines.append('| %s | %s | %s | %s | %.1f | %.3f | %.4f | %.3f | %.4f |'
                     % (r['solver'], r['resolution'], r['elements'], r['cores'], r['wall'],
                        r['rms_front'], r['rms_height'], r['ref_front'], r['ref_height']))
    if ref is not None:
        lines.append('')
        lines.append('Reference of the last two columns: interFoam %s on %s cores.'
                     % (ref['resolution'], ref['cores']))

    # Does sphFoam beat every interFoam point (same cores)?
    lines.append('')
    for cores in sorted({r['cores'] for r in rows}, key=int):
        sph = [r for r in rows if r['solver'] == 'sphFoam' and r['cores'] == cores]
        for i in [r for r in inter if r['cores'] == cores]:
            better = [s for s in sph if s['wall'] < i['wall'] and s['rms_height'] < i['rms_height']]
            if better:
                b = min(better, key=lambda s: s['wall'])
                lines.append('%s cores: interFoam %s (%.1f s, RMS H/(2a) %.4f) is beaten by '
                             'sphFoam %s (%.1f s, %.4f)' % (cores, i['resolution'], i['wall'],
                             i['rms_height'], b['resolution'], b['wall'], b['rms_height']))
                continue
            faster = [s for s in sph if s['wall'] < i['wall']]
            lower = [s for s in sph if s['rms_height'] < i['rms_height']]
            msg = '%s cores: interFoam %s (%.1f s, RMS H/(2a) %.4f) is NOT beaten' % (
                cores, i['resolution'], i['wall'], i['rms_height'])
            if faster:
                f = min(faster, key=lambda s: s['rms_height'])
                msg += '; best sphFoam in less time %s (%.1f s) has %.4f (%.0f %% higher)' % (
                    f['resolution'], f['wall'], f['rms_height'],
                    100*(f['rms_height']/i['rms_height'] - 1))
            if lower:
                l = min(lower, key=lambda s: s['wall'])
                msg += '; the fastest sphFoam with a lower error, %s, takes %.1f s (%.1fx)' % (
                    l['resolution'], l['wall'], l['wall']/i['wall'])
            if not faster and not lower:
                msg += ': no sphFoam run is faster or more accurate'
            lines.append(msg)
    text = '\n'.join(lines)
    print(text)
    open(args.prefix + '.txt', 'w').write(text + '\n')

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    keys = [('rms_front', 'RMS Z/a vs Martin & Moyce'),
            ('rms_height', 'RMS H/(2a) vs Martin & Moyce'),
            ('ref_front', 'RMS Z/a vs finest interFoam'),
            ('ref_height', 'RMS H/(2a) vs finest interFoam')]
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5))
    colours = {'interFoam': 'tab:blue', 'sphFoam': 'tab:red'}
    for ax, (key, title) in zip(axes.flat, keys):
        for solver in ('interFoam', 'sphFoam'):
            for cores in sorted({r['cores'] for r in rows}, key=int):
                pts = sorted([r for r in rows if r['solver'] == solver and r['cores'] == cores
                              and r[key] > 0 and math.isfinite(r[key])], key=lambda r: r['wall'])
                if not pts:
                    continue
                ax.loglog([r['wall'] for r in pts], [r[key] for r in pts],
                          'o-' if cores != '1' else 's--', color=colours.get(solver, 'k'),
                          mfc='none' if cores == '1' else None,
                          label='%s, %s core%s' % (solver, cores, '' if cores == '1' else 's'))
                for r in pts:
                    ax.annotate(r['resolution'], (r['wall'], r[key]), fontsize=7,
                                textcoords='offset points', xytext=(3, 3))
        ax.set(xlabel='wall time (s, median)', ylabel='error', title=title)
        ax.grid(alpha=0.3, which='both')
        if ax.lines:
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.prefix + '.png', dpi=110)
    print('wrote %s.csv, %s.txt and %s.png' % ((args.prefix,)*3))


if __name__ == '__main__':
    sys.exit(main())
