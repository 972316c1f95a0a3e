"""Errors, tables and plot of the damBreakTimeVsError benchmark.

    errors.py runs.csv PREFIX [--validation DIR] [--reference REF.csv] [--tmax 3]

runs.csv: solver,resolution,elements,cores,wall_s_median,wall_s_all,status,csv
(one row per configuration, csv = its damBreakGauges output, status
completed or stopped: a stopped run's errors from what it wrote, its
resolution marked with the time it reached); REF.csv: one such
row, the interFoam reference (its csv relative to REF.csv; without it the
finest interFoam run of the sweep). Each run's front Z/a and height H/(2a)
against Martin & Moyce, against the interFoam reference and against the
Richardson extrapolation of the three finest sphFoam runs (sphfoam.
convergence), the last two split into mean bias and fluctuating part.
Writes PREFIX.csv, PREFIX_richardson.csv (the extrapolated series), PREFIX.png
(log-log error against median wall time, one line per solver and core
count) and PREFIX.txt (the tables, the observed orders p = log2(e(N)/e(2N)),
sphFoam's deviation ratio finest / quarter resolution, and for every
interFoam point whether a sphFoam run on the same cores has a lower
column-height error in less time)."""

import argparse
import csv
import math
import os
import sys

from sphfoam.convergence import deviation_split, extrapolate, observed_order
from sphfoam.csvio import read_columns
from sphfoam.series import NAN
from sphfoam.validation import damBreak


def split(run, ref, key, tmax):
    """(RMS, mean bias, fluctuating part) of run - ref at the reference's
    times T <= tmax (run interpolated)"""
    return deviation_split(run['T'], run[key], ref['T'], ref[key], tmax)


KEYS = (('front', 'Z_a'), ('height', 'H_2a'))


def interFoam_reference(path, rows):
    """The reference run: the row of the reference CSV (its csv relative to
    it) or, without one, the finest interFoam run of the sweep (most cores)"""
    if path:
        r = next(csv.DictReader(open(path)))
        r['data'] = read_columns(os.path.join(os.path.dirname(os.path.abspath(path)), r['csv']))
        r['label'] = 'interFoam %s (%s cores), the cached reference' % (r['resolution'], r['cores'])
        return r
    inter = [r for r in rows if r['solver'] == 'interFoam']
    if not inter:
        return None
    r = max(inter, key=lambda r: (r['n'], int(r['cores'])))
    r['label'] = 'interFoam %s (%s cores), the finest of the sweep' % (r['resolution'], r['cores'])
    return r


def richardson_reference(rows, tmax):
    """Richardson extrapolation of the three finest sphFoam runs at
    spacings ratio 2 apart (most cores): {'T', 'Z_a', 'H_2a'}, its three
    runs, and {key: (observed order, order used)}; None without three"""
    sph = [r for r in rows if r['solver'] == 'sphFoam']
    if not sph:
        return None
    cores = max(int(r['cores']) for r in sph)
    byN = {r['n']: r for r in sph if int(r['cores']) == cores}
    fine = [n for n in sorted(byN, reverse=True) if n % 4 == 0 and n//2 in byN and n//4 in byN]
    if not fine:
        return None
    runs = [byN[fine[0]//4], byN[fine[0]//2], byN[fine[0]]]
    ext, orders = {}, {}
    for name, key in KEYS:
        series = [([t for t in r['data']['T'] if t <= tmax],
                   [y for t, y in zip(r['data']['T'], r['data'][key]) if t <= tmax]) for r in runs]
        ext['T'], ext[key], p, used = extrapolate(series, 2.0)
        orders[name] = (p, used)
    return ext, runs, orders


def fmt(v, digits=4):
    return ('%%.%df' % digits) % v if math.isfinite(v) else '-'


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('runs')
    ap.add_argument('prefix')
    ap.add_argument('--validation', required=True)
    ap.add_argument('--reference', default='',
                    help='the interFoam reference: a one-row runs CSV (csv relative to it)')
    ap.add_argument('--tmax', type=float, default=3.0)
    args = ap.parse_args()

    mmZ, mmH = damBreak.martin_moyce(args.validation)

    rows = list(csv.DictReader(open(args.runs)))
    for r in rows:
        r.setdefault('status', 'completed')
        r['data'] = read_columns(r['csv'])
        r['wall'] = float(r['wall_s_median'])
        r['n'] = int(r['resolution'].replace('a/', '').split('x')[0])
        if r.get('status', 'completed') != 'completed':
            r['resolution'] += ' (stopped at %.2f s)' % r['data']['t'][-1]
        r['rms_front'], r['rms_height'] = damBreak.deviations(r['data'], mmZ, mmH, args.tmax)

    # The two references: interFoam (fine mesh) and extrapolated sphFoam
    ref = interFoam_reference(args.reference, rows)
    rex = richardson_reference(rows, args.tmax)
    for r in rows:
        for tag, data in (('ref', ref['data'] if ref else None), ('rex', rex[0] if rex else None)):
            for name, key in KEYS:
                v = split(r['data'], data, key, args.tmax) if data else (NAN,)*3
                r['%s_%s' % (tag, name)], r['%s_%s_bias' % (tag, name)], \
                    r['%s_%s_fluct' % (tag, name)] = v
    if rex:
        with open(args.prefix + '_richardson.csv', 'w') as f:
            f.write('T,Z_a,H_2a\n')
            for row in zip(rex[0]['T'], rex[0]['Z_a'], rex[0]['H_2a']):
                f.write('%.6g,%.6g,%.6g\n' % row)

    cols = ['solver', 'resolution', 'elements', 'cores', 'wall_s_median', 'wall_s_all', 'status',
            'rms_front', 'rms_height'] + ['%s_%s%s' % (tag, name, part)
                                          for tag in ('ref', 'rex') for name, key in KEYS
                                          for part in ('', '_bias', '_fluct')]
    with open(args.prefix + '.csv', 'w') as f:
        f.write(','.join(cols) + '\n')
        for r in rows:
            f.write(','.join(r[c] if isinstance(r[c], str) else '%.5g' % r[c] for c in cols) + '\n')

    lines = []
    lines.append('| solver | resolution | cells / particles | cores | wall s (median) '
                 '| RMS Z/a | RMS H/(2a) | Z/a vs interFoam ref | H/(2a) vs interFoam ref '
                 '| Z/a vs Richardson | H/(2a) vs Richardson |')
    lines.append('|---|---|---|---|---|---|---|---|---|---|---|')
    for r in rows:
        lines.append('| %s | %s | %s | %s | %.1f | %s | %s | %s | %s | %s | %s |'
                     % (r['solver'], r['resolution'], r['elements'], r['cores'], r['wall'],
                        fmt(r['rms_front'], 3), fmt(r['rms_height']), fmt(r['ref_front'], 3),
                        fmt(r['ref_height']), fmt(r['rex_front'], 3), fmt(r['rex_height'])))
    lines.append('')
    lines.append('RMS: against Martin & Moyce, T <= %g. References of the last four columns '
                 '(same window):' % args.tmax)
    lines.append('- interFoam ref: %s' % (ref['label'] if ref else 'none'))
    if rex:
        lines.append('- Richardson: sphFoam %s, %s cores, extrapolated pointwise '
                     '(ratio 2; the order from the RMS of successive differences, the '
                     'formal 1 where that is outside 0.5-4): %s'
                     % (', '.join(r['resolution'] for r in rex[1]), rex[1][0]['cores'],
                        '; '.join('%s observed p %s, used %s' % (name, fmt(p, 2), fmt(u, 2))
                                  for name, (p, u) in rex[2].items())))
    else:
        lines.append('- Richardson: none (no three sphFoam runs at a/N, a/2N, a/4N)')

    lines.append('')
    lines.append('Deviation = mean bias (run - reference) and fluctuating part (RMS about the bias):')
    lines.append('')
    lines.append('| solver | resolution | cores | Z/a ref bias | Z/a ref fluct | H/(2a) ref bias '
                 '| H/(2a) ref fluct | Z/a Rich. bias | Z/a Rich. fluct | H/(2a) Rich. bias '
                 '| H/(2a) Rich. fluct |')
    lines.append('|---|---|---|---|---|---|---|---|---|---|---|')
    for r in rows:
        lines.append('| %s | %s | %s | %s |' % (r['solver'], r['resolution'], r['cores'], ' | '.join(
            fmt(r['%s_%s_%s' % (tag, name, part)], 3 if name == 'front' else 4)
            for tag in ('ref', 'rex') for name, key in KEYS for part in ('bias', 'fluct'))))

    # Observed orders between runs a factor 2 apart (same solver and cores)
    lines.append('')
    lines.append('Observed orders p = log2(e(N)/e(2N)):')
    lines.append('')
    errs = [('rms_front', 'Z/a M&M'), ('rms_height', 'H/(2a) M&M'),
            ('ref_front', 'Z/a interFoam ref'), ('ref_height', 'H/(2a) interFoam ref'),
            ('rex_front', 'Z/a Richardson'), ('rex_height', 'H/(2a) Richardson')]
    lines.append('| solver | cores | N to 2N | ' + ' | '.join(t for k, t in errs) + ' |')
    lines.append('|---|---|---|' + '---|'*len(errs))
    for solver in ('interFoam', 'sphFoam'):
        for cores in sorted({r['cores'] for r in rows}, key=int):
            byN = {r['n']: r for r in rows if r['solver'] == solver and r['cores'] == cores}
            for n in sorted(byN):
                if 2*n in byN:
                    a, b = byN[n], byN[2*n]
                    lines.append('| %s | %s | %s to %s | %s |' % (
                        solver, cores, a['resolution'], b['resolution'],
                        ' | '.join(fmt(observed_order(a[k], b[k]), 2) for k, t in errs)))

    # The target: the deviation at the finest sphFoam run at most 0.6 of
    # the one at a quarter of its resolution
    lines.append('')
    for cores in sorted({r['cores'] for r in rows}, key=int):
        byN = {r['n']: r for r in rows if r['solver'] == 'sphFoam' and r['cores'] == cores}
        fine = [n for n in sorted(byN, reverse=True) if n % 4 == 0 and n//4 in byN]
        if fine:
            a, b = byN[fine[0]//4], byN[fine[0]]
            lines.append('%s cores: sphFoam %s / %s deviation ratio (target <= 0.6): %s' % (
                cores, b['resolution'], a['resolution'], ', '.join(
                    '%s %s' % (t, fmt(b[k]/a[k] if a[k] > 0 else NAN, 2))
                    for k, t in errs[2:])))

    # Does sphFoam beat every interFoam point (same cores)?
    inter = [r for r in rows if r['solver'] == 'interFoam']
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
            ('ref_front', 'RMS Z/a vs interFoam reference'),
            ('rex_front', 'RMS Z/a vs Richardson sphFoam'),
            ('rms_height', 'RMS H/(2a) vs Martin & Moyce'),
            ('ref_height', 'RMS H/(2a) vs interFoam reference'),
            ('rex_height', 'RMS H/(2a) vs Richardson sphFoam')]
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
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
