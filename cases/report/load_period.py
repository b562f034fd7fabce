#!/usr/bin/env python3
"""The ice-load period of a run from its forces.csv(.gz), at a finer resolution than the run's
own Welch spectrum: the Hann-windowed periodogram of Fx over one segment from T0 to the last
complete row (resolution 1 / its length), its highest peaks (each refined by a parabola through
its neighbours), and the autocorrelation of Fx's means over 50 ms at 0.2 m/s, whose highest peak
among the lags searched is the load cycle's period. For a run whose window holds a few load
cycles, where Welch's averaged segments are too short to resolve the cycle.

Whether the highest peak is a load cycle or the noise of a saw-tooth series is tested against red
noise (Vaughan 2005, A&A 431, 391, with the autoregressive background of Gilman et al. 1963):
Fx, low-passed and sampled every 10 mm of drift, has its periodogram over the band fitted by the
spectrum of a first-order autoregressive process (its correlation and level, by Whittle's
likelihood), and the peak's ratio R to that background is its height. R has the nominal chance
exp(-R) of being reached by the background at the peak's bin. The global chance, that red noise
reaches R at some bin of the band (the peak was searched for over the band), is counted over
2000 series of the fitted process, each put through the same fit, so that the fit's own scatter
and the taper's correlation of neighbouring bins are in it. A peak is significant where the
global chance is below 5 %; only then is its frequency a statistic of the run. On red noise the
test is conservative (1 of 100 series significant, `tests/cases/test_load_period.py`).

The bands searched are drift distances per load cycle, so that one definition serves every
speed v: a peak of the periodogram between v / 0.67 m and v / 0.04 m (0.3 to 5 Hz at 0.2 m/s),
an autocorrelation lag between 0.06 m / v and 0.3 m / v (0.3 to 1.5 s at 0.2 m/s). The drift
speed is the run's (summary.json) unless --speed=V gives it.

    python3 cases/report/load_period.py RUN_DIR T0 [--speed=V]
"""
import json
import math
import os
import sys

import numpy as np
import scipy.signal

from force_series import complete_rows

PERIODOGRAM_DRIFT_PER_CYCLE_M = (0.04, 0.67)
AUTOCORRELATION_DRIFT_PER_CYCLE_M = (0.06, 0.3)
MEAN_DRIFT_M = 0.01  # the autocorrelation's means and the red-noise test's samples span this drift (50 ms at 0.2 m/s)
SIGNIFICANCE_LEVEL = 0.05  # a peak whose global chance under red noise is below this is significant
RED_NOISE_SURROGATES = 2000  # red-noise series the global chance is counted over
RED_NOISE_AUTOCORRELATIONS = np.linspace(-0.95, 0.98, 194)  # the grid the background's r is fitted on


def fx_series(folder):
    """(t, Fx) of the run's complete rows."""
    a = complete_rows(folder)
    return a[:, 0], a[:, 1]


def refined(f, power, k):
    """The frequency of bin k, moved to the vertex of the parabola through it and its neighbours
    where it is a local maximum (as the run's own dominant frequency)."""
    if 0 < k < power.size - 1 and power[k - 1] <= power[k] >= power[k + 1]:
        curvature = power[k - 1] - 2 * power[k] + power[k + 1]
        if curvature < 0:
            return f[k] + 0.5 * (power[k - 1] - power[k + 1]) / curvature * (f[1] - f[0])
    return f[k]


def periodogram_peaks(t, x, speed, count=3):
    """([(frequency [Hz], power over the highest's)] of the count highest bins of x's periodogram
    in the band of the drift per cycle, highest first; the resolution [Hz])."""
    x = x - x.mean()
    dt = np.median(np.diff(t))
    power = np.abs(np.fft.rfft(x * np.hanning(x.size))) ** 2
    f = np.fft.rfftfreq(x.size, dt)
    low, high = (speed / d for d in PERIODOGRAM_DRIFT_PER_CYCLE_M[::-1])
    band = (f > low) & (f < high)
    peaks = np.argsort(np.where(band, power, 0.0))[::-1][:count]
    return [(refined(f, power, k), power[k] / power[peaks[0]]) for k in peaks], f[1]


def per_drift(t, speed):
    """(the samples of t in MEAN_DRIFT_M of drift, at least 1; the sampling interval [s])."""
    dt = np.median(np.diff(t))
    return max(1, int(round(MEAN_DRIFT_M / speed / dt))), dt


def drift_means(t, x, speed):
    """(x's means over MEAN_DRIFT_M of drift less their mean, their interval [s])."""
    per_mean, dt = per_drift(t, speed)
    means = x[: x.size // per_mean * per_mean].reshape(-1, per_mean).mean(axis=1)
    return means - means.mean(), per_mean * dt


def drift_samples(t, x, speed):
    """(x low-passed and sampled every MEAN_DRIFT_M of drift, less its mean; the interval [s]): a
    zero-phase eighth-order Butterworth filter at 0.8 of the new Nyquist frequency first, so that
    the breaking events' power (tens of Hz) does not alias into the band."""
    per_sample, dt = per_drift(t, speed)
    if per_sample > 1:
        x = scipy.signal.sosfiltfilt(scipy.signal.butter(8, 0.8 / per_sample, output="sos"), x)
    samples = x[per_sample // 2::per_sample]
    return samples - samples.mean(), per_sample * dt


def red_noise_ratios(series, interval, speed):
    """(the band's frequencies [Hz], each row of @p series' periodogram over the band divided by
    its red-noise background, the backgrounds' autocorrelations r): the background of a row is
    the spectrum of a first-order autoregressive process, L (1 - r^2) / (1 - 2 r cos(2 pi f dt)
    + r^2), its r and level L fitted to the row's periodogram over the band by Whittle's
    likelihood (the ordinates scattered as the background times chi-squared with two degrees of
    freedom over two): for each r of a grid the level is the mean ratio, and the r kept is the
    one of the least mean log background."""
    series = np.atleast_2d(series)
    power = np.abs(np.fft.rfft(series * np.hanning(series.shape[1]), axis=1)) ** 2
    f = np.fft.rfftfreq(series.shape[1], interval)
    low, high = (speed / d for d in PERIODOGRAM_DRIFT_PER_CYCLE_M[::-1])
    band = (f > low) & (f < high)
    r = RED_NOISE_AUTOCORRELATIONS[:, None]
    shape = (1 - r * r) / (1 - 2 * r * np.cos(2 * np.pi * f[band] * interval) + r * r)  # (grid, bins)
    level = (power[:, None, band] / shape[None]).mean(axis=2)  # (rows, grid)
    best = np.argmin(np.log(level) + np.log(shape).mean(axis=1)[None], axis=1)
    background = level[np.arange(best.size), best][:, None] * shape[best]
    return f[band], power[:, band] / background, RED_NOISE_AUTOCORRELATIONS[best]


def red_noise_series(r, shape, rng):
    """Series of the first-order autoregressive process x[i] = r x[i-1] + noise, started in its
    stationary state, less their means: one per row of @p shape."""
    noise = rng.normal(size=shape)
    noise[:, 0] /= math.sqrt(1 - r * r)
    x = scipy.signal.lfilter([1.0], [1.0, -r], noise, axis=1)
    return x - x.mean(axis=1, keepdims=True)


def red_noise_significance(t, x, speed, frequency, surrogates=RED_NOISE_SURROGATES, seed=0):
    """The periodogram of x's drift samples at the band's bin nearest @p frequency [Hz] against red
    noise: {ratio (to the fitted background), p_local (exp(-ratio): nominal, the fit's own
    scatter left out), p_global (the share of red-noise surrogates, of the fitted background,
    whose highest ratio over the band reaches it: the peak was searched for over the band),
    bins (the band's), autocorrelation (the background's r per drift sample)}."""
    samples, interval = drift_samples(t, x, speed)
    f, ratio, r = red_noise_ratios(samples, interval, speed)
    peak = float(ratio[0, np.argmin(np.abs(f - frequency))])
    null = red_noise_series(float(r[0]), (surrogates, samples.size), np.random.default_rng(seed))
    reached = int(np.sum(red_noise_ratios(null, interval, speed)[1].max(axis=1) >= peak))
    return {"ratio": peak, "p_local": math.exp(-peak), "p_global": (reached + 1) / (surrogates + 1),
            "bins": int(f.size), "autocorrelation": float(r[0])}


def autocorrelation_period(t, x, speed):
    """(lag [s], correlation [-]) of the highest autocorrelation of x's means over MEAN_DRIFT_M of
    drift among the lags of the drift per cycle."""
    means, interval = drift_means(t, x, speed)
    correlation = np.correlate(means, means, "full")[means.size - 1:] / (means @ means)
    lags = np.arange(means.size) * interval
    low, high = (d / speed for d in AUTOCORRELATION_DRIFT_PER_CYCLE_M)
    k = np.argmax(np.where((lags >= low) & (lags <= high), correlation, -np.inf))
    return lags[k], correlation[k]


def load_cycle(t, fx, t0, speed):
    """The load cycle of Fx(t) from t0 on: {from_s, to_s, frequency_Hz (the periodogram's highest
    peak), resolution_Hz, peaks [(Hz, relative power)], significance (red_noise_significance() of
    the highest), period_s and correlation (the autocorrelation's)}; ValueError with fewer than 16
    samples or a constant Fx."""
    kept = t >= t0
    t, x = t[kept], fx[kept]
    if t.size < 16:
        raise ValueError(f"fewer than 16 rows of forces after t = {t0} s")
    if not np.all(np.isfinite(x)) or np.all(x == x[0]):
        raise ValueError(f"Fx is constant (or not finite) after t = {t0} s: no load cycle")
    peaks, resolution = periodogram_peaks(t, x, speed)
    lag, correlation = autocorrelation_period(t, x, speed)
    return {"from_s": float(t[0]), "to_s": float(t[-1]), "frequency_Hz": float(peaks[0][0]),
            "resolution_Hz": float(resolution), "peaks": [(float(f), float(p)) for f, p in peaks],
            "significance": red_noise_significance(t, x, speed, peaks[0][0]),
            "period_s": float(lag), "correlation": float(correlation)}


def is_significant(p_global):
    """Whether a peak of that global chance under red noise stands out of it."""
    return p_global < SIGNIFICANCE_LEVEL


def run_speed(folder):
    """The drift speed [m/s] of the run's analysis window (summary.json); None without one."""
    try:
        with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
            return json.load(f)["analysis"]["window"]["drift_speed_m_per_s"] or None
    except (OSError, KeyError, TypeError, ValueError):
        return None


def main(argv):
    options = [a for a in argv if a.startswith("--")]
    arguments = [a for a in argv if not a.startswith("--")]
    if len(arguments) != 2 or any(not o.startswith("--speed=") for o in options):
        sys.exit(__doc__)
    folder, t0 = arguments[0], float(arguments[1])
    speed = float(options[-1].split("=", 1)[1]) if options else run_speed(folder)
    if not speed or speed <= 0:
        sys.exit(f"load_period.py: {folder} has no drift speed in summary.json: give --speed=V (m/s, > 0)")
    try:
        p = load_cycle(*fx_series(folder), t0, speed)
    except ValueError as e:
        sys.exit(f"load_period.py: {folder}: {e}")
    print(f"Fx over {p['from_s']:.3f} to {p['to_s']:.3f} s at {speed:g} m/s, resolution {p['resolution_Hz']:.3f} Hz: "
          "periodogram peaks " + ", ".join(f"{f:.3f} Hz ({power:.2f})" for f, power in p["peaks"]))
    significance = p["significance"]
    print(f"against red noise (samples every {1e3 * MEAN_DRIFT_M / speed:.0f} ms, the background's autocorrelation "
          f"{significance['autocorrelation']:.2f} per sample): the highest peak {significance['ratio']:.2f} x the "
          f"background, nominal chance {significance['p_local']:.2g} at its bin, {significance['p_global']:.2g} over "
          f"the band's {significance['bins']} bins: "
          + ("significant" if is_significant(significance["p_global"]) else "not significant")
          + f" at {100 * SIGNIFICANCE_LEVEL:g} %")
    low, high = (d / speed for d in AUTOCORRELATION_DRIFT_PER_CYCLE_M)
    print(f"autocorrelation of the {1e3 * MEAN_DRIFT_M / speed:.0f} ms means: highest peak in {low:.2g} to {high:.2g} s "
          f"at {p['period_s']:.2f} s (r = {p['correlation']:.2f})")


if __name__ == "__main__":
    main(sys.argv[1:])
