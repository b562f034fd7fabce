"""How far the floating pusher's particles stand off the lattice along the drift, frame by frame.

A pushed particle's x is prescribed (it moves at the drift speed from where it was fed), so its
offset from the lattice's place is the offset it was fed with. Where the inflow copies a row's
spacing from feed to feed, the offset of a row whose spacing was once off grows at every feed.
The lattice's rows along x are offset by half a period, so the offset is taken modulo p / 2 from
the rearmost pushed particle's x (which is the lattice's place: the sheet's back at t = 0 is).

    python3 pushed_x_offset.py PERIOD_M RUN_DIR [RUN_DIR...]

prints, per frame of each run's particles/ series (its times from particles.pvd), the number of pushed particles, the largest and the rms offset [um] and how many stand
more than 1 % of the period off (the bonding limit of a pair, for touching spheres of diameter p).
"""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "report"))
from pieces import frames  # noqa: E402  (the run's particles.pvd as [(time, path)])

PUSHED = 2  # dem::Motion::pushed, as the particle frames write it


def offsets(path, period):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    out = reader.GetOutput()
    x = vtk_to_numpy(out.GetPoints().GetData())[:, 0]
    motion = vtk_to_numpy(out.GetPointData().GetArray("motion"))
    x = x[motion == PUSHED]
    half = 0.5 * period
    steps = (x - x.min()) / half
    return (steps - np.round(steps)) * half


def main():
    period = float(sys.argv[1])
    for run in sys.argv[2:]:
        print(run)
        print("  t [s]  pushed  max [um]  rms [um]  beyond 1 %")
        for t, path in frames(run):
            d = offsets(path, period)
            if d.size == 0:
                continue
            print(f"  {t:5.1f}  {d.size:6d}  {1e6 * np.abs(d).max():8.1f}  {1e6 * np.sqrt(np.mean(d * d)):8.1f}"
                  f"  {np.count_nonzero(np.abs(d) > 0.01 * period):10d}")


if __name__ == "__main__":
    main()
