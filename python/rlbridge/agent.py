"""A registered rlbridge agent in a Python loop, with the paper's calls (COMPONENTS.md §2.4).

>>> env = gymnasium.make("CartPole-v1")
>>> agent = rlbridge.Agent("actor-critic", env.observation_space, env.action_space, seed=0, discount=0.99,
...                        observation_stats=[(0, 0.1), (0, 0.5), (0, 0.1), (0, 0.5)])
>>> observation, _ = env.reset(seed=0)
>>> agent.episode_started(observation)
>>> action = agent.get_action_when_learning(observation)
>>> next_observation, reward, terminated, truncated, _ = env.step(action)
>>> agent.learn(observation, action, reward, next_observation, terminated)
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np
from gymnasium import spaces

from rlbridge import _native
from rlbridge._registry import parameters_to_text
from rlbridge.spaces import description_from


class Agent:
    """The registered agent ``name`` for the problem type of these spaces (``actor-critic`` is tabular
    for Discrete/Discrete, neural for Box/Discrete, Gaussian for Box/Box; ``rlbridge.components("agent")``
    lists them), with ``parameters`` applied as ``rlbridge run --agent.NAME VALUE`` applies them (a bad
    name or value raises ValueError with the CLI's message).

    The experiment starts at construction (the agent's ExperimentStarted with the spaces' description;
    ``reward_range``, ``env_discount`` (the environment's described discount; ``discount`` is
    the agent's parameter) and ``observation_stats``, an (average, standard deviation) per
    observation element, complete it: the neural agents normalise their inputs by those, or by
    finite bounds, and refuse a Box with an infinite bound without them); ``experiment_ended()`` ends it. ``seed`` seeds the
    agent's random stream as ``rlbridge run --seed`` does (None: a fresh one).

    Observations and actions are elements of the spaces: an int for Discrete, arrays otherwise.
    A wrong dtype raises TypeError, a wrong shape, a NaN or an action outside the space ValueError.
    """

    def __init__(self, name: str, observation_space: spaces.Space, action_space: spaces.Space,
                 seed: int | None = None, *, reward_range: tuple[float, float] | None = None,
                 env_discount: float = 1.0, observation_stats: Sequence[tuple[float, float]] | None = None,
                 **parameters: Any) -> None:
        description, self._observation, self._action = description_from(observation_space, action_space,
                                                                         reward_range, env_discount, observation_stats)
        if seed is None:
            seed = int(np.random.SeedSequence().entropy) % 2**64
        elif not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"seed must be a non-negative int, not {seed!r}")
        self.name = name
        self.observation_space, self.action_space = observation_space, action_space
        self.problem_type = description["problem_type"]
        self._native = _native.Agent(name, description, parameters_to_text(parameters), int(seed) % 2**64)

    def episode_started(self, observation: Any) -> None:
        self._native.episode_started(self._observation.flatten(observation, self.name))

    def get_action_when_learning(self, observation: Any) -> Any:
        flat = self._native.get_action_when_learning(self._observation.flatten(observation, self.name))
        return self._action.unflatten(flat)

    def learn(self, observation: Any, action: Any, reward: float, next_observation: Any, terminated: bool) -> None:
        """One transition (core's Sample): ``terminated`` is the environment's own end; an episode
        cut by a step limit (``truncated``) learns with terminated=False, then ``episode_ended()``."""
        self._native.learn(self._observation.flatten(observation, self.name),
                           self._action.flatten(action, self.name), _reward(reward, self.name),
                           self._observation.flatten(next_observation, self.name), bool(terminated))

    def episode_ended(self) -> None:
        self._native.episode_ended()

    def experiment_ended(self) -> None:
        self._native.experiment_ended()

    def get_action_when_not_learning(self, observation: Any) -> Any:
        """The greedy/presented policy's action; it changes nothing the agent has learned."""
        flat = self._native.get_action_when_not_learning(self._observation.flatten(observation, self.name))
        return self._action.unflatten(flat)

    @property
    def parameters(self) -> dict[str, str]:
        """The parameter values now, as text."""
        return self._native.parameters()

    @property
    def reported(self) -> dict[str, float]:
        """The values the agent publishes (``rlbridge list`` shows them) that have a value now."""
        return {name: value for name, value in self._native.reported() if value is not None}

    def __repr__(self) -> str:
        return f"rlbridge.Agent({self.name!r}, {self.observation_space}, {self.action_space})"


def _reward(reward: Any, who: str) -> float:
    if isinstance(reward, (bool, np.bool_)) or not isinstance(reward, (int, float, np.integer, np.floating)):
        raise TypeError(f"{who}: reward must be a number, got {type(reward).__name__} {reward!r}")
    return float(reward)
