#!/usr/bin/env python3
"""Plan views of a run's particle frames, side by side, coloured by the depth of each centre, with
the cone's waterline circle: how a sheet splits, drifts and breaks, for a validation README.

    python3 cases/report/plan_frames.py OUT.png TITLE DIR/particles/particles_000001.vtp:0.5 ...

Each frame is FILE:TIME (the time is the frame's, in seconds, for its title). Needs VTK's python
module (Debian's python3-vtk9) and matplotlib.
"""
import vtk, sys, numpy as np
from vtk.util.numpy_support import vtk_to_numpy
import matplotlib; matplotlib.use('Agg'); import matplotlib.pyplot as plt
out, title = sys.argv[1], sys.argv[2]
frames = [a.rsplit(':', 1) for a in sys.argv[3:]]
fig, axs = plt.subplots(1, len(frames), figsize=(4.2 * len(frames), 4.4), sharey=True)
for a, (f, t) in zip(np.atleast_1d(axs), frames):
    r = vtk.vtkXMLPolyDataReader(); r.SetFileName(f); r.Update(); d = r.GetOutput()
    X = vtk_to_numpy(d.GetPoints().GetData())
    sc = a.scatter(X[:, 0], X[:, 1], s=0.2, c=X[:, 2] * 1000, cmap='viridis', vmin=-60, vmax=10, rasterized=True)
    a.add_patch(plt.Circle((0, 0), 0.1905, fill=False, color='r', lw=1, label='cone at the waterline'))
    a.set_aspect('equal'); a.set_xlim(-0.75, 0.75); a.set_ylim(-0.75, 0.75)
    a.set_title('t = %s s (%d particles)' % (t, len(X))); a.set_xlabel('x [m] (drift →)'); a.grid(alpha=0.3)
np.atleast_1d(axs)[0].set_ylabel('y [m]'); np.atleast_1d(axs)[0].legend(loc='lower left', fontsize=8)
fig.colorbar(sc, ax=axs, label='z of the centre [mm]', shrink=0.8)
fig.suptitle(title)
plt.savefig(out, dpi=110, bbox_inches='tight')
