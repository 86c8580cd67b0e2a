"""Gymnasium spaces <-> the variables of an RL-Glue 3 task spec (TASKSPEC.md), and values of
one <-> observations/actions of the other.

    Box (float dtype)          DOUBLES, one (low high) per element, +-inf as NEGINF/POSINF
    Box (integer dtype)        INTS, one (low high) per element
    Discrete(n, start)         INTS (start start+n-1), one int
    MultiDiscrete(nvec, start) INTS, one (start start+n-1) per element
    MultiBinary(n)             INTS (n 0 1)
    Dict / Tuple of Boxes      DOUBLES of gymnasium.spaces.flatten (exact: a concatenation)
    anything else              refused, naming the space (Text, Graph, Sequence, a Dict or Tuple
                               holding a Discrete, ...: RL-Glue has no way to carry it exactly)

Back from a task spec (RLGlueEnv): one int with a finite range is Discrete, several ints with
finite ranges MultiDiscrete, ints with an open range a Box of int64, doubles a Box of float64,
ints and doubles together a Dict {"ints", "doubles"}; chars have no Gymnasium space and are
refused in actions, ignored in observations.
"""

import math

import numpy as np
from gymnasium import spaces

from rlglue.types import Observation
from rlglue.utils.TaskSpecVRLGLUE3 import TaskSpecParser

INT32_MIN, INT32_MAX = -(2 ** 31), 2 ** 31 - 1


class UnsupportedSpace(ValueError):
    """A Gymnasium space RL-Glue cannot carry, or a task spec Gymnasium cannot express."""


def _bound(value, low):
    if value == -math.inf:
        return "NEGINF"
    if value == math.inf:
        return "POSINF"
    return repr(float(value)) if isinstance(value, float) else str(int(value))


def _ranges(lows, highs, as_int):
    convert = int if as_int else float
    return " ".join(f"({_bound(convert(lo), True)} {_bound(convert(hi), False)})"
                    for lo, hi in zip(lows, highs))


class SpaceCodec:
    """One space: its task-spec section and the conversions of its values."""
    ints = ""      # the "INTS (...)" group text, "" when none
    doubles = ""
    count = 1      # numbers on the wire
    # False skips the bounds check of received values (counts are always checked): RLGlueEnv's
    # observations, which are within the space the program itself declared.
    check_values = True

    def __init__(self, space, role):
        self.space = space
        self.role = role  # "observation" / "action", for messages

    def section(self):
        parts = [p for p in (self.ints, self.doubles) if p]
        return " ".join(parts) + " CHARCOUNT 0" if parts else "CHARCOUNT 0"

    def to_rlglue(self, value, cls):
        raise NotImplementedError

    def from_rlglue(self, abstract):
        raise NotImplementedError

    def _wrong(self, abstract, why):
        raise ValueError(f"{self.role} {abstract!r} does not fit the {self.role} space "
                         f"{self.space}: {why}")

    def _check(self, value, abstract):
        if not self.check_values:
            return value
        if not self.space.contains(value):
            self._wrong(abstract, f"{value!r} is outside it")
        return value


class DiscreteCodec(SpaceCodec):
    def __init__(self, space, role):
        super().__init__(space, role)
        start = int(space.start)
        self.ints = f"INTS ({start} {start + int(space.n) - 1})"

    def to_rlglue(self, value, cls):
        result = cls()
        result.intArray = [int(value)]
        return result

    def from_rlglue(self, abstract):
        ints = abstract.intArray
        if len(ints) != 1 or len(abstract.doubleArray):
            self._wrong(abstract, "it needs exactly one int")
        return self._check(np.int64(ints[0]), abstract)


class IntArrayCodec(SpaceCodec):
    """MultiDiscrete, MultiBinary and integer Box: one int per element, in C order."""

    def __init__(self, space, role, lows, highs):
        super().__init__(space, role)
        self.ints = "INTS " + _ranges(lows.ravel(), highs.ravel(), True)
        self.count = lows.size

    def to_rlglue(self, value, cls):
        result = cls()
        result.intArray = np.asarray(value).ravel().astype(np.int64).tolist()
        return result

    def from_rlglue(self, abstract):
        if len(abstract.intArray) != self.count or len(abstract.doubleArray):
            self._wrong(abstract, f"it needs exactly {self.count} ints")
        value = np.asarray(abstract.intArray, dtype=self.space.dtype).reshape(self.space.shape)
        return self._check(value, abstract)


class BoxCodec(SpaceCodec):
    def __init__(self, space, role):
        super().__init__(space, role)
        self.doubles = "DOUBLES " + _ranges(space.low.ravel(), space.high.ravel(), False)
        self.count = int(np.prod(space.shape))

    def to_rlglue(self, value, cls):
        result = cls()
        result.doubleArray = np.asarray(value, dtype=np.float64).ravel().tolist()
        return result

    def from_rlglue(self, abstract):
        if len(abstract.doubleArray) != self.count or len(abstract.intArray):
            self._wrong(abstract, f"it needs exactly {self.count} doubles")
        value = np.asarray(abstract.doubleArray, dtype=self.space.dtype).reshape(self.space.shape)
        return self._check(value, abstract)


class FlattenedCodec(BoxCodec):
    """A Dict or Tuple of float Boxes, as gymnasium.spaces.flatten concatenates it."""

    def __init__(self, space, role):
        self.nested = space
        super().__init__(spaces.flatten_space(space), role)
        self.space = space

    def to_rlglue(self, value, cls):
        return super().to_rlglue(spaces.flatten(self.nested, value), cls)

    def from_rlglue(self, abstract):
        if len(abstract.doubleArray) != self.count or len(abstract.intArray):
            self._wrong(abstract, f"it needs exactly {self.count} doubles")
        value = spaces.unflatten(self.nested, np.asarray(abstract.doubleArray, dtype=np.float64))
        return self._check(value, abstract)


class DictCodec(SpaceCodec):
    """RL-Glue ints and doubles together (RLGlueEnv only): {"ints": ..., "doubles": ...}."""

    def __init__(self, space, role):
        super().__init__(space, role)
        self.parts = {name: codec_for(sub, role) for name, sub in space.spaces.items()}

    def to_rlglue(self, value, cls):
        result = cls()
        result.intArray = self.parts["ints"].to_rlglue(value["ints"], cls).intArray
        result.doubleArray = self.parts["doubles"].to_rlglue(value["doubles"], cls).doubleArray
        return result

    def from_rlglue(self, abstract):
        ints, doubles = Observation(), Observation()
        ints.intArray, doubles.doubleArray = abstract.intArray, abstract.doubleArray
        return {"ints": self.parts["ints"].from_rlglue(ints),
                "doubles": self.parts["doubles"].from_rlglue(doubles)}


def _float_boxes_only(space):
    if isinstance(space, spaces.Box):
        return np.issubdtype(space.dtype, np.floating)
    if isinstance(space, (spaces.Dict, spaces.Tuple)):
        subs = space.spaces.values() if isinstance(space, spaces.Dict) else space.spaces
        return all(_float_boxes_only(sub) for sub in subs)
    return False


def codec_for(space, role):
    """The codec of one space; UnsupportedSpace names a space RL-Glue cannot carry."""
    if isinstance(space, spaces.Discrete):
        return DiscreteCodec(space, role)
    if isinstance(space, spaces.MultiDiscrete):
        start = np.broadcast_to(space.start, space.nvec.shape)
        return IntArrayCodec(space, role, start, start + space.nvec - 1)
    if isinstance(space, spaces.MultiBinary):
        zeros = np.zeros(space.shape, dtype=np.int64)
        return IntArrayCodec(space, role, zeros, zeros + 1)
    if isinstance(space, spaces.Box):
        if np.issubdtype(space.dtype, np.floating):
            return BoxCodec(space, role)
        return IntArrayCodec(space, role, np.maximum(space.low, INT32_MIN),
                             np.minimum(space.high, INT32_MAX))
    if isinstance(space, (spaces.Dict, spaces.Tuple)):
        if isinstance(space, spaces.Dict) and set(space.spaces) == {"ints", "doubles"}:
            return DictCodec(space, role)
        if _float_boxes_only(space):
            return FlattenedCodec(space, role)
    raise UnsupportedSpace(
        f"the {role} space {space} ({type(space).__name__}) cannot be carried by RL-Glue: it has "
        f"only ints and doubles (Box, Discrete, MultiDiscrete, MultiBinary, and Dict/Tuple of "
        f"float Boxes, flattened); wrap the environment (e.g. gymnasium.wrappers.FlattenObservation"
        f" after one-hot encoding) so that its {role}s are arrays")


def task_spec(observation_codec, action_codec, reward_range=None, discount=1.0, extra=""):
    """The Task Spec 3.0 of an episodic environment with these spaces."""
    low, high = reward_range if reward_range is not None else (-math.inf, math.inf)
    rewards = f"({_bound(float(low), True)} {_bound(float(high), False)})"
    return (f"VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR {discount:g} "
            f"OBSERVATIONS {observation_codec.section()} ACTIONS {action_codec.section()} "
            f"REWARDS {rewards} EXTRA {extra}").rstrip()


# ----------------------------------------------------------------------------------------------
# Task spec -> spaces (RLGlueEnv)

def _side(parser, getter, role, spec):
    ranges = getter()
    if not parser.valid:
        raise UnsupportedSpace(f"task spec {spec!r}: {parser.last_error}")
    return ranges


def _int_space(ranges):
    lows = [INT32_MIN if isinstance(lo, str) else int(lo) for lo, _ in ranges]
    highs = [INT32_MAX if isinstance(hi, str) else int(hi) for _, hi in ranges]
    finite = all(not isinstance(v, str) for r in ranges for v in r)
    if finite and len(ranges) == 1:
        return spaces.Discrete(highs[0] - lows[0] + 1, start=lows[0])
    if finite:
        lows_a, highs_a = np.array(lows), np.array(highs)
        return spaces.MultiDiscrete(highs_a - lows_a + 1, start=lows_a)
    return spaces.Box(np.array(lows, dtype=np.int64), np.array(highs, dtype=np.int64),
                      dtype=np.int64)


def _double_space(ranges):
    def value(v, default):
        return default if isinstance(v, str) else float(v)
    lows = np.array([value(lo, -math.inf) for lo, _ in ranges], dtype=np.float64)
    highs = np.array([value(hi, math.inf) for _, hi in ranges], dtype=np.float64)
    return spaces.Box(lows, highs, dtype=np.float64)


def spaces_from_task_spec(spec):
    """(observation space, action space, reward range, discount) of a Task Spec 3.0 text."""
    parser = TaskSpecParser(spec)
    if not parser.valid or parser.getVersion() != "RL-Glue-3.0":
        raise UnsupportedSpace(f"task spec {spec!r} is not an RL-Glue 3.0 task spec "
                               f"({getattr(parser, 'last_error', '') or 'no VERSION RL-Glue-3.0'})")
    result = []
    for role, ints_of, doubles_of, chars_of in (
            ("observation", parser.getIntObservations, parser.getDoubleObservations,
             parser.getCharCountObservations),
            ("action", parser.getIntActions, parser.getDoubleActions, parser.getCharCountActions)):
        ints = [r for r in _side(parser, ints_of, role, spec)]
        doubles = [r for r in _side(parser, doubles_of, role, spec)]
        # CompleteVars fills a missing INTS/DOUBLES with "(0 0 0)": no variables.
        if role == "action" and chars_of():
            raise UnsupportedSpace(f"task spec {spec!r}: actions with chars (CHARCOUNT "
                                   f"{chars_of()}) have no Gymnasium space")
        if ints and doubles:
            space = spaces.Dict({"ints": _int_space(ints), "doubles": _double_space(doubles)})
        elif ints:
            space = _int_space(ints)
        elif doubles:
            space = _double_space(doubles)
        else:
            raise UnsupportedSpace(f"task spec {spec!r}: its {role}s have no ints and no doubles")
        result.append(space)
    rewards = parser.getRewardRange()
    low, high = rewards[0] if rewards else ("UNSPEC", "UNSPEC")
    reward_range = (-math.inf if isinstance(low, str) else float(low),
                    math.inf if isinstance(high, str) else float(high))
    return result[0], result[1], reward_range, parser.getDiscountFactor()


__all__ = ["UnsupportedSpace", "codec_for", "task_spec", "spaces_from_task_spec"]
