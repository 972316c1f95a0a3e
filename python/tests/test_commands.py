"""The bin/ entry points run on the package: arguments, printed lines and
files as the suite and the tutorials expect them"""

import os
import subprocess

import pytest

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))


def run(tmp_path, *argv):
    env = dict(os.environ, PYTHONPATH=os.path.join(TOP, 'python'))
    env.pop('SPHFOAM_VALIDATION', None)
    return subprocess.run(['/usr/bin/python3', os.path.join(TOP, 'bin', argv[0])] + list(argv[1:]),
                          cwd=str(tmp_path), env=env, capture_output=True, text=True)


def test_sphPressureCompare_experiments_alone(tmp_path):
    r = run(tmp_path, 'sphPressureCompare', '--noPlot', '--csv', 'f.csv')
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith('Zhou et al. 1999: raw times - 3.4179 s = time from release')
    assert lines[3].startswith('Buchner 2002 P1    2.491    2.478')
    assert lines[-1] == 'figures written to f.csv'
    with open(tmp_path/'f.csv') as f:
        text = f.read().splitlines()
    assert text[2].startswith('label,touch,impact,peak,peakTau,peakAvg,plateau,noise,rmsH1,')
    assert text[3].startswith('Buchner 2002 P1,') and text[3].endswith(',experiment')


def test_sphDamBreakCompare_prints_the_rms_and_plots(tmp_path):
    with open(tmp_path/'run.csv', 'w') as f:
        f.write('# damBreakGauges\nt,T,Z_a,H_2a\n')
        f.write(''.join('%g,%g,%g,%g\n' % (0.01*i, 0.03*i, 1 + 0.03*i, 1 - 0.005*i)
                        for i in range(120)))
    r = run(tmp_path, 'sphDamBreakCompare', '-o', 'p.png', 'a=run.csv', 'run.csv')
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith('rms a front ') and ' height ' in lines[0]
    assert lines[1].startswith('rms run.csv front ')
    assert lines[2] == 'plot written to p.png'
    assert os.path.getsize(tmp_path/'p.png') > 1000


def test_sphDamBreakCompare_paper_rms_against_koshizuka_oka(tmp_path):
    # Koshizuka & Oka's own points as the run: RMS 0 against them (all 9,
    # T <= 3.1), not 0 against Martin & Moyce; 0.1 a ahead: 0.1
    from sphfoam import experiments
    ko = experiments.koshizuka_oka_front(experiments.project_validation_dir())
    for name, dz in (('same', 0.0), ('ahead', 0.1)):
        with open(tmp_path/(name + '.csv'), 'w') as f:
            f.write('# damBreakGauges\nt,T,Z_a,H_2a\n')
            f.write(''.join('%r,%r,%r,0.5\n' % (T, T, Z + dz)
                            for T, Z in zip(ko['T'], ko['Z_over_L'])))
    r = run(tmp_path, 'sphDamBreakCompare', '--paper', '-o', 'fig3.png',
            'same.csv', 'ahead.csv')
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    f = lines[0].split()
    assert f[:3] == ['rms', 'same.csv', 'front_KO'] and float(f[3]) == 0.0
    assert f[4] == 'front_MM' and float(f[5]) > 0.05 and f[6] == 'height_MM'
    assert float(lines[1].split()[3]) == pytest.approx(0.1)
    assert lines[2] == 'plot written to fig3.png'
    assert os.path.getsize(tmp_path/'fig3.png') > 1000


@pytest.mark.parametrize('command', ['sphCloudSnapshots', 'sphFreeSurfaces',
                                     'sphDamBreakCompare', 'sphPressureCompare'])
def test_help(tmp_path, command):
    r = run(tmp_path, command, '--help')
    assert r.returncode == 0 and r.stdout.startswith('usage: ' + command)
