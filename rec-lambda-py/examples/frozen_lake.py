"""Train rec-lambda's Q(λ) on Gymnasium's slippery FrozenLake-v1 and plot the learning curve.

    pip install ./rec-lambda-py matplotlib
    python rec-lambda-py/examples/frozen_lake.py [--episodes 5000] [--out frozen_lake.png]

Compares a fixed ε-greedy agent with REC-global (ε learned from episode returns), prints the greedy policies'
success rates over 1000 evaluation episodes, and plots the moving success rate when matplotlib is installed.
"""

import argparse

import gymnasium as gym
import numpy as np

import rec_lambda


def success_rate(env, policy, episodes=1000, seed=10_000):
    """The fraction of episodes the greedy `policy` reaches the goal."""
    wins = 0.0
    for i in range(episodes):
        state, _ = env.reset(seed=seed + i)
        while True:
            state, reward, terminated, truncated, _ = env.step(int(policy[state]))
            if terminated or truncated:
                wins += reward
                break
    return wins / episodes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=5000)
    parser.add_argument("--out", default="frozen_lake.png")
    args = parser.parse_args()

    env = gym.make("FrozenLake-v1")  # slippery 4x4
    n, k = env.observation_space.n, env.action_space.n
    agents = {
        "egreedy, fixed ε = 0.1": rec_lambda.Agent(n, k, alpha=0.05, gamma=0.99, lambda_=0.5, policy="egreedy",
                                                   control="fixed", value=0.1, seed=1),
        "egreedy, REC-global": rec_lambda.Agent(n, k, alpha=0.05, gamma=0.99, lambda_=0.5, policy="egreedy",
                                                control="rec-global", seed=1),
    }
    curves = {}
    for name, agent in agents.items():
        returns = agent.train(env, episodes=args.episodes)
        curves[name] = np.convolve(returns, np.ones(100) / 100, mode="valid")
        extra = f", learned ε ≈ {agent.mu:.3f}" if agent.control == "rec-global" else ""
        print(f"{name}: greedy success rate {success_rate(env, agent.greedy_policy()):.3f}{extra}")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot (pip install matplotlib)")
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, curve in curves.items():
        ax.plot(np.arange(len(curve)) + 100, curve, label=name)
    ax.set_xlabel("episode")
    ax.set_ylabel("success rate (last 100 episodes)")
    ax.set_title("Q(λ = 0.5) on FrozenLake-v1 (slippery)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
