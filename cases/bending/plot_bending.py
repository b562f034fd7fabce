#!/usr/bin/env python3
"""bending.png of a four-point bending run: the flexural stress against time and against the
mid-span deflection, read from FOLDER/bending.csv; the peak and the apparent modulus (its two
points and its line) from FOLDER/summary.json. Needs matplotlib (exit 3 without it).

    plot_bending.py FOLDER
"""
import csv
import json
import sys
from pathlib import Path


def read_curve(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


def main(folder):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_bending.py: no bending.png: matplotlib is not installed for", sys.executable, file=sys.stderr)
        return 3
    curve = read_curve(folder / "bending.csv")
    summary = json.loads((folder / "summary.json").read_text())
    if not curve:
        print("plot_bending.py: bending.csv has no rows", file=sys.stderr)
        return 1
    kpa = 1e-3
    mm = 1e3
    stress = [s * kpa for s in curve["flexural_stress_Pa"]]
    deflection = [d * mm for d in curve["midspan_deflection_m"]]
    peak = summary["peak_flexural_strength_Pa"] * kpa
    m = summary["modulus"]
    figure, (by_time, by_deflection) = plt.subplots(1, 2, figsize=(11, 4.2))

    by_time.plot(curve["t_s"], stress, lw=1.2)
    by_time.plot([summary["peak_time_s"]], [peak], "o", color="C3", label=f"peak {peak:.4g} kPa")
    by_time.set_xlabel("time [s]")
    by_time.set_ylabel("flexural stress 3 F (L - L_i) / (2 b h²) [kPa]")
    by_time.legend(loc="best")
    by_time.grid(alpha=0.3)

    by_deflection.plot(deflection, stress, lw=1.2, label="DEM")
    points_d = [m["deflection_a_m"] * mm, m["deflection_b_m"] * mm]
    points_s = [m["stress_a_Pa"] * kpa, m["stress_b_Pa"] * kpa]
    slope = (points_s[1] - points_s[0]) / (points_d[1] - points_d[0])
    line_d = [points_d[0] - points_s[0] / slope, peak / slope + points_d[0] - points_s[0] / slope]
    by_deflection.plot(line_d, [0.0, peak], "--", color="C2", lw=1,
                       label=f"apparent E {m['apparent_modulus_Pa'] / 1e9:.4g} GPa "
                             f"({m['ratio']:.3f} x input {m['input_youngs_modulus_Pa'] / 1e9:.4g} GPa)")
    by_deflection.plot(points_d, points_s, "s", color="C2",
                       label=f"points at {m['fraction_a']:.0%} and {m['fraction_b']:.0%} of the peak")
    by_deflection.plot([summary["peak_midspan_deflection_m"] * mm], [peak], "o", color="C3")
    by_deflection.set_xlabel("mid-span deflection [mm]")
    by_deflection.set_ylabel("flexural stress [kPa]")
    by_deflection.legend(loc="lower right", fontsize=8)
    by_deflection.grid(alpha=0.3)

    g = summary["geometry"]
    inputs = summary["inputs"]
    figure.suptitle(
        f"four-point bending: L = {g['span_m']:.4g} m, L_i = {g['pin_spacing_m']:.4g} m, "
        f"b = {g['width_m']:.4g} m, h = {g['height_m']:.4g} m, {summary['particles']} particles; "
        f"bond strength {summary['bond_strength_Pa'] / 1e3:.4g} kPa ({inputs['failure_criterion']}), "
        f"pins at {inputs['pin_speed_m_per_s'] * mm:.3g} mm/s",
        fontsize=9)
    figure.tight_layout()
    figure.savefig(folder / "bending.png", dpi=120)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(Path(sys.argv[1])))
