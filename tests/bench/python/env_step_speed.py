#!/usr/bin/env python3
"""The speed race (issue 18 §6): rlbridge's environments from Python against Gymnasium's own and EnvPool's.

    tools/bench/python-race.sh [BUILD_DIR] [-- FLAGS]             # with EnvPool, in its own venv
    build/venv/bin/python tests/bench/python/env_step_speed.py [FLAGS]   # without (EnvPool rows skipped)
    FLAGS: --steps N (per repetition) --repeats K (the median is printed) --only TEXT (rows whose label has it)

One process, one table. Single environment, µs per `env.step`: `gymnasium.make(id)` (Gymnasium's
own, with its default wrappers, as a user gets it), `gymnasium.make("rlbridge/<id>")`,
`envpool.make(id, env_type="gymnasium", num_envs=1)` (its step takes an array of one action), and
the C++ step alone (`rlbridge._native.Environment.time_steps`: the same environment stepped N times
inside C++, actions checked as a Python step checks them): "at most 1 µs above the C++ step" and
"≥ 3× Gymnasium's" are the columns `+µs vs C++` and `× gymnasium`. Vectorised, steps per second at
N = 1, 8, 64, 256 (one step of N environments counts N): rlbridge's make_vec (vector_entry_point)
with its default one thread and with num_threads = nproc, EnvPool in sync mode (num_envs = batch_size
= N, its default threads) and Gymnasium's SyncVectorEnv; `× envpool` compares the first with EnvPool.

Equal work on every side: the same pre-generated random actions, episodes restarted as each library
does it (a single env reset by the loop on terminated or truncated, the vector envs' own autoreset;
EnvPool's single env autoresets too, so its restarts are step calls of their own, as in every vector
row: one in ~20 for random CartPole, which favours EnvPool's single-env figure a little),
Gymnasium's step limits everywhere, a warm-up before timing, the median of --repeats repetitions.
The header prints the versions, nproc and the load average at start: figures from a loaded machine
say so. More races: (Gymnasium id, rlbridge name) pairs in RACES; rlbridge-only rows in RLBRIDGE_ONLY."""

import argparse
import os
import statistics
import subprocess
import time
import warnings
from pathlib import Path

import gymnasium
import numpy as np

import rlbridge  # registers the rlbridge/ ids (a build tree's module under PYTHONPATH + RLBRIDGE_NATIVE_DIR)
from rlbridge import _native

try:
    import envpool
    ENVPOOL_MISSING = None
except ImportError as error:  # the project venv has no EnvPool: tools/bench/python-race.sh makes one that has
    envpool, ENVPOOL_MISSING = None, f"envpool not importable ({error}): its rows are skipped; " \
                                      "tools/bench/python-race.sh runs them in a venv that has it"

# The environments of the race: the Gymnasium id (also EnvPool's) and rlbridge's native name.
RACES = [("CartPole-v1", "CartPole-v1"), ("MountainCar-v0", "MountainCar-v0"), ("Acrobot-v1", "Acrobot-v1")]
# rlbridge environments Gymnasium has not, timed alone (no peer): (native name, step limit).
RLBRIDGE_ONLY = [("cart-pole-swing-up", 500), ("grid", 500)]
VECTOR_SIZES = (1, 8, 64, 256)
ACTION_ROWS = 4096  # pre-generated actions, cycled


# EnvPool builds its float32 Box spaces from float64 bounds whenever they are read, and Gymnasium
# warns each time: EnvPool's, not this table's business.
warnings.filterwarnings("ignore", message=".*precision lowered by casting to float32")


def make_envpool(env_id, num_envs):
    """EnvPool's env in sync mode (batch_size = num_envs, its default num_threads), seeded at creation
    as EnvPool wants (its reset ignores a seed)."""
    return envpool.make(env_id, env_type="gymnasium", num_envs=num_envs, batch_size=num_envs, seed=0)


def random_actions(space, rows, seed):
    """`rows` random actions of the single action space `space` as one int64/float64 array."""
    space.seed(seed)
    return np.array([space.sample() for _ in range(rows)])


def single_stepper(env, actions):
    """A function stepping the Gymnasium env `env` k times (resets on either end, as a user loop does)."""
    env.reset(seed=0)
    items = list(actions)  # NumPy scalars/arrays, as action_space.sample() gives them

    def run(k):
        step, reset = env.step, env.reset
        for i in range(k):
            _, _, terminated, truncated, _ = step(items[i % ACTION_ROWS])
            if terminated or truncated:
                reset()
    return run


def envpool_single_stepper(env, actions):
    """EnvPool with num_envs=1: it restarts its episodes itself (the step after one ended)."""
    env.reset()
    batched = [actions[i:i + 1] for i in range(ACTION_ROWS)]

    def run(k):
        step = env.step
        for i in range(k):
            step(batched[i % ACTION_ROWS])
    return run


def native_stepper(name, actions, max_episode_steps):
    environment = _native.Environment(name)
    environment.seed(0)
    flat = np.ascontiguousarray(actions.reshape(len(actions), -1))
    # Timed from outside like the others: one Python call per k steps adds well under 1 ns a step.
    return lambda k: environment.time_steps(flat, k, max_episode_steps)


def vector_stepper(envs, actions, seed):
    """Steps a vector env (Gymnasium's or EnvPool's) with rows of `actions` (rounds x N)."""
    envs.reset(seed=seed)
    rows = list(actions)

    def run(k):
        step = envs.step
        for i in range(k):
            step(rows[i % len(rows)])
    return run


def median_seconds(run, calls, repeats):
    """Median wall time of run(calls) over `repeats`, after a warm-up of a tenth of the calls."""
    run(max(1, calls // 10))
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run(calls)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def header():
    root = Path(__file__).resolve().parents[3]
    try:
        commit = subprocess.run(["git", "-C", str(root), "describe", "--always", "--dirty"], check=True,
                                capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown (not a git checkout)"
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"gymnasium {gymnasium.__version__}, numpy {np.__version__}, "
          f"envpool {envpool.__version__ if envpool else 'absent'}, rlbridge {commit} ({_native.__file__})")
    print(f"nproc {os.cpu_count()}, load average at start {load} (1, 5, 15 min): "
          f"figures are meaningful on an idle machine only")
    if ENVPOOL_MISSING:
        print(ENVPOOL_MISSING)


def row(label, value, unit, extra=""):
    print(f"{label:<58}{value:>14}{unit:>8}  {extra}")


def single_table(steps, repeats, only):
    print(f"\n{'single environment: env.step':<58}{'µs/step':>14}{'':>8}  +µs vs C++ / × gymnasium")
    for gym_id, native_name in RACES + [(None, name) for name, _ in RLBRIDGE_ONLY]:
        rlbridge_id = rlbridge.gymnasium_id(native_name)
        limit = dict(RLBRIDGE_ONLY).get(native_name)
        probe = gymnasium.make(rlbridge_id, max_episode_steps=limit)
        actions = random_actions(probe.action_space, ACTION_ROWS, seed=1)
        max_steps = probe.spec.max_episode_steps or 0
        contenders = [(f"{native_name} C++ step (no Python)", lambda: native_stepper(native_name, actions, max_steps))]
        if gym_id:
            contenders.append((f"{gym_id} gymnasium", lambda: single_stepper(gymnasium.make(gym_id), actions)))
        contenders.append((f"{rlbridge_id} rlbridge",
                           lambda: single_stepper(gymnasium.make(rlbridge_id, max_episode_steps=limit), actions)))
        if gym_id:
            contenders.append((f"{gym_id} envpool", lambda: None if envpool is None else envpool_single_stepper(
                make_envpool(gym_id, 1), actions)))
        measured = {}
        for label, factory in contenders:
            if only and only not in label:
                continue
            run = factory()
            if run is None:
                row(label, "skipped", "", "(no envpool)")
                continue
            us = median_seconds(run, steps, repeats) / steps * 1e6
            kind = label.rsplit(" ", 1)[-1] if "C++" not in label else "C++"
            measured[kind] = us
            extra = ""
            if kind == "rlbridge" and "C++" in measured:
                extra = f"{us - measured['C++']:+.2f} µs vs C++"
            if kind == "rlbridge" and "gymnasium" in measured:
                extra += f" / {measured['gymnasium'] / us:.1f}× gymnasium"
            row(label, f"{us:.3f}", "µs", extra)


def vector_contenders(gym_id, native_name, n):
    rlbridge_id = rlbridge.gymnasium_id(native_name)
    threads = os.cpu_count() or 1
    contenders = [
        (f"{rlbridge_id} rlbridge make_vec N={n}",
         lambda: gymnasium.make_vec(rlbridge_id, num_envs=n, vectorization_mode="vector_entry_point")),
        (f"{rlbridge_id} rlbridge make_vec num_threads={threads} N={n}",
         lambda: gymnasium.make_vec(rlbridge_id, num_envs=n, vectorization_mode="vector_entry_point",
                                    num_threads=threads)),
        (f"{gym_id} envpool sync N={n}",
         lambda: None if envpool is None else make_envpool(gym_id, n)),
        (f"{gym_id} gymnasium SyncVectorEnv N={n}",
         lambda: gymnasium.make_vec(gym_id, num_envs=n, vectorization_mode="sync")),
    ]
    return contenders


def vector_table(steps, repeats, only):
    print(f"\n{'vectorised: steps of N environments':<58}{'steps/s':>14}{'':>8}  × envpool")
    for gym_id, native_name in RACES:
        space = gymnasium.make(rlbridge.gymnasium_id(native_name)).action_space
        for n in VECTOR_SIZES:
            rounds = max(10, steps // n)  # the same transitions, the same actions for every contender of this N
            actions = random_actions(space, rounds * n, seed=2).reshape(rounds, n)
            rates = []
            for label, factory in vector_contenders(gym_id, native_name, n):
                if only and only not in label:
                    continue
                envs = factory()
                if envs is None:
                    rates.append((label, None))
                    continue
                run = vector_stepper(envs, actions, seed=None if " envpool " in label else 0)
                rates.append((label, rounds * n / median_seconds(run, rounds, repeats)))
                envs.close()
            envpool_rate = next((rate for label, rate in rates if " envpool " in label), None)
            for label, rate in rates:
                if rate is None:
                    row(label, "skipped", "", "(no envpool)")
                    continue
                extra = f"{rate / envpool_rate:.2f}× envpool" if envpool_rate and " rlbridge " in label else ""
                row(label, f"{rate:,.0f}", "/s", extra)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000, help="steps per repetition (vector: transitions)")
    parser.add_argument("--repeats", type=int, default=5, help="repetitions; the median is printed")
    parser.add_argument("--only", default="", help="only rows whose label contains this text")
    args = parser.parse_args()
    header()
    single_table(args.steps, args.repeats, args.only)
    vector_table(args.steps, args.repeats, args.only)


if __name__ == "__main__":
    main()
