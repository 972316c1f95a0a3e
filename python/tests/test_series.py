"""sphfoam.series on small series with known answers"""

import math

import pytest

from sphfoam import series as s


def isnan(v):
    return isinstance(v, float) and math.isnan(v)


# interp -----------------------------------------------------------------------

def test_interp_inside_and_at_the_samples():
    xs, ys = [0.0, 1.0, 3.0], [0.0, 10.0, 30.0]
    assert s.interp(0.5, xs, ys) == 5.0
    assert s.interp(2.0, xs, ys) == 20.0
    assert s.interp(0.0, xs, ys) == 0.0
    assert s.interp(1.0, xs, ys) == 10.0
    assert s.interp(3.0, xs, ys) == 30.0


def test_interp_outside_or_empty_is_none():
    assert s.interp(-0.1, [0.0, 1.0], [1.0, 2.0]) is None
    assert s.interp(1.1, [0.0, 1.0], [1.0, 2.0]) is None
    assert s.interp(0.0, [], []) is None


def test_interp_single_sample_and_repeated_time():
    assert s.interp(2.0, [2.0], [7.0]) == 7.0
    # Two samples at one time (a restart): the earlier one's value, no 0/0
    assert s.interp(1.0, [0.0, 1.0, 1.0, 2.0], [0.0, 4.0, 6.0, 8.0]) == 4.0


# integral, face mean, window mean ----------------------------------------------

def test_integral_trapezoidal():
    assert s.integral([(0.0, 0.0), (1.0, 2.0), (3.0, 2.0)]) == 5.0
    assert s.integral([(1.0, 5.0)]) == 0


def test_face_mean_sorts_by_height_and_weights_by_spacing():
    # p = 2 y sampled unevenly, out of order: the mean over [0, 1] is 1
    assert s.face_mean([1.0, 0.0, 0.25], [2.0, 0.0, 0.5]) == pytest.approx(1.0)
    # Uneven spacing: the wide interval counts more than the sample count says
    assert s.face_mean([0.0, 0.1, 1.0], [0.0, 0.0, 1.0]) == pytest.approx(0.45)


def test_face_mean_of_one_point_is_its_value():
    assert s.face_mean([0.16], [3.5]) == 3.5


def test_window_mean_interpolates_the_ends():
    ts = [0.0, 1.0, 2.0, 3.0]
    ys = [0.0, 1.0, 2.0, 3.0]
    assert s.window_mean(ts, ys, 0.5, 2.5) == pytest.approx(1.5)
    assert s.window_mean(ts, [4.0]*4, 0.2, 0.3) == pytest.approx(4.0)


def test_window_mean_not_covered_is_nan():
    assert isnan(s.window_mean([0.0, 1.0], [1.0, 1.0], 0.5, 1.5))
    assert isnan(s.window_mean([1.0, 2.0], [1.0, 1.0], 0.5, 1.5))
    assert isnan(s.window_mean([], [], 0.0, 1.0))


# moving averages -------------------------------------------------------------------

def test_moving_average_keeps_a_linear_signal_inside():
    ts = [0.1*i for i in range(11)]
    ys = [3.0*t + 1.0 for t in ts]
    A = s.moving_average(ts, ys, 0.4)
    for t, y, a in zip(ts, ys, A):
        if 0.2 <= t <= 0.8:
            assert a == pytest.approx(y)
    # Cut at the ends: the mean over [0, 0.2] of 3t + 1 is 1.3
    assert A[0] == pytest.approx(1.3)


def test_moving_average_of_a_spike_spreads_it_over_the_width():
    ts = [0.0, 1.0, 2.0, 3.0, 4.0]
    ys = [0.0, 0.0, 2.0, 0.0, 0.0]
    A = s.moving_average(ts, ys, 2.0)
    # The triangle of area 2 under [1, 3], averaged over [1, 3]
    assert A[2] == pytest.approx(1.0)
    # [0, 2] holds half of it
    assert A[1] == pytest.approx(0.5)


def test_moving_average_of_zero_width_is_the_signal():
    ts, ys = [0.0, 1.0, 2.0], [1.0, 5.0, 2.0]
    assert s.moving_average(ts, ys, 0.0) == ys


def test_sample_average_of_the_samples_in_the_window():
    ts = [0.0, 1.0, 2.0, 3.0]
    ys = [1.0, 2.0, 3.0, 10.0]
    assert s.sample_average(ts, ys, 2.0) == [1.5, 2.0, 5.0, 6.5]
    assert s.sample_average(ts, ys, 0.5) == ys


# impact, touch, arrival ----------------------------------------------------------------

def step(t_rise, level, dt=0.01, end=1.0):
    ts = [dt*i for i in range(int(round(end/dt)) + 1)]
    return ts, [level if t >= t_rise - 1e-12 else 0.0 for t in ts]


def test_impact_interpolates_the_crossing():
    ts = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]
    ps = [0.0, 0.0, 0.3, 0.5, 0.5, 0.5]
    # 0.1 is reached a third of the way from 0.1 to 0.2
    assert s.impact(ts, ps, 0.2, 0.1) == pytest.approx(0.1 + 0.1/3)


def test_impact_skips_a_blip_that_does_not_persist():
    ts, ps = step(0.6, 0.5)
    ps[20] = 0.3                        # an isolated blip at t = 0.2
    assert s.impact(ts, ps, 0.05, 0.1) == pytest.approx(0.59 + 0.01*0.2)
    # The blip counts when persistence is not asked (touch)
    assert s.touch(ts, ps, 0.1) == pytest.approx(0.2)


def test_impact_needs_the_persistence_window_inside_the_series():
    ts, ps = step(0.98, 0.5)
    assert math.isnan(s.impact(ts, ps, 0.05, 0.1))


def test_impact_never_at_the_first_sample_and_nan_when_never():
    # Above from the start: no crossing to interpolate, the second sample
    ts, ps = step(0.0, 0.5)
    assert s.impact(ts, ps, 0.05, 0.1) == pytest.approx(0.01)
    assert math.isnan(s.impact(*step(2.0, 0.5), 0.05, 0.1))


def test_touch_of_either_sign():
    ts = [0.0, 1.0, 2.0, 3.0]
    assert s.touch(ts, [0.0, -0.2, 0.5, 0.5], 0.1) == 1.0
    assert s.touch(ts, [0.0, 0.1, 0.5, 0.5], 0.1) == 1.0       # reached counts
    assert math.isnan(s.touch(ts, [0.0, 0.05, -0.05, 0.0], 0.1))


def test_arrival_is_strictly_above_the_level():
    ts = [0.0, 1.0, 2.0]
    assert s.arrival(ts, [0.0, 0.05, 0.06], 0.05) == 2.0
    assert math.isnan(s.arrival(ts, [0.0, 0.0, 0.0], 0.05))


# RMS, deviations, spread, energy rise --------------------------------------------------

def test_rms_and_empty():
    assert s.rms([3.0, -4.0]) == pytest.approx(math.sqrt(12.5))
    assert math.isnan(s.rms([]))


def test_rms_deviation_at_the_reference_times():
    simT = [0.0, 1.0, 2.0, 3.0]
    simY = [0.0, 1.0, 2.0, 3.0]
    # Reference 0.5 below the run at 0.5, 1.5; 2.5 beyond tmax; 4.0 outside
    refT, refY = [0.5, 1.5, 2.5, 4.0], [0.0, 1.0, 0.0, 0.0]
    assert s.rms_deviation(simT, simY, refT, refY, tmax=2.0) == pytest.approx(0.5)
    # All three inside the run when tmax allows
    assert s.rms_deviation(simT, simY, refT, refY) == pytest.approx(
        math.sqrt((0.25 + 0.25 + 6.25)/3))


def test_rms_deviation_shifted_and_bounded_below():
    simT, simY = [0.0, 1.0, 2.0], [0.0, 1.0, 2.0]
    # Shifted by 0.5: the run at 1.0 and 1.5 against 1.0 and 1.5
    assert s.rms_deviation(simT, simY, [0.5, 1.0], [1.0, 1.5], shift=0.5) == 0.0
    # Shifted below 0: left out by tmin (and by the run's span)
    assert s.rms_deviation(simT, simY, [0.2, 1.0], [9.0, 1.0], shift=-0.5, tmin=0.0) \
        == pytest.approx(0.5)
    assert math.isnan(s.rms_deviation(simT, simY, [5.0], [1.0]))


def test_sample_std():
    assert s.sample_std([1.0, 2.0, 3.0, 4.0]) == pytest.approx(math.sqrt(5/3))
    assert math.isnan(s.sample_std([1.0]))


def test_largest_rise_over_an_earlier_minimum():
    assert s.largest_rise([3.0, 1.0, 2.0, 0.0, 2.5, 1.0]) == 2.5
    assert s.largest_rise([3.0, 2.0, 1.0]) == 0.0


def test_joined_drops_the_overlap_of_a_restart():
    parts = [[(0.0, 'a'), (1.0, 'b'), (2.0, 'c')], [(1.5, 'x'), (2.0, 'y'), (3.0, 'z')]]
    assert s.joined(parts) == [(0.0, 'a'), (1.0, 'b'), (2.0, 'c'), (3.0, 'z')]


# harmonic_fit -------------------------------------------------------------------

def test_harmonic_fit_recovers_a_stokes_like_wave_over_a_partial_window():
    # 1.07 periods (the Biesel test's window), a second harmonic: the fit
    # reads 2 A_1 = H exactly
    w = 2*math.pi/1.028
    ts = [2.4 + 0.001*i for i in range(1101)]
    ys = [0.003 + 0.0125*math.cos(w*t - 0.4) + 0.0025*math.cos(2*(w*t - 0.4))
          for t in ts]
    (a1, a2), mean = s.harmonic_fit(ts, ys, w)
    assert a1 == pytest.approx(0.0125, abs=1e-12)
    assert a2 == pytest.approx(0.0025, abs=1e-12)
    assert mean == pytest.approx(0.003, abs=1e-12)
    # A 5 mm spike on a crest moves max - min by 5 mm, the fit by < 0.1 mm
    top = ys.index(max(ys))
    ys[top] += 0.005
    (b1, _), _ = s.harmonic_fit(ts, ys, w)
    assert max(ys) - min(ys) > 2*a1 + 0.004
    assert abs(2*b1 - 2*a1) < 1e-4


def test_harmonic_fit_too_few_samples_is_none():
    assert s.harmonic_fit([0.0, 1.0], [0.0, 1.0], 1.0) is None
