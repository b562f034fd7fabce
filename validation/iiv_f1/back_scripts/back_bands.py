# The back 0.25 m of a run's window in bands across y (the walls, the halves, the strip between
# the two cracks of the 2 GPa run): each band's mean velocity against the drift and its largest
# departure from it, every fifth frame from frame 25.
#   back_bands.py RUN_FOLDER [DRIFT_SPEED]
import sys, numpy as np
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

run, drift = sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 0.2
bands = [(-0.5, -0.4), (-0.4, 0.0), (0.007, 0.116), (0.116, 0.4), (0.4, 0.5)]


def frame(i):
    r = vtkXMLPolyDataReader()
    r.SetFileName(f"{run}/particles/particles_{i:06d}.vtp")
    r.Update()
    o = r.GetOutput()
    return vtk_to_numpy(o.GetPoints().GetData()), vtk_to_numpy(o.GetPointData().GetArray('velocity'))


for i in range(25, 61, 5):
    x, v = frame(i)
    back = x[:, 0].min()
    line = f"frame {i:2d}, back at x = {back:+.3f} m:"
    for lo, hi in bands:
        s = (x[:, 0] < back + 0.25) & (x[:, 1] > lo) & (x[:, 1] < hi)
        if s.any():
            off = v[s] - [drift, 0.0, 0.0]
            line += (f" y in [{lo:+.3f}, {hi:+.3f}]: vx - drift {off[:, 0].mean():+.4f}, vy {off[:, 1].mean():+.4f},"
                     f" |v - drift| max {np.linalg.norm(off, axis=1).max():.3f};")
    print(line)
