"""The core's side toward one RL-Glue program (PROTOCOL.md §4, §7), as the C++ proxies
(proxies/rlglue_environment.cc, rlglue_agent.cc) play it: listen, accept that program's
connection, then send it requests and read its replies. Standard library only.

    env = EnvironmentPeer.listen("127.0.0.1", 0)   # env.port is the bound port
    env.accept(timeout=60)                          # a C, Java, Python or rlbridge environment
    spec = env.env_init(); obs = env.env_start(); rot = env.env_step(action)

Every wait is bounded by `io_timeout`, so a stalled program raises ConnectionLost instead of
hanging; a dead one raises it at once (EOF).
"""

import socket
import time

from rlglue.network import Network, wire
from rlglue.network.Network import ConnectionLost
from rlglue.types import Observation, Reward_observation_terminal

DEFAULT_ACCEPT_TIMEOUT = 60.0  # s, as the C++ proxies' accept_timeout
DEFAULT_IO_TIMEOUT = 60.0      # s a program may take to answer one request


def _answerTo(code):
    return f"its answer to {Network.codeName(code)}"


# What a request waits for, formatted once here rather than at every request.
_ANSWER_TO = {code: _answerTo(code) for code in Network.CODE_NAMES}


class ProgramPeer:
    """One accepted RL-Glue client of one kind (handshake code `connectionCode`)."""
    connectionCode = 0
    kind = "program"

    def __init__(self, server, io_timeout=DEFAULT_IO_TIMEOUT):
        self.server = server
        self.port = server.getsockname()[1]
        self.io_timeout = io_timeout
        self.network = None

    @classmethod
    def listen(cls, host="127.0.0.1", port=0, io_timeout=DEFAULT_IO_TIMEOUT):
        server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            server.bind((host, port))
        except OSError as err:
            server.close()
            raise OSError(f"cannot listen for an RL-Glue {cls.kind} on {host}:{port} ({err}); "
                          f"choose another port (0 = any free one)") from None
        server.listen(4)
        return cls(server, io_timeout)

    @property
    def connected(self):
        return self.network is not None

    def accept(self, timeout=DEFAULT_ACCEPT_TIMEOUT):
        """Waits up to `timeout` s (None = forever) for a connection whose handshake is this
        kind's; connections that close or send another handshake are skipped, as the proxies do."""
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = None if deadline is None else deadline - time.monotonic()
            if left is not None and left <= 0:
                raise ConnectionLost(
                    f"no RL-Glue {self.kind} connected to port {self.port} within {timeout:g} s; "
                    f"start it with RLGLUE_PORT={self.port} (or --port {self.port})")
            self.server.settimeout(left)
            try:
                sock, address = self.server.accept()
            except socket.timeout:
                continue
            network = Network.Network("core")
            network.peer = f"the RL-Glue {self.kind} at {address[0]}:{address[1]}"
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            sock.settimeout(min(self.io_timeout, 10.0) if self.io_timeout else 10.0)
            network.sock = sock
            try:
                code = network.recvFrame("its handshake")
            except (ConnectionLost, Network.ProtocolError):
                network.close()
                continue
            if code != self.connectionCode:
                network.close()
                continue
            sock.settimeout(self.io_timeout)
            self.network = network
            return address

    def request(self, code, fill=None):
        """Sends request `code` (payload written by `fill(network)`), reads the reply, checks it
        carries the same code (PROTOCOL.md §3) and returns the network to read it from."""
        network = self._network()
        network.clearSendBuffer()
        if fill is not None:
            fill(network)
        return self._exchange(network, code)

    def _network(self):
        if self.network is None:
            raise ConnectionLost(f"no RL-Glue {self.kind} is connected (call accept() first)")
        return self.network

    def _exchange(self, network, code):
        """Sends the send buffer as request `code` and reads the reply of the same code."""
        network.sendFrame(code)
        got = network.recvFrame(_ANSWER_TO.get(code) or (lambda: _answerTo(code)))
        if got != code:
            raise Network.ProtocolError(
                f"{network.peer} answered {Network.codeName(code)} with "
                f"{Network.codeName(got)}; it is out of step with the protocol")
        return network

    def terminate(self):
        """kRLTerm, its answer ignored, then close (the core's shutdown, PROTOCOL.md §8)."""
        if self.network is None:
            return
        try:
            self.network.clearSendBuffer()
            self.network.sendFrame(Network.kRLTerm)
            self.network.sock.settimeout(1.0)
            self.network.recvFrame("its answer to kRLTerm")
        except (ConnectionLost, Network.ProtocolError, OSError):
            pass
        self.network.close()
        self.network = None

    def close(self):
        self.terminate()
        self.server.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class EnvironmentPeer(ProgramPeer):
    """The core toward one environment program: env_init ... env_message."""
    connectionCode = Network.kEnvironmentConnection
    kind = "environment"

    def env_init(self):
        network = self.request(Network.kEnvInit)
        spec = network.getString()
        network.expectEnd()
        return spec

    def env_start(self):
        network = self.request(Network.kEnvStart)
        observation = network.getObservation()
        network.expectEnd()
        return observation

    def env_step(self, action):
        # The per-step request, so written without the closure and wrappers of the others.
        network = self.network
        if network is None:
            network = self._network()  # raises
        network.sendBuffer = writer = wire.Writer()
        writer.put_abstract_type(action)
        reply = self._exchange(network, Network.kEnvStep).recvBuffer
        terminal, reward, observation = reply.get_reward_observation(Observation)
        reply.expect_end()
        return Reward_observation_terminal(reward, observation, terminal)

    def env_cleanup(self):
        self.request(Network.kEnvCleanup).expectEnd()

    def env_message(self, message):
        network = self.request(Network.kEnvMessage, lambda n: n.putString(message or ""))
        reply = network.getString()
        network.expectEnd()
        return reply


class AgentPeer(ProgramPeer):
    """The core toward one agent program: agent_init ... agent_message."""
    connectionCode = Network.kAgentConnection
    kind = "agent"

    def agent_init(self, task_spec):
        self.request(Network.kAgentInit, lambda n: n.putString(task_spec)).expectEnd()

    def agent_start(self, observation):
        network = self.request(Network.kAgentStart, lambda n: n.putObservation(observation))
        action = network.getAction()
        network.expectEnd()
        return action

    def agent_step(self, reward, observation):
        def fill(n):
            n.putDouble(reward)
            n.putObservation(observation)
        network = self.request(Network.kAgentStep, fill)
        action = network.getAction()
        network.expectEnd()
        return action

    def agent_end(self, reward):
        self.request(Network.kAgentEnd, lambda n: n.putDouble(reward)).expectEnd()

    def agent_cleanup(self):
        self.request(Network.kAgentCleanup).expectEnd()

    def agent_message(self, message):
        network = self.request(Network.kAgentMessage, lambda n: n.putString(message or ""))
        reply = network.getString()
        network.expectEnd()
        return reply


__all__ = ["AgentPeer", "EnvironmentPeer", "ConnectionLost"]
