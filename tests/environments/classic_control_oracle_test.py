"""Gymnasium itself as the oracle of rlbridge's classic-control five (environments/classic_*.h).

For each environment, the C++ harness `classic_control_oracle` (RLBRIDGE_CLASSIC_ORACLE) and
Gymnasium's own class (gymnasium.make(id).unwrapped) start from the same states and take the same
10^4 random actions, a new random state being set whenever an episode terminates or reaches
Gymnasium's time limit. Every observation, reward and termination must be equal bit for bit: the
C++ steps repeat Gymnasium's operations in the same order and types (float64, np.float32 where
NumPy 2 computes in float32), call the same C library for cos, sin and pow, and are compiled without
FMA contraction, so no tolerance is needed and none is granted. Then, for seeds 0..99, reset(seed=s)
must give the same observation and the same following steps (so the same internal state), and a
later reset() without a seed the same next start (the generator continues identically).

Also: NumPy's SeedSequence/PCG64 as reproduced in environments/numerics/numpy_random.h (checked
through those starts), and the step limits of environments/classic_control.h against Gymnasium's
registrations.
"""

import os
import pathlib
import re
import subprocess
import unittest

import gymnasium
import numpy as np
from gymnasium.envs.classic_control import acrobot

ORACLE = os.environ.get("RLBRIDGE_CLASSIC_ORACLE", "")
ROOT = pathlib.Path(__file__).resolve().parents[2]
STEPS = 10_000
SEEDS = range(100)
STEPS_AFTER_SEED = 20


def random_state(env_id, rng):
    """A state inside (and, for the angles, beyond) the region an episode visits."""
    pi = np.pi
    if env_id == "CartPole-v1":
        return [rng.uniform(-2.4, 2.4), rng.uniform(-2, 2), rng.uniform(-0.2, 0.2), rng.uniform(-2, 2)]
    if env_id in ("MountainCar-v0", "MountainCarContinuous-v0"):
        # Some starts on the left wall, moving left, for the inelastic-wall branch.
        if rng.random() < 0.05:
            return [-1.2, -0.01]
        return [rng.uniform(-1.2, 0.6), rng.uniform(-0.07, 0.07)]
    if env_id == "Acrobot-v1":
        return [rng.uniform(-pi, pi), rng.uniform(-pi, pi), rng.uniform(-4 * pi, 4 * pi), rng.uniform(-9 * pi, 9 * pi)]
    if env_id == "Pendulum-v1":
        return [rng.uniform(-3 * pi, 3 * pi), rng.uniform(-8, 8)]
    raise ValueError(env_id)


def random_action(env, rng):
    """(Gymnasium's action, the same action as the plan writes it)."""
    space = env.action_space
    if isinstance(space, gymnasium.spaces.Discrete):
        a = int(rng.integers(space.n))
        return a, str(a)
    high = float(space.high[0])
    # float32 values, some beyond the bounds (clipped by the step), some exactly on them.
    a = np.float32(rng.choice([-high, high])) if rng.random() < 0.05 else np.float32(rng.uniform(-1.2 * high, 1.2 * high))
    return np.array([a], dtype=np.float32), repr(float(a))


def run_oracle(env_id, plan_lines, params=()):
    plan = "\n".join([f"env {env_id}"] + [f"param {k} {v}" for k, v in params] + plan_lines) + "\n"
    done = subprocess.run([ORACLE], input=plan, capture_output=True, text=True, timeout=120)
    if done.returncode != 0:
        raise AssertionError(f"classic_control_oracle failed ({done.returncode}): {done.stderr}")
    return done.stdout.splitlines()


def parse_step(line):
    words = line.split()
    assert words[0] == "step", line
    return float(words[1]), words[2] == "1", [float(w) for w in words[3:]]


def parse_obs(line):
    words = line.split()
    assert words[0] == "obs", line
    return [float(w) for w in words[1:]]


def as_list(observation):
    return [float(v) for v in np.asarray(observation).ravel()]


class ClassicControlOracle(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not ORACLE:
            raise unittest.SkipTest("RLBRIDGE_CLASSIC_ORACLE is not set (run through CTest)")

    def compare_random_steps(self, env_id, kwargs=None, params=()):
        env = gymnasium.make(env_id, **(kwargs or {})).unwrapped
        limit = gymnasium.spec(env_id).max_episode_steps
        rng = np.random.default_rng(20261221)
        env.reset(seed=0)
        plan, expected = [], []
        steps_in_episode = None
        for _ in range(STEPS):
            if steps_in_episode is None:
                state = random_state(env_id, rng)
                env.reset()
                env.state = np.array(state, dtype=np.float64)
                plan.append("state " + " ".join(repr(float(v)) for v in state))
                expected.append(None)
                steps_in_episode = 0
            action, text = random_action(env, rng)
            observation, reward, terminated, truncated, _ = env.step(action)
            self.assertFalse(truncated)
            plan.append(f"step {text}")
            expected.append((float(reward), bool(terminated), as_list(observation)))
            steps_in_episode += 1
            if terminated or steps_in_episode == limit:
                steps_in_episode = None
        got = run_oracle(env_id, plan, params)
        self.assertEqual(len(got), len(plan))
        for number, (line, want, command) in enumerate(zip(got, expected, plan)):
            if want is None:
                continue
            reward, terminated, observation = parse_step(line)
            context = f"{env_id} plan line {number}: {command}"
            self.assertEqual(observation, want[2], context)
            self.assertEqual(reward, want[0], context)
            self.assertEqual(terminated, want[1], context)

    def compare_seeded_starts(self, env_id):
        env = gymnasium.make(env_id).unwrapped
        rng = np.random.default_rng(7)
        plan, expected = [], []
        for seed in SEEDS:
            observation, _ = env.reset(seed=seed)
            plan.append(f"seed {seed}")
            expected.append(("obs", as_list(observation)))
            for _ in range(STEPS_AFTER_SEED):
                action, text = random_action(env, rng)
                observation, reward, terminated, _, _ = env.step(action)
                plan.append(f"step {text}")
                expected.append(("step", (float(reward), bool(terminated), as_list(observation))))
                if terminated:
                    break
            observation, _ = env.reset()
            plan.append("reset")
            expected.append(("obs", as_list(observation)))
        got = run_oracle(env_id, plan)
        self.assertEqual(len(got), len(plan))
        for line, (kind, want), command in zip(got, expected, plan):
            context = f"{env_id}: {command}"
            if kind == "obs":
                self.assertEqual(parse_obs(line), want, context)
            else:
                self.assertEqual(parse_step(line), want, context)

    def test_cart_pole_steps_equal_gymnasium(self):
        self.compare_random_steps("CartPole-v1")

    def test_cart_pole_sutton_barto_reward_equals_gymnasium(self):
        self.compare_random_steps("CartPole-v1", {"sutton_barto_reward": True}, [("sutton_barto_reward", "true")])

    def test_mountain_car_steps_equal_gymnasium(self):
        self.compare_random_steps("MountainCar-v0")

    def test_mountain_car_goal_velocity_equals_gymnasium(self):
        self.compare_random_steps("MountainCar-v0", {"goal_velocity": 0.01}, [("goal_velocity", "0.01")])

    def test_mountain_car_continuous_steps_equal_gymnasium(self):
        self.compare_random_steps("MountainCarContinuous-v0")

    def test_mountain_car_continuous_goal_velocity_equals_gymnasium(self):
        self.compare_random_steps("MountainCarContinuous-v0", {"goal_velocity": 0.01}, [("goal_velocity", "0.01")])

    def test_acrobot_steps_equal_gymnasium(self):
        self.compare_random_steps("Acrobot-v1")

    def test_acrobot_nips_dynamics_equal_gymnasium(self):
        # book_or_nips is a class attribute in Gymnasium, not a constructor argument.
        saved = acrobot.AcrobotEnv.book_or_nips
        acrobot.AcrobotEnv.book_or_nips = "nips"
        try:
            self.compare_random_steps("Acrobot-v1", {}, [("book_or_nips", "nips")])
        finally:
            acrobot.AcrobotEnv.book_or_nips = saved

    def test_pendulum_steps_equal_gymnasium(self):
        self.compare_random_steps("Pendulum-v1")

    def test_pendulum_gravity_equals_gymnasium(self):
        self.compare_random_steps("Pendulum-v1", {"g": 9.81}, [("g", "9.81")])

    def test_seeded_resets_equal_gymnasium(self):
        for env_id in ("CartPole-v1", "MountainCar-v0", "MountainCarContinuous-v0", "Acrobot-v1", "Pendulum-v1"):
            with self.subTest(env_id):
                self.compare_seeded_starts(env_id)

    def test_step_limits_are_gymnasiums(self):
        header = (ROOT / "environments" / "classic_control.h").read_text()
        names = {"CartPole-v1": "kCartPoleStepLimit", "MountainCar-v0": "kMountainCarStepLimit",
                 "MountainCarContinuous-v0": "kMountainCarContinuousStepLimit", "Acrobot-v1": "kAcrobotStepLimit",
                 "Pendulum-v1": "kPendulumStepLimit"}
        for env_id, constant in names.items():
            found = re.search(rf"{constant} = (\d+);", header)
            self.assertIsNotNone(found, constant)
            self.assertEqual(int(found.group(1)), gymnasium.spec(env_id).max_episode_steps, env_id)


if __name__ == "__main__":
    unittest.main()
