#!/usr/bin/env python3
"""Bursts of broken bonds in run folders: bonds that break with gaps under 2 ms between them are one
burst. For each folder, how many bursts of 30 bonds or more, their median size, their median reach
(the farthest bond from the cone's axis), and how many bonds broke at the window's back
(x < -0.6 m): whether dashpots, walls or a step change how cracks run.

    python3 cases/report/crack_bursts.py RUN_DIR [RUN_DIR ...]   # reads cracks.csv(.gz)
"""
import numpy as np, gzip, csv, sys, os
def rows(path):
    op = gzip.open if path.endswith('.gz') else open
    with op(path, 'rt') as f:
        r = csv.reader(f); next(r); return np.array([[float(v) if i < 4 else 0 for i, v in enumerate(row)] for row in r])
for run in sys.argv[1:]:
    p = os.path.join(run, 'cracks.csv.gz')
    if not os.path.exists(p): p = os.path.join(run, 'cracks.csv')
    a = rows(p); a = a[np.argsort(a[:, 0])]
    t, x, y = a[:, 0], a[:, 1], a[:, 2]
    cut = np.where(np.diff(t) > 0.002)[0] + 1
    starts, ends = np.r_[0, cut], np.r_[cut, len(t)]
    big = [(s, e) for s, e in zip(starts, ends) if e - s >= 30]
    reach = [np.hypot(x[s:e], y[s:e]).max() for s, e in big]
    back = np.sum(x < -0.6)
    print("%s: %d bonds, %d bursts of >= 30 bonds (%d in the window from 0.86 s), median size %d, median reach %.2f m from the cone axis, %d bonds at x < -0.6 m"
          % (os.path.basename(run), len(t), len(big), sum(t[s] >= 0.86 for s, e in big), np.median([e - s for s, e in big]), np.median(reach), back))
