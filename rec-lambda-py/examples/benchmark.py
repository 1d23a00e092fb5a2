"""Steps per second of rec_lambda from Python, against the CLI and a plain NumPy Q(λ) (a benchmark, not a test).

    pip install ./rec-lambda-py
    cargo build --release --bin rec-lambda          # for (i)'s CLI column
    python rec-lambda-py/examples/benchmark.py [--cli target/release/rec-lambda] [--steps 2000000]

(i)   a whole run inside Rust, called once from Python: Agent.train on a Task (the crawler), and
      run_experiment on one thread, against `rec-lambda run` of the same cell on one thread;
(ii)  a Python per-step loop (act, Task.step, learn) on a Rust environment;
(iii) Gymnasium's CliffWalking-v1 from Python: Agent.train (the loop in Rust, the environment in Python),
      a Python act/learn loop, and a plain NumPy Q(λ) (docs/MODEL.md §1, ε-greedy) in the same process.
"""

import argparse
import re
import subprocess
import tempfile
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import rec_lambda

CELL = dict(alpha=1.0, gamma=0.95, lambda_=0.9, policy="egreedy", control="rec-local")


def rate(steps, seconds):
    return steps / seconds


def whole_run(steps):
    task = rec_lambda.Task("crawler")
    agent = rec_lambda.Agent(25, 4, seed=1, **CELL)
    t = time.perf_counter()
    agent.train(task, steps=steps)
    return rate(steps, time.perf_counter() - t)


def experiment_config(steps):
    return {
        "name": "bench",
        "environment": {"kind": "crawler"},
        "agent": {"alpha": 1.0, "gamma": 0.95, "lambda": 0.9},
        "exploration": {"policy": "egreedy", "control": "rec-local"},
        "run": {"runs": 8, "steps": steps // 8},
    }


def via_run_experiment(steps):
    res = rec_lambda.run_experiment(experiment_config(steps), threads=1, progress=False)
    return res.report["agent_steps_per_second"]


def via_cli(cli, steps):
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "bench.toml"
        path.write_text(
            'name = "bench"\nenvironment.kind = "crawler"\nagent = { alpha = 1.0, gamma = 0.95, lambda = 0.9 }\n'
            'exploration = { policy = "egreedy", control = "rec-local" }\n'
            f"run = {{ runs = 8, steps = {steps // 8} }}\n"
        )
        out = subprocess.run([cli, "run", str(path), "--threads", "1", "--out", str(Path(d) / "out")],
                             check=True, capture_output=True, text=True).stdout
    return float(re.search(r"\(([\d.]+) M steps/s", out).group(1)) * 1e6


def python_loop_rust_env(steps):
    task = rec_lambda.Task("crawler")
    agent = rec_lambda.Agent(25, 4, seed=1, **CELL)
    act, learn, step = agent.act, agent.learn, task.step
    state = task.reset()
    agent.begin_episode()
    t = time.perf_counter()
    for _ in range(steps):
        action = act(state)
        next_state, reward, terminated, truncated = step(action)
        learn(state, action, reward, next_state, terminated)
        state = next_state
    return rate(steps, time.perf_counter() - t)


class NumpyQLambda:
    """Watkins' Q(λ) with replacing traces in plain NumPy, as docs/MODEL.md §1 (ε-greedy, ties at random)."""

    def __init__(self, n_states, n_actions, alpha, gamma, lambda_, epsilon, seed=0, threshold=1e-3):
        self.q = np.zeros((n_states, n_actions))
        self.alpha, self.gamma, self.lambda_, self.epsilon, self.threshold = alpha, gamma, lambda_, epsilon, threshold
        self.rng = np.random.default_rng(seed)
        self.traces = {}

    def act(self, s):
        row = self.q[s]
        if self.rng.random() < self.epsilon:
            return int(self.rng.integers(len(row)))
        best = np.flatnonzero(row == row.max())
        return int(best[0] if len(best) == 1 else self.rng.choice(best))

    def learn(self, s, a, r, s2, terminal):
        q = self.q
        delta = r - q[s, a] if terminal else r + self.gamma * q[s2].max() - q[s, a]
        if q[s, a] == q[s].max():
            self.traces[(s, a)] = 1.0
            decay = self.gamma * self.lambda_
            for key in list(self.traces):
                e = self.traces[key]
                q[key] += self.alpha * delta * e
                e *= decay
                if e < self.threshold:
                    del self.traces[key]
                else:
                    self.traces[key] = e
        else:
            q[s, a] += self.alpha * delta
            self.traces.clear()

    def begin_episode(self):
        self.traces.clear()


def gym_python_loop(agent, env, episodes, seed=1):
    steps = 0
    t = time.perf_counter()
    for episode in range(episodes):
        state, _ = env.reset(seed=seed if episode == 0 else None)
        agent.begin_episode()
        total = 0.0
        while True:
            action = agent.act(state)
            next_state, reward, terminated, truncated, _ = env.step(action)
            agent.learn(state, action, reward, next_state, terminated)
            total += reward
            steps += 1
            if terminated or truncated:
                if hasattr(agent, "end_episode"):
                    agent.end_episode(total)
                break
            state = next_state
    return rate(steps, time.perf_counter() - t)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", help="the rec-lambda binary (a release build) for (i)")
    parser.add_argument("--steps", type=int, default=2_000_000)
    parser.add_argument("--episodes", type=int, default=300)
    args = parser.parse_args()
    m = 1e6
    print(f"(i)   Agent.train(Task('crawler'), steps={args.steps}): {whole_run(args.steps) / m:.2f} M steps/s")
    print(f"(i)   run_experiment, 1 thread:                    {via_run_experiment(args.steps) / m:.2f} M steps/s")
    if args.cli:
        print(f"(i)   rec-lambda run --threads 1 (CLI):            {via_cli(args.cli, args.steps) / m:.2f} M steps/s")
    loop_steps = max(args.steps // 4, 1)
    print(f"(ii)  Python act/step/learn loop, Rust Task:       {python_loop_rust_env(loop_steps) / m:.2f} M steps/s")
    env = gym.make("CliffWalking-v1")
    agent = rec_lambda.Agent(48, 4, alpha=0.5, gamma=1.0, lambda_=0.9, policy="egreedy", control="fixed", value=0.1,
                             seed=1)
    t = time.perf_counter()
    agent.train(env, episodes=args.episodes)
    train_rate = agent.episode_lengths.sum() / (time.perf_counter() - t)
    print(f"(iii) CliffWalking-v1, Agent.train (loop in Rust): {train_rate / 1e3:.0f} k steps/s")
    agent = rec_lambda.Agent(48, 4, alpha=0.5, gamma=1.0, lambda_=0.9, policy="egreedy", control="fixed", value=0.1,
                             seed=1)
    print(f"(iii) CliffWalking-v1, Python act/learn loop:      {gym_python_loop(agent, env, args.episodes) / 1e3:.0f} k steps/s")
    numpy_agent = NumpyQLambda(48, 4, alpha=0.5, gamma=1.0, lambda_=0.9, epsilon=0.1, seed=1)
    print(f"(iii) CliffWalking-v1, plain NumPy Q(λ):           {gym_python_loop(numpy_agent, env, args.episodes) / 1e3:.0f} k steps/s")


if __name__ == "__main__":
    main()
