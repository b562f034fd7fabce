"""cases/report/floe_report.py across runs on synthetic rigid runs at 0.08, 0.14 and 0.20 m/s whose
Fx is a saw-tooth of f = 7 v (the same 0.143 m of drift per load cycle), each over an analysis
window of ten cycles: the periodogram's frequency of each run is 7 v within half its resolution,
its load cycles in the window are 10 within one, and the slope fitted through the three is 7 Hz per
m/s within two standard errors; the table in across_runs.md shows each run's load cycles. A fourth
run at 0.11 m/s whose Fx is red noise alone has a peak that is not significant, and is left out of
the periodogram's fit."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

script = sys.argv[1]
K_HZ_PER_M_S, CYCLES, START_S = 7.0, 10, 0.5
speeds = (0.08, 0.14, 0.20)
NOISE_SPEED = 0.11
sys.path.insert(0, os.path.dirname(script))
from load_period import red_noise_series  # noqa: E402
with tempfile.TemporaryDirectory() as work:
    folders = []
    for v in speeds + (NOISE_SPEED,):
        folder = os.path.join(work, f"v{v}")
        os.makedirs(folder)
        f = K_HZ_PER_M_S * v
        end = START_S + CYCLES / f
        t = np.arange(0.0, end, 1e-3)
        if v == NOISE_SPEED:  # 0.4 correlated over 10 mm of drift
            fx = 10.0 + 5.0 * red_noise_series(0.4 ** (1e-3 * v / 0.01), (1, t.size), np.random.default_rng(3))[0]
        else:
            fx = 20.0 * np.mod(t * f, 1.0) + np.random.default_rng(2).normal(0.0, 2.0, t.size)
        columns = np.zeros((t.size, 11))
        columns[:, 0], columns[:, 1], columns[:, 3] = t, fx, 0.5 * fx
        np.savetxt(os.path.join(folder, "forces.csv"), columns, delimiter=",", comments="",
                   header="t_s,Fx_N,Fy_N,Fz_N,Mx_waterline_Nm,My_waterline_Nm,Mz_Nm,Mx_foundation_Nm,"
                          "My_foundation_Nm,broken_bonds,particles")
        window = {"drift_speed_m_per_s": v, "start_s": START_S, "end_s": float(t[-1])}
        estimate = lambda x: {"value": float(x), "uncertainty": 0.1}
        forces = {c: {s: estimate(getattr(np, s)(k * fx)) for s in ("max", "min", "mean", "std")}
                  for c, k in (("Fx", 1.0), ("Fy", 0.0), ("Fz", 0.5))}
        with open(os.path.join(folder, "summary.json"), "w", encoding="utf-8") as out:
            json.dump({"status": "done", "structure": {"mode": "rigid"}, "analysis": {"window": window},
                       "forces": forces}, out)
        with open(os.path.join(folder, "scene.prm"), "w", encoding="utf-8") as out:
            out.write(f"subsection Ice\n  set drift speed = {v}\nend\n")
        folders.append(folder)
    report = os.path.join(work, "across")
    done = subprocess.run([sys.executable, script] + folders + ["-o", report], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(done.stdout + done.stderr)
    with open(os.path.join(report, "across_runs.json"), encoding="utf-8") as f:
        result = json.load(f)
    with open(os.path.join(report, "across_runs.md"), encoding="utf-8") as f:
        table = f.read()
ok = True
for run in result["runs"]:
    v, p, cycles = run["drift_speed_m_per_s"], run["periodogram_frequency_Hz"], run["load_cycles"]
    print(f"v = {v} m/s: periodogram {p['value']:.4f} ± {p['uncertainty']:.4f} Hz (7 v = {7 * v:.4f}), chance "
          f"{p['p_global']:.2g} under red noise, {cycles:.2f} load cycles")
    if v == NOISE_SPEED:
        ok &= not run["periodogram_significant"]
    else:
        ok &= run["periodogram_significant"]
        ok &= abs(p["value"] - K_HZ_PER_M_S * v) <= p["uncertainty"] and abs(cycles - CYCLES) <= 1.0
fit = result["periodogram"]
print(f"fit: k = {fit['k_Hz_per_m_per_s']:.3f} ± {fit['standard_error']:.3f} Hz per m/s over {fit['runs']} runs")
ok &= fit["runs"] == 3 and abs(fit["k_Hz_per_m_per_s"] - K_HZ_PER_M_S) <= 2 * fit["standard_error"]
ok &= "load cycles in the window" in table
sys.exit(0 if ok else 1)
