"""sphfoam.convergence on synthetic series with a known order and limit"""

import math

import pytest

from sphfoam import convergence as c


def exact(t):
    return 1.0 + 0.5*math.sin(t)


def run(h, p, ts):
    """A run at spacing h: the limit plus an error C(t) h^p that changes sign"""
    return [exact(t) + (0.3 + math.cos(2*t))*h**p for t in ts]


def test_observed_order_of_two_errors():
    assert c.observed_order(0.04, 0.01) == pytest.approx(2.0)
    assert c.observed_order(0.04, 0.02) == pytest.approx(1.0)
    assert c.observed_order(0.01, 0.04) == pytest.approx(-2.0)   # error grows
    assert c.observed_order(0.09, 0.01, ratio=3.0) == pytest.approx(2.0)


def test_observed_order_undefined_without_two_positive_errors():
    assert math.isnan(c.observed_order(0.0, 0.01))
    assert math.isnan(c.observed_order(0.01, 0.0))
    assert math.isnan(c.observed_order(float('nan'), 0.01))


@pytest.mark.parametrize('p', [1.0, 1.5, 2.0])
def test_global_order_and_richardson_recover_order_and_limit(p):
    ts = [0.05*i for i in range(61)]
    coarse, medium, fine = (run(h, p, ts) for h in (0.1, 0.05, 0.025))
    assert c.global_order(coarse, medium, fine) == pytest.approx(p, abs=1e-12)
    ext = c.richardson(medium, fine, p)
    assert max(abs(e - exact(t)) for e, t in zip(ext, ts)) < 1e-12
    # The wrong order leaves an error, smaller than the finest run's
    wrong = c.richardson(medium, fine, p + 1.0)
    err = max(abs(e - exact(t)) for e, t in zip(wrong, ts))
    assert 1e-6 < err < max(abs(f - exact(t)) for f, t in zip(fine, ts))


def test_extrapolate_on_the_finest_times_the_coarser_runs_cover():
    # Three runs on different sample times, the coarse one shorter: the
    # grid is the fine run's times up to where the coarse one ends; linear
    # interpolation of a linear-in-t error keeps the order exact
    def lin(h, ts):
        return [2.0 + t + (1.0 + t)*h**2 for t in ts]
    tc = [0.1*i for i in range(21)]          # to 2.0
    tm = [0.07*i for i in range(40)]         # to 2.73
    tf = [0.03*i for i in range(100)]        # to 2.97
    runs = [(tc, lin(0.2, tc)), (tm, lin(0.1, tm)), (tf, lin(0.05, tf))]
    grid, ext, p, used = c.extrapolate(runs)
    assert grid[0] == 0.0 and grid[-1] <= 2.0 and len(grid) == 67
    assert p == pytest.approx(2.0) and used == p
    assert max(abs(e - (2.0 + t)) for e, t in zip(ext, grid)) < 1e-9


def test_extrapolate_falls_back_to_the_formal_order_when_not_converging():
    ts = [0.1*i for i in range(11)]
    # Differences that grow with refinement: no observed order in range
    coarse = [1.0 for t in ts]
    medium = [1.0 + 0.01*math.sin(t) for t in ts]
    fine = [1.0 + 0.05*math.sin(t) for t in ts]
    grid, ext, p, used = c.extrapolate([(ts, coarse), (ts, medium), (ts, fine)], fallback=1.0)
    assert p < 0 and used == 1.0
    assert ext == pytest.approx([2*f - m for m, f in zip(medium, fine)])


def test_deviation_split_into_bias_and_fluctuation():
    ts = [0.01*i for i in range(629)]        # 0 to 2 pi: ten periods of sin(10 t)
    ref = [math.cos(t) for t in ts]
    sim = [r + 0.2 + 0.1*math.sin(10*t) for r, t in zip(ref, ts)]
    total, bias, fluct = c.deviation_split(ts, sim, ts, ref)
    assert bias == pytest.approx(0.2, abs=2e-4)
    assert fluct == pytest.approx(0.1/math.sqrt(2), rel=2e-3)
    assert total == pytest.approx(math.sqrt(bias**2 + fluct**2), rel=1e-12)
    # tmax limits the window; no common time gives nans
    t2, b2, f2 = c.deviation_split(ts, sim, ts, ref, tmax=0.0)
    assert (t2, b2, f2) == pytest.approx((0.2, 0.2, 0.0))
    assert all(math.isnan(v) for v in c.deviation_split([10.0, 11.0], [0, 0], ts, ref))
