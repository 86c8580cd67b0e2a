"""rlbridge from Python: the native registry and every rlbridge environment as a Gymnasium one.

>>> import gymnasium
>>> env = gymnasium.make("rlbridge/grid-v0", max_episode_steps=200, grid_type="cichosz-phd")
>>> envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=8, vectorization_mode="vector_entry_point")

``gymnasium.make`` finds the ids without ``import rlbridge`` (the installed ``rlbridge-gymnasium.pth``
registers them when gymnasium is imported). Components come from the registry of the C++ library
linked into ``rlbridge._native``: the built-in ones, every plugin on ``RLBRIDGE_PLUGIN_PATH`` (loaded
at import) and those of ``load_plugin(path)``.
"""

from __future__ import annotations

import os

# A build tree's module (CMake puts rlbridge._native under BUILD/python/rlbridge; the tests set
# RLBRIDGE_NATIVE_DIR to it), before an installed one: the tests then run this checkout's C++.
if os.environ.get("RLBRIDGE_NATIVE_DIR"):
    __path__.insert(0, os.environ["RLBRIDGE_NATIVE_DIR"])  # noqa: F821 (the package's own __path__)

from rlbridge import _native  # noqa: E402
from rlbridge._registry import components, environments, load_plugin, parameters_to_text  # noqa: E402
from rlbridge.registration import gymnasium_id, register_environments  # noqa: E402

__all__ = [
    "Agent",
    "RunResult",
    "components",
    "environments",
    "gymnasium_id",
    "load_plugin",
    "parameters_to_text",
    "register_environments",
    "run",
]


def _load_plugin_path() -> None:
    search_path = os.environ.get("RLBRIDGE_PLUGIN_PATH")
    if search_path:
        for file in _native.plugins_on_search_path(search_path):
            _native.load_plugin(file)


_load_plugin_path()
register_environments()


def __getattr__(name: str):
    # The Gymnasium classes import gymnasium.Env; loaded on first use, so that the registration
    # hook (run while gymnasium itself imports) needs only gymnasium's registry.
    if name == "RlbridgeEnv":
        from rlbridge.env import RlbridgeEnv

        return RlbridgeEnv
    if name == "RlbridgeVectorEnv":
        from rlbridge.vector import RlbridgeVectorEnv

        return RlbridgeVectorEnv
    if name == "Agent":
        from rlbridge.agent import Agent

        return Agent
    if name in ("run", "RunResult", "RunRecord"):
        # Not "rlbridge.run": importing a submodule of that name would shadow the function.
        from rlbridge import runs as run_module

        return getattr(run_module, name)
    raise AttributeError(f"module 'rlbridge' has no attribute '{name}'")
