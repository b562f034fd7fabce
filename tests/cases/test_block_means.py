"""cases/report/block_means.py on a synthetic run folder whose Fx rises linearly from 0 to 4 N over
its first 2 s and then stays at 4 N plus noise (std 1 N), Fz half of it, sampled every 0.5 ms, the
particle count 100 then 200: the blocks of 1 s from 0 give the ramp's means 1 and 3 N, then 4 N
within 5 standard errors, the settled blocks' std 1 N within 5 %, Fz's means half of Fx's, and
the counts; a non-positive length is refused."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

script = sys.argv[1]
random = np.random.default_rng(7)
with tempfile.TemporaryDirectory() as folder:
    t = np.arange(0.0, 6.0, 5e-4)
    settled = t >= 2.0
    fx = np.where(settled, 4.0 + random.normal(0.0, 1.0, t.size), 2.0 * t)
    columns = np.zeros((t.size, 11))
    columns[:, 0], columns[:, 1], columns[:, 3] = t, fx, 0.5 * fx
    columns[:, 10] = np.where(settled, 200, 100)
    np.savetxt(os.path.join(folder, "forces.csv"), columns, delimiter=",",
               header="t_s,Fx_N,Fy_N,Fz_N,a,b,c,d,e,broken_bonds,particles", comments="")
    out = subprocess.run([sys.executable, script, folder, "--from=0", "--length=1"], capture_output=True,
                         text=True, check=True).stdout
    refused = subprocess.run([sys.executable, script, folder, "--from=0", "--length=0"], capture_output=True,
                             text=True)
print(out, end="")
rows = [r for r in out.splitlines() if re.match(r"\| \S+ \| [0-9.]+ to ", r)]
values = [[float(v) for v in r.split("|")[3:10]] for r in rows]
standard_error = 1.0 / np.sqrt(2000)
ok = len(values) == 5
if ok:
    fx_means = [v[0] for v in values]
    ok = (abs(fx_means[0] - 1.0) < 0.01 and abs(fx_means[1] - 3.0) < 0.01
          and all(abs(m - 4.0) < 5 * standard_error + 0.005 for m in fx_means[2:])
          and all(abs(v[1] - 1.0) < 0.05 for v in values[2:])
          and all(abs(v[3] - 0.5 * v[0]) < 0.006 for v in values)
          and [v[6] for v in values] == [100, 100, 200, 200, 200])
ok = ok and refused.returncode != 0 and "--length must be positive" in refused.stderr
sys.exit(0 if ok else 1)
