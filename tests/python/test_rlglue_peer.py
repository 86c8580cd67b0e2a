"""Self-test of rlglue_peer.py, stdlib only, no C++ needed.

Byte expectations are written out by hand from ../shared/reference/PROTOCOL.md (not produced by
the peer's own encoder), so a shared misreading cannot make encoder and test agree.
Run from the repo root: python3 -m unittest discover -s tests/python -p 'test_*.py'
"""

from __future__ import annotations

import contextlib
import io
import os
import socket
import struct
import subprocess
import sys
import threading
import time
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import rlglue_peer as peer  # noqa: E402  (path set up just above)

PEER_SCRIPT = HERE / "rlglue_peer.py"
SHARED_DIR = Path(os.environ.get("RLBRIDGE_SHARED_DIR") or HERE.parents[1].parent / "shared")
TRACES_DIR = SHARED_DIR / "interop" / "traces"
PROCESS_TIMEOUT_S = 10

GRID_SPEC = ("VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.95 OBSERVATIONS INTS "
             "(0 87) ACTIONS INTS (0 3) REWARDS (-1 10)")


def hx(text: str) -> bytes:
    return bytes.fromhex(text.replace(" ", ""))


def chain_spec(length: int) -> str:
    return (f"VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1.0 OBSERVATIONS INTS "
            f"(0 {length - 1}) ACTIONS INTS (0 1) REWARDS (-1 0) EXTRA rlglue_peer.py chain")


def wire_string(text: str) -> bytes:
    data = text.encode("utf-8")
    return struct.pack(">I", len(data)) + data


# ----------------------------------------------------------------------------------------------
# Helpers: a raw-socket stub core and peer subprocesses

class RawPeer:
    """The stub core's end of one accepted connection: raw bytes, no rlglue_peer code."""

    def __init__(self, sock: socket.socket):
        self.sock = sock
        self.sock.settimeout(PROCESS_TIMEOUT_S)
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    def send(self, data: bytes) -> None:
        self.sock.sendall(data)

    def recv_exact(self, size: int) -> bytes:
        buf = b""
        while len(buf) < size:
            chunk = self.sock.recv(size - len(buf))
            if not chunk:
                raise AssertionError(f"peer closed after {len(buf)} of {size} bytes")
            buf += chunk
        return buf

    def recv_frame(self) -> bytes:
        """Returns the whole frame (header included) so tests compare exact bytes."""
        header = self.recv_exact(8)
        return header + self.recv_exact(struct.unpack(">I", header[4:])[0])

    def exchange(self, request: bytes) -> bytes:
        self.send(request)
        return self.recv_frame()

    def at_eof(self) -> bool:
        return self.sock.recv(1) == b""

    def close(self) -> None:
        self.sock.close()


class StubCore:
    """A listening socket on 127.0.0.1, port chosen by the kernel."""

    def __init__(self):
        self.server = socket.create_server(("127.0.0.1", 0))
        self.server.settimeout(PROCESS_TIMEOUT_S)
        self.port = self.server.getsockname()[1]

    def accept(self) -> RawPeer:
        return RawPeer(self.server.accept()[0])

    def close(self) -> None:
        self.server.close()


def start_peer(port: int, *args: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, str(PEER_SCRIPT), *args, "--port", str(port),
                             "--connect-timeout", "5"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def finish(proc: subprocess.Popen) -> tuple[int, str, str]:
    out, err = proc.communicate(timeout=PROCESS_TIMEOUT_S)
    return proc.returncode, out, err


class StubCoreTestCase(unittest.TestCase):
    def setUp(self):
        self.core = StubCore()
        self.addCleanup(self.core.close)
        self.procs: list[subprocess.Popen] = []
        self.addCleanup(self._reap)

    def _reap(self):
        for proc in self.procs:
            if proc.poll() is None:
                proc.kill()
            proc.communicate()

    def launch(self, *args: str) -> tuple[subprocess.Popen, RawPeer]:
        proc = start_peer(self.core.port, *args)
        self.procs.append(proc)
        conn = self.core.accept()
        self.addCleanup(conn.close)
        return proc, conn


# ----------------------------------------------------------------------------------------------
# Encoding

class EncodingTest(unittest.TestCase):
    def test_observation_zero_is_three_counts_then_one_int(self):
        self.assertEqual(peer.encode_adt(peer.AbstractType(ints=(0,))),
                         hx("00000001 00000000 00000000 00000000"))

    def test_abstract_type_orders_counts_ints_doubles_chars(self):
        adt = peer.AbstractType(ints=(1, -1), doubles=(0.5,), chars=b"ab")
        self.assertEqual(peer.encode_adt(adt), hx("00000002 00000001 00000002 00000001 ffffffff "
                                                  "3fe0000000000000 6162"))

    def test_empty_abstract_type_is_twelve_zero_bytes(self):
        self.assertEqual(peer.encode_adt(peer.EMPTY_ADT), bytes(12))

    def test_string_length_prefix_counts_utf8_bytes_not_characters(self):
        self.assertEqual(peer.encode_string("h\u00e9llo"), hx("00000006 68c3a96c6c6f"))

    def test_frame_header_is_signed_code_then_payload_length(self):
        self.assertEqual(peer.encode_frame(13, b"\x01\x02\x03"), hx("0000000d 00000003 010203"))
        self.assertEqual(peer.encode_frame(-1), hx("ffffffff 00000000"))

    def test_extreme_values_round_trip_bit_exactly(self):
        adt = peer.AbstractType(ints=(2147483647, -2147483648, 0),
                                doubles=(7.8125e147, -7.8125e147, -0.0, float("inf")),
                                chars=b"\x00\xff ")
        layout = ("i32", "f64", "adt", "str")
        values = (-2, -0.0078125, adt, "caf\u00e9")
        encoded = peer.encode_payload(layout, values)
        decoded = peer.decode_payload(layout, encoded)
        self.assertEqual(peer.encode_payload(layout, decoded), encoded)
        self.assertEqual(decoded[:3], values[:3])
        self.assertEqual(decoded[3], "caf\u00e9")

    def test_invalid_utf8_string_bytes_survive_decode_and_encode(self):
        raw = hx("00000003 ff00c3")
        self.assertEqual(peer.encode_payload(peer.STR, peer.decode_payload(peer.STR, raw)), raw)

    def test_decoder_accepts_exactly_one_million_chars(self):
        payload = struct.pack(">III", 0, 0, 1_000_000) + b"x" * 1_000_000
        (adt,) = peer.decode_payload(peer.ADT, payload)
        self.assertEqual(len(adt.chars), 1_000_000)

    def test_decoder_refuses_counts_over_one_million_before_reading_data(self):
        for counts in ((1_000_001, 0, 0), (0, 1_000_001, 0), (0, 0, 1_000_001)):
            with self.subTest(counts=counts), self.assertRaisesRegex(peer.ProtocolError,
                                                                     "1,000,000"):
                peer.decode_payload(peer.ADT, struct.pack(">III", *counts))

    def test_encoder_refuses_counts_over_one_million(self):
        with self.assertRaises(peer.ProtocolError):
            peer.encode_adt(peer.AbstractType(chars=b"x" * 1_000_001))

    def test_decoder_reports_truncated_and_trailing_bytes(self):
        with self.assertRaisesRegex(peer.ProtocolError, "truncated"):
            peer.decode_payload(peer.ADT, hx("00000002 00000000 00000000 00000001"))
        with self.assertRaisesRegex(peer.ProtocolError, "trailing"):
            peer.decode_payload(peer.F64, hx("3ff0000000000000 00"))

    def test_handshake_payload_carries_the_session_name(self):
        self.assertEqual(peer.handshake_payload(None), b"")
        self.assertEqual(peer.handshake_payload("s1"), b"session=s1")


class TaskSpecTest(unittest.TestCase):
    def test_grid_spec_gives_state_and_action_ranges(self):
        spec = peer.parse_task_spec(GRID_SPEC + " EXTRA Grid")
        self.assertEqual((spec.discount, spec.obs_ints, spec.act_ints), (0.95, [(0, 87)], [(0, 3)]))

    def test_repeat_counts_doubles_chars_and_special_words(self):
        spec = peer.parse_task_spec(
            "VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR .7 OBSERVATIONS INTS (0 1)"
            "(2 -5 3) DOUBLES (2 -1.2 0.5)(-.07 .07) (UNSPEC 100.5) CHARCOUNT 32 ACTIONS INTS "
            "(5 0 4) ( NEGINF 0x10 ) CHARCOUNT 8 REWARDS (-5.0 5.0) EXTRA INTS (9 9)")
        self.assertEqual(spec.obs_ints, [(0, 1), (-5, 3), (-5, 3)])
        self.assertEqual(spec.obs_doubles, [(-1.2, 0.5), (-1.2, 0.5), (-0.07, 0.07), (None, 100.5)])
        self.assertEqual((spec.obs_chars, spec.act_chars), (32, 8))
        self.assertEqual(spec.act_ints, [(0, 4)] * 5 + [(None, 16)])

    def test_non_taskspec_strings_are_not_parsed(self):
        for text in ("sample task spec", "", "VERSION RL-Glue-2.0 PROBLEMTYPE episodic"):
            with self.subTest(text=text):
                self.assertIsNone(peer.parse_task_spec(text))

    def test_chain_spec_describes_every_observation_field(self):
        env = peer.ChainEnvironment(length=5, obs_ints=2, obs_doubles=1, obs_chars=3)
        spec = peer.parse_task_spec(env.task_spec())
        self.assertEqual(spec.obs_ints, [(0, 4), (-6, 6), (-6, 6)])
        self.assertEqual((spec.obs_doubles, spec.obs_chars, spec.act_ints),
                         ([(-5.0, 5.0)], 3, [(0, 1)]))
        for position in range(5):
            env.position = position
            obs = env.observation()
            self.assertTrue(all(lo <= v <= hi for v, (lo, hi) in zip(obs.ints, spec.obs_ints)))
            self.assertTrue(all(lo <= v <= hi for v, (lo, hi) in
                                zip(obs.doubles, spec.obs_doubles)))
            self.assertEqual(len(obs.chars), 3)


# ----------------------------------------------------------------------------------------------
# Role logic without sockets

def run_episode(agent: peer.PeerAgent, env, max_steps: int = 1000) -> int:
    """Glue-style loop (PROTOCOL.md §5 RL_start/RL_step); returns the number of env steps."""
    (obs,) = env.env_start()
    (action,) = agent.agent_start(obs)
    for steps in range(1, max_steps + 1):
        terminal, reward, obs = env.env_step(action)
        if terminal:
            agent.agent_end(reward)
            return steps
        (action,) = agent.agent_step(reward, obs)
    return max_steps


class OpenGrid:
    """A wall-free W x H gridworld with the rlbridge Grid's encoding (COMPONENTS.md §4.7):
    observation y*W + x, actions 0 x+1, 1 y+1, 2 x-1, 3 y-1, -1 per step, 0 on the goal."""

    def __init__(self, width: int = 5, height: int = 4):
        self.width, self.height = width, height
        self.x = self.y = 0

    def env_start(self):
        self.x = self.y = 0
        return (peer.AbstractType(ints=(0,)),)

    def env_step(self, action):
        dx, dy = {0: (1, 0), 1: (0, 1), 2: (-1, 0), 3: (0, -1)}[action.ints[0]]
        self.x = min(max(self.x + dx, 0), self.width - 1)
        self.y = min(max(self.y + dy, 0), self.height - 1)
        at_goal = (self.x, self.y) == (self.width - 1, self.height - 1)
        return (int(at_goal), 0.0 if at_goal else -1.0,
                peer.AbstractType(ints=(self.y * self.width + self.x,)))


class RoleLogicTest(unittest.TestCase):
    def test_chain_walks_right_to_a_zero_reward_terminal(self):
        env = peer.ChainEnvironment(length=3)
        self.assertEqual(env.env_start(), (peer.AbstractType(ints=(0,)),))
        right = peer.AbstractType(ints=(1,))
        self.assertEqual(env.env_step(right), (0, -1.0, peer.AbstractType(ints=(1,))))
        self.assertEqual(env.env_step(right), (1, 0.0, peer.AbstractType(ints=(2,))))

    def test_chain_clamps_at_the_left_wall_and_ignores_empty_actions(self):
        env = peer.ChainEnvironment(length=3)
        env.env_start()
        self.assertEqual(env.env_step(peer.AbstractType(ints=(0,)))[2].ints, (0,))
        warning = io.StringIO()
        with contextlib.redirect_stderr(warning):
            result = env.env_step(peer.EMPTY_ADT)
        self.assertEqual(result, (0, -1.0, peer.AbstractType(ints=(0,))))
        self.assertIn("not 0 or 1", warning.getvalue())

    def test_environment_role_rejects_unknown_codes(self):
        with self.assertRaisesRegex(peer.ProtocolError, "99"):
            peer.ChainEnvironment().handle(99, b"")

    def test_random_agent_is_reproducible_from_its_seed(self):
        def actions(seed):
            agent = peer.PeerAgent("random", seed=seed)
            agent.agent_init(GRID_SPEC + " EXTRA")
            return [agent.agent_start(peer.AbstractType(ints=(0,)))[0].ints[0] for _ in range(40)]
        self.assertEqual(actions(7), actions(7))
        self.assertNotEqual(actions(7), actions(8))
        self.assertEqual(set(actions(7)), {0, 1, 2, 3})

    def test_tabular_q_learns_the_shortest_chain_walk(self):
        env, agent = peer.ChainEnvironment(length=8), peer.PeerAgent("tabular-q", seed=1, alpha=0.5)
        agent.agent_init(env.task_spec())
        for _ in range(60):
            run_episode(agent, env)
        agent.epsilon = 0.0
        self.assertEqual(run_episode(agent, env), 7)

    def test_tabular_q_learns_a_grid_with_the_rlbridge_grid_encoding(self):
        grid, agent = OpenGrid(5, 4), peer.PeerAgent("tabular-q", seed=3, alpha=0.5)
        agent.agent_init("VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 0.95 "
                         "OBSERVATIONS INTS (0 19) ACTIONS INTS (0 3) REWARDS (-1 0) EXTRA")
        first = run_episode(agent, grid)
        for _ in range(150):
            run_episode(agent, grid)
        agent.epsilon = 0.0
        self.assertEqual(run_episode(agent, grid), 4 + 3)  # Manhattan distance to the goal
        self.assertGreater(first, 7)

    def test_tabular_q_refuses_an_observation_outside_the_spec(self):
        agent = peer.PeerAgent("tabular-q")
        agent.agent_init(chain_spec(3))
        with self.assertRaisesRegex(peer.ProtocolError, "outside"):
            agent.agent_start(peer.AbstractType(ints=(3,)))

    def test_tabular_q_refuses_a_task_without_int_ranges(self):
        with self.assertRaisesRegex(peer.ProtocolError, "tabular-q needs"):
            peer.PeerAgent("tabular-q").agent_init("sample task spec")


# ----------------------------------------------------------------------------------------------
# Loopback: the stub core drives real peer processes over TCP

class EnvironmentLoopbackTest(StubCoreTestCase):
    def test_environment_session_matches_hand_computed_bytes(self):
        proc, conn = self.launch("environment", "--length", "3", "--session", "abc")
        self.assertEqual(conn.recv_frame(), hx("00000003 0000000b") + b"session=abc")
        spec = wire_string(chain_spec(3))
        self.assertEqual(conn.exchange(hx("0000000b 00000000")),
                         hx("0000000b") + struct.pack(">I", len(spec)) + spec)
        self.assertEqual(conn.exchange(hx("0000000c 00000000")),
                         hx("0000000c 00000010 00000001 00000000 00000000 00000000"))
        step_right = hx("0000000d 00000010 00000001 00000000 00000000 00000001")
        self.assertEqual(conn.exchange(step_right),
                         hx("0000000d 0000001c 00000000 bff0000000000000 "
                            "00000001 00000000 00000000 00000001"))
        self.assertEqual(conn.exchange(step_right),
                         hx("0000000d 0000001c 00000001 0000000000000000 "
                            "00000001 00000000 00000000 00000002"))
        self.assertEqual(conn.exchange(hx("00000013 00000005 00000001 3f")),
                         hx("00000013 00000012 0000000e") + b"chain length 3")
        self.assertEqual(conn.exchange(hx("0000000e 00000000")), hx("0000000e 00000000"))
        self.assertEqual(conn.exchange(hx("00000023 00000000")), hx("00000023 00000000"))
        self.assertEqual(finish(proc)[0], 0)

    def test_observation_carries_extra_ints_doubles_and_chars(self):
        proc, conn = self.launch("environment", "--obs-ints", "1", "--obs-doubles", "1",
                                 "--obs-chars", "2")
        self.assertEqual(conn.recv_frame(), hx("00000003 00000000"))
        self.assertEqual(conn.exchange(hx("0000000c 00000000")),
                         hx("0000000c 0000001e 00000002 00000001 00000002 00000000 ffffffff "
                            "0000000000000000 6162"))
        self.assertEqual(conn.exchange(hx("0000000d 00000010 00000001 00000000 00000000 "
                                          "00000001")),
                         hx("0000000d 0000002a 00000000 bff0000000000000 00000002 00000001 "
                            "00000002 00000001 fffffffe 3ff0000000000000 6263"))
        conn.exchange(hx("00000023 00000000"))
        self.assertEqual(finish(proc)[0], 0)


class AgentLoopbackTest(StubCoreTestCase):
    def test_agent_answers_every_request_with_its_own_code(self):
        proc, conn = self.launch("agent", "--seed", "5")
        self.assertEqual(conn.recv_frame(), hx("00000002 00000000"))
        spec = wire_string(chain_spec(4))
        self.assertEqual(conn.exchange(hx("00000004") + struct.pack(">I", len(spec)) + spec),
                         hx("00000004 00000000"))
        obs0 = hx("00000001 00000000 00000000 00000000")
        for request in (hx("00000005 00000010") + obs0,
                        hx("00000006 00000018 bff0000000000000 00000001 00000000 00000000 "
                           "00000001")):
            reply = conn.exchange(request)
            self.assertEqual(reply[:20], request[:4] + hx("00000010 00000001 00000000 00000000"))
            self.assertIn(reply[20:], (hx("00000000"), hx("00000001")))
        self.assertEqual(conn.exchange(hx("00000007 00000008 0000000000000000")),
                         hx("00000007 00000000"))
        self.assertEqual(conn.exchange(hx("00000008 00000000")), hx("00000008 00000000"))
        reply_text = wire_string("rlglue_peer.py random agent: h\u00e9llo")
        self.assertEqual(conn.exchange(hx("0000000a 0000000a") + wire_string("h\u00e9llo")),
                         hx("0000000a") + struct.pack(">I", len(reply_text)) + reply_text)
        self.assertEqual(conn.exchange(hx("00000023 00000000")), hx("00000023 00000000"))
        self.assertEqual(finish(proc)[0], 0)

    def test_tabular_q_agent_is_deterministic_across_processes(self):
        def first_actions():
            proc, conn = self.launch("agent", "--kind", "tabular-q", "--seed", "2",
                                     "--epsilon", "0.5")
            conn.recv_frame()
            spec = wire_string(chain_spec(6))
            conn.exchange(hx("00000004") + struct.pack(">I", len(spec)) + spec)
            replies = [conn.exchange(hx("00000005 00000010 00000001 00000000 00000000 00000000"))
                       for _ in range(16)]
            conn.exchange(hx("00000023 00000000"))
            self.assertEqual(finish(proc)[0], 0)
            return replies
        first = first_actions()
        self.assertEqual(first, first_actions())
        self.assertEqual({r[20:] for r in first}, {hx("00000000"), hx("00000001")})

    def test_request_split_into_single_bytes_is_reassembled(self):
        proc, conn = self.launch("agent")
        conn.recv_frame()
        for byte in hx("00000004 00000004 00000000"):
            conn.send(bytes([byte]))
            time.sleep(0.002)
        self.assertEqual(conn.recv_frame(), hx("00000004 00000000"))
        conn.exchange(hx("00000023 00000000"))
        self.assertEqual(finish(proc)[0], 0)

    def test_eof_from_the_core_exits_nonzero_with_a_message(self):
        proc, conn = self.launch("agent")
        conn.recv_frame()
        conn.close()
        code, _, err = finish(proc)
        self.assertEqual(code, peer.EXIT_CONNECTION_LOST)
        self.assertIn("closed the connection", err)

    def test_eof_inside_a_payload_exits_nonzero(self):
        proc, conn = self.launch("environment")
        conn.recv_frame()
        conn.send(hx("0000000d 00000010 00000001"))
        conn.close()
        code, _, err = finish(proc)
        self.assertEqual(code, peer.EXIT_CONNECTION_LOST)
        self.assertIn("4 of 16 bytes", err)

    def test_unknown_code_exits_1_and_names_it(self):
        proc, conn = self.launch("agent")
        conn.recv_frame()
        conn.send(hx("00000063 00000002 abcd"))
        code, _, err = finish(proc)
        self.assertEqual(code, 1)
        self.assertIn("99", err)
        self.assertTrue(conn.at_eof())

    def test_frame_over_64_mib_is_refused_without_waiting_for_it(self):
        proc, conn = self.launch("agent")
        conn.recv_frame()
        conn.send(hx("00000005 04000001"))
        code, _, err = finish(proc)
        self.assertEqual(code, 1)
        self.assertIn("67108865", err)

    def test_observation_with_over_a_million_ints_is_refused(self):
        proc, conn = self.launch("agent")
        conn.recv_frame()
        conn.send(hx("00000005 0000000c 000f4241 00000000 00000000"))
        code, _, err = finish(proc)
        self.assertEqual(code, 1)
        self.assertIn("1,000,000", err)


class ConnectTest(unittest.TestCase):
    def test_peer_retries_until_the_core_listens(self):
        probe = socket.create_server(("127.0.0.1", 0))
        port = probe.getsockname()[1]
        probe.close()
        proc = start_peer(port, "environment")
        try:
            time.sleep(0.3)  # the peer is now retrying against a closed port
            with socket.create_server(("127.0.0.1", port)) as server:
                server.settimeout(PROCESS_TIMEOUT_S)
                conn = RawPeer(server.accept()[0])
                self.assertEqual(conn.recv_frame(), hx("00000003 00000000"))
                conn.exchange(hx("00000023 00000000"))
                conn.close()
            self.assertEqual(finish(proc)[0], 0)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.communicate()

    def test_peer_gives_up_after_the_connect_timeout(self):
        probe = socket.create_server(("127.0.0.1", 0))
        port = probe.getsockname()[1]
        probe.close()
        started = time.monotonic()
        result = subprocess.run([sys.executable, str(PEER_SCRIPT), "agent", "--port", str(port),
                                 "--connect-timeout", "0.5"],
                                capture_output=True, text=True, timeout=PROCESS_TIMEOUT_S)
        self.assertEqual(result.returncode, peer.EXIT_CONNECT_FAILED)
        self.assertIn("could not connect", result.stderr)
        self.assertLess(time.monotonic() - started, 5)


class ExperimentLoopbackTest(StubCoreTestCase):
    def test_episodes_mode_sends_documented_requests_and_prints_one_line_each(self):
        proc, conn = self.launch("experiment", "--episodes", "2", "--max-steps", "5")
        self.assertEqual(conn.recv_frame(), hx("00000001 00000000"))
        self.assertEqual(conn.recv_frame(), hx("00000014 00000000"))
        conn.send(hx("00000014 00000008 00000004") + b"spec")
        for terminal, steps, total in ((1, 4, "c008000000000000"), (0, 5, "c014000000000000")):
            self.assertEqual(conn.recv_frame(), hx("0000001b 00000004 00000005"))
            conn.send(hx("0000001b 00000004") + struct.pack(">i", terminal))
            self.assertEqual(conn.recv_frame(), hx("00000019 00000000"))
            conn.send(hx("00000019 00000004") + struct.pack(">i", steps))
            self.assertEqual(conn.recv_frame(), hx("00000018 00000000"))
            conn.send(hx("00000018 00000008") + hx(total))
        self.assertEqual(conn.recv_frame(), hx("00000017 00000000"))
        conn.send(hx("00000017 00000000"))
        self.assertTrue(conn.at_eof())
        code, out, _ = finish(proc)
        self.assertEqual(code, 0)
        self.assertEqual(out.splitlines(), ["episode=1 steps=4 return=-3.0 terminal=1",
                                            "episode=2 steps=5 return=-5.0 terminal=0"])

    def test_reply_with_another_code_is_a_protocol_error(self):
        proc, conn = self.launch("experiment")
        conn.recv_frame()
        conn.recv_frame()
        conn.send(hx("00000015 00000000"))
        code, _, err = finish(proc)
        self.assertEqual(code, 1)
        self.assertIn("not synched", err)


# ----------------------------------------------------------------------------------------------
# End to end: all three peer roles through a minimal Python glue

class MiniGlue(threading.Thread):
    """Just enough of the core (PROTOCOL.md §5-§6) to run the three peer roles together."""

    def __init__(self):
        super().__init__(daemon=True)
        self.server = socket.create_server(("127.0.0.1", 0))
        self.server.settimeout(PROCESS_TIMEOUT_S)
        self.port = self.server.getsockname()[1]
        self.error: BaseException | None = None

    def _call(self, conn, code, requests, replies, *args):
        conn.send_frame(code, peer.encode_payload(requests[code], args))
        reply_code, payload = conn.recv_frame()
        if reply_code != code:
            raise AssertionError(f"{peer.code_name(code)} answered with {reply_code}")
        return peer.decode_payload(replies[code], payload)

    def run(self):
        try:
            self._serve()
        except BaseException as err:  # surfaced by the test through self.error
            self.error = err
        finally:
            self.server.close()

    def _serve(self):
        roles = {}
        while len(roles) < 3:
            sock = self.server.accept()[0]
            sock.settimeout(PROCESS_TIMEOUT_S)
            conn = peer.Connection(sock, "mini glue")
            roles[conn.recv_frame()[0]] = conn
        exp, agent, env = (roles[k] for k in (peer.K_EXPERIMENT_CONNECTION,
                                                peer.K_AGENT_CONNECTION,
                                                peer.K_ENVIRONMENT_CONNECTION))

        def a(code, *args):
            return self._call(agent, code, peer.AGENT_REQUESTS, peer.AGENT_REPLIES, *args)

        def e(code, *args):
            return self._call(env, code, peer.ENV_REQUESTS, peer.ENV_REPLIES, *args)

        state = {"total": 0.0, "steps": 0, "episodes": 0, "action": peer.EMPTY_ADT}

        def start():
            state["total"], state["steps"] = 0.0, 1
            (obs,) = e(peer.K_ENV_START)
            (state["action"],) = a(peer.K_AGENT_START, obs)
            return obs, state["action"]

        def step():
            terminal, reward, obs = e(peer.K_ENV_STEP, state["action"])
            state["total"] += reward
            if terminal == 1:
                state["episodes"] += 1
                a(peer.K_AGENT_END, reward)
            else:
                state["steps"] += 1
                (state["action"],) = a(peer.K_AGENT_STEP, reward, obs)
            return terminal, reward, obs, state["action"]

        def episode(limit):
            start()
            terminal = 0
            while terminal != 1 and (limit == 0 or state["steps"] < limit):
                terminal = step()[0]
            return (terminal,)

        def env_step(action):
            result = e(peer.K_ENV_STEP, action)
            state["total"] += result[1]
            state["episodes" if result[0] == 1 else "steps"] += 1
            return result

        def init():
            (spec,) = e(peer.K_ENV_INIT)
            a(peer.K_AGENT_INIT, spec)
            state.update(total=0.0, steps=0, episodes=0)
            return (spec,)

        def cleanup():
            e(peer.K_ENV_CLEANUP)
            a(peer.K_AGENT_CLEANUP)
            return ()

        def env_start():
            state["total"], state["steps"] = 0.0, 1
            return e(peer.K_ENV_START)

        commands = {
            peer.K_RL_INIT: init, peer.K_RL_START: start, peer.K_RL_STEP: step,
            peer.K_RL_CLEANUP: cleanup,
            peer.K_RL_RETURN: lambda: (state["total"],),
            peer.K_RL_NUM_STEPS: lambda: (state["steps"],),
            peer.K_RL_NUM_EPISODES: lambda: (state["episodes"],),
            peer.K_RL_EPISODE: episode,
            peer.K_RL_AGENT_MESSAGE: lambda text: a(peer.K_AGENT_MESSAGE, text),
            peer.K_RL_ENV_MESSAGE: lambda text: e(peer.K_ENV_MESSAGE, text),
            peer.K_RL_ENV_START: env_start, peer.K_RL_ENV_STEP: env_step,
            peer.K_RL_AGENT_START: lambda obs: a(peer.K_AGENT_START, obs),
            peer.K_RL_AGENT_STEP: lambda r, obs: a(peer.K_AGENT_STEP, r, obs),
            peer.K_RL_AGENT_END: lambda r: a(peer.K_AGENT_END, r),
            peer.K_RL_TERM: lambda: (),
        }
        while True:
            try:
                code, payload = exp.recv_frame()
            except peer.ConnectionLost:
                break
            args = peer.decode_payload(peer.EXPERIMENT_REQUESTS[code], payload)
            exp.send_frame(code, peer.encode_payload(peer.EXPERIMENT_REPLIES[code],
                                                     commands[code](*args)))
            if code == peer.K_RL_TERM:
                break
        for conn in (agent, env):
            conn.send_frame(peer.K_RL_TERM)
            if conn.recv_frame() != (peer.K_RL_TERM, b""):
                raise AssertionError("kRLTerm not answered with 35,0")
        for conn in roles.values():
            conn.close()


class EndToEndTest(unittest.TestCase):
    def run_session(self, env_args, agent_args, exp_args) -> list[str]:
        glue = MiniGlue()
        glue.start()
        procs = [start_peer(glue.port, "environment", *env_args),
                 start_peer(glue.port, "agent", *agent_args),
                 start_peer(glue.port, "experiment", *exp_args)]
        try:
            results = [finish(proc) for proc in procs]
        finally:
            for proc in procs:
                if proc.poll() is None:
                    proc.kill()
                    proc.communicate()
        glue.join(PROCESS_TIMEOUT_S)
        if glue.error:
            raise glue.error
        for role, (code, _, err) in zip(("environment", "agent", "experiment"), results):
            self.assertEqual(code, 0, f"{role} failed: {err}")
        return results[2][1].splitlines()

    def test_python_tabular_q_agent_learns_the_chain(self):
        lines = self.run_session(["--length", "6"],
                                 ["--kind", "tabular-q", "--seed", "4", "--alpha", "0.5",
                                  "--epsilon", "0.05"],
                                 ["--episodes", "40", "--term"])
        self.assertEqual(len(lines), 40)
        steps = []
        for k, line in enumerate(lines, 1):
            fields = dict(item.split("=") for item in line.split())
            self.assertEqual((int(fields["episode"]), fields["terminal"]), (k, "1"))
            # k env steps to the terminal: num_steps = k, return = -(k-1) (PROTOCOL.md §6)
            steps.append(int(fields["steps"]))
            self.assertEqual(float(fields["return"]), -(steps[-1] - 1))
            self.assertGreaterEqual(steps[-1], 5)
        self.assertEqual(min(steps[-10:]), 5)
        self.assertLess(sum(steps[-10:]), sum(steps[:10]))

    def test_script_all_exercises_every_experiment_command(self):
        lines = self.run_session(["--length", "4", "--obs-doubles", "1", "--obs-chars", "1"],
                                 ["--seed", "1"], ["--script", "all", "--max-steps", "200",
                                                   "--term"])
        spec = peer.ChainEnvironment(4, 0, 1, 1).task_spec()
        self.assertEqual(lines[0], f"RL_init -> {spec!r}")
        self.assertIn("RL_env_message('what is your name?') -> 'chain length 4'", lines)
        self.assertIn("RL_agent_message('h\u00e9llo \u2713') -> "
                      "'rlglue_peer.py random agent: h\u00e9llo \u2713'", lines)
        self.assertIn("RL_episode(1) -> 0 num_steps=1 return=0.0 num_episodes=2", lines)
        self.assertIn("RL_env_start -> obs ints=[0] doubles=[0.0] chars='a'", lines)
        self.assertIn("RL_agent_end -> (empty)", lines)
        steps = [line for line in lines if line.startswith("RL_step ->")]
        self.assertTrue(steps[-1].startswith("RL_step -> terminal=1 reward=0.0 obs ints=[3]"))
        self.assertIn(f"RL_num_steps -> {len(steps)}", lines)
        self.assertEqual(lines[-2:], [f"RL_init -> {spec!r}", "RL_cleanup -> (empty)"])


# ----------------------------------------------------------------------------------------------
# Replay of the reference traces

LAYOUTS_BY_ROLE = {  # (role, direction) -> layouts by code
    ("agent", "core->client"): peer.AGENT_REQUESTS, ("agent", "client->core"): peer.AGENT_REPLIES,
    ("environment", "core->client"): peer.ENV_REQUESTS,
    ("environment", "client->core"): peer.ENV_REPLIES,
    ("experiment", "client->core"): peer.EXPERIMENT_REQUESTS,
    ("experiment", "core->client"): peer.EXPERIMENT_REPLIES,
}
HANDSHAKE_CODES = {peer.K_EXPERIMENT_CONNECTION, peer.K_AGENT_CONNECTION,
                   peer.K_ENVIRONMENT_CONNECTION}


def shared_data_required() -> bool:
    """RLBRIDGE_REQUIRE_SHARED=1 (tools/setup/test sets it in CI): missing ../shared fails."""
    return os.environ.get("RLBRIDGE_REQUIRE_SHARED", "") not in ("", "0")


class TraceReplayTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if TRACES_DIR.is_dir():
            return
        why = f"reference traces not found at {TRACES_DIR} (set RLBRIDGE_SHARED_DIR)"
        if shared_data_required():
            raise AssertionError(why + "; RLBRIDGE_REQUIRE_SHARED=1 (CI) makes missing shared data a failure")
        raise unittest.SkipTest(why + "; replay skipped (RLBRIDGE_REQUIRE_SHARED=1 makes this a failure)")

    def test_every_recorded_payload_decodes_and_reencodes_to_the_same_bytes(self):
        transcripts = sorted(p for p in TRACES_DIR.glob("*.conn*-*.txt")
                             if not p.name.startswith("err-"))
        self.assertGreater(len(transcripts), 30)
        checked = 0
        for path in transcripts:
            with self.subTest(transcript=path.name):
                for line in path.read_text(encoding="utf-8").splitlines():
                    if line.startswith("#"):
                        continue
                    fields = line.split("\t")
                    direction, role, code = fields[2], fields[3], int(fields[4])
                    length, payload = int(fields[6]), bytes.fromhex(fields[7])
                    self.assertEqual(len(payload), length, line)
                    if code in HANDSHAKE_CODES and direction == "client->core":
                        self.assertEqual(payload, b"", line)
                        continue
                    layout = LAYOUTS_BY_ROLE[(role, direction)][code]
                    values = peer.decode_payload(layout, payload, f"{path.name}: {line[:40]}")
                    self.assertEqual(peer.encode_payload(layout, values), payload, line)
                    checked += 1
        self.assertGreater(checked, 1000)


if __name__ == "__main__":
    unittest.main()
