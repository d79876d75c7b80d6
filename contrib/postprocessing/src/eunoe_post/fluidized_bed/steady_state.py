"""Pseudo-steady state of a bed (thesis 6.5): the porosity is in the steady state once
it has come within a band around its mean over the last ``window`` seconds (5 s in the
thesis); averages and standard deviations are taken from then on (the thesis compares
5 s after that moment: ``delay``)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np


@dataclass
class SteadyState:
    reached: bool
    time: float          # first output time inside the band (nan if never)
    index: int           # its index (-1 if never)
    window_mean: float   # mean over the last window
    band: float          # half-width of the band


@dataclass
class TimeStatistics:
    start: float
    mean: float
    std: float
    n: int


def find_pseudo_steady_state(times: np.ndarray, values: np.ndarray, window: float = 5.0,
                             band: float | None = None, n_sigma: float = 3.0) -> SteadyState:
    """First output time at which ``values`` enter [m - band, m + band], m the mean over
    t >= t_end - window. Without ``band``, band = n_sigma times the standard deviation
    over that window (the fluctuation the pseudo-steady state itself shows)."""
    times = np.asarray(times, dtype=float)
    values = np.asarray(values, dtype=float)
    ok = np.isfinite(values)
    times, values = times[ok], values[ok]
    if len(times) == 0:
        return SteadyState(False, float("nan"), -1, float("nan"), float("nan"))
    last = times >= times[-1] - window
    m = float(np.mean(values[last]))
    if band is None:
        band = n_sigma * float(np.std(values[last]))
    inside = np.nonzero(np.abs(values - m) <= band)[0]
    if len(inside) == 0:
        return SteadyState(False, float("nan"), -1, m, float(band))
    k = int(inside[0])
    return SteadyState(True, float(times[k]), k, m, float(band))


def time_statistics(times: np.ndarray, values: np.ndarray, start: float) -> TimeStatistics:
    """Mean and (population) standard deviation of ``values`` for t >= start."""
    times = np.asarray(times, dtype=float)
    values = np.asarray(values, dtype=float)
    sel = (times >= start - 1e-12) & np.isfinite(values)
    if not np.any(sel):
        return TimeStatistics(start, float("nan"), float("nan"), 0)
    return TimeStatistics(start, float(np.mean(values[sel])), float(np.std(values[sel])), int(sel.sum()))


@dataclass
class BatchMeans:
    start: float
    mean: float
    sem: float          # standard error of the mean from the batch means
    n_batches: int
    batch_length: float  # s


def batch_means(times: np.ndarray, values: np.ndarray, start: float,
                n_batches: int = 10) -> BatchMeans:
    """Mean of ``values`` for t >= start and its standard error by batch means: the
    window cut into ``n_batches`` consecutive batches of equal length, SEM = std of the
    batch means (ddof 1) / sqrt(n_batches). Correlated samples (a bed's fluctuation
    lasts many output steps) make the naive std / sqrt(n) far too small; batches longer
    than the correlation time give independent batch means."""
    times = np.asarray(times, dtype=float)
    values = np.asarray(values, dtype=float)
    sel = (times >= start - 1e-12) & np.isfinite(values)
    t, v = times[sel], values[sel]
    if len(t) < 2 * n_batches or n_batches < 2:
        return BatchMeans(start, float(np.mean(v)) if len(v) else float("nan"),
                          float("nan"), 0, float("nan"))
    parts = np.array_split(v, n_batches)
    means = np.array([np.mean(p) for p in parts])
    return BatchMeans(start, float(np.mean(v)),
                      float(np.std(means, ddof=1) / np.sqrt(n_batches)), n_batches,
                      float((t[-1] - t[0]) / n_batches))


def drift(times: np.ndarray, values: np.ndarray, start: float) -> float:
    """The least-squares slope of ``values`` against time for t >= start (per second)."""
    times = np.asarray(times, dtype=float)
    values = np.asarray(values, dtype=float)
    sel = (times >= start - 1e-12) & np.isfinite(values)
    if sel.sum() < 2:
        return float("nan")
    return float(np.polyfit(times[sel], values[sel], 1)[0])


def _earliest_start(times: np.ndarray, first: float, least: float, step: float,
                    accept) -> float:
    """The earliest s = first + k step whose window [s, t_end] lasts at least ``least``
    seconds and for which ``accept(s)`` holds; NaN where none does."""
    t_end = float(times[-1])
    s = float(first)
    while t_end - s >= least - 1e-9:
        if accept(s):
            return s
        s += step
    return float("nan")


def _drift_within(times, values, s, t_end, max_change) -> bool:
    """Whether the fitted drift from ``s`` moves ``values`` by at most ``max_change``
    over [s, t_end]."""
    d = drift(times, values, s)
    return bool(np.isfinite(d) and abs(d) * (t_end - s) <= max_change)


def drift_free_start(times: np.ndarray, values: np.ndarray, first: float, least: float,
                     max_change: float, step: float = 0.1) -> float:
    """The earliest start s >= ``first`` whose window [s, t_end] lasts at least ``least``
    seconds and whose fitted drift moves ``values`` by at most ``max_change`` over it:
    |drift(s)| (t_end - s) <= max_change. NaN where no start qualifies.

    Why a search: the thesis's rule (``find_pseudo_steady_state``) on a noisy voidage
    can enter its band while the bed still contracts. A window that starts there keeps
    that contraction however long the run goes on, so its drift never falls below the
    limit. Moving the start later, in ``step`` increments, drops the transient and keeps
    the longest window that no longer trends."""
    times = np.asarray(times, dtype=float)
    values = np.asarray(values, dtype=float)
    ok = np.isfinite(values)
    times, values = times[ok], values[ok]
    if len(times) < 2:
        return float("nan")
    t_end = float(times[-1])
    return _earliest_start(times, first, least, step,
                           lambda s: _drift_within(times, values, s, t_end, max_change))


def _window(times, values, start):
    """The samples of ``values`` (and their times) from ``start`` on, where finite."""
    times = np.asarray(times, dtype=float)
    values = np.asarray(values, dtype=float)
    sel = (times >= start - 1e-12) & np.isfinite(values)
    return times[sel], values[sel]


def _batch_points(times, values, start, n_batches):
    """The ``n_batches`` batch means of ``values`` over [start, t_end] (consecutive runs
    of equally many samples) and their mean times; None where the window holds fewer
    than two samples per batch."""
    t, v = _window(times, values, start)
    if len(t) < 2 * n_batches:
        return None
    parts = np.array_split(np.arange(len(t)), n_batches)
    return (np.array([np.mean(t[i]) for i in parts]),
            np.array([np.mean(v[i]) for i in parts]), t)


@dataclass
class Trend:
    slope: float     # per second: the line fitted to the batch means
    slope_se: float  # its standard error, from the batch means' scatter about the line
    duration: float  # s: the window, start to the last sample

    @property
    def change(self) -> float:
        """What the fitted line moves the value by over the window."""
        return self.slope * self.duration

    def passes(self, max_change: float, n_se: float = 2.0) -> bool:
        """No trend beyond ``max_change`` that the noise resolves: the fitted change is
        at most ``max_change``, or the slope lies within ``n_se`` standard errors of 0."""
        if not (np.isfinite(self.slope) and np.isfinite(self.slope_se)):
            return False
        return abs(self.change) <= max_change or abs(self.slope) < n_se * self.slope_se


def trend(times: np.ndarray, values: np.ndarray, start: float,
          n_batches: int = 10) -> Trend:
    """The linear trend of ``values`` for t >= start, fitted to ``n_batches`` batch means
    (as in ``batch_means``), with the slope's standard error from the residuals (n - 2
    degrees of freedom).

    Why batch means: a raw least-squares fit treats every output step as independent,
    so its standard error is far too small for a bed whose fluctuations last many steps;
    batches longer than the correlation time give nearly independent points."""
    nan = float("nan")
    pts = _batch_points(times, values, start, n_batches)
    if pts is None or n_batches < 3:
        t, _ = _window(times, values, start)
        return Trend(nan, nan, float(t[-1] - start) if len(t) else nan)
    bt, bv, t = pts
    slope, intercept = np.polyfit(bt, bv, 1)
    residual = bv - (slope * bt + intercept)
    se = np.sqrt(np.sum(residual**2) / (n_batches - 2) / np.sum((bt - np.mean(bt))**2))
    return Trend(float(slope), float(se), float(t[-1] - start))


def _durbin_watson_weights(n):
    """The nonzero eigenvalues of M A M (A the first-difference quadratic form, M the
    projection off an intercept and a line through n equally spaced points): the
    Durbin-Watson statistic of independent normal errors about a fitted line is
    sum(l_i z_i^2) / sum(z_i^2), z_i independent standard normals (Durbin and Watson
    1950)."""
    x = np.column_stack([np.ones(n), np.arange(n, dtype=float)])
    m = np.eye(n) - x @ np.linalg.solve(x.T @ x, x.T)
    d = np.diff(np.eye(n), axis=0)
    lam = np.linalg.eigvalsh(m @ (d.T @ d) @ m)
    return np.sort(lam)[2:]  # the two zeros belong to the fitted intercept and slope


def _imhof_below_zero(w):
    """P(sum w_i z_i^2 < 0) for independent standard normals z_i (Imhof 1961, Eq. 3.2
    with x = 0)."""
    from scipy.integrate import quad

    def integrand(u):
        theta = 0.5 * np.sum(np.arctan(w * u))
        rho = np.prod((1.0 + (w * u)**2)**0.25)
        return np.sin(theta) / (u * rho)

    integral, _ = quad(integrand, 0.0, np.inf, limit=500)
    return 0.5 - integral / np.pi


@lru_cache(maxsize=None)
def durbin_watson_critical(n_batches: int, alpha: float = 0.05) -> float:
    """The lower alpha point d* of the Durbin-Watson statistic of ``n_batches``
    independent normal points about a line fitted through equally spaced times: below
    d* in a fraction alpha of them. Exact (Imhof's inversion of the characteristic
    function), not a bound: Savin and White's 1977 table gives only d_L <= d* <= d_U
    (0.879 and 1.320 for 10 points, 5 %)."""
    from scipy.optimize import brentq
    lam = _durbin_watson_weights(n_batches)
    return float(brentq(lambda c: _imhof_below_zero(lam - c) - alpha, lam[0] + 1e-9,
                        lam[-1] - 1e-9, xtol=1e-8))


@dataclass
class ResidualCorrelation:
    durbin_watson: float  # of the batch means' residuals about their fitted line
    max_residual: float   # the largest of those residuals, in absolute value
    n_batches: int

    def passes(self, max_change: float, alpha: float = 0.05) -> bool:
        """No correlation that matters: the residuals show no positive autocorrelation
        at level ``alpha`` (one-sided: d >= d*(n, alpha)), or none of them exceeds
        ``max_change``. Why the second: what the line misses then moves no batch mean,
        and so not the window's mean, by more than the drift the protocol allows
        (``Trend.passes``'s tolerance, applied to what is left after the line). A slow
        approach to the steady value (a curved trend) correlates the residuals too,
        however small it is."""
        if not (np.isfinite(self.durbin_watson) and np.isfinite(self.max_residual)):
            return False
        return (self.max_residual <= max_change
                or self.durbin_watson >= durbin_watson_critical(self.n_batches, alpha))


def residual_correlation(times: np.ndarray, values: np.ndarray, start: float,
                         n_batches: int = 10) -> ResidualCorrelation:
    """The Durbin-Watson statistic d = sum (e_(i+1) - e_i)^2 / sum e_i^2 of the residuals
    e_i of ``n_batches`` batch means of ``values`` over [start, t_end] about the line that
    ``trend`` fits to them.

    Why: ``batch_means``'s error and ``trend``'s slope error both take the batch means as
    independent. They are so only where each batch is long against the series' slowest
    fluctuation. A window shorter than the bed's slow swing (alumina-U0.0849: its height
    fell 297 -> 284 mm and came back in about 4 s; a 3.5 s window of 0.35 s batches)
    holds a smooth run of batch means, which a line fits no better than noise: the
    trend passed at 1.95 SE, while the two attempts' means differed by 3 combined SE.
    Their residuals are then correlated (d well below 2), which is what this test sees;
    batch means as independent as the errors assume give d near 2. Residuals about the
    line rather than the mean, so that a drift small enough to be allowed is not taken
    for correlation (Durbin and Watson's test of a regression's errors)."""
    pts = _batch_points(times, values, start, n_batches)
    nan = float("nan")
    if pts is None or n_batches < 4:
        return ResidualCorrelation(nan, nan, n_batches)
    bt, bv, _ = pts
    slope, intercept = np.polyfit(bt, bv, 1)
    e = bv - (slope * bt + intercept)
    ss = float(np.sum(e**2))
    d = float(np.sum(np.diff(e)**2) / ss) if ss > 0 else nan
    return ResidualCorrelation(d, float(np.max(np.abs(e))), n_batches)


@dataclass
class MeanShift:
    difference: float  # the mean over the window's first part less that over its last
    se: float          # its standard error if the window were stationary

    def passes(self, max_change: float, n_se: float = 3.0) -> bool:
        """The two parts agree: their means differ by at most ``max_change``, or by
        less than ``n_se`` standard errors."""
        if not (np.isfinite(self.difference) and np.isfinite(self.se)):
            return False
        return abs(self.difference) <= max_change or abs(self.difference) < n_se * self.se


def mean_shift(times: np.ndarray, values: np.ndarray, start: float,
               first_fraction: float = 0.3, last_fraction: float = 0.5,
               n_batches: int = 10) -> MeanShift:
    """The mean of ``values`` over the first ``first_fraction`` of the window
    [start, t_end] against that over its last ``last_fraction`` (Geweke's comparison of
    a chain's beginning with its end), with the standard error the difference would
    have if the window were stationary: the noise is taken from the last part alone,
    from ``n_batches`` batch means, and scaled to each part's length (the variance of a
    mean over a time much longer than the correlation time goes as 1 / its length).

    Why: a transient that ends inside the window, a voidage that falls and comes back (a
    V), fits a line of small slope whose residuals inflate its standard error, so
    ``trend`` passes it. The window's beginning then holds the transient and its end
    does not: their means differ. The noise comes from the end alone because the
    transient inflates any estimate that includes the beginning (with each part's own
    scatter, alginate-U0.00424's V was 2.1 SE; with the end's, 11). The first part is
    30 % rather than Geweke's 10 % so that a transient ending anywhere in the window's
    first third is seen. ``passes`` defaults to 3 SE: where the window is short against
    the noise's correlation time (an alumina window of 4 s, 0.3 s correlation) the
    batch means are correlated and the error is too small; stationary noise alarmed
    in 35 % of such windows at 2 SE."""
    t, v = _window(times, values, start)
    nan = float("nan")
    if len(t) < 2 * n_batches or n_batches < 2:
        return MeanShift(nan, nan)
    duration = t[-1] - start
    first = v[t <= start + first_fraction * duration]
    last = v[t >= t[-1] - last_fraction * duration]
    if len(first) == 0 or len(last) < 2 * n_batches:
        return MeanShift(nan, nan)
    means = np.array([np.mean(last[i]) for i in np.array_split(np.arange(len(last)), n_batches)])
    batch_var = float(np.var(means, ddof=1))  # of a mean over last_fraction / n_batches
    se = np.sqrt(batch_var * (last_fraction / n_batches / first_fraction + 1 / n_batches))
    return MeanShift(float(np.mean(first) - np.mean(last)), float(se))


def pseudo_steady_start(times: np.ndarray, height_values: np.ndarray,
                        values: np.ndarray, first: float, least: float,
                        max_change: float, step: float = 0.1, n_se: float = 2.0,
                        n_batches: int = 10, alpha: float = 0.05) -> float:
    """The earliest start s >= ``first`` (in ``step`` increments) whose window [s, t_end]
    lasts at least ``least`` seconds and on which both
    - ``height_values`` (the voidage from the bed height: smooth) drift by at most
      ``max_change`` (``drift_free_start``'s test), and
    - ``values`` (the voidage as reported: the pressure slope, noisy) show no trend
      beyond ``max_change`` that their noise resolves (``Trend.passes``), and
    - the window's first 30 % and last 50 % of ``values`` agree within ``max_change``
      or 3 standard errors of the end's noise (``MeanShift.passes``), and
    - the residuals of ``values``'s batch means about the trend's line are not
      positively autocorrelated at level ``alpha``, or all within ``max_change``
      (``ResidualCorrelation.passes``).
    NaN where no start qualifies.

    Why all three: the bed height is the mean particle height doubled, exact only for a
    uniform bed. A bed that contracts and then re-expands (a U-shaped height) fits a
    small height drift while the reported voidage still rises through the window. And a
    voidage that falls and comes back early in the window (alginate-U0.00424's wave of
    compaction, 0.500 to 0.461 and back by 8 s of a 0.5-13 s window) fits a line whose
    residuals hide it; its beginning and end differ. And a window shorter than the
    bed's slow swing (alumina-U0.0849's 3.5 s against a swing of about 4 s) holds batch
    means that follow one another: the errors the other tests take them to have are too
    small, so the run goes on until its batches are long enough to be independent."""
    times = np.asarray(times, dtype=float)
    height_values = np.asarray(height_values, dtype=float)
    values = np.asarray(values, dtype=float)
    ok = np.isfinite(height_values)
    if ok.sum() < 2:
        return float("nan")
    t_end = float(times[ok][-1])

    def steady(s):
        return (_drift_within(times[ok], height_values[ok], s, t_end, max_change)
                and trend(times, values, s, n_batches).passes(max_change, n_se)
                and mean_shift(times, values, s).passes(max_change)
                and residual_correlation(times, values, s, n_batches).passes(max_change,
                                                                           alpha))

    return _earliest_start(times[ok], first, least, step, steady)
