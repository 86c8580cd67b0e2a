"""Course-style RL-Glue on the network, both ways. Standard library only (NumPy arrays are
accepted as values when NumPy is there).

Course style is the in-process `RLGlue` interface of the Alberta RL courses and of PyPI's
rlglue-andnp, in either of its two spellings:

    Alberta        env_init(env_info), env_start() -> obs, env_step(a) -> (reward, obs, terminal),
                   env_cleanup(), env_message(m);
                   agent_init(agent_info), agent_start(obs) -> a, agent_step(reward, obs) -> a,
                   agent_end(reward), agent_cleanup(), agent_message(m)
    rlglue-andnp   start() -> obs, step(a) -> (obs, reward, terminated, truncated, extra);
                   start(obs) -> a, step(reward, obs, extra) -> a, end(reward, extra)

* CourseEnvironment / CourseAgent make such an object an RL-Glue environment / agent, to serve it
  (`python -m rlglue.serve env|agent module:Class`, rlglue.serve).
* RemoteEnvironment / RemoteAgent are the reverse: a course-style object backed by any RL-Glue
  environment / agent program (C, Java, Python, `rlbridge serve-env` / `serve-agent`). Each plays
  the core toward that one program (rlglue.network.peer), so it drops into the course's
  `RLGlue(env_class, agent_class)` or rlglue-andnp's `RlGlue(agent, env)`.

Values: an RL-Glue observation or action with one int is a Python int, with one double a float,
otherwise a list of its ints or doubles (ints and doubles together: a tuple (ints, doubles)).
Going out, an int, a float, a sequence of ints or one of floats, or such a tuple. A served
environment's task spec comes from `task_spec=` or the class's `task_spec` attribute: a course
environment has none of its own. A truncated rlglue-andnp episode ends as terminal (RL-Glue has
no truncation).
"""

import numbers

from rlglue.agent.Agent import Agent
from rlglue.environment.Environment import Environment
from rlglue.network.peer import DEFAULT_ACCEPT_TIMEOUT, DEFAULT_IO_TIMEOUT, AgentPeer, EnvironmentPeer
from rlglue.types import Action, Observation, Reward_observation_terminal
from rlglue.utils.TaskSpecVRLGLUE3 import TaskSpecParser


# ----------------------------------------------------------------------------------------------
# Values

def _is_int(value):
    return isinstance(value, numbers.Integral) and not isinstance(value, bool) or (
        hasattr(value, "dtype") and getattr(value.dtype, "kind", "") in "iub")


def to_abstract(value, cls, who="value"):
    """A course-style value (int, float, sequence, (ints, doubles)) as an Observation/Action."""
    result = cls()
    if isinstance(value, tuple) and len(value) == 2 and all(_is_sequence(v) for v in value):
        result.intArray = [int(v) for v in _flat(value[0])]
        result.doubleArray = [float(v) for v in _flat(value[1])]
        return result
    if isinstance(value, bool):
        value = int(value)
    if _is_sequence(value):
        items = list(_flat(value))
        if all(_is_int(v) for v in items) and (not hasattr(value, "dtype") or _is_int(value)):
            result.intArray = [int(v) for v in items]
        else:
            result.doubleArray = [_number(v, who) for v in items]
    elif _is_int(value):
        result.intArray = [int(value)]
    else:
        result.doubleArray = [_number(value, who)]
    return result


def from_abstract(abstract):
    """An Observation/Action as a course-style value (see the module's docstring)."""
    ints, doubles = list(abstract.intArray), list(abstract.doubleArray)
    if ints and doubles:
        return ints, doubles
    if len(ints) == 1:
        return int(ints[0])
    if len(doubles) == 1:
        return float(doubles[0])
    return [int(v) for v in ints] if ints else [float(v) for v in doubles]


def _is_sequence(value):
    return (hasattr(value, "__len__") and not isinstance(value, (str, bytes))) or hasattr(
        value, "tolist") and getattr(value, "ndim", 0) > 0


def _flat(value):
    if hasattr(value, "ravel"):
        return value.ravel().tolist()
    return value


def _number(value, who):
    try:
        return float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{who} {value!r} ({type(value).__name__}) is not a number, a sequence of "
                        f"numbers or an (ints, doubles) pair, so RL-Glue cannot carry it") from None


class SpecRanges:
    """The action (or observation) ranges of a task spec, to refuse values outside them."""

    def __init__(self, spec, side):
        parser = TaskSpecParser(spec)
        self.ints = self.doubles = None
        if parser.valid and spec:
            if side == "action":
                self.ints, self.doubles = parser.getIntActions(), parser.getDoubleActions()
            else:
                self.ints, self.doubles = parser.getIntObservations(), parser.getDoubleObservations()
        self.side = side

    def check(self, abstract, who):
        if self.ints is None or not (self.ints or self.doubles):
            return
        for name, values, ranges in (("ints", abstract.intArray, self.ints),
                                     ("doubles", abstract.doubleArray, self.doubles)):
            if len(values) != len(ranges):
                raise ValueError(f"{who}: {self.side} {abstract!r} has {len(values)} {name}; the "
                                 f"task spec says {len(ranges)}")
            for i, (value, (low, high)) in enumerate(zip(values, ranges)):
                if (not isinstance(low, str) and value < low) or (
                        not isinstance(high, str) and value > high):
                    raise ValueError(f"{who}: {self.side} {name}[{i}] = {value!r} is outside "
                                     f"the task spec's range [{low}, {high}]")


def _style(obj, alberta, andnp, kind):
    if all(hasattr(obj, name) for name in alberta):
        return "alberta"
    if all(hasattr(obj, name) for name in andnp):
        return "andnp"
    raise TypeError(f"{type(obj).__name__} is not a course-style {kind}: it needs "
                    f"{', '.join(alberta)} (Alberta courses) or {', '.join(andnp)} (rlglue-andnp)")


# ----------------------------------------------------------------------------------------------
# Course-style objects as RL-Glue components (served by rlglue.serve)

class CourseEnvironment(Environment):
    """A course-style environment as an RL-Glue environment."""

    def __init__(self, env, task_spec=None, env_info=None):
        self.env = env
        self.style = _style(env, ("env_start", "env_step"), ("start", "step"), "environment")
        self.spec = task_spec or getattr(env, "task_spec", None)
        if not self.spec:
            raise ValueError(f"{type(env).__name__}: a course-style environment has no task spec "
                             f"of its own; give one (task_spec=..., --task-spec, or a class "
                             f"attribute task_spec = 'VERSION RL-Glue-3.0 ...')")
        self.actions = SpecRanges(self.spec, "action")
        self.env_info = dict(env_info or {})
        self.name = type(env).__name__

    def env_init(self):
        if self.style == "alberta" and hasattr(self.env, "env_init"):
            self.env.env_init(self.env_info)
        return self.spec

    def env_start(self):
        observation = self.env.env_start() if self.style == "alberta" else self.env.start()
        return to_abstract(observation, Observation, f"{self.name}'s observation")

    def env_step(self, action):
        self.actions.check(action, f"{self.name}")
        value = from_abstract(action)
        if self.style == "alberta":
            reward, observation, terminal = self.env.env_step(value)
        else:
            observation, reward, terminal, truncated, _ = self.env.step(value)
            terminal = terminal or truncated
        return Reward_observation_terminal(float(reward), to_abstract(
            observation, Observation, f"{self.name}'s observation"), bool(terminal))

    def env_cleanup(self):
        if hasattr(self.env, "env_cleanup"):
            self.env.env_cleanup()

    def env_message(self, message):
        if hasattr(self.env, "env_message"):
            reply = self.env.env_message(message)
            return "" if reply is None else str(reply)
        return ""


class CourseAgent(Agent):
    """A course-style agent as an RL-Glue agent. agent_init gets agent_info plus "task_spec"."""

    def __init__(self, agent, agent_info=None):
        self.agent = agent
        self.style = _style(agent, ("agent_start", "agent_step", "agent_end"),
                            ("start", "step", "end"), "agent")
        self.agent_info = dict(agent_info or {})
        self.name = type(agent).__name__

    def agent_init(self, task_spec):
        if self.style == "alberta" and hasattr(self.agent, "agent_init"):
            self.agent.agent_init(dict(self.agent_info, task_spec=task_spec))

    def agent_start(self, observation):
        value = from_abstract(observation)
        action = (self.agent.agent_start(value) if self.style == "alberta"
                  else self.agent.start(value))
        return to_abstract(action, Action, f"{self.name}'s action")

    def agent_step(self, reward, observation):
        value = from_abstract(observation)
        action = (self.agent.agent_step(reward, value) if self.style == "alberta"
                  else self.agent.step(reward, value, {}))
        return to_abstract(action, Action, f"{self.name}'s action")

    def agent_end(self, reward):
        if self.style == "alberta":
            self.agent.agent_end(reward)
        else:
            self.agent.end(reward, {})

    def agent_cleanup(self):
        if hasattr(self.agent, "agent_cleanup"):
            self.agent.agent_cleanup()

    def agent_message(self, message):
        if hasattr(self.agent, "agent_message"):
            reply = self.agent.agent_message(message)
            return "" if reply is None else str(reply)
        return ""


# ----------------------------------------------------------------------------------------------
# RL-Glue programs as course-style objects

class RemoteEnvironment:
    """A course-style environment (both spellings) whose dynamics are the RL-Glue environment
    program that connects to (host, port); `port` 0 picks a free one (`.port`). The program is
    accepted at env_init (or the first start()), bounded by accept_timeout."""

    def __init__(self, host="127.0.0.1", port=4096, accept_timeout=DEFAULT_ACCEPT_TIMEOUT,
                 io_timeout=DEFAULT_IO_TIMEOUT):
        self.peer = EnvironmentPeer.listen(host, port, io_timeout)
        self.port = self.peer.port
        self.accept_timeout = accept_timeout
        self.task_spec = None
        self._actions = None

    def env_init(self, env_info=None):
        if not self.peer.connected:
            self.peer.accept(self.accept_timeout)
        self.task_spec = self.peer.env_init()
        self._actions = SpecRanges(self.task_spec, "action")

    def env_start(self):
        if self.task_spec is None:
            self.env_init()
        return from_abstract(self.peer.env_start())

    def env_step(self, action):
        abstract = to_abstract(action, Action, "action")
        self._actions.check(abstract, f"{self.peer.network.peer}")
        result = self.peer.env_step(abstract)
        return result.r, from_abstract(result.o), result.terminal != 0

    def env_cleanup(self):
        self.peer.env_cleanup()

    def env_message(self, message):
        return self.peer.env_message(message)

    # rlglue-andnp spelling
    def start(self):
        return self.env_start()

    def step(self, action):
        reward, observation, terminal = self.env_step(action)
        return observation, reward, terminal, False, {}

    def close(self):
        self.peer.close()


class RemoteAgent:
    """A course-style agent (both spellings) backed by the RL-Glue agent program that connects
    to (host, port). agent_init(agent_info) sends agent_info["task_spec"] (or the constructor's
    task_spec) as kAgentInit; the start/step/end spelling sends it at the first start()."""

    def __init__(self, host="127.0.0.1", port=4096, task_spec=None,
                 accept_timeout=DEFAULT_ACCEPT_TIMEOUT, io_timeout=DEFAULT_IO_TIMEOUT):
        self.peer = AgentPeer.listen(host, port, io_timeout)
        self.port = self.peer.port
        self.accept_timeout = accept_timeout
        self.task_spec = task_spec
        self._initialised = False

    def agent_init(self, agent_info=None):
        spec = (agent_info or {}).get("task_spec", self.task_spec)
        if not spec:
            raise ValueError("RemoteAgent: an RL-Glue agent needs the task spec at agent_init; "
                             "pass agent_info={'task_spec': ...} or RemoteAgent(task_spec=...)")
        if not self.peer.connected:
            self.peer.accept(self.accept_timeout)
        self.peer.agent_init(spec)
        self.task_spec, self._initialised = spec, True

    def agent_start(self, observation):
        if not self._initialised:
            self.agent_init()
        return from_abstract(self.peer.agent_start(to_abstract(observation, Observation)))

    def agent_step(self, reward, observation):
        return from_abstract(self.peer.agent_step(float(reward),
                                                  to_abstract(observation, Observation)))

    def agent_end(self, reward):
        self.peer.agent_end(float(reward))

    def agent_cleanup(self):
        self.peer.agent_cleanup()

    def agent_message(self, message):
        return self.peer.agent_message(message)

    # rlglue-andnp spelling
    def start(self, observation):
        return self.agent_start(observation)

    def step(self, reward, observation, extra=None):
        return self.agent_step(reward, observation)

    def end(self, reward, extra=None):
        self.agent_end(reward)

    def close(self):
        self.peer.close()
