"""Bad input raises ValueError/TypeError with the CLI's messages; nothing crashes."""

import gymnasium as gym
import numpy as np
import pytest

import rec_lambda
from rec_lambda import Agent, Task, run_experiment

OK = dict(alpha=0.5, gamma=1.0, lambda_=0.9, policy="egreedy", control="fixed", value=0.1)


def agent(**kw):
    return Agent(4, 2, **{**OK, **kw})


@pytest.mark.parametrize(
    "kw,exc,message",
    [
        (dict(alpha=1.5), ValueError, "`agent.alpha` = 1.5 is not allowed: use 0 < alpha ≤ 1"),
        (dict(alpha=0), ValueError, "agent.alpha"),
        (dict(gamma=-1), ValueError, "agent.gamma"),
        (dict(lambda_=2.0), ValueError, "agent.lambda"),
        (dict(alpha="0.5"), TypeError, "`agent.alpha` must be a number, found a string"),
        (dict(alpha=[0.1, 0.5]), TypeError, "`agent.alpha` must be a single value"),
        (dict(policy="greedy"), ValueError, "use one of egreedy, softmax, mbe, vdbe-softmax"),
        (dict(control="rec"), ValueError, "use one of fixed, rec-local, rec-global"),
        (dict(policy=3), TypeError, "`exploration.policy` must be"),
        (dict(value=1.5), ValueError, "exploration.value"),
        (dict(policy="softmax", value=0.0), ValueError, "exploration.value"),
        (dict(value=None), ValueError, "missing setting `exploration.value`"),
        (dict(rec={"sigma_init": 0.3}), ValueError, "`rec.sigma_init` is set but no cell uses it"),
        (dict(control="rec-local", value=None, rec={"sigma_inti": 0.3}), ValueError, "unknown setting `rec.sigma_inti`"),
        (dict(control="rec-local", value=None, rec=[1]), TypeError, "rec must be a dict"),
        (dict(trace_threshold=0), ValueError, "trace_threshold"),
        (dict(zero_other_traces="yes"), TypeError, "agent.zero_other_traces"),
        (dict(seed=-1), ValueError, "seed = -1"),
        (dict(seed=1.5), TypeError, "seed must be an integer"),
    ],
)
def test_bad_settings(kw, exc, message):
    kw = {**OK, **kw}
    if kw.get("value") is None:
        kw.pop("value")
    with pytest.raises(exc) as info:
        Agent(4, 2, **kw)
    assert message in str(info.value)


@pytest.mark.parametrize("n,exc", [(0, ValueError), (-3, ValueError), (2.5, TypeError), ("4", TypeError), (True, TypeError)])
def test_bad_sizes(n, exc):
    with pytest.raises(exc):
        Agent(n, 2, **OK)
    with pytest.raises(exc):
        Agent(4, n, **OK)


def test_too_large_a_table():
    with pytest.raises(ValueError):
        Agent(2**40, 2**30, **OK)


def test_unknown_keyword():
    with pytest.raises(TypeError):
        Agent(4, 2, **OK, lambda_decay=1)


def test_states_and_actions_out_of_range():
    a = agent()
    for bad in (4, -1, 10**30):
        with pytest.raises(ValueError, match="state"):
            a.act(bad)
    with pytest.raises(TypeError):
        a.act("0")
    with pytest.raises(TypeError):
        a.act(1.0)
    assert a.act(np.int64(3)) in (0, 1)
    with pytest.raises(ValueError, match="action = 2 is out of range"):
        a.learn(3, 2, 0.0, 0, False)
    with pytest.raises(ValueError, match="next_state = 4 is out of range"):
        a.learn(3, 0, 0.0, 4, False)
    with pytest.raises(ValueError, match="after act\\(3\\)"):
        a.learn(2, 0, 0.0, 1, False)
    with pytest.raises(ValueError, match="rewards must be finite"):
        a.learn(3, 0, float("nan"), 1, False)
    a.learn(3, 0, 1.0, 1, False)
    with pytest.raises(ValueError, match="learn without act"):
        a.learn(1, 0, 1.0, 2, False)
    with pytest.raises(TypeError):
        a.learn(1, 0, "1.0", 2, False)


def test_train_arguments():
    a = agent()
    env = gym.make("CliffWalking-v1")
    with pytest.raises(ValueError, match="exactly one of"):
        a.train(env)
    with pytest.raises(ValueError, match="exactly one of"):
        a.train(env, episodes=1, steps=3)
    with pytest.raises(ValueError, match="episodes = 0"):
        a.train(env, episodes=0)
    with pytest.raises(ValueError, match="observation = 36 is out of range"):
        a.train(env, episodes=1)  # CliffWalking starts in state 36 ≥ 4 states
    with pytest.raises(TypeError, match="not a state index"):
        Agent(400, 3, **OK).train(gym.make("MountainCar-v0"), episodes=1)
    with pytest.raises(TypeError, match="Gymnasium environment"):
        a.train(object(), episodes=1)
    with pytest.raises(ValueError, match="the task has 25 states"):
        a.train(Task("crawler"), steps=10)
    crawler = Agent(25, 4, **OK)
    with pytest.raises(ValueError, match="continuing task"):
        crawler.train(Task("crawler"), episodes=1)


def test_python_exceptions_in_env_propagate():
    class Broken(gym.Env):
        observation_space = gym.spaces.Discrete(4)
        action_space = gym.spaces.Discrete(2)

        def reset(self, *, seed=None, options=None):
            return 0, {}

        def step(self, action):
            raise KeyError("broken step")

    with pytest.raises(KeyError, match="broken step"):
        agent().train(Broken(), episodes=1)


def test_task_errors():
    with pytest.raises(ValueError, match="use one of"):
        Task("moon-lander")
    with pytest.raises(TypeError):
        Task(3)
    with pytest.raises(ValueError, match="reward_noise_sd"):
        Task("crawler", reward_noise_sd=-1.0)
    with pytest.raises(ValueError, match="unknown setting `environment.bogus`"):
        Task("crawler", bogus=1)
    with pytest.raises(ValueError, match="bins"):
        Task("mountain-car", bins=[0, 20])
    t = Task("mountain-car")
    with pytest.raises(ValueError, match="step before reset"):
        t.step(0)
    t.reset()
    with pytest.raises(ValueError, match="action = 3 is out of range"):
        t.step(3)


def test_experiment_errors(tmp_path):
    base = {
        "name": "x",
        "environment": {"kind": "crawler"},
        "agent": {"alpha": 0.5, "gamma": 0.9, "lambda": 0.5},
        "exploration": {"policy": "egreedy", "control": "fixed", "value": 0.1},
        "run": {"runs": 2, "steps": 10},
    }
    with pytest.raises(ValueError, match="unknown setting `agent.lamda`"):
        run_experiment(base, set={"agent.lamda": 0.9}, progress=False)
    with pytest.raises(ValueError, match="`agent.lambda` = 2"):
        run_experiment(base, set={"agent.lambda": 2}, progress=False)
    with pytest.raises(ValueError, match="--set lambda"):
        run_experiment(base, set=["lambda"], progress=False)
    with pytest.raises(TypeError, match="`agent.alpha` must be a number"):
        run_experiment(base, set={"agent.alpha": "high"}, progress=False)
    with pytest.raises(ValueError, match="rec-global"):
        run_experiment(base, set={"exploration.control": "rec-global", "exploration.value": 0.1}, progress=False)
    with pytest.raises(ValueError, match="threads = 0"):
        run_experiment(base, threads=0, progress=False)
    with pytest.raises(ValueError, match="shard"):
        run_experiment(base, shard="3/2", progress=False)
    bad = tmp_path / "bad.toml"
    bad.write_text("name = \n")
    with pytest.raises(ValueError, match="bad.toml: not valid TOML"):
        run_experiment(bad, progress=False)
    with pytest.raises(FileNotFoundError):
        run_experiment(tmp_path / "missing.toml", progress=False)
    with pytest.raises(TypeError):
        run_experiment(42, progress=False)


# A valid experiment of one small cell, for the size limits below.
TINY_EXPERIMENT = {
    "name": "x",
    "environment": {"kind": "crawler"},
    "agent": {"alpha": 0.5, "gamma": 0.9, "lambda": 0.5},
    "exploration": {"policy": "egreedy", "control": "fixed", "value": 0.1},
    "run": {"runs": 2, "steps": 10},
}


@pytest.mark.parametrize("runs", [10**12, 2**63 - 1])
def test_more_runs_than_a_cell_can_hold(tmp_path, runs):
    # 10**12 runs killed the interpreter (a 2 TB allocation), 2**63 - 1
    # raised a PanicException, which `except Exception` does not catch.
    out = tmp_path / "out"
    with pytest.raises(ValueError, match=f"`run.runs` = {runs} is not allowed: use at most 1000000 runs per cell"):
        run_experiment(TINY_EXPERIMENT, runs=runs, out=out, progress=False)
    assert not out.exists()


@pytest.mark.parametrize("shard", ["1/18446744073709551615", (1, 2**64 - 1), (1, 10001)])
def test_more_shards_than_the_most(tmp_path, shard):
    # --shard 1/18446744073709551615 spun for ever planning the work.
    with pytest.raises(ValueError, match="1 ≤ I ≤ N ≤ 10000"):
        run_experiment(TINY_EXPERIMENT, shard=shard, out=tmp_path / "out", progress=False)


@pytest.mark.parametrize("where", ["root", "home", "home via .."])
def test_an_output_directory_of_its_own(tmp_path, monkeypatch, where):
    # out="/" wrote results and parts/ into the root directory.
    monkeypatch.setenv("HOME", str(tmp_path))
    out = {"root": "/", "home": tmp_path, "home via ..": tmp_path / "sub" / ".."}[where]
    what = "the root directory" if where == "root" else "the home directory"
    with pytest.raises(ValueError, match=what):
        run_experiment(TINY_EXPERIMENT, out=out, progress=False)
    assert list(tmp_path.iterdir()) == []


def test_tables_folders_it_did_not_write_are_kept(tmp_path):
    # q/ and policy/ folders rec-lambda had not written were deleted.
    for folder in ["q", "policy"]:
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "mine.txt").write_text("the user's")
    with pytest.raises(FileExistsError, match="not marked as rec-lambda's .* it holds policy, q"):
        run_experiment(TINY_EXPERIMENT, out=tmp_path, progress=False)
    for folder in ["q", "policy"]:
        assert (tmp_path / folder / "mine.txt").read_text() == "the user's"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["policy", "q"]


def test_another_configurations_results_are_replaced_only_with_force(tmp_path):
    out = tmp_path / "out"
    run_experiment(TINY_EXPERIMENT, out=out, progress=False)
    (out / "notes.txt").write_text("the user's")
    other = dict(TINY_EXPERIMENT, run={"runs": 2, "steps": 12})
    with pytest.raises(RuntimeError, match="holds the results of `x` written by rec-lambda run"):
        run_experiment(other, out=out, progress=False)
    results = run_experiment(other, out=out, force=True, progress=False)
    assert results.summary["runs"].tolist() == [2]
    assert (out / "notes.txt").read_text() == "the user's"


# The two-goal car at 2000 x 2000 bins grew until the kernel killed it.
HUGE_CAR = {
    "name": "car",
    "environment": {"kind": "two-goal-mountain-car", "bins": [2000, 2000]},
    "agent": {"alpha": 0.5, "gamma": 1.0, "lambda": 0.5},
    "exploration": {"policy": "egreedy", "control": "rec-global"},
    "run": {"runs": 2, "episodes": 2},
}


@pytest.mark.parametrize("max_memory", ["1G", 1 << 30])
def test_a_plan_above_the_memory_budget_is_a_memory_error(tmp_path, max_memory):
    out = tmp_path / "out"
    with pytest.raises(MemoryError, match=r"this run needs about .* 4000000 states × 5 actions.* 1\.0 GiB it may use"):
        run_experiment(HUGE_CAR, out=out, threads=1, max_memory=max_memory, progress=False)
    assert not out.exists()


@pytest.mark.parametrize("max_memory", ["lots", "-1G", 0, -5])
def test_a_bad_memory_budget_is_a_value_error(tmp_path, max_memory):
    with pytest.raises(ValueError, match="max_memory"):
        run_experiment(TINY_EXPERIMENT, out=tmp_path / "out", max_memory=max_memory, progress=False)
