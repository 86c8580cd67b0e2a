"""N rlbridge environments as one native ``gymnasium.vector.VectorEnv``:
``gymnasium.make_vec("rlbridge/<name>-v0", num_envs=N, vectorization_mode="vector_entry_point")``.

The N C++ environments step in C++ with the GIL released, writing into arrays allocated once.
Autoreset is Gymnasium 1.x's default NEXT_STEP mode (``metadata["autoreset_mode"]``): the step
after a sub-environment terminated or was truncated resets it, ignoring its action, and returns its
first observation with reward 0 and both flags False. ``reset(seed=s)`` seeds sub-environment i with
s + i, as SyncVectorEnv does, so both give the same trajectories step for step."""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from rlbridge import _native
from rlbridge._registry import parameters_to_text
from rlbridge.spaces import flat_actions, space_from


class RlbridgeVectorEnv(VectorEnv):
    """``num_envs`` copies of the rlbridge environment ``name`` with the same ``parameters``.

    ``copy=False`` (the default) returns the native output arrays themselves: no allocation per step,
    but the next ``step``/``reset`` overwrites them, so copy what you keep. ``copy=True`` returns
    fresh arrays, as SyncVectorEnv does by default. ``num_threads`` threads step slices of the
    environments (1 by default: on small N or cheap environments the hand-over costs more than it
    saves; tests/bench/python/env_step_speed.py measures both). Results do not depend on it."""

    def __init__(self, name: str, num_envs: int = 1, max_episode_steps: int | None = None,
                 render_mode: str | None = None, copy: bool = False, num_threads: int = 1,
                 **parameters: Any) -> None:
        if render_mode is not None:
            raise ValueError(f"{name}: the native vector environment does not render; use "
                             f"vectorization_mode='sync' for render_mode={render_mode!r}")
        if not isinstance(num_envs, (int, np.integer)) or isinstance(num_envs, bool):
            raise TypeError(f"num_envs must be an int, got {num_envs!r}")
        self.name = name
        self._native = _native.VectorEnvironment(name, parameters_to_text(parameters), int(num_envs),
                                                 int(max_episode_steps or 0), int(num_threads))
        self.num_envs = int(num_envs)
        self.metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}
        self.render_mode = None
        description = self._native.spaces
        self.single_observation_space = space_from(description["observation_type"], description["observation"],
                                                   f"{name}'s observation")
        self.single_action_space = space_from(description["action_type"], description["action"],
                                              f"{name}'s action")
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._copy = copy
        observations = self._native.observations
        # Discrete observations batch to shape (N,), not (N, 1): a view of the same buffer.
        self._observations = observations.reshape(self.observation_space.shape)
        self._rewards = self._native.rewards
        self._terminated = self._native.terminated
        self._truncated = self._native.truncated
        self._started = False

    def reset(self, *, seed: int | Sequence[int | None] | None = None, options: dict[str, Any] | None = None):
        # The VectorEnv's own generator (fallback seeds) takes an int seed only; a list seeds each.
        super().reset(seed=int(seed) if isinstance(seed, (int, np.integer)) else None)
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"{len(seeds)} seeds for {self.num_envs} environments")
        seeds = [None if s is None else int(s) % 2**64 for s in seeds]
        self._native.reset(seeds, int(self.np_random.integers(2**62)))
        self._started = True
        return self._out(self._observations), {}

    def step(self, actions: Any):
        if not self._started:
            raise RuntimeError(f"{self.name}: step() before reset(); call reset() first")
        flat = flat_actions(self.single_action_space, actions, self.num_envs, self.name)
        self._native.step(flat)
        return (self._out(self._observations), self._out(self._rewards), self._out(self._terminated),
                self._out(self._truncated), {})

    def _out(self, array: np.ndarray) -> np.ndarray:
        return array.copy() if self._copy else array

    def reported(self, index: int) -> dict[str, float]:
        """Sub-environment ``index``'s reported values that have a value (the single env's info)."""
        return {name: value for name, value in self._native.reported(index) if value is not None}
