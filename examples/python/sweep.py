"""A parameter sweep: certify 100 parameter sets in a loop, keep the margins in numpy arrays.

The sets vary eps3 and eps4 around the paper's Sec. V set (a dict per set, the keys of a
parameter file); each certify call proves hypotheses 1-2 of Prop. 4.1 or refutes them with a
witness. Writes OUT/sweep.png (the proven margin min |det H_g_bar| over (eps3/eps1, eps4)).
Run from the top of the repository: python3 examples/python/sweep.py --out out/python
"""
from example_setup import parse_args  # first: sets matplotlib's Agg backend
import os
import time
import tomllib
import matplotlib.pyplot as plt
import numpy as np
import skateproof

args = parse_args(__doc__)

with open("data/params/paper-section5.toml", "rb") as f:
    base = tomllib.load(f)

eps3 = np.linspace(0.1, 1.0, 10)
eps4 = np.linspace(0.2, 2.0, 10)
verdict = np.empty((10, 10), dtype="U10")
margin = np.full((10, 10), np.nan)
t0 = time.monotonic()
for i, e3 in enumerate(eps3):
    for j, e4 in enumerate(eps4):
        p = {**base, "transverse": {**base["transverse"], "eps3": float(e3), "eps4": float(e4)}}
        r = skateproof.certify(p, tolerance=0.05, constants=False, max_boxes=200_000)
        verdict[i, j] = r.verdict
        if r.verdict == "certified":
            margin[i, j] = r.det_Hg["min_abs_lower"]
secs = time.monotonic() - t0
n = {v: int(np.sum(verdict == v)) for v in ("certified", "violated", "undecided")}
print(f"100 sets in {secs:.1f} s: {n['certified']} certified, {n['violated']} violated, "
      f"{n['undecided']} undecided")
assert verdict.size == 100 and n["certified"] > 0 and n["violated"] > 0

# One cell per set: colour = log10 of the proven margin; violated and undecided sets marked.
fig, ax = plt.subplots(figsize=(8.5, 6))
eps1 = base["transverse"]["eps1"]
x, y = eps3 / eps1, eps4
dx, dy = x[1] - x[0], y[1] - y[0]
edges_x = np.append(x - dx / 2, x[-1] + dx / 2)
edges_y = np.append(y - dy / 2, y[-1] + dy / 2)
mesh = ax.pcolormesh(edges_x, edges_y, np.log10(margin).T, cmap="viridis", shading="flat")
fig.colorbar(mesh, ax=ax, label="log10 of the proven min |det H_g_bar| (lower bound)")
for (i, j), v in np.ndenumerate(verdict):
    if v != "certified":
        ax.add_patch(plt.Rectangle((edges_x[i], edges_y[j]), dx, dy,
                                   color="#fb6a4a" if v == "violated" else "#bdbdbd"))
        ax.text(x[i], y[j], "V" if v == "violated" else "?", ha="center", va="center",
                fontsize=9)
ax.axvline(4 / 3, color="white", ls="--", lw=1.5)
ax.text(4 / 3 + 0.05, y[-1], "ε3/ε1 = 4/3", color="black", va="center", fontsize=9,
        bbox=dict(fc="white", ec="none", alpha=0.8))
ax.set_xlabel("ε3/ε1")
ax.set_ylabel("ε4")
ax.set_title("certify over 100 sets around Sec. V (ε1 = 0.15, ε2 = 2)\n"
             f"{n['certified']} certified, {n['violated']} violated (V, red), "
             f"{n['undecided']} undecided (?, grey)")
fig.tight_layout()
path = os.path.join(args.out, "sweep.png")
fig.savefig(path, dpi=110)
print(f"wrote {path}")
