"""run_experiment: the CLI's sweep driver, its CSVs as numpy arrays, bit for bit."""

import os
from pathlib import Path

import numpy as np
import pytest

import rec_lambda
from rec_lambda import Table, run_experiment

TINY = """
name = "tiny"
environment.kind = "crawler"
agent = { alpha = 1.0, gamma = 0.95, lambda = [0.0, 0.9] }
exploration = { policy = ["egreedy", "vdbe-softmax"], control = "rec-local" }
run = { runs = 10, steps = 300, curve_bin = 50, seed = 3 }
"""

EPISODIC = {
    "name": "cars",
    "environment": {"kind": "two-goal-mountain-car"},
    "agent": {"alpha": 0.5, "gamma": 1.0, "lambda": 0.5},
    "exploration": {"policy": "softmax", "control": "rec-global"},
    "run": {"runs": 3, "episodes": 4},
}


@pytest.fixture
def tiny(tmp_path):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY)
    return path


def assert_tables_equal(a: Table, b: Table):
    assert a.columns == b.columns
    for name in a.columns:
        x, y = a[name], b[name]
        assert x.dtype == y.dtype, name
        if x.dtype.kind == "f":
            assert np.array_equal(x.view(np.int64), y.view(np.int64)), name  # bit for bit, NaN included
        else:
            assert np.array_equal(x, y), name


def test_arrays_equal_the_cli_csvs(tiny, tmp_path, cli):
    cli("run", tiny, "--out", tmp_path / "cli", "--runs", 9, "--set", "agent.lambda=[0, 0.5]", "--threads", 2)
    res = run_experiment(tiny, runs=9, set={"agent.lambda": [0, 0.5]}, threads=1, out=tmp_path / "py", progress=False)
    for name in ("summary", "runs", "curves", "states"):
        assert (tmp_path / "cli" / f"{name}.csv").read_bytes() == (tmp_path / "py" / f"{name}.csv").read_bytes()
        assert_tables_equal(getattr(res, name), Table.read_csv(tmp_path / "cli" / f"{name}.csv"))
    assert res.summary.n_rows == 4
    assert list(res.summary["lambda"]) == [0.0, 0.5, 0.0, 0.5]
    assert res.summary["policy"].dtype.kind == "U"


def test_episodic_dict_equals_cli(tmp_path, cli):
    import tomllib  # Python ≥ 3.11, as CI's

    res = run_experiment(EPISODIC, out=tmp_path / "py", progress=False)
    text = (tmp_path / "cars.toml")
    import json

    text.write_text(
        'name = "cars"\n[environment]\nkind = "two-goal-mountain-car"\n[agent]\nalpha = 0.5\ngamma = 1.0\nlambda = 0.5\n'
        '[exploration]\npolicy = "softmax"\ncontrol = "rec-global"\n[run]\nruns = 3\nepisodes = 4\n'
    )
    assert tomllib.loads(text.read_text()) == json.loads(json.dumps(EPISODIC))
    cli("run", text, "--out", tmp_path / "cli")
    for name in ("summary", "curves"):
        assert (tmp_path / "cli" / f"{name}.csv").read_bytes() == (tmp_path / "py" / f"{name}.csv").read_bytes()
    assert "right_goal_rate" in res.summary.columns


def test_runs_are_the_per_run_scores_the_summary_averages(tiny):
    res = run_experiment(tiny, progress=False)
    runs = res.runs
    assert runs.columns[-2:] == ["run", "mean"] and runs.n_rows == 4 * 10
    for cell in range(4):
        scores = runs["mean"][cell * 10 : (cell + 1) * 10]
        assert list(runs["run"][cell * 10 : (cell + 1) * 10]) == list(range(10))
        assert np.isclose(scores.mean(), res.summary["mean"][cell], rtol=1e-12, atol=0)
        assert np.isclose(scores.std(ddof=1) / np.sqrt(10), res.summary["sem"][cell], rtol=1e-9, atol=0)


def test_resume_and_temporary_output(tiny, tmp_path):
    first = run_experiment(tiny, out=tmp_path / "out", progress=False)
    assert first.report["resumed"] == 0 and first.out == tmp_path / "out"
    again = run_experiment(tiny, out=tmp_path / "out", progress=False)
    assert again.report["resumed"] == again.report["items"] and again.report["agent_steps"] == 0
    assert_tables_equal(first.summary, again.summary)
    temp = run_experiment(tiny, progress=False)
    assert temp.out is None
    assert_tables_equal(first.curves, temp.curves)


def test_shards_write_parts_only(tiny, tmp_path):
    res = run_experiment(tiny, out=tmp_path / "s1", shard="1/2", progress=False)
    assert not res.report["results_written"] and res.summary.n_rows == 0
    assert (tmp_path / "s1" / "parts").is_dir()


def test_progress_is_tqdm_compatible(tiny):
    bars = []

    class Bar:
        def __init__(self, total, unit=None):
            self.total, self.n, self.closed = total, 0, False
            bars.append(self)

        def update(self, n):
            self.n += n

        def close(self):
            self.closed = True

    run_experiment(tiny, progress=Bar)
    assert len(bars) == 1 and bars[0].total == 40 and bars[0].n == 40 and bars[0].closed


def test_to_pandas_and_numpy(tiny):
    res = run_experiment(tiny, progress=False)
    structured = res.summary.to_numpy()
    assert structured.dtype.names == tuple(res.summary.columns)
    pd = pytest.importorskip("pandas")
    frame = res.summary.to_pandas()
    assert isinstance(frame, pd.DataFrame) and list(frame.columns) == res.summary.columns


def test_shipped_experiment_file_runs(tmp_path):
    repo = Path(__file__).resolve().parents[2]
    res = run_experiment(repo / "experiments" / "crawler.toml", runs=2, set={"run.steps": 100, "agent.lambda": 0.9},
                         progress=False)
    assert res.summary.n_rows == 8  # 4 policies × 2 α
    assert np.all(res.summary["lambda"] == 0.9)
