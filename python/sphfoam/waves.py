"""Linear piston wave-maker theory: the wave height a stroke S makes.

A piston moving as x_p(t) = S/2 sin(omega t) in water of depth h makes, in
linear theory (Havelock 1929; Dean & Dalrymple 1991, section 6.3), a
progressive wave of height

    H/S = 4 sinh^2 kh / (sinh 2kh + 2kh) = 2 (cosh 2kh - 1)/(sinh 2kh + 2kh)

(Biesel's transfer function), omega^2 = g k tanh kh, plus standing
evanescent modes that decay as exp(-k_n x) away from the piston,
omega^2 = -g k_n tan k_n h, k_n h in ((n - 1/2) pi, n pi). The surface's
complex amplitude at a distance x from the piston's mean position is

    eta(x) = S/2 [C_0 exp(i k x) + i sum_n C_n exp(-k_n x)],
    C_0 = 4 sinh^2 kh/(sinh 2kh + 2kh),  C_n = 4 sin^2 k_n h/(sin 2k_n h + 2 k_n h)

and the first-harmonic height a gauge reads there is 2 |eta(x)|. One depth
from the piston the evanescent part is below 1e-3 of the wave at kh = 1;
close to it (a fraction of a depth), or at large kh, it is not.
"""
import cmath
import math


def wavenumber(omega, h, g=9.81):
    """k of omega^2 = g k tanh kh (Newton from the deep-water k)."""
    k = max(omega**2/g, omega/math.sqrt(g*h))
    for _ in range(100):
        f = g*k*math.tanh(k*h) - omega**2
        df = g*math.tanh(k*h) + g*k*h/math.cosh(k*h)**2
        k -= f/df
    return k


def biesel_ratio(kh):
    """H/S of the progressive wave, S the full stroke."""
    return 2*(math.cosh(2*kh) - 1)/(math.sinh(2*kh) + 2*kh)


def evanescent_wavenumbers(omega, h, modes=50, g=9.81):
    """k_n of omega^2 = -g k_n tan k_n h, n = 1..modes (bisection per branch)."""
    c = omega**2*h/g
    ks = []
    for n in range(1, modes + 1):
        lo, hi = (n - 0.5)*math.pi + 1e-12, n*math.pi - 1e-12
        for _ in range(200):       # f = x tan x + c rises from -inf to c
            mid = 0.5*(lo + hi)
            if mid*math.tan(mid) + c > 0:
                hi = mid
            else:
                lo = mid
        ks.append(0.5*(lo + hi)/h)
    return ks


def piston_height(x, h, omega, S, modes=50, g=9.81):
    """First-harmonic wave height 2 |eta(x)| at a distance x >= 0 from the
    piston's mean position, evanescent modes included."""
    k = wavenumber(omega, h, g)
    eta = biesel_ratio(k*h)*cmath.exp(1j*k*x)
    for kn in evanescent_wavenumbers(omega, h, modes, g):
        s = kn*h
        eta += 1j*4*math.sin(s)**2/(math.sin(2*s) + 2*s)*math.exp(-kn*x)
    return S*abs(eta)
