"""The cost of the Python module (docs/benchmarks.md, "Python").

1. cmcl.compress against the C++ call it wraps, on a belief saved from a run (10000 particles of
   an Env2 observer with 8 modes): per method, the median wall time of the Python call against
   exchange_bench's BM_CompressPointSet (the same compression, encoding and geometry in C++),
   each in a fresh process (what ran before in a process moves its buffers, and fox's sorts
   are sensitive to where they lie), the two taken alternately, round after round.
2. A method written in Python against the built-in one, per message: the compression time of
   thinning, of thinning written in Python (64 draws in a Python loop) and of a Python method
   that only returns its first K hypotheses (the call alone: the hypotheses to numpy, the call,
   the points back), on the same belief, and inside runs of the demo (exchanges.csv compress_ms).

usage: PYTHONPATH=build/python python3 bench/python_bench.py [--repeats N] [--rounds R]
       (run from the repository's root: it runs build/bin/exchange_bench)
"""

import json
import pathlib
import statistics
import subprocess
import sys
import time

import numpy as np

import cmcl

HERE = pathlib.Path(__file__).resolve().parent
REPEATS = int(sys.argv[sys.argv.index("--repeats") + 1]) if "--repeats" in sys.argv else 30
ROUNDS = int(sys.argv[sys.argv.index("--rounds") + 1]) if "--rounds" in sys.argv else 3
BENCH = HERE.parent / "build/bin/exchange_bench"


def thinning(particles, weights, budget, rng):
    n = len(particles)
    order = np.arange(n)
    for i in range(min(budget, n)):
        j = i + rng.integers(n - i)
        order[i], order[j] = order[j], order[i]
    return particles[order[:min(budget, n)]]


cmcl.register_method("py_thinning", thinning)
cmcl.register_method("py_first", lambda particles, weights, budget, rng: particles[:budget])

data = np.loadtxt(HERE / "data/env2_multimodal_observer.csv", delimiter=",", comments="#", skiprows=4)
points, weights = np.ascontiguousarray(data[:, :2]), np.ascontiguousarray(data[:, 3])

built_in = ["thinning", "naive", "fox", "prorok", "kmeans", "compresspp", "gmm"]
methods = built_in + ["py_thinning", "py_first"]


def time_calls(method):
    """Median wall time of REPEATS calls after 5 unmeasured ones, ms, and of the compression inside."""
    wall, inside = [], []
    for i in range(REPEATS + 5):
        start = time.perf_counter()
        message = cmcl.compress(points, weights, method=method, seed=1)
        if i >= 5:
            wall.append(1e3 * (time.perf_counter() - start))
            inside.append(message.compress_ms)
    return statistics.median(wall), statistics.median(inside)


if "--one" in sys.argv:  # a fresh process's measurement of one method
    print(json.dumps(time_calls(sys.argv[sys.argv.index("--one") + 1])))
    sys.exit(0)

wall = {m: [] for m in methods}
inside = {m: [] for m in methods}
cpp = {m: [] for m in built_in}
for _ in range(ROUNDS):
    for m in methods:
        if m in built_in:
            done = subprocess.run([BENCH, f"--benchmark_filter=BM_CompressPointSet/{m}$", "--benchmark_min_time=0.3",
                                   "--benchmark_format=json"], check=True, capture_output=True, text=True)
            cpp[m].append(json.loads(done.stdout)["benchmarks"][0]["real_time"])  # ms
        done = subprocess.run([sys.executable, __file__, "--repeats", str(REPEATS), "--one", m], check=True,
                              capture_output=True, text=True)
        w, c = json.loads(done.stdout)
        wall[m].append(w)
        inside[m].append(c)

print(f"cmcl.compress on {len(points)} points against the C++ call, medians of {ROUNDS} rounds, ms")
print("| method | C++ (BM_CompressPointSet) | cmcl.compress | Python's share |")
print("|---|---|---|---|")
for m in built_in:
    c, w = statistics.median(cpp[m]), statistics.median(wall[m])
    print(f"| {m} | {c:.3f} | {w:.3f} | {100 * (w - c) / c:+.1f} % |")

base = statistics.median(inside["thinning"])
print(f"\nPer message, over thinning's {base:.3f} ms: thinning in Python +{statistics.median(inside['py_thinning']) - base:.3f} ms, "
      f"the call alone +{statistics.median(inside['py_first']) - base:.3f} ms")

demo = HERE.parent / "scenarios/demo.yaml"
print("\nInside runs of the demo (5 messages each, seeds 1-6), compress_ms median:")
for m in ("thinning", "py_thinning", "py_first"):
    times = []
    for seed in range(1, 7):
        times += list(cmcl.run(demo, m, seed=seed).exchanges["compress_ms"])
    print(f"  {m}: {statistics.median(times):.3f} ms over {len(times)} messages")
