#!/usr/bin/env python3
"""The broken pieces of a run, frame by frame, from its particle frames (particles.pvd): how big
the pieces the cone breaks off are, against the study's wedge-shaped pieces 5 to 10 ice
thicknesses long (cases.md), and how much of that ice stays near the cone and presses on it.

    python3 cases/report/pieces.py RUN_DIR [--from T0] [--to T1] [-o OUT_DIR]

A piece is a set of particles joined by intact bonds (the frames' line cells with bond_state 0).
The sheet is every piece that reaches the sheet's back (within one particle diameter of the
rearmost particle: the pusher's rows, fed or not); every other piece is broken ice. A piece's
length is the extent of its particles' centres along the major principal axis of their spread in
plan, plus one diameter; lengths are given in ice thicknesses h (the HCP sheet's, from the scene's
particle diameter and layers). Near the cone means the centre within one waterline diameter of
the cone's axis (x = y = 0), outside the sheet; under the cone, within its waterline circle. The
net buoyancy of that rubble is
sum of (rho_w V_submerged - rho_i V) g over its particles (physics.md section 4): what it would
press up on the cone and the sheet if it were at rest under them.

Writes OUT_DIR/pieces.csv (one row per frame) and OUT_DIR/pieces.png: the mass-weighted
distribution of the piece length over the frames from T0 to T1, the rubble near and under the
cone against time, where the bonds broke from T0 to T1 (cracks.csv's distance of each broken bond
from the cone's waterline circle, in h), and the last frame in a slice through the cone's axis
with the cone's profile; and prints the tables. OUT_DIR defaults to RUN_DIR. Needs VTK's python module
(python3-vtk9), SciPy (python3-scipy) and matplotlib.
"""
import argparse
import csv
import math
import os
import xml.etree.ElementTree as ElementTree

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from floe_report import hcp_thickness, read_parameters
from force_series import open_series

GRAVITY = 9.81  # [m/s^2], physics.md section 1
# The piece length classes of the table and the figure, in ice thicknesses.
LENGTH_CLASSES = [(0, 2), (2, 5), (5, 10), (10, math.inf)]


def frames(folder):
    """[(time [s], path)] of the run's particles.pvd."""
    tree = ElementTree.parse(os.path.join(folder, "particles.pvd"))
    return [(float(d.get("timestep")), os.path.join(folder, d.get("file")))
            for d in tree.iter("DataSet")]


def read_frame(path):
    """(centres [n x 3], radii [n], intact bond pairs [m x 2]) of one particle frame."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    centres = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
    radii = vtk_to_numpy(data.GetPointData().GetArray("radius")).astype(float)
    lines = vtk_to_numpy(data.GetLines().GetConnectivityArray()).reshape(-1, 2)
    state = vtk_to_numpy(data.GetCellData().GetArray("bond_state"))
    # Cell data runs over vertices first, then lines (vtkPolyData's cell order).
    line_state = state[data.GetNumberOfVerts():data.GetNumberOfVerts() + len(lines)]
    return centres, radii, lines[line_state == 0]


def piece_labels(n, bonds):
    """(label per particle, number of pieces): the connected components of the intact bonds."""
    graph = coo_matrix((np.ones(len(bonds)), (bonds[:, 0], bonds[:, 1])), shape=(n, n))
    count, labels = connected_components(graph, directed=False)
    return labels, count


def piece_lengths(labels, count, centres, radii):
    """The length [m] of each piece: the extent of its centres along the major principal axis of
    their spread in plan, plus one diameter."""
    x, y = centres[:, 0], centres[:, 1]
    n = np.bincount(labels, minlength=count).astype(float)
    mx, my = np.bincount(labels, x, count) / n, np.bincount(labels, y, count) / n
    dx, dy = x - mx[labels], y - my[labels]
    sxx, syy = np.bincount(labels, dx * dx, count), np.bincount(labels, dy * dy, count)
    sxy = np.bincount(labels, dx * dy, count)
    angle = 0.5 * np.arctan2(2 * sxy, sxx - syy)  # the major axis of each piece
    along = dx * np.cos(angle)[labels] + dy * np.sin(angle)[labels]
    low, high = np.full(count, np.inf), np.full(count, -np.inf)
    np.minimum.at(low, labels, along)
    np.maximum.at(high, labels, along)
    return high - low + 2 * np.bincount(labels, radii, count) / n


def submerged_volume(z, radius):
    """The sphere's volume below z = 0 (physics.md section 4) [m^3]."""
    s = np.clip(0.0 - (z - radius), 0.0, 2 * radius)
    return math.pi * s * s * (3 * radius - s) / 3


class Scene:
    """What the piece analysis needs of the run's scene: the ice thickness h of the HCP sheet, the
    densities and the cone's waterline diameter, angle and neck depth."""

    def __init__(self, folder):
        v = read_parameters(os.path.join(folder, "scene.prm"))
        diameter, layers = float(v["Ice/particle diameter"]), int(v["Ice/layers"])
        self.thickness = hcp_thickness(diameter, layers)
        self.ice_density = float(v["Ice/density"])
        self.water_density = float(v["Water/density"])
        self.cone_diameter = float(v["Structure/waterline diameter"])
        self.cone_angle = math.radians(float(v["Structure/cone angle"]))
        self.neck_depth = float(v["Structure/neck depth"])


def analyse_frame(path, scene):
    """The row of pieces.csv for one frame, the broken pieces' length / h and mass [kg], and
    (centres, whether each particle is broken ice) for the side view."""
    centres, radii, bonds = read_frame(path)
    labels, count = piece_labels(len(radii), bonds)
    length = piece_lengths(labels, count, centres, radii)
    mass_of = scene.ice_density * 4 / 3 * math.pi * radii ** 3
    piece_mass = np.bincount(labels, mass_of, count)
    size = np.bincount(labels, minlength=count)
    back = centres[:, 0].min() + 2 * radii.max()
    in_sheet = np.zeros(count, bool)
    in_sheet[np.unique(labels[centres[:, 0] <= back])] = True
    broken = ~in_sheet[labels]
    radius_from_axis = np.hypot(centres[:, 0], centres[:, 1])
    near = broken & (radius_from_axis < scene.cone_diameter)
    under = broken & (radius_from_axis < scene.cone_diameter / 2)
    buoyancy = GRAVITY * (scene.water_density * submerged_volume(centres[:, 2], radii) - mass_of)
    pieces = ~in_sheet
    broken_mass = piece_mass[pieces].sum()
    ratio = length / scene.thickness
    row = {
        "particles": len(radii),
        "sheet_pieces": int(in_sheet.sum()),
        "broken_pieces": int(pieces.sum()),
        "broken_mass_kg": broken_mass,
        "single_particle_mass_fraction": piece_mass[pieces & (size == 1)].sum() / max(broken_mass, 1e-300),
    }
    for low, high in LENGTH_CLASSES:
        chosen = pieces & (ratio >= low) & (ratio < high)
        row["mass_fraction_%g_%g_h" % (low, high)] = piece_mass[chosen].sum() / max(broken_mass, 1e-300)
    row["longest_piece_h"] = ratio[pieces].max() if pieces.any() else 0.0
    row["near_cone_mass_kg"] = mass_of[near].sum()
    row["near_cone_submerged_mass_kg"] = mass_of[near & (centres[:, 2] < -radii)].sum()
    row["near_cone_net_buoyancy_N"] = buoyancy[near].sum()
    row["under_cone_mass_kg"] = mass_of[under].sum()
    row["under_cone_net_buoyancy_N"] = buoyancy[under].sum()
    return row, ratio[pieces], piece_mass[pieces], (centres, broken)


CRACK_CLASSES = [(-math.inf, 0), (0, 2), (2, 5), (5, 10), (10, math.inf)]


def crack_distances(folder, scene, t0, t1):
    """(distance from the cone's waterline circle in plan / h, mode) of each bond broken from t0
    to t1 (cracks.csv(.gz)); negative inside the circle."""
    with open_series(os.path.join(folder, "cracks.csv")) as f:
        rows = [r for r in csv.DictReader(f) if t0 <= float(r["t_s"]) <= t1]
    r = np.array([math.hypot(float(c["x_m"]), float(c["y_m"])) for c in rows])
    return (r - scene.cone_diameter / 2) / scene.thickness, np.array([c["mode"] for c in rows])


def weighted_median(values, weights):
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order])
    return values[order][np.searchsorted(cumulative, 0.5 * cumulative[-1])]


def side_view(axes, last, scene):
    """The last frame in a slice 0.1 m thick through the cone's axis (|y| < 0.05 m, so that what
    lies beside the cone does not show inside its profile), sheet and broken ice, with the cone's
    profile down to its neck and the shaft below."""
    t, (centres, broken) = last
    radius = scene.cone_diameter / 2
    slab = np.abs(centres[:, 1]) < 0.05
    for chosen, colour, label in ((slab & ~broken, "0.7", "sheet"), (slab & broken, "tab:red", "broken ice")):
        axes.scatter(centres[chosen, 0], centres[chosen, 2], s=0.5, c=colour, label=label, rasterized=True)
    neck = radius - scene.neck_depth / math.tan(scene.cone_angle)
    for side in (-1, 1):
        axes.plot([side * (radius + 0.05 / math.tan(scene.cone_angle)), side * neck, side * neck],
                  [0.05, -scene.neck_depth, -0.3], "b", lw=1)
    axes.axhline(0, color="c", lw=0.5)
    axes.set_xlim(-radius - 0.6, radius + 0.3)
    axes.set_ylim(-0.3, 0.05)
    axes.set_aspect("equal")
    axes.set_xlabel("x [m] (drift →)")
    axes.set_ylabel("z [m]")
    axes.set_title("t = %.2f s, the slice |y| < 0.05 m, with the cone's profile" % t, fontsize=10)
    axes.legend(fontsize=8, markerscale=8, loc="lower left")


def plot(path, rows, lengths, masses, cracks, last, scene, window):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ((a, b), (c, d)) = plt.subplots(2, 2, figsize=(13, 8))
    edges = np.concatenate([[0.5], np.geomspace(1, max(lengths.max(), 20) * 1.01, 30)])
    a.hist(lengths, bins=edges, weights=masses / masses.sum(), color="0.4")
    a.axvspan(5, 10, color="tab:orange", alpha=0.3, zorder=0, label="the study's pieces: 5 to 10 h")
    a.set_xscale("log")
    a.set_xlabel("piece length / ice thickness h")
    a.set_ylabel("fraction of the broken ice's mass")
    a.set_title("broken pieces, every frame %s" % window, fontsize=10)
    a.legend(fontsize=8, loc="upper center")
    t = np.array([r["t_s"] for r in rows])
    b.plot(t, [r["near_cone_mass_kg"] for r in rows], "o-", label="broken ice near the cone [kg]")
    b.plot(t, [r["near_cone_submerged_mass_kg"] for r in rows], "s-", label="  of it under water [kg]")
    b.plot(t, [r["near_cone_net_buoyancy_N"] for r in rows], "^-", label="its net buoyancy [N]")
    b.plot(t, [r["under_cone_mass_kg"] for r in rows], "o--", label="broken ice under the cone [kg]")
    b.plot(t, [r["under_cone_net_buoyancy_N"] for r in rows], "^--", label="  its net buoyancy [N]")
    b.set_xlabel("t [s]")
    b.set_title("rubble within one waterline diameter of the cone's axis\n(near) and within its waterline circle (under)", fontsize=10)
    b.grid(alpha=0.3)
    b.legend(fontsize=8)
    distance, mode = cracks
    edges = np.arange(math.floor(min(distance.min(), -2)), min(distance.max(), 40) + 1, 1.0)
    c.hist([distance[mode == "tension"], distance[mode != "tension"]], bins=edges, stacked=True,
           label=["in tension (+ bending)", "in shear (+ twist)"], color=["tab:blue", "tab:red"])
    c.axvspan(5, 10, color="tab:orange", alpha=0.3, zorder=0, label="5 to 10 h: the study's piece length")
    c.set_xlabel("distance of the broken bond from the cone's waterline circle / h")
    c.set_ylabel("bonds broken %s" % window)
    c.set_title("where the bonds broke (%d bonds)" % distance.size, fontsize=10)
    c.legend(fontsize=8)
    side_view(d, last, scene)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run")
    parser.add_argument("--from", dest="t0", type=float, default=0.0)
    parser.add_argument("--to", dest="t1", type=float, default=math.inf)
    parser.add_argument("-o", dest="out")
    args = parser.parse_args()
    out = args.out or args.run
    for needed in ("scene.prm", "particles.pvd"):
        if not os.path.isfile(os.path.join(args.run, needed)):
            raise SystemExit("pieces.py: %s has no %s (a run folder of floe run, with particle frames: "
                             "Run/frame interval)" % (args.run, needed))
    scene = Scene(args.run)
    run_frames = frames(args.run)
    times = [t for t, _ in run_frames]
    if not any(args.t0 <= t <= args.t1 for t in times):
        raise SystemExit("pieces.py: no particle frame of %s lies in --from %g --to %g s (its frames: %g to %g s)"
                         % (args.run, args.t0, args.t1, min(times), max(times)))
    rows, lengths, masses = [], [], []
    for t, path in run_frames:
        row, length, mass, last = analyse_frame(path, scene)
        last = (t, last)
        rows.append(dict(t_s=t, **row))
        if args.t0 <= t <= args.t1:
            lengths.append(length)
            masses.append(mass)
    with open(os.path.join(out, "pieces.csv"), "w") as f:
        f.write(",".join(rows[0]) + "\n")
        for r in rows:
            f.write(",".join("%.6g" % v for v in r.values()) + "\n")
    lengths, masses = np.concatenate(lengths), np.concatenate(masses)
    print("ice thickness h = %.4f m; %d frames from %.3f s to %g s"
          % (scene.thickness, sum(args.t0 <= r["t_s"] <= args.t1 for r in rows), args.t0, args.t1))
    print("broken pieces over those frames, weighted by mass: median length %.2f h" % weighted_median(lengths, masses))
    for low, high in LENGTH_CLASSES:
        chosen = (lengths >= low) & (lengths < high)
        print("  %4g to %4g h: %5.1f %% of the broken mass" % (low, high, 100 * masses[chosen].sum() / masses.sum()))
    print("t_s  broken_mass_kg  single_particle_fraction  near_cone: mass_kg submerged_kg net_buoyancy_N"
          "  under_cone: mass_kg net_buoyancy_N")
    for r in rows:
        print("%.3f  %.3f  %.3f  %.3f  %.3f  %.2f  %.3f  %.2f"
              % (r["t_s"], r["broken_mass_kg"], r["single_particle_mass_fraction"], r["near_cone_mass_kg"],
                 r["near_cone_submerged_mass_kg"], r["near_cone_net_buoyancy_N"], r["under_cone_mass_kg"],
                 r["under_cone_net_buoyancy_N"]))
    cracks = crack_distances(args.run, scene, args.t0, args.t1)
    print("bonds broken from %.3f s to %g s by their distance from the cone's waterline circle:" % (args.t0, args.t1))
    for low, high in CRACK_CLASSES:
        chosen = (cracks[0] >= low) & (cracks[0] < high)
        print("  %5g to %4g h: %5.1f %% (%d, %.0f %% of them in tension)"
              % (low, high, 100 * chosen.mean(), chosen.sum(), 100 * (cracks[1][chosen] == "tension").mean() if chosen.any() else 0))
    window = "from %.2f s" % args.t0 + ("" if math.isinf(args.t1) else " to %.2f s" % args.t1)
    plot(os.path.join(out, "pieces.png"), rows, lengths, masses, cracks, last, scene, window)


if __name__ == "__main__":
    main()
