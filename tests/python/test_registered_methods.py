"""Methods written in Python: registered, they run in cmcl.run and cmcl.eval like built-in ones,
deterministically from the seed, also on parallel workers."""

import numpy as np
import pytest

import cmcl

COMPARED_OUT = {"method", "wall_s", "revision", "compress_ms_median", "fuse_ms_median", "update_ms_median",
                "compress_ms_total", "fuse_ms_total", "update_ms_total"}


def thinning(particles, weights, budget, rng):
    """Standard thinning as the built-in one draws it: a partial Fisher-Yates shuffle."""
    n = len(particles)
    order = np.arange(n)
    for i in range(min(budget, n)):
        j = i + rng.integers(n - i)
        order[i], order[j] = order[j], order[i]
    return particles[order[:min(budget, n)]]


def one_gaussian(particles, weights, budget, rng):
    """The whole belief as one Gaussian: its weighted mean and covariance."""
    mean = np.average(particles, axis=0, weights=weights)
    return np.array([1.0]), mean[None, :], np.cov(particles.T, aweights=weights)[None, :, :]


def jittered_points(particles, weights, budget, rng):
    """Random points near random particles: depends on its stream alone."""
    picks = [rng.integers(len(particles)) for _ in range(budget)]
    return particles[picks] + 0.05 * rng.standard_normal(2 * budget).reshape(budget, 2)


cmcl.register_method("py_thinning", thinning)
cmcl.register_method("py_gaussian", one_gaussian, family="mixture", summary="one Gaussian")
cmcl.register_method("py_jitter", jittered_points)


def rows_by_key(table, methods_as=None):
    rows = {}
    for i in range(len(table["scenario"])):
        method = table["method"][i] if methods_as is None else methods_as.get(table["method"][i], table["method"][i])
        key = (table["scenario"][i], method, table["repeat"][i], table["robot"][i])
        rows[key] = {c: table[c][i] for c in table.columns if c not in COMPARED_OUT}
    return rows


def equal_rows(a, b):
    assert a.keys() == b.keys()
    for key in a:
        for column, x in a[key].items():
            y = b[key][column]
            same = (x == y) or (isinstance(x, float) and np.isnan(x) and np.isnan(y))
            assert same, (key, column, x, y)


@pytest.fixture(scope="module")
def suite(source):
    return source / "tests/golden/index.yaml"


def table(rows):
    return rows if isinstance(rows, cmcl.Table) else cmcl.Table({c: rows[c].to_numpy() for c in rows.columns})


def test_registered_methods_are_methods():
    names = cmcl.methods()
    mine = [names.index(n) for n in ("py_thinning", "py_gaussian", "py_jitter")]
    assert mine == sorted(mine) and mine[0] > names.index("gmm")  # after the built-in ones, in their order
    m = cmcl.compress(np.random.default_rng(0).normal(size=(500, 2)), method="py_gaussian")
    assert m.size == 1 and len(m.bytes) == 32 + 24


def test_thinning_written_in_python_gives_the_rows_of_the_built_in_one(suite, tmp_path):
    returned = cmcl.eval(suite, tmp_path / "eval", methods=["thinning", "py_thinning"], repeats=2, jobs=2,
                         settings={"particles": 2000})
    try:
        import pandas
        assert isinstance(returned, pandas.DataFrame)
    except ImportError:
        assert isinstance(returned, cmcl.Table)
    rows = table(returned)
    built_in = {k: v for k, v in rows_by_key(rows).items() if k[1] == "thinning"}
    python = {(k[0], "thinning", k[2], k[3]): v for k, v in rows_by_key(rows).items() if k[1] == "py_thinning"}
    assert len(built_in) == 4  # two scenarios, two repeats, robot B
    equal_rows(python, built_in)
    assert (tmp_path / "eval/table.md").read_text().count("py_thinning") >= 1
    # The rows are the file's: seeds to the bit, the per-second curve as text.
    text = (tmp_path / "eval/results.csv").read_text().splitlines()
    header = text[0].split(",")
    first = dict(zip(header, text[1].split(",")))
    assert str(rows["seed"][0]) == first["seed"] and rows["within_per_second"][0] == first["within_per_second"]


def test_python_methods_give_the_same_rows_twice_on_two_workers(suite, tmp_path):
    kwargs = dict(methods=["py_gaussian", "py_jitter", "compresspp"], repeats=1, jobs=2,
                  settings={"particles": 2000}, sweep={"budget": [4, 32]})
    first = table(cmcl.eval(suite, tmp_path / "a", **kwargs))
    second = table(cmcl.eval(suite, tmp_path / "b", **kwargs))
    assert len(first) == 2 * 3 * 2
    equal_rows(rows_by_key(first), rows_by_key(second))
    assert (tmp_path / "a/pareto.png").stat().st_size > 0
    # The budget reached the function: 4 and 32 points for py_jitter, 1 component for py_gaussian.
    jitter = first["elements_per_message"][first["method"] == "py_jitter"]
    assert sorted(set(jitter)) == [4.0, 32.0]
    assert set(first["elements_per_message"][first["method"] == "py_gaussian"]) == {1.0}


def test_a_run_with_a_python_method_is_deterministic(source):
    a = cmcl.run(source / "scenarios/demo.yaml", "py_jitter", seed=9, particles=1000)
    b = cmcl.run(source / "scenarios/demo.yaml", "py_jitter", seed=9, particles=1000)
    c = cmcl.run(source / "scenarios/demo.yaml", "py_jitter", seed=10, particles=1000)
    strip = lambda r: {k: v for k, v in r.metrics.items() if k not in ("wall_time_s", "timing_ms")}
    assert strip(a) == strip(b)
    assert strip(a) != strip(c)
