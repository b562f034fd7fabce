#!/usr/bin/env python3
"""Whether a run's load has settled: the mean, std and max of Fx and Fz and the mean particle
count over consecutive blocks of LENGTH seconds from T0, one Markdown row per block, for each run
given. A run whose rubble builds up at the cone (still water) keeps raising its load long after
the analysis window's settling time; the blocks show from when the load is stationary, so that its
statistics can be taken from there (paired_window.py RUN RUN T0 T1).

    python3 cases/report/block_means.py RUN [RUN ...] --from=T0 --length=LENGTH
"""
import argparse
import os

import numpy as np

from force_series import complete_rows


def blocks(t, t0, length):
    """[(start, end, mask)] of the whole blocks [start, start + length) from t0 within t's span."""
    starts = np.arange(t0, t[-1] - length + 1e-9, length)
    return [(s, s + length, (t >= s) & (t < s + length)) for s in starts]


def block_rows(folder, t0, length):
    """Markdown rows of one run's blocks: Fx mean, std, max; Fz mean, std, max; particles."""
    a = complete_rows(folder)
    t, fx, fz, particles = a[:, 0], a[:, 1], a[:, 3], a[:, -1]
    rows = []
    for start, end, m in blocks(t, t0, length):
        rows.append(f"| {os.path.basename(os.path.normpath(folder))} | {start:.2f} to {end:.2f} | "
                    f"{fx[m].mean():.2f} | {fx[m].std():.2f} | {fx[m].max():.1f} | "
                    f"{fz[m].mean():.2f} | {fz[m].std():.2f} | {fz[m].max():.1f} | {particles[m].mean():.0f} |")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--from", dest="t0", type=float, required=True, help="the first block's start [s]")
    parser.add_argument("--length", type=float, required=True, help="each block's length [s]")
    args = parser.parse_args()
    if args.length <= 0:
        parser.error(f"--length must be positive (got {args.length} s)")
    print("| run | block [s] | Fx mean [N] | Fx std [N] | Fx max [N] | Fz mean [N] | Fz std [N] | Fz max [N] | particles |")
    print("|---|---|---|---|---|---|---|---|---|")
    for run in args.runs:
        try:
            print("\n".join(block_rows(run, args.t0, args.length)))
        except FileNotFoundError as error:
            parser.error(f"{run} is not a run folder: {error}")


if __name__ == "__main__":
    main()
