#!/usr/bin/python3
"""The stability map from the cells tests/stress/run ran.

    stabilityMap.py CELLS OUT [--prefix P] [--expect SET:PARAM:VALUE:stable|fail|unstable|REASON ...]
                    [--maxRise F]

Per cell (a case folder written by runCell): stable (reached its end time
with exit status 0), the failure's time and reason (the divergence stop's
first line), the largest |rho/rho0 - 1| (cloudStatistics, every step), and
the energy budget, each as a fraction of the potential energy the collapse
releases (dPE = PE(0) - min PE over the run):
    rise       largest rise of E = kinetic + potential + elastic over an
               earlier minimum: the scheme creating energy (should be 0)
    dissipated (E(0) - E(end))/dPE
plus the RMS front and height against Martin & Moyce (T <= 3) where the
run reached T = 3. Writes OUT/P.csv, OUT/P.png (the map) and
OUT/P_energy.png (energy over time of each set's base cell); prints the
table. --expect makes it a test: each named cell must be stable, or be
stopped by the divergence stop (fail) or for that reason, or either be
stopped or create more energy than --maxRise (unstable); --maxRise
bounds every stable cell's energy rise.
"""
import argparse
import csv
import math
import os
import re
import sys

from sphfoam import experiments
from sphfoam.csvio import read_columns, read_dicts as read_rows
from sphfoam.series import largest_rise
from sphfoam.validation import damBreak

SWEEP_ORDER = ['acousticCoeff', 'c0', 'xsph', 'hdx', 'N']
SWEEP_LABEL = {'acousticCoeff': 'acoustic Ca', 'c0': 'c0 / sqrt(gH)', 'xsph': 'XSPH epsilon',
               'hdx': 'h/dx', 'N': 'resolution a/N'}
# Each set's own value of a sweep's parameter, where its base cell is drawn
# (run's isBase skips these values; the two lists change together)
BASE = {'acousticCoeff': {'*': '0.25'}, 'c0': {'paper': '14.1', '*': '10'},
        'xsph': {'*': '0.03'}, 'hdx': {'*': '1.3'}}


def cell(path):
    set_, param, value, N, end = open(os.path.join(path, 'cell')).read().split()
    rc, seconds = open(os.path.join(path, 'rc')).read().split()
    log = open(os.path.join(path, 'log.sphFoam')).read()
    entries = os.path.join(path, 'entries')
    r = dict(set=set_, parameter=param, value=value, N=int(N), end=float(end),
             rc=int(rc), seconds=int(seconds), path=path,
             entries=open(entries).read().strip() if os.path.exists(entries) else '')
    m = re.search(r'SPH run diverged at time (\S+) \(step (\d+)[^)]*\): (.*)', log)
    r['failure'] = m.group(3).strip() if m else ''
    r['failure_time'] = float(m.group(1)) if m else ''
    if not m and r['rc'] != 0:
        e = re.search(r'FOAM FATAL[^\n]*\n([^\n]*)', log)
        r['failure'] = 'error: ' + (e.group(1).strip() if e else 'exit %d' % r['rc'])
    cause = re.search(r'Likely cause:\n\s*- ([^\n]*)', log)
    r['cause'] = cause.group(1)[:90] if cause else ''
    steps = re.search(r'^End: (\d+) steps', log, re.M)
    r['steps'] = int(steps.group(1)) if steps else (int(m.group(2)) if m else 0)

    stats = os.path.join(path, 'postProcessing', 'statistics', '0', 'cloudStatistics.csv')
    rows = read_rows(stats) if os.path.exists(stats) else []
    r['t_reached'] = float(rows[-1]['t']) if rows else 0.0
    r['stable'] = r['rc'] == 0 and r['t_reached'] >= r['end'] - 1e-6
    r['max_density_deviation'] = max((float(x['maxDensity']) for x in rows), default=math.nan)
    r['energy'] = []
    if rows and 'energy' in rows[0]:
        E = [float(x['energy']) for x in rows]
        PE = [float(x['potential']) for x in rows]
        drop = PE[0] - min(PE)
        rise = largest_rise(E)
        r['energy_rise'] = rise/drop if drop > 0 else math.nan
        r['dissipated'] = (E[0] - E[-1])/drop if drop > 0 else math.nan
        r['energy'] = [(float(x['t']), (e - E[0])/drop if drop > 0 else math.nan)
                       for x, e in zip(rows, E)]
    else:
        r['energy_rise'] = r['dissipated'] = math.nan

    r['front_rms'] = r['height_rms'] = ''
    gauges = os.path.join(path, 'postProcessing', 'damBreak', '0', 'damBreak.csv')
    if os.path.exists(gauges):
        d = read_columns(gauges)
        if d['T'] and d['T'][-1] >= 3:
            mmZ, mmH = damBreak.martin_moyce(experiments.project_validation_dir())
            r['front_rms'], r['height_rms'] = damBreak.deviations(d, mmZ, mmH, 3)
    return r


def sweep_of(cells, set_, param):
    """The cells of one sweep, the set's base cell at its own value, by value"""
    out = [c for c in cells if c['set'] == set_ and c['parameter'] == param]
    base = [c for c in cells if c['set'] == set_ and c['parameter'] == 'base']
    for b in base:
        v = str(b['N']) if param == 'N' else BASE[param].get(set_, BASE[param]['*'])
        out.append(dict(b, parameter=param, value=v))
    return sorted(out, key=lambda c: float(c['value']))


def describe(c):
    if c['stable']:
        return 'stable (dev %.3f, rise %.4f)' % (c['max_density_deviation'], c['energy_rise'])
    if c['failure_time'] != '':
        return 'FAIL t=%.3g %s' % (c['failure_time'], c['failure'])
    return 'FAIL %s' % c['failure']


def plot_map(cells, sets, params, png):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle
    fig, axes = plt.subplots(1, len(params), figsize=(3.3*len(params), 0.9*len(sets) + 1.6),
                             squeeze=False)
    for ax, param in zip(axes[0], params):
        values = sorted({c['value'] for s in sets for c in sweep_of(cells, s, param)}, key=float)
        for j, s in enumerate(sets):
            for c in sweep_of(cells, s, param):
                i = values.index(c['value'])
                if c['stable']:
                    colour, text = '#7fc97f', '%.2f' % c['max_density_deviation']
                else:
                    colour = '#f0027f' if c['failure_time'] != '' else '#bbbbbb'
                    text = ('%.2fs' % c['failure_time']) if c['failure_time'] != '' else 'error'
                ax.add_patch(Rectangle((i, j), 0.95, 0.9, color=colour))
                ax.text(i + 0.47, j + 0.45, text, ha='center', va='center', fontsize=7)
        ax.set_xlim(0, len(values))
        ax.set_ylim(0, len(sets))
        ax.set_xticks([i + 0.47 for i in range(len(values))])
        ax.set_xticklabels(values, fontsize=8)
        ax.set_yticks([j + 0.45 for j in range(len(sets))])
        ax.set_yticklabels(sets if ax is axes[0][0] else [], fontsize=8)
        ax.set_xlabel(SWEEP_LABEL[param])
    fig.suptitle('Dam break stability map: green stable (max |rho/rho0 - 1|), '
                 'red failed (time of the stop)', fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def plot_energy(cells, sets, png):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for s in sets:
        base = [c for c in cells if c['set'] == s and c['parameter'] == 'base' and c['energy']]
        # A set whose base cell fails: also its stable cell of smallest Ca
        if base and not base[0]['stable']:
            base += sorted((c for c in cells if c['set'] == s and c['parameter'] == 'acousticCoeff'
                            and c['stable'] and c['energy']), key=lambda c: float(c['value']))[:1]
        for c in base:
            t, e = zip(*c['energy'])
            ax.plot(t, e, label='%s a/%d%s%s' % (
                s, c['N'], '' if c['parameter'] == 'base' else ' Ca %s' % c['value'],
                '' if c['stable'] else ' (stopped)'))
    ax.set(xlabel='t (s)', ylabel='(E(t) - E(0)) / (PE(0) - min PE)',
           title='Mechanical + elastic energy of the dam break')
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('cells')
    ap.add_argument('out')
    ap.add_argument('--prefix', default='stabilityMap')
    ap.add_argument('--expect', nargs='*', default=[])
    ap.add_argument('--maxRise', type=float, default=None)
    a = ap.parse_args()

    cells = [cell(os.path.join(a.cells, d)) for d in sorted(os.listdir(a.cells))
             if os.path.exists(os.path.join(a.cells, d, 'rc'))]
    if not cells:
        sys.exit('no cells in ' + a.cells)
    sets = [s for s in ['paper', 'default', 'dynamicWalls', 'Riemann']
            if any(c['set'] == s for c in cells)]
    params = [p for p in SWEEP_ORDER if any(c['parameter'] == p for c in cells)]

    fields = ['set', 'parameter', 'value', 'N', 'entries', 'end', 'stable', 'failure_time', 'failure',
              'cause', 'max_density_deviation', 'energy_rise', 'dissipated', 'steps',
              'seconds', 'front_rms', 'height_rms']
    with open(os.path.join(a.out, a.prefix + '.csv'), 'w') as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction='ignore')
        w.writeheader()
        for c in cells:
            w.writerow(c)

    print('%-13s %-14s %-6s %-4s %-58s %7s %6s %6s' %
          ('set', 'parameter', 'value', 'N', 'result', 'dissip', 'front', 'height'))
    for c in cells:
        print('%-13s %-14s %-6s %-4d %-58s %7.3f %6s %6s' % (
            c['set'], c['parameter'], c['value'] + (' +' if c['entries'] else ''), c['N'],
            describe(c)[:58], c['dissipated'],
            '%.3f' % c['front_rms'] if c['front_rms'] != '' else '-',
            '%.4f' % c['height_rms'] if c['height_rms'] != '' else '-'))
        if c['entries']:
            print('%42s with: %s' % ('', c['entries']))
        if not c['stable'] and c['cause']:
            print('%42s cause: %s' % ('', c['cause']))

    if params:
        plot_map(cells, sets, params, os.path.join(a.out, a.prefix + '.png'))
    plot_energy(cells, sets, os.path.join(a.out, a.prefix + '_energy.png'))

    ok = True
    for spec in a.expect:
        s, p, v, want = spec.split(':', 3)
        match = [c for c in cells if (c['set'], c['parameter'], c['value']) == (s, p, v)]
        if not match:
            print('expect %s: no such cell' % spec)
            ok = False
            continue
        c = match[0]
        stopped = not c['stable'] and c['failure_time'] != ''
        if want == 'unstable':
            # stopped, or run to the end creating energy: an instability
            # the stop had not caught yet
            rise = a.maxRise if a.maxRise is not None else 0.01
            good = stopped or (c['stable'] and c['energy_rise'] > rise)
        else:
            good = (c['stable'] if want == 'stable' else
                    stopped and want in ('fail', c['failure']))
        print('expect %s:%s:%s %s: %s -> %s' % (s, p, v, want, describe(c), 'ok' if good else 'WRONG'))
        ok = ok and good
    if a.maxRise is not None:
        unstable = {tuple(e.split(':', 3)[:3]) for e in a.expect if e.endswith(':unstable')}
        for c in cells:
            if (c['set'], c['parameter'], c['value']) in unstable:
                continue
            if c['stable'] and not c['energy_rise'] <= a.maxRise:
                print('energy rise %.4f of dPE in %s %s %s above %g' % (
                    c['energy_rise'], c['set'], c['parameter'], c['value'], a.maxRise))
                ok = False
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
