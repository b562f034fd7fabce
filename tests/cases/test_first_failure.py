"""cases/report/first_failure.py on synthetic run folders: Fx = 100 t N sampled every 0.5 ms and
bonds broken at 0.1, 0.2, 0.3 and 0.4 s: the first broken bond at 0.1 s with the highest Fx up
to it 10 N, three bonds by 0.3 s with 30 N; a run with ten asked for says it does not reach them;
a folder without a crack series is refused by name."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

script = sys.argv[1]
with tempfile.TemporaryDirectory() as folder:
    t = np.arange(0.0, 0.5, 5e-4)
    columns = np.zeros((t.size, 11))
    columns[:, 0], columns[:, 1] = t, 100.0 * t
    np.savetxt(os.path.join(folder, "forces.csv"), columns, delimiter=",",
               header="t_s,Fx_N,Fy_N,Fz_N,a,b,c,d,e,broken_bonds,particles", comments="")
    with open(os.path.join(folder, "cracks.csv"), "w") as f:
        f.write("t_s,x_m,y_m,z_m,mode,particle_a,particle_b\n")
        for k, when in enumerate((0.1, 0.2, 0.3, 0.4)):
            f.write(f"{when},-0.2,{0.01 * k},-0.014,{'tension' if k else 'shear'},{k},{k + 1}\n")
    three = subprocess.run([sys.executable, script, folder + ":run", "--bonds=3"], capture_output=True,
                           text=True, check=True).stdout
    ten = subprocess.run([sys.executable, script, folder + ":run", "--bonds=10"], capture_output=True,
                         text=True, check=True).stdout
    missing = subprocess.run([sys.executable, script, os.path.join(folder, "nothing")], capture_output=True,
                             text=True)
print(three + ten, end="")
row = re.search(r"\| run \| ([0-9.]+) \| (\S+), (\S+), (\S+) \| (\w+) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \|", three)
ok = (row is not None and abs(float(row.group(1)) - 0.1) < 1e-9 and row.group(5) == "shear"
      and abs(float(row.group(6)) - 10.0) < 0.06 and abs(float(row.group(7)) - 0.3) < 1e-9
      and abs(float(row.group(8)) - 30.0) < 0.06)
ok = ok and "| not reached |" in ten
ok = ok and missing.returncode != 0 and "is not a run folder" in missing.stderr
sys.exit(0 if ok else 1)
