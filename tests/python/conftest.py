"""Fixtures of the Python tests (docs/python.md): the cmcl executable to compare with and the
project's folders. tests/python/run.sh sets CMCL_BINARY and puts the built package on the path."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def source() -> pathlib.Path:
    return SOURCE


@pytest.fixture(scope="session")
def cmcl_binary() -> str:
    binary = os.environ.get("CMCL_BINARY")
    if not binary:
        pytest.fail("CMCL_BINARY must name the cmcl executable (tests/python/run.sh sets it)")
    return binary


@pytest.fixture(scope="session")
def run_cli(cmcl_binary):
    """Runs the executable; returns (exit code, stdout, stderr)."""

    def run(*args):
        done = subprocess.run([cmcl_binary, *map(str, args)], capture_output=True, text=True, check=False)
        return done.returncode, done.stdout, done.stderr

    return run
