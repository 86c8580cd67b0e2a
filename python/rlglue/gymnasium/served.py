"""Any Gymnasium environment as an RL-Glue environment (`python -m rlglue.gymnasium serve`).

RL-Glue has no truncation: an episode Gymnasium truncates (a TimeLimit, say CartPole-v1's 500
steps) ends as terminal on the wire. The experiment's own step limit (`RL_episode(n)`,
`rlbridge experiment --max-steps`) cuts episodes off as usual.
"""

import math
import sys

import gymnasium
import numpy as np

from rlglue.environment.Environment import Environment
from rlglue.gymnasium.spaces import codec_for, task_spec
from rlglue.types import Observation, Reward_observation_terminal

CONTROL_PREFIX = "rlbridge/1"  # proxies/control_messages.h: the seed command rlbridge proxies send


class EnvironmentRaised(RuntimeError):
    """The Gymnasium environment raised; the session cannot continue."""


class GymnasiumEnvironment(Environment):
    """Serves `env` (a gymnasium.Env) to an RL-Glue core. Observations and actions go through
    the codecs of rlglue.gymnasium.spaces; `seed` seeds the first reset (later resets continue the
    environment's stream), and `rlbridge/1 seed N` reseeds the next one."""

    def __init__(self, env, seed=None, discount=1.0, name=None, stats=None):
        self.env = env
        self.name = name or (env.spec.id if env.spec is not None else type(env).__name__)
        # Refused here, at start, naming the space.
        self.observations = codec_for(env.observation_space, "observation")
        self.actions = codec_for(env.action_space, "action")
        self.discount = discount
        self.next_seed = seed
        self.truncations = 0
        # [(average, standard deviation)] per observation number, for agents that normalise
        # inputs (rlbridge's neural agents refuse an unbounded dimension without them).
        self.stats = stats

    def task_spec(self):
        reward_range = getattr(self.env.unwrapped, "reward_range", None) or (-math.inf, math.inf)
        extra = f"gymnasium {self.name}"
        if self.stats:
            entries = ";".join(f"{mean!r},{std!r}" for mean, std in self.stats)
            actions = ";".join("?,?" for _ in range(self.actions.count))
            # proxies/description_taskspec.h: the stats word, first in EXTRA.
            extra = f"rlbridge:stats={entries}|{actions}|?,? {extra}"
        return task_spec(self.observations, self.actions, reward_range, self.discount, extra)

    def env_init(self):
        return self.task_spec()

    def env_start(self):
        seed, self.next_seed = self.next_seed, None
        observation, _ = self._call("reset", lambda: self.env.reset(seed=seed))
        return self.observations.to_rlglue(observation, Observation)

    def env_step(self, action):
        value = self.actions.from_rlglue(action)  # ValueError: the agent sent a bad action
        observation, reward, terminated, truncated, _ = self._call(
            "step", lambda: self.env.step(value))
        if truncated and not terminated:
            self.truncations += 1
        return Reward_observation_terminal(float(reward),
                                           self.observations.to_rlglue(observation, Observation),
                                           bool(terminated or truncated))

    def env_cleanup(self):
        pass

    def env_message(self, message):
        words = message.split()
        if not words or words[0] != CONTROL_PREFIX:
            return ""
        if words[1:] == ["hello"]:
            return f"{CONTROL_PREFIX} ok seed"
        if len(words) == 3 and words[1] == "seed" and words[2].isdigit():
            self.next_seed = int(words[2])
            return f"{CONTROL_PREFIX} ok"
        return f"{CONTROL_PREFIX} error unknown command {' '.join(words[1:])!r}"

    def _call(self, what, call):
        try:
            return call()
        except Exception as err:  # the environment's own bug: name it, end the session
            raise EnvironmentRaised(f"Gymnasium environment {self.name}: {what}() raised "
                                    f"{type(err).__name__}: {err}") from err


def estimate_stats(env_id, kwargs, steps, seed=0):
    """Average and standard deviation of each observation number over `steps` steps of random
    actions on a fresh copy of the environment (what the agent is told to normalise by)."""
    env = make(env_id, kwargs)
    try:
        codec = codec_for(env.observation_space, "observation")
        env.action_space.seed(seed)
        observation, _ = env.reset(seed=seed)
        rows = []
        for _ in range(steps):
            rows.append(_numbers(codec.to_rlglue(observation, Observation)))
            observation, _, terminated, truncated, _ = env.step(env.action_space.sample())
            if terminated or truncated:
                observation, _ = env.reset()
        table = np.asarray(rows, dtype=np.float64)
        std = np.maximum(table.std(axis=0), 1e-6)  # a constant number still normalises
        return [(float(m), float(s)) for m, s in zip(table.mean(axis=0), std)]
    finally:
        env.close()


def _numbers(abstract):
    return list(abstract.intArray) + list(abstract.doubleArray)


def make(env_id, kwargs):
    """gymnasium.make with `key=value` arguments; a module prefix (`pkg.mod:EnvId`) imports the
    module that registers a third-party id first, as gymnasium.make itself does."""
    try:
        return gymnasium.make(env_id, **kwargs)
    except gymnasium.error.Error as err:
        raise SystemExit(f"rlglue.gymnasium serve: cannot make {env_id!r}: {err}") from None


def parse_value(text):
    """`key=value` values: Python literals where they parse (1, 0.5, True, "x"), else the text."""
    import ast
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text


def serve(env_id, host=None, port=None, kwargs=None, seed=None, stats_steps=0,
          episodes_log=sys.stderr, **options):
    """Makes `env_id`, serves it to the core until kRLTerm, closes it. stats_steps > 0 estimates
    the observations' averages and standard deviations first (estimate_stats) and puts them in
    the task spec's EXTRA."""
    from rlglue.environment import EnvironmentLoader
    stats = estimate_stats(env_id, kwargs or {}, stats_steps) if stats_steps > 0 else None
    env = make(env_id, kwargs or {})
    try:
        served = GymnasiumEnvironment(env, seed=seed, stats=stats)
        print(f"rlglue.gymnasium: serving {env_id} as an RL-Glue environment: "
              f"{served.task_spec()}", file=episodes_log, flush=True)
        EnvironmentLoader.loadEnvironment(served, host, port, **options)
        return served
    finally:
        env.close()


__all__ = ["GymnasiumEnvironment", "EnvironmentRaised", "serve", "make", "parse_value",
           "estimate_stats"]
