"""Readers of the experiments in data/validation (each file's header says
where its numbers come from)."""

import os

from . import csvio

MARTIN_MOYCE_FRONT = 'martin_moyce_1952_n2_front_table_ocellaris.csv'
MARTIN_MOYCE_HEIGHT = 'martin_moyce_1952_n2_height_table_ocellaris.csv'
KOSHIZUKA_OKA_FRONT = 'koshizuka_oka_1996_exp_front_pysph.csv'
BUCHNER_PRESSURE = 'buchner2002_pressure_P1_P2_digitised_trixi.csv'
ZHOU_PRESSURE = 'zhou1999_pressure_P2_openmps.csv'
ZHOU_HEIGHTS = 'zhou1999_water_heights_H1_H2_openmps.csv'


def project_validation_dir():
    """data/validation of the checkout this package belongs to"""
    here = os.path.dirname(os.path.realpath(__file__))
    return os.path.join(here, '..', '..', 'data', 'validation')


def validation_dir():
    """$SPHFOAM_VALIDATION, or the checkout's data/validation"""
    return os.environ.get('SPHFOAM_VALIDATION', project_validation_dir())


# Dam break (Martin & Moyce 1952, Koshizuka & Oka 1996): non-dimensional
# columns T = t sqrt(2g/a), Z/a, H/(2a)

def martin_moyce_front(v):
    """Columns T, Z_over_a"""
    return csvio.read_columns(os.path.join(v, MARTIN_MOYCE_FRONT))


def martin_moyce_height(v):
    """Columns T_derived, H_over_2a"""
    return csvio.read_columns(os.path.join(v, MARTIN_MOYCE_HEIGHT))


def koshizuka_oka_front(v):
    """Columns T, Z_over_L"""
    return csvio.read_columns(os.path.join(v, KOSHIZUKA_OKA_FRONT))


# MARIN dam break (Buchner 2002, Zhou et al. 1999)

def buchner_p1(v):
    """Buchner's sensor P1: (tau, p/(rho g H)), in time order"""
    head, data = csvio.read_rows(os.path.join(v, BUCHNER_PRESSURE))
    b = sorted((float(r[1]), float(r[2])) for r in data if r[0].startswith('P1'))
    return [x for x, _ in b], [y for _, y in b]


def zhou_pressure(v, pref):
    """Zhou's P2: (raw t in s, p/pref), in time order"""
    head, data = csvio.read_rows(os.path.join(v, ZHOU_PRESSURE))
    z = sorted((float(r[0]), float(r[1])/pref) for r in data)
    return [x for x, _ in z], [y for _, y in z]


def zhou_heights(v, H):
    """Zhou's gauges: {'H1': [(raw t in s, h/H)], 'H2': ...}, in time order"""
    head, data = csvio.read_rows(os.path.join(v, ZHOU_HEIGHTS))
    return {k: sorted((float(r[1]), float(r[2])/H) for r in data if r[0] == k)
            for k in ('H1', 'H2')}
