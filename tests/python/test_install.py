"""After `cmake --install`, the package imports from the prefix, away from the build tree, and
draws with the media plugin installed beside it."""

import os
import pathlib
import subprocess
import sys

import pytest


def test_the_installed_package_works(source, tmp_path):
    build = os.environ.get("CMCL_BUILD_DIR")
    if not build:
        pytest.fail("CMCL_BUILD_DIR must name the build folder (tests/python/run.sh sets it)")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", prefix], check=True, capture_output=True)
    packages = list(prefix.glob("lib/python3*/*-packages"))
    assert len(packages) == 1, packages
    assert (prefix / "bin/cmcl").is_file() and (prefix / "bin/cmcl_media.so").is_file()
    script = f"""
import cmcl, numpy as np, pathlib
assert pathlib.Path(cmcl.__file__).is_relative_to({str(prefix)!r}), cmcl.__file__
m = cmcl.compress(np.random.default_rng(0).normal(size=(1000, 2)), method="kmeans")
assert m.size == 8
r = cmcl.run({str(source / "scenarios/demo.yaml")!r}, "thinning", particles=300, output={str(tmp_path / "run")!r})
assert r.metrics["robots"]["B"]["exchanges"] > 0
"""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(packages[0])
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "run/summary.png").stat().st_size > 0  # drawn by the installed plugin
