# The inflow's refused pairs of one run (its refused_bonds.csv): across the window (y) against
# time, coloured by how far apart the two spheres were (distance / (R_a + R_b) - 1), pairs within
# a fed row and to the row ahead apart, over the whole width and within 60 mm of the centre
# line; below, the cumulative count.
#   refused_pairs.py RUN_FOLDER N_AT_START BATCH_SIZE OUT.png "title"
import sys, numpy as np, matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from matplotlib.colors import LogNorm
run, n0, n, out, title = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
d = np.genfromtxt(f"{run}/refused_bonds.csv", delimiter=',', names=True, dtype=None, encoding=None)
t, y, g = d['t_s'], d['y_m'], d['gap_strain']
a, b = d['particle_a'].astype(int), d['particle_b'].astype(int)
copy = lambda i: np.where(i >= n0, (i - n0) // n, -1)  # the fed copy a particle belongs to
within = copy(a) == copy(b)
missing = d['reason'] == 'missing'
fig, ax = plt.subplots(3, 1, figsize=(7.5, 8.5), sharex=True, gridspec_kw={'height_ratios': [2, 2, 1]})
norm = LogNorm(vmin=0.01, vmax=max(0.2, np.nanmax(np.abs(g)) if (~missing).any() else 0.2))
for panel in ax[:2]:
    for sel, marker, label in [(within & ~missing, 'o', 'within the fed row'), (~within & ~missing, '^', 'to the row ahead')]:
        s = panel.scatter(t[sel], 1000 * y[sel], c=np.abs(g[sel]), norm=norm, cmap='viridis', marker=marker, s=14,
                          label=label)
    if missing.any():
        panel.scatter(t[missing], 1000 * y[missing], c='C3', marker='x', s=14, label='a particle missing (left out, gone)')
    panel.set_ylabel('y of the pair [mm]')
ax[1].set_ylim(-60, 60)
ax[1].set_title('within 60 mm of the centre line', fontsize=9)
fig.colorbar(s, ax=list(ax), label='|distance / (R_a + R_b) - 1|')
ax[0].legend(loc='best', fontsize=8)
ax[2].step(t, np.arange(1, len(t) + 1), where='post', color='k')
ax[2].set_ylabel('refused (cumulative)')
ax[2].set_xlabel('t [s]')
for x in ax: x.grid(alpha=0.3)
fig.suptitle(title, fontsize=10)

fig.savefig(out, dpi=110)
