"""The certified transversality map of a 2-D parameter slice, drawn with matplotlib.

Every cell's colour is proven for every parameter in it: green, det H_g_bar != 0 on T^2 for every
eta_bar, mu and sign; red, det H_g_bar vanishes somewhere for every parameter; grey, undecided.
The black curve is the boundary of the sufficient condition (38). Writes OUT/<slice>-map.png.
Run from the top of the repository:
  python3 examples/python/transversality_map.py --out out/python [--slice data/slices/small.toml]
"""
from example_setup import parse_args  # first: sets matplotlib's Agg backend
import os
import matplotlib.pyplot as plt
from matplotlib.collections import PatchCollection
from matplotlib.patches import Patch, Rectangle
import numpy as np
import skateproof

args = parse_args(__doc__, ("--slice", "data/slices/paper-neighbourhood.toml", "slice file"))

m = skateproof.map(args.slice, progress=None)
info = m.info
colours = {"transverse": "#74c476", "not_transverse": "#fb6a4a", "undecided": "#bdbdbd"}
counts = {s: int(np.sum(m["status"] == s)) for s in colours}
print(f"{len(m)} cells: " + ", ".join(f"{n} {s}" for s, n in counts.items()))

fig, ax = plt.subplots(figsize=(9, 7))
rects = [Rectangle((c["x_lo"], c["y_lo"]), c["x_hi"] - c["x_lo"], c["y_hi"] - c["y_lo"])
         for c in m]
ax.add_collection(PatchCollection(rects, facecolor=[colours[s] for s in m["status"]],
                                  edgecolor="none", linewidth=0))

# Condition (38) on the slice's axes, sampled on a fine grid (a sufficient condition only).
eps = dict(zip(("eps1", "eps2", "eps3", "eps4"), info["eps"]))


def axis_values(name, v):
    """The eps the axis sets, from its value (a plain eps or a ratio eps_num/eps_den)."""
    if "/" in name:
        num, den = name.split("/")
        return num, v * eps[den]
    return name, v


(x0, x1), (y0, y1) = info["x_range"], info["y_range"]
X, Y = np.meshgrid(np.linspace(x0, x1, 400), np.linspace(y0, y1, 400))
e = {k: np.full_like(X, v) for k, v in eps.items()}
kx, vx = axis_values(info["x"], X)
ky, vy = axis_values(info["y"], Y)
e[kx], e[ky] = vx, vy
with np.errstate(divide="ignore", invalid="ignore"):
    a1, a2, a3, a4 = (np.abs(e[k]) for k in ("eps1", "eps2", "eps3", "eps4"))
    den = 2 * (3 / a1 - 4 / a3)
    c38 = (a3 > 4 / 3 * a1) & (den > 0) & (a4 > a2 / den)
ax.contour(X, Y, c38.astype(float), levels=[0.5], colors="black", linewidths=2)
if "mark" in info:
    ax.plot(*info["mark"], marker="*", ms=16, color="#08519c", mec="white")

ax.set_xlim(x0, x1)
ax.set_ylim(y0, y1)
ax.set_xlabel(info["x"].replace("eps", "ε"))
ax.set_ylabel(info["y"].replace("eps", "ε"))
fixed = ", ".join(f"{k.replace('eps', 'ε')} = {v:g}" for k, v in eps.items()
                  if k not in (kx, ky))
ax.set_title(f"Certified transversality map ({fixed}, μ ∈ {set(info['mu'])})")
handles = [Patch(color=colours[s], label=f"{s.replace('_', ' ')} ({counts[s]} cells)")
           for s in colours]
handles.append(plt.Line2D([], [], color="black", lw=2, label="boundary of condition (38)"))
if "mark" in info:
    handles.append(plt.Line2D([], [], color="#08519c", marker="*", ls="", ms=12,
                              label=info["mark_label"]))
ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1), borderaxespad=0)
fig.tight_layout()
stem = os.path.splitext(os.path.basename(args.slice))[0]
path = os.path.join(args.out, f"{stem}-map.png")
fig.savefig(path, dpi=110)
print(f"wrote {path}")
