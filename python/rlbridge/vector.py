"""N rlbridge environments as one native ``gymnasium.vector.VectorEnv``:
``gymnasium.make_vec("rlbridge/<name>-v0", num_envs=N, vectorization_mode="vector_entry_point")``.

The N C++ environments step in C++ with the GIL released, writing into arrays allocated once.
Autoreset is Gymnasium 1.x's default NEXT_STEP mode (``metadata["autoreset_mode"]``): the step
after a sub-environment terminated or was truncated resets it, ignoring its action, and returns its
first observation with reward 0 and both flags False. ``reset(seed=s)`` seeds sub-environment i with
s + i, as SyncVectorEnv does, so both give the same trajectories step for step.

``infos`` are what SyncVectorEnv makes of the single environments' infos (their reported values):
``infos[name]`` a float64 array of every sub-environment's value, ``infos["_" + name]`` the bool mask
of those that have one (0 where not); a value no sub-environment has is left out, so an environment
that reports nothing gives ``{}``. ``render()`` (``render_mode="rgb_array"``) returns the tuple of
the sub-environments' frames, as SyncVectorEnv does."""

from __future__ import annotations

from typing import Any, Sequence

import gymnasium as gym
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
                 render_width: int = 400, render_height: int = 400, **parameters: Any) -> None:
        if not isinstance(num_envs, (int, np.integer)) or isinstance(num_envs, bool):
            raise TypeError(f"num_envs must be an int, got {num_envs!r}")
        self.name = name
        self._native = _native.VectorEnvironment(name, parameters_to_text(parameters), int(num_envs),
                                                 int(max_episode_steps or 0), int(num_threads))
        self.num_envs = int(num_envs)
        render_modes = ["rgb_array"] if self._native.has_presenter else []
        if render_mode is not None and render_mode not in render_modes:
            raise ValueError(f"{name}: render_mode {render_mode!r} is not one of {render_modes}"
                             + ("" if render_modes else " (it has no presenter)"))
        self.metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": render_modes, "render_fps": 30}
        self.render_mode = render_mode
        self._render_size = (int(render_width), int(render_height))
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
        # Row j of the native buffers is reported value j of every sub-environment: the info arrays
        # as views, so a step whose values are all there hands out the same dict's entries again.
        values, present = self._native.reported_values, self._native.reported_present
        self._reported = [(value_name, values[j], "_" + value_name, present[j])
                          for j, value_name in enumerate(self._native.reported_names)]
        self._full_infos = {key: array for value_name, value, mask_key, mask in self._reported
                            for key, array in ((value_name, value), (mask_key, mask))}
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
        return self._out(self._observations), self._infos(all(mask.all() for *_, mask in self._reported))

    def step(self, actions: Any):
        if not self._started:
            raise RuntimeError(f"{self.name}: step() before reset(); call reset() first")
        flat = flat_actions(self.single_action_space, actions, self.num_envs, self.name)
        all_reported = self._native.step(flat)
        return (self._out(self._observations), self._out(self._rewards), self._out(self._terminated),
                self._out(self._truncated), self._infos(all_reported))

    def render(self) -> tuple[np.ndarray, ...] | None:
        """Every sub-environment's frame (H x W x 3 uint8, render_width x render_height), as a tuple."""
        if self.render_mode is None:
            gym.logger.warn(f"{self.name}: render() without a render_mode; make it with render_mode='rgb_array'")
            return None
        return tuple(self._native.render(i, *self._render_size) for i in range(self.num_envs))

    def _infos(self, all_reported: bool) -> dict[str, np.ndarray]:
        # A fresh dict each call (a caller may add to it), over the same arrays unless copy=True.
        if all_reported and not self._copy:
            return dict(self._full_infos)
        infos = {}
        for value_name, value, mask_key, mask in self._reported:
            if all_reported or mask.any():
                infos[value_name], infos[mask_key] = (value.copy(), mask.copy()) if self._copy else (value, mask)
        return infos

    def _out(self, array: np.ndarray) -> np.ndarray:
        return array.copy() if self._copy else array

    def reported(self, index: int) -> dict[str, float]:
        """Sub-environment ``index``'s reported values that have a value (the single env's info)."""
        return {name: value for name, value in self._native.reported(index) if value is not None}
