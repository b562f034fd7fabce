#!/usr/bin/env python3
"""The ice-load period of a run from its forces.csv(.gz), at a finer resolution than the run's
own Welch spectrum: the Hann-windowed periodogram of Fx over one segment from T0 to the last
complete row (resolution 1 / its length), its highest peaks between 0.3 and 5 Hz (each refined
by a parabola through its neighbours), and the
autocorrelation of Fx's 50 ms means, whose first peak between 0.3 and 1.5 s is the load cycle's
period. For a run whose window holds a few load cycles, where Welch's averaged segments are too
short to resolve the cycle.

    python3 cases/report/load_period.py RUN_DIR T0
"""
import sys

import numpy as np

from force_series import complete_rows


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


def main(folder, t0):
    t, fx = fx_series(folder)
    kept = t >= t0
    t, x = t[kept], fx[kept] - fx[kept].mean()
    dt = np.median(np.diff(t))
    power = np.abs(np.fft.rfft(x * np.hanning(x.size))) ** 2
    f = np.fft.rfftfreq(x.size, dt)
    band = (f > 0.3) & (f < 5.0)
    peaks = [k for k in np.argsort(np.where(band, power, 0.0))[::-1][:3]]
    print(f"Fx over {t[0]:.3f} to {t[-1]:.3f} s, resolution {f[1]:.3f} Hz: periodogram peaks "
          + ", ".join(f"{refined(f, power, k):.3f} Hz ({power[k] / power[peaks[0]]:.2f})" for k in peaks))
    per_mean = int(round(0.05 / dt))
    means = x[: x.size // per_mean * per_mean].reshape(-1, per_mean).mean(axis=1)
    means -= means.mean()
    correlation = np.correlate(means, means, "full")[means.size - 1:] / (means @ means)
    lags = np.arange(means.size) * per_mean * dt
    window = (lags >= 0.3) & (lags <= 1.5)
    k = np.argmax(np.where(window, correlation, -np.inf))
    print(f"autocorrelation of the 50 ms means: first peak in 0.3 to 1.5 s at {lags[k]:.2f} s (r = {correlation[k]:.2f})")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]))
