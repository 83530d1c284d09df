"""Time averages with statistical error bars, and dominant frequencies.

Two estimators, one for each kind of metric (docs/validation.md, "Error bars"):

- The mean of a time series (pressure drop, bed height, a slab's solids
  fraction, ...) gets the standard error from its integrated autocorrelation
  time: sigma_mean = s * sqrt(2 tau_int / n), tau_int in samples, summed with
  Sokal's automatic window (the smallest M with M >= c tau_int(M), c = 5).
  For white noise tau_int = 1/2 and this is s / sqrt(n).
- A metric that is not a plain mean (a standard deviation, a frequency, a
  bubble diameter, the height of the largest gradient of an averaged profile,
  a velocity profile) is computed on each of B consecutive blocks of the
  window; its error is the standard error of the block values,
  std(blocks) / sqrt(B). The blocks are long (18 s / 6 = 3 s in the paper's
  window, against a bubble period of about 0.5 s), so they are nearly
  independent.
"""
import warnings

import numpy as np

SOKAL_C = 5.0


def autocorrelation(x):
    """Normalised autocorrelation rho(k), k = 0 .. n-1 (FFT, biased estimator)."""
    x = np.asarray(x, float)
    n = len(x)
    d = x - x.mean()
    var = np.dot(d, d) / n
    if n < 2 or var == 0:
        return np.ones(1)
    f = np.fft.rfft(d, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[:n] / n
    return acf / var


def integrated_autocorrelation_time(x, c=SOKAL_C):
    """tau_int in samples (1/2 for white noise), with Sokal's window."""
    rho = autocorrelation(x)
    n = len(rho)
    tau = 0.5
    for m in range(1, n):
        tau += rho[m]
        if m >= c * tau:
            break
    return max(tau, 0.5)


def mean_with_error(x):
    """(mean, standard error of the mean, tau_int in samples) of a time series."""
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    n = len(x)
    if n == 0:
        return float("nan"), float("nan"), float("nan")
    if n < 4:
        return float(x.mean()), float("nan"), float("nan")
    tau = integrated_autocorrelation_time(x)
    err = x.std(ddof=1) * np.sqrt(2.0 * tau / n)
    return float(x.mean()), float(err), float(tau)


def block_slices(n, blocks):
    """Index ranges of `blocks` consecutive blocks of nearly equal length."""
    edges = np.linspace(0, n, blocks + 1).round().astype(int)
    return [slice(a, b) for a, b in zip(edges[:-1], edges[1:]) if b > a]


def block_estimate(fn, n, blocks):
    """fn(slice) on each block: (mean of block values, std / sqrt(B), values).

    fn may return a scalar or an array (a profile); the mean and error are
    elementwise. With fewer than 2 blocks the error is NaN."""
    values = [np.asarray(fn(s), float) for s in block_slices(n, blocks)]
    values = np.array(values)
    with np.errstate(invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)   # a block without data gives NaN, on purpose
        mean = np.nanmean(values, axis=0) if len(values) else np.nan
        if len(values) >= 2:
            count = np.sum(np.isfinite(values), axis=0)
            err = np.nanstd(values, axis=0, ddof=1) / np.sqrt(np.maximum(count, 1))
            err = np.where(count >= 2, err, np.nan)
        else:
            err = np.full_like(np.asarray(mean, float), np.nan)
    return mean, err, values


def dominant_frequency(x, dt, fmin=0.2, fmax=None):
    """Frequency [Hz] of the largest peak of the periodogram of x (mean removed,
    Hann window), between fmin and fmax (default: Nyquist), refined by a
    parabola through the peak and its neighbours. NaN for too short a series."""
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    n = len(x)
    if n < 8:
        return float("nan")
    d = (x - x.mean()) * np.hanning(n)
    power = np.abs(np.fft.rfft(d)) ** 2
    freq = np.fft.rfftfreq(n, dt)
    fmax = freq[-1] if fmax is None else fmax
    band = np.where((freq >= fmin) & (freq <= fmax))[0]
    if len(band) == 0:
        return float("nan")
    k = band[np.argmax(power[band])]
    if 0 < k < len(power) - 1:
        a, b, c = np.log(power[k - 1:k + 2] + 1e-300)
        denom = a - 2 * b + c
        shift = 0.5 * (a - c) / denom if denom != 0 else 0.0
        return float(freq[k] + np.clip(shift, -0.5, 0.5) * (freq[1] - freq[0]))
    return float(freq[k])


def resample_uniform(t, x, dt):
    """x(t) on a uniform grid of step dt (linear interpolation): for series
    written at uneven times (a log line, or a solver's adjustable step)."""
    t = np.asarray(t, float)
    if len(t) < 2:
        return t, np.asarray(x, float)
    grid = np.arange(t[0], t[-1] + 0.5 * dt, dt)
    return grid, np.interp(grid, t, x)
