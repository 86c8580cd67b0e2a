"""Registers every rlbridge environment with Gymnasium: ``rlbridge/<name>-v0``, or ``rlbridge/<name>``
for a name that is already a versioned Gymnasium id (``CartPole-v1``), which keeps that id's
default step limit. One generic entry point serves them all (rlbridge.env, rlbridge.vector)."""

from __future__ import annotations

import re

from gymnasium.envs.registration import register, registry

from rlbridge import _native

NAMESPACE = "rlbridge"
_VERSIONED = re.compile(r"-v\d+$")


def gymnasium_id(name: str) -> str:
    """The Gymnasium id of the rlbridge environment ``name``."""
    return f"{NAMESPACE}/{name}" if _VERSIONED.search(name) else f"{NAMESPACE}/{name}-v0"


def _default_max_episode_steps(name: str) -> int | None:
    # A name that is a Gymnasium id keeps Gymnasium's own step limit (CartPole-v1: 500).
    if _VERSIONED.search(name) and name in registry:
        return registry[name].max_episode_steps
    return None


def register_environments() -> list[str]:
    """Registers the environments not yet registered (plugins loaded since add theirs); returns
    every rlbridge id."""
    ids = []
    for row in _native.components("environment"):
        env_id = gymnasium_id(row["name"])
        ids.append(env_id)
        if env_id in registry:
            continue
        register(
            id=env_id,
            entry_point="rlbridge.env:RlbridgeEnv",
            vector_entry_point="rlbridge.vector:RlbridgeVectorEnv",
            max_episode_steps=_default_max_episode_steps(row["name"]),
            # RlbridgeEnv enforces reset-before-step itself, and its spaces and outputs are made from
            # the description (tests/native_module), so Gymnasium's OrderEnforcing and
            # PassiveEnvChecker layers would only add their cost to every step; make(...,
            # disable_env_checker=False) still adds the checker.
            order_enforce=False,
            disable_env_checker=True,
            kwargs={"name": row["name"]},
        )
    return ids
