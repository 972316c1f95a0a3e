"""Dam-break surge front Z/a and column height H/(2a) against Martin & Moyce
(1952), with Koshizuka & Oka (1996) on the plot.

A run is a damBreakGauges CSV (columns t, T, Z_a, H_2a); its figures are the
RMS deviations from Martin & Moyce over T <= tmax, the run interpolated
linearly at the experimental times, no time shift.

The paper's Fig. 3 (compare_paper, plot_paper; sphDamBreakCompare --paper)
compares the front with Koshizuka & Oka instead, in the paper's axes
t* = t sqrt(2g/a) (our T) and H* = H/(2a), over all their points (T <= 3.1,
before the front reaches the far wall at Z = 4a)."""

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


def _save(fig, axes, output, dpi):
    """Grid and legend on each of the axes, then the figure to output"""
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(output, dpi=dpi)
    print('plot written to', output)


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
    _save(fig, (ax1, ax2), output, 110)


# The last of Koshizuka & Oka's points is at T = 3.096, Z = 3.62 a, just
# before the front reaches the far wall (Z = 4 a)
PAPER_TMAX = 3.1


def compare_paper(specs, v, tmax=PAPER_TMAX):
    """Runs LABEL=file.csv: prints 'rms LABEL front_KO F front_MM G height_MM
    H' for each (against Koshizuka & Oka's front, Martin & Moyce's front and
    height, T <= tmax), returns [(label, columns, F, H)]"""
    ko = experiments.koshizuka_oka_front(v)
    front, height = martin_moyce(v)
    runs = []
    for spec in specs:
        label, path = spec.split('=', 1) if '=' in spec else (spec, spec)
        d = csvio.read_columns(path)
        fK = rms_deviation(d['T'], d['Z_a'], ko['T'], ko['Z_over_L'], tmax)
        fZ, fH = deviations(d, front, height, tmax)
        print('rms %s front_KO %.4f front_MM %.4f height_MM %.4f' % (label, fK, fZ, fH))
        runs.append((label, d, fK, fH))
    return runs


def plot_paper(runs, v, output):
    """The paper's Fig. 3: front Z/a against t* beside Koshizuka & Oka (and
    Martin & Moyce), column height H* beside Martin & Moyce"""
    plt = pictures.pyplot()
    mmZ, mmH = martin_moyce(v)
    ko = experiments.koshizuka_oka_front(v)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6))
    ax1.plot(ko['T'], ko['Z_over_L'], 'ko', label='Koshizuka & Oka 1996')
    ax1.plot(mmZ['T'], mmZ['Z_over_a'], 'ks', mfc='none', ms=4, label='Martin & Moyce 1952')
    ax2.plot(mmH['T_derived'], mmH['H_over_2a'], 'ks', mfc='none', ms=4,
             label='Martin & Moyce 1952')
    for label, d, fK, fH in runs:
        ax1.plot(d['T'], d['Z_a'], '-', label='%s (RMS vs K&O %.3f)' % (label, fK))
        ax2.plot(d['T'], d['H_2a'], '-', label='%s (RMS %.3f)' % (label, fH))
    ax1.set(xlabel='t* = t sqrt(2g/a)', ylabel='Z/a', xlim=(0, 3.5), ylim=(1, 4.2),
            title='Surge front')
    ax2.set(xlabel='t* = t sqrt(2g/a)', ylabel='H* = H/(2a)', xlim=(0, 3.5), ylim=(0, 1.05),
            title='Column height')
    _save(fig, (ax1, ax2), output, 80)
