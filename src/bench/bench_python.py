"""What the Python module costs over the library (docs/python.md#speed). Prints figures, times
nothing as a test. Run from the top of the repository, after the build:

  PYTHONPATH=build/python /usr/bin/python3 src/bench/bench_python.py [REPEATS]

certify: the median wall time of skateproof.certify(PARAMS) (reading the file, certify, the
JSON object, its dict and the result object) against the median of the same library calls
made from C++ (load_params, certify, to_json; _core.bench_certify_library), interleaved so
that both see the same machine load. simulate: the 70 s Sec. V run; the arrays are views of
the run's samples (no copy per sample), so the module adds the time of building views.
"""
import statistics
import sys
import time

import numpy as np

import skateproof
from skateproof import _core

PARAMS = "data/params/paper-section5.toml"
SCEN = "data/scenarios/paper-section5.toml"
n = int(sys.argv[1]) if len(sys.argv) > 1 else 30

skateproof.certify(PARAMS)  # warm up (page cache, TBB's threads)
py, lib = [], []
for _ in range(n):
    t0 = time.perf_counter()
    skateproof.certify(PARAMS).verdict
    py.append(time.perf_counter() - t0)
    lib.append(_core.bench_certify_library(PARAMS, 1))
mp, ml = statistics.median(py), statistics.median(lib)
print(f"certify {PARAMS}: module {mp * 1e3:.3f} ms, library {ml * 1e3:.3f} ms, "
      f"overhead {(mp - ml) * 1e3:+.3f} ms (median of {n})")

t0 = time.perf_counter()
tr = skateproof.simulate(SCEN)
total = time.perf_counter() - t0
t0 = time.perf_counter()
for _ in range(1000):
    skateproof.Trajectory(tr._core)
views = (time.perf_counter() - t0) / 1000
print(f"simulate {SCEN}: {len(tr)} samples x {len(tr.data.dtype.names)} columns, "
      f"{total:.3f} s in all, integration {tr.stats['seconds']:.3f} s; the arrays: views "
      f"(owndata {tr.data.flags.owndata}, stride {tr.t.strides[0]} bytes = one sample), built in "
      f"{views * 1e6:.0f} us, independent of the run's length")
assert not tr.data.flags.owndata and np.shares_memory(tr.state, tr.data)
