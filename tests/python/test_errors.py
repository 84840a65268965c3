"""Bad arguments raise clear exceptions, with the command line's messages where it has them;
none crashes the interpreter or leaves it unusable."""

import numpy as np
import pytest

import cmcl

POINTS = np.random.default_rng(3).normal(size=(200, 2))


@pytest.mark.parametrize("points, weights, kwargs, message", [
    (POINTS[:, 0], None, {}, r"points: expected an \(N, 2\) array of points, N >= 1, got shape \(200,\)"),
    (np.zeros((0, 2)), None, {}, r"got shape \(0, 2\)"),
    ([[0.0, np.nan]], None, {}, r"points\[0, 1\]: expected a coordinate within \+-1e6 m, got nan"),
    ([[2e6, 0.0]], None, {}, r"points\[0, 0\]: expected a coordinate within"),
    ([["a", "b"]], None, {}, r"points: expected an \(N, 2\) array"),
    (POINTS, np.ones(3), {}, r"weights: expected an array of 200 weights, one per point, got shape \(3,\)"),
    (POINTS, -np.ones(200), {}, r"weights\[0\]: expected a weight >= 0"),
    (POINTS, np.zeros(200), {}, r"weights: expected weights with a finite sum > 0"),
    (POINTS, None, {"method": "zip"}, r"method: expected one of thinning naive .*, got 'zip'"),
    (POINTS, None, {"method": "mcl"}, r"method: expected one of"),
    (POINTS, None, {"method": "naive", "budget": 8}, r"budget: naive decides its own output size"),
    (POINTS, None, {"budget": 0}, r"budget: expected 1 to 1000000, got 0"),
    (POINTS, None, {"lambda2": 0.0}, r"lambda2: expected a kernel bandwidth > 0"),
])
def test_bad_compress_arguments_raise_value_errors(points, weights, kwargs, message):
    with pytest.raises(ValueError, match=message):
        cmcl.compress(points, weights, **kwargs)


def test_mmd_checks_both_sets():
    with pytest.raises(ValueError, match=r"b: expected an \(N, 2\) array"):
        cmcl.mmd(POINTS, POINTS[:, :1])
    with pytest.raises(ValueError, match=r"weights_a: expected an array of 200 weights"):
        cmcl.mmd(POINTS, POINTS, weights_a=[1.0])


def test_scenario_errors_are_the_commands(source, run_cli):
    corpus = sorted((source / "tests/data/scenarios/invalid").glob("*.yaml"))
    assert len(corpus) > 100
    for path in corpus:
        code, _, err = run_cli("scenario", "check", path)
        assert code == 2, path
        message = err.removeprefix("error: ").splitlines()[0]
        with pytest.raises(cmcl.InputError) as raised:
            cmcl.check(path)
        assert str(raised.value) == message, path
        try:
            cmcl.load_scenario(path)
        except cmcl.InputError as e:
            assert str(e) == message, path  # else the problem is one a run finds: the world's


def test_a_missing_scenario_is_an_input_error():
    with pytest.raises(cmcl.InputError, match="no-such.yaml: cannot open file"):
        cmcl.load_scenario("no-such.yaml")
    with pytest.raises(cmcl.InputError):
        cmcl.run("no-such.yaml", "mcl")


def test_usage_errors_are_the_commands(run_cli, tmp_path):
    code, _, err = run_cli("scenario", "generate", "--env", "env1", "--count", 0, "--seed", 1, "-o", tmp_path)
    assert code == 2
    with pytest.raises(cmcl.UsageError) as raised:
        cmcl.generate("env1", 0, 1, tmp_path)
    assert str(raised.value) == err.removeprefix("error: ").splitlines()[0]
    with pytest.raises(cmcl.UsageError, match="--no-such"):
        cmcl.generate("env1", 1, 1, tmp_path, no_such=3)
    with pytest.raises(cmcl.UsageError, match="unknown command 'cmcl frobnicate'"):
        cmcl.cli("frobnicate")


def test_bad_settings_name_the_key(source, tmp_path):
    with pytest.raises(cmcl.InputError, match="budget: expected an integer"):
        cmcl.run(source / "scenarios/demo.yaml", "thinning", settings={"budget": "many"})
    with pytest.raises(cmcl.InputError, match="particles"):
        cmcl.eval(source / "tests/golden/index.yaml", tmp_path / "e", methods=["mcl"], settings={"particles": -4})
    with pytest.raises(ValueError, match="method: expected one of"):
        cmcl.run(source / "scenarios/demo.yaml", "zip")
    with pytest.raises(cmcl.UsageError, match="--methods"):
        cmcl.eval(source / "tests/golden/index.yaml", tmp_path / "e", methods=["zip"])


def test_bad_registrations_are_refused():
    ok = lambda p, w, k, rng: p[:k]
    for name, message in [("", "expected 1 to 64 letters"), ("thinning", "the name of a built-in method"),
                          ("mcl", "single-robot MCL"), ("a b", "expected 1 to 64 letters")]:
        with pytest.raises(ValueError, match=message):
            cmcl.register_method(name, ok)
    with pytest.raises(ValueError, match="family: expected points or mixture, got 'cloud'"):
        cmcl.register_method("err_family", ok, family="cloud")
    with pytest.raises(TypeError, match="expected a function"):
        cmcl.register_method("err_not_callable", 42)
    cmcl.register_method("err_points", ok)
    with pytest.raises(ValueError, match="keeps its family"):
        cmcl.register_method("err_points", ok, family="mixture")


def boom(p, w, k, rng):
    raise KeyError("no such thing")


@pytest.mark.parametrize("name, function, family, message", [
    ("err_raises", boom, "points", r"method 'err_raises': KeyError: 'no such thing'"),
    ("err_shape", lambda p, w, k, rng: p[:, 0], "points", r"method 'err_shape': expected an \(K, 2\) array of points, got shape"),
    ("err_type", lambda p, w, k, rng: "points", "points", r"method 'err_shape'|method 'err_type': expected an \(K, 2\) array"),
    ("err_empty", lambda p, w, k, rng: p[:0], "points", r"method 'err_empty': returned 0 points"),
    ("err_nan", lambda p, w, k, rng: p[:k] * np.nan, "points", r"method 'err_nan': point 0 is not finite"),
    ("err_tuple", lambda p, w, k, rng: p[:k], "mixture", r"method 'err_tuple': expected a tuple \(weights, means, covariances\)"),
    ("err_asym", lambda p, w, k, rng: ([1.0], [[0.0, 0.0]], [[[1.0, 0.5], [0.0, 1.0]]]), "mixture",
     r"method 'err_asym': covariance 0 is not symmetric"),
    ("err_notpsd", lambda p, w, k, rng: ([1.0], [[0.0, 0.0]], [[[1.0, 2.0], [2.0, 1.0]]]), "mixture",
     r"method 'err_notpsd': component 0: weight below 0 or covariance not positive semi-definite"),
])
def test_a_failing_python_method_raises_a_method_error(name, function, family, message, source, tmp_path):
    cmcl.register_method(name, function, family=family)
    with pytest.raises(cmcl.MethodError, match=message):
        cmcl.compress(POINTS, method=name)
    with pytest.raises(cmcl.MethodError, match=message):
        cmcl.run(source / "scenarios/demo.yaml", name, particles=500)
    # The interpreter goes on as before.
    assert cmcl.compress(POINTS, method="thinning").size == 64


def test_a_failing_python_method_stops_a_parallel_evaluation(source, tmp_path):
    cmcl.register_method("err_in_eval", boom)
    with pytest.raises(cmcl.MethodError, match="method 'err_in_eval': KeyError"):
        cmcl.eval(source / "tests/golden/index.yaml", tmp_path / "e", methods=["err_in_eval", "thinning"], repeats=2, jobs=2,
                  settings={"particles": 500})
