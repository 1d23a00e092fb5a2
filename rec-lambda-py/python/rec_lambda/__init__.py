"""rec_lambda: tabular Q(λ) with replacing traces and REINFORCE exploration control.

After Tokic, Schwenker & Palm, "Meta-Learning of Exploration and Exploitation
Parameters with Replacing Eligibility Traces". The algorithms run in Rust
(the ``rec-lambda`` core); this package gives them to Python:

- :class:`Agent` — a Q(λ) agent with one of the policies ``egreedy``,
  ``softmax``, ``mbe``, ``vdbe-softmax`` and one of the controls ``fixed``,
  ``rec-local``, ``rec-global``, stepped from Python (``act``/``learn``) or
  trained whole (``train``) on a Gymnasium environment or a :class:`Task`;
- :class:`Task` — the crawling robot and the mountain cars as Rust
  environments (fast loops that release the GIL);
- Gymnasium ids ``rec_lambda/CrawlingRobot-v0``, ``rec_lambda/MountainCar-v0``,
  ``rec_lambda/MountainCarTabular-v0``, ``rec_lambda/TwoGoalMountainCar-v0``,
  ``rec_lambda/TwoGoalMountainCarTabular-v0``, registered on import;
- :func:`run_experiment` — an experiment file run by the CLI's sweep driver
  (resume, shards, result files), its ``summary.csv``, ``curves.csv`` and
  ``states.csv`` returned as columns of numpy arrays.

Bad settings raise ``ValueError`` (or ``TypeError`` for a wrong type) with the
command line's messages, e.g. ``Agent(4, 2, alpha=2, ...)`` raises
"`agent.alpha` = 2 is not allowed: use 0 < α ≤ 1".
"""

from __future__ import annotations

import csv
import os
import sys
import tempfile
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._core import CONTROLS, POLICIES, TASKS, Agent, Task

__version__: str = _core.__version__

__all__ = [
    "Agent",
    "Task",
    "Table",
    "Results",
    "run_experiment",
    "keys",
    "POLICIES",
    "CONTROLS",
    "TASKS",
]


def keys() -> str:
    """The configuration reference: every experiment key, its type, default and meaning, as Markdown."""
    return _core.keys()


class Table(Mapping[str, np.ndarray]):
    """The columns of one result file (``summary.csv``, ``runs.csv``, ``curves.csv`` or ``states.csv``).

    A read-only mapping from column name to a 1-D numpy array, in the file's
    column order. Numeric columns are float64 (int64 when every value is an
    integer written without a decimal point); the values equal the CSV's bit
    for bit (the files hold each float's shortest round-trip form). Other
    columns (environment, policy, control) are arrays of ``str``.
    """

    def __init__(self, columns: Dict[str, np.ndarray], path: Optional[Path] = None) -> None:
        self._columns = columns
        self.path = path

    @classmethod
    def read_csv(cls, path: Union[str, os.PathLike]) -> "Table":
        """Reads a CSV file written by rec-lambda into a :class:`Table`."""
        path = Path(path)
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, [])
            rows = list(reader)
        columns: Dict[str, np.ndarray] = {}
        for i, name in enumerate(header):
            columns[name] = _column([row[i] for row in rows])
        return cls(columns, path)

    def __getitem__(self, name: str) -> np.ndarray:
        return self._columns[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    @property
    def columns(self) -> List[str]:
        """The column names, in the file's order."""
        return list(self._columns)

    @property
    def n_rows(self) -> int:
        """The number of rows."""
        return len(next(iter(self._columns.values()))) if self._columns else 0

    def to_numpy(self) -> np.ndarray:
        """The table as one numpy structured array (a field per column)."""
        dtype = [(name, col.dtype) for name, col in self._columns.items()]
        out = np.empty(self.n_rows, dtype=dtype)
        for name, col in self._columns.items():
            out[name] = col
        return out

    def to_pandas(self) -> Any:
        """The table as a ``pandas.DataFrame`` (needs pandas installed)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the machine
            raise ImportError("to_pandas() needs pandas: pip install pandas") from e
        return pd.DataFrame({name: col for name, col in self._columns.items()})

    def __repr__(self) -> str:
        return f"Table({self.n_rows} rows; columns {', '.join(self._columns)})"


def _column(values: List[str]) -> np.ndarray:
    """A CSV column as int64, float64 or str, whichever holds every value exactly."""
    if not values:
        return np.array([], dtype=np.float64)
    try:
        if all(v.lstrip("-").isdigit() for v in values):
            ints = [int(v) for v in values]
            if all(-(2**63) <= i < 2**63 for i in ints):
                return np.array(ints, dtype=np.int64)
        return np.array([float(v) for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


class Results:
    """What :func:`run_experiment` returns.

    Attributes:
        summary: ``summary.csv``: one row per cell (its settings, then the
            measures over runs: mean, standard error, 95% interval, ...).
        runs: ``runs.csv``: one row per cell and run (its settings, ``run``, then the run's ``mean`` and every
            other summary metric): the per-run scores for IQM, bootstrap intervals or any test of your own.
        curves: ``curves.csv``: learning curves, one row per cell and bin.
        states: ``states.csv``: per-state end-of-run values (REC-local's μ,
            VDBE's ε), one row per cell and state; empty when no cell has any.
        report: what the run did: cells, items, resumed, threads,
            wall_time_seconds, agent_steps, agent_steps_per_second, ...
        out: the output directory, or None when it was a temporary one.
    """

    def __init__(
        self, summary: Table, runs: Table, curves: Table, states: Table, report: Dict[str, Any], out: Optional[Path]
    ):
        self.summary = summary
        self.runs = runs
        self.curves = curves
        self.states = states
        self.report = report
        self.out = out

    def __repr__(self) -> str:
        return (
            f"Results({self.report.get('name')!r}: {self.report.get('cells')} cells x {self.report.get('runs')} runs; "
            f"summary {self.summary.n_rows} rows, runs {self.runs.n_rows}, curves {self.curves.n_rows}, "
            f"states {self.states.n_rows})"
        )


class _Bar:
    """A minimal stderr progress bar, used when tqdm is not installed."""

    def __init__(self, total: int) -> None:
        self.total, self.n, self._last = total, 0, -1

    def update(self, n: int) -> None:
        self.n += n
        pct = int(100 * self.n / self.total) if self.total else 100
        if pct != self._last:
            self._last = pct
            width = 40
            fill = width * pct // 100
            sys.stderr.write(f"\r[{'#' * fill}{'.' * (width - fill)}] {self.n}/{self.total} runs")
            sys.stderr.flush()

    def close(self) -> None:
        sys.stderr.write("\n")
        sys.stderr.flush()


def _progress_callback(progress: Any) -> Optional[Callable[[str, int], None]]:
    """The callback the Rust driver calls, from ``progress``: True/False/None (auto: on in a terminal), or a
    tqdm-like class or factory called with ``total=``."""
    if progress is None:
        progress = sys.stderr.isatty()
    if progress is False:
        return None
    if progress is True:
        try:
            from tqdm.auto import tqdm as factory  # type: ignore[import-not-found]
        except ImportError:
            factory = _Bar
    else:
        factory = progress
    state: Dict[str, Any] = {}

    def callback(event: str, n: int) -> None:
        if event == "start":
            try:
                state["bar"] = factory(total=n, unit="runs")
            except TypeError:
                state["bar"] = factory(total=n)
        elif event == "runs" and "bar" in state:
            state["bar"].update(n)
        elif event == "finish" and "bar" in state:
            state.pop("bar").close()

    return callback


def run_experiment(
    experiment: Union[str, os.PathLike, Mapping[str, Any]],
    *,
    runs: Optional[int] = None,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    set: Union[Mapping[str, Any], Iterable[str], None] = None,
    out: Union[str, os.PathLike, None] = None,
    shard: Union[str, Tuple[int, int], None] = None,
    force: bool = False,
    max_memory: Union[int, str, None] = None,
    progress: Any = None,
) -> Results:
    """Runs an experiment as ``rec-lambda run`` does, and returns its results as numpy arrays.

    Args:
        experiment: the path of an experiment file (TOML, e.g. ``experiments/crawler.toml``) or a dict of the
            same settings (``{"name": ..., "environment": {"kind": "crawler"}, "agent": {...}, ...}``).
        runs: runs per cell (``--runs``, overrides ``run.runs``).
        seed: the experiment seed (``--seed``, overrides ``run.seed``).
        threads: worker threads (``--threads``); None for one per core. The results do not depend on it.
        set: overrides (``--set``): a dict ``{"agent.lambda": 0.9}`` (lists sweep:
            ``{"agent.lambda": [0, 0.5, 1]}``) or strings ``"agent.lambda=0.9"``.
        out: the output directory (``--out``): the result files are written there, finished cells are kept in
            ``out/parts`` so that the same call resumes. None: a temporary directory, removed afterwards.
        shard: only this shard's work, ``"I/N"`` or ``(I, N)`` (``--shard``); a shard writes no result files,
            so its Results are empty; combine the shards with ``rec-lambda merge``.
        force: discard rec-lambda's own results of another configuration found in ``out`` (``--force``); files
            rec-lambda did not write are never deleted.
        max_memory: the memory the run may use (``--max-memory``), in bytes or as a size such as ``"4G"``; None:
            what the system, its cgroup and ulimit leave. A run predicted to need more is refused before it starts.
        progress: a progress bar over runs: None (default) shows one when stderr is a terminal (tqdm if
            installed, else a plain one); True or False force it; or a tqdm-like class called with ``total=``.

    Returns:
        :class:`Results` with ``summary``, ``runs``, ``curves`` and ``states`` as :class:`Table` (columns as numpy
        arrays, equal to the CSV files' values) and ``report``.

    Raises:
        ValueError: an unknown key, a value out of range, a missing setting (the CLI's messages).
        TypeError: a value of the wrong type.
        OSError: the file cannot be read, or ``out`` cannot be written.
        FileExistsError: ``out`` holds files rec-lambda did not write (it is neither new, empty nor marked by
            ``rec-lambda-output.json``).
        MemoryError: the run is predicted to need more memory than it may use (the message names the estimate and
            the settings that drive it); nothing was written.
        RuntimeError: ``out`` is locked by another run, or holds results of another configuration.
    """
    if isinstance(experiment, Mapping):
        config: Any = dict(experiment)
        origin = None
    elif isinstance(experiment, (str, os.PathLike)):
        path = Path(experiment)
        config = path.read_text(encoding="utf-8")
        origin = str(experiment)
    else:
        raise TypeError(f"experiment must be a path to a TOML file or a dict of settings, found {type(experiment).__name__}")
    if set is None:
        overrides: List[Any] = []
    elif isinstance(set, Mapping):
        overrides = [(str(k), v) for k, v in set.items()]
    elif isinstance(set, str):
        overrides = [set]
    else:
        overrides = list(set)
    callback = _progress_callback(progress)
    tmp = None
    if out is None:
        tmp = tempfile.TemporaryDirectory(prefix="rec-lambda-")
        out_dir = Path(tmp.name)
    else:
        out_dir = Path(out)
    try:
        report = _core.run_experiment(
            config,
            str(out_dir),
            origin=origin,
            overrides=overrides,
            runs=runs,
            seed=seed,
            threads=threads,
            shard=shard,
            force=force,
            max_memory=max_memory,
            progress=callback,
        )
        tables = {}
        for name in ("summary", "runs", "curves", "states"):
            path = out_dir / f"{name}.csv"
            tables[name] = Table.read_csv(path) if path.exists() else Table({}, None)
            if tmp is not None:
                tables[name].path = None
        return Results(
            tables["summary"], tables["runs"], tables["curves"], tables["states"], dict(report), None if tmp else out_dir
        )
    finally:
        if tmp is not None:
            tmp.cleanup()


from . import envs as envs  # noqa: E402  (registers the Gymnasium ids)
