import json, sys, matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
data = json.load(open(sys.argv[1]))
fig, ax = plt.subplots(3, 1, figsize=(7.5, 8), sharex=True)
for label, style in zip(data, ['C3-', 'C0-', 'C1-', 'C2-']):
    f = data[label]['frames']; r = data[label]['refused']
    t = [row[0] for row in f]
    ax[0].plot([x[0] for x in r], [x[1] for x in r], style, label=label)
    ax[1].semilogy(t, [max(row[2], 1e-3) for row in f], style, label=label)
    ax[2].plot(t, [row[1] for row in f], style, label=label)
ax[0].set_ylabel('fed bonds refused\n(cumulative)')
ax[1].set_ylabel('back: fastest |v - drift|\n[m/s]')
ax[2].set_ylabel('back: particles\nwith no bond')
ax[2].set_xlabel('t [s]')
for a in ax: a.grid(alpha=0.3); a.legend(loc='upper left')
fig.suptitle("The window's back (x < -1 m), soft cone (E = 0.4 GPa), 0.20 m/s:\nfloating pusher strip, pusher plate, and the plate with the fed places checked", fontsize=10)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
