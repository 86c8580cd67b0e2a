#!/usr/bin/env python3
"""An independent RL-Glue 3 peer (agent, environment or experiment), Python 3 stdlib only.

Written from ../shared/reference/PROTOCOL.md, not from rlbridge's C++ code, so that mixed-language
tests compare two readings of the protocol instead of one reading with itself.

Usage:
  rlglue_peer.py agent       [--kind random|tabular-q] [--seed S] [--alpha A] [--gamma G]
                             [--epsilon E] [--q-init Q]
  rlglue_peer.py environment [--length N] [--obs-ints M] [--obs-doubles K] [--obs-chars C]
  rlglue_peer.py experiment  [--episodes E] [--max-steps M] [--script episodes|all] [--term]
common options: [--host 127.0.0.1] [--port P (default $RLGLUE_PORT or 4096)] [--session NAME]
                [--connect-timeout 10] [--io-timeout 0] [--trace]

Exit status: 0 normal end (kRLTerm answered, or experiment finished); 1 protocol error (unknown
code, malformed or oversized frame, reply code mismatch); 2 bad command line; 3 the core closed
the connection unexpectedly (EOF) or went silent past --io-timeout; 4 could not connect in time.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import random
import re
import socket
import struct
import sys
import time
from typing import Callable, Iterable, Sequence

# ----------------------------------------------------------------------------------------------
# Codes (PROTOCOL.md §2)

K_EXPERIMENT_CONNECTION = 1
K_AGENT_CONNECTION = 2
K_ENVIRONMENT_CONNECTION = 3
K_AGENT_INIT = 4
K_AGENT_START = 5
K_AGENT_STEP = 6
K_AGENT_END = 7
K_AGENT_CLEANUP = 8
K_AGENT_MESSAGE = 10
K_ENV_INIT = 11
K_ENV_START = 12
K_ENV_STEP = 13
K_ENV_CLEANUP = 14
K_ENV_MESSAGE = 19
K_RL_INIT = 20
K_RL_START = 21
K_RL_STEP = 22
K_RL_CLEANUP = 23
K_RL_RETURN = 24
K_RL_NUM_STEPS = 25
K_RL_NUM_EPISODES = 26
K_RL_EPISODE = 27
K_RL_AGENT_MESSAGE = 33
K_RL_ENV_MESSAGE = 34
K_RL_TERM = 35
K_RL_ENV_START = 36
K_RL_ENV_STEP = 37
K_RL_AGENT_START = 38
K_RL_AGENT_STEP = 39
K_RL_AGENT_END = 40

def _constant_name(python_name: str) -> str:
    """K_RL_ENV_START -> kRLEnvStart, the spelling PROTOCOL.md and the traces use."""
    return "k" + "".join(w if w == "RL" else w.capitalize() for w in python_name[2:].split("_"))


CODE_NAMES = {value: _constant_name(name) for name, value in list(globals().items())
              if name.startswith("K_") and isinstance(value, int)}

DEFAULT_PORT = 4096  # kDefaultPort in RL_network.h

# The reference core exits on more than a million ints, doubles or chars in one abstract type
# (rlCopyBufferToADT, PROTOCOL.md §8); exactly 1,000,000 is allowed. We refuse the same.
MAX_COUNT = 1_000_000
# The reference has no frame limit; a peer that callocs whatever a header says can be made to
# allocate gigabytes by one bad header, so we refuse frames over 64 MiB before reading them.
MAX_FRAME_BYTES = 64 << 20

EXIT_OK = 0
EXIT_PROTOCOL_ERROR = 1
EXIT_USAGE = 2
EXIT_CONNECTION_LOST = 3
EXIT_CONNECT_FAILED = 4

_HEADER = struct.Struct(">iI")      # int32 code, uint32 payload length
_COUNTS = struct.Struct(">III")     # numInts, numDoubles, numChars
_I32 = struct.Struct(">i")
_U32 = struct.Struct(">I")
_F64 = struct.Struct(">d")


class ProtocolError(Exception):
    """The bytes on the wire break PROTOCOL.md; the session cannot continue."""


class ConnectionLost(Exception):
    """The core closed the connection (EOF) or stayed silent past the I/O timeout."""


def code_name(code: int) -> str:
    return f"{CODE_NAMES.get(code, 'unknown code')} ({code})"


# ----------------------------------------------------------------------------------------------
# Payload encoding (PROTOCOL.md §3 "Data encodings inside payloads")

@dataclasses.dataclass(frozen=True)
class AbstractType:
    """observation_t / action_t: ints, doubles and chars, always in that order on the wire."""
    ints: tuple[int, ...] = ()
    doubles: tuple[float, ...] = ()
    chars: bytes = b""

    def describe(self) -> str:
        return (f"ints={list(self.ints)} doubles={list(self.doubles)} "
                f"chars={self.chars.decode('latin-1')!r}")


EMPTY_ADT = AbstractType()


def encode_i32(value: int) -> bytes:
    return _I32.pack(value)


def encode_u32(value: int) -> bytes:
    return _U32.pack(value)


def encode_f64(value: float) -> bytes:
    return _F64.pack(value)


def encode_adt(adt: AbstractType) -> bytes:
    counts = (len(adt.ints), len(adt.doubles), len(adt.chars))
    if max(counts) > MAX_COUNT:
        raise ProtocolError(f"refusing to send an abstract type with counts {counts}: "
                            f"more than {MAX_COUNT:,} of one kind")
    return (_COUNTS.pack(*counts) + struct.pack(f">{counts[0]}i", *adt.ints)
            + struct.pack(f">{counts[1]}d", *adt.doubles) + bytes(adt.chars))


def encode_string(text: str | bytes) -> bytes:
    # The prefix is the UTF-8 *byte* length; using the character count is the Java codec bug
    # described in PROTOCOL.md §3. surrogateescape lets strings decoded from arbitrary bytes
    # (see PayloadReader.string) go back out unchanged.
    data = text if isinstance(text, bytes) else text.encode("utf-8", "surrogateescape")
    return _U32.pack(len(data)) + data


class PayloadReader:
    """Parses one received payload by offset; every short read is a clear ProtocolError."""

    def __init__(self, payload: bytes, what: str = "payload"):
        self._data = memoryview(payload)
        self._offset = 0
        self._what = what

    def _take(self, size: int, field: str) -> memoryview:
        end = self._offset + size
        if end > len(self._data):
            raise ProtocolError(f"{self._what}: truncated {field}: needs {size} bytes at offset "
                                f"{self._offset}, only {len(self._data) - self._offset} left")
        chunk = self._data[self._offset:end]
        self._offset = end
        return chunk

    def i32(self) -> int:
        return _I32.unpack(self._take(4, "int32"))[0]

    def u32(self) -> int:
        return _U32.unpack(self._take(4, "uint32"))[0]

    def f64(self) -> float:
        return _F64.unpack(self._take(8, "double"))[0]

    def adt(self) -> AbstractType:
        counts = _COUNTS.unpack(self._take(12, "abstract type counts"))
        if max(counts) > MAX_COUNT:
            raise ProtocolError(f"{self._what}: abstract type counts (ints, doubles, chars) = "
                                f"{counts}: more than {MAX_COUNT:,} of one kind, refusing")
        num_ints, num_doubles, num_chars = counts
        ints = struct.unpack(f">{num_ints}i", self._take(4 * num_ints, f"{num_ints} ints"))
        doubles = struct.unpack(f">{num_doubles}d",
                                self._take(8 * num_doubles, f"{num_doubles} doubles"))
        chars = bytes(self._take(num_chars, f"{num_chars} chars"))
        return AbstractType(ints, doubles, chars)

    def string(self) -> str:
        length = self.u32()
        if length > MAX_FRAME_BYTES:
            raise ProtocolError(f"{self._what}: string length {length} exceeds "
                                f"{MAX_FRAME_BYTES} bytes")
        data = bytes(self._take(length, f"string of {length} bytes"))
        return data.decode("utf-8", "surrogateescape")

    def expect_end(self) -> None:
        left = len(self._data) - self._offset
        if left:
            raise ProtocolError(f"{self._what}: {left} unexpected trailing bytes after offset "
                                f"{self._offset}")


# A payload layout is a tuple of field kinds; both tables below are PROTOCOL.md §5 and §7.
_ENCODERS: dict[str, Callable] = {"i32": encode_i32, "u32": encode_u32, "f64": encode_f64,
                                  "adt": encode_adt, "str": encode_string}
_DECODERS: dict[str, Callable] = {"i32": PayloadReader.i32, "u32": PayloadReader.u32,
                                  "f64": PayloadReader.f64, "adt": PayloadReader.adt,
                                  "str": PayloadReader.string}

Layout = tuple[str, ...]
ADT, STR, I32, U32, F64 = ("adt",), ("str",), ("i32",), ("u32",), ("f64",)
NONE: Layout = ()

# Requests the core sends to each role, and what the role answers (same code both ways).
AGENT_REQUESTS: dict[int, Layout] = {
    K_AGENT_INIT: STR, K_AGENT_START: ADT, K_AGENT_STEP: ("f64", "adt"), K_AGENT_END: F64,
    K_AGENT_CLEANUP: NONE, K_AGENT_MESSAGE: STR, K_RL_TERM: NONE}
AGENT_REPLIES: dict[int, Layout] = {
    K_AGENT_INIT: NONE, K_AGENT_START: ADT, K_AGENT_STEP: ADT, K_AGENT_END: NONE,
    K_AGENT_CLEANUP: NONE, K_AGENT_MESSAGE: STR, K_RL_TERM: NONE}
ENV_REQUESTS: dict[int, Layout] = {
    K_ENV_INIT: NONE, K_ENV_START: NONE, K_ENV_STEP: ADT, K_ENV_CLEANUP: NONE,
    K_ENV_MESSAGE: STR, K_RL_TERM: NONE}
ENV_REPLIES: dict[int, Layout] = {
    K_ENV_INIT: STR, K_ENV_START: ADT, K_ENV_STEP: ("i32", "f64", "adt"), K_ENV_CLEANUP: NONE,
    K_ENV_MESSAGE: STR, K_RL_TERM: NONE}
# Requests the experiment sends to the core, and the core's replies.
EXPERIMENT_REQUESTS: dict[int, Layout] = {
    K_RL_INIT: NONE, K_RL_START: NONE, K_RL_STEP: NONE, K_RL_CLEANUP: NONE, K_RL_RETURN: NONE,
    K_RL_NUM_STEPS: NONE, K_RL_NUM_EPISODES: NONE, K_RL_EPISODE: U32,
    K_RL_AGENT_MESSAGE: STR, K_RL_ENV_MESSAGE: STR, K_RL_TERM: NONE,
    K_RL_ENV_START: NONE, K_RL_ENV_STEP: ADT, K_RL_AGENT_START: ADT,
    K_RL_AGENT_STEP: ("f64", "adt"), K_RL_AGENT_END: F64}
EXPERIMENT_REPLIES: dict[int, Layout] = {
    K_RL_INIT: STR, K_RL_START: ("adt", "adt"), K_RL_STEP: ("i32", "f64", "adt", "adt"),
    K_RL_CLEANUP: NONE, K_RL_RETURN: F64, K_RL_NUM_STEPS: I32, K_RL_NUM_EPISODES: I32,
    K_RL_EPISODE: I32, K_RL_AGENT_MESSAGE: STR, K_RL_ENV_MESSAGE: STR, K_RL_TERM: NONE,
    K_RL_ENV_START: ADT, K_RL_ENV_STEP: ("i32", "f64", "adt"), K_RL_AGENT_START: ADT,
    K_RL_AGENT_STEP: ADT, K_RL_AGENT_END: NONE}


def encode_payload(layout: Layout, values: Sequence) -> bytes:
    if len(layout) != len(values):
        raise ValueError(f"layout {layout} needs {len(layout)} values, got {len(values)}")
    return b"".join(_ENCODERS[kind](value) for kind, value in zip(layout, values))


def decode_payload(layout: Layout, payload: bytes, what: str = "payload") -> tuple:
    reader = PayloadReader(payload, what)
    values = tuple(_DECODERS[kind](reader) for kind in layout)
    reader.expect_end()
    return values


def encode_frame(code: int, payload: bytes = b"") -> bytes:
    if len(payload) > MAX_FRAME_BYTES:
        raise ProtocolError(f"refusing to send {code_name(code)}: payload of {len(payload)} "
                            f"bytes exceeds {MAX_FRAME_BYTES}")
    return _HEADER.pack(code, len(payload)) + payload


def handshake_payload(session: str | None) -> bytes:
    # rlbridge's core groups connections into sessions by this text; the reference core reads
    # and discards any handshake payload (PROTOCOL.md §4), so plain `code, 0` stays compatible.
    return b"" if not session else b"session=" + session.encode("utf-8")


# ----------------------------------------------------------------------------------------------
# Sockets

class Connection:
    """One TCP connection to the core, exchanging whole frames."""

    def __init__(self, sock: socket.socket, label: str, trace: bool = False):
        self.sock = sock
        self.label = label
        self.trace = trace

    def _log(self, verb: str, code: int, payload: bytes) -> None:
        if self.trace:
            shown = payload[:64].hex() + ("..." if len(payload) > 64 else "")
            print(f"rlglue_peer {verb} {code_name(code)} len={len(payload)} {shown}",
                  file=sys.stderr, flush=True)

    def send_frame(self, code: int, payload: bytes = b"") -> None:
        frame = encode_frame(code, payload)
        self._log("sent", code, payload)
        # One sendall per frame: header and payload in one segment, as the Python codec does.
        self.sock.sendall(frame)

    def _recv_exact(self, size: int, what: str) -> bytes:
        buf = bytearray()
        while len(buf) < size:
            try:
                chunk = self.sock.recv(min(size - len(buf), 1 << 20))
            except socket.timeout:
                raise ConnectionLost(f"{self.label} sent nothing within the I/O "
                                     f"timeout while reading {what}") from None
            except ConnectionError as err:
                raise ConnectionLost(f"connection to {self.label} failed while "
                                     f"reading {what}: {err}") from None
            if not chunk:
                if not buf and what == "a frame header":
                    raise ConnectionLost(f"{self.label} closed the connection (EOF) "
                                         f"while we waited for the next request")
                raise ConnectionLost(f"{self.label} closed the connection (EOF) "
                                     f"after {len(buf)} of {size} bytes of {what}")
            buf += chunk
        return bytes(buf)

    def recv_frame(self) -> tuple[int, bytes]:
        code, length = _HEADER.unpack(self._recv_exact(_HEADER.size, "a frame header"))
        if length > MAX_FRAME_BYTES:
            raise ProtocolError(f"{self.label} sent {code_name(code)} announcing {length} "
                                f"payload bytes, over the {MAX_FRAME_BYTES}-byte limit; refusing")
        payload = self._recv_exact(length, f"the {length}-byte payload of {code_name(code)}")
        self._log("received", code, payload)
        return code, payload

    def close(self) -> None:
        try:
            self.sock.close()
        except OSError:
            pass


def connect_with_retry(host: str, port: int, role_code: int, session: str | None,
                       connect_timeout: float, io_timeout: float, label: str,
                       trace: bool = False) -> Connection:
    """Connects (retrying while the core is not up yet) and sends the handshake frame."""
    deadline = time.monotonic() + connect_timeout
    delay = 0.02
    while True:
        remaining = deadline - time.monotonic()
        try:
            sock = socket.create_connection((host, port), timeout=max(remaining, 0.05))
            break
        except (ConnectionError, TimeoutError) as err:
            if time.monotonic() + delay > deadline:
                raise ConnectionLost(f"could not connect to {label} within "
                                     f"{connect_timeout:g} s: {err}") from None
            time.sleep(delay)
            delay = min(delay * 2, 0.5)  # back off, but keep start-up latency low in tests
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    sock.settimeout(io_timeout if io_timeout > 0 else None)
    conn = Connection(sock, label, trace)
    conn.send_frame(role_code, handshake_payload(session))
    return conn


# ----------------------------------------------------------------------------------------------
# Task spec (../shared/reference/TASKSPEC.md), just enough for the agents here

@dataclasses.dataclass
class TaskSpec:
    """Ranges expanded to one (min, max) per dimension; None for NEGINF/POSINF/UNSPEC."""
    discount: float | None = None
    obs_ints: list[tuple[int | None, int | None]] = dataclasses.field(default_factory=list)
    obs_doubles: list[tuple[float | None, float | None]] = dataclasses.field(default_factory=list)
    obs_chars: int = 0
    act_ints: list[tuple[int | None, int | None]] = dataclasses.field(default_factory=list)
    act_doubles: list[tuple[float | None, float | None]] = dataclasses.field(default_factory=list)
    act_chars: int = 0


_SPECIAL_WORDS = {"NEGINF", "POSINF", "UNSPEC"}


def _parse_int(token: str) -> int:
    # strtol base 0 accepts 0x10 and a leading-zero octal; Python's int(x, 0) rejects "010".
    try:
        return int(token, 0)
    except ValueError:
        return int(token, 8) if re.fullmatch(r"[+-]?0[0-7]+", token) else int(token, 10)


def _parse_section(text: str, ints: list, doubles: list) -> int:
    """Parses `INTS (..)* DOUBLES (..)* CHARCOUNT n` in any order; returns the char count."""
    target, kind, chars = None, None, 0
    tokens = re.findall(r"\(([^()]*)\)|([^\s()]+)", text)
    i = 0
    while i < len(tokens):
        tuple_text, word = tokens[i]
        i += 1
        if word:
            upper = word.upper()
            if upper == "INTS":
                target, kind = ints, _parse_int
            elif upper == "DOUBLES":
                target, kind = doubles, float
            elif upper == "CHARCOUNT" and i < len(tokens) and tokens[i][1]:
                chars = _parse_int(tokens[i][1])
                i += 1
            else:
                raise ValueError(f"unexpected word {word!r}")
            continue
        if target is None:
            raise ValueError(f"range ({tuple_text}) before INTS or DOUBLES")
        parts = tuple_text.split()
        if len(parts) not in (2, 3):
            raise ValueError(f"range ({tuple_text}) needs 2 or 3 values")
        repeat = _parse_int(parts[0]) if len(parts) == 3 else 1
        if repeat < 1:
            raise ValueError(f"repeat count {repeat} < 1")
        bounds = tuple(None if p.upper() in _SPECIAL_WORDS else kind(p) for p in parts[-2:])
        target.extend([bounds] * repeat)
    return chars


def parse_task_spec(text: str) -> TaskSpec | None:
    """Returns the parsed spec, or None when it is not a Task Spec 3.0 string we can read."""
    match = re.match(r"\s*VERSION\s+RL-Glue-3\.0\s+PROBLEMTYPE\s+\S+\s+DISCOUNTFACTOR\s+(\S+)"
                     r"\s+OBSERVATIONS\s(.*?)\bACTIONS\s(.*?)\bREWARDS\b", text,
                     re.IGNORECASE | re.DOTALL)
    if not match:
        return None
    spec = TaskSpec()
    try:
        spec.discount = float(match.group(1))
        spec.obs_chars = _parse_section(match.group(2), spec.obs_ints, spec.obs_doubles)
        spec.act_chars = _parse_section(match.group(3), spec.act_ints, spec.act_doubles)
    except ValueError:
        return None
    return spec


# ----------------------------------------------------------------------------------------------
# Component roles: decode a request with its layout, call the handler, encode the reply

class ComponentRole:
    """Base of the agent and environment roles: a table from request code to a method."""
    role = "component"
    requests: dict[int, Layout] = {}
    replies: dict[int, Layout] = {}

    def handlers(self) -> dict[int, Callable[..., tuple]]:
        raise NotImplementedError

    def handle(self, code: int, payload: bytes) -> bytes:
        """Answers one request (not kRLTerm); raises ProtocolError on an unknown code."""
        handler = self.handlers().get(code)
        if handler is None:
            raise ProtocolError(f"{self.role}: unknown request {code_name(code)} with "
                                f"{len(payload)} payload bytes")
        args = decode_payload(self.requests[code], payload, f"{self.role} {code_name(code)}")
        return encode_payload(self.replies[code], handler(*args))


def serve(conn: Connection, role: ComponentRole) -> int:
    """Answers requests until kRLTerm (exit 0), EOF (exit 3) or a protocol error (exit 1)."""
    while True:
        try:
            code, payload = conn.recv_frame()
            if code == K_RL_TERM:
                try:
                    conn.send_frame(K_RL_TERM)
                except OSError:
                    pass  # the reference core closes right after kRLTerm; our answer may bounce
                return EXIT_OK
            conn.send_frame(code, role.handle(code, payload))
        except ConnectionLost as err:
            print(f"rlglue_peer {role.role}: {err}; exiting without kRLTerm", file=sys.stderr)
            return EXIT_CONNECTION_LOST
        except ProtocolError as err:
            print(f"rlglue_peer {role.role}: {err}; closing the connection", file=sys.stderr)
            return EXIT_PROTOCOL_ERROR
        except OSError as err:
            print(f"rlglue_peer {role.role}: sending to the core failed: {err}", file=sys.stderr)
            return EXIT_CONNECTION_LOST


class ChainEnvironment(ComponentRole):
    """A corridor of `length` cells: start at 0, action 1 moves right, 0 left (walls clamp);
    reaching cell length-1 ends the episode with reward 0, every other step gives -1.

    Extra observation fields are pure functions of the position, so a trace is deterministic
    and every data type (negative ints, fractional doubles, chars) crosses the wire."""
    role = "environment"
    requests, replies = ENV_REQUESTS, ENV_REPLIES

    def __init__(self, length: int = 10, obs_ints: int = 0, obs_doubles: int = 0,
                 obs_chars: int = 0):
        if length < 2:
            raise ValueError("--length must be at least 2")
        self.length = length
        self.extra_ints, self.num_doubles, self.num_chars = obs_ints, obs_doubles, obs_chars
        self.position = 0

    def task_spec(self) -> str:
        last = self.length - 1
        obs = f"INTS (0 {last})"
        if self.extra_ints:
            bound = last + self.extra_ints
            obs += f" ({self.extra_ints} {-bound} {bound})"
        if self.num_doubles:
            bound = last + self.num_doubles
            obs += f" DOUBLES ({self.num_doubles} {-bound} {bound})"
        if self.num_chars:
            obs += f" CHARCOUNT {self.num_chars}"
        return (f"VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1.0 OBSERVATIONS {obs} "
                f"ACTIONS INTS (0 1) REWARDS (-1 0) EXTRA rlglue_peer.py chain")

    def observation(self) -> AbstractType:
        pos = self.position
        ints = (pos,) + tuple((pos + j) * (-1) ** j for j in range(1, self.extra_ints + 1))
        doubles = tuple((-1) ** j * (pos + j / 4) for j in range(self.num_doubles))
        chars = bytes(ord("a") + (pos + j) % 26 for j in range(self.num_chars))
        return AbstractType(ints, doubles, chars)

    def handlers(self):
        return {K_ENV_INIT: self.env_init, K_ENV_START: self.env_start, K_ENV_STEP: self.env_step,
                K_ENV_CLEANUP: self.env_cleanup, K_ENV_MESSAGE: self.env_message}

    def env_init(self):
        return (self.task_spec(),)

    def env_start(self):
        self.position = 0
        return (self.observation(),)

    def env_step(self, action: AbstractType):
        move = action.ints[0] if action.ints else None
        if move == 1:
            self.position = min(self.position + 1, self.length - 1)
        elif move == 0:
            self.position = max(self.position - 1, 0)
        else:
            # A core may legally forward an empty action (RL_step before RL_start, PROTOCOL.md
            # §5); treat anything that is not 0 or 1 as standing still rather than crashing.
            print(f"rlglue_peer environment: action {action.describe()} is not 0 or 1; "
                  f"staying at {self.position}", file=sys.stderr)
        terminal = self.position == self.length - 1
        return (int(terminal), 0.0 if terminal else -1.0, self.observation())

    def env_cleanup(self):
        self.position = 0
        return ()

    def env_message(self, message: str):
        return (f"chain length {self.length}",)


class PeerAgent(ComponentRole):
    """A seeded random agent, or tabular Q-learning with epsilon-greedy action choice.

    Q-learning (Watkins 1989): Q(s,a) += alpha * (r + gamma * max_b Q(s',b) - Q(s,a)), with
    the target r alone at the end of an episode. States are the observation's ints, indexed
    mixed-radix over the int ranges of the task spec; one int action dimension."""
    role = "agent"
    requests, replies = AGENT_REQUESTS, AGENT_REPLIES
    MAX_TABLE_CELLS = 10_000_000

    def __init__(self, kind: str = "random", seed: int = 0, alpha: float = 0.1,
                 gamma: float | None = None, epsilon: float = 0.1, q_init: float = 0.0):
        self.kind, self.alpha, self.gamma_override = kind, alpha, gamma
        self.epsilon, self.q_init = epsilon, q_init
        self.rng = random.Random(seed)
        self.spec: TaskSpec | None = None
        self.gamma = 1.0
        self.q: list[list[float]] = []
        self.actions: range = range(2)
        self.last: tuple[int, int] | None = None  # (state index, action) awaiting its update

    def handlers(self):
        return {K_AGENT_INIT: self.agent_init, K_AGENT_START: self.agent_start,
                K_AGENT_STEP: self.agent_step, K_AGENT_END: self.agent_end,
                K_AGENT_CLEANUP: self.agent_cleanup, K_AGENT_MESSAGE: self.agent_message}

    def agent_init(self, task_spec: str):
        self.spec = parse_task_spec(task_spec)
        self.last = None
        if self.kind == "tabular-q":
            self._init_table(task_spec)
        elif self.spec is None:
            print(f"rlglue_peer agent: task spec {task_spec[:80]!r} is not a Task Spec 3.0 "
                  f"string; acting with one random int in 0..1", file=sys.stderr)
        return ()

    def _init_table(self, task_spec: str) -> None:
        spec = self.spec
        if spec is None or len(spec.act_ints) != 1 or None in spec.act_ints[0] \
                or not spec.obs_ints or any(None in r for r in spec.obs_ints):
            raise ProtocolError(f"agent: tabular-q needs finite OBSERVATIONS INTS ranges and "
                                f"exactly one finite ACTIONS INTS range; task spec was "
                                f"{task_spec!r}")
        lo, hi = spec.act_ints[0]
        self.actions = range(lo, hi + 1)
        states = 1
        for lo_s, hi_s in spec.obs_ints:
            states *= hi_s - lo_s + 1
        if states * len(self.actions) > self.MAX_TABLE_CELLS or states < 1 or not self.actions:
            raise ProtocolError(f"agent: Q table of {states} states x {len(self.actions)} "
                                f"actions is empty or over {self.MAX_TABLE_CELLS} cells")
        self.gamma = self.gamma_override if self.gamma_override is not None else spec.discount
        self.q = [[self.q_init] * len(self.actions) for _ in range(states)]

    def _state_index(self, obs: AbstractType) -> int:
        ranges = self.spec.obs_ints
        if len(obs.ints) != len(ranges):
            raise ProtocolError(f"agent: observation has {len(obs.ints)} ints, the task spec "
                                f"declares {len(ranges)}")
        index = 0
        for value, (lo, hi) in zip(obs.ints, ranges):
            if not lo <= value <= hi:
                raise ProtocolError(f"agent: observation int {value} outside its declared "
                                    f"range ({lo} {hi})")
            index = index * (hi - lo + 1) + (value - lo)
        return index

    def _random_action(self) -> AbstractType:
        spec = self.spec
        if spec is None:
            return AbstractType(ints=(self.rng.randint(0, 1),))
        ints = tuple(self._pick(lo, hi, self.rng.randint, 0) for lo, hi in spec.act_ints)
        doubles = tuple(self._pick(lo, hi, self.rng.uniform, 0.0) for lo, hi in spec.act_doubles)
        chars = bytes(self.rng.randint(ord("a"), ord("z")) for _ in range(spec.act_chars))
        return AbstractType(ints, doubles, chars)

    @staticmethod
    def _pick(lo, hi, draw: Callable, default):
        # An unbounded range has no uniform distribution: take its finite end, else the default.
        if lo is not None and hi is not None:
            return draw(lo, hi)
        return lo if lo is not None else hi if hi is not None else default

    def _choose(self, state: int) -> int:
        if self.rng.random() < self.epsilon:
            return self.rng.randrange(len(self.actions))
        values = self.q[state]
        best = max(values)
        # Random tie-break: with a zero-initialised table a fixed one would never explore.
        return self.rng.choice([a for a, v in enumerate(values) if v == best])

    def _act(self, obs: AbstractType) -> tuple[AbstractType]:
        if self.kind != "tabular-q":
            return (self._random_action(),)
        state = self._state_index(obs)
        action = self._choose(state)
        self.last = (state, action)
        return (AbstractType(ints=(self.actions[action],)),)

    def _update(self, reward: float, target_state: int | None) -> None:
        if self.kind != "tabular-q" or self.last is None:
            return
        state, action = self.last
        target = reward if target_state is None else reward + self.gamma * max(self.q[target_state])
        self.q[state][action] += self.alpha * (target - self.q[state][action])

    def agent_start(self, obs: AbstractType):
        self.last = None
        return self._act(obs)

    def agent_step(self, reward: float, obs: AbstractType):
        if self.kind == "tabular-q":
            self._update(reward, self._state_index(obs))
        return self._act(obs)

    def agent_end(self, reward: float):
        self._update(reward, None)
        self.last = None
        return ()

    def agent_cleanup(self):
        self.last = None
        return ()

    def agent_message(self, message: str):
        # Echo the message so a test can see it crossed the core intact (UTF-8 included).
        return (f"rlglue_peer.py {self.kind} agent: {message}",)


# ----------------------------------------------------------------------------------------------
# Experiment

class ExperimentClient:
    """The experiment side: one method per command in PROTOCOL.md §5, each one request/reply."""

    def __init__(self, conn: Connection):
        self.conn = conn

    def call(self, code: int, *args) -> tuple:
        self.conn.send_frame(code, encode_payload(EXPERIMENT_REQUESTS[code], args))
        reply_code, payload = self.conn.recv_frame()
        if reply_code != code:
            raise ProtocolError(f"experiment: core answered {code_name(code)} with "
                                f"{code_name(reply_code)} (not synched with the core)")
        return decode_payload(EXPERIMENT_REPLIES[code], payload, f"reply to {code_name(code)}")

    def rl_init(self) -> str: return self.call(K_RL_INIT)[0]
    def rl_start(self) -> tuple: return self.call(K_RL_START)
    def rl_step(self) -> tuple: return self.call(K_RL_STEP)
    def rl_cleanup(self) -> None: self.call(K_RL_CLEANUP)
    def rl_return(self) -> float: return self.call(K_RL_RETURN)[0]
    def rl_num_steps(self) -> int: return self.call(K_RL_NUM_STEPS)[0]
    def rl_num_episodes(self) -> int: return self.call(K_RL_NUM_EPISODES)[0]
    def rl_episode(self, max_steps: int) -> int: return self.call(K_RL_EPISODE, max_steps)[0]
    def rl_agent_message(self, text: str) -> str: return self.call(K_RL_AGENT_MESSAGE, text)[0]
    def rl_env_message(self, text: str) -> str: return self.call(K_RL_ENV_MESSAGE, text)[0]
    def rl_env_start(self) -> AbstractType: return self.call(K_RL_ENV_START)[0]
    def rl_env_step(self, action: AbstractType) -> tuple: return self.call(K_RL_ENV_STEP, action)
    def rl_agent_start(self, obs: AbstractType) -> AbstractType:
        return self.call(K_RL_AGENT_START, obs)[0]
    def rl_agent_step(self, reward: float, obs: AbstractType) -> AbstractType:
        return self.call(K_RL_AGENT_STEP, reward, obs)[0]
    def rl_agent_end(self, reward: float) -> None: self.call(K_RL_AGENT_END, reward)
    def rl_term(self) -> None: self.call(K_RL_TERM)


def run_episodes(exp: ExperimentClient, episodes: int, max_steps: int,
                 out: Callable[[str], None]) -> None:
    exp.rl_init()
    for k in range(1, episodes + 1):
        terminal = exp.rl_episode(max_steps)
        out(f"episode={k} steps={exp.rl_num_steps()} return={exp.rl_return()!r} "
            f"terminal={terminal}")
    exp.rl_cleanup()


def run_script_all(exp: ExperimentClient, max_steps: int, out: Callable[[str], None]) -> None:
    """Sends every experiment command at least once and prints each reply."""
    out(f"RL_init -> {exp.rl_init()!r}")
    for text in ("what is your name?", "", "h\u00e9llo \u2713"):  # empty and multi-byte UTF-8
        out(f"RL_agent_message({text!r}) -> {exp.rl_agent_message(text)!r}")
        out(f"RL_env_message({text!r}) -> {exp.rl_env_message(text)!r}")
    obs, action = exp.rl_start()
    out(f"RL_start -> obs {obs.describe()} action {action.describe()}")
    limit = max_steps if max_steps > 0 else 1000  # a bound so a broken core cannot loop us
    for _ in range(limit):
        terminal, reward, obs, action = exp.rl_step()
        out(f"RL_step -> terminal={terminal} reward={reward!r} obs {obs.describe()} "
            f"action {action.describe()}")
        if terminal == 1:
            break
    out(f"RL_num_steps -> {exp.rl_num_steps()}")
    out(f"RL_return -> {exp.rl_return()!r}")
    out(f"RL_num_episodes -> {exp.rl_num_episodes()}")
    for steps in (0, 1, 3):
        terminal = exp.rl_episode(steps)
        out(f"RL_episode({steps}) -> {terminal} num_steps={exp.rl_num_steps()} "
            f"return={exp.rl_return()!r} num_episodes={exp.rl_num_episodes()}")
    # The experimental codes 36-40 (only the Java codec sends them in the reference).
    obs = exp.rl_env_start()
    out(f"RL_env_start -> obs {obs.describe()}")
    action = exp.rl_agent_start(obs)
    out(f"RL_agent_start -> action {action.describe()}")
    terminal, reward, obs = exp.rl_env_step(action)
    out(f"RL_env_step -> terminal={terminal} reward={reward!r} obs {obs.describe()}")
    action = exp.rl_agent_step(reward, obs)
    out(f"RL_agent_step -> action {action.describe()}")
    exp.rl_agent_end(0.0)
    out("RL_agent_end -> (empty)")
    out(f"RL_num_steps -> {exp.rl_num_steps()} RL_return -> {exp.rl_return()!r} "
        f"RL_num_episodes -> {exp.rl_num_episodes()}")
    exp.rl_cleanup()
    out("RL_cleanup -> (empty)")
    out(f"RL_init -> {exp.rl_init()!r}")
    exp.rl_cleanup()
    out("RL_cleanup -> (empty)")


# ----------------------------------------------------------------------------------------------
# Command line

def _port_default() -> int:
    text = os.environ.get("RLGLUE_PORT", "")
    try:
        return int(text) if text.strip() else DEFAULT_PORT
    except ValueError:
        return DEFAULT_PORT


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="rlglue_peer.py", description="Independent RL-Glue 3 peer (stdlib only).")
    sub = parser.add_subparsers(dest="role", required=True)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--host", default="127.0.0.1", help="core address (default 127.0.0.1)")
    common.add_argument("--port", type=int, default=_port_default(),
                        help="core port (default $RLGLUE_PORT or 4096)")
    common.add_argument("--session", default=None,
                        help="send 'session=NAME' in the handshake (rlbridge core sessions)")
    common.add_argument("--connect-timeout", type=float, default=10.0,
                        help="keep retrying the connection this many seconds (default 10)")
    common.add_argument("--io-timeout", type=float, default=0.0,
                        help="give up when the core is silent this many seconds (0 = never)")
    common.add_argument("--trace", action="store_true", help="log every frame to stderr")

    agent = sub.add_parser("agent", parents=[common], help="serve as the agent")
    agent.add_argument("--kind", choices=("random", "tabular-q"), default="random")
    agent.add_argument("--seed", type=int, default=0)
    agent.add_argument("--alpha", type=float, default=0.1, help="Q-learning step size")
    agent.add_argument("--gamma", type=float, default=None,
                       help="discount (default: the task spec's DISCOUNTFACTOR)")
    agent.add_argument("--epsilon", type=float, default=0.1, help="exploration probability")
    agent.add_argument("--q-init", type=float, default=0.0, help="initial Q value")

    env = sub.add_parser("environment", parents=[common], help="serve the chain environment")
    env.add_argument("--length", type=int, default=10, help="number of cells N (>= 2)")
    env.add_argument("--obs-ints", type=int, default=0, help="extra ints in the observation")
    env.add_argument("--obs-doubles", type=int, default=0, help="doubles in the observation")
    env.add_argument("--obs-chars", type=int, default=0, help="chars in the observation")

    exp = sub.add_parser("experiment", parents=[common], help="drive an experiment")
    exp.add_argument("--episodes", type=int, default=10)
    exp.add_argument("--max-steps", type=int, default=0, help="RL_episode limit (0 = none)")
    exp.add_argument("--script", choices=("episodes", "all"), default="episodes",
                     help="episodes: E x RL_episode; all: every experiment command once")
    exp.add_argument("--term", action="store_true",
                     help="send kRLTerm before closing (reference experiments just close)")
    return parser


def _check_args(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    if not 0 < args.port < 65536:
        parser.error(f"--port {args.port} is not a TCP port")
    if args.role == "environment":
        if args.length < 2:
            parser.error("--length must be at least 2")
        for name in ("obs_ints", "obs_doubles", "obs_chars"):
            if not 0 <= getattr(args, name) <= MAX_COUNT - 1:
                parser.error(f"--{name.replace('_', '-')} must be in 0..{MAX_COUNT - 1}")
    if args.role == "experiment" and (args.episodes < 0 or not 0 <= args.max_steps < 2**32):
        parser.error("--episodes must be >= 0 and --max-steps in 0..2^32-1")


def main(argv: Iterable[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    _check_args(parser, args)
    role_code = {"agent": K_AGENT_CONNECTION, "environment": K_ENVIRONMENT_CONNECTION,
                 "experiment": K_EXPERIMENT_CONNECTION}[args.role]
    label = f"the core at {args.host}:{args.port}"
    try:
        conn = connect_with_retry(args.host, args.port, role_code, args.session,
                                  args.connect_timeout, args.io_timeout, label, args.trace)
    except (ConnectionLost, OSError) as err:
        print(f"rlglue_peer {args.role}: {err}", file=sys.stderr)
        return EXIT_CONNECT_FAILED
    try:
        if args.role == "agent":
            return serve(conn, PeerAgent(args.kind, args.seed, args.alpha, args.gamma,
                                         args.epsilon, args.q_init))
        if args.role == "environment":
            return serve(conn, ChainEnvironment(args.length, args.obs_ints, args.obs_doubles,
                                                args.obs_chars))
        return run_experiment(conn, args)
    finally:
        conn.close()


def run_experiment(conn: Connection, args: argparse.Namespace) -> int:
    exp = ExperimentClient(conn)

    def out(line: str) -> None:
        print(line, flush=True)

    try:
        if args.script == "all":
            run_script_all(exp, args.max_steps, out)
        else:
            run_episodes(exp, args.episodes, args.max_steps, out)
        if args.term:
            exp.rl_term()
    except ConnectionLost as err:
        print(f"rlglue_peer experiment: {err}", file=sys.stderr)
        return EXIT_CONNECTION_LOST
    except ProtocolError as err:
        print(f"rlglue_peer experiment: {err}", file=sys.stderr)
        return EXIT_PROTOCOL_ERROR
    except OSError as err:
        print(f"rlglue_peer experiment: sending to the core failed: {err}", file=sys.stderr)
        return EXIT_CONNECTION_LOST
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
