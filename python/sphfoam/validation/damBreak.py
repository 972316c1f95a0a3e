"""Dam-break surge front Z/a and column height H/(2a) against Martin & Moyce
(1952), with Koshizuka & Oka (1996) on the plot.

A run is a damBreakGauges CSV (columns t, T, Z_a, H_2a); its figures are the
RMS deviations from Martin & Moyce over T <= tmax, the run interpolated
linearly at the experimental times, no time shift."""

from .. import csvio, experiments, pictures
from ..series import rms_deviation


def martin_moyce(v):
    """(front, height) columns of Martin & Moyce in validation folder v"""
    return experiments.martin_moyce_front(v), experiments.martin_moyce_height(v)


def deviations(run, front, height, tmax):
    """(RMS front, RMS height) of a run's columns against Martin & Moyce"""
    return (rms_deviation(run['T'], run['Z_a'], front['T'], front['Z_over_a'], tmax),
            rms_deviation(run['T'], run['H_2a'], height['T_derived'], height['H_over_2a'], tmax))


def compare(specs, v, tmax):
    """Runs LABEL=file.csv (or file.csv: the label is the path): prints
    'rms LABEL front F height H' for each, returns [(label, columns, F, H)]"""
    front, height = martin_moyce(v)
    runs = []
    for spec in specs:
        label, path = spec.split('=', 1) if '=' in spec else (spec, spec)
        d = csvio.read_columns(path)
        fZ, fH = deviations(d, front, height, tmax)
        print('rms %s front %.4f height %.4f' % (label, fZ, fH))
        runs.append((label, d, fZ, fH))
    return runs


def plot(runs, v, output):
    """The runs' front and height beside the experiments, written to output"""
    plt = pictures.pyplot()
    mmZ, mmH = martin_moyce(v)
    ko = experiments.koshizuka_oka_front(v)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    ax1.plot(mmZ['T'], mmZ['Z_over_a'], 'ks', mfc='none', label='Martin & Moyce 1952')
    ax1.plot(ko['T'], ko['Z_over_L'], 'k^', mfc='none', label='Koshizuka & Oka 1996')
    ax2.plot(mmH['T_derived'], mmH['H_over_2a'], 'ks', mfc='none', label='Martin & Moyce 1952')
    for label, d, fZ, fH in runs:
        ax1.plot(d['T'], d['Z_a'], '-', label='%s (RMS %.3f)' % (label, fZ))
        ax2.plot(d['T'], d['H_2a'], '-', label='%s (RMS %.3f)' % (label, fH))
    ax1.set(xlabel='T = t sqrt(2g/a)', ylabel='Z/a', xlim=(0, 3.5), ylim=(1, 4.2),
            title='Surge front')
    ax2.set(xlabel='T = t sqrt(2g/a)', ylabel='H/(2a)', xlim=(0, 3.5), ylim=(0, 1.05),
            title='Residual column height')
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    print('plot written to', output)
