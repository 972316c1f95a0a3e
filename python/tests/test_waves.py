"""sphfoam.waves: linear piston wave-maker theory against known values"""

import math

from sphfoam import waves as w


def test_wavenumber_solves_the_dispersion_relation():
    h, omega = 0.2, 2*math.pi/1.028           # pistonFlume: kh = 1
    k = w.wavenumber(omega, h)
    assert abs(k*h - 1.0) < 1e-4
    assert abs(9.81*k*math.tanh(k*h) - omega**2) < 1e-10


def test_biesel_limits():
    # shallow water H/S -> kh, deep water H/S -> 2
    assert abs(w.biesel_ratio(1e-3)/1e-3 - 1) < 1e-3
    assert abs(w.biesel_ratio(10.0) - 2) < 1e-6
    assert abs(w.biesel_ratio(1.0) - 0.98178) < 1e-4


def test_evanescent_roots():
    h, omega = 0.4, 2*math.pi/0.85
    for n, kn in enumerate(w.evanescent_wavenumbers(omega, h, 5), 1):
        assert (n - 0.5)*math.pi < kn*h < n*math.pi
        assert abs(omega**2 + 9.81*kn*math.tan(kn*h)) < 1e-8


def test_piston_height_far_field_is_biesel_near_field_is_not():
    h, omega, S = 0.2, 2*math.pi/1.028, 0.03
    far = w.biesel_ratio(w.wavenumber(omega, h)*h)*S
    assert abs(w.piston_height(3*h, h, omega, S)/far - 1) < 1e-5
    # waveImpactSlope's piston (kh = 2.28): 9 cm from the piston the
    # evanescent modes add 9 %, at 0.6 m they are gone
    h, omega, S = 0.4, 2*math.pi/0.85, 0.12
    far = w.biesel_ratio(w.wavenumber(omega, h)*h)*S
    assert 0.08 < w.piston_height(0.09, h, omega, S)/far - 1 < 0.10
    assert abs(w.piston_height(0.6, h, omega, S)/far - 1) < 0.005
