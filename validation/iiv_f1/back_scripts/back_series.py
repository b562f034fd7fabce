# Per frame, the window's back (x < -1 m): particles with no intact bond, the fastest speed
# relative to the drift, the fastest spin; and the inflow's refused bonds from the log.
import sys, re, json, numpy as np, vtk
from vtk.util.numpy_support import vtk_to_numpy
sys.path.insert(0, 'cases/report')
from pieces import frames
out = {}
for label, folder in zip(sys.argv[1::2], sys.argv[2::2]):
    rows = []
    for t, path in frames(folder):
        r = vtk.vtkXMLPolyDataReader(); r.SetFileName(path); r.Update(); d = r.GetOutput()
        X = vtk_to_numpy(d.GetPoints().GetData()).astype(float)
        V = vtk_to_numpy(d.GetPointData().GetArray('velocity')).astype(float)
        W = vtk_to_numpy(d.GetPointData().GetArray('angular_velocity')).astype(float)
        lines = vtk_to_numpy(d.GetLines().GetConnectivityArray()).reshape(-1, 2)
        st = vtk_to_numpy(d.GetCellData().GetArray('bond_state'))[d.GetNumberOfVerts():]
        nb = np.bincount(lines[st == 0].ravel(), minlength=len(X))
        sel = X[:, 0] < -1.0
        rel = np.linalg.norm(V[sel] - np.array([0.2, 0, 0]), axis=1)
        rows.append([t, int((sel & (nb == 0)).sum()), float(rel.max()), float(np.linalg.norm(W[sel], axis=1).max())])
    refused = [(float(m.group(1)), int(m.group(2))) for m in
               re.finditer(r"t = ([0-9.]+) s .*?inflow bonds refused (\d+)", open(folder + '.log').read())]
    out[label] = {'frames': rows, 'refused': refused}
json.dump(out, open(sys.argv[-1] if len(sys.argv) % 2 == 0 else 'back_series.json', 'w'))
