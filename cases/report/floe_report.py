"""The report of finished floe runs: `floe report DIR [DIR ...] [-o DIR]` runs this script.

For each run folder DIR it writes DIR/report.md and its figures beside summary.json, in the form
of the study's results (cases.md section 2, physics.md section 8):
  forces.png    Fx, Fy, Fz against time, the analysis window and the breaking events (Figs. 9, 10)
  spectrum.png  the Welch spectra of the loads and the dominant frequency of Fx (Fig. 11)
  profiles.png  the depth and polar profiles of the mean and maximum force (Figs. 13, 14)
  cracks.png    the cracks by mode over time and in plan view (cracks.csv), or else the broken
                bonds over time (forces.csv)
  response.png  a flexible structure's displacement, velocity and acceleration at the waterline
                and its displacement at the top against time (response.csv)
  response_spectrum.png  their spectra beside the load's, with the natural frequencies
report.md holds the run's facts, the statistics in the study's Table-4 form beside the study's
values when the drift speed is one of the study's, the window, the frequencies, the ratios of
horizontal to vertical force, a flexible structure's response and lock-in indicator, and the
time split (its one number computed here: the waterline's acceleration in response.png, the
derivative of the velocity series). Every number in it is read from the run's
summary.json (the run's own analysis wrote it) or its scene.prm; the figures draw its CSV files.

Given several folders it also writes, in the -o folder (default report/), across_runs.md with
statistics_vs_speed.png (Fig. 15) and frequency_vs_speed.png, and across_runs.json. The numbers
computed here are the highest peak of each run's Fx periodogram over its analysis window, its
chance under red noise, and the load cycles it gives in the window (load_period.py, from
forces.csv), the slope k of the ice-load frequency against the drift speed, f = k v, fitted through
the origin by weighted least squares (the periodogram's over the runs whose peak is significant),
and, where flexible runs have a rigid run at the
same drift speed beside them, the load's dynamic amplification (the flexible run's Fx statistics
over the rigid one's); lock_in.png then shows the lock-in indicator over the drift speed and load_spectra.png each
flexible run's load spectrum beside its rigid twin's.

Needs numpy and matplotlib: run it with Debian's /usr/bin/python3.
"""

import argparse
import csv
import functools
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)
import numpy as np  # noqa: E402

from force_series import open_series, series_path  # noqa: E402
from load_period import SIGNIFICANCE_LEVEL, is_significant, load_cycle  # noqa: E402

COMPONENTS = ("Fx", "Fy", "Fz")
STATISTICS = ("max", "min", "mean", "std")

# The study's statistics per drift speed [m/s], in N (cases.md section 2).
STUDY_STATISTICS = {
    0.08: {"Fx": (41.24, -0.36, 8.17, 6.14), "Fy": (21.31, -20.90, -1.20, 4.92), "Fz": (30.53, -3.08, 7.52, 5.26)},
    0.20: {"Fx": (57.62, -0.64, 13.58, 8.08), "Fy": (24.89, -25.00, -0.10, 5.19), "Fz": (39.21, -1.42, 10.90, 6.20)},
}
SPEED_TOLERANCE = 1e-6  # a run's drift speed "is" a study speed within this [m/s]
MODEL_TESTS_HZ_PER_M_S = 9.56  # dominant ice-load frequency over drift speed, model tests
STUDY_DEM_HZ_PER_M_S = 7.15  # the same, the study's DEM
STUDY_HORIZONTAL_TO_VERTICAL = 1.73
FIGURE_DPI = 130


# ---------------------------------------------------------------------------------------------
# Numbers as text


def number(x, digits=4):
    """x with digits significant digits (integers in full); an en dash when missing."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    if isinstance(x, int):
        return f"{x:,}"
    text = f"{x:.{digits}g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        return f"{mantissa} × 10<sup>{int(exponent)}</sup>"
    return text


def estimate(e):
    """A summary.json estimate {value, uncertainty} as "value ± uncertainty"; every such number of
    the reports goes through here."""
    if not isinstance(e, dict) or e.get("value") is None:
        return "–"
    return f"{number(e['value'])} ± {number(e.get('uncertainty'), 2)}"


def get(tree, *keys):
    """tree[k0][k1]...; None where a key (or the tree) is missing or null."""
    for k in keys:
        if not isinstance(tree, dict) or tree.get(k) is None:
            return None
        tree = tree[k]
    return tree


def table(header, rows):
    """A Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# Reading a run folder


def read_parameters(path):
    """The `set` entries of a deal.II parameter file as {"Section/name": text}; {} when absent."""
    if not os.path.isfile(path):
        return {}
    entries, sections = {}, []
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line.startswith("subsection "):
                sections.append(line[len("subsection ") :].strip())
            elif line == "end" and sections:
                sections.pop()
            elif line.startswith("set ") and "=" in line:
                name, value = line[len("set ") :].split("=", 1)
                entries["/".join(sections + [name.strip()])] = value.strip()
    return entries


def read_csv(path):
    """The columns of a CSV file with a header row as {name: array} (floats, or text where a column
    is not numeric), from path or else its gzipped copy path.gz; None when both are absent."""
    if series_path(path) is None:
        return None
    with open_series(path) as f:
        rows = list(csv.reader(f))
    if not rows:
        return None
    header, body = rows[0], [r for r in rows[1:] if r]
    columns = {}
    for k, name in enumerate(header):
        values = [r[k] for r in body]
        try:
            columns[name] = np.array(values, dtype=float)
        except ValueError:
            columns[name] = np.array(values)
    return columns


class Run:
    """One finished run's folder: its summary.json, its scene.prm and its CSV files."""

    def __init__(self, folder):
        self.folder = folder
        with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
            self.summary = json.load(f)
        self.parameters = read_parameters(os.path.join(folder, self.summary.get("parameters_file", "scene.prm")))
        self.drift_speed = self.float_parameter("Ice/drift speed")
        self.tables = {}

    def float_parameter(self, key):
        """The parameter key of scene.prm as a number; None when absent or not a number."""
        try:
            return float(self.parameters[key])
        except (KeyError, ValueError):
            return None

    def csv(self, name):
        """The columns of the run's CSV file name (read once); None when absent."""
        if name not in self.tables:
            self.tables[name] = read_csv(self.path(name))
        return self.tables[name]

    def path(self, name):
        return os.path.join(self.folder, name)

    @property
    def name(self):
        return os.path.basename(os.path.normpath(self.folder))

    @property
    def window(self):
        return get(self.summary, "analysis", "window") or {}

    @property
    def study_speed(self):
        """The study's drift speed that this run's matches, or None."""
        if self.drift_speed is None:
            return None
        return next((v for v in STUDY_STATISTICS if abs(v - self.drift_speed) < SPEED_TOLERANCE), None)

    def dominant_frequency(self):
        """The dominant frequency of Fx with half the spectral resolution as its uncertainty, as an
        estimate; None without a spectrum."""
        f = get(self.summary, "analysis", "spectra", "Fx", "dominant_frequency_Hz")
        resolution = get(self.summary, "analysis", "spectra", "resolution_Hz")
        if f is None or resolution is None:
            return None
        return {"value": f, "uncertainty": resolution / 2}

    def events_frequency(self):
        return get(self.summary, "analysis", "breaking_events", "frequency_Hz")

    def periodogram_frequency(self):
        """The highest peak of Fx's periodogram over the analysis window, from forces.csv
        (load_period.py), with half its resolution (1 / the window) as its uncertainty, as an
        estimate, and its chance under red noise over the band (p_global); None without a window,
        a drift speed, forces or 16 rows of them in the window."""
        return self._periodogram_frequency

    def significant_periodogram_frequency(self):
        """periodogram_frequency() where its peak stands out of red noise (load_period.py), else None."""
        p = self.periodogram_frequency()
        return p if p and is_significant(p["p_global"]) else None

    @functools.cached_property
    def _periodogram_frequency(self):
        start, speed, forces = self.window.get("start_s"), self.window.get("drift_speed_m_per_s"), self.csv("forces.csv")
        if start is None or not speed or forces is None:
            return None
        try:
            p = load_cycle(forces["t_s"], forces["Fx_N"], start, speed)
        except ValueError:  # a window too short for a periodogram
            return None
        return {"value": p["frequency_Hz"], "uncertainty": p["resolution_Hz"] / 2,
                "p_global": p["significance"]["p_global"]}

    def load_cycles(self):
        """The load cycles in the analysis window: its length times the periodogram's frequency."""
        f, w = self.periodogram_frequency(), self.window
        return f["value"] * (w["end_s"] - w["start_s"]) if f and "end_s" in w else None


def speed_text(v):
    return "unknown" if v is None else f"{number(v)} m/s"


# ---------------------------------------------------------------------------------------------
# The figures of one run: each plot_*(run, path) draws one PNG at path and returns its caption for
# report.md, or None where the run lacks the data it draws.


def save(fig, path):
    fig.savefig(path, dpi=FIGURE_DPI)
    plt.close(fig)


def plot_forces(run, path):
    """forces.png: Fx, Fy, Fz against time, the analysis window shaded, the breaking events on Fx."""
    forces = run.csv("forces.csv")
    if forces is None or forces["t_s"].size == 0:
        return None
    events = run.csv("breaking_events.csv")
    start, end = run.window.get("start_s"), run.window.get("end_s")
    contact = run.window.get("first_contact_s")
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(9, 7.5))
    for ax, component in zip(axes, COMPONENTS):
        ax.plot(forces["t_s"], forces[component + "_N"], lw=0.6, color="tab:blue", label=component)
        if start is not None and end is not None and start < end:
            ax.axvspan(start, end, color="tab:green", alpha=0.12, label="analysis window")
        if contact is not None:
            ax.axvline(contact, color="0.4", ls=":", lw=1, label="first contact")
        ax.axhline(0, color="0.7", lw=0.5)
        ax.set_ylabel(f"{component} [N]")
        ax.grid(alpha=0.3)
    if events is not None and events["t_s"].size:
        axes[0].plot(events["t_s"], events["Fx_N"], "v", color="tab:red", ms=4,
                     label=f"breaking events ({events['t_s'].size})")
    axes[0].legend(loc="lower left", bbox_to_anchor=(0, 1.01), fontsize=8, ncol=4, frameon=False)
    axes[-1].set_xlabel("time t [s]")
    fig.suptitle(f"Force on the structure, {run.summary.get('scene', run.name)} (drift {speed_text(run.drift_speed)})")
    fig.tight_layout()
    save(fig, path)
    return ("Fx, Fy, Fz on the structure against time (+x the drift, +z up); shaded: the analysis "
            "window; triangles: the breaking events found in Fx.")


def spectrum_band(f_max, dominant, resolution):
    """The upper frequency shown: ten times the dominant frequency (at least ten resolutions), or
    20 Hz without one, and at most the spectrum's end [Hz]."""
    upper = max(10 * dominant, 10 * resolution) if dominant > 0 else 20.0
    return min(f_max, upper)


def plot_spectrum(run, path):
    """spectrum.png: the Welch PSD of Fx, Fy, Fz (log), the dominant frequency of Fx with its
    resolution, and the frequencies of the model tests' and the study's ratios at this speed."""
    spectrum = run.csv("spectrum.csv")
    spectra = get(run.summary, "analysis", "spectra") or {}
    if spectrum is None or "resolution_Hz" not in spectra or spectrum["f_Hz"].size == 0:
        return None
    f = spectrum["f_Hz"]
    dominant, resolution = get(spectra, "Fx", "dominant_frequency_Hz") or 0.0, spectra["resolution_Hz"]
    upper = spectrum_band(f[-1], dominant, resolution)
    shown = (f > 0) & (f <= upper)
    fig, ax = plt.subplots(figsize=(8, 4.8))
    visible = []
    for component, colour in zip(COMPONENTS, ("tab:blue", "tab:orange", "tab:green")):
        psd = spectrum[component + "_N2_per_Hz"]
        ax.semilogy(f[f > 0], psd[f > 0], color=colour, lw=1, label=component)
        visible.append(psd[shown & (psd > 0)])
    if dominant > 0:
        ax.axvspan(dominant - resolution / 2, dominant + resolution / 2, color="tab:red", alpha=0.15)
        ax.axvline(dominant, color="tab:red", lw=1,
                   label=f"dominant Fx: {number(dominant, 3)} Hz (resolution {number(resolution, 2)} Hz)")
    if run.drift_speed:
        for ratio, style, who in ((MODEL_TESTS_HZ_PER_M_S, "--", "model tests"), (STUDY_DEM_HZ_PER_M_S, ":", "study")):
            ax.axvline(ratio * run.drift_speed, color="0.3", ls=style, lw=1,
                       label=f"{who}: {ratio} Hz per m/s × v = {number(ratio * run.drift_speed, 3)} Hz")
    visible = np.concatenate(visible)
    if visible.size:
        ax.set_ylim(visible.min() / 2, visible.max() * 2)
    ax.set_xlim(0, upper)
    ax.set_xlabel("frequency f [Hz]")
    ax.set_ylabel("power spectral density [N²/Hz]")
    ax.set_title(f"Welch spectra of the loads over the window ({spectra.get('segments', '?')} segments)")
    ax.grid(alpha=0.3)
    ax.grid(alpha=0.1, which="minor")
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save(fig, path)
    return ("Welch power spectral density of Fx, Fy, Fz over the analysis window; red: the dominant "
            "frequency of Fx with its resolution; grey: the model tests' and the study's frequency at this speed.")


def loaded_depths(depth, neck):
    """The z range [m] of the depth bins that ever carried a force, and the neck, with a bin's margin."""
    z = depth["z_m"]
    loaded = z[depth["F_max_N"] > 0]
    margin = abs(z[1] - z[0]) if z.size > 1 else 0.01
    lower = min(loaded.min() if loaded.size else z.min(), -neck if neck is not None else z.max())
    upper = max(loaded.max() if loaded.size else z.max(), 0.0)
    return lower - 2 * margin, upper + 2 * margin


def plot_profiles(run, path):
    """profiles.png: the mean and maximum force against depth and against the polar angle."""
    depth, polar = run.csv("profile_depth.csv"), run.csv("profile_polar.csv")
    if depth is None or polar is None:
        return None
    bin_height = run.float_parameter("Analysis/depth bin height")
    sector = run.float_parameter("Analysis/sector width")
    neck = run.float_parameter("Structure/neck depth") if run.parameters.get("Structure/surface") == "cone" else None
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 5), gridspec_kw={"width_ratios": [1, 1.4]})
    left.plot(depth["F_mean_N"], depth["z_m"], "-o", ms=2.5, label="mean over time")
    left.plot(depth["F_max_N"], depth["z_m"], "-o", ms=2.5, label="maximum over time")
    left.axhline(0, color="tab:cyan", lw=1.2, label="waterline, z = 0")
    if neck is not None:
        left.axhline(-neck, color="0.3", ls="--", lw=1, label=f"neck, z = {number(-neck, 3)} m")
    per_bin = f" on a {number(bin_height * 1000, 3)} mm bin" if bin_height else " in a depth bin"
    left.set_ylim(*loaded_depths(depth, neck))
    left.set_xlabel(f"|force|{per_bin} [N]")
    left.set_ylabel("z [m] (up)")
    left.set_title("Depth profile")
    left.legend(fontsize=8, loc="lower right")
    left.grid(alpha=0.3)
    right.plot(polar["angle_deg"], polar["F_mean_N"], "-o", ms=2.5, label="mean over time")
    right.plot(polar["angle_deg"], polar["F_max_N"], "-o", ms=2.5, label="maximum over time")
    right.set_xticks(np.arange(-180, 181, 45))
    right.set_xlim(-180, 180)
    per_sector = f" on a {number(sector, 3)}° sector" if sector else " in a sector"
    right.set_xlabel("polar angle [°] (0: upstream, facing the ice; +90: +y)")
    right.set_ylabel(f"|force|{per_sector} [N]")
    right.set_title("Polar profile (over the depth)")
    right.legend(fontsize=8, loc="upper right")
    right.grid(alpha=0.3)
    steps = get(run.summary, "analysis", "profiles", "steps")
    fig.suptitle(f"Force profiles over the analysis window ({number(steps)} steps)")
    fig.tight_layout()
    save(fig, path)
    return ("Left: the force on each depth bin round the circumference, its time mean and its "
            "maximum, against depth; right: the same integrated over the depth, against the polar angle.")


def plot_crack_plan(ax, run, cracks):
    """The cracks' positions (x, y) coloured by time, with the cone's waterline circle."""
    points = ax.scatter(cracks["x_m"], cracks["y_m"], c=cracks["t_s"], s=5, cmap="viridis")
    ax.figure.colorbar(points, ax=ax, label="time of the crack [s]")
    diameter = run.float_parameter("Structure/waterline diameter")
    if run.parameters.get("Structure/surface") == "cone" and diameter:
        ax.add_patch(plt.Circle((0, 0), diameter / 2, fill=False, color="tab:red", label="cone at the waterline"))
        ax.legend(fontsize=8, loc="upper right")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m] (drift →)")
    ax.set_ylabel("y [m]")
    ax.set_title("Cracks in plan view")
    ax.grid(alpha=0.3)


def plot_cracks(run, path):
    """cracks.png: the cumulative crack count by mode and a plan view of the cracks (cracks.csv),
    or else the broken bonds against time (forces.csv)."""
    cracks = run.csv("cracks.csv")
    if cracks is None:
        forces = run.csv("forces.csv")
        if forces is None or forces["t_s"].size == 0:
            return None
        fig, ax = plt.subplots(figsize=(8, 4))
        ax.plot(forces["t_s"], forces["broken_bonds"], color="tab:purple")
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("broken bonds (cumulative)")
        ax.set_title("Broken bonds (no cracks.csv in this run)")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        save(fig, path)
        return ("Broken bonds against time (the run wrote no cracks.csv).")
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 5))
    order = np.argsort(cracks["t_s"])
    t, modes = cracks["t_s"][order], cracks["mode"][order]
    left.step(t, np.arange(1, t.size + 1), where="post", color="k", label="all")
    for mode in sorted(set(modes.tolist())):
        times = t[modes == mode]
        left.step(times, np.arange(1, times.size + 1), where="post", label=mode)
    left.set_xlabel("time t [s]")
    left.set_ylabel("cracks (cumulative)")
    left.set_title("Cracks by mode")
    left.legend(fontsize=8, loc="upper left")
    left.grid(alpha=0.3)
    plot_crack_plan(right, run, cracks)
    fig.tight_layout()
    save(fig, path)
    return ("Left: the cumulative number of cracks (broken bonds) by failure mode; right: where they "
            "broke, in plan view, coloured by time.")


def response_window(ax, run):
    """Shades the run's analysis window on ax."""
    start, end = run.window.get("start_s"), run.window.get("end_s")
    if start is not None and end is not None and start < end:
        ax.axvspan(start, end, color="tab:green", alpha=0.12, label="analysis window")


def plot_response(run, path):
    """response.png: the waterline's displacement, velocity and acceleration in the drift direction
    and the top's displacement against time; the drift speed beside the velocity."""
    response = run.csv("response.csv")
    if response is None or response["t_s"].size < 3:
        return None
    t = response["t_s"]
    acceleration = np.gradient(response["waterline_vx_m_s"], t)
    panels = ((1e3 * response["waterline_ux_m"], "waterline u_x [mm]"), (1e3 * response["top_ux_m"], "top u_x [mm]"),
              (response["waterline_vx_m_s"], "waterline v_x [m/s]"), (acceleration, "waterline a_x [m/s²]"))
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(9, 8.5))
    for ax, (values, label) in zip(axes, panels):
        ax.plot(t, values, lw=0.6, color="tab:blue")
        response_window(ax, run)
        ax.axhline(0, color="0.7", lw=0.5)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    peak = np.abs(response["waterline_vx_m_s"]).max()
    if run.drift_speed and peak >= 0.1 * run.drift_speed:
        for sign in (1, -1):
            axes[2].axhline(sign * run.drift_speed, color="tab:red", ls="--", lw=1,
                            label="± the drift speed" if sign > 0 else None)
        axes[2].legend(fontsize=8, loc="lower left")
    elif run.drift_speed:
        axes[2].set_title(f"peak |v_x| {number(peak, 2)} m/s: {number(peak / run.drift_speed, 2)} of the drift speed",
                          fontsize=9)
    axes[-1].set_xlabel("time t [s]")
    fig.suptitle(f"Response of the structure in the drift direction (+x), {run.summary.get('scene', run.name)}")
    fig.tight_layout()
    save(fig, path)
    return ("The drift-direction displacement at the ice side of the waterline and of the top, the waterline's "
            "velocity (dashed: ± the drift speed, where the peak reaches a tenth of it) and its acceleration (the derivative of the velocity series), "
            "against time; shaded: the analysis window.")


def normalised(psd, shown):
    """psd over its peak within the shown frequencies (unchanged where it has none)."""
    peak = psd[shown].max() if np.any(shown) else 0.0
    return psd / peak if peak > 0 else psd


def plot_response_spectrum(run, path):
    """response_spectrum.png: the spectra of the response and of Fx, each scaled to its peak, with
    the structure's natural frequencies and the load's dominant frequency."""
    response, load = run.csv("response_spectrum.csv"), run.csv("spectrum.csv")
    lock_in = get(run.summary, "analysis", "response", "lock_in")
    lock_in = lock_in if get(lock_in, "natural_frequency_Hz") is not None else None
    if response is None or response["f_Hz"].size < 3:
        return None
    f = response["f_Hz"]
    natural = get(run.summary, "structure", "natural_frequencies_hz") or []
    upper = min(f[-1], max(3 * (natural[0] if natural else 0), 10 * (lock_in or {}).get("load_frequency_Hz", 0), 20.0))
    shown = (f > 0) & (f <= upper)
    fig, ax = plt.subplots(figsize=(8.5, 5))
    curves = (("waterline_ux_m2_per_Hz", "waterline u_x"), ("waterline_vx_m2_s2_per_Hz", "waterline v_x"),
              ("waterline_ax_m2_s4_per_Hz", "waterline a_x"), ("top_ux_m2_per_Hz", "top u_x"))
    for column, label in curves:
        ax.semilogy(f[shown], normalised(response[column], shown)[shown], lw=1, label=label)
    if load is not None and load["f_Hz"].size == f.size:
        ax.semilogy(f[shown], normalised(load["Fx_N2_per_Hz"], shown)[shown], "k", lw=1.4, label="load Fx")
    for k, fn in enumerate(x for x in natural if x <= upper):
        ax.axvline(fn, color="tab:red", ls="--", lw=1, label="natural frequencies in water" if k == 0 else None)
    if lock_in:
        f1, w = lock_in["natural_frequency_Hz"], lock_in["band_half_width_Hz"]
        ax.axvspan(f1 - w, f1 + w, color="tab:red", alpha=0.1, label=f"f1 ± {number(w, 2)} Hz (lock-in band)")
    ax.set_xlim(0, upper)
    ax.set_ylim(1e-4, 2)
    ax.set_xlabel("frequency f [Hz]")
    ax.set_ylabel("power spectral density / its peak [-]")
    resolution = get(run.summary, "analysis", "response", "spectra", "resolution_Hz")
    ax.set_title(f"Spectra of the response and of the load over the window (resolution {number(resolution, 2)} Hz)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save(fig, path)
    return ("Welch spectra of the drift-direction response at the waterline and the top and of the load Fx, each "
            "scaled to its peak; red: the structure's natural frequencies in water and the band round the first "
            "that counts as lock-in.")


FIGURES = (("forces.png", plot_forces), ("spectrum.png", plot_spectrum), ("profiles.png", plot_profiles),
           ("cracks.png", plot_cracks), ("response.png", plot_response),
           ("response_spectrum.png", plot_response_spectrum))


def draw_figures(run):
    """Draws the run's figures, removing a stale one that cannot be drawn now; [(file, caption)]."""
    drawn = []
    for file, plot in FIGURES:
        caption = plot(run, run.path(file))
        if caption:
            drawn.append((file, caption))
        elif os.path.isfile(run.path(file)):
            os.remove(run.path(file))
    return drawn


# ---------------------------------------------------------------------------------------------
# The report of one run


def facts_section(run):
    s = run.summary
    threads = s.get("threads", run.parameters.get("Run/threads"))
    if threads in ("0", 0):
        threads = "0 (all cores)"
    dt = s.get("dt", s.get("time_step_s"))
    rows = [
        ("scene", s.get("scene", "–")),
        ("version", s.get("version", "–")),
        ("structure", get(s, "structure", "mode") or "–"),
        ("drift speed", f"{number(run.drift_speed)} m/s (scene.prm)" if run.drift_speed is not None
         else "unknown: scene.prm gives none"),
        ("particles", number(s.get("particles"))),
        ("bonds", f"{number(s.get('bonds_initial'))} initially, {number(s.get('bonds_broken'))} broken"),
        ("steps", number(s.get("steps")) + (f" of {number(dt)} s" if dt is not None else "")),
        ("simulated time", f"{number(s.get('simulated_time'))} s"),
        ("wall time", f"{number(s.get('wall_seconds'))} s"),
        ("throughput", f"{number(s.get('particle_steps_per_second'), 3)} particle-steps/s"),
        ("threads", threads if threads is not None else "–"),
        ("particles cleared (downstream, below the shaft)",
         f"{number(get(s, 'particles_cleared', 'downstream'))}, {number(get(s, 'particles_cleared', 'below'))}"),
        ("particles lost (through the sides, the upstream end or the top)", number(s.get("lost_particles"))),
    ]
    text = "## The run\n\n" + table(("", ""), rows)
    if s.get("sign_convention"):
        text += f"\n\nSign convention: {s['sign_convention']}."
    return text


def statistics_section(run):
    forces = run.summary.get("forces")
    head = "## Load statistics (the study's Table 4)\n\n"
    if not forces:
        note = get(run.summary, "analysis", "note") or "the run ended before its analysis window opened"
        return head + f"No statistics: {note} (window start {number(run.window.get('start_s'))} s, run end " \
                      f"{number(run.window.get('end_s'))} s)."
    study = STUDY_STATISTICS.get(run.study_speed)
    rows = []
    for c in COMPONENTS:
        rows.append([c, "this run"] + [estimate(get(forces, c, k)) for k in STATISTICS])
        if study:
            rows.append([c, f"study, {number(run.study_speed)} m/s"] + [f"{x:.2f}" for x in study[c]])
    batches = get(forces, "Fx", "batches")
    text = head + table(("", "", "max [N]", "min [N]", "mean [N]", "std [N]"), rows)
    text += (f"\n\nOver the analysis window ({number(get(forces, 'Fx', 'steps'))} steps); the uncertainties are "
             f"from {number(batches)} batch means.")
    if not study:
        text += (f" The drift speed ({speed_text(run.drift_speed)}) is none of the study's published speeds "
                 f"({', '.join(str(v) for v in STUDY_STATISTICS)} m/s): no study values to compare.")
    return text


def window_section(run):
    w = run.window
    rows = [("first contact", w.get("first_contact_s")), ("settling", w.get("settling_s")),
            ("start", w.get("start_s")), ("end", w.get("end_s")), ("bin interval", w.get("bin_interval_s"))]
    text = "## Analysis window\n\n" + table(("", "time [s]"), [(k, number(v)) for k, v in rows])
    text += f"\n\n{number(w.get('bins'))} bins."
    note = get(run.summary, "analysis", "note")
    return text + (f" {note[0].upper()}{note[1:]}." if note else "")


def per_speed(e, v):
    """An estimate of a frequency divided by the drift speed, as text (the speed is exact)."""
    if e is None or not v:
        return "–"
    return estimate({"value": e["value"] / v, "uncertainty": e["uncertainty"] / v})


def frequency_section(run):
    analysis = run.summary.get("analysis") or {}
    spectra, events = analysis.get("spectra"), analysis.get("breaking_events")
    if spectra is None and events is None:
        return "## Ice-load frequency\n\nNo spectrum and no breaking events: the analysis window never opened."
    rows = []
    dominant = run.dominant_frequency()
    if dominant:
        rows.append(("dominant frequency of Fx (Welch)",
                     f"{number(dominant['value'])} (resolution {number(spectra['resolution_Hz'], 3)})",
                     per_speed(dominant, run.drift_speed)))
    periodogram = run.periodogram_frequency()
    if periodogram:
        rows.append(("highest peak of Fx's periodogram over the window (± resolution/2; its chance under red "
                     f"noise {chance_text(periodogram)})", estimate(periodogram), per_speed(periodogram, run.drift_speed)))
    events_f = run.events_frequency()
    if events_f:
        rows.append((f"breaking events in Fx ({number(events['count'])})", estimate(events_f),
                     per_speed(events_f, run.drift_speed)))
    rows.append(("model tests", "", number(MODEL_TESTS_HZ_PER_M_S)))
    rows.append(("study's DEM", "", number(STUDY_DEM_HZ_PER_M_S)))
    text = "## Ice-load frequency\n\n" + table(("", "f [Hz]", "f / v [Hz per m/s]"), rows)
    notes = []
    if not dominant:
        notes.append(f"No spectrum: {get(spectra, 'note') or 'none was written'}.")
    else:
        notes.append("f / v of the dominant frequency takes half the resolution as its uncertainty.")
    if events and not events_f:
        notes.append(f"Breaking events: {number(events.get('count'))} found, too few for a frequency.")
    if events_f:
        notes.append(f"An event is a peak of Fx standing out by {number(events.get('prominence_N'))} N; the "
                     f"mean period between events is {estimate(events.get('mean_period_s'))} s.")
    return text + "\n\n" + " ".join(notes)


def ratio_section(run):
    hv = get(run.summary, "analysis", "horizontal_to_vertical")
    head = "## Horizontal-to-vertical force ratio\n\n"
    if not hv:
        return head + "Not computed: the analysis window never opened."
    ours = (("the ratio of the means", "of the means, Fx / Fz", hv.get("of_means")),
            ("the ratio of the maxima", "of the maxima, Fx / Fz", hv.get("of_maxima")),
            ("the slope", "slope of Fx against Fz (through 0, over the bins)", hv.get("slope")),
            ("the mean ratio at the breaking events", "Fx / Fz at the breaking events (mean)",
             hv.get("at_breaking_events")))
    rows = [(label, estimate(v) if isinstance(v, dict) else number(v)) for _, label, v in ours]
    rows += [("study", number(STUDY_HORIZONTAL_TO_VERTICAL)),
             ("ISO 19906, mu = 0.1", number(hv.get("iso_19906_mu_0.1"))),
             (f"ISO 19906, the scene's mu = {number(hv.get('scene_mu'))}", number(hv.get("iso_19906_scene_mu")))]
    text = head + table(("", "ratio [-]"), rows)
    values = [(name, v["value"] if isinstance(v, dict) else v) for name, _, v in ours]
    values = [(name, v) for name, v in values if v is not None]
    if values:
        name, value = min(values, key=lambda nv: abs(nv[1] - STUDY_HORIZONTAL_TO_VERTICAL))
        text += f"\n\nClosest to the study's {STUDY_HORIZONTAL_TO_VERTICAL}: {name}, {number(value)}."
    return text


def hcp_thickness(diameter, layers):
    """The thickness h [m] of an HCP sheet of layers layers of spheres of diameter [m]."""
    return diameter * (1 + (layers - 1) * math.sqrt(2.0 / 3.0))


def ice_thickness(run):
    """The sheet's thickness h [m] from scene.prm; None without its particle diameter and layers."""
    d, layers = run.float_parameter("Ice/particle diameter"), run.float_parameter("Ice/layers")
    return hcp_thickness(d, layers) if d and layers else None


def depth_bands_section(run):
    """Where the mean load acts: profile_depth.csv's mean Fx and Fz summed over three bands of the
    cone, the sheet's edge at the waterline (z > -h), the submerged face (to the neck) and the
    shaft below it; empty without a cone's profile."""
    depth, h = run.csv("profile_depth.csv"), ice_thickness(run)
    neck, angle = run.float_parameter("Structure/neck depth"), run.float_parameter("Structure/cone angle")
    if depth is None or not h or neck is None or angle is None or run.parameters.get("Structure/surface") != "cone":
        return ""
    z, fx, fz = depth["z_m"], depth["Fx_mean_N"], depth["Fz_mean_N"]
    bands = ((f"the sheet's edge: z > -h = {number(-h, 3)} m", z > -h),
             (f"the submerged face, to the neck at z = {number(-neck, 3)} m", (z <= -h) & (z > -neck)),
             ("the shaft, below the neck", z <= -neck))
    total = fx.sum()
    rows = [(label, number(fx[k].sum(), 3), number(fz[k].sum(), 3),
             number(fx[k].sum() / fz[k].sum(), 3) if fz[k].sum() > 0 else "–",
             f"{100 * fx[k].sum() / total:.0f} %" if total else "–") for label, k in bands]
    rows.append(("**all**", number(total, 3), number(fz.sum(), 3), number(total / fz.sum(), 3) if fz.sum() > 0 else "–",
                 "100 %"))
    friction_free = math.tan(math.radians(angle))
    return ("## Where the mean load acts\n\n" + table(("band (depth bins of profile_depth.csv)", "Fx mean [N]",
                                                       "Fz mean [N]", "Fx / Fz", "share of Fx"), rows) +
            f"\n\nOn the {number(angle)}-degree face a contact without friction gives Fx / Fz = tan {number(angle)} deg = "
            f"{number(friction_free, 3)}; sliding down the face with the scene's friction raises it (ISO 19906's "
            "xi, above). The bands' sums are the one computation of this section.")


def time_split_section(run):
    split = run.summary.get("time_split_s") or {}
    rows = [(phase, number(seconds)) for phase, seconds in split.items()]
    rows.append(("**wall, in all**", number(run.summary.get("wall_seconds"))))
    return "## Time split\n\n" + table(("phase", "wall time [s]"), rows)


def figures_section(figures):
    if not figures:
        return "## Figures\n\nNo figures: the run folder holds none of the CSV files they draw."
    return "## Figures\n\n" + "\n\n".join(f"![{file}]({file})\n\n*{caption}*" for file, caption in figures)


def response_section(run):
    """A flexible structure's frequencies, response statistics, amplification and lock-in; None for
    a rigid one."""
    structure = run.summary.get("structure") or {}
    if structure.get("mode") not in ("elastic", "modal"):
        return None
    head = "## Structural response and lock-in\n\n"
    water, air = structure.get("natural_frequencies_hz") or [], structure.get("natural_frequencies_in_air_hz") or []
    zeta = structure.get("damping_ratios") or []
    rows = [(f"mode {k + 1}", number(fw), number(air[k]) if k < len(air) else "–",
             number(zeta[k], 3) if k < len(zeta) else "–") for k, fw in enumerate(water[:6])]
    text = head + table(("", "f in water [Hz]", "f in air [Hz]", "damping ratio [-]"), rows)
    response = get(run.summary, "analysis", "response")
    if not response or response.get("note"):
        return text + f"\n\nNo response analysis: {get(response, 'note') or 'the run wrote none'}."
    quantities = (("waterline_ux_m", "waterline u_x [mm]", 1e3), ("waterline_vx_m_s", "waterline v_x [mm/s]", 1e3),
                  ("top_ux_m", "top u_x [mm]", 1e3))

    def scaled(e, factor):
        return {"value": e["value"] * factor, "uncertainty": e["uncertainty"] * factor} if e else None

    rows = [[label] + [estimate(scaled(get(response, key, k), factor)) for k in ("mean", "std", "max", "min")]
            + [number(get(response, "spectra", key, "dominant_frequency_Hz"))] for key, label, factor in quantities]
    text += "\n\nThe drift-direction (x) response at the ice side of the waterline and of the top, over the analysis "
    text += "window (the uncertainties from batch means):\n\n"
    text += table(("", "mean", "std", "max", "min", "dominant f [Hz]"), rows)
    amplification = response.get("dynamic_amplification") or {}
    if amplification.get("response") is not None:
        text += (f"\n\nDynamic amplification of the response: {number(amplification['response'], 3)} "
                 f"({amplification['definition']}; k = {number(amplification['quasi_static_stiffness_N_per_m'], 3)} N/m).")
    elif amplification.get("note"):
        text += f"\n\nDynamic amplification: {amplification['note']}."
    lock_in = response.get("lock_in") or {}
    if lock_in.get("note"):
        text += f"\n\nNo lock-in indicator: {lock_in['note']}."
    elif lock_in:
        rows = [("first natural frequency in water, f1", f"{number(lock_in['natural_frequency_Hz'])} Hz"),
                ("the band that counts as f1", f"± {number(lock_in['band_half_width_Hz'], 3)} Hz (a tenth of f1, or "
                 f"the resolution, {number(lock_in['resolution_Hz'], 3)} Hz, where coarser)"),
                ("dominant frequency of the load Fx", f"{number(lock_in['load_frequency_Hz'])} Hz"),
                ("dominant frequency of the waterline's velocity", f"{number(lock_in['response_frequency_Hz'])} Hz"),
                ("share of the load's variance at f1", number(lock_in["load_share_at_natural_frequency"], 3)),
                ("share of the response's variance at f1", number(lock_in["response_share_at_natural_frequency"], 3)),
                ("peak waterline velocity / drift speed", number(lock_in["peak_velocity_over_drift_speed"], 3)),
                ("resolved (the resolution no coarser than f1 / 10)", "yes" if lock_in.get("resolved") else
                 "**no**: the window is too short to tell f1 from its neighbours, and a capture says little"),
                ("load captured by f1", "yes" if lock_in["captured"] else "no"),
                ("locked in (captured, and half the response at f1)", "**yes**" if lock_in["locked"] else "no")]
        text += "\n\n" + table(("lock-in indicator", ""), rows)
        text += ("\n\nIn frequency lock-in the ice load comes at the structure's first frequency over a band of "
                 "speeds and the peak velocity is about 1 to 1.5 times the ice's (cases.md section 3); one run "
                 "shows capture at its speed, the sweep's report whether it holds over a band.")
    return text


def write_run_report(run):
    figures = draw_figures(run)
    sections = [f"# {run.summary.get('scene', run.name)}: run report", f"Run folder `{run.folder}`.",
                facts_section(run), statistics_section(run), window_section(run), frequency_section(run),
                ratio_section(run), depth_bands_section(run), response_section(run), figures_section(figures),
                time_split_section(run),
                "*Every number above is read from summary.json (and scene.prm for the drift speed), apart from "
                "the frequencies over the drift speed and the depth bands' sums of profile_depth.csv.*"]
    with open(run.path("report.md"), "w", encoding="utf-8") as f:
        f.write("\n\n".join(x for x in sections if x) + "\n")


# ---------------------------------------------------------------------------------------------
# The report across runs


def fit_through_origin(v, f, sigma):
    """Weighted least squares of f = k v: (k, its standard error from the uncertainties, the number
    of points used), over the points with a positive uncertainty; None with none."""
    v, f, sigma = (np.asarray(a, dtype=float) for a in (v, f, sigma))
    used = np.isfinite(v) & np.isfinite(f) & np.isfinite(sigma) & (sigma > 0)
    if not used.any():
        return None
    w = 1.0 / sigma[used] ** 2
    vv = np.sum(w * v[used] ** 2)
    return float(np.sum(w * v[used] * f[used]) / vv), float(1.0 / math.sqrt(vv)), int(used.sum())


def frequency_points(runs, which):
    """(speeds, values, uncertainties) of one frequency over the runs that have it and a speed."""
    points = [(r.drift_speed, e["value"], e.get("uncertainty") or 0.0) for r in runs
              for e in [which(r)] if e and r.drift_speed is not None]
    return tuple(np.array(c) for c in zip(*points)) if points else (np.array([]),) * 3


FREQUENCIES = (("dominant frequency of Fx (Welch; ± resolution/2)", Run.dominant_frequency, "o", "tab:blue",
                "dominant"),
               ("frequency of the breaking events in Fx", Run.events_frequency, "s", "tab:orange", "events"),
               ("highest peak of Fx's periodogram over the window (± resolution/2), significant against red noise",
                Run.significant_periodogram_frequency, "D", "tab:green", "periodogram"))


def plot_frequency_vs_speed(runs, folder, fits):
    """frequency_vs_speed.png: left, the load cycle's frequency (Welch's and the periodogram's)
    against the drift speed with the model tests' and the study's lines; right, the breaking
    events', some twenty times higher, which would flatten the others on one scale."""
    fig, (cycle, events) = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw={"width_ratios": [1.4, 1]})
    v_max = max(r.drift_speed for r in runs if r.drift_speed is not None) * 1.15
    line = np.array([0.0, v_max])
    for (label, which, marker, colour, short), fit in zip(FREQUENCIES, fits):
        ax = events if short == "events" else cycle
        v, f, sigma = frequency_points(runs, which)
        if v.size:
            ax.errorbar(v, f, yerr=sigma, fmt=marker, color=colour, capsize=3, label=label)
        if fit:
            ax.plot(line, fit[0] * line, color=colour, lw=1,
                    label=f"fit to the {short}: k = {number(fit[0], 3)} ± {number(fit[1], 2)} Hz per m/s")
    v, f, sigma = frequency_points([r for r in runs if not r.significant_periodogram_frequency()],
                                   Run.periodogram_frequency)
    if v.size:
        cycle.errorbar(v, f, yerr=sigma, fmt="D", mfc="none", color="tab:green", capsize=3,
                       label="highest peak of Fx's periodogram, not significant against red noise (not fitted)")
    cycle.plot(line, MODEL_TESTS_HZ_PER_M_S * line, "k--", lw=1, label=f"model tests: {MODEL_TESTS_HZ_PER_M_S} Hz per m/s")
    cycle.plot(line, STUDY_DEM_HZ_PER_M_S * line, "k:", lw=1, label=f"study's DEM: {STUDY_DEM_HZ_PER_M_S} Hz per m/s")
    cycle.set_title("The load cycle")
    events.set_title("The breaking events in Fx")
    for ax in (cycle, events):
        ax.set_xlim(0, v_max)
        ax.set_ylim(bottom=0)
        ax.set_xlabel("drift speed v [m/s]")
        ax.set_ylabel("frequency f [Hz]")
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
    fig.suptitle("Ice-load frequency against drift speed")
    fig.tight_layout()
    save(fig, os.path.join(folder, "frequency_vs_speed.png"))


def plot_statistics_vs_speed(runs, folder):
    """The mean, std and max of Fx and Fz against the drift speed, beside the study's (Fig. 15)."""
    fig, axes = plt.subplots(2, 3, figsize=(11, 6.5), sharex=True)
    runs = [r for r in runs if r.drift_speed is not None and r.summary.get("forces")]
    for row, component in zip(axes, ("Fx", "Fz")):
        for ax, statistic in zip(row, ("mean", "std", "max")):
            e = [get(r.summary, "forces", component, statistic) for r in runs]
            ax.errorbar([r.drift_speed for r in runs], [x["value"] for x in e], yerr=[x["uncertainty"] for x in e],
                        fmt="o", color="tab:blue", capsize=3, label="this model")
            k = STATISTICS.index(statistic)
            ax.plot(list(STUDY_STATISTICS), [s[component][k] for s in STUDY_STATISTICS.values()], "D",
                    mfc="none", color="tab:red", ms=7, label="study")
            ax.set_title(f"{component} {statistic}", fontsize=10)
            ax.set_ylabel(f"{component} {statistic} [N]")
            ax.grid(alpha=0.3)
    v_max = 1.1 * max([r.drift_speed for r in runs] + list(STUDY_STATISTICS))
    for ax in axes[-1]:
        ax.set_xlabel("drift speed v [m/s]")
        ax.set_xlim(0, v_max)
    axes[0][0].legend(fontsize=8, loc="best")
    fig.suptitle("Load statistics against drift speed (the study's Fig. 15)")
    fig.tight_layout()
    save(fig, os.path.join(folder, "statistics_vs_speed.png"))


def runs_table(runs, folder):
    rows = []
    for r in runs:
        link = f"[{r.name}]({os.path.relpath(r.path('report.md'), folder)})"
        stats = [estimate(get(r.summary, "forces", c, s)) for c in ("Fx", "Fz") for s in ("mean", "std", "max")]
        rows.append([link, number(r.drift_speed)] + stats + [estimate(r.dominant_frequency()),
                                                              estimate(r.events_frequency()),
                                                              estimate(r.periodogram_frequency()),
                                                              chance_text(r.periodogram_frequency()),
                                                              number(r.load_cycles(), 3)])
    header = ["run", "v [m/s]", "Fx mean [N]", "Fx std [N]", "Fx max [N]", "Fz mean [N]", "Fz std [N]",
              "Fz max [N]", "dominant f ± resolution/2 [Hz]", "events f [Hz]", "periodogram f ± resolution/2 [Hz]",
              "its chance under red noise", "load cycles in the window"]
    return table(header, rows)


def chance_text(periodogram):
    """The periodogram peak's global chance under red noise, and whether it is significant."""
    if not periodogram:
        return "–"
    p = periodogram["p_global"]
    return f"{number(p, 2)} ({'significant' if is_significant(p) else 'not significant'})"


def fit_text(label, fit):
    if not fit:
        return (f"- {label}: no run has both a drift speed and this frequency with an uncertainty (or, for the "
                "periodogram, a significant peak): no fit.")
    k, error, n = fit
    return (f"- {label}: k = {number(k, 3)} ± {number(error, 2)} Hz per m/s over {n} runs (model tests "
            f"{MODEL_TESTS_HZ_PER_M_S}, study's DEM {STUDY_DEM_HZ_PER_M_S}).")


def is_flexible(run):
    """Whether the run's structure moved with the ice (elastic or modal)."""
    return get(run.summary, "structure", "mode") in ("elastic", "modal")


def rigid_twins(runs):
    """[(flexible run, the rigid run at its drift speed or None)] over the flexible runs."""
    rigid = [r for r in runs if get(r.summary, "structure", "mode") == "rigid" and r.drift_speed is not None]
    return [(r, next((q for q in rigid if abs(q.drift_speed - r.drift_speed) < SPEED_TOLERANCE), None))
            for r in runs if is_flexible(r) and r.drift_speed is not None]


def amplification(flexible, rigid, statistic):
    """The flexible run's Fx statistic over the rigid twin's, with independent errors; None without."""
    if rigid is None:
        return None
    a, b = get(flexible.summary, "forces", "Fx", statistic), get(rigid.summary, "forces", "Fx", statistic)
    if not a or not b or not b["value"]:
        return None
    r = a["value"] / b["value"]
    error = abs(r) * math.hypot(a["uncertainty"] / a["value"] if a["value"] else 0.0, b["uncertainty"] / b["value"])
    return {"value": r, "uncertainty": error}


def lock_in_table(pairs):
    """The lock-in indicator and the load's amplification of each (flexible, rigid twin) pair."""
    rows = []
    for run, rigid in pairs:
        lock_in = get(run.summary, "analysis", "response", "lock_in") or {}
        rows.append([run.name, number(run.drift_speed), number(lock_in.get("natural_frequency_Hz")),
                     number(lock_in.get("load_frequency_Hz")), number(lock_in.get("resolution_Hz"), 2),
                     estimate(rigid.dominant_frequency()) if rigid else "–",
                     number(lock_in.get("response_share_at_natural_frequency"), 3),
                     number(lock_in.get("peak_velocity_over_drift_speed"), 3),
                     "yes" if lock_in.get("captured") else "no", "**yes**" if lock_in.get("locked") else "no",
                     number(get(run.summary, "analysis", "response", "dynamic_amplification", "response"), 3),
                     estimate(amplification(run, rigid, "std")), estimate(amplification(run, rigid, "mean"))])
    header = ["flexible run", "v [m/s]", "f1 [Hz]", "load f [Hz]", "its resolution [Hz]", "rigid twin's load f [Hz]",
              "response share at f1", "peak v / drift v", "captured", "locked", "response amplification",
              "Fx std / rigid's", "Fx mean / rigid's"]
    return table(header, rows)


def plot_lock_in(pairs, folder):
    """lock_in.png: the load frequency (flexible and rigid) against the drift speed beside f1, the
    share of the response at f1, and the peak velocity over the drift speed."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.5))
    v = np.array([r.drift_speed for r, _ in pairs])
    lock = [get(r.summary, "analysis", "response", "lock_in") or {} for r, _ in pairs]
    lock = [x if x.get("natural_frequency_Hz") is not None else {} for x in lock]
    f1 = np.array([x.get("natural_frequency_Hz", np.nan) for x in lock])
    band = np.array([x.get("band_half_width_Hz", np.nan) for x in lock])
    axes[0].errorbar(v, [x.get("load_frequency_Hz", np.nan) for x in lock],
                     yerr=[x.get("resolution_Hz", 0) / 2 for x in lock], fmt="o", color="tab:blue", capsize=3,
                     label="flexible")
    twins = [(r.drift_speed, t.dominant_frequency()) for r, t in pairs if t and t.dominant_frequency()]
    if twins:
        axes[0].errorbar([a for a, _ in twins], [e["value"] for _, e in twins], yerr=[e["uncertainty"] for _, e in twins],
                         fmt="s", mfc="none", color="0.3", capsize=3, label="rigid twin")
    axes[0].errorbar(v, f1, yerr=band, fmt="_", ms=14, color="tab:red", elinewidth=6, alpha=0.35,
                     label="f1 ± the lock-in band")
    axes[0].set_ylabel("dominant load frequency [Hz]")
    axes[1].plot(v, [x.get("response_share_at_natural_frequency", np.nan) for x in lock], "o", color="tab:blue")
    axes[1].axhline(0.5, color="tab:red", ls="--", lw=1, label="locked above (with capture)")
    axes[1].set_ylim(0, 1.05)
    axes[1].set_ylabel("share of the response's variance at f1 [-]")
    axes[2].plot(v, [x.get("peak_velocity_over_drift_speed", np.nan) for x in lock], "o", color="tab:blue")
    axes[2].axhspan(1.0, 1.5, color="tab:red", alpha=0.12, label="lock-in's 1 to 1.5 (cases.md)")
    axes[2].set_ylabel("peak waterline velocity / drift speed [-]")
    for ax in axes:
        ax.set_xlabel("drift speed v [m/s]")
        ax.set_xlim(0, 1.15 * v.max())
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, loc="best")
    fig.suptitle("Lock-in indicator against the drift speed")
    fig.tight_layout()
    save(fig, os.path.join(folder, "lock_in.png"))


def plot_load_spectra(pairs, folder):
    """load_spectra.png: each flexible run's Fx spectrum beside its rigid twin's, with f1."""
    pairs = [(r, t) for r, t in pairs if t is not None and r.csv("spectrum.csv") is not None
             and t.csv("spectrum.csv") is not None]
    if not pairs:
        return False
    fig, axes = plt.subplots(len(pairs), 1, figsize=(8, 2.8 * len(pairs) + 0.6), squeeze=False)
    for ax, (run, rigid) in zip(axes[:, 0], pairs):
        f1 = get(run.summary, "analysis", "response", "lock_in", "natural_frequency_Hz") or 0.0
        upper = max(20.0, 4 * f1)
        for r, label, colour in ((run, "flexible", "tab:blue"), (rigid, "rigid", "0.3")):
            spectrum = r.csv("spectrum.csv")
            shown = (spectrum["f_Hz"] > 0) & (spectrum["f_Hz"] <= upper)
            ax.semilogy(spectrum["f_Hz"][shown], spectrum["Fx_N2_per_Hz"][shown], color=colour, lw=1, label=label)
        if f1:
            ax.axvline(f1, color="tab:red", ls="--", lw=1, label=f"f1 = {number(f1, 3)} Hz")
        ax.set_xlim(0, min(upper, run.csv("spectrum.csv")["f_Hz"][-1]))
        ax.set_title(f"{run.name} (v = {number(run.drift_speed)} m/s)", fontsize=9)
        ax.set_ylabel("Fx PSD [N²/Hz]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axes[-1, 0].set_xlabel("frequency f [Hz]")
    fig.tight_layout()
    save(fig, os.path.join(folder, "load_spectra.png"))
    return True


def lock_in_sections(runs, folder):
    """The across-runs report's lock-in part: [] without flexible runs."""
    pairs = rigid_twins(runs)
    if not pairs:
        return []
    plot_lock_in(pairs, folder)
    sections = ["## Lock-in across the drift speeds", lock_in_table(pairs),
                "Each flexible run's lock-in indicator (its own report defines it) and its load's dynamic "
                "amplification: its Fx statistics over those of the rigid run at the same drift speed (the "
                "rigid twin), with independent errors. Lock-in is a band of speeds over which the load "
                "stays captured by f1 while the rigid twin's load frequency moves with the speed.",
                "![lock_in.png](lock_in.png)\n\n*Left: the dominant load frequency of the flexible runs (with half "
                "the resolution) and of their rigid twins against the drift speed, beside f1 and its band; middle: "
                "the share of the waterline velocity's variance at f1; right: the peak waterline velocity over the "
                "drift speed.*"]
    if plot_load_spectra(pairs, folder):
        sections.append("![load_spectra.png](load_spectra.png)\n\n*The Fx spectrum of each flexible run beside "
                        "its rigid twin's, with the first natural frequency in water.*")
    return sections


def write_across_runs(runs, folder):
    os.makedirs(folder, exist_ok=True)
    runs = sorted(runs, key=lambda r: (r.drift_speed is None, r.drift_speed or 0.0))
    fits = [fit_through_origin(*frequency_points(runs, which)) for _, which, *_ in FREQUENCIES]
    sections = ["# Across runs", runs_table(runs, folder)]
    if any(r.drift_speed is None for r in runs):
        sections.append("Runs without a drift speed in scene.prm are left out of the figures and the fit.")
    if any(r.drift_speed is not None for r in runs):
        plot_statistics_vs_speed(runs, folder)
        plot_frequency_vs_speed(runs, folder, fits)
        sections += [
            "## Ice-load frequency against drift speed",
            "The slope k of f = k v, fitted through the origin by weighted least squares (weights 1/sigma², "
            "its standard error 1/sqrt(sum v²/sigma²)). With the periodogram's peak and the load cycles in the "
            "window (that peak times the window's length; from forces.csv, `load_period.py`) and the load "
            "amplification of the lock-in table below, these are the only numbers this script computes; the "
            "rest are read from each run's summary.json. A spectral frequency's sigma is half its resolution: "
            "Welch's (the window over 4, so about 4 cycles per segment with 10 in the window) or the "
            "periodogram's (1 / the window). The periodogram's fit takes only the runs whose peak is "
            f"significant against red noise (a global chance below {100 * SIGNIFICANCE_LEVEL:g} % over the band "
            "searched, `load_period.py`): the peak of a weak cycle moves between runs of one scene, and is not a "
            "statistic of the run. Welch's dominant frequency is not tested; its segments are a quarter of the "
            "window.",
            "\n".join(fit_text(label, fit) for (label, *_), fit in zip(FREQUENCIES, fits)),
            "![frequency_vs_speed.png](frequency_vs_speed.png)\n\n*Left: the load cycle's frequency, Welch's "
            "dominant and the periodogram's peak of Fx, against drift speed, the fitted lines through the origin, "
            "and the model tests' and the study's ratios; right: the breaking events' frequency.*",
            "## Load statistics against drift speed",
            "![statistics_vs_speed.png](statistics_vs_speed.png)\n\n*Mean, standard deviation and maximum of Fx "
            "and Fz against drift speed with their uncertainties; open diamonds: the study's values at 0.08 and "
            "0.20 m/s.*",
        ]
    sections += lock_in_sections(runs, folder)
    with open(os.path.join(folder, "across_runs.md"), "w", encoding="utf-8") as f:
        f.write("\n\n".join(sections) + "\n")
    result = {"fit": "f = k v through the origin, weighted least squares; k and its standard error [Hz per m/s]",
              "model_tests_Hz_per_m_per_s": MODEL_TESTS_HZ_PER_M_S, "study_dem_Hz_per_m_per_s": STUDY_DEM_HZ_PER_M_S,
              "runs": [{"folder": r.folder, "drift_speed_m_per_s": r.drift_speed,
                        "periodogram_frequency_Hz": r.periodogram_frequency(),
                        "periodogram_significant": bool(r.significant_periodogram_frequency()),
                        "load_cycles": r.load_cycles()}
                       for r in runs]}
    for key, fit in zip(("dominant_frequency", "breaking_events", "periodogram"), fits):
        result[key] = {"k_Hz_per_m_per_s": fit[0], "standard_error": fit[1], "runs": fit[2]} if fit else None
    result["lock_in"] = [{"folder": r.folder, "rigid_twin": t.folder if t else None,
                          "indicator": get(r.summary, "analysis", "response", "lock_in"),
                          "Fx_std_over_rigid": amplification(r, t, "std"),
                          "Fx_mean_over_rigid": amplification(r, t, "mean")} for r, t in rigid_twins(runs)]
    with open(os.path.join(folder, "across_runs.json"), "w", encoding="utf-8") as f:
        json.dump(result, f, indent=2)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folders", nargs="+", help="finished run folders (each with summary.json)")
    parser.add_argument("-o", dest="output", default="report", help="the report across runs (several folders)")
    arguments = parser.parse_args(argv)
    runs = [Run(folder) for folder in arguments.folders]
    for run in runs:
        write_run_report(run)
        print(f"wrote {run.path('report.md')}")
    if len(runs) > 1:
        write_across_runs(runs, arguments.output)
        print(f"wrote {os.path.join(arguments.output, 'across_runs.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
