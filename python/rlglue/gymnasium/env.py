"""RLGlueEnv: a Gymnasium environment whose dynamics are any RL-Glue environment program.

It plays the core toward that one program, as the C++ RLGlueEnvironment proxy does
(proxies/rlglue_environment.h): it listens on (host, port), accepts the program's connection at
the first reset, takes the spaces from its task spec (kEnvInit), and then each reset is one
kEnvStart and each step one kEnvStep, one loopback round trip.

    env = RLGlueEnv("127.0.0.1", 0)      # env.port: give it to the program as RLGLUE_PORT
    # rlbridge serve-env half-cheetah --port <env.port>   (or a C, Java or Python program)
    obs, info = env.reset(seed=1)

The spaces exist once the program is connected: the constructor waits for it (accept_timeout)
unless connect=False, in which case reset()/connect() does. RL-Glue has no truncation, so
`truncated` is always False; wrap in gymnasium.wrappers.TimeLimit for a step limit.
"""

import gymnasium
import numpy as np

from rlglue.gymnasium.spaces import codec_for, spaces_from_task_spec
from rlglue.network.peer import DEFAULT_ACCEPT_TIMEOUT, DEFAULT_IO_TIMEOUT, EnvironmentPeer
from rlglue.types import Action

SEED_HELLO = "rlbridge/1 hello"


def _integer_types_castable_to(dtype):
    """Python int and the numpy integer scalar types that Discrete.contains accepts for a space
    of this dtype."""
    numpy_types = {np.dtype(code).type for code in np.typecodes["AllInteger"]}
    return frozenset({int} | {t for t in numpy_types if np.can_cast(t, dtype)})


class RLGlueEnv(gymnasium.Env):
    """A gymnasium.Env backed by the RL-Glue environment program that connects to (host, port).

    reset(seed=N) reseeds the program when it honours rlbridge's seed command (`rlbridge
    serve-env`, `python -m rlglue.gymnasium serve`); a stock program is unseeded. The info dict
    of reset/step is empty; the task spec text is `env.task_spec`."""

    metadata = {"render_modes": []}

    def __init__(self, host="127.0.0.1", port=4096, accept_timeout=DEFAULT_ACCEPT_TIMEOUT,
                 io_timeout=DEFAULT_IO_TIMEOUT, connect=True):
        self.peer = EnvironmentPeer.listen(host, port, io_timeout)
        self.port = self.peer.port
        self.accept_timeout = accept_timeout
        self.task_spec = ""
        self.seedable = False
        self._observations = self._actions = None
        self._episode_over = True
        if connect:
            self.connect()

    def connect(self):
        """Accepts the program (bounded by accept_timeout) and reads its task spec."""
        if self.peer.connected:
            return
        self.peer.accept(self.accept_timeout)
        self.task_spec = self.peer.env_init()
        observation_space, action_space, _, _ = spaces_from_task_spec(self.task_spec)
        self.observation_space, self.action_space = observation_space, action_space
        self._observations = codec_for(observation_space, "observation")
        self._observations.check_values = False  # one space check per step is the action's
        self._actions = codec_for(action_space, "action")
        self._wire_action = self._fast_action = None
        if isinstance(action_space, gymnasium.spaces.Discrete):
            self._fast_action = self._discrete_action
            self._low = int(action_space.start)
            self._high = self._low + int(action_space.n)
            self._int_types = _integer_types_castable_to(action_space.dtype)
        elif (isinstance(action_space, gymnasium.spaces.Box) and len(action_space.shape) == 1
              and action_space.dtype == np.float64):
            self._fast_action = self._box_action
            self._shape = action_space.shape
            self._lows, self._highs = action_space.low.tolist(), action_space.high.tolist()
        if self._fast_action is not None:
            self._wire_action = Action()  # refilled at each step, never seen outside
        self.seedable = "seed" in self.peer.env_message(SEED_HELLO).split()[2:]

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.connect()
        if seed is not None and self.seedable:
            reply = self.peer.env_message(f"rlbridge/1 seed {int(seed) % 2 ** 64}")
            if reply != "rlbridge/1 ok":
                raise RuntimeError(f"{self.peer.network.peer} refused seed {seed}: {reply!r}")
        self._episode_over = False
        observation = self._observations.from_rlglue(self.peer.env_start())
        self._last = observation
        return observation, {}

    def step(self, action):
        if self._episode_over:
            raise RuntimeError("RLGlueEnv.step() called after the episode ended (or before the "
                               "first reset); call reset() first")
        wire_action = None if self._fast_action is None else self._fast_action(action)
        if wire_action is None:
            # Whatever the fast path does not vouch for: the space's own check, which names
            # the action when it refuses it.
            if not self.action_space.contains(self._as_space_value(action)):
                raise ValueError(f"action {action!r} is outside the action space "
                                 f"{self.action_space} of {self.peer.network.peer}")
            wire_action = self._actions.to_rlglue(action, Action)
        result = self.peer.env_step(wire_action)
        terminated = result.terminal != 0
        self._episode_over = terminated
        if terminated and not (len(result.o.intArray) or len(result.o.doubleArray)):
            # A terminal step may carry an empty observation (dotRL's environments send one):
            # the last state stands, as in the C++ proxy.
            observation = self._last
        else:
            observation = self._observations.from_rlglue(result.o)
        self._last = observation
        return observation, float(result.r), terminated, False, {}

    # The fast paths: each returns the action to send when it is surely in the space, filled in
    # exactly as the codec's to_rlglue would, else None (the general path then decides).

    def _discrete_action(self, action):
        # Discrete.contains takes a Python int or a numpy integer scalar castable to the
        # space's dtype (bool is neither: it goes the general way, as do arrays of shape ()).
        if type(action) in self._int_types and self._low <= action < self._high:
            self._wire_action.intArray = [int(action)]
            return self._wire_action
        return None

    def _box_action(self, action):
        # The numbers of the float64 array are both what Box.contains checks (after
        # _as_space_value) and what BoxCodec.to_rlglue sends. Checked in Python: for a few
        # numbers each numpy comparison costs more than the loop. A NaN fails `<=`, as there.
        value = np.asarray(action, dtype=np.float64)
        if value.shape != self._shape:
            return None
        numbers = value.tolist()
        for low, number, high in zip(self._lows, numbers, self._highs):
            if not low <= number <= high:
                return None
        self._wire_action.doubleArray = numbers
        return self._wire_action

    def _as_space_value(self, action):
        if isinstance(self.action_space, gymnasium.spaces.Box):
            return np.asarray(action, dtype=self.action_space.dtype)
        return action

    def close(self):
        """kEnvCleanup and kRLTerm to the program, then stop listening."""
        if self.peer.connected:
            try:
                self.peer.env_cleanup()
            except (ConnectionError, OSError):
                pass
        self.peer.close()
        super().close()
