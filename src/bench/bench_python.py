"""What the Python module costs over the library (docs/python.md#speed). Prints figures, times
nothing as a test. Run from the top of the repository, after the build:

  PYTHONPATH=build/python /usr/bin/python3 src/bench/bench_python.py [REPEATS]

certify: the wall time of skateproof.certify(PARAMS) (reading the file, certify, the JSON
object, its dict and the result object) against the same library calls made from C++
(load_params, certify, to_json; _core.bench_certify_library), interleaved so that both see the
same machine load; then what the module adds, timed alone (_core.bench_certify_overhead: a
finished result handed over from the worker thread and converted, median of 1000), since on a
shared machine certify's own run time varies by more than that. simulate: the 70 s Sec. V run; the arrays are views of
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
# On a shared machine the run time of certify itself varies by milliseconds: the minima (the
# runs least disturbed) and the median of the paired differences say more than the medians.
pairs = statistics.median(a - b for a, b in zip(py, lib))
print(f"certify {PARAMS}: module {mp * 1e3:.3f} ms, library {ml * 1e3:.3f} ms (medians of {n}); "
      f"minima {min(py) * 1e3:.3f} / {min(lib) * 1e3:.3f} ms: overhead {(min(py) - min(lib)) * 1e3:+.3f}"
      f" ms; median of the paired differences {pairs * 1e3:+.3f} ms")

# The addition itself, without certify's varying run time: the hand-over of a finished result
# (worker thread, GIL) and its dict, in C++; then the result object, in Python.
hand = _core.bench_certify_overhead(PARAMS, 1000)
d, code = _core.certify(None, PARAMS, 0.01, 5_000_000, 120.0, None, True, "best", None)
t0 = time.perf_counter()
for _ in range(1000):
    skateproof.CertifyResult(d, code).verdict
wrap = (time.perf_counter() - t0) / 1000
print(f"certify's addition over the library call: hand-over and dict {hand * 1e3:.3f} ms "
      f"(median of 1000), result object {wrap * 1e3:.4f} ms: {(hand + wrap) * 1e3:.3f} ms")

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
