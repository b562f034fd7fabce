"""The table and the plot of a parameter sweep: `floe sweep` runs this script once its members ran.

A cost and accuracy study (cases.md section 4). Each member is a folder of a `floe run` of the scene
with the member's values. Its row holds its wall time and particle-steps and the quantities that its
own analysis wrote into summary.json: the mean, standard deviation and maximum of Fx and Fz over the
analysis window, each with its uncertainty, and the dominant frequency of Fx with the spectrum's
resolution; each against the reference member's (the finest run) and, where the member's drift speed
is one of the study's, against the study's Table 4. In the sweep's folder it writes:
  sweep.csv   one row per member, in the sweep's order (`member` 0, 1, ...; `reference` marks the
              one the others are compared with)
  sweep.json  the same rows, with the command and the reference
  sweep.md    the command and the tables
  sweep.png   the relative error of each quantity against the wall time (log), with error bars
A row's values and uncertainties are summary.json's own, unrounded (particle-steps: its
particle_steps, the particles advanced summed over the steps; a summary of an older build has
only its final particles times its steps, which overstates a run whose count grew). The one
thing computed here is the relative errors, e = x / x_ref - 1 with the uncertainty sqrt(u² + (x / x_ref)² u_ref²) / |x_ref| of
two independent runs (0 and 0 for the reference itself), the frequency's u half its resolution (as
floe report has it); and against the study d = x / x_study - 1 with u / |x_study|.

Needs numpy and matplotlib: floe runs it with the python3 found at configure time.
"""

import argparse
import csv
import json
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ of floe_report beside it in the source tree
from floe_report import STATISTICS, STUDY_STATISTICS, Run, estimate, get, number, save, table  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402 (after floe_report chose the backend)
from matplotlib.ticker import FormatStrFormatter, LogLocator, NullFormatter  # noqa: E402

WALL_TIME_MARGIN = 1.3  # the plot's wall-time axis reaches this factor beyond the members' times

# The quantities compared: (name, what, unit, component, statistic); the frequency has none.
FORCE_QUANTITIES = tuple((f"{c}_{s}", f"{c} {s}", "N", c, s) for c in ("Fx", "Fz") for s in ("mean", "std", "max"))
FREQUENCY = ("Fx_frequency", "dominant frequency of Fx", "Hz", None, None)
QUANTITIES = FORCE_QUANTITIES + (FREQUENCY,)


class Member:
    """One member of the sweep: its folder, its values of the varied parameters and its run (None
    where the folder holds no summary.json: the run did not start, or was killed outright)."""

    def __init__(self, folder, values):
        self.folder = folder
        self.values = values
        self.run = Run(folder) if os.path.isfile(os.path.join(folder, "summary.json")) else None

    def estimate(self, quantity):
        """The member's {value, uncertainty} of a quantity from summary.json; None without it."""
        name, _, _, component, statistic = quantity
        if self.run is None:
            return None
        if name == FREQUENCY[0]:
            return self.run.dominant_frequency()
        return get(self.run.summary, "forces", component, statistic)

    def study_value(self, quantity):
        """The study's Table-4 value of a force quantity at the member's drift speed; None where the
        speed is none of the study's."""
        _, _, _, component, statistic = quantity
        study = STUDY_STATISTICS.get(self.run.study_speed) if self.run and component else None
        return study[component][STATISTICS.index(statistic)] if study else None


def part(e, key):
    """e[key] of an estimate; None without the estimate."""
    return None if e is None else e[key]


def relative_error(x, reference, same_run):
    """(x / reference - 1, its uncertainty) for two estimates {value, uncertainty} of independent runs,
    (0, 0) for the same run; (None, None) without both or with a reference of 0."""
    if x is None or reference is None or reference["value"] == 0:
        return None, None
    if same_run:
        return 0.0, 0.0
    ratio = x["value"] / reference["value"]
    return ratio - 1, math.hypot(x["uncertainty"], ratio * reference["uncertainty"]) / abs(reference["value"])


def versus_study(x, study):
    """(x / study - 1, its uncertainty) against a study value without one; (None, None) without both."""
    if x is None or not study:
        return None, None
    return x["value"] / study - 1, x["uncertainty"] / abs(study)


def run_columns(member):
    """The row's columns of the run itself, from its summary.json."""
    s = member.run.summary if member.run else {}
    particles, steps = s.get("particles"), s.get("steps")
    particle_steps = s.get("particle_steps",
                           particles * steps if particles is not None and steps is not None else None)
    status = s.get("status", "unknown (summary.json without status)") if member.run else "no summary.json"
    return {"folder": member.folder, "status": status, "simulated_time_s": s.get("simulated_time"),
            "wall_s": s.get("wall_seconds"),
            "particle_steps": particle_steps,
            "drift_speed_m_per_s": member.run.drift_speed if member.run else None,
            "study_speed_m_per_s": member.run.study_speed if member.run else None}


def quantity_columns(member, reference, same_run, quantity):
    """The row's columns of one quantity: its value, uncertainty (the frequency: resolution), relative
    error against the reference with its uncertainty and, for the forces, against the study."""
    name, _, unit, component, _ = quantity
    x = member.estimate(quantity)
    columns = {f"{name}_{unit}": part(x, "value")}
    if component:
        columns[f"{name}_uncertainty_{unit}"] = part(x, "uncertainty")
    else:
        columns[f"{name}_resolution_{unit}"] = get(member.run.summary, "analysis", "spectra", "resolution_Hz") if x \
            else None
    columns[f"{name}_error"], columns[f"{name}_error_uncertainty"] = relative_error(
        x, reference.estimate(quantity), same_run)
    if component:
        columns[f"{name}_vs_study"], columns[f"{name}_vs_study_uncertainty"] = versus_study(
            x, member.study_value(quantity))
    return columns


def build_rows(members, keys, reference):
    """One row per member, in the sweep's order: the member, whether it is the reference, the varied
    values, the run's columns, then each quantity's."""
    rows = []
    for k, member in enumerate(members):
        row = {"member": k, "reference": k == reference}
        row.update(zip(keys, member.values))
        row.update(run_columns(member))
        for quantity in QUANTITIES:
            row.update(quantity_columns(member, members[reference], k == reference, quantity))
        rows.append(row)
    return rows


# ---------------------------------------------------------------------------------------------
# The outputs


def csv_cell(x):
    """A cell of sweep.csv: numbers as Python writes them (the shortest text that reads back to the
    same double), true/false, empty where missing."""
    if x is None:
        return ""
    if isinstance(x, bool):
        return "true" if x else "false"
    return str(x)


def write_csv(rows, path):
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(rows[0].keys())
        writer.writerows([csv_cell(x) for x in row.values()] for row in rows)


def percent(value, uncertainty):
    return "–" if value is None else estimate({"value": 100 * value, "uncertainty": 100 * uncertainty}) + " %"


def value_text(row, quantity):
    name, _, unit, component, _ = quantity
    if component:
        return estimate({"value": row[f"{name}_{unit}"], "uncertainty": row[f"{name}_uncertainty_{unit}"]})
    if row[f"{name}_{unit}"] is None:
        return "–"
    return f"{number(row[f'{name}_{unit}'])} (resolution {number(row[f'{name}_resolution_{unit}'], 3)})"


def runs_table(rows, keys, folder):
    header = ["#"] + keys + ["folder", "status", "simulated time [s]", "wall time [s]", "particle-steps"]
    body = [[f"{r['member']}{' (reference)' if r['reference'] else ''}"] + [r[k] for k in keys] +
            [f"[{os.path.basename(os.path.normpath(r['folder']))}]({os.path.relpath(r['folder'], folder)})",
             r["status"], number(r["simulated_time_s"]), number(r["wall_s"]), number(r["particle_steps"])]
            for r in rows]
    return table(header, body)


def quantity_header(unit_of):
    return ["#"] + [f"{what} [{unit_of(unit)}]" for _, what, unit, _, _ in QUANTITIES]


def values_table(rows):
    return table(quantity_header(lambda unit: unit), [[r["member"]] + [value_text(r, q) for q in QUANTITIES]
                                                      for r in rows])


def errors_table(rows):
    return table(quantity_header(lambda unit: "%"), [[r["member"]] + [
        percent(r[f"{q[0]}_error"], r[f"{q[0]}_error_uncertainty"]) for q in QUANTITIES] for r in rows])


def study_table(rows):
    """The members at one of the study's drift speeds against its Table 4, with the study's values."""
    header = ["#", "v [m/s]"] + [f"{what} [%]" for _, what, *_ in FORCE_QUANTITIES]
    body = [[r["member"], number(r["study_speed_m_per_s"])] + [
        percent(r[f"{q[0]}_vs_study"], r[f"{q[0]}_vs_study_uncertainty"]) for q in FORCE_QUANTITIES]
        for r in rows if r["study_speed_m_per_s"] is not None]
    for v in sorted({r["study_speed_m_per_s"] for r in rows if r["study_speed_m_per_s"] is not None}):
        body.append(["study's values [N]", number(v)] +
                    [f"{STUDY_STATISTICS[v][c][STATISTICS.index(s)]:.2f}" for _, _, _, c, s in FORCE_QUANTITIES])
    return table(header, body)


def write_markdown(rows, keys, arguments, path):
    reference = rows[arguments.reference]
    folder = arguments.output
    sections = [f"# Sweep: {', '.join(keys)}", f"    {arguments.command}",
                f"Reference: member {reference['member']} (`{reference['folder']}`); the relative errors are "
                "x / x_ref - 1, their uncertainty that of both runs (the frequency's: half its resolution).",
                "## Runs", runs_table(rows, keys, folder),
                "## Results (summary.json)", values_table(rows),
                f"## Relative error against the reference (member {reference['member']})", errors_table(rows)]
    if reference["status"] != "done":
        sections.append(f"The reference's run is not done (status: {reference['status']}).")
    if any(r["study_speed_m_per_s"] is not None for r in rows):
        sections += ["## Relative difference to the study (Table 4)", study_table(rows)]
    sections.append("![sweep.png](sweep.png)\n\n*The relative error of each quantity against the reference's "
                    "(dots; the reference a star) and against the study's (open diamonds), with their "
                    "uncertainties, against the member's wall time.*")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n\n".join(sections) + "\n")


def plot_errors(rows, path):
    """sweep.png: one panel per quantity, its relative error [%] against the wall time (log)."""
    fig, axes = plt.subplots(2, 4, figsize=(14, 6.5), sharex=True)
    for ax, quantity in zip(axes.flat, QUANTITIES):
        name, what, *_ = quantity
        for suffix, marker, colour, label in (("error", "o", "tab:blue", "against the reference"),
                                              ("vs_study", "D", "tab:red", "against the study")):
            shown = [r for r in rows if r.get(f"{name}_{suffix}") is not None and r["wall_s"]]
            if shown:
                ax.errorbar([r["wall_s"] for r in shown], [100 * r[f"{name}_{suffix}"] for r in shown],
                            yerr=[100 * r[f"{name}_{suffix}_uncertainty"] for r in shown], fmt=marker, color=colour,
                            mfc=colour if marker == "o" else "none", capsize=3, label=label)
            for r in shown:  # a member that did not finish says so beside its number
                unfinished = "" if r["status"] == "done" or r["status"].startswith("unknown") else f" ({r['status']})"
                ax.annotate(f"{r['member']}{unfinished}", (r["wall_s"], 100 * r[f"{name}_{suffix}"]),
                            textcoords="offset points", xytext=(4, 4), fontsize=7, color=colour)
        reference = [r for r in rows if r["reference"] and r[f"{name}_error"] is not None and r["wall_s"]]
        if reference:
            ax.plot([reference[0]["wall_s"]], [0], "*", color="k", ms=10, label="the reference")
        ax.axhline(0, color="0.6", lw=0.8)
        ax.set_xscale("log")
        ax.set_title(what, fontsize=10)
        ax.set_ylabel("relative error [%]")
        ax.grid(alpha=0.3, which="both")
    walls = [r["wall_s"] for r in rows if r["wall_s"]]
    if walls:
        axes.flat[0].set_xlim(min(walls) / WALL_TIME_MARGIN, max(walls) * WALL_TIME_MARGIN)
    for ax in axes[-1]:
        ax.set_xlabel("wall time [s]")
        ax.xaxis.set_major_locator(LogLocator(subs=(1, 2, 5)))
        ax.xaxis.set_major_formatter(FormatStrFormatter("%g"))
        ax.xaxis.set_minor_formatter(NullFormatter())
    handles, labels = axes.flat[0].get_legend_handles_labels()
    axes.flat[-1].axis("off")
    axes.flat[-1].legend(handles, labels, loc="center", fontsize=9)
    fig.suptitle("Sweep: relative error of each quantity against the wall time")
    fig.tight_layout()
    save(fig, path)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--output", required=True, help="the sweep's folder")
    parser.add_argument("--reference", type=int, default=0, help="the member the others are compared with")
    parser.add_argument("--command", default="", help="the sweep's command, for sweep.md and sweep.json")
    parser.add_argument("--key", action="append", default=[], help="a varied parameter, section/key")
    parser.add_argument("--member", action="append", default=[], help="a member's folder")
    parser.add_argument("--value", action="append", default=[],
                        help="the members' values of the keys, member by member, key by key")
    arguments = parser.parse_args(argv)
    keys, n = arguments.key, len(arguments.key)
    if not arguments.member or len(arguments.value) != n * len(arguments.member):
        parser.error(f"{len(arguments.member)} members and {n} keys need {n * len(arguments.member)} values, "
                     f"not {len(arguments.value)}")
    if not 0 <= arguments.reference < len(arguments.member):
        parser.error(f"--reference {arguments.reference}: give 0 to {len(arguments.member) - 1}")
    members = [Member(folder, arguments.value[k * n:(k + 1) * n]) for k, folder in enumerate(arguments.member)]
    rows = build_rows(members, keys, arguments.reference)
    folder = arguments.output
    os.makedirs(folder, exist_ok=True)
    write_csv(rows, os.path.join(folder, "sweep.csv"))
    with open(os.path.join(folder, "sweep.json"), "w", encoding="utf-8") as f:
        json.dump({"command": arguments.command, "keys": keys, "reference": arguments.reference, "rows": rows}, f,
                  indent=2)
    write_markdown(rows, keys, arguments, os.path.join(folder, "sweep.md"))
    plot_errors(rows, os.path.join(folder, "sweep.png"))
    print(f"wrote {os.path.join(folder, 'sweep.csv')}, sweep.json, sweep.md and sweep.png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
