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
