"""cases/report/paired_window.py on two synthetic run folders: Fx = 2 N and 3 N plus the same kind
of noise (std 1 N), Fz half of it, sampled every 0.5 ms, B written past the interval and A only to
its end: B - A comes out +1 N in mean Fx within three of its combined uncertainties, the stds
agree within theirs, and an interval past A's last row is refused."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

script = sys.argv[1]
random = np.random.default_rng(4)
with tempfile.TemporaryDirectory() as root:
    folders = []
    for name, level, end in (("a", 2.0, 3.0), ("b", 3.0, 4.0)):
        t = np.arange(0.0, end, 5e-4)
        fx = level + random.normal(0.0, 1.0, t.size)
        columns = np.zeros((t.size, 11))
        columns[:, 0], columns[:, 1], columns[:, 3] = t, fx, 0.5 * fx
        folder = os.path.join(root, name)
        os.mkdir(folder)
        np.savetxt(os.path.join(folder, "forces.csv"), columns, delimiter=",",
                   header="t_s,Fx_N,Fy_N,Fz_N,a,b,c,d,e,f,g", comments="")
        folders.append(folder)
    out = subprocess.run([sys.executable, script, *folders, "0.5", "2.9"], capture_output=True, text=True,
                         check=True).stdout
    past = subprocess.run([sys.executable, script, *folders, "0.5", "3.5"], capture_output=True, text=True)
print(out, end="")
mean = re.search(r"\| Fx mean \[N\] \| .* \| ([+-][0-9.]+) ± ([0-9.]+) ", out)
std = re.search(r"\| Fx std \[N\] \| .* \| ([+-][0-9.e-]+) ± ([0-9.e-]+) ", out)
ok = (mean is not None and abs(float(mean.group(1)) - 1.0) <= 3 * float(mean.group(2))
      and std is not None and abs(float(std.group(1))) <= 3 * float(std.group(2))
      and past.returncode != 0 and "no rows up to 3.5 s" in past.stderr)
sys.exit(0 if ok else 1)
