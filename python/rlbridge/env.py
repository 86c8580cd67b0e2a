"""Any rlbridge environment as a ``gymnasium.Env``, built from its description (one generic class;
``gymnasium.make("rlbridge/<name>-v0", **parameters)`` makes it)."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from rlbridge import _native
from rlbridge._registry import parameters_to_text
from rlbridge.spaces import flat_actions, observation_from, space_from


# Exactly these types take the Discrete fast path (bool, a subclass of int, and other objects go the
# checked way, which refuses a bool as it refuses any non-integer dtype).
_PLAIN_INTS = (int, np.int64, np.int32)


class RlbridgeEnv(gym.Env):
    """The rlbridge environment ``name`` with ``parameters`` (the registry's, checked as
    ``rlbridge run --env.NAME VALUE`` checks them; a bad one raises ValueError with the CLI's message).

    * Spaces: int dimensions as Discrete/MultiDiscrete, double ones as a float64 Box with the
      described bounds (±inf where unknown).
    * ``reset(seed=s)`` reseeds the environment's random stream (the experiment's "environment"
      stream of master seed s): the same seed gives the same episode. Without a seed the stream goes on.
    * ``terminated`` is the environment's own end; a step limit (``max_episode_steps`` of
      ``gymnasium.make``) ends an episode as ``truncated``.
    * ``info`` holds the environment's reported values (``rlbridge list`` shows them) that have a value.
    * ``render_mode="rgb_array"``: ``render()`` returns the presenter's picture, H x W x 3 uint8.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, name: str, render_mode: str | None = None, render_width: int = 400,
                 render_height: int = 400, **parameters: Any) -> None:
        self._native = _native.Environment(name, parameters_to_text(parameters))
        self.name = name
        self.metadata = {"render_modes": ["rgb_array"] if self._native.has_presenter else [], "render_fps": 30}
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"{name}: render_mode {render_mode!r} is not one of {self.metadata['render_modes']}"
                             + ("" if self._native.has_presenter else " (it has no presenter)"))
        self.render_mode = render_mode
        self._render_size = (int(render_width), int(render_height))
        description = self._native.spaces
        self.observation_space = space_from(description["observation_type"], description["observation"],
                                            f"{name}'s observation")
        self.action_space = space_from(description["action_type"], description["action"], f"{name}'s action")
        low, high = description["reward"]
        self.reward_range = (-np.inf if low is None else low, np.inf if high is None else high)
        self.discount = description["discount"]
        self._ended = False
        self._started = False
        # The per-step fast paths (step()): a plain int for a Discrete action, and no info dict to
        # fill when the environment reports nothing (the names are fixed at construction).
        self._int_action = isinstance(self.action_space, gym.spaces.Discrete)
        self._reports = bool(self._native.reported())

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self._native.seed(int(seed) % 2**64)
        elif not self._started:
            self._native.seed(int(self.np_random.integers(2**63)))
        self._started = True
        self._ended = False
        return observation_from(self.observation_space, self._native.reset()), self._info()

    def step(self, action: Any):
        if not self._started:
            raise RuntimeError(f"{self.name}: step() before reset(); call reset() first")
        if self._ended:
            raise RuntimeError(f"{self.name}: step() after the episode terminated; call reset() first")
        if self._int_action and type(action) in _PLAIN_INTS:
            observation, reward, terminated = self._native.step_int(action)
        else:
            observation, reward, terminated = self._native.step(flat_actions(self.action_space, action, None, self.name))
        self._ended = terminated
        return observation_from(self.observation_space, observation), reward, terminated, False, self._info()

    def render(self):
        if self.render_mode is None:
            gym.logger.warn(f"{self.name}: render() without a render_mode; make it with render_mode='rgb_array'")
            return None
        return self._native.render(*self._render_size)

    def _info(self) -> dict[str, float]:
        if not self._reports:
            return {}
        return {name: value for name, value in self._native.reported() if value is not None}

    def parameters(self) -> dict[str, str]:
        """The environment's parameter values now, as text."""
        return self._native.parameters()
