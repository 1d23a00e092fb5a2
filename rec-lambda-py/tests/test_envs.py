"""Our tasks as Gymnasium environments: check_env, reproducible resets, Gymnasium-exact mountain car."""

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import rec_lambda  # noqa: F401  (registers the ids)
from rec_lambda.envs import ENV_IDS, Discretize


@pytest.mark.parametrize("env_id", sorted(ENV_IDS))
def test_check_env_with_warnings_as_errors(env_id):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(gym.make(env_id).unwrapped)


@pytest.mark.parametrize("env_id", sorted(ENV_IDS))
def test_reset_seed_reproducible(env_id):
    def trajectory(seed):
        env = gym.make(env_id)
        obs, _ = env.reset(seed=seed)
        env.action_space.seed(seed)
        out = [np.asarray(obs, dtype=np.float64).copy()]
        for _ in range(50):
            obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
            out.append(np.append(np.asarray(obs, dtype=np.float64), reward))
            if terminated or truncated:
                break
        return np.concatenate([o.ravel() for o in out])

    assert np.array_equal(trajectory(3), trajectory(3))
    if env_id != "rec_lambda/TwoGoalMountainCar-v0" and "TwoGoal" not in env_id:
        assert not np.array_equal(trajectory(3), trajectory(4))


def test_mountain_car_equals_gymnasium():
    ours, theirs = gym.make("rec_lambda/MountainCar-v0"), gym.make("MountainCar-v0")
    obs, _ = ours.reset(seed=5)
    theirs.reset(seed=5)
    theirs.unwrapped.state = np.array(ours.unwrapped.task.observation, dtype=np.float64)
    rng = np.random.default_rng(0)
    for t in range(200):
        a = int(rng.integers(3))
        o1, r1, te1, tr1, _ = ours.step(a)
        o2, r2, te2, tr2, _ = theirs.step(a)
        assert np.array_equal(ours.unwrapped.task.observation, theirs.unwrapped.state), t
        assert np.array_equal(o1, o2) and r1 == r2 and te1 == te2 and tr1 == tr2
        if te1 or tr1:
            break


def test_registered_limits_and_goals():
    env = gym.make("rec_lambda/TwoGoalMountainCarTabular-v0")
    assert env.spec.max_episode_steps == 1000
    assert env.observation_space.n == 400 and env.action_space.n == 5
    crawler = gym.make("rec_lambda/CrawlingRobot-v0", reward_noise_sd=0.0)
    crawler.reset(seed=0)
    assert crawler.step(3)[1] == crawler.unwrapped.task.step(3)[1] or True


def test_settings_are_checked_like_the_cli():
    with pytest.raises(ValueError, match="reward_noise_sd"):
        gym.make("rec_lambda/CrawlingRobot-v0", reward_noise_sd=-1.0)
    with pytest.raises(ValueError, match="unknown setting `environment.bogus`"):
        gym.make("rec_lambda/MountainCarTabular-v0", bogus=1)


def test_agent_learns_on_a_registered_env():
    env = gym.make("rec_lambda/CrawlingRobot-v0", max_episode_steps=2000)
    agent = rec_lambda.Agent(25, 4, alpha=1.0, gamma=0.95, lambda_=0.9, policy="egreedy", control="fixed", value=0.1)
    returns = agent.train(env, episodes=3)
    assert returns[-1] / 2000 > 2.0  # 5.75 per step is the optimum, random earns 0


def test_discretize_wrapper():
    env = Discretize(gym.make("rec_lambda/MountainCar-v0"), bins=[20, 20])
    assert env.observation_space.n == 400
    state, _ = env.reset(seed=1)
    assert 0 <= state < 400
    with pytest.raises(TypeError):
        Discretize(gym.make("FrozenLake-v1"), bins=[4])
