#!/usr/bin/env python3
"""What the force sampling does to the load statistics: the runs' forces.csv(.gz) rows (each the
force at one step) taken every k-th row, as a code writing its force every so many steps gives
them, against the statistics of every step that the run computed itself (summary.json).

For each run and each sample interval (multiples of the series' own): the mean, standard
deviation and maximum of Fx and Fz over the run's analysis window, each with its batch-means
uncertainty (8 batches, as the run's own), the error of each against the run's every-step value,
and the periodogram's dominant frequency of Fx (load_period.py's band). Writes sampling.md (the
table), sampling.json and sampling.png (the errors against the interval, a panel per statistic).

    python3 cases/report/sampling_ladder.py OUT_DIR RUN_DIR[:LABEL] [RUN_DIR[:LABEL] ...] \
        [--multiples=1,2,4,10,20,40]
"""
import json
import os
import sys

import numpy as np

from force_series import complete_rows
from load_period import periodogram_peaks
from paired_window import BATCHES, statistics

COLUMNS = {"Fx": 1, "Fz": 3}
STATISTICS = ("mean", "std", "max")


def run_rows(folder, multiples):
    """The run's label-free results: its every-step statistics and, per multiple, the sampled ones."""
    summary = json.load(open(os.path.join(folder, "summary.json")))
    window = summary["analysis"]["window"]
    rows = complete_rows(folder)
    inside = (rows[:, 0] >= window["start_s"]) & (rows[:, 0] <= window["end_s"])
    rows = rows[inside]
    interval = float(np.median(np.diff(rows[:, 0])))
    every_step = {name: {s: summary["forces"][name][s]["value"] for s in STATISTICS} for name in COLUMNS}
    sampled = []
    for k in multiples:
        r = rows[::k]
        entry = {"interval_s": k * interval, "samples": int(r.shape[0])}
        for name, column in COLUMNS.items():
            estimates = statistics(r[:, column])  # with the run's own batch uncertainties
            for s in STATISTICS:
                value, error = (float(v) for v in estimates[s])
                reference = every_step[name][s]
                entry[f"{name}_{s}"] = {"value": value, "uncertainty": error,
                                        "error_percent": 100.0 * (value - reference) / reference}
        peaks, resolution = periodogram_peaks(r[:, 0], r[:, 1], window["drift_speed_m_per_s"], count=1)
        entry["Fx_frequency_Hz"] = {"value": peaks[0][0], "resolution": resolution}
        sampled.append(entry)
    return {"folder": folder, "drift_speed_m_per_s": window["drift_speed_m_per_s"],
            "window_s": [window["start_s"], window["end_s"]], "every_step": every_step,
            "steps": summary["forces"]["Fx"]["steps"], "series_interval_s": interval, "sampled": sampled}


def markdown(runs):
    lines = ["# The load statistics against the force sampling", "",
             "Each row samples the run's force series every k-th row (the force at one step); the",
             "reference is the run's own statistics over every step of its window (summary.json).",
             f"Errors in percent of the reference; the uncertainties from {BATCHES} batches as the run's own:",
             "the standard error of the batch values for the mean and std, the spread of the batch maxima for",
             "the maximum.", ""]
    for label, run in runs:
        lines += [f"## {label} ({run['drift_speed_m_per_s']} m/s, window {run['window_s'][0]:.3g} to "
                  f"{run['window_s'][1]:.3g} s, {run['steps']} steps)", "",
                  "| sample interval [ms] | samples | " + " | ".join(f"{n} {s} [N] (error)" for n in COLUMNS
                                                                for s in STATISTICS) + " | Fx frequency [Hz] |",
                  "|---" * (3 + len(COLUMNS) * len(STATISTICS)) + "|"]
        reference = " | ".join(f"{run['every_step'][n][s]:.3g}" for n in COLUMNS for s in STATISTICS)
        lines.append(f"| every step | {run['steps']} | {reference} | |")
        for e in run["sampled"]:
            cells = " | ".join(f"{e[f'{n}_{s}']['value']:.3g} ± {e[f'{n}_{s}']['uncertainty']:.2g} "
                               f"({e[f'{n}_{s}']['error_percent']:+.1f} %)" for n in COLUMNS for s in STATISTICS)
            f = e["Fx_frequency_Hz"]
            lines.append(f"| {1e3 * e['interval_s']:.3g} | {e['samples']} | {cells} | "
                         f"{f['value']:.3f} (res. {f['resolution']:.3f}) |")
        lines.append("")
    return "\n".join(lines)


def plot(runs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(STATISTICS), figsize=(13, 4.2), sharex=True)
    for ax, s in zip(axes, STATISTICS):
        own = []  # each series' own uncertainty at the finest sampling, in percent
        for label, run in runs:
            ms = [1e3 * e["interval_s"] for e in run["sampled"]]
            for name, style in zip(COLUMNS, ("-o", "--s")):
                ax.plot(ms, [e[f"{name}_{s}"]["error_percent"] for e in run["sampled"]], style, label=f"{name}, {label}")
                own.append(100.0 * run["sampled"][0][f"{name}_{s}"]["uncertainty"] / run["every_step"][name][s])
        band = float(np.median(own))
        ax.axhspan(-band, band, color="0.85", zorder=0, label="± the statistic's own uncertainty (median)")
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_xscale("log")
        ax.set_xlabel("sample interval [ms]")
        ax.set_title(f"{s} against every step's")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("error against every step's [%]")
    axes[-1].legend(fontsize=7)
    fig.suptitle("The load statistics sampled every k-th step, against every step's")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv):
    multiples = [1, 2, 4, 10, 20, 40]
    positional = []
    for a in argv[1:]:
        if a.startswith("--multiples="):
            multiples = [int(v) for v in a.split("=", 1)[1].split(",")]
        else:
            positional.append(a)
    if len(positional) < 2:
        sys.exit(__doc__)
    out, members = positional[0], positional[1:]
    os.makedirs(out, exist_ok=True)
    runs = []
    for m in members:
        folder, _, label = m.partition(":")
        runs.append((label or os.path.basename(folder.rstrip("/")), run_rows(folder, multiples)))
    with open(os.path.join(out, "sampling.json"), "w") as f:
        json.dump({label: run for label, run in runs}, f, indent=1)
    with open(os.path.join(out, "sampling.md"), "w") as f:
        f.write(markdown(runs))
    plot(runs, os.path.join(out, "sampling.png"))


if __name__ == "__main__":
    main(sys.argv)
