#!/usr/bin/env python3
"""Dump Gymnasium's toy-text transition models as rec-lambda's model CSV.

    python3 scripts/gymnasium-models.py [OUT_DIR]     # default tests/golden/models

Writes one CSV per case below, in the format of `rec-lambda model --env NAME
[--set ...]`: `state,action,probability,next_state,reward,terminal`, one row
per entry of `env.unwrapped.P[state][action]` (entries that repeat a
successor are kept, as Gymnasium lists them), sorted by the columns in that
order, numbers in their shortest round-trip positional form (as Rust prints
an f64), `true`/`false`. The first line printed is Gymnasium's version.

Each case is `(file stem, Gymnasium id, make kwargs)`; `tests/toy_text_models.rs`
lists the same stems with the `rec-lambda model` arguments of each, checks
the binary's output against the files, and, where Python has Gymnasium 1.4,
runs this script and checks its fresh output too.
"""

import os
import sys

import gymnasium as gym
import numpy as np

CUSTOM_MAP = ["SFFHF", "FHFFF", "FFFHG"]

CASES = [
    ("frozen-lake-4x4", "FrozenLake-v1", {}),
    ("frozen-lake-4x4-not-slippery", "FrozenLake-v1", {"is_slippery": False}),
    ("frozen-lake-8x8", "FrozenLake-v1", {"map_name": "8x8"}),
    ("frozen-lake-8x8-not-slippery", "FrozenLake-v1", {"map_name": "8x8", "is_slippery": False}),
    ("frozen-lake-custom", "FrozenLake-v1", {"desc": CUSTOM_MAP, "success_rate": 0.5}),
    ("cliff-walking", "CliffWalking-v1", {}),
    ("cliff-walking-slippery", "CliffWalking-v1", {"is_slippery": True}),
    ("taxi", "Taxi-v4", {}),
    ("taxi-rainy", "Taxi-v4", {"is_rainy": True}),
]


def number(x) -> str:
    """x as Rust's `{}` prints an f64: shortest round trip, positional, no `.0`."""
    return np.format_float_positional(float(x), unique=True, trim="-")


def rows(env) -> list[tuple]:
    model = env.unwrapped.P
    out = []
    for state, actions in model.items():
        for action, outcomes in actions.items():
            for probability, next_state, reward, terminal in outcomes:
                out.append((int(state), int(action), float(probability), int(next_state), float(reward), bool(terminal)))
    out.sort()
    return out


def write(path: str, table: list[tuple]) -> None:
    with open(path, "w", newline="") as f:
        f.write("state,action,probability,next_state,reward,terminal\n")
        for s, a, p, s2, r, t in table:
            f.write(f"{s},{a},{number(p)},{s2},{number(r)},{'true' if t else 'false'}\n")


def main() -> None:
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "tests", "golden", "models")
    os.makedirs(out, exist_ok=True)
    print(f"gymnasium {gym.__version__}")
    for stem, env_id, kwargs in CASES:
        env = gym.make(env_id, **kwargs)
        table = rows(env)
        write(os.path.join(out, f"{stem}.csv"), table)
        print(f"{stem}: {env_id} {kwargs}: {len(table)} rows")


if __name__ == "__main__":
    main()
