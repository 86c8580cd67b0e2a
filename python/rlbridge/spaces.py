"""Gymnasium spaces from an rlbridge description, and actions checked against them.

int elements: one dimension is ``Discrete(max - min + 1, start=min)``, several ``MultiDiscrete``;
double elements: ``Box`` of float64 with the described bounds (an unknown bound is ±inf)."""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np
from gymnasium import spaces


def space_from(element_type: str, bounds: Sequence[tuple], who: str) -> spaces.Space:
    if element_type == "int":
        for i, (low, high) in enumerate(bounds):
            if low is None or high is None:
                raise ValueError(f"{who}: int dimension {i} has no {'minimum' if low is None else 'maximum'}; "
                                 f"a Discrete space needs both")
        lows = np.array([int(low) for low, _ in bounds], dtype=np.int64)
        counts = np.array([int(high) - int(low) + 1 for low, high in bounds], dtype=np.int64)
        if len(bounds) == 1:
            return spaces.Discrete(int(counts[0]), start=int(lows[0]))
        return spaces.MultiDiscrete(counts, start=lows)
    low = np.array([-np.inf if b is None else b for b, _ in bounds], dtype=np.float64)
    high = np.array([np.inf if b is None else b for _, b in bounds], dtype=np.float64)
    return spaces.Box(low=low, high=high, dtype=np.float64)


def observation_from(space: spaces.Space, flat: np.ndarray) -> Any:
    """The native flat array as an element of ``space`` (Discrete: an np.int64 scalar)."""
    if isinstance(space, spaces.Discrete):
        return np.int64(flat[0])
    return flat


def flat_actions(space: spaces.Space, action: Any, batch: int | None, who: str) -> np.ndarray:
    """``action`` (one, or ``batch`` of them) as the contiguous int64/float64 array the native side
    reads. Raises TypeError for a wrong dtype, ValueError for a wrong shape; the native side then
    checks NaN and the bounds."""
    array = np.asarray(action)
    shape = space.shape if batch is None else (batch, *space.shape)
    if isinstance(space, (spaces.Discrete, spaces.MultiDiscrete)):
        if array.dtype.kind not in "iu":
            raise TypeError(f"{who}: an action of {space} must be integer, got {array.dtype} {_show(action)}")
        dtype = np.int64
    else:
        if array.dtype.kind not in "iuf":
            raise TypeError(f"{who}: an action of {space} must be floating point, got {array.dtype} {_show(action)}")
        dtype = np.float64
    if array.shape != shape and not (batch is None and array.size == 1 and shape in ((), (1,))):
        raise ValueError(f"{who}: action shape {array.shape} does not fit {space} (expected {shape}): {_show(action)}")
    return np.ascontiguousarray(array, dtype=dtype).reshape(-1)


def _show(action: Any) -> str:
    text = repr(action)
    return text if len(text) <= 80 else text[:77] + "..."


# ------------------------------------------------------------------------------------------------
# Any Gymnasium space -> an rlbridge description (rlbridge.Agent, rlbridge.run). The rules are
# rlglue.gymnasium.spaces' (the RL-Glue bridge's task specs), kept here too because the rlbridge
# wheel does not ship rlglue; tests/native_module/test_agent_spaces.py checks that both agree:
#
#     Discrete(n, start)           one int dimension [start, start+n-1]
#     MultiDiscrete(nvec, start)   one int dimension per element, C order
#     MultiBinary(n)               int dimensions [0, 1]
#     Box, floating dtype          one double dimension per element, C order (any rank: flattened),
#                                  +-inf kept as unknown bounds
#     Box, integer dtype           int dimensions, bounds clipped to 32 bits
#     Dict / Tuple of float Boxes  doubles of gymnasium.spaces.flatten (a concatenation)
#     anything else                ValueError naming the space (Text, Graph, Sequence, a Dict
#                                  holding a Discrete, ...)

INT32_MIN, INT32_MAX = -(2 ** 31), 2 ** 31 - 1


def _bound(value: float) -> float | None:
    return None if not np.isfinite(value) else float(value)


class FlatSpace:
    """One Gymnasium space as rlbridge sees it: ``element`` ("int" or "double"), ``bounds`` (one
    (low, high) per dimension, None where unknown), and its values to and from flat arrays."""

    def __init__(self, space: spaces.Space, role: str) -> None:
        self.space, self.role = space, role
        self._nested = False
        if isinstance(space, spaces.Discrete):
            start = int(space.start)
            self.element, self.bounds = "int", [(start, start + int(space.n) - 1)]
        elif isinstance(space, spaces.MultiDiscrete):
            start = np.broadcast_to(space.start, space.nvec.shape).ravel()
            self.element = "int"
            self.bounds = [(int(lo), int(lo + n - 1)) for lo, n in zip(start, space.nvec.ravel())]
        elif isinstance(space, spaces.MultiBinary):
            self.element, self.bounds = "int", [(0, 1)] * int(np.prod(space.shape))
        elif isinstance(space, spaces.Box) and np.issubdtype(space.dtype, np.floating):
            self.element = "double"
            self.bounds = [(_bound(lo), _bound(hi)) for lo, hi in zip(space.low.ravel(), space.high.ravel())]
        elif isinstance(space, spaces.Box) and np.issubdtype(space.dtype, np.integer):
            self.element = "int"
            self.bounds = [(int(max(lo, INT32_MIN)), int(min(hi, INT32_MAX)))
                           for lo, hi in zip(space.low.ravel(), space.high.ravel())]
        elif isinstance(space, (spaces.Dict, spaces.Tuple)) and _float_boxes_only(space):
            flat = spaces.flatten_space(space)
            self.element, self._nested = "double", True
            self.bounds = [(_bound(lo), _bound(hi)) for lo, hi in zip(flat.low, flat.high)]
        else:
            raise ValueError(
                f"the {role} space {space} ({type(space).__name__}) has no rlbridge description: rlbridge "
                f"has int and double dimensions only (Discrete, MultiDiscrete, MultiBinary, Box, and Dict/Tuple "
                f"of float Boxes, flattened); wrap the environment so that its {role}s are arrays")
        if not self.bounds:
            raise ValueError(f"the {role} space {space} has no elements")
        self.dtype = np.int64 if self.element == "int" else np.float64

    def flatten(self, value: Any, who: str) -> np.ndarray:
        """``value`` as the contiguous 1-D int64/float64 array the native side reads. TypeError for
        a wrong dtype, ValueError for a wrong shape; the native side checks NaN and the bounds."""
        if self._nested:
            try:
                value = spaces.flatten(self.space, value)
            except (KeyError, TypeError, ValueError, IndexError) as error:
                raise ValueError(f"{who}: {self.role} {_show(value)} does not fit {self.space}: {error}") from None
        array = np.asarray(value)
        kinds = "iub" if self.element == "int" else "iuf"
        if array.dtype.kind not in kinds:
            raise TypeError(f"{who}: a {self.role} of {self.space} must be "
                            f"{'integer' if self.element == 'int' else 'a number'}, got {array.dtype} {_show(value)}")
        if array.size != len(self.bounds) or (array.shape != self.space.shape and array.ndim > 0 and not self._nested):
            raise ValueError(f"{who}: {self.role} shape {array.shape} does not fit {self.space} "
                             f"(expected {self.space.shape}): {_show(value)}")
        return np.ascontiguousarray(array, dtype=self.dtype).reshape(-1)

    def unflatten(self, flat: np.ndarray) -> Any:
        """A flat native array as an element of the space: an int for Discrete, else an ndarray of
        the space's dtype and shape (a dict/tuple for Dict/Tuple)."""
        if isinstance(self.space, spaces.Discrete):
            return int(flat[0])
        if self._nested:
            return spaces.unflatten(self.space, np.asarray(flat, dtype=np.float64))
        return np.asarray(flat, dtype=self.space.dtype).reshape(self.space.shape)


def estimate_observation_stats(env: Any, observation: FlatSpace, steps: int, seed: int = 0) -> list[tuple[float, float]]:
    """Average and standard deviation of each observation element over ``steps`` steps of random
    actions (rlglue.gymnasium's ``--stats-steps``, the same procedure)."""
    env.action_space.seed(seed)
    value, _ = env.reset(seed=seed)
    rows = []
    for _ in range(steps):
        rows.append(observation.flatten(value, "observation_stats"))
        value, _, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            value, _ = env.reset()
    table = np.asarray(rows, dtype=np.float64)
    std = np.maximum(table.std(axis=0), 1e-6)  # a constant element still normalises
    return [(float(m), float(s)) for m, s in zip(table.mean(axis=0), std)]


def _float_boxes_only(space: spaces.Space) -> bool:
    if isinstance(space, spaces.Box):
        return np.issubdtype(space.dtype, np.floating)
    if isinstance(space, (spaces.Dict, spaces.Tuple)):
        subs = space.spaces.values() if isinstance(space, spaces.Dict) else space.spaces
        return all(_float_boxes_only(sub) for sub in subs)
    return False


def description_from(observation_space: spaces.Space, action_space: spaces.Space,
                     reward_range: tuple[float, float] | None = None, discount: float = 1.0,
                     observation_stats: Sequence[tuple[float, float]] | None = None) -> tuple[dict, FlatSpace, FlatSpace]:
    """The rlbridge description of a pair of Gymnasium spaces (the problem type picks the agent's
    registration: "int-int", "double-int" or "double-double"), and the two FlatSpaces. ValueError
    names a space without a description, or a pair that is no rlbridge problem type.

    ``observation_stats``: (average, standard deviation) per observation element, which agents that
    normalise their inputs (the neural actor-critic) need where a Box bound is infinite."""
    observation = FlatSpace(observation_space, "observation")
    action = FlatSpace(action_space, "action")
    stats = []
    if observation_stats is not None:
        stats = [(float(mean), float(std)) for mean, std in observation_stats]
        if len(stats) != len(observation.bounds):
            raise ValueError(f"observation_stats has {len(stats)} (average, standard deviation) pairs; the observation "
                             f"space {observation_space} has {len(observation.bounds)} elements")
        if not all(np.isfinite(mean) and np.isfinite(std) and std > 0 for mean, std in stats):
            raise ValueError(f"observation_stats {stats}: each average must be finite and each standard deviation "
                             f"finite and positive")
    if observation.element == "int" and action.element == "double":
        raise ValueError(f"int observations ({observation_space}) with double actions ({action_space}) are no rlbridge "
                         f"problem type (int-int, double-int, double-double); give the observations a float Box")
    low, high = reward_range if reward_range is not None else (-np.inf, np.inf)
    description = {
        "problem_type": f"{observation.element}-{action.element}",
        "observation": observation.bounds,
        "action": action.bounds,
        "reward": (_bound(low), _bound(high)),
        "discount": float(discount),
        "observation_stats": stats,
    }
    return description, observation, action
