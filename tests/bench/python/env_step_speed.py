#!/usr/bin/env python3
"""µs per env.step: rlbridge's environments through Gymnasium vs Gymnasium's own.

    build/venv/bin/python tests/bench/python/env_step_speed.py [--steps N]

Rows: `gymnasium.make(id)` stepped one at a time (with Gymnasium's default wrappers, as a user
gets it), then the native vector env (make_vec, vector_entry_point) per sub-environment step for a
few N. rlbridge/CartPole-v1 is compared with Gymnasium's CartPole-v1 when registered (the classic
control environments of another branch); rlbridge's cart-pole-swing-up always runs.
The hook for the EnvPool race: add (label, factory) pairs to CONTENDERS / VECTOR_CONTENDERS."""

import argparse
import time

import gymnasium
import numpy as np

import rlbridge  # noqa: F401 (registers the ids when run from a build tree with PYTHONPATH)

CONTENDERS = [
    ("gymnasium CartPole-v1", lambda: gymnasium.make("CartPole-v1")),
    ("rlbridge/CartPole-v1", lambda: gymnasium.make("rlbridge/CartPole-v1")),
    ("rlbridge/cart-pole-swing-up-v0", lambda: gymnasium.make("rlbridge/cart-pole-swing-up-v0", max_episode_steps=500)),
    ("rlbridge/grid-v0", lambda: gymnasium.make("rlbridge/grid-v0", max_episode_steps=500)),
]
VECTOR_CONTENDERS = [
    (f"rlbridge/cart-pole-swing-up-v0 make_vec N={n}",
     lambda n=n: gymnasium.make_vec("rlbridge/cart-pole-swing-up-v0", num_envs=n,
                                    vectorization_mode="vector_entry_point", max_episode_steps=500), n)
    for n in (1, 16, 256)
] + [
    (f"gymnasium CartPole-v1 SyncVectorEnv N={n}",
     lambda n=n: gymnasium.make_vec("CartPole-v1", num_envs=n, vectorization_mode="sync"), n)
    for n in (16,)
]


def time_single(factory, steps):
    env = factory()
    env.reset(seed=0)
    env.action_space.seed(0)
    actions = [env.action_space.sample() for _ in range(1000)]
    start = time.perf_counter()
    for i in range(steps):
        _, _, terminated, truncated, _ = env.step(actions[i % 1000])
        if terminated or truncated:
            env.reset()
    return (time.perf_counter() - start) / steps * 1e6


def time_vector(factory, n, steps):
    envs = factory()
    envs.reset(seed=0)
    envs.action_space.seed(0)
    actions = [envs.action_space.sample() for _ in range(100)]
    rounds = max(1, steps // n)
    start = time.perf_counter()
    for i in range(rounds):
        envs.step(actions[i % 100])
    return (time.perf_counter() - start) / (rounds * n) * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000)
    steps = parser.parse_args().steps
    print(f"{'environment':<52}{'µs per step':>12}")
    for label, factory in CONTENDERS:
        try:
            print(f"{label:<52}{time_single(factory, steps):>12.2f}")
        except gymnasium.error.Error as error:
            print(f"{label:<52}{'absent':>12}  ({type(error).__name__})")
    for label, factory, n in VECTOR_CONTENDERS:
        print(f"{label:<52}{time_vector(factory, n, steps):>12.3f}")


if __name__ == "__main__":
    main()
