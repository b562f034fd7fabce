"""The report of finished floe runs: `floe report DIR [DIR ...] [-o DIR]` runs this script.

For each run folder DIR it writes DIR/report.md and its figures beside summary.json, in the form
of the study's results (cases.md section 2, physics.md section 8):
  forces.png    Fx, Fy, Fz against time, the analysis window and the breaking events (Figs. 9, 10)
  spectrum.png  the Welch spectra of the loads and the dominant frequency of Fx (Fig. 11)
  profiles.png  the depth and polar profiles of the mean and maximum force (Figs. 13, 14)
  cracks.png    the cracks by mode over time and in plan view (cracks.csv), or else the broken
                bonds over time (forces.csv)
report.md holds the run's facts, the statistics in the study's Table-4 form beside the study's
values when the drift speed is one of the study's, the window, the frequencies, the ratios of
horizontal to vertical force and the time split. Every number in it is read from the run's
summary.json (the run's own analysis wrote it) or its scene.prm; the figures draw its CSV files.

Given several folders it also writes, in the -o folder (default report/), across_runs.md with
statistics_vs_speed.png (Fig. 15) and frequency_vs_speed.png, and across_runs.json. The one number
computed here is the slope k of the ice-load frequency against the drift speed, f = k v, fitted
through the origin by weighted least squares.

Needs numpy and matplotlib: run it with Debian's /usr/bin/python3.
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)
import numpy as np  # noqa: E402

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
    is not numeric); None when the file is absent."""
    if not os.path.isfile(path):
        return None
    with open(path, newline="", encoding="utf-8") as f:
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


FIGURES = (("forces.png", plot_forces), ("spectrum.png", plot_spectrum), ("profiles.png", plot_profiles),
           ("cracks.png", plot_cracks))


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
        ("lost particles", number(s.get("lost_particles"))),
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


def time_split_section(run):
    split = run.summary.get("time_split_s") or {}
    rows = [(phase, number(seconds)) for phase, seconds in split.items()]
    rows.append(("**wall, in all**", number(run.summary.get("wall_seconds"))))
    return "## Time split\n\n" + table(("phase", "wall time [s]"), rows)


def figures_section(figures):
    if not figures:
        return "## Figures\n\nNo figures: the run folder holds none of the CSV files they draw."
    return "## Figures\n\n" + "\n\n".join(f"![{file}]({file})\n\n*{caption}*" for file, caption in figures)


def write_run_report(run):
    figures = draw_figures(run)
    sections = [f"# {run.summary.get('scene', run.name)}: run report", f"Run folder `{run.folder}`.",
                facts_section(run), statistics_section(run), window_section(run), frequency_section(run),
                ratio_section(run), figures_section(figures), time_split_section(run),
                "*Every number above is read from summary.json (and scene.prm for the drift speed), apart from "
                "the frequencies over the drift speed.*"]
    with open(run.path("report.md"), "w", encoding="utf-8") as f:
        f.write("\n\n".join(sections) + "\n")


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
               ("frequency of the breaking events in Fx", Run.events_frequency, "s", "tab:orange", "events"))


def plot_frequency_vs_speed(runs, folder, fits):
    fig, ax = plt.subplots(figsize=(7.5, 5))
    v_max = max(r.drift_speed for r in runs if r.drift_speed is not None) * 1.15
    line = np.array([0.0, v_max])
    for (label, which, marker, colour, short), fit in zip(FREQUENCIES, fits):
        v, f, sigma = frequency_points(runs, which)
        if v.size:
            ax.errorbar(v, f, yerr=sigma, fmt=marker, color=colour, capsize=3, label=label)
        if fit:
            ax.plot(line, fit[0] * line, color=colour, lw=1,
                    label=f"fit to the {short}: k = {number(fit[0], 3)} ± {number(fit[1], 2)} Hz per m/s")
    ax.plot(line, MODEL_TESTS_HZ_PER_M_S * line, "k--", lw=1, label=f"model tests: {MODEL_TESTS_HZ_PER_M_S} Hz per m/s")
    ax.plot(line, STUDY_DEM_HZ_PER_M_S * line, "k:", lw=1, label=f"study's DEM: {STUDY_DEM_HZ_PER_M_S} Hz per m/s")
    ax.set_xlim(0, v_max)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("drift speed v [m/s]")
    ax.set_ylabel("ice-load frequency f [Hz]")
    ax.set_title("Ice-load frequency against drift speed")
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)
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
                                                              estimate(r.events_frequency())])
    header = ["run", "v [m/s]", "Fx mean [N]", "Fx std [N]", "Fx max [N]", "Fz mean [N]", "Fz std [N]",
              "Fz max [N]", "dominant f ± resolution/2 [Hz]", "events f [Hz]"]
    return table(header, rows)


def fit_text(label, fit):
    if not fit:
        return f"- {label}: no run has both a drift speed and this frequency with an uncertainty: no fit."
    k, error, n = fit
    return (f"- {label}: k = {number(k, 3)} ± {number(error, 2)} Hz per m/s over {n} runs (model tests "
            f"{MODEL_TESTS_HZ_PER_M_S}, study's DEM {STUDY_DEM_HZ_PER_M_S}).")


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
            "its standard error 1/sqrt(sum v²/sigma²)); the one number this script computes, the rest are read "
            "from each run's summary.json. The spectral frequency's sigma is half its resolution.",
            "\n".join(fit_text(label, fit) for (label, *_), fit in zip(FREQUENCIES, fits)),
            "![frequency_vs_speed.png](frequency_vs_speed.png)\n\n*The dominant and the breaking-event frequency "
            "of Fx against drift speed, the fitted lines through the origin, and the model tests' and the study's "
            "ratios.*",
            "## Load statistics against drift speed",
            "![statistics_vs_speed.png](statistics_vs_speed.png)\n\n*Mean, standard deviation and maximum of Fx "
            "and Fz against drift speed with their uncertainties; open diamonds: the study's values at 0.08 and "
            "0.20 m/s.*",
        ]
    with open(os.path.join(folder, "across_runs.md"), "w", encoding="utf-8") as f:
        f.write("\n\n".join(sections) + "\n")
    result = {"fit": "f = k v through the origin, weighted least squares; k and its standard error [Hz per m/s]",
              "model_tests_Hz_per_m_per_s": MODEL_TESTS_HZ_PER_M_S, "study_dem_Hz_per_m_per_s": STUDY_DEM_HZ_PER_M_S,
              "runs": [{"folder": r.folder, "drift_speed_m_per_s": r.drift_speed} for r in runs]}
    for key, fit in zip(("dominant_frequency", "breaking_events"), fits):
        result[key] = {"k_Hz_per_m_per_s": fit[0], "standard_error": fit[1], "runs": fit[2]} if fit else None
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
