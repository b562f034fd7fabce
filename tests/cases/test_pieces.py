"""cases/report/pieces.py on a synthetic run folder with one frame: a bonded sheet at the back, a
bar of ten bonded spheres at 30 degrees floating half under water beside the cone, and one sphere
under water joined to the bar by a broken bond only. The sheet is found by its back; the broken
ice is the bar and the sphere, two pieces; the bar's length is ten diameters (5.5 h, in the study's
class of 5 to 10 h) whatever its direction; the sphere is the single-particle fraction 1/11; and
the net buoyancy near the cone is g V (10 (rho_w / 2 - rho_i) + (rho_w - rho_i)), of which the bar's
is under the cone (within its waterline circle) and the sphere's beside it. Of three broken
bonds in cracks.csv, the one before --from is left out, and the two others fall one 7 h outside
the cone's waterline circle and one 1 h inside it."""
import csv
import math
import re
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk

script = sys.argv[1]
d, layers = 0.0123, 2
h = d * (1 + math.sqrt(2 / 3))
scene = """subsection Ice
  set density = 900
  set layers = %d
  set particle diameter = %g
end
subsection Structure
  set waterline diameter = 0.381
  set cone angle = 55
  set neck depth = 0.135
end
subsection Water
  set density = 1000
end
""" % (layers, d)

sheet = [(-1.0 + i * d, -0.2 + j * d, 0.0) for i in range(20) for j in range(30)]
direction = np.array([math.cos(math.pi / 6), math.sin(math.pi / 6), 0.0])
bar = [tuple(np.array([0.0, 0.0, 0.0]) + k * d * direction) for k in range(10)]
single = [(0.2, -0.05, -0.05)]
centres = np.array(sheet + bar + single)
index = {p: k for k, p in enumerate(sheet)}
lines, states = [], []
for i in range(20):
    for j in range(30):
        for di, dj in ((1, 0), (0, 1)):
            if i + di < 20 and j + dj < 30:
                lines.append((i * 30 + j, (i + di) * 30 + j + dj))
                states.append(0)
first_bar = len(sheet)
lines += [(first_bar + k, first_bar + k + 1) for k in range(9)]
states += [0] * 9
lines.append((first_bar + 9, len(centres) - 1))
states.append(1)  # broken in tension: no bond between the bar and the sphere

data = vtk.vtkPolyData()
points = vtk.vtkPoints()
points.SetData(numpy_to_vtk(centres))
data.SetPoints(points)
verts, cells = vtk.vtkCellArray(), vtk.vtkCellArray()
for k in range(len(centres)):
    verts.InsertNextCell(1, [k])
for a, b in lines:
    cells.InsertNextCell(2, [a, b])
data.SetVerts(verts)
data.SetLines(cells)
radius = numpy_to_vtk(np.full(len(centres), d / 2))
radius.SetName("radius")
data.GetPointData().AddArray(radius)
state = numpy_to_vtk(np.array([-1] * len(centres) + states, dtype=np.int8))
state.SetName("bond_state")
data.GetCellData().AddArray(state)

with tempfile.TemporaryDirectory() as run:
    with open(os.path.join(run, "scene.prm"), "w") as f:
        f.write(scene)
    os.mkdir(os.path.join(run, "particles"))
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(run, "particles", "particles_000000.vtp"))
    writer.SetInputData(data)
    writer.Write()
    with open(os.path.join(run, "particles.pvd"), "w") as f:
        f.write('<VTKFile type="Collection"><Collection>'
                '<DataSet timestep="1.5" file="particles/particles_000000.vtp"/></Collection></VTKFile>')
    with open(os.path.join(run, "cracks.csv"), "w") as f:
        f.write("t_s,x_m,y_m,z_m,mode,particle_a,particle_b\n")
        for t, x, y, mode in ((0.5, 0.1905 + 20 * h, 0.0, "tension"), (1.2, 0.1905 + 7 * h, 0.0, "tension"),
                              (1.3, 0.0, -(0.1905 - h), "shear")):
            f.write("%g,%.9g,%.9g,-0.01,%s,1,2\n" % (t, x, y, mode))
    out = subprocess.run([sys.executable, script, run, "--from", "1.0"], capture_output=True, text=True,
                         check=True).stdout
    print(out)
    classes = dict(re.findall(r"^ +(\S+ to +\S+) h: +([0-9.]+) %", out, re.M))
    with open(os.path.join(run, "pieces.csv")) as f:
        row = {k: float(v) for k, v in next(csv.DictReader(f)).items()}
    made_figure = os.path.getsize(os.path.join(run, "pieces.png")) > 0

volume = 4 / 3 * math.pi * (d / 2) ** 3
buoyancy = 9.81 * volume * (10 * (1000 / 2 - 900) + (1000 - 900))
expected = {"t_s": 1.5, "particles": len(centres), "sheet_pieces": 1, "broken_pieces": 2,
            "broken_mass_kg": 11 * 900 * volume, "single_particle_mass_fraction": 1 / 11,
            "mass_fraction_0_2_h": 1 / 11, "mass_fraction_5_10_h": 10 / 11, "longest_piece_h": 10 * d / h,
            "near_cone_mass_kg": 11 * 900 * volume, "near_cone_submerged_mass_kg": 900 * volume,
            "near_cone_net_buoyancy_N": buoyancy, "under_cone_mass_kg": 10 * 900 * volume,
            "under_cone_net_buoyancy_N": 9.81 * volume * 10 * (1000 / 2 - 900)}
wrong = {k: (row[k], v) for k, v in expected.items() if not math.isclose(row[k], v, rel_tol=1e-4)}
print("wrong (got, expected):", wrong)
cracks_right = (classes.get("-inf to    0") == "50.0" and classes.get("5 to   10") == "50.0"
                and classes.get("10 to  inf") == "0.0")
print("crack classes:", classes)
sys.exit(0 if made_figure and not wrong and cracks_right else 1)
