"""Pseudo-steady state (thesis 6.5) and the statistics reported from then on."""

import numpy as np
import pytest

from eunoe_post.fluidized_bed import find_pseudo_steady_state, time_statistics

TAU, EPS0, EPS_INF = 1.5, 0.40, 0.55


def porosity(t, amplitude=0.0, omega=7.0):
    """Bed expansion towards EPS_INF with time constant TAU, plus an oscillation."""
    return EPS_INF - (EPS_INF - EPS0) * np.exp(-t / TAU) + amplitude * np.sin(omega * t)


def test_entry_time_of_exponential_expansion():
    """With a band b the porosity enters it at t = TAU ln((EPS_INF - EPS0) / b); the
    detected time is the first output after that."""
    t = np.arange(0.0, 35.0 + 1e-9, 0.25)
    band = 0.002
    ss = find_pseudo_steady_state(t, porosity(t), window=5.0, band=band)
    expected = TAU * np.log((EPS_INF - EPS0) / band)
    assert ss.reached
    assert ss.window_mean == pytest.approx(EPS_INF, abs=1e-9)
    assert expected <= ss.time < expected + 0.25


def test_statistics_of_an_oscillating_steady_state():
    """Oscillation a sin(w t): from the steady state on the mean is EPS_INF and the
    standard deviation a / sqrt(2); the default band (3 sigma of the last 5 s)
    contains the whole oscillation, so the state starts when the transient has
    fallen below about 3 a / sqrt(2) - a."""
    a = 0.004
    t = np.arange(0.0, 40.0 + 1e-9, 0.01)
    eps = porosity(t, a)
    ss = find_pseudo_steady_state(t, eps, window=5.0)
    assert ss.band == pytest.approx(3 * a / np.sqrt(2), rel=0.02)
    latest = TAU * np.log((EPS_INF - EPS0) / (ss.band - a))
    assert ss.time <= latest + 0.01
    assert ss.time >= TAU * np.log((EPS_INF - EPS0) / (ss.band + a)) - 0.01
    stats = time_statistics(t, eps, ss.time + 5.0)
    assert stats.mean == pytest.approx(EPS_INF, abs=2e-4)
    assert stats.std == pytest.approx(a / np.sqrt(2), rel=0.02)


def test_batch_means_standard_error_of_an_autoregressive_series():
    """AR(1) noise x_k = phi x_k-1 + s e_k has the variance of its mean
    s^2 / (1 - phi)^2 / n for n >> 1 / (1 - phi): batch means recover that standard
    error where std / sqrt(n) underestimates it by sqrt((1 + phi) / (1 - phi))."""
    from eunoe_post.fluidized_bed import batch_means
    rng = np.random.default_rng(3)
    phi, s, n = 0.95, 1e-3, 200_000
    e = rng.standard_normal(n) * s
    x = np.empty(n)
    x[0] = 0.0
    for k in range(1, n):
        x[k] = phi * x[k - 1] + e[k]
    t = np.arange(n) * 1e-3
    b = batch_means(t, 0.6 + x, 0.0, n_batches=20)
    exact = s / (1 - phi) / np.sqrt(n)
    assert b.mean == pytest.approx(0.6, abs=5 * exact)
    # 20 batches: the SEM itself is uncertain by about 1 / sqrt(2 * 19) = 16 %.
    assert b.sem == pytest.approx(exact, rel=0.4)
    assert b.sem > 3 * np.std(x) / np.sqrt(n)
    assert b.batch_length == pytest.approx(t[-1] / 20, rel=1e-3)


def test_drift_is_the_fitted_slope():
    from eunoe_post.fluidized_bed import drift
    t = np.linspace(0.0, 10.0, 1001)
    v = 0.3 + 2e-3 * t + 1e-4 * np.sin(40 * t)
    assert drift(t, v, 4.0) == pytest.approx(2e-3, rel=1e-2)
    assert np.isnan(drift(t, v, 11.0))


def fitted_change_of_exponential(amplitude, tau, length):
    """The least-squares slope times the window length of A exp(-u / tau), u in [0, L]:
    12 A I / L^2, I = int_0^L (u - L / 2) exp(-u / tau) du."""
    e = np.exp(-length / tau)
    i = tau**2 - tau * e * (length + tau) - 0.5 * length * tau * (1 - e)
    return 12 * amplitude * i / length**2


def test_drift_free_start_drops_the_transient_that_the_band_keeps():
    """A bed that contracts, 0.69 -> 0.65 with tau = 1 s, plus a noise-like oscillation
    whose 3 sigma band holds the bed from 0.5 s on: a window starting there keeps the
    contraction (fitted change 0.010 over 11.5 s). The drift-free start is where the
    exponential's remaining fitted change falls to the 0.005 limit (the formula above,
    solved on a fine grid): the found start is that one, within its 0.1 s step."""
    from eunoe_post.fluidized_bed import drift, drift_free_start
    tau, delta, t_end = 1.0, 0.04, 12.0
    t = np.arange(0.0, t_end + 1e-9, 1e-3)
    eps = 0.65 + delta * np.exp(-t / tau) + 0.015 * np.sin(97.0 * t)
    ss = find_pseudo_steady_state(t, eps, window=3.0)
    first = max(ss.time, 0.5)
    assert first == pytest.approx(0.5)
    assert abs(drift(t, eps, first)) * (t_end - first) > 0.005
    s = drift_free_start(t, eps, first, least=3.0, max_change=0.005)
    grid = np.arange(first, t_end - 3.0, 1e-3)
    change = np.array([abs(fitted_change_of_exponential(delta * np.exp(-g / tau), tau,
                                                        t_end - g)) for g in grid])
    expected = grid[np.argmax(change <= 0.005)]
    assert expected == pytest.approx(1.29, abs=0.01)  # the formula's own root
    # The oscillation's own fitted change, at most 12 a / (omega L) = 2e-4, shifts the
    # start by up to 0.04 s (the exponential's change falls 0.005 per s there).
    assert expected - 0.05 <= s < expected + 0.1 + 0.05


def test_drift_free_start_refuses_a_bed_that_still_expands():
    """A steady expansion of 0.002 per s moves the voidage by 0.006 over any 3 s window:
    no start qualifies, and the result is NaN (the run must go on). A 2 s least window
    qualifies from 10 - 0.005 / 0.002 = 7.5 s (7.5 or the next step: the equality is
    decided by round-off)."""
    from eunoe_post.fluidized_bed import drift_free_start
    t = np.arange(0.0, 10.0 + 1e-9, 1e-2)
    eps = 0.6 + 2e-3 * t
    assert np.isnan(drift_free_start(t, eps, 0.5, least=3.0, max_change=0.005))
    assert drift_free_start(t, eps, 0.5, least=2.0, max_change=0.005) == pytest.approx(
        7.55, abs=0.06)


def test_trend_of_a_line_is_its_slope():
    """A line v = a + b t: the batch means lie on it, so the fitted slope is b, its
    standard error vanishes and the change over the window is b (t_end - start)."""
    from eunoe_post.fluidized_bed import trend
    t = np.arange(0.0, 9.0 + 1e-9, 1e-3)
    tr = trend(t, 0.47 + 4e-3 * t, start=2.0)
    assert tr.slope == pytest.approx(4e-3, rel=1e-9)
    assert tr.slope_se < 1e-9
    assert tr.change == pytest.approx(4e-3 * 7.0, rel=1e-9)
    assert not tr.passes(0.005)  # 0.028 resolved exactly
    assert trend(t, 0.47 + 5e-4 * t, start=2.0).passes(0.005)  # 0.0035 <= 0.005


def correlated_noise(rng, n, dt, tau, sigma):
    """Stationary AR(1) noise of standard deviation sigma and correlation time tau."""
    from scipy.signal import lfilter
    phi = np.exp(-dt / tau)
    w = rng.normal(0.0, sigma * np.sqrt(1 - phi**2), n)
    x0 = rng.normal(0.0, sigma)
    return lfilter([1.0], [1.0, -phi], w, zi=[phi * x0])[0]


def test_trend_standard_error_is_calibrated_on_correlated_noise():
    """Stationary noise with a 0.1 s correlation time (a bed's fluctuation), sampled
    every 1 ms for 10 s: a raw least-squares fit would see 10^4 independent samples.
    Fitted to 10 batch means of 1 s, slope / SE follows Student's t with 8 degrees of
    freedom, so |slope| >= 2 SE in 8.1 % of stationary series (two-sided). Over 400
    series the count is binomial (sd 1.4 %): it must lie within 4 sd of 8.1 %."""
    from eunoe_post.fluidized_bed import trend

    def slope_over_se(t, v):
        tr = trend(t, v, start=0.0)
        return tr.slope / tr.slope_se

    assert_alarm_rate(slope_over_se, n_se=2.0, dof=8, nominal=0.081)


def assert_alarm_rate(ratio, n_se, dof, nominal, n_series=400):
    """|``ratio(t, v)``| >= ``n_se`` on ``n_series`` stationary AR(1) series (0.1 s
    correlation, standard deviation 0.015, 10 s sampled every 1 ms) in a fraction within
    4 binomial standard deviations of Student's two-sided 2 P(t_dof > n_se), which is
    ``nominal`` to 0.001."""
    from scipy.stats import t as student
    expected = 2 * student.sf(n_se, dof)
    assert expected == pytest.approx(nominal, abs=0.001)
    assert_rate(lambda t, v: abs(ratio(t, v)) >= n_se, expected, n_series)


def assert_rate(alarm, expected, n_series=400):
    """``alarm(t, v)`` holds on the stationary series of ``assert_alarm_rate`` in a
    fraction within 4 binomial standard deviations of ``expected``."""
    rng = np.random.default_rng(20261224)
    t = np.arange(0.0, 10.0, 1e-3)
    alarms = sum(bool(alarm(t, 0.65 + correlated_noise(rng, len(t), 1e-3, 0.1, 0.015)))
                 for _ in range(n_series))
    sd = np.sqrt(expected * (1 - expected) / n_series)
    assert abs(alarms / n_series - expected) <= 4 * sd


def test_pseudo_steady_start_refuses_a_rise_that_a_u_shaped_height_hides():
    """alginate-U0.00424's case: the bed height contracts and re-expands (a parabola,
    whose fitted slope over [2, 9] s is zero), so the height test alone accepts the
    window from 2 s; the reported voidage rises 0.005 per s until 9 s, resolved above
    its noise, so the window is refused. Once the rise stops (a plateau to 16 s) the
    start is where the window's fitted rise falls to 0.005: found on the noise-free
    series (7.2 s: the ramp's last 1.8 s, diluted by the plateau), and on the noisy one
    within 0.3 s of it (the noise, 0.002, moves the fitted change by about 0.001)."""
    from eunoe_post.fluidized_bed import (drift, drift_free_start, pseudo_steady_start,
                                          trend)
    rng = np.random.default_rng(7)
    dt = 1e-2
    t = np.arange(0.0, 9.0 + 1e-9, dt)
    eps_h = 0.48 + 5e-4 * (t - 5.5)**2
    eps = 0.47 + 5e-3 * (t - 2.0) + correlated_noise(rng, len(t), dt, 0.05, 0.002)
    assert abs(drift(t, eps_h, 2.0)) * 7.0 < 1e-3
    assert drift_free_start(t, eps_h, 2.0, least=5.0, max_change=0.005) == pytest.approx(2.0)
    assert np.isnan(pseudo_steady_start(t, eps_h, eps, 2.0, least=5.0, max_change=0.005))
    # The rise ends at 9 s; the height stays where it was.
    t2 = np.arange(0.0, 16.0 + 1e-9, dt)
    eps_h2 = np.full_like(t2, 0.49)
    ramp = 0.47 + 5e-3 * (np.minimum(t2, 9.0) - 2.0)
    eps2 = ramp + correlated_noise(rng, len(t2), dt, 0.05, 0.002)
    grid = np.arange(2.0, 11.0, 0.1)
    expected = grid[np.argmax([trend(t2, ramp, g).passes(0.005) for g in grid])]
    assert expected == pytest.approx(7.2, abs=0.01)
    s = pseudo_steady_start(t2, eps_h2, eps2, 2.0, least=5.0, max_change=0.005)
    assert abs(s - expected) <= 0.3


def test_pseudo_steady_start_accepts_noise_that_resolves_no_trend():
    """An alumina-like voidage (standard deviation 0.015, 0.3 s correlation) on a steady
    height: its fitted change over a 4 s window is often beyond 0.005 by chance, but
    not resolved, so the window from the first allowed start is accepted, as the
    height-only test accepts it."""
    from eunoe_post.fluidized_bed import pseudo_steady_start
    rng = np.random.default_rng(3)
    dt = 1e-2
    t = np.arange(0.0, 7.0 + 1e-9, dt)
    eps = 0.60 + correlated_noise(rng, len(t), dt, 0.3, 0.015)
    s = pseudo_steady_start(t, np.full_like(t, 0.6), eps, 3.0, least=3.0,
                            max_change=0.005)
    assert s == pytest.approx(3.0)


def test_mean_shift_standard_error_is_calibrated_on_correlated_noise():
    """The same stationary noise as the trend's calibration (0.1 s correlation, 10 s):
    the first 3 s against the last 5 s, the error from the last 5 s's 10 batch means of
    0.5 s. The difference reaches 3 SE in about 2 P(t_9 > 3) = 1.5 % of the series (9
    degrees of freedom). Over 400 series the count must lie within 4 binomial sd of
    it."""
    from eunoe_post.fluidized_bed import mean_shift

    def difference_over_se(t, v):
        m = mean_shift(t, v, start=0.0)
        return m.difference / m.se

    assert_alarm_rate(difference_over_se, n_se=3.0, dof=9, nominal=0.015)


def test_pseudo_steady_start_refuses_a_wave_that_ends_inside_the_window():
    """alginate-U0.00424's case at 13 s, its voidage's 0.5 s means as knots: it falls
    from 0.503 to 0.460 by 3.75 s and comes back to 0.498 by 8.25 s (a V), then stays;
    the height does not drift. The line fitted to 10 batch means over the window
    0.5-13 s rises about 0.02, but the V's residuals make that 1.7 SE, so the trend test
    passes it. The window's first 30 % and its last half differ by 0.016, many times
    the end's noise: the window from 0.5 s is refused. The start found is where the V
    has left the window's first 30 % (that part's mean within 0.005 of the end's): on
    the noise-free series after the trough, and on the noisy one within 0.5 s of it."""
    from eunoe_post.fluidized_bed import mean_shift, pseudo_steady_start, trend
    rng = np.random.default_rng(11)
    dt = 1e-2
    knots = (np.array([0.0, 0.75, 1.25, 1.75, 2.25, 2.75, 3.25, 3.75, 4.25, 4.75, 5.25,
                       5.75, 6.25, 6.75, 7.25, 7.75, 8.25, 100.0]),
             np.array([0.5028, 0.5028, 0.4998, 0.4921, 0.4824, 0.4716, 0.4643, 0.4596,
                       0.4603, 0.4661, 0.4705, 0.4762, 0.4834, 0.4871, 0.4928, 0.4963,
                       0.4978, 0.4985]))
    t = np.arange(0.0, 13.0 + 1e-9, dt)
    clean = np.interp(t, *knots)
    eps = clean + correlated_noise(rng, len(t), dt, 0.05, 0.002)
    flat = np.full_like(t, 0.49)
    assert trend(t, eps, 0.5).passes(0.005)
    m = mean_shift(t, eps, 0.5)
    assert m.difference == pytest.approx(-0.016, abs=0.002)
    assert abs(m.difference) > 5 * m.se and not m.passes(0.005)
    expected = pseudo_steady_start(t, flat, clean, 0.5, least=5.0, max_change=0.005)
    assert 3.75 < expected < 8.0
    s = pseudo_steady_start(t, flat, eps, 0.5, least=5.0, max_change=0.005)
    assert s == pytest.approx(expected, abs=0.5)


def test_durbin_watson_critical_value_is_exact_and_inside_the_published_bounds():
    """The 5 % point of the Durbin-Watson statistic about a fitted line, by Imhof's
    inversion: inside Savin and White's (1977) bounds d_L <= d* <= d_U (10 points: 0.879
    and 1.320; 20 points: 1.201 and 1.411), and below it in 5 % of independent normal
    samples (200,000 draws: binomial sd 0.05 %, so within 0.25 %)."""
    from eunoe_post.fluidized_bed import durbin_watson_critical
    c10, c20 = durbin_watson_critical(10), durbin_watson_critical(20)
    assert 0.879 <= c10 <= 1.320 and 1.201 <= c20 <= 1.411
    rng = np.random.default_rng(1950)
    x = np.column_stack([np.ones(10), np.arange(10.0)])
    m = np.eye(10) - x @ np.linalg.solve(x.T @ x, x.T)
    e = rng.normal(size=(200000, 10)) @ m
    d = np.sum(np.diff(e, axis=1)**2, axis=1) / np.sum(e**2, axis=1)
    assert np.mean(d < c10) == pytest.approx(0.05, abs=0.0025)
    assert durbin_watson_critical(10, 0.01) < c10


def test_residual_correlation_is_calibrated_on_correlated_noise():
    """On the trend's stationary series (0.1 s correlation, 10 batches of 1 s) the batch
    means are nearly independent, so the Durbin-Watson test alone (no tolerance) refuses
    about 5 % of them (one-sided, at its default level), within 4 binomial sd over 400
    series."""
    from eunoe_post.fluidized_bed import residual_correlation
    assert_rate(lambda t, v: not residual_correlation(t, v, 0.0).passes(0.0), 0.05)


def test_residual_correlation_passes_a_curve_too_small_to_matter():
    """A voidage that still creeps towards its value along a parabola (0.002 over 10 s)
    with little noise: the residuals about the line follow the curve (d far below d*),
    but the largest is the line's miss of the parabola at the outermost batch (x = 0.05
    of the window's ten, 0.002 x 0.12 = 0.00024), so a tolerance of 0.005 passes it
    and one of half that residual does not."""
    from eunoe_post.fluidized_bed import durbin_watson_critical, residual_correlation
    rng = np.random.default_rng(2)
    t = np.arange(0.0, 10.0 + 1e-9, 1e-2)
    v = 0.5 + 0.002 * ((t - 10.0) / 10.0)**2 + rng.normal(0.0, 1e-5, len(t))
    rc = residual_correlation(t, v, 0.0)
    assert rc.durbin_watson < 0.5 * durbin_watson_critical(10)
    x = (np.arange(10) + 0.5) / 10  # the batch centres; a batch's mean of x^2 is
    miss = x**2 - np.polyval(np.polyfit(x, x**2, 1), x)  # x_c^2 + a constant
    assert np.max(np.abs(miss)) == pytest.approx(0.12, abs=1e-9)
    assert rc.max_residual == pytest.approx(0.002 * 0.12, rel=0.05)
    assert rc.passes(0.005) and not rc.passes(0.5 * rc.max_residual)


def swings(rng, duration, n_series=200, dt=1e-2):
    """Series like alumina-U0.0849's voidage: a slow swing of 4 s period and amplitude
    0.02 (random phase) on fast noise of standard deviation 0.02 and 0.07 s correlation."""
    t = np.arange(0.0, duration + 1e-9, dt)
    for _ in range(n_series):
        yield t, (0.48 + 0.02 * np.sin(2 * np.pi * t / 4.0 + rng.uniform(0, 2 * np.pi))
                  + correlated_noise(rng, len(t), dt, 0.07, 0.02))


def test_residual_correlation_refuses_a_window_of_less_than_two_swings():
    """A window of 7 s holds 1.75 of the slow swings: its 0.7 s batch means follow one
    another, and the swing is not averaged out (its part of the mean is up to 0.02 / (1.75
    pi), about 0.004). Neither the trend (its residuals hide the swing) nor the mean shift
    (beginning and end alike at random phases) resolves it: each refuses at most 5 % of
    such windows (measured: 2 % and 1 %). The residual correlation refuses at least 30 %
    (measured: 44 %). From 2.5 swings on (10 s), the batches are long enough (0.25 of a
    swing) that it refuses at most 5 % (measured: 1 %)."""
    from eunoe_post.fluidized_bed import mean_shift, residual_correlation, trend
    rng = np.random.default_rng(4)
    short = list(swings(rng, 7.0))
    assert np.mean([not trend(t, v, 0.0).passes(0.005) for t, v in short]) <= 0.05
    assert np.mean([not mean_shift(t, v, 0.0).passes(0.005) for t, v in short]) <= 0.05
    assert np.mean([not residual_correlation(t, v, 0.0).passes(0.005)
                    for t, v in short]) >= 0.30
    long = swings(rng, 10.0)
    assert np.mean([not residual_correlation(t, v, 0.0).passes(0.005) for t, v in long]) <= 0.05


def test_pseudo_steady_start_refuses_a_window_shorter_than_two_swings():
    """One of ``swings``'s series (seed 4), on a steady height, searched from 3.5 s with
    windows of at least 3 s (alumina-U0.0849's case at 7 s). Up to 7 s the height, trend
    and mean-shift tests accept the window from 3.5 s (the residual test switched off:
    alpha 1e-9), but its residuals are correlated, and no start is accepted. By 13 s the
    window from 3.5 s holds 2.4 swings and is accepted."""
    from eunoe_post.fluidized_bed import pseudo_steady_start
    rng = np.random.default_rng(4)
    t = np.arange(0.0, 13.0 + 1e-9, 1e-2)
    v = (0.48 + 0.02 * np.sin(2 * np.pi * t / 4.0 + rng.uniform(0, 2 * np.pi))
         + correlated_noise(rng, len(t), 1e-2, 0.07, 0.02))
    flat = np.full_like(t, 0.48)
    upto7 = t <= 7.0 + 1e-9
    args = (3.5, 3.0, 0.005)
    assert pseudo_steady_start(t[upto7], flat[upto7], v[upto7], *args,
                               alpha=1e-9) == pytest.approx(3.5)
    assert np.isnan(pseudo_steady_start(t[upto7], flat[upto7], v[upto7], *args))
    assert pseudo_steady_start(t, flat, v, *args) == pytest.approx(3.5)
