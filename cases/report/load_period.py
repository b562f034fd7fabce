#!/usr/bin/env python3
"""The ice-load period of a run from its forces.csv(.gz), at a finer resolution than the run's
own Welch spectrum: the Hann-windowed periodogram of Fx over one segment from T0 to the last
complete row (resolution 1 / its length), its highest peaks (each refined by a parabola through
its neighbours), and the autocorrelation of Fx's means over 50 ms at 0.2 m/s, whose highest peak
among the lags searched is the load cycle's period. For a run whose window holds a few load
cycles, where Welch's averaged segments are too short to resolve the cycle.

The bands searched are drift distances per load cycle, so that one definition serves every
speed v: a peak of the periodogram between v / 0.67 m and v / 0.04 m (0.3 to 5 Hz at 0.2 m/s),
an autocorrelation lag between 0.06 m / v and 0.3 m / v (0.3 to 1.5 s at 0.2 m/s). The drift
speed is the run's (summary.json) unless --speed=V gives it.

    python3 cases/report/load_period.py RUN_DIR T0 [--speed=V]
"""
import json
import os
import sys

import numpy as np

from force_series import complete_rows

PERIODOGRAM_DRIFT_PER_CYCLE_M = (0.04, 0.67)
AUTOCORRELATION_DRIFT_PER_CYCLE_M = (0.06, 0.3)
MEAN_DRIFT_M = 0.01  # the autocorrelation's means span this drift (50 ms at 0.2 m/s)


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


def autocorrelation_period(t, x, speed):
    """(lag [s], correlation [-]) of the highest autocorrelation of x's means over MEAN_DRIFT_M of
    drift among the lags of the drift per cycle."""
    dt = np.median(np.diff(t))
    per_mean = max(1, int(round(MEAN_DRIFT_M / speed / dt)))
    means = x[: x.size // per_mean * per_mean].reshape(-1, per_mean).mean(axis=1)
    means = means - means.mean()
    correlation = np.correlate(means, means, "full")[means.size - 1:] / (means @ means)
    lags = np.arange(means.size) * per_mean * dt
    low, high = (d / speed for d in AUTOCORRELATION_DRIFT_PER_CYCLE_M)
    k = np.argmax(np.where((lags >= low) & (lags <= high), correlation, -np.inf))
    return lags[k], correlation[k]


def load_cycle(t, fx, t0, speed):
    """The load cycle of Fx(t) from t0 on: {from_s, to_s, frequency_Hz (the periodogram's highest
    peak), resolution_Hz, peaks [(Hz, relative power)], period_s and correlation (the
    autocorrelation's)}; ValueError with fewer than 16 samples."""
    kept = t >= t0
    t, x = t[kept], fx[kept]
    if t.size < 16:
        raise ValueError(f"fewer than 16 rows of forces after t = {t0} s")
    peaks, resolution = periodogram_peaks(t, x, speed)
    lag, correlation = autocorrelation_period(t, x, speed)
    return {"from_s": float(t[0]), "to_s": float(t[-1]), "frequency_Hz": float(peaks[0][0]),
            "resolution_Hz": float(resolution), "peaks": [(float(f), float(p)) for f, p in peaks],
            "period_s": float(lag), "correlation": float(correlation)}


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
    low, high = (d / speed for d in AUTOCORRELATION_DRIFT_PER_CYCLE_M)
    print(f"autocorrelation of the {1e3 * MEAN_DRIFT_M / speed:.0f} ms means: highest peak in {low:.2g} to {high:.2g} s "
          f"at {p['period_s']:.2f} s (r = {p['correlation']:.2f})")


if __name__ == "__main__":
    main(sys.argv[1:])
