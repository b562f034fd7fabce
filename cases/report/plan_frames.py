#!/usr/bin/env python3
"""Plan views of a run's particle frames, side by side, coloured by the depth of each centre (or,
with --broken, grey for intact particles and red for those with a broken bond), with the cone's
waterline circle: how a sheet splits, drifts and breaks, for a validation README.

    python3 cases/report/plan_frames.py OUT.png TITLE DIR/particles/particles_000001.vtp:0.5 ... \
        [--extent XMIN,XMAX,YMIN,YMAX] [--broken]

Each frame is FILE:TIME (the frame's time in seconds, for its title, or any other label). The
extent defaults to 1.5 m square round the cone. Needs VTK's python module (Debian's python3-vtk9)
and matplotlib.
"""
import vtk, sys, numpy as np
from vtk.util.numpy_support import vtk_to_numpy
import matplotlib; matplotlib.use('Agg'); import matplotlib.pyplot as plt
args = sys.argv[1:]
extent = (-0.75, 0.75, -0.75, 0.75)
if '--extent' in args:
    k = args.index('--extent'); extent = tuple(float(v) for v in args[k + 1].split(',')); del args[k:k + 2]
broken = '--broken' in args
if broken:
    args.remove('--broken')
out, title = args[0], args[1]
frames = [a.rsplit(':', 1) for a in args[2:]]
width = 4.2 * (extent[1] - extent[0]) / (extent[3] - extent[2])
fig, axs = plt.subplots(1, len(frames), figsize=(max(width, 2.5) * len(frames) + 1, 4.4), sharey=True)
for a, (f, t) in zip(np.atleast_1d(axs), frames):
    r = vtk.vtkXMLPolyDataReader(); r.SetFileName(f); r.Update(); d = r.GetOutput()
    X = vtk_to_numpy(d.GetPoints().GetData())
    if broken:
        n = vtk_to_numpy(d.GetPointData().GetArray('n_broken_bonds'))
        a.scatter(X[n == 0, 0], X[n == 0, 1], s=0.1, c='0.75', rasterized=True)
        sc = a.scatter(X[n > 0, 0], X[n > 0, 1], s=0.4, c='r', rasterized=True, label='a bond broken')
    else:
        sc = a.scatter(X[:, 0], X[:, 1], s=0.2, c=X[:, 2] * 1000, cmap='viridis', vmin=-60, vmax=10, rasterized=True)
    a.add_patch(plt.Circle((0, 0), 0.1905, fill=False, color='b' if broken else 'r', lw=1, label='cone at the waterline'))
    a.set_aspect('equal'); a.set_xlim(extent[0], extent[1]); a.set_ylim(extent[2], extent[3])
    label = 't = %s s' % t if t.replace('.', '', 1).isdigit() else t
    a.set_title('%s (%d particles)' % (label, len(X)), fontsize=9); a.set_xlabel('x [m] (drift →)'); a.grid(alpha=0.3)
np.atleast_1d(axs)[0].set_ylabel('y [m]'); np.atleast_1d(axs)[0].legend(loc='lower left', fontsize=8, markerscale=8)
if not broken:
    fig.colorbar(sc, ax=axs, label='z of the centre [mm]', shrink=0.8)
fig.suptitle(title)
plt.savefig(out, dpi=110, bbox_inches='tight')
