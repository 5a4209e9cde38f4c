"""Sec. V of Morin & Samson: the 70 s closed-loop run, drawn with matplotlib.

Fig. 2 (the reference frame's trajectory (x_r, y_r)), with the skateboard's own path, and the
pose errors of Fig. 3(b) under it, the chart's breakpoints dotted. Writes OUT/fig2.png.
Run from the top of the repository: python3 examples/python/fig2.py --out out/python
"""
from example_setup import parse_args  # first: sets matplotlib's Agg backend
import os
import matplotlib.pyplot as plt
import numpy as np
import skateproof

args = parse_args(__doc__)

tr = skateproof.simulate("data/scenarios/paper-section5.toml")
d, u = tr.data, tr.units
print(f"{len(tr)} samples over [0, {tr.t_final:g}] s, {tr.stats['steps']} steps")

fig, (ax, bx) = plt.subplots(2, 1, figsize=(9, 10), height_ratios=[3, 2])
ax.plot(d["x_r"], d["y_r"], color="black", lw=2, label="reference frame (x_r, y_r)")
ax.plot(d["x"], d["y"], color="tab:blue", lw=1, alpha=0.8, label="skateboard (x, y)")
ax.plot(d["x_r"][0], d["y_r"][0], "o", color="black", ms=6)
ax.annotate("t = 0", (d["x_r"][0], d["y_r"][0]), textcoords="offset points", xytext=(-40, 8),
            fontweight="bold")
ax.set_aspect("equal", adjustable="datalim")
ax.set_xlabel(f"x ({u['x_r']})")
ax.set_ylabel(f"y ({u['y_r']})")
ax.set_title("Sec. V, Fig. 2: reference frame trajectory and the skateboard's path")
ax.grid(True, alpha=0.4)
ax.legend(loc="upper left")

# At each jump the run has two rows at one t (side -1, +1): the line draws the jump vertically.
for name, color in (("gt1", "tab:blue"), ("gt2", "tab:orange"), ("gt3", "tab:green")):
    bx.plot(d["t"], d[name], color=color, lw=1.2, label=f"{name} ({u[name]})")
for t in np.unique(d["t"][d["side"] == -1]):
    bx.axvline(t, color="gray", ls=":", lw=1)
bx.set_xlabel(f"t ({u['t']})")
bx.set_ylabel("pose error g~ (m, m, rad)")
bx.set_title("Fig. 3(b): pose error in the reference frame (dotted: jumps of the chart or the mode)")
bx.grid(True, alpha=0.4)
bx.legend(loc="upper right", ncol=3)
fig.tight_layout()
path = os.path.join(args.out, "fig2.png")
fig.savefig(path, dpi=110)
print(f"wrote {path}")
print("phase     max|g~12|  max|g~3|")
for p in tr.phases:
    print(f"[{p['t0']:4.0f}, {p['t1']:4.0f})  {p['max_g12']:8.4f}  {p['max_g3']:8.4f}")
