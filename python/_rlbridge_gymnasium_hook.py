"""Run by rlbridge-gymnasium.pth at interpreter start: registers rlbridge's Gymnasium ids right after
``gymnasium`` is imported, so ``gymnasium.make("rlbridge/grid-v0")`` works without ``import rlbridge``.

Gymnasium 1.x no longer loads the ``gymnasium.envs`` entry point group (0.26-0.29 did; pyproject.toml
still declares it for them). This costs nothing until gymnasium is imported: it only adds a finder
that wraps the loading of that one module, then removes itself."""

import importlib.abc
import importlib.machinery
import sys
import warnings


class _RegisterAfterGymnasium(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path, target=None):
        if fullname != "gymnasium":
            return None
        sys.meta_path.remove(self)
        spec = importlib.machinery.PathFinder.find_spec(fullname, path)
        if spec is None or spec.loader is None:
            return spec
        load = spec.loader.exec_module

        def exec_module(module):
            load(module)
            try:
                import rlbridge  # noqa: F401 (its import registers the ids)
            except Exception as error:  # a broken rlbridge must not break gymnasium
                warnings.warn(f"rlbridge's Gymnasium environments are not registered: {error}", stacklevel=2)

        spec.loader.exec_module = exec_module
        return spec


if not any(isinstance(finder, _RegisterAfterGymnasium) for finder in sys.meta_path):
    sys.meta_path.insert(0, _RegisterAfterGymnasium())
