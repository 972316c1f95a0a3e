#!/usr/bin/python3
"""Check the figures sphPressureCompare wrote (damBreakPressure.csv): every
named run is there and each of its figures is finite; optional bounds.

    pressureFigures.py FILE RUN [RUN ...] [--bound RUN:FIGURE:LO:HI ...]
                       [--optional RUN:FIGURE ...]

Prints each run's figures; fails (exit 1) on a missing run, a non-finite
figure (but for the optional ones: a warning) or a figure outside its
bounds."""
import argparse
import math
import sys

from sphfoam.csvio import read_dicts

FIGURES = ('touch', 'impact', 'peak', 'peakAvg', 'plateau', 'noise', 'rmsH1', 'rmsH2',
           'rmsH1Surge', 'rmsH2Surge',
           'rmsH1Own', 'rmsH2Own', 'arrivalH1', 'arrivalH2')

ap = argparse.ArgumentParser()
ap.add_argument('file')
ap.add_argument('runs', nargs='+')
ap.add_argument('--bound', action='append', default=[])
ap.add_argument('--optional', action='append', default=[])
args = ap.parse_args()

rows = {r['label']: r for r in read_dicts(args.file)}
bad = []
for run in args.runs:
    if run not in rows:
        bad.append('%s: no row (rows: %s)' % (run, ', '.join(rows)))
        continue
    r = rows[run]
    print(run + ': ' + ' '.join('%s %.4g' % (k, float(r[k])) for k in FIGURES))
    for k in FIGURES:
        if not math.isfinite(float(r[k])):
            if '%s:%s' % (run, k) in args.optional:
                print('WARNING %s: %s is %s (optional)' % (run, k, r[k]))
            else:
                bad.append('%s: %s is %s' % (run, k, r[k]))
for b in args.bound:
    run, k, lo, hi = b.rsplit(':', 3)
    v = float(rows[run][k]) if run in rows else float('nan')
    if not float(lo) <= v <= float(hi):
        bad.append('%s: %s %.4g outside [%s, %s]' % (run, k, v, lo, hi))
for b in bad:
    print('FAIL', b)
sys.exit(1 if bad else 0)
