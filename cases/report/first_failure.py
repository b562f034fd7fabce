#!/usr/bin/env python3
"""The first failure of each run, the part of a run that a ladder can compare bond for bond: the
first broken bond (its time, place and mode, from cracks.csv(.gz)), the highest Fx up to it
(forces.csv(.gz)), and the time and highest Fx by which N bonds had broken (the first bending
failure, its radial and circumferential cracks). Before the first failure the runs of a ladder
differ only by the setting; after it their breaking is chaotic and only their statistics compare.
One Markdown row per run.

    python3 cases/report/first_failure.py RUN[:NAME] [RUN[:NAME] ...] [--bonds=N]
"""
import argparse
import csv
import os

import numpy as np

from force_series import complete_rows, open_series


def cracks(folder):
    """[(t, x, y, z, mode)] of the run's broken bonds, in the order they broke."""
    with open_series(os.path.join(folder, "cracks.csv")) as f:
        return [(float(r["t_s"]), float(r["x_m"]), float(r["y_m"]), float(r["z_m"]), r["mode"])
                for r in csv.DictReader(f)]


def first_failure(folder, n_bonds):
    """(first crack, highest Fx up to it, time of the n-th crack, highest Fx up to that) of a run;
    the times of cracks a run does not reach are None."""
    broken = cracks(folder)
    if not broken:
        return None, None, None, None
    a = complete_rows(folder)
    t, fx = a[:, 0], a[:, 1]
    peak = lambda until: fx[t <= until].max() if np.any(t <= until) else float("nan")
    first = broken[0]
    nth = broken[n_bonds - 1][0] if len(broken) >= n_bonds else None
    return first, peak(first[0]), nth, (peak(nth) if nth is not None else None)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="RUN or RUN:NAME")
    parser.add_argument("--bonds", type=int, default=100, help="N: the first failure is done by N broken bonds")
    args = parser.parse_args()
    if args.bonds < 1:
        parser.error(f"--bonds must be at least 1 (got {args.bonds})")
    print(f"| run | first broken bond: t [s] | at x, y, z [m] | mode | highest Fx to it [N] "
          f"| {args.bonds} bonds broken by [s] | highest Fx to then [N] |")
    print("|---|---|---|---|---|---|---|")
    for run in args.runs:
        folder, _, name = run.partition(":")
        try:
            first, first_peak, nth, nth_peak = first_failure(folder, args.bonds)
        except FileNotFoundError as error:
            parser.error(f"{folder} is not a run folder: {error}")
        name = name or os.path.basename(os.path.normpath(folder))
        if first is None:
            print(f"| {name} | none | | | | | |")
            continue
        reached = (f"{nth:.4f} | {nth_peak:.2f}" if nth is not None else "not reached | ")
        print(f"| {name} | {first[0]:.4f} | {first[1]:.3f}, {first[2]:.3f}, {first[3]:.4f} | {first[4]} "
              f"| {first_peak:.2f} | {reached} |")


if __name__ == "__main__":
    main()
