"""cmcl.run gives what `cmcl run` gives: the same metrics, trajectories and messages, and with
an output folder the same files."""

import json

import numpy as np
import pytest

import cmcl

TIMING = {"wall_time_s", "timing_ms", "revision"}
TIMING_COLUMNS = {"compress_ms", "fuse_ms"}


def deterministic(metrics):
    return {k: v for k, v in metrics.items() if k not in TIMING}


def tum(path):
    """t, x, y and the yaw of the quaternion (x y z qx qy qz qw) per line."""
    data = np.loadtxt(path, ndmin=2)
    return np.column_stack([data[:, 0], data[:, 1], data[:, 2], 2 * np.arctan2(data[:, 6], data[:, 7])])


def same_columns(a, b, skip=()):
    assert a.columns == b.columns
    for name in a.columns:
        if name in skip:
            continue
        x, y = a[name], b[name]
        if x.dtype == object:
            assert list(x) == list(y), name
        else:
            np.testing.assert_array_equal(x, y, err_msg=name)


@pytest.fixture(scope="module")
def command_run(source, cmcl_binary, tmp_path_factory):
    import subprocess

    out = tmp_path_factory.mktemp("cli-run")
    subprocess.run([cmcl_binary, "run", source / "scenarios/demo.yaml", "--method", "compresspp", "--seed", "3",
                    "--particles", "2000", "-o", out], check=True, capture_output=True)
    return out


@pytest.fixture(scope="module")
def python_run(source, tmp_path_factory):
    out = tmp_path_factory.mktemp("py-run")
    return cmcl.run(source / "scenarios/demo.yaml", "compresspp", seed=3, particles=2000, output=out), out


def test_run_gives_the_metrics_of_the_command(command_run, python_run):
    result, _ = python_run
    expected = json.loads((command_run / "metrics.json").read_text())
    assert deterministic(result.metrics) == deterministic(expected)
    assert result.metrics["robots"]["B"]["exchanges"] > 0  # something was sent


def test_run_gives_the_trajectories_and_messages_of_the_command(command_run, python_run):
    result, _ = python_run
    assert set(result.trajectories) == {"A", "B"}
    for robot, t in result.trajectories.items():
        for kind, suffix in (("truth", "gt"), ("estimate", "est")):
            written = tum(command_run / f"{robot}_{suffix}.tum")
            assert t[kind].shape == written.shape
            np.testing.assert_allclose(t[kind][:, :3], written[:, :3], atol=6e-7)  # TUM has 6 decimals
            heading = np.angle(np.exp(1j * (t[kind][:, 3] - written[:, 3])))
            assert np.abs(heading).max() < 1e-6
    same_columns(result.exchanges, cmcl.Table.from_csv((command_run / "exchanges.csv").read_text()), skip=TIMING_COLUMNS)


def test_run_writes_the_folder_of_the_command(command_run, python_run):
    _, folder = python_run
    for name in ("A_gt.tum", "A_est.tum", "B_gt.tum", "B_est.tum", "events.log"):
        assert (folder / name).read_bytes() == (command_run / name).read_bytes(), name
    for name in ("summary.png", "first_detection.png", "scenario.yaml"):
        assert (folder / name).stat().st_size > 0, name


def test_settings_are_those_of_eval(source):
    few = cmcl.run(source / "scenarios/demo.yaml", "thinning", seed=3, particles=1000, settings={"budget": 8})
    assert set(few.exchanges["elements"]) == {8.0}
    assert set(few.exchanges["bytes"]) == {32 + 8 * 8}


def test_a_scenario_object_runs_like_its_file(source):
    scenario = cmcl.load_scenario(source / "scenarios/demo.yaml")
    assert scenario.name == "demo" and [r["name"] for r in scenario.robots] == ["A", "B"]
    assert scenario.particles == 10000
    a = cmcl.run(scenario, "mcl", particles=500)
    b = cmcl.run(scenario.file, "mcl", particles=500)
    assert deterministic(a.metrics) == deterministic(b.metrics)


def test_kld_sampling_adapts_each_filters_particle_count(source):
    plain = cmcl.run(source / "scenarios/demo.yaml", "compresspp", seed=3)
    adaptive = cmcl.run(source / "scenarios/demo.yaml", "compresspp", seed=3, settings={"compute.kld.enabled": True})
    assert plain.metrics["robots"]["A"]["particles_mean"] == plain.metrics["robots"]["A"]["particles_peak"] == 10000
    a, b = adaptive.metrics["robots"]["A"], adaptive.metrics["robots"]["B"]
    assert a["particles_mean"] < 3000  # tracking: 10000 until its first resampling, then the minimum, 500
    assert b["particles_peak"] == 10000  # delocalized: spread over the map again, the maximum until it converges
