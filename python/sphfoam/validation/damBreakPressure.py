"""The MARIN dam break (tutorials/damBreakPressure): downstream-wall
pressure and water heights H1, H2 of interFoam and sphFoam runs against
Buchner (2002) and Zhou et al. (1999); bin/sphPressureCompare's work.

Each case is an interFoam or sphFoam run of the tutorial: interFoam's
`probes` of p across the sensor face (postProcessing/sensor/*/p; gauge
pressure p + rho_air g y, trapezoidal face mean) and `sets` of alpha.water
along the gauge lines (postProcessing/heights/<t>/H?_*.xy, h = integral of
alpha dy); sphFoam's wallPressureProbes `sensor` (LABEL: the face mean of
its sensorDiameter, or the centre value where that is not implemented;
LABEL centre: the centre column, where written) and `sensorFace` (LABEL
10pt: trapezoidal mean of ten points across the face), and waveGauges
`heights` (a gauge reading its base's height is dry: h = 0). Everything
is non-dimensional: tau = t sqrt(g/H), p/(rho g H), h/H (H = 0.6 m,
g = 9.81, rho = 1000).

Figures, per run (the experiments' own where they apply):
  touch       tau at which |p| first exceeds 0.1 rho g H (raw: the water's
              first contact, of either sign; not for Zhou, whose digitised
              curve has isolated blips long before the impact)
  impact      tau at which the face-mean pressure first exceeds 0.1 rho g H
              and stays there on average over the next 50 ms (the digitised
              Zhou curve holds isolated 0.1-0.16 blips 0.5 s before its
              rise); linear between the samples about the crossing
  peak        maximum of the face mean from the touch to 0.5 (tau) after
              the impact: raw, and of its 2 ms centred moving average (a
              sensor's rate)
  plateau     time mean over the quasi-static window tau in [3.5, 5.2]:
              after the first peak has decayed (Buchner P1 and Zhou settle
              at 0.50-0.56 from tau 3.3), before the rise to the second peak
              (Buchner P1 from tau 5.3, Zhou from 5.5)
  noise       standard deviation of the raw face mean about its 10 ms
              centred moving average, in the plateau window (simulations
              only: the digitised curves have no sample noise left)
  the ablation figures (doc/validation.md, MARIN wall-pressure noise):
  arrival     tau at which the raw face mean first exceeds 0.2 rho g H (no
              persistence asked), reported by the table as the difference
              from Buchner P1's (dArrival)
  peak5ms     maximum of the 5 ms centred moving average in the peak span
  mean55      time mean over tau in [3.5, 5.5]
  noise55     standard deviation of the raw face mean about its 10 ms
              centred moving average over tau in [3.5, 5.5]
  ringing55   the same about its 50 ms centred moving average: the
              acoustic ringing of 20-35 ms periods that a 10 ms average
              follows, and so noise55 misses (doc/validation.md, issue 23's
              fourth round); a smooth plateau reads about 0
  rms H1, H2  RMS of h/H against Zhou's, at Zhou's times in the run's span
              (tau >= 0): on the experiments' clock (all, and the surge
              alone: tau <= 5.2, before the bore reflected from the wall
              reaches H1 at about 5.3), and on the run's own clock (Zhou
              shifted onto this run's impact, all)

References: Buchner P1 (the sensor at y = 160 mm; the one file whose time
axis starts at the release) for the impact time; it and Zhou's P2 (y = 160
mm, D = 90 mm) for peak and plateau. Zhou's raw times do not start at the
release: the pressure file is shifted so that its rise falls on Buchner P1's,
and the heights by the same shift (both digitised from records on one clock:
their raw times both start at 3.32-3.36 s)."""

import csv
import glob
import math
import os
import sys

from .. import experiments, foamcase, pictures
from ..series import (NAN, arrival, impact, moving_average, rms_deviation, sample_std,
                      touch, window_mean)

THRESHOLD = 0.1             # impact: p/(rho g H) above this ...
PERSIST = 0.05              # ... on average over this long after, s
PEAK_SPAN = 0.5             # first peak within this much tau after impact
AVERAGE = 0.002             # sensor-rate average, s
NOISE_AVERAGE = 0.01        # noise about this moving average, s
WINDOW = (3.5, 5.2)         # quasi-static window, tau
ARRIVAL = 0.2              # ablation arrival: p/(rho g H) above this
AVERAGE5 = 0.005            # ablation peak: its 5 ms centred average, s
WINDOW55 = (3.5, 5.5)       # ablation mean and noise window, tau
RINGING_AVERAGE = 0.05      # ringing about this moving average, s
WET = 0.05                  # a gauge is wet from h > WET H
GAUGES = (('H1', 2.725), ('H2', 2.228))     # name, x (m)

# The table and the CSV: key, table heading, format
COLUMNS = [('label', 'run', '%s'), ('touch', 'touch', '%.3f'), ('impact', 'impact', '%.3f'),
           ('peak', 'peak raw', '%.3f'), ('peakTau', 'at tau', '%.3f'),
           ('peakAvg', 'peak 2ms', '%.3f'), ('plateau', 'plateau', '%.3f'),
           ('noise', 'noise', '%.4f'), ('rmsH1', 'rms H1', '%.4f'),
           ('rmsH2', 'rms H2', '%.4f'), ('rmsH1Surge', 'H1 surge', '%.4f'),
           ('rmsH2Surge', 'H2 surge', '%.4f'), ('rmsH1Own', 'H1 own', '%.4f'),
           ('rmsH2Own', 'H2 own', '%.4f'), ('arrivalH1', 'H1 wet', '%.2f'),
           ('arrivalH2', 'H2 wet', '%.2f'), ('dArrival', 'dArrival', '%.3f'),
           ('peak5ms', 'peak 5ms', '%.3f'), ('mean55', 'mean55', '%.3f'),
           ('noise55', 'noise55', '%.4f'), ('ringing55', 'ringing55', '%.4f')]


# Readers of a run --------------------------------------------------------------

def sph_heights(case):
    """waveGauges `heights`: {H1, H2: (t, h)} of the gauges at the MARIN
    gauges' x; a gauge reading its base's height is dry there
    (sphSampling::level), h = 0"""
    gauges = foamcase.wave_gauges(case, 'heights')
    if gauges is None:
        return None
    cols, rows = gauges
    out = {}
    for name, x in GAUGES:
        i = min(range(len(cols)), key=lambda k: abs(cols[k][0] - x))
        if abs(cols[i][0] - x) < 0.01:
            base = cols[i][1]
            out[name] = ([t for t, _ in rows],
                         [0.0 if r[i] <= base + 1e-9 else r[i] for _, r in rows])
    return out


def interfoam_heights(case):
    """interFoam's `heights` sets: {H1, H2: (t, h)}, h = integral of alpha dy"""
    out = {}
    for name, _ in GAUGES:
        ts, hs = foamcase.interfoam_line_integrals(case, 'heights', name)
        if ts:
            out[name] = (ts, hs)
    return out


def read_run(label, case, g, rhoAir):
    """[(label, (t, p, probe ys) or None)] and {H1, H2: (t, h)} of a case"""
    if glob.glob(os.path.join(case, 'postProcessing', 'sensor', '*', 'p')):
        return ([(label, foamcase.interfoam_gauge_pressure(case, g, rhoAir))],
                interfoam_heights(case))
    pressures = [(label, foamcase.wall_pressure(case, 'sensor')),
                 (label + ' centre', foamcase.wall_pressure(case, 'sensor', r'p_\d+_centre')),
                 (label + ' 10pt', foamcase.wall_pressure(case, 'sensorFace'))]
    pressures = [p for p in pressures if p[1] is not None or p[0] == label]
    return pressures, sph_heights(case) or {}


# Figures -------------------------------------------------------------------------

def pressure_figures(T, P, dims, tref, first=True):
    """Figures of a pressure series (tau, p/(rho g H)). dims: the series is
    a time-resolved simulation (its averages and noise are taken, s <->
    tau by tref); first: report the first contact"""
    imp = impact(T, P, PERSIST/tref, THRESHOLD)
    f = {'impact': imp, 'touch': touch(T, P, THRESHOLD) if first else NAN}
    idx = []
    if math.isnan(imp):
        f.update(peak=NAN, peakTau=NAN, peakAvg=NAN)
    else:
        t0 = imp if math.isnan(f['touch']) else min(f['touch'], imp)
        idx = [i for i, t in enumerate(T) if t0 <= t <= imp + PEAK_SPAN]
        if idx:
            i = max(idx, key=lambda k: P[k])
            f.update(peak=P[i], peakTau=T[i])
            if dims:
                A = moving_average(T, P, AVERAGE/tref)
                f['peakAvg'] = max(A[k] for k in idx)
            else:
                f['peakAvg'] = NAN
        else:
            f.update(peak=NAN, peakTau=NAN, peakAvg=NAN)
    f['plateau'] = window_mean(T, P, *WINDOW)
    f['mean55'] = window_mean(T, P, *WINDOW55)
    f['arrival'] = next((t for t, p in zip(T, P) if p > ARRIVAL), NAN)
    f['noise'] = f['noise55'] = f['ringing55'] = f['peak5ms'] = NAN
    if dims:
        A = moving_average(T, P, NOISE_AVERAGE/tref)
        A50 = moving_average(T, P, RINGING_AVERAGE/tref)
        for key, M, (a, b) in (('noise', A, WINDOW), ('noise55', A, WINDOW55),
                               ('ringing55', A50, WINDOW55)):
            d = [p - m for t, p, m in zip(T, P, M) if a <= t <= b]
            if len(d) > 1 and T[-1] >= b:
                f[key] = sample_std(d)
        if not math.isnan(imp) and idx:
            A5 = moving_average(T, P, AVERAGE5/tref)
            f['peak5ms'] = max(A5[k] for k in idx)
    return f


def height_figures(f, hn, zH, own, warn=None):
    """Adds to f the arrivals and RMS of the heights hn {H1, H2: (tau, h/H)}
    against Zhou's zH: on the experiments' clock (all, the surge), and
    shifted by own (this run's impact - Buchner's); warn: the label under
    which a gauge never wet is reported"""
    for k in ('H1', 'H2'):
        f['rms' + k] = f['rms%sOwn' % k] = f['rms%sSurge' % k] = f['arrival' + k] = NAN
        if k not in hn:
            continue
        sT, sH = hn[k]
        f['arrival' + k] = arrival(sT, sH, WET)
        if math.isnan(f['arrival' + k]) and warn is not None:
            print('%s: gauge %s never wet (h <= 0.05 H throughout): its RMS is that '
                  'of a dry gauge' % (warn, k), file=sys.stderr)
        for key, dt, tmax in (('rms' + k, 0.0, math.inf), ('rms%sOwn' % k, own, math.inf),
                              ('rms%sSurge' % k, 0.0, WINDOW[1])):
            f[key] = NAN if math.isnan(dt) else \
                rms_deviation(sT, sH, *zH[k], tmax=tmax, shift=dt, tmin=0.0)
    return f


class Experiments:
    """Buchner P1 and Zhou (pressure, heights) in tau, p/(rho g H), h/H,
    Zhou's clock shifted onto Buchner's impact"""

    def __init__(self, v, H, g, rho):
        tref, pref = math.sqrt(H/g), rho*g*H
        self.bT, self.bP = experiments.buchner_p1(v)
        zt, self.zP = experiments.zhou_pressure(v, pref)
        zh = experiments.zhou_heights(v, H)
        self.bImpact = impact(self.bT, self.bP, PERSIST/tref, THRESHOLD)
        self.zRise = impact(zt, self.zP, PERSIST, THRESHOLD)    # raw seconds
        self.shift = self.zRise - self.bImpact*tref             # Zhou's clock at the release
        self.zT = [(t - self.shift)/tref for t in zt]
        self.zH = {k: ([(t - self.shift)/tref for t, _ in s], [h for _, h in s])
                   for k, s in zh.items()}

    def figures(self, tref):
        b = pressure_figures(self.bT, self.bP, False, tref)
        b.update(label='Buchner 2002 P1', kind='experiment')
        z = pressure_figures(self.zT, self.zP, False, tref, first=False)
        z.update(label='Zhou 1999 P2', kind='experiment',
                 arrivalH1=arrival(*self.zH['H1'], WET), arrivalH2=arrival(*self.zH['H2'], WET))
        return [b, z]


# The comparison ------------------------------------------------------------------

def _fmt(v, f='%.3f'):
    return '-' if v is None or (isinstance(v, float) and math.isnan(v)) else f % v


def compare(runs, H, g, rho, rhoAir, v):
    """Prints the figures of the experiments and of each run LABEL=CASE;
    returns (experiments, rows of figures, [(label, tau, p, heights, main)])"""
    tref, pref = math.sqrt(H/g), rho*g*H
    exp = Experiments(v, H, g, rho)
    print('Zhou et al. 1999: raw times - %.4f s = time from release (pressure rise at raw '
          't = %.4f s put on Buchner P1\'s impact tau = %.3f); the heights shifted the same'
          % (exp.shift, exp.zRise, exp.bImpact))
    print('touch: |p| > %g rho g H; impact: p > %g rho g H, on average over the next %g ms; '
          'peak from the touch to %g (tau) after the impact, raw and %g ms average; plateau tau %g-%g; noise about '
          'the %g ms average'
          % (THRESHOLD, THRESHOLD, 1e3*PERSIST, PEAK_SPAN, 1e3*AVERAGE, WINDOW[0], WINDOW[1],
             1e3*NOISE_AVERAGE))
    results = exp.figures(tref)
    bArrival = results[0]['arrival']
    results[0]['dArrival'] = 0.0
    series = []
    for spec in runs:
        label, case = spec.split('=', 1) if '=' in spec else (os.path.basename(spec), spec)
        pressures, heights = read_run(label, case, g, rhoAir)
        hn = {k: ([t/tref for t in ts], [h/H for h in hs]) for k, (ts, hs) in heights.items()}
        for lab, pr in pressures:
            if pr is None:
                print('%s: no pressure samples in %s' % (lab, case), file=sys.stderr)
                continue
            ts, ps, ys = pr
            T, P = [t/tref for t in ts], [p/pref for p in ps]
            f = pressure_figures(T, P, True, tref)
            f['dArrival'] = f['arrival'] - bArrival
            f.update(label=lab, kind='%s, %d point(s) y %g-%g m'
                     % (os.path.basename(os.path.normpath(case)), len(ys), min(ys), max(ys)))
            height_figures(f, hn, exp.zH, f['impact'] - exp.bImpact,
                           warn=lab if lab == label else None)
            results.append(f)
            series.append((lab, T, P, hn, lab == label))
    return exp, results, series


def print_table(results):
    w = max(len(r['label']) for r in results)
    print('%-*s ' % (w, 'run') + ' '.join('%8s' % c[1] for c in COLUMNS[1:]))
    for r in results:
        print('%-*s ' % (w, r['label'])
              + ' '.join('%8s' % _fmt(r.get(k, NAN), f) for k, _, f in COLUMNS[1:]))
    print('(tau = t sqrt(g/H), p/(rho g H), h/H; surge: tau <= %g; own: Zhou on this run\'s '
          'impact; H1/H2 wet: first h > 0.05 H)' % WINDOW[1])


def write_csv(path, results, H, g, rho, shift):
    with open(path, 'w') as fh:
        fh.write('# sphPressureCompare: MARIN dam break, H %g m, g %g, rho %g; tau = t sqrt(g/H)\n'
                 % (H, g, rho))
        fh.write('# touch: first |p|/(rho g H) > %g; impact: first p/(rho g H) > %g held on '
                 'average %g s; peak: from the touch to %g tau after the impact; peakAvg: %g s '
                 'centred average; plateau: mean over tau %g-%g; noise: std about the %g s '
                 'average there; rms: h/H against Zhou (surge: tau <= %g; own: Zhou shifted '
                 'onto the run\'s impact); Zhou raw t - %.4f s\n'
                 % (THRESHOLD, THRESHOLD, PERSIST, PEAK_SPAN, AVERAGE, WINDOW[0], WINDOW[1],
                    NOISE_AVERAGE, WINDOW[1], shift))
        keys = [c[0] for c in COLUMNS] + ['kind']
        out = csv.writer(fh, lineterminator='\n')
        out.writerow(keys)
        for r in results:
            out.writerow([r.get(k, '') if k in ('label', 'kind') else repr(float(r.get(k, NAN)))
                          for k in keys])
    print('figures written to', path)


def plot(exp, series, tref, output):
    plt = pictures.pyplot()
    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(9, 11))
    ax1.plot(exp.bT, exp.bP, 'ks', mfc='none', ms=4, label='Buchner 2002 P1')
    ax1.plot(exp.zT, exp.zP, 'k^', mfc='none', ms=3, label='Zhou et al. 1999 P2 (aligned)')
    for lab, T, P, hn, main in series:
        line, = ax1.plot(T, P, '-', lw=0.4, alpha=0.5)
        ax1.plot(T, moving_average(T, P, AVERAGE/tref), '-', color=line.get_color(), lw=1.2,
                 label='%s (%g ms average)' % (lab, 1e3*AVERAGE))
    ax1.axvspan(*WINDOW, color='0.9', zorder=0)
    ax1.set(xlabel='t sqrt(g/H)', ylabel='p/(rho g H)', xlim=(0, 8), ylim=(-0.2, 1.6),
            title='Downstream wall, sensor at y = 0.16 m (face mean; plateau window shaded)')
    for ax, k in ((ax2, 'H2'), (ax3, 'H1')):
        ax.plot(*exp.zH[k], 'k^', mfc='none', ms=3, label='Zhou et al. 1999 (aligned)')
        for lab, T, P, hn, main in series:
            if k in hn and main:
                ax.plot(*hn[k], '-', label=lab)
        ax.set(xlabel='t sqrt(g/H)', ylabel='h/H', xlim=(0, 8),
               title='Water height %s (x = %s m)' % (k, '2.228' if k == 'H2' else '2.725'))
    for ax in (ax1, ax2, ax3):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    print('plot written to', output)


def main(args):
    """bin/sphPressureCompare with its parsed arguments"""
    exp, results, series = compare(args.runs, args.H, args.g, args.rho, args.rhoAir,
                                   args.validation)
    print_table(results)
    write_csv(args.csv, results, args.H, args.g, args.rho, exp.shift)
    if not args.noPlot:
        plot(exp, series, math.sqrt(args.H/args.g), args.output)
    return 0
