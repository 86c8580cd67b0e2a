"""``rlbridge.run``: a registered agent on a Python (Gymnasium) environment in the native experiment
loop, writing the same report files as ``rlbridge run`` (core/runs, core/reporting).

>>> result = rlbridge.run(env="CartPole-v1", agent="actor-critic", episodes=200, seed=0, out="out",
...                       report="file=episodes.csv,every=episode,columns=episode;episode_length;episode_return",
...                       observation_stats=1000, discount=0.99, a_step_size=0.01, v_step_size=0.01, r_scalator=0.1)
>>> result.runs[0].returns[-10:], result.files
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import gymnasium as gym
import numpy as np

from rlbridge import _native
from rlbridge._registry import parameters_to_text
from rlbridge.agent import Agent
from rlbridge.spaces import FlatSpace, description_from, estimate_observation_stats


@dataclass
class RunRecord:
    """One run: ``seed`` (master seed + run - 1), ``outcome`` ("completed", "stopped", "failed"),
    the episodes and steps it took, and each finished episode's return and length."""

    run: int
    seed: int
    outcome: str
    error: str
    episodes: int
    total_steps: int
    returns: np.ndarray = field(repr=False)
    lengths: np.ndarray = field(repr=False)


@dataclass
class RunResult:
    runs: list[RunRecord]
    files: list[Path]  # every report written: per report its runs, then the aggregates (runs > 1)
    stopped: bool


def run(env: Any, agent: str = "actor-critic", episodes: int | None = None, total_steps: int | None = None,
        max_steps: int | None = None, seed: int = 0, runs: int = 1, report: str | Sequence[str] | None = None,
        out: str | os.PathLike[str] | None = None, agent_parameters: dict[str, Any] | None = None,
        observation_stats: int | Sequence[tuple[float, float]] | None = None, **kwargs: Any) -> RunResult:
    """Runs ``agent`` (a registered name) on ``env`` in the native loop and writes the reports.

    * ``env``: a ``gymnasium.Env``, a Gymnasium id (``gymnasium.make`` per run) or a callable making
      one (called per run). Runs are sequential, on this thread: one interpreter steps every Python
      environment anyway, and Ctrl-C is seen on the main thread only. An env instance is reused by
      every run; each run's first ``reset`` gets its seed (``seed + run - 1``), later ones none.
    * ``episodes``, ``total_steps``: ``rlbridge run --episodes/--total-steps`` (None: the experiment's
      defaults, 2000 episodes). ``max_steps``: a step limit per episode; None leaves it to the
      environment (its TimeLimit's truncation ends an episode as the limit would).
    * ``report``: one or more ``--report`` specs (default ``file=episodes.csv,every=episode,...``),
      relative files inside ``out`` (default: the current folder; existing files are replaced).
    * Agent parameters: ``agent_parameters={...}`` and/or keyword arguments, as ``--agent.NAME VALUE``.
    * ``observation_stats``: (average, standard deviation) per observation element, for the agents
      that normalise their inputs (the neural ones refuse an infinite Box bound without them), or N
      to estimate them from N random steps first (rlglue.gymnasium's ``--stats-steps``).

    Returns a RunResult; raises ValueError for bad input before any run starts, the environment's own
    exception (with a note saying where) if it raised, KeyboardInterrupt after Ctrl-C (the reports
    keep the complete rows), and RuntimeError if the agent failed.
    """
    if not isinstance(runs, int) or runs < 1:
        raise ValueError(f"runs must be an int of at least 1, not {runs!r}")
    if not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative int, not {seed!r}")
    parameters = {**(agent_parameters or {}), **kwargs}
    make = _env_maker(env, runs)
    probe = make()
    if isinstance(observation_stats, (int, np.integer)) and not isinstance(observation_stats, bool):
        steps = _count(observation_stats, "observation_stats")
        observation_stats = estimate_observation_stats(probe, FlatSpace(probe.observation_space, "observation"),
                                                       steps, int(seed))
    description, observation_space, action_space = description_from(
        probe.observation_space, probe.action_space, getattr(probe, "reward_range", None),
        observation_stats=observation_stats)
    # The agent once on these spaces with these parameters: a bad name, parameter or description
    # raises ValueError here, before any file is written.
    Agent(agent, probe.observation_space, probe.action_space, seed=int(seed), observation_stats=observation_stats,
          **parameters)
    name = probe.spec.id if probe.spec is not None else type(probe.unwrapped).__name__
    pairs = [(f"agent.{key}", text) for key, text in parameters_to_text(parameters).items()]
    pairs.append(("experiment.steps_per_episode", str(_count(max_steps, "max_steps", 0))))
    if episodes is not None:
        pairs.append(("experiment.episodes", str(_count(episodes, "episodes"))))
    elif total_steps is not None:
        pairs.append(("experiment.episodes", "0"))
    if total_steps is not None:
        pairs.append(("experiment.total_steps", str(_count(total_steps, "total_steps"))))
    reports = [report] if isinstance(report, str) else list(report or [])
    if out is not None:
        Path(out).mkdir(parents=True, exist_ok=True)

    envs = {"first": probe}

    def make_env(run_seed: int):
        environment = envs.pop("first") if "first" in envs else make()
        return _callables(environment, observation_space, action_space)

    outcome = _native.run_with_python_environment(agent, name, description, make_env, pairs, int(seed), runs,
                                                  reports, "" if out is None else os.fspath(out))
    records = [RunRecord(row["run"], row["seed"], row["outcome"], row["error"], row["episodes"], row["total_steps"],
                         np.asarray(row["returns"], dtype=np.float64), np.asarray(row["lengths"], dtype=np.int64))
               for row in outcome["runs"]]
    result = RunResult(records, [Path(file) for file in outcome["files"]], outcome["stopped"])
    failed = [record for record in records if record.outcome == "failed"]
    if failed:
        raise RuntimeError(f"rlbridge.run: run {failed[0].run} (seed {failed[0].seed}): {failed[0].error}; "
                           f"wrote {', '.join(map(str, result.files)) or 'nothing'}")
    return result


def _env_maker(env: Any, runs: int) -> Callable[[], gym.Env]:
    if isinstance(env, str):
        def make_id() -> gym.Env:
            try:
                return gym.make(env)
            except gym.error.Error as error:  # NameNotFound, VersionNotFound, ...: bad input
                raise ValueError(f"env {env!r}: {error}") from error
        return make_id
    if isinstance(env, gym.Env):
        return lambda: env
    if callable(env):
        def make() -> gym.Env:
            made = env()
            if not isinstance(made, gym.Env):
                raise TypeError(f"env factory {env!r} returned {type(made).__name__}, not a gymnasium.Env")
            return made
        return make
    raise TypeError(f"env must be a gymnasium.Env, a Gymnasium id or a callable making one, not {type(env).__name__}")


def _count(value: Any, what: str, none: int | None = None) -> int:
    if value is None and none is not None:
        return none
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise ValueError(f"{what} must be a non-negative int, not {value!r}")
    return int(value)


def _callables(env: gym.Env, observation: FlatSpace, action: FlatSpace):
    """reset(seed) and step(flat action) for the native PythonEnvironment, on flat arrays."""
    who = env.spec.id if env.spec is not None else type(env).__name__

    def reset(seed: int | None) -> np.ndarray:
        value, _ = env.reset(seed=None if seed is None else int(seed))
        return observation.flatten(value, who)

    def step(flat_action: np.ndarray):
        value, reward, terminated, truncated, _ = env.step(action.unflatten(flat_action))
        return observation.flatten(value, who), float(reward), bool(terminated), bool(truncated)

    return reset, step
