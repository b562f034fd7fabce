#!/usr/bin/env python3
"""Where and when bonds break, run beside run: for each run folder, the x of every broken bond
(its centre at failure) against time, coloured by its y, over Fx on the cone. A crack that runs
through the sheet is a straight streak of broken bonds from the cone (x near -0.2 m) towards the
sheet's back; bending failure at the cone stays near it.

    python3 cases/report/crack_runs.py OUT.png "TITLE" RUN_DIR:LABEL [RUN_DIR:LABEL ...] [--end T]

reads cracks.csv(.gz) and forces.csv(.gz) of each run; needs python3-matplotlib.
"""
import csv, gzip, os, sys
import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt


def table(folder, name):
    for path, op in ((os.path.join(folder, name + '.gz'), gzip.open), (os.path.join(folder, name), open)):
        if os.path.exists(path):
            with op(path, 'rt') as f:
                rows = list(csv.reader(f))
            header = rows[0]
            return header, np.array([[float(v) for v in r[:4]] for r in rows[1:]]).reshape(-1, 4) if name.startswith('cracks') \
                else np.array([[float(v) for v in r] for r in rows[1:]])
    sys.exit(f"{folder}: no {name}(.gz)")


def main(argv):
    end = None
    if '--end' in argv:
        k = argv.index('--end'); end = float(argv[k + 1]); del argv[k:k + 2]
    out, title, runs = argv[0], argv[1], [a.rsplit(':', 1) for a in argv[2:]]
    fig, axes = plt.subplots(len(runs), 1, figsize=(9, 2.9 * len(runs)), sharex=True, sharey=True, squeeze=False)
    twins = []
    for ax, (folder, label) in zip(axes[:, 0], runs):
        _, cracks = table(folder, 'cracks.csv')
        header, forces = table(folder, 'forces.csv')
        t_end = end if end is not None else forces[-1, 0]
        kept = cracks[cracks[:, 0] <= t_end]
        half_width = max(np.abs(cracks[:, 2]).max(), 1e-3) if len(cracks) else 1.0
        sc = ax.scatter(kept[:, 0], kept[:, 1], c=kept[:, 2], s=2, cmap='coolwarm', vmin=-half_width, vmax=half_width)
        ax.set_ylabel('x of broken bond [m]')
        ax.set_title(f'{label}: {len(kept)} bonds broken by {t_end:.2f} s', fontsize=10)
        ax.grid(alpha=0.3)
        twin = ax.twinx()
        f = forces[forces[:, 0] <= t_end]
        twin.plot(f[:, 0], f[:, header.index('Fx_N')], color='k', lw=0.7)
        twin.set_ylabel('Fx on the cone [N]')
        twins.append(twin)
        fig.colorbar(sc, ax=twin, pad=0.12, label='y [m]')
    # One force scale for every run, so that their loads compare by eye.
    low = min(t.get_ylim()[0] for t in twins)
    high = max(t.get_ylim()[1] for t in twins)
    for twin in twins:
        twin.set_ylim(low, high)
    axes[-1, 0].set_xlabel('t [s]')
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == '__main__':
    main(sys.argv[1:])
