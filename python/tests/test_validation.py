"""sphfoam.validation: the figures of the MARIN comparison on synthetic
series, the heights against a known reference, and the dam-break RMS"""

import argparse
import math
import os

import pytest

from sphfoam import experiments
from sphfoam.validation import damBreak, damBreakPressure as dbp


def impact_series(end=6.0, dt=0.001, precursor=None):
    """0 until tau 2, a ramp to 1.2 at 2.05, down to 0.5 at 3, then 0.5"""
    T = [dt*i for i in range(int(round(end/dt)) + 1)]

    def p(t):
        if t < 2.0:
            return 0.0
        if t < 2.05:
            return 1.2*(t - 2.0)/0.05
        if t < 3.0:
            return 1.2 - 0.7*(t - 2.05)/0.95
        return 0.5
    P = [p(t) for t in T]
    if precursor is not None:
        P[int(round(precursor/dt))] = -0.15
    return T, P


def test_pressure_figures_of_a_clean_impact():
    T, P = impact_series()
    f = dbp.pressure_figures(T, P, True, 1.0)
    assert f['impact'] == pytest.approx(2.0 + 0.05*0.1/1.2, abs=1e-9)
    assert f['touch'] == pytest.approx(2.005)       # the first sample at 0.1 or more
    assert f['peak'] == pytest.approx(1.2) and f['peakTau'] == pytest.approx(2.05)
    assert 1.1 < f['peakAvg'] < 1.2                 # the 2 ms average rounds the tip
    assert f['plateau'] == pytest.approx(0.5)
    assert f['noise'] == pytest.approx(0.0, abs=1e-9)


def test_the_ablation_figures():
    """arrival: first raw p > 0.2; 5 ms peak below the raw one; mean and
    noise over tau 3.5-5.5, the noise of a +-0.1 sample-to-sample
    alternation (far faster than the 10 ms average) 0.1"""
    T, P = impact_series()
    P = [p + (0.1*(-1)**i if t >= 3.2 else 0.0) for i, (t, p) in enumerate(zip(T, P))]
    f = dbp.pressure_figures(T, P, True, 1.0)
    assert f['arrival'] == pytest.approx(2.009)     # the first sample above 0.2
    assert f['peak'] == pytest.approx(1.2)
    assert 0.5 < f['peak5ms'] < f['peakAvg'] < 1.2  # a wider average rounds more
    assert f['mean55'] == pytest.approx(0.5, abs=1e-3)
    assert f['noise55'] == pytest.approx(0.1, rel=0.02)
    assert f['ringing55'] == pytest.approx(0.1, rel=0.02)


def test_ringing_is_what_the_10ms_noise_misses():
    """A 30 ms ringing of amplitude 0.3 on the plateau (std 0.3/sqrt(2)):
    the 10 ms average follows most of it (noise55 reads a fifth of it); the
    50 ms one does not (ringing55 within the 50 ms boxcar's error for
    periods of 20-35 ms, 0.87-1.22 times the std)"""
    T, P = impact_series()
    P = [p + (0.3*math.sin(2*math.pi*t/0.03) if t >= 3.2 else 0.0) for t, p in zip(T, P)]
    f = dbp.pressure_figures(T, P, True, 1.0)
    std = 0.3/math.sqrt(2)
    assert f['noise55'] < 0.25*std
    assert 0.85*std < f['ringing55'] < 1.25*std


def test_a_precursor_is_the_touch_not_the_impact():
    T, P = impact_series(precursor=1.0)
    f = dbp.pressure_figures(T, P, True, 1.0)
    assert f['touch'] == pytest.approx(1.0)
    assert f['impact'] == pytest.approx(2.0 + 0.05*0.1/1.2, abs=1e-9)
    assert f['peak'] == pytest.approx(1.2)


def test_experiment_figures_have_no_averages_and_zhou_no_touch():
    T, P = impact_series()
    f = dbp.pressure_figures(T, P, False, 1.0, first=False)
    assert math.isnan(f['touch']) and math.isnan(f['peakAvg']) and math.isnan(f['noise'])
    assert f['peak'] == pytest.approx(1.2)


def test_noise_of_an_alternating_signal():
    T, P = impact_series()
    P = [p + (0.01 if i % 2 else -0.01) if t >= 3.0 else p for i, (t, p) in enumerate(zip(T, P))]
    f = dbp.pressure_figures(T, P, True, 1.0)
    assert f['noise'] == pytest.approx(0.01, rel=0.05)
    assert f['plateau'] == pytest.approx(0.5, abs=1e-3)


def test_a_run_short_of_the_window_has_no_plateau_nor_noise():
    T, P = impact_series(end=4.0)
    f = dbp.pressure_figures(T, P, True, 1.0)
    assert math.isnan(f['plateau']) and math.isnan(f['noise'])
    assert not math.isnan(f['impact'])


def test_no_impact_no_peak():
    T = [0.01*i for i in range(600)]
    f = dbp.pressure_figures(T, [0.05]*600, True, 1.0)
    assert all(math.isnan(f[k]) for k in ('impact', 'touch', 'peak', 'peakTau', 'peakAvg'))
    assert f['plateau'] == pytest.approx(0.05)


def test_height_figures_against_a_known_reference(capsys):
    T = [0.1*i for i in range(80)]
    h = [max(0.0, 0.1*(t - 1.0)) for t in T]
    zH = {'H1': (T, h), 'H2': (T, [0.0]*80)}
    hn = {'H1': (T, h), 'H2': (T, [x + 0.02 for x in h])}
    f = dbp.height_figures({}, hn, zH, 0.0, warn='run')
    assert f['rmsH1'] == 0.0 and f['rmsH1Surge'] == 0.0 and f['rmsH1Own'] == 0.0
    assert f['arrivalH1'] == pytest.approx(1.6)             # first h > 0.05
    # H2 reads 0.02 + h against a dry reference: the RMS over t <= 5.2 is smaller
    assert f['rmsH2'] > f['rmsH2Surge'] > 0.02
    assert capsys.readouterr().err == ''
    # A run late by 0.5: on its own clock it is the reference again
    late = {'H1': ([t + 0.5 for t in T], h)}
    f = dbp.height_figures({}, late, zH, 0.5, warn=None)
    assert f['rmsH1Own'] == pytest.approx(0.0, abs=1e-12) and f['rmsH1'] > 0.01
    assert math.isnan(f['rmsH2']) and math.isnan(f['arrivalH2'])


def test_a_dry_gauge_is_reported(capsys):
    T = [0.1*i for i in range(10)]
    f = dbp.height_figures({}, {'H1': (T, [0.0]*10)}, {'H1': (T, [0.1]*10), 'H2': ([], [])},
                           float('nan'), warn='sphFoam')
    assert 'sphFoam: gauge H1 never wet' in capsys.readouterr().err
    assert f['rmsH1'] == pytest.approx(0.1) and math.isnan(f['rmsH1Own'])


def write(path, text):
    os.makedirs(os.path.dirname(str(path)), exist_ok=True)
    with open(path, 'w') as f:
        f.write(text)


def test_sph_heights_dry_gauges_read_zero(tmp_path):
    write(tmp_path/'postProcessing'/'heights'/'0'/'waveGauges.csv',
          '# eta_0 at (2.725 0.02 0)\n# eta_1 at (2.3 0 0)\nt,eta_0,eta_1\n0,0.02,0.5\n1,0.3,0.5\n')
    h = dbp.sph_heights(str(tmp_path))
    assert h == {'H1': ([0.0, 1.0], [0.0, 0.3])}            # no gauge at H2's x
    assert dbp.sph_heights(str(tmp_path/'none')) is None


def test_the_experiments_clock():
    # Pinned: Buchner P1's impact and the shift that puts Zhou's rise on it
    e = dbp.Experiments(experiments.project_validation_dir(), 0.6, 9.81, 1000)
    assert e.bImpact == pytest.approx(2.478, abs=5e-4)
    assert e.shift == pytest.approx(3.4179, abs=5e-5)
    b, z = e.figures(math.sqrt(0.6/9.81))
    assert b['label'] == 'Buchner 2002 P1' and z['label'] == 'Zhou 1999 P2'
    assert z['impact'] == pytest.approx(e.bImpact, abs=1e-3)   # aligned by construction
    assert 0.45 < b['plateau'] < 0.6 and 0.45 < z['plateau'] < 0.6


def test_compare_a_small_sphfoam_case(tmp_path, capsys):
    tref = math.sqrt(0.6/9.81)
    T, P = impact_series()
    rows = ''.join('%r,%r,%r\n' % (t*tref, p*5886, p*5886) for t, p in zip(T[::5], P[::5]))
    write(tmp_path/'run'/'postProcessing'/'sensor'/'0'/'wallPressure.csv',
          '# p_0 at (3.22 0.16 0)\nt,p_0,p_0_centre\n' + rows)
    args = argparse.Namespace(runs=['sph=%s' % (tmp_path/'run')], H=0.6, g=9.81, rho=1000,
                              rhoAir=1, validation=experiments.project_validation_dir(),
                              csv=str(tmp_path/'out.csv'), noPlot=True, output=None)
    assert dbp.main(args) == 0
    out = capsys.readouterr().out
    assert 'figures written to' in out and 'sph centre' in out
    from sphfoam.csvio import read_dicts
    r = {x['label']: x for x in read_dicts(str(tmp_path/'out.csv'))}
    assert list(r) == ['Buchner 2002 P1', 'Zhou 1999 P2', 'sph', 'sph centre']
    assert float(r['sph']['impact']) == pytest.approx(2.0042, abs=2e-3)
    assert float(r['sph']['plateau']) == pytest.approx(0.5, rel=1e-3)
    assert math.isnan(float(r['sph']['rmsH1']))             # no gauges written


def test_dam_break_rms_of_the_experiment_itself_is_zero(capsys, tmp_path):
    v = experiments.project_validation_dir()
    front, height = damBreak.martin_moyce(v)
    T = sorted(set(front['T']) | set(height['T_derived']))
    run = {'T': front['T'], 'Z_a': front['Z_over_a'], 'H_2a': [0.0]*len(front['T'])}
    fZ, fH = damBreak.deviations(run, front, height, 3.0)
    assert fZ == 0.0 and fH > 0.1
    # A front 0.1 a ahead throughout
    run['Z_a'] = [z + 0.1 for z in front['Z_over_a']]
    assert damBreak.deviations(run, front, height, 3.0)[0] == pytest.approx(0.1)
    p = tmp_path/'run.csv'
    write(p, 't,T,Z_a,H_2a\n' + ''.join('%r,%r,1,0.5\n' % (t, t) for t in T))
    damBreak.compare(['x=%s' % p], v, 3.0)
    assert capsys.readouterr().out.startswith('rms x front ')
