#!/usr/bin/env python3
"""Deliberately broken RL-Glue peers for the conformance checker's negative tests (stdlib only).

Each mode breaks the protocol in one known way, so a test can assert that exactly the check for
that fault fails and says why:
  wrong-step-code  agent: answers kAgentStep with code 5 (kAgentStart's code)
  java-utf16       agent: writes message replies the way the Java codec does, with the string
                   length and frame length counted in characters while writing UTF-8 bytes
  hang-on-step     agent: never answers kAgentStep (waits until the checker closes)
  terminal-two     environment: answers every kEnvStep with terminal = 2
  unknown-code     experiment: sends RL_init, then a frame with the undefined code 99
  step-first       experiment: RL_init, RL_step (no RL_start: legal but senseless), RL_cleanup
  crash-on-empty-action       environment: answers every request, but dies (closes without a
                              reply) on an empty action, as the reference C skeleton segfaults
  crash-on-empty-observation  agent: answers every request, but dies on an empty observation
  close-on-end     agent: closes the connection instead of answering kAgentEnd
"""
import argparse
import socket
import struct
import sys

AGENT_CONNECTION, ENV_CONNECTION, EXPERIMENT_CONNECTION = 2, 3, 1
AGENT_INIT, AGENT_START, AGENT_STEP, AGENT_END, AGENT_CLEANUP, AGENT_MESSAGE = 4, 5, 6, 7, 8, 10
ENV_INIT, ENV_START, ENV_STEP, ENV_CLEANUP, ENV_MESSAGE = 11, 12, 13, 14, 19
RL_INIT, RL_STEP, RL_CLEANUP, RL_TERM = 20, 22, 23, 35


def frame(code: int, payload: bytes = b"") -> bytes:
    return struct.pack(">iI", code, len(payload)) + payload


def recv_exact(sock: socket.socket, size: int) -> bytes:
    data = b""
    while len(data) < size:
        chunk = sock.recv(size - len(data))
        if not chunk:
            raise EOFError
        data += chunk
    return data


def recv_frame(sock: socket.socket) -> tuple[int, bytes]:
    code, length = struct.unpack(">iI", recv_exact(sock, 8))
    return code, recv_exact(sock, length)


def string_payload(text: str) -> bytes:
    data = text.encode("utf-8")
    return struct.pack(">I", len(data)) + data


def one_int(value: int) -> bytes:
    """An abstract type holding one int (counts 1, 0, 0)."""
    return struct.pack(">IIIi", 1, 0, 0, value)


def agent_reply(mode: str, code: int, payload: bytes) -> bytes | None:
    if code == AGENT_STEP and mode == "hang-on-step":
        return None
    if code in (AGENT_START, AGENT_STEP):
        return frame(AGENT_START if mode == "wrong-step-code" else code, one_int(0))
    if code == AGENT_MESSAGE:
        (length,) = struct.unpack(">I", payload[:4])
        text = "echo: " + payload[4:4 + length].decode("utf-8")
        if mode == "java-utf16":
            # Network.putString / sizeOf(String) in the Java codec: String.length() for both.
            units = len(text.encode("utf-16-le")) // 2
            return struct.pack(">iII", code, 4 + units, units) + text.encode("utf-8")
        return frame(code, string_payload(text))
    return frame(code)


def env_reply(mode: str, code: int) -> bytes:
    if code == ENV_INIT:
        return frame(code, string_payload("VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 "
                                          "OBSERVATIONS INTS (0 9) ACTIONS INTS (0 1) REWARDS (-1 0)"))
    if code == ENV_START:
        return frame(code, one_int(0))
    if code == ENV_STEP:
        terminal = 2 if mode == "terminal-two" else 0
        return frame(code, struct.pack(">id", terminal, -1.0) + one_int(0))
    if code == ENV_MESSAGE:
        return frame(code, string_payload(""))
    return frame(code)


EMPTY_TYPE = struct.pack(">III", 0, 0, 0)


def dies_here(mode: str, code: int, payload: bytes) -> bool:
    """Whether this request ends the peer the way a crash does: a close, no reply."""
    if mode == "crash-on-empty-action":
        return code == ENV_STEP and payload == EMPTY_TYPE
    if mode == "crash-on-empty-observation":
        return (code == AGENT_START and payload == EMPTY_TYPE) or (code == AGENT_STEP and payload[8:] == EMPTY_TYPE)
    return mode == "close-on-end" and code == AGENT_END


def serve(sock: socket.socket, mode: str, role_code: int) -> int:
    while True:
        try:
            code, payload = recv_frame(sock)
        except (EOFError, ConnectionError):
            return 0
        if dies_here(mode, code, payload):
            sock.close()
            return 1
        if code == RL_TERM:
            sock.sendall(frame(RL_TERM))
            return 0
        reply = agent_reply(mode, code, payload) if role_code == AGENT_CONNECTION else env_reply(mode, code)
        if reply is not None:
            sock.sendall(reply)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=("wrong-step-code", "java-utf16", "hang-on-step", "terminal-two",
                                         "unknown-code", "step-first", "crash-on-empty-action",
                                         "crash-on-empty-observation", "close-on-end"))
    parser.add_argument("--port", type=int, required=True)
    args = parser.parse_args()
    role_code = {"terminal-two": ENV_CONNECTION, "crash-on-empty-action": ENV_CONNECTION,
                 "unknown-code": EXPERIMENT_CONNECTION,
                 "step-first": EXPERIMENT_CONNECTION}.get(args.mode, AGENT_CONNECTION)
    # The checker is already listening when it prints its port, so one connect suffices.
    sock = socket.create_connection(("127.0.0.1", args.port))
    sock.sendall(frame(role_code))
    if args.mode == "step-first":
        for code in (RL_INIT, RL_STEP, RL_CLEANUP):
            sock.sendall(frame(code))
            recv_frame(sock)
        return 0
    if role_code == EXPERIMENT_CONNECTION:
        sock.sendall(frame(RL_INIT))
        recv_frame(sock)
        sock.sendall(frame(99))
        try:
            recv_frame(sock)  # the checker closes instead of answering
        except (EOFError, ConnectionError):
            pass
        return 0
    return serve(sock, args.mode, role_code)


if __name__ == "__main__":
    sys.exit(main())
