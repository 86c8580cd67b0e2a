"""The codes of RL-Glue 3 (PROTOCOL.md §2) and class Network: one TCP connection to a core,
with a send buffer being built and the receive buffer of the last frame.

The byte layer is rlglue.network.wire (no I/O); this module only moves whole frames.
"""

import os
import socket
import sys
import time

from rlglue.network import wire
from rlglue.network.wire import ProtocolError  # noqa: F401  (re-exported for user code)
from rlglue.types import Action, Observation, RL_Abstract_Type, Reward_observation_terminal  # noqa: F401

kExperimentConnection = 1
kAgentConnection = 2
kEnvironmentConnection = 3

kAgentInit = 4
kAgentStart = 5
kAgentStep = 6
kAgentEnd = 7
kAgentCleanup = 8
kAgentMessage = 10

kEnvInit = 11
kEnvStart = 12
kEnvStep = 13
kEnvCleanup = 14
kEnvMessage = 19

kRLInit = 20
kRLStart = 21
kRLStep = 22
kRLCleanup = 23
kRLReturn = 24
kRLNumSteps = 25
kRLNumEpisodes = 26
kRLEpisode = 27
kRLAgentMessage = 33
kRLEnvMessage = 34

kRLTerm = 35

# The experimental API of the core (RL_glue.h); only the Java codec sent these in the reference.
kRLEnvStart = 36
kRLEnvStep = 37
kRLAgentStart = 38
kRLAgentStep = 39
kRLAgentEnd = 40

kLocalHost = "127.0.0.1"
kDefaultPort = 4096
kRetryTimeout = 2  # seconds between connection attempts, as every reference codec

kDefaultBufferSize = 4096
kIntSize = 4
kDoubleSize = 8
kCharSize = 1

# The persistent receive buffer (bytes): a frame that fits is read by one read in the usual
# case; a bigger one is read in chunks of kRecvChunk into a buffer of its own that grows only as
# its bytes arrive, so a hostile length field cannot make us allocate what was never sent.
kRecvBufferSize = 64 << 10
kRecvChunk = 1 << 20

kUnknownMessage = "Unknown Message: %s\n"

kStringEncoding = wire.STRING_ENCODING
kStringErrors = wire.STRING_ERRORS
kCharEncoding = wire.CHAR_ENCODING

if wire.numpy is not None:
    numpy_int_type = wire.numpy.dtype(">i4")
    numpy_float_type = wire.numpy.dtype(">f8")

CODE_NAMES = {value: name for name, value in list(globals().items())
              if name.startswith("k") and name[1].isupper() and isinstance(value, int)
              and 1 <= value <= 40}


def codeName(code):
    return f"{CODE_NAMES.get(code, 'unknown code')} ({code})"


# A socket with a timeout makes Python poll() before every send and recv, one system call more
# each. A reply is usually there by the time we read it (the peer runs as soon as our request
# arrives), and a request always fits in the socket's buffer, so sendFrame and _fill first try
# the plain call on the descriptor (non-blocking under a timeout) and wait through the socket,
# with its timeout, only when that would block. POSIX only; elsewhere, and for objects that are
# not sockets, only the socket's own calls.
_TRY_FD_FIRST = os.name == "posix" and hasattr(os, "readv")


class ConnectionLost(ConnectionError):
    """The core closed the connection, went silent past the I/O timeout, or never answered."""


def hostAndPort(host=None, port=None):
    """The given host and port, else RLGLUE_HOST (used as is, even empty) or 127.0.0.1 and
    RLGLUE_PORT or 4096."""
    if host is not None and port is not None:
        return host, port
    envHost, envPort = _hostAndPortFromEnvironment()
    return (envHost if host is None else host), (envPort if port is None else port)


def _hostAndPortFromEnvironment():
    host = os.environ.get("RLGLUE_HOST", kLocalHost)
    text = os.environ.get("RLGLUE_PORT")
    if text is None:
        return host, kDefaultPort
    try:
        port = int(text)
    except ValueError:
        raise ValueError(f"RLGLUE_PORT={text!r} is not a port number; set it to the core's "
                         f"TCP port (1-65535) or unset it for {kDefaultPort}") from None
    if not 0 < port < 65536:
        raise ValueError(f"RLGLUE_PORT={text!r} is not a TCP port (1-65535)")
    return host, port


class Network:
    def __init__(self, role="client"):
        self.sock = None
        self.role = role
        self.peer = "the RL-Glue core"
        self.trace = os.environ.get("RLGLUE_TRACE", "") not in ("", "0")
        self.useNumpy = wire.numpy_enabled()
        self.sendBuffer = wire.Writer()
        self.recvBuffer = wire.Reader(b"", use_numpy=self.useNumpy)
        # Bytes received and not yet taken as a frame: _inbox[_start:_end]. One recv_into here
        # usually brings a whole reply, and whatever came after it waits for the next frame.
        self._inbox = bytearray(kRecvBufferSize)
        self._inboxView = memoryview(self._inbox)
        self._start = self._end = 0
        self.getAbstractType = (self.getAbstractType_numpy if self.useNumpy
                                else self.getAbstractType_list)

    # -- connection

    def connect(self, host=kLocalHost, port=kDefaultPort, retryTimeout=kRetryTimeout,
                connectTimeout=None, ioTimeout=None):
        """Retries every retryTimeout seconds until the core accepts; forever by default (as the
        reference), else raises ConnectionLost after connectTimeout seconds. ioTimeout bounds
        every later wait for the core (None = wait as long as it takes, as the reference)."""
        self.peer = f"the RL-Glue core at {host}:{port}"
        deadline = None if connectTimeout is None else time.monotonic() + connectTimeout
        told = False
        while True:
            sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            try:
                sock.connect((host, port))
                break
            except OSError as err:
                sock.close()
                if deadline is not None and time.monotonic() + retryTimeout > deadline:
                    raise ConnectionLost(
                        f"RL-Glue Python {self.role} codec: could not connect to {self.peer} "
                        f"within {connectTimeout:g} s ({err}); start `rlbridge core` (or "
                        f"rl_glue) there, or set RLGLUE_HOST / RLGLUE_PORT") from None
                if not told:
                    print(f"RL-Glue Python {self.role} codec: no core at {host}:{port} yet "
                          f"({err}); retrying every {retryTimeout:g} s", file=sys.stderr,
                          flush=True)
                    told = True
                time.sleep(retryTimeout)
        sock.settimeout(ioTimeout)
        self.sock = sock
        self._start = self._end = 0

    def sendHandshake(self, connectionCode, session=None):
        """The first frame: connection type, empty payload. rlbridge's core groups connections
        by an optional "session=NAME" payload; reference cores read and discard it."""
        self.clearSendBuffer()
        if session:
            self.sendBuffer.data += b"session=" + session.encode(kStringEncoding)
        self.sendFrame(connectionCode)

    def close(self):
        if self.sock is not None:
            try:
                self.sock.close()
            except OSError:
                pass
            self.sock = None
        self._start = self._end = 0

    # -- frames

    def sendFrame(self, code):
        """Sends the send buffer as the payload of one frame (one write, header included)."""
        payload = self.sendBuffer.data
        if self.trace:
            self._log("sent", code, payload)
        if len(payload) > wire.MAX_FRAME_BYTES:
            wire.frame(code, payload)  # raises, naming the code and the size
        data = wire.HEADER.pack(code, len(payload)) + payload
        sock = self.sock
        try:
            sent = 0
            if _TRY_FD_FIRST and type(sock) is socket.socket:
                try:
                    sent = os.write(sock.fileno(), data)
                except BlockingIOError:
                    pass
            if sent < len(data):
                sock.sendall(memoryview(data)[sent:])
        except OSError as err:
            raise ConnectionLost(f"RL-Glue Python {self.role} codec: sending {codeName(code)} "
                                 f"to {self.peer} failed ({err}); the core has gone away, "
                                 f"restart it and then this {self.role}") from None

    def send(self):
        """The reference's raw send: the whole send buffer as is (it held the header too)."""
        self.sock.sendall(bytes(self.sendBuffer.data))

    def recvFrame(self, waitingFor="the next request"):
        """Reads one whole frame into the receive buffer; returns its code. `waitingFor` names
        what we wait for in a ConnectionLost: a text, or a function giving it (called only
        then)."""
        if self._end - self._start < 8:
            self._fill(8, waitingFor)
        start = self._start
        code, length = wire.HEADER.unpack_from(self._inbox, start)
        if length > wire.MAX_FRAME_BYTES:
            wire.parse_header(self._inboxView[start:start + 8], self.peer)  # raises
        if 8 + length <= kRecvBufferSize:
            if self._end - start < 8 + length:
                self._fill(8 + length, waitingFor, code, length)
                start = self._start
            self._start = end = start + 8 + length
            payload = bytes(self._inboxView[start + 8:end])
            if end == self._end:
                self._start = self._end = 0  # the next read may fill the whole buffer
        else:
            payload = self._recvLarge(code, length)
        if self.trace:
            self._log("received", code, payload)
        self.recvBuffer = wire.Reader(payload, lambda: f"{codeName(code)} from {self.peer}",
                                      self.useNumpy)
        return code

    def recv(self, size):
        """Reads exactly `size` bytes into a fresh receive buffer; returns the count."""
        self.recvBuffer = wire.Reader(self._recvExactly(size, f"{size} bytes"),
                                      f"data from {self.peer}", self.useNumpy)
        return size

    def _consume(self, size):
        self._start += size
        if self._start == self._end:
            self._start = self._end = 0  # the next recv_into may use the whole buffer

    def _fill(self, need, waitingFor, code=None, length=None):
        """Receives until `need` bytes are buffered (need <= kRecvBufferSize): the frame header
        (code None) or the whole frame whose header is (code, length)."""
        if self._start + need > kRecvBufferSize:
            have = self._end - self._start
            # Through a copy: the two ranges may overlap.
            self._inbox[:have] = bytes(self._inboxView[self._start:self._end])
            self._start, self._end = 0, have
        sock = self.sock
        fdFirst = _TRY_FD_FIRST and type(sock) is socket.socket
        while self._end - self._start < need:
            view = self._inboxView[self._end:]
            try:
                got = None
                if fdFirst:
                    try:
                        got = os.readv(sock.fileno(), [view])
                    except BlockingIOError:
                        pass
                if got is None:
                    got = sock.recv_into(view)
            except OSError as err:
                raise self._recvFailed(err, waitingFor, code, length) from None
            if not got:
                have = self._end - self._start
                raise self._eof(have - 8 if code is not None else have,
                                length if code is not None else 8, waitingFor, code, length)
            self._end += got

    def _recvLarge(self, code, length):
        """The payload of a frame too big for the receive buffer: what is buffered already,
        then chunks of at most kRecvChunk bytes, exactly up to its end."""
        buf = bytearray(self._inboxView[self._start + 8:self._end])
        self._start = self._end = 0
        while len(buf) < length:
            chunk = self._recvChunk(min(length - len(buf), kRecvChunk), None, code, length)
            if not chunk:
                raise self._eof(len(buf), length, None, code, length)
            buf += chunk
        return bytes(buf)

    def _recvExactly(self, size, what):
        """Exactly `size` bytes, the buffered ones first (the reference's raw recv)."""
        buf = bytearray(self._inboxView[self._start:min(self._end, self._start + size)])
        self._consume(len(buf))
        while len(buf) < size:
            chunk = self._recvChunk(min(size - len(buf), kRecvChunk), what)
            if not chunk:
                raise self._eof(len(buf), size, what)
            buf += chunk
        return bytes(buf)

    def _recvChunk(self, size, waitingFor, code=None, length=None):
        try:
            return self.sock.recv(size)
        except OSError as err:
            raise self._recvFailed(err, waitingFor, code, length) from None

    # The messages below are built only when something has gone wrong.

    @staticmethod
    def _waitedFor(waitingFor, code, length):
        if code is not None:
            return f"the {length}-byte payload of {codeName(code)}"
        return waitingFor() if callable(waitingFor) else waitingFor

    def _recvFailed(self, err, waitingFor, code, length):
        what = self._waitedFor(waitingFor, code, length)
        if isinstance(err, socket.timeout):
            return ConnectionLost(f"RL-Glue Python {self.role} codec: {self.peer} sent "
                                  f"nothing within the I/O timeout while we waited for "
                                  f"{what}")
        return ConnectionLost(f"RL-Glue Python {self.role} codec: the connection to "
                              f"{self.peer} failed while we waited for {what} ({err})")

    def _eof(self, have, size, waitingFor, code=None, length=None):
        what = self._waitedFor(waitingFor, code, length)
        got = f" after {have} of {size} bytes" if have else ""
        return ConnectionLost(
            f"RL-Glue Python {self.role} codec: {self.peer} closed the connection "
            f"(EOF){got} while we waited for {what}; the core has stopped or "
            f"dropped this {self.role}: restart the core, then this {self.role}")

    def _log(self, verb, code, payload):
        shown = payload[:64].hex() + ("..." if len(payload) > 64 else "")
        print(f"rlglue {self.role} {verb} {codeName(code)} len={len(payload)} {shown}",
              file=sys.stderr, flush=True)

    # -- buffers (reference names)

    def clearSendBuffer(self):
        self.sendBuffer = wire.Writer()

    def clearRecvBuffer(self):
        self.recvBuffer = wire.Reader(b"", use_numpy=self.useNumpy)

    flipSendBuffer = clearSendBuffer
    flipRecvBuffer = clearRecvBuffer

    def getInt(self):
        return self.recvBuffer.get_int()

    def getUnsignedInt(self):
        return self.recvBuffer.get_uint()

    def getDouble(self):
        return self.recvBuffer.get_double()

    def getString(self):
        return self.recvBuffer.get_string()

    def getAbstractType_list(self):
        reader = self.recvBuffer
        saved, reader.use_numpy = reader.use_numpy, False
        try:
            return reader.get_abstract_type(RL_Abstract_Type)
        finally:
            reader.use_numpy = saved

    def getAbstractType_numpy(self):
        return self.recvBuffer.get_abstract_type(RL_Abstract_Type)

    def getObservation(self):
        return self.recvBuffer.get_abstract_type(Observation)

    def getAction(self):
        return self.recvBuffer.get_abstract_type(Action)

    def expectEnd(self):
        self.recvBuffer.expect_end()

    def putInt(self, value):
        self.sendBuffer.put_int(value)

    def putUnsignedInt(self, value):
        self.sendBuffer.put_uint(value)

    def putDouble(self, value):
        self.sendBuffer.put_double(value)

    def putString(self, value):
        self.sendBuffer.put_string(value)

    def putAbstractType(self, value):
        self.sendBuffer.put_abstract_type(value)

    putObservation = putAbstractType
    putAction = putAbstractType

    def putRewardObservation(self, rewardObservation):
        self.sendBuffer.put_reward_observation(rewardObservation)

    # -- sizes (reference names; the frame header is computed from the buffer instead)

    @staticmethod
    def sizeOfAbstractType(value):
        if value is None:
            return 12
        return (12 + kIntSize * len(_seq(value.intArray)) + kDoubleSize * len(_seq(value.doubleArray))
                + kCharSize * len(_seq(value.charArray)))

    sizeOfAction = sizeOfAbstractType
    sizeOfObservation = sizeOfAbstractType

    @staticmethod
    def sizeOfRewardObservation(rewardObservation):
        return kIntSize + kDoubleSize + Network.sizeOfAbstractType(rewardObservation.o)


def _seq(values):
    return () if values is None else values
