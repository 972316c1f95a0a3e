"""Time series: interpolation, averages and the figures read off them.

A series is two plain lists of floats of the same length, ts increasing
(the samples of a function object's CSV). No numpy: the sums are taken in
sample order, so that the figures printed by the commands stay the same to
the last digit.
"""

import bisect
import math

NAN = float('nan')


def interp(x, xs, ys):
    """ys linearly interpolated at x; None outside [xs[0], xs[-1]]"""
    if not xs or x < xs[0] or x > xs[-1]:
        return None
    i = bisect.bisect_left(xs, x)
    if i == 0:
        return ys[0]
    w = (x - xs[i-1])/(xs[i] - xs[i-1]) if xs[i] > xs[i-1] else 0
    return ys[i-1] + w*(ys[i] - ys[i-1])


def integral(points):
    """Trapezoidal integral over points [(x, y)] in the order given"""
    return sum(0.5*(points[i][1] + points[i-1][1])*(points[i][0] - points[i-1][0])
               for i in range(1, len(points)))


def face_mean(ys, ps):
    """Mean over a sensor face of the values ps at heights ys: trapezoidal
    in y (the one value for one point)"""
    if len(ys) == 1:
        return ps[0]
    pairs = sorted(zip(ys, ps))
    return integral(pairs)/(pairs[-1][0] - pairs[0][0])


def moving_average(ts, ys, width):
    """Centred box average of the piecewise-linear signal, width in t (cut
    at the ends of the series)"""
    C = [0.0]
    for i in range(1, len(ts)):
        C.append(C[-1] + 0.5*(ys[i] + ys[i-1])*(ts[i] - ts[i-1]))

    def primitive(t):
        t = min(max(t, ts[0]), ts[-1])
        return interp(t, ts, C)
    out = []
    for t in ts:
        a, b = max(t - width/2, ts[0]), min(t + width/2, ts[-1])
        out.append((primitive(b) - primitive(a))/(b - a) if b > a else interp(t, ts, ys))
    return out


def sample_average(ts, ys, width):
    """Centred moving mean of the samples within width/2 of each time (the
    samples themselves, not the piecewise-linear signal)"""
    out, j0, j1, s = [], 0, 0, 0.0
    for i in range(len(ts)):
        while j1 < len(ts) and ts[j1] <= ts[i] + width/2:
            s += ys[j1]; j1 += 1
        while ts[j0] < ts[i] - width/2:
            s -= ys[j0]; j0 += 1
        out.append(s/(j1 - j0))
    return out


def window_mean(ts, ys, a, b):
    """Time mean over [a, b] (trapezoidal on the samples in it, the ends
    interpolated); nan when the series does not cover [a, b]"""
    if not ts or ts[0] > a or ts[-1] < b:
        return NAN
    pts = [(a, interp(a, ts, ys))] + [(t, y) for t, y in zip(ts, ys) if a < t < b] \
        + [(b, interp(b, ts, ys))]
    return integral(pts)/(b - a)


def impact(ts, ps, persist, threshold):
    """First crossing of threshold whose next `persist` (in ts) averages
    above it, linear between the samples about it; nan if none"""
    for i, p in enumerate(ps):
        if p < threshold or i == 0:
            continue
        j = bisect.bisect_right(ts, ts[i] + persist)
        if j - i < 2 or ts[j-1] - ts[i] < 0.5*persist:
            continue
        if sum(ps[i:j])/(j - i) < threshold:
            continue
        p0 = ps[i-1]
        w = (threshold - p0)/(p - p0) if p > p0 else 1
        return ts[i-1] + min(max(w, 0), 1)*(ts[i] - ts[i-1])
    return NAN


def touch(ts, ps, threshold):
    """First time |p| reaches threshold, no persistence asked; nan if never"""
    for t, p in zip(ts, ps):
        if abs(p) >= threshold:
            return t
    return NAN


def arrival(ts, hs, level):
    """First time h exceeds level (a gauge's wetting); nan if never"""
    for t, h in zip(ts, hs):
        if h > level:
            return t
    return NAN


def rms(values):
    """Root mean square; nan for no values"""
    return math.sqrt(sum(v*v for v in values)/len(values)) if values else NAN


def rms_deviation(simT, simY, refT, refY, tmax=math.inf, shift=0.0, tmin=-math.inf):
    """RMS of sim - ref at the reference's times t <= tmax, the simulation
    interpolated at t + shift where tmin <= t + shift and it covers t + shift"""
    return rms([interp(t + shift, simT, simY) - y for t, y in zip(refT, refY)
                if tmin <= t + shift and t <= tmax
                and interp(t + shift, simT, simY) is not None])


def solve(A, b):
    """x with A x = b by Gaussian elimination with partial pivoting (A
    small, square, lists of lists); None when A is singular"""
    n = len(b)
    M = [list(map(float, A[i])) + [float(b[i])] for i in range(n)]
    for c in range(n):
        piv = max(range(c, n), key=lambda r: abs(M[r][c]))
        if M[piv][c] == 0:
            return None
        M[c], M[piv] = M[piv], M[c]
        for r in range(c + 1, n):
            f = M[r][c]/M[c][c]
            for k in range(c, n + 1):
                M[r][k] -= f*M[c][k]
    x = [0.0]*n
    for r in reversed(range(n)):
        x[r] = (M[r][n] - sum(M[r][k]*x[k] for k in range(r + 1, n)))/M[r][r]
    return x


def harmonic_fit(ts, ys, omega, harmonics=2):
    """Least-squares fit of y = c + sum_n (a_n cos n omega t + b_n sin n omega t),
    n = 1..harmonics, to the samples: the amplitudes [A_1, A_2, ...],
    A_n = sqrt(a_n^2 + b_n^2), and the mean c. A wave of height H has A_1 =
    H/2 whatever its crest-trough asymmetry (the second harmonic takes that)
    and whatever the window's length (the fit, not a projection, so the
    window need not hold whole periods); None for too few samples."""
    m = 1 + 2*harmonics
    if len(ts) < 2*m:
        return None

    def basis(t):
        row = [1.0]
        for n in range(1, harmonics + 1):
            row += [math.cos(n*omega*t), math.sin(n*omega*t)]
        return row

    A = [[0.0]*m for _ in range(m)]
    b = [0.0]*m
    for t, y in zip(ts, ys):
        row = basis(t)
        for i in range(m):
            b[i] += row[i]*y
            for j in range(m):
                A[i][j] += row[i]*row[j]
    x = solve(A, b)
    if x is None:
        return None
    return [math.hypot(x[2*n - 1], x[2*n]) for n in range(1, harmonics + 1)], x[0]


def sample_std(values):
    """Standard deviation with n - 1 (nan for fewer than two values)"""
    if len(values) < 2:
        return NAN
    m = sum(values)/len(values)
    return math.sqrt(sum((x - m)**2 for x in values)/(len(values) - 1))


def largest_rise(values):
    """Largest rise of a series over an earlier minimum (0 for a series that
    never rises): an energy the scheme created"""
    low, rise = values[0], 0.0
    for v in values:
        low = min(low, v)
        rise = max(rise, v - low)
    return rise


def joined(parts):
    """One series [(t, row)] from the parts of successive restarts: a part's
    rows up to the time the previous part reached are dropped"""
    out = []
    for part in parts:
        for t, r in part:
            if not out or t > out[-1][0]:
                out.append((t, r))
    return out
