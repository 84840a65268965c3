"""A compression written in Python, evaluated beside the built-in ones (docs/python.md).

Systematic thinning: the hypotheses in the order of a grid of 0.5 m cells, row by row, and every
(N/K)-th of them from one random offset: a stratified sample, so every mode of the belief gets
its share of the K points, where thinning's K independent draws may miss a small one.

usage: PYTHONPATH=build/python python3 python/examples/budget_sweep.py OUTPUT [--quick]
"""

import sys

import numpy as np

import cmcl


def systematic_thinning(particles, weights, budget, rng):
    cells = np.floor(particles / 0.5)
    order = np.lexsort((particles[:, 0], cells[:, 0], cells[:, 1]))
    k = min(budget, len(particles))
    picks = ((rng.uniform() + np.arange(k)) * len(particles) / k).astype(int)
    return particles[order[picks]]


cmcl.register_method("systematic", systematic_thinning, summary="every (N/K)-th hypothesis in grid order")

output = sys.argv[1]
rows = cmcl.eval("paper", output, methods=["thinning", "compresspp", "systematic"], repeats=2, jobs=2,
                 quick="--quick" in sys.argv, sweep={"budget": [4, 8, 16, 64]})
table = rows if isinstance(rows, cmcl.Table) else cmcl.Table({c: rows[c].to_numpy() for c in rows.columns})
for method in ("thinning", "compresspp", "systematic"):
    for budget in (4, 8, 16, 64):
        mine = (table["method"] == method) & (table["budget"] == budget)
        print(f"{method:11s} budget {budget:3d}: success {table['success'][mine].mean():.2f} "
              f"of {mine.sum()} runs, {table['bytes_total'][mine].sum() / max(1, table['exchanges'][mine].sum()):.0f} B per message")
print(f"wrote {output}/sweep.md and {output}/pareto.png")
