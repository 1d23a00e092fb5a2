"""The Agent: bit-identity of the per-step API with the Rust loops, every policy × control, learning for real."""

import itertools

import gymnasium as gym
import numpy as np
import pytest

import rec_lambda
from rec_lambda import Agent, Task

COMBOS = list(itertools.product(rec_lambda.POLICIES, rec_lambda.CONTROLS))
VALUE = {"egreedy": 0.1, "mbe": 0.1, "softmax": 1.0, "vdbe-softmax": 1.0}


def make(policy, control, n_states, n_actions, seed=1, **kw):
    extra = {"value": VALUE[policy]} if control == "fixed" else {}
    kw = {"alpha": 0.5, "gamma": 1.0, "lambda_": 0.9, **kw}
    return Agent(n_states, n_actions, policy=policy, control=control, seed=seed, **extra, **kw)


def per_step_episodes(agent, task, episodes):
    """The Python loop of act/learn on a Task: what Agent.train does in Rust."""
    returns = []
    for _ in range(episodes):
        state = task.reset()
        agent.begin_episode()
        total = 0.0
        while True:
            action = agent.act(state)
            next_state, reward, terminated, truncated = task.step(action)
            agent.learn(state, action, reward, next_state, terminated, truncated)
            total += reward
            if terminated or truncated:
                agent.end_episode(total)
                break
            state = next_state
        returns.append(total)
    return np.array(returns)


@pytest.mark.parametrize("policy,control", COMBOS)
def test_per_step_equals_rust_loop_episodic(policy, control):
    # The two-goal car starts in one state and draws nothing: a deterministic task.
    fast_task, slow_task = Task("two-goal-mountain-car", bins=[10, 10]), Task("two-goal-mountain-car", bins=[10, 10])
    fast = make(policy, control, fast_task.n_states, fast_task.n_actions)
    slow = make(policy, control, slow_task.n_states, slow_task.n_actions)
    returns = fast.train(fast_task, episodes=4)
    assert np.array_equal(per_step_episodes(slow, slow_task, 4), returns)
    assert np.array_equal(fast.q, slow.q)
    assert fast.q.any()
    if control == "rec-local":
        assert np.array_equal(fast.mu, slow.mu) and np.array_equal(fast.sigma, slow.sigma)
    if policy == "vdbe-softmax":
        assert np.array_equal(fast.epsilon, slow.epsilon)


@pytest.mark.parametrize("policy,control", [c for c in COMBOS if c[1] != "rec-global"])
def test_per_step_equals_rust_loop_continuing(policy, control):
    task = Task("crawler", reward_noise_sd=0.0)
    fast = make(policy, control, 25, 4, gamma=0.95)
    slow = make(policy, control, 25, 4, gamma=0.95)
    rewards = fast.train(task, steps=3000)
    state = task.reset()
    slow.begin_episode()
    mine = []
    for _ in range(3000):
        action = slow.act(state)
        next_state, reward, terminated, truncated = task.step(action)
        slow.learn(state, action, reward, next_state, terminated, truncated)
        mine.append(reward)
        state = next_state
    assert np.array_equal(rewards, mine)
    assert np.array_equal(fast.q, slow.q)


def test_gym_train_equals_per_step_loop():
    env_a, env_b = gym.make("FrozenLake-v1"), gym.make("FrozenLake-v1")
    a = make("softmax", "rec-local", 16, 4, gamma=0.99, seed=7)
    b = make("softmax", "rec-local", 16, 4, gamma=0.99, seed=7)
    returns = a.train(env_a, episodes=200)
    mine = []
    for episode in range(200):
        state, _ = env_b.reset(seed=7) if episode == 0 else env_b.reset()
        b.begin_episode()
        total = 0.0
        while True:
            action = b.act(state)
            next_state, reward, terminated, truncated, _ = env_b.step(action)
            b.learn(state, action, reward, next_state, terminated, truncated)
            total += reward
            if terminated or truncated:
                b.end_episode(total)
                break
            state = next_state
        mine.append(total)
    assert np.array_equal(returns, mine)
    assert np.array_equal(a.q, b.q)
    assert len(a.episode_lengths) == 200


def test_steps_budget_and_truncation():
    task = Task("mountain-car")
    agent = make("egreedy", "fixed", task.n_states, task.n_actions)
    returns = agent.train(task, steps=450)
    assert agent.episode_lengths.sum() == 450
    assert len(returns) == len(agent.episode_lengths)
    # Classic mountain car, values at 0: the first episodes hit the 200-step limit (truncation).
    assert agent.episode_lengths[0] == 200 and agent.episode_goals[0] == -1
    gym_env = gym.make("CliffWalking-v1")
    agent = make("egreedy", "fixed", 48, 4)
    agent.train(gym_env, episodes=3, max_episode_steps=7)
    assert list(agent.episode_lengths) <= [7, 7, 7]


def test_q_is_a_copy_and_shaped():
    agent = make("egreedy", "fixed", 5, 3)
    q = agent.q
    assert q.shape == (5, 3) and q.dtype == np.float64
    q[:] = 1.0
    assert not agent.q.any()
    assert agent.mu is None and agent.sigma is None and agent.epsilon is None
    glob = make("softmax", "rec-global", 5, 3)
    assert isinstance(glob.mu, float) and glob.sigma == 0.5
    local = make("mbe", "rec-local", 5, 3)
    assert local.mu.shape == (5,) and np.all(local.mu == 0.5)


def test_repr_and_properties():
    agent = make("mbe", "rec-local", 5, 3, seed=4)
    assert (agent.n_states, agent.n_actions, agent.policy, agent.control) == (5, 3, "mbe", "rec-local")
    assert (agent.alpha, agent.gamma, agent.lambda_, agent.seed) == (0.5, 1.0, 0.9, 4)
    assert "policy=\"mbe\"" in repr(agent)


def greedy_return(env, policy, seed=0, limit=200):
    state, _ = env.reset(seed=seed)
    total = 0.0
    for _ in range(limit):
        state, reward, terminated, truncated, _ = env.step(int(policy[state]))
        total += reward
        if terminated or truncated:
            break
    return total


@pytest.mark.parametrize("lambda_,alpha", [(0.0, 0.5), (0.5, 0.1)])
def test_cliff_walking_reaches_the_optimal_greedy_return(lambda_, alpha):
    """Fixed ε-greedy (ε = 0.1) Q(λ) on CliffWalking-v1: the greedy policy's return is −13 within 300 episodes."""
    env = gym.make("CliffWalking-v1")
    for seed in (1, 2, 3):
        agent = Agent(48, 4, alpha=alpha, gamma=1.0, lambda_=lambda_, policy="egreedy", control="fixed", value=0.1,
                      seed=seed)
        reached = None
        for block in range(1, 13):
            agent.train(env, episodes=25)
            if greedy_return(env, agent.greedy_policy()) == -13:
                reached = 25 * block
                break
        assert reached is not None, f"seed {seed}: greedy return {greedy_return(env, agent.greedy_policy())}"


def test_frozen_lake_beats_random_by_far():
    """Slippery FrozenLake-v1: the greedy policy's success rate over 1000 evaluation episodes, against uniform random."""
    env = gym.make("FrozenLake-v1")
    agent = Agent(16, 4, alpha=0.05, gamma=0.99, lambda_=0.5, policy="egreedy", control="fixed", value=0.1, seed=3)
    agent.train(env, episodes=5000)
    policy = agent.greedy_policy()
    rng = np.random.default_rng(0)
    greedy = sum(greedy_return(env, policy, seed=1000 + i) for i in range(1000)) / 1000
    random = 0.0
    for i in range(1000):
        env.reset(seed=5000 + i)
        while True:
            _, reward, terminated, truncated, _ = env.step(int(rng.integers(4)))
            if terminated or truncated:
                random += reward
                break
    random /= 1000
    assert random < 0.05
    assert greedy > 0.6, f"greedy success rate {greedy}, random {random}"


@pytest.mark.parametrize(
    "kind,settings,gym_id,gym_kwargs",
    [
        ("cliff-walking", {}, "CliffWalking-v1", {}),
        ("frozen-lake", {"is_slippery": False}, "FrozenLake-v1", {"is_slippery": False}),
        ("frozen-lake", {"map_name": "8x8", "is_slippery": False}, "FrozenLake-v1", {"map_name": "8x8", "is_slippery": False}),
    ],
)
def test_toy_text_tasks_step_as_gymnasium(kind, settings, gym_id, gym_kwargs):
    # The deterministic variants: the same actions give the same states, rewards and ends.
    task, env = Task(kind, **settings), gym.make(gym_id, **gym_kwargs)
    assert (task.n_states, task.n_actions) == (env.observation_space.n, env.action_space.n)
    rng = np.random.default_rng(0)
    state, (gym_state, _) = task.reset(), env.reset(seed=0)
    assert state == gym_state
    for _ in range(300):
        action = int(rng.integers(task.n_actions))
        mine = task.step(action)
        theirs = env.step(action)[:4]
        assert mine == (int(theirs[0]), float(theirs[1]), theirs[2], theirs[3])
        if mine[2] or mine[3]:
            state, (gym_state, _) = task.reset(), env.reset()
            assert state == gym_state


@pytest.mark.parametrize("kind,settings", [("cliff-walking", {}), ("frozen-lake", {"is_slippery": False})])
def test_toy_text_tasks_train_in_rust_as_the_per_step_loop(kind, settings):
    # Deterministic variants: Agent.train draws the task's randomness from the agent's generator.
    fast_task, slow_task = Task(kind, **settings), Task(kind, **settings)
    fast = make("egreedy", "rec-local", fast_task.n_states, fast_task.n_actions, gamma=0.99)
    slow = make("egreedy", "rec-local", slow_task.n_states, slow_task.n_actions, gamma=0.99)
    returns = fast.train(fast_task, episodes=20)
    assert np.array_equal(per_step_episodes(slow, slow_task, 20), returns)
    assert np.array_equal(fast.q, slow.q)
    assert fast.q.any()


def test_taxi_task_learns_in_rust():
    task = Task("taxi")
    assert (task.n_states, task.n_actions) == (500, 6)
    agent = make("egreedy", "fixed", 500, 6, alpha=0.5, lambda_=0.5)
    returns = agent.train(task, episodes=2000)
    # Uniformly random play averages far below −200 per episode (200 steps, illegal moves −10);
    # a learned policy delivers the passenger (+20) within the step limit.
    assert returns[:50].mean() < -200
    assert returns[-100:].mean() > 0


@pytest.mark.parametrize("lam,alp", [("rec-segment", "fixed"), ("rec-local", "rec-global"), ("fixed", "rec-segment")])
def test_learned_lambda_and_alpha_slots_train_as_the_per_step_loop(lam, alp):
    meta = {"lambda": {"control": lam}, "alpha": {"control": alp}}
    fast_task, slow_task = Task("two-goal-mountain-car", bins=[10, 10]), Task("two-goal-mountain-car", bins=[10, 10])
    fast = make("egreedy", "rec-global", fast_task.n_states, fast_task.n_actions, meta=meta)
    slow = make("egreedy", "rec-global", slow_task.n_states, slow_task.n_actions, meta=meta)
    returns = fast.train(fast_task, episodes=4)
    assert np.array_equal(per_step_episodes(slow, slow_task, 4), returns)
    assert np.array_equal(fast.q, slow.q)
    # A learned slot changes the run: not the fixed agent's values.
    fixed = make("egreedy", "rec-global", fast_task.n_states, fast_task.n_actions)
    fixed.train(Task("two-goal-mountain-car", bins=[10, 10]), episodes=4)
    assert not np.array_equal(fixed.q, fast.q)


def test_bad_meta_slots_raise_the_cli_messages():
    with pytest.raises(ValueError, match="meta.lambda.control"):
        Agent(4, 2, alpha=0.5, gamma=1.0, lambda_=0.5, value=0.1, meta={"lambda": {"control": "sometimes"}})
    with pytest.raises(ValueError, match="meta.alpha.theta_max"):
        meta = {"alpha": {"control": "rec-local", "theta_max": 0.5}}
        Agent(4, 2, alpha=0.5, gamma=1.0, lambda_=0.5, value=0.1, meta=meta)
    with pytest.raises(TypeError, match="meta must be a dict"):
        Agent(4, 2, alpha=0.5, gamma=1.0, lambda_=0.5, meta="rec-local")


@pytest.mark.parametrize("kind", rec_lambda.TASKS)
def test_every_task_of_the_core_steps_and_trains(kind):
    # Tasks are built by the core's dispatch: every one it has is a Task, with no list of them here.
    assert rec_lambda.TASKS == rec_lambda._core.EXPERIMENT_TASKS
    task = Task(kind)
    state = task.reset()
    assert 0 <= state < task.n_states
    assert (task.observation is None) == (task.observation_bounds is None)
    agent = make("egreedy", "rec-local", task.n_states, task.n_actions)
    length = {"episodes": 2} if task.episodic else {"steps": 100}
    returns = agent.train(task, **length)
    assert len(returns) == (2 if task.episodic else 100)
    assert len(agent.episode_lengths) == (2 if task.episodic else 0)
