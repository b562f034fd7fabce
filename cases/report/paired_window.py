#!/usr/bin/env python3
"""Two runs' loads over the same interval, side by side: for twin runs that differ in one setting
and did not run equally far (one cut to fit a session), the statistics the report gives (mean, std
and max of Fx and Fz) over T0 to T1 from each run's forces.csv(.gz), each with its batch-means
uncertainty (8 batches; for max, the spread of the batches' maxima), and B's difference from A
with both uncertainties combined. Writes a Markdown table to standard output.

    python3 cases/report/paired_window.py RUN_A RUN_B T0 T1 [--names=A,B]
"""
import sys

import numpy as np

from force_series import complete_rows

BATCHES = 8


def force_series(folder):
    """(t, Fx, Fz) of the run's complete rows."""
    a = complete_rows(folder)
    return a[:, 0], a[:, 1], a[:, 3]


def statistics(x):
    """{name: (value, uncertainty)} of mean, std and max over BATCHES equal batches of x."""
    batches = np.array_split(x, BATCHES)
    spread = lambda values: np.std(values, ddof=1) / np.sqrt(BATCHES)
    return {
        "mean": (x.mean(), spread([b.mean() for b in batches])),
        "std": (x.std(), spread([b.std() for b in batches])),
        "max": (x.max(), np.std([b.max() for b in batches], ddof=1)),
    }


def main(run_a, run_b, t0, t1, names):
    rows = []
    series = {}
    for run in (run_a, run_b):
        t, fx, fz = force_series(run)
        kept = (t >= t0) & (t <= t1)
        if t[kept].size < 10 * BATCHES or t[-1] < t1:
            sys.exit(f"paired_window.py: {run} has no rows up to {t1} s (its last complete row is at {t[-1]:.4f} s)")
        series[run] = {"Fx": statistics(fx[kept]), "Fz": statistics(fz[kept])}
    print(f"Over {t0:g} to {t1:g} s; uncertainties from {BATCHES} batch means (max: the spread of the batches' maxima).\n")
    print(f"| | {names[0]} | {names[1]} | {names[1]} - {names[0]} |")
    print("|---|---|---|---|")
    for force in ("Fx", "Fz"):
        for name in ("mean", "std", "max"):
            (a, da), (b, db) = series[run_a][force][name], series[run_b][force][name]
            combined = np.hypot(da, db)
            relative = f", {100 * (b - a) / a:+.0f} %" if a != 0 else ""
            rows.append(f"| {force} {name} [N] | {a:.3g} ± {da:.2g} | {b:.3g} ± {db:.2g} | "
                        f"{b - a:+.3g} ± {combined:.2g} ({(b - a) / combined:+.1f} sigma{relative}) |")
    print("\n".join(rows))


if __name__ == "__main__":
    options = [a for a in sys.argv[1:] if a.startswith("--")]
    arguments = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(arguments) != 4 or any(not o.startswith("--names=") for o in options):
        sys.exit(__doc__)
    labels = options[0].split("=", 1)[1].split(",") if options else ["A", "B"]
    if len(labels) != 2:
        sys.exit("paired_window.py: --names takes two names, A,B")
    main(arguments[0], arguments[1], float(arguments[2]), float(arguments[3]), labels)
