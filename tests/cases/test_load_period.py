"""cases/report/load_period.py on synthetic run folders: a saw-tooth Fx (teeth rising by 20 N, with
noise) sampled every 0.5 ms, of period 0.75 s for 6 s at 0.2 m/s and of the same drift per cycle
(0.15 m) at 0.08 m/s, 1.875 s for 15 s, gives its frequency within half the periodogram's
resolution and its period within one autocorrelation mean, at both speeds; a folder without a
drift speed in summary.json and no --speed is refused. The test against red noise finds that
saw-tooth's peak significant, and finds significant no more than 8 of 100 series of red noise
alone (a first-order autoregressive process, 0.4 correlated over 50 ms: nominally 5 at the 5 %
level; the test is conservative, and finds 1); a constant Fx has no load cycle (refused)."""
import json
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

script = sys.argv[1]
sys.path.insert(0, os.path.dirname(script))
import load_period  # noqa: E402


def write_run(folder, period, duration, speed=None):
    t = np.arange(0.0, duration, 5e-4)
    fx = 20.0 * np.mod(t / period, 1.0) + np.random.default_rng(1).normal(0.0, 2.0, t.size)
    columns = np.zeros((t.size, 11))
    columns[:, 0], columns[:, 1] = t, fx
    np.savetxt(os.path.join(folder, "forces.csv"), columns, delimiter=",", header="t_s,Fx_N,Fy_N,Fz_N,a,b,c,d,e,f,g",
               comments="")
    if speed is not None:
        with open(os.path.join(folder, "summary.json"), "w", encoding="utf-8") as f:
            json.dump({"analysis": {"window": {"drift_speed_m_per_s": speed}}}, f)


def finds_its_period(period, duration, speed, options):
    with tempfile.TemporaryDirectory() as folder:
        write_run(folder, period, duration, speed)
        out = subprocess.run([sys.executable, script, folder, "0.5"] + options, capture_output=True, text=True,
                             check=True).stdout
    print(out, end="")
    resolution = float(re.search(r"resolution ([0-9.]+) Hz", out).group(1))
    peak = float(re.search(r"periodogram peaks ([0-9.]+) Hz", out).group(1))
    significant = ": significant at 5 %" in out
    mean = float(re.search(r"the ([0-9.]+) ms means", out).group(1)) * 1e-3
    lag = float(re.search(r"at ([0-9.]+) s \(r", out).group(1))
    return abs(peak - 1 / period) <= resolution / 2 and abs(lag - period) <= mean and significant


def red_noise_found_significant(series):
    """How many of @p series seeded series of red noise alone, 8 s at 0.2 m/s sampled every
    0.5 ms, load_period's test finds significant."""
    dt, found = 5e-4, 0
    t = np.arange(0.0, 8.0, dt)
    for seed in range(series):
        x = load_period.red_noise_series(0.4 ** (dt / 0.05), (1, t.size), np.random.default_rng(seed))[0]
        found += load_period.is_significant(load_period.load_cycle(t, x, 0.5, 0.2)["significance"]["p_global"])
    return found


def constant_series_is_refused():
    t = np.arange(0.0, 8.0, 5e-4)
    try:
        load_period.load_cycle(t, np.full(t.size, 3.0), 0.5, 0.2)
    except ValueError as e:
        print(f"a constant Fx: {e}")
        return True
    return False


ok = finds_its_period(0.75, 6.0, None, ["--speed=0.2"]) and finds_its_period(1.875, 15.0, 0.08, [])
with tempfile.TemporaryDirectory() as folder:
    write_run(folder, 0.75, 6.0)
    refused = subprocess.run([sys.executable, script, folder, "0.5"], capture_output=True, text=True)
print(refused.stderr, end="")
ok = ok and refused.returncode != 0 and "--speed" in refused.stderr
noise = red_noise_found_significant(100)
print(f"red noise alone: {noise} of 100 series significant")
ok = ok and noise <= 8 and constant_series_is_refused()
sys.exit(0 if ok else 1)
