"""cmcl from Python: the exchange methods, scenarios, runs and evaluations of the testbed.

The package wraps the same C++ code the ``cmcl`` command runs, so a call here gives what the
command gives: the same bytes, metrics, rows and output folders, and the same error messages.
docs/python.md explains the API with a worked example.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
from dataclasses import dataclass, field
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np

from . import _cmcl
from ._cmcl import InputError, MethodError, Rng, UsageError

__all__ = [
    "InputError", "UsageError", "MethodError", "Rng", "Message", "Scenario", "RunResult", "Table",
    "compress", "mmd", "methods", "register_method", "load_scenario", "check", "generate", "run",
    "eval", "report", "cli", "revision",
]

_cmcl._set_media_plugin_dir(os.path.dirname(os.path.abspath(__file__)))

revision: str = _cmcl.revision
"""The source revision the module was built from, as results record it."""


def cli(*args: str) -> str:
    """Runs ``cmcl ARGS...`` in this process and returns what it printed on standard output.

    Errors are raised with the message the command prints: InputError and UsageError where it
    exits 2, RuntimeError for other failures.
    """
    return _cmcl.cli([str(a) for a in args])


# --- exchange methods -------------------------------------------------------------------------

@dataclass(frozen=True)
class Message:
    """A compressed belief: what one robot sends another (docs/messages.md)."""

    method: str
    size: int
    """Payload elements: points, leaves, clusters or components."""
    bytes: bytes
    """The encoded message, as sent; ``len(bytes)`` is what the network carries."""
    points: np.ndarray
    """(K, 2) representative positions, m."""
    weights: np.ndarray
    """(K,) their weights, summing to 1."""
    means: np.ndarray
    """(G, 2) means of the Gaussians of a mixture (K-means, gmm, a mixture method); else (0, 2)."""
    covariances: np.ndarray
    """(G, 2, 2) their covariances, m^2, without detection noise."""
    boxes: np.ndarray
    """(B, 5) the boxes of fox's tree: x_min, y_min, x_max, y_max, density (1/m^2)."""
    compress_ms: float
    """Wall time of the compression alone, as ``cmcl compress`` prints it (not deterministic)."""


def compress(points, weights=None, method: str = "compresspp", budget: int | None = None, seed: int = 0,
             lambda2: float = 1.0) -> Message:
    """Compresses a 2-D point set as ``cmcl compress POINTS.csv --method M --seed S --k BUDGET``.

    ``points`` is (N, 2), ``weights`` (N,) or None for equal weights. ``budget`` is the method's
    size (``--k``; its default when None). Gives the message the command writes with
    ``--message``, byte for byte.
    """
    return Message(**_cmcl.compress(points, weights, method, budget, int(seed), float(lambda2)))


def mmd(a, b, weights_a=None, weights_b=None, lambda2: float = 1.0) -> float:
    """Maximum mean discrepancy between two weighted 2-D point sets, Gaussian kernel
    exp(-|x - y|^2 / lambda2) (docs/metrics.md); weights normalised, None for equal ones."""
    return _cmcl.mmd(a, b, weights_a, weights_b, float(lambda2))


def methods() -> list[str]:
    """Every method's name, in table order: mcl, the built-in ones, then the registered ones."""
    return _cmcl.methods()


def register_method(name: str, compress: Callable, family: str = "points", summary: str = "") -> None:
    """Registers ``compress`` as the exchange method ``name``, for ``run`` and ``eval``.

    ``compress(particles, weights, budget, rng)`` gets the observer's hypotheses of the detected
    robot's position, (N, 2) after resampling, their (N,) equal weights, the budget (payload
    elements asked for; ``settings={"budget": K}`` sets it, default 64 points or 8 components)
    and ``rng``, the method's own random stream (a ``cmcl.Rng``). It returns, for
    ``family="points"``, a (K, 2) array of points, fused like thinning's; for
    ``family="mixture"``, a tuple (weights (K,), means (K, 2), covariances (K, 2, 2)), fused like
    gmm's. Draw only from ``rng`` and the results are the seed's alone. Registering a name again
    replaces its function.
    """
    if not callable(compress):
        raise TypeError(f"compress: expected a function f(particles, weights, budget, rng), got {type(compress).__name__}")
    _cmcl.register_method(name, compress, family, summary)


# --- tables -----------------------------------------------------------------------------------

# Columns of cmcl's CSV files that are text even when every value is made of digits.
_TEXT_COLUMNS = {"within_per_second", "particles_per_second", "scenario_fingerprint", "revision", "scenario", "environment", "method", "robot", "sender",
                 "receiver"}


def _column(name: str, values: list[str]) -> np.ndarray:
    if name in _TEXT_COLUMNS:
        return np.array(values, dtype=object)
    if values and all(re.fullmatch(r"-?[0-9]+", v) for v in values):
        numbers = [int(v) for v in values]
        if all(-2**63 <= n < 2**63 for n in numbers):
            return np.array(numbers, dtype=np.int64)
        if all(0 <= n < 2**64 for n in numbers):
            return np.array(numbers, dtype=np.uint64)  # seeds
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=float)
    except ValueError:
        return np.array(values, dtype=object)


class Table(dict):
    """Columns of a CSV file by name, each a numpy array: integers where every value is one (seeds
    exact), floats where every value is a number or empty (empty as NaN), text otherwise.
    ``to_pandas()`` gives a DataFrame."""

    @classmethod
    def from_csv(cls, text: str) -> "Table":
        rows = list(csv.reader(io.StringIO(text)))
        table = cls()
        if rows:
            for i, name in enumerate(rows[0]):
                table[name] = _column(name, [row[i] for row in rows[1:]])
        return table

    def __len__(self) -> int:  # rows, as a DataFrame's
        return len(next(iter(self.values()))) if dict.__len__(self) else 0

    @property
    def columns(self) -> list[str]:
        return list(self.keys())

    def to_pandas(self):
        import pandas

        return pandas.DataFrame(dict(self))


def _rows(table: Table):
    """A DataFrame where pandas is installed, else the Table."""
    try:
        import pandas  # noqa: F401
    except ImportError:
        return table
    return table.to_pandas()


# --- scenarios --------------------------------------------------------------------------------

@dataclass(frozen=True)
class Scenario:
    """A scenario file's facts (docs/scenario-format.md), as the runs read it."""

    file: str
    name: str
    environment: str
    group: str
    map_path: str
    seed: int
    duration_s: float
    steps_per_second: int
    particles: int
    robots: list
    """Per robot: name, start (x, y, theta), goals [(x, y)], filter, camera, beams."""
    fingerprint: str
    yaml: str = field(repr=False)
    """The scenario written out in full, every default stated."""


def load_scenario(path: str | os.PathLike) -> Scenario:
    """Reads a scenario file with the command line's rules; InputError names file, line and key."""
    return Scenario(**_cmcl.load_scenario(os.fspath(path)))


def check(path: str | os.PathLike) -> str:
    """``cmcl scenario check PATH``: validates the scenario with its map, starts, goals and paths as
    a run would, and returns the summary it prints; raises InputError on the first problem."""
    return cli("scenario", "check", os.fspath(path))


def _options(options: Mapping) -> list[str]:
    """Keyword arguments as command-line options: ``min_path=6`` is ``--min-path 6``, True a flag,
    a list or tuple a comma-separated value."""
    out: list[str] = []
    for key, value in options.items():
        if value is None or value is False:
            continue
        flag = "--" + key.replace("_", "-")
        if value is True:
            out.append(flag)
        elif isinstance(value, (list, tuple)):
            out += [flag, ",".join(str(v) for v in value)]
        else:
            out += [flag, str(value)]
    return out


def generate(env: str, count: int, seed: int, output: str | os.PathLike, **options) -> list[str]:
    """``cmcl scenario generate --env ENV --count N --seed S -o OUTPUT`` with ``options`` as its
    other options (``robots=3``, ``min_path=6``, ``start_box=(0, 0, 5, 5)``, ...). Returns the
    scenario files written; OUTPUT/index.yaml lists them."""
    printed = cli("scenario", "generate", "--env", env, "--count", count, "--seed", seed, "-o", os.fspath(output),
                  *_options(options))
    return printed.splitlines()


# --- runs and evaluations ---------------------------------------------------------------------

@dataclass(frozen=True)
class RunResult:
    """What one run produced."""

    metrics: dict
    """metrics.json: per robot the success, convergence, ATE, messages, ... (docs/metrics.md)."""
    trajectories: dict
    """Per robot name: {"truth": (N, 4), "estimate": (N, 4)} arrays of t, x, y, theta at 10 Hz."""
    exchanges: Table
    """exchanges.csv: one row per message, scored against the truth (docs/metrics.md)."""


def _value(v) -> str:
    return ("true" if v else "false") if isinstance(v, bool) else str(v)


def _settings(settings: Mapping | None) -> list[str]:
    return [f"{k}={_value(v)}" for k, v in (settings or {}).items()]


def _scenario_file(scenario) -> str:
    return scenario.file if isinstance(scenario, Scenario) else os.fspath(scenario)


def run(scenario, method: str = "mcl", seed: int | None = None, particles: int | None = None,
        settings: Mapping | None = None, threads: int = 1, output: str | os.PathLike | None = None) -> RunResult:
    """One run of ``scenario`` (a file or a Scenario) with every robot's filter in the loop and
    ``method`` exchanging, as ``cmcl run``: the same metrics for the same seed.

    ``settings`` are those of ``cmcl eval --set`` ({"budget": 16, "particles": 2000,
    "channel.drop_probability": 0.2, ...}); ``output``, when given, receives the run folder
    ``cmcl run`` writes.
    """
    out = _cmcl.run(_scenario_file(scenario), method, seed, particles, _settings(settings), int(threads),
                    None if output is None else os.fspath(output))
    return RunResult(json.loads(out["metrics"]), out["trajectories"], Table.from_csv(out["exchanges"]))


def eval(suite: str | os.PathLike, output: str | os.PathLike, methods: str | Sequence[str] = "all", repeats: int = 5,
         jobs: int | None = None, threads: int = 1, quick: bool = False, settings: Mapping | None = None,
         sweep: Mapping[str, Iterable] | None = None, shard: str | None = None):
    """``cmcl eval --suite SUITE -o OUTPUT ...``: every scenario x method x repeat (x sweep point),
    written to OUTPUT exactly as the command writes it (results.csv, exchanges.csv, tables,
    figures). Returns the rows of OUTPUT/results.csv, a pandas DataFrame where pandas is
    installed, else a Table.

    ``settings`` are ``--set KEY=VALUE``, ``sweep`` ``--sweep KEY=V1,V2,...`` ({"budget": [8, 16,
    64]}). Methods registered from Python take part like built-in ones, also with ``jobs`` > 1:
    the filters run in parallel, the Python functions one at a time (they hold the interpreter's
    lock).
    """
    args = ["eval", "--suite", os.fspath(suite), "-o", os.fspath(output), "--repeats", str(repeats),
            "--threads", str(threads), "--methods", methods if isinstance(methods, str) else ",".join(methods)]
    if jobs is not None:
        args += ["--jobs", str(jobs)]
    if quick:
        args.append("--quick")
    if shard is not None:
        args += ["--shard", shard]
    for s in _settings(settings):
        args += ["--set", s]
    for key, values in (sweep or {}).items():
        args += ["--sweep", f"{key}=" + ",".join(_value(v) for v in values)]
    cli(*args)
    with open(os.path.join(os.fspath(output), "results.csv"), encoding="utf-8") as f:
        return _rows(Table.from_csv(f.read()))


def report(directory: str | os.PathLike) -> str:
    """``cmcl report DIR``: draws an evaluation's tables and figures again from its results.csv."""
    return cli("report", os.fspath(directory))
