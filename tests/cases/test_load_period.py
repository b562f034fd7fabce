"""cases/report/load_period.py on a synthetic run folder: a saw-tooth Fx of period 0.75 s (teeth
every 0.75 s rising by 20 N, with noise), sampled every 0.5 ms for 6 s, gives its frequency
(1.333 Hz) within half the periodogram's resolution and its period within one 50 ms mean from the
autocorrelation."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

script = sys.argv[1]
with tempfile.TemporaryDirectory() as folder:
    t = np.arange(0.0, 6.0, 5e-4)
    fx = 20.0 * np.mod(t / 0.75, 1.0) + np.random.default_rng(1).normal(0.0, 2.0, t.size)
    columns = np.zeros((t.size, 11))
    columns[:, 0], columns[:, 1] = t, fx
    np.savetxt(os.path.join(folder, "forces.csv"), columns, delimiter=",", header="t_s,Fx_N,Fy_N,Fz_N,a,b,c,d,e,f,g",
               comments="")
    out = subprocess.run([sys.executable, script, folder, "0.5"], capture_output=True, text=True, check=True).stdout
print(out, end="")
resolution = float(re.search(r"resolution ([0-9.]+) Hz", out).group(1))
peak = float(re.search(r"periodogram peaks ([0-9.]+) Hz", out).group(1))
period = float(re.search(r"at ([0-9.]+) s \(r", out).group(1))
ok = abs(peak - 1 / 0.75) <= resolution / 2 and abs(period - 0.75) <= 0.05
sys.exit(0 if ok else 1)
