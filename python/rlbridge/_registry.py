"""The native registry as Python data, and Python values as the registry's parameter text."""

from __future__ import annotations

import math
from typing import Any, Mapping

from rlbridge import _native


def components(kind: str = "all") -> list[dict]:
    """Every registered component: ``kind`` (agent/environment), ``name``, ``description``,
    ``problem_type`` ("int-int", "double-int", "double-double"), ``origin`` ("built-in" or the plugin
    file), ``parameters`` (name, type, value, default, domain, description, changeable) and
    ``reported`` (the values it publishes: name, description, cadence)."""
    return _native.components(kind)


def environments() -> list[dict]:
    """``components("environment")``."""
    return _native.components("environment")


def load_plugin(path: str | "os.PathLike[str]") -> list[str]:
    """Loads a plugin library like ``rlbridge --plugin FILE`` and registers its environments with
    Gymnasium; returns the names of its components. Raises ``ValueError`` with the loader's message
    for a file that is not an rlbridge plugin of this version."""
    from rlbridge.registration import register_environments

    names = _native.load_plugin(str(path))
    register_environments()
    return names


def parameters_to_text(parameters: Mapping[str, Any]) -> dict[str, str]:
    """Keyword arguments as the registry's parameter text ("0.1", "true", "cichosz-phd"); the
    registry parses and checks them exactly as ``rlbridge run --env.NAME VALUE`` does."""
    text = {}
    for name, value in parameters.items():
        if isinstance(value, bool):
            text[name] = "true" if value else "false"
        elif isinstance(value, int):
            text[name] = str(value)
        elif isinstance(value, float):
            text[name] = repr(value) if math.isfinite(value) else str(value)
        elif isinstance(value, str):
            text[name] = value
        else:
            raise TypeError(f"parameter '{name}': {type(value).__name__} {value!r} is not a bool, int, float or str")
    return text
