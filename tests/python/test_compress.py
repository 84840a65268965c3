"""cmcl.compress and cmcl.mmd give what `cmcl compress` gives: the same message bytes for every
method, the same representatives and the same MMD."""

import json

import numpy as np
import pytest

import cmcl

BUILT_IN = [m for m in cmcl.methods() if m != "mcl" and m in
            ("thinning", "naive", "fox", "prorok", "kmeans", "compresspp", "gmm")]


@pytest.fixture(scope="module")
def belief(source):
    """A belief saved from a run: an observer of Env2 with 8 modes, 10000 weighted particles."""
    data = np.loadtxt(source / "bench/data/env2_multimodal_observer.csv", delimiter=",", comments="#", skiprows=4)
    return data[:, :2], data[:, 3]


def write_points(path, points, weights):
    np.savetxt(path, np.column_stack([points, weights]), delimiter=",", fmt="%.17g", header="x,y,w", comments="")


def test_every_built_in_method_is_compared():
    assert BUILT_IN == ["thinning", "naive", "fox", "prorok", "kmeans", "compresspp", "gmm"]


@pytest.mark.parametrize("method", BUILT_IN)
@pytest.mark.parametrize("budget", [None, 16])
def test_compress_gives_the_bytes_of_the_command(method, budget, belief, run_cli, tmp_path):
    points, weights = belief
    if budget is not None and method == "naive":
        pytest.skip("naive decides its own size")
    write_points(tmp_path / "in.csv", points, weights)
    args = ["compress", tmp_path / "in.csv", "--method", method, "-o", tmp_path / "out.csv", "--seed", 7,
            "--message", tmp_path / "message.bin", "--mmd", "skip"]
    if budget is not None:
        args += ["--k", budget]
    code, out, err = run_cli(*args)
    assert code == 0, err
    summary = json.loads(out)

    message = cmcl.compress(points, weights, method=method, budget=budget, seed=7)
    assert message.bytes == (tmp_path / "message.bin").read_bytes()
    assert len(message.bytes) == summary["bytes"]
    assert message.method == method
    written = np.loadtxt(tmp_path / "out.csv", delimiter=",", skiprows=1, ndmin=2)
    assert message.points.shape == (summary["n_out"], 2)
    np.testing.assert_allclose(message.points, written[:, :2], rtol=1e-8, atol=1e-8)  # the file has 9 digits
    np.testing.assert_allclose(message.weights, written[:, 2], rtol=1e-8)
    assert message.weights.sum() == pytest.approx(1.0)


def test_compress_with_another_seed_draws_other_points(belief):
    points, weights = belief
    a = cmcl.compress(points, weights, method="thinning", seed=1)
    b = cmcl.compress(points, weights, method="thinning", seed=2)
    assert a.bytes != b.bytes and len(a.bytes) == len(b.bytes)


def test_mixture_messages_carry_their_gaussians(belief):
    points, weights = belief
    m = cmcl.compress(points, weights, method="gmm", budget=4)
    assert m.size == 4 and m.means.shape == (4, 2) and m.covariances.shape == (4, 2, 2)
    np.testing.assert_allclose(m.covariances, m.covariances.transpose(0, 2, 1))
    assert (np.linalg.eigvalsh(m.covariances) >= 0).all()


def test_mmd_is_the_commands(belief, run_cli, tmp_path):
    points, weights = belief
    points, weights = points[::4], weights[::4]  # 2500 points: the exact MMD
    write_points(tmp_path / "in.csv", points, weights)
    code, out, err = run_cli("compress", tmp_path / "in.csv", "--method", "compresspp", "-o", tmp_path / "out.csv",
                             "--mmd", "exact", "--lambda2", 2.0)
    assert code == 0, err
    message = cmcl.compress(points, weights, method="compresspp", lambda2=2.0)
    value = cmcl.mmd(message.points, points, message.weights, weights, lambda2=2.0)
    assert value == pytest.approx(json.loads(out)["mmd"], rel=1e-12, abs=1e-15)


def test_mmd_against_a_closed_form():
    # Two single points at distance d: MMD^2 = 2 - 2 exp(-d^2 / lambda2).
    d, lambda2 = 0.7, 1.5
    value = cmcl.mmd([[0.0, 0.0]], [[d, 0.0]], lambda2=lambda2)
    assert value == pytest.approx(np.sqrt(2 - 2 * np.exp(-d * d / lambda2)), rel=1e-12)
    assert cmcl.mmd([[1.0, 2.0], [3.0, 4.0]], [[3.0, 4.0], [1.0, 2.0]]) == pytest.approx(0.0, abs=1e-7)
