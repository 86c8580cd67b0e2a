"""Loaders, client loops and the experiment API against a scripted core on loopback: the
handshake, kRLTerm, a core that goes away, bytes that are not RL-Glue, RLGLUE_HOST/RLGLUE_PORT."""

import os
import socket
import struct
import subprocess
import sys
import threading
import time
import tracemalloc
import unittest

import support
from support import hx
from rlglue.agent import AgentLoader
from rlglue.agent.Agent import Agent
from rlglue.environment import EnvironmentLoader
from rlglue.network import Network
from rlglue.types import Action
import rlglue.RLGlue as RLGlue


class EchoAgent(Agent):
    def agent_start(self, observation):
        return Action.fromAbstractType(observation)

    def agent_message(self, message):
        return message.upper()


class Background(threading.Thread):
    """Runs a loader in a thread and keeps what it raised."""

    def __init__(self, target):
        super().__init__(daemon=True)
        self.target_function, self.error = target, None

    def run(self):
        try:
            self.target_function()
        except BaseException as err:  # noqa: BLE001  (inspected by the test)
            self.error = err


class ScriptedCoreTest(unittest.TestCase):
    def setUp(self):
        self.listener = support.Listener()
        self.addCleanup(self.listener.close)

    def serve_agent(self, agent, **options):
        thread = Background(lambda: AgentLoader.loadAgent(agent, "127.0.0.1", self.listener.port,
                                                          quiet=True, **options))
        thread.start()
        sock = self.listener.accept()
        self.addCleanup(sock.close)
        return thread, sock

    def test_agent_handshake_requests_and_kRLTerm_answer(self):
        thread, sock = self.serve_agent(EchoAgent())
        self.assertEqual(support.recv_frame(sock), hx("00000002 00000000"))
        sock.sendall(hx("00000005 00000010 00000001 00000000 00000000 00000007"))
        self.assertEqual(support.recv_frame(sock), hx("00000005 00000010 00000001 00000000 00000000 00000007"))
        sock.sendall(hx("0000000a 00000007 00000003 68c3a9"))  # "hé"
        self.assertEqual(support.recv_frame(sock), hx("0000000a 00000007 00000003 48c389"))
        sock.sendall(hx("00000023 00000000"))
        self.assertEqual(support.recv_frame(sock), hx("00000023 00000000"))
        thread.join(support.PROCESS_TIMEOUT_S)
        self.assertFalse(thread.is_alive())
        self.assertIsNone(thread.error)  # loadAgent returned normally after kRLTerm
        self.assertTrue(support.at_eof(sock))

    def test_session_name_travels_in_the_handshake(self):
        thread, sock = self.serve_agent(EchoAgent(), session="s1")
        self.assertEqual(support.recv_frame(sock), hx("00000002 0000000a") + b"session=s1")
        sock.sendall(hx("00000023 00000000"))
        thread.join(support.PROCESS_TIMEOUT_S)

    def test_core_going_away_raises_a_clear_connection_lost(self):
        thread, sock = self.serve_agent(EchoAgent())
        support.recv_frame(sock)
        started = time.process_time()
        sock.close()
        thread.join(support.PROCESS_TIMEOUT_S)
        self.assertFalse(thread.is_alive(), "the agent kept running after the core closed")
        self.assertIsInstance(thread.error, Network.ConnectionLost)
        self.assertIsInstance(thread.error, ConnectionError)
        message = str(thread.error)
        self.assertIn(f"the RL-Glue core at 127.0.0.1:{self.listener.port} closed the connection", message)
        self.assertIn("restart the core", message)
        self.assertLess(time.process_time() - started, 1.0)  # no busy loop (the reference span)

    def test_core_closing_mid_frame_says_how_far_it_got(self):
        thread, sock = self.serve_agent(EchoAgent())
        support.recv_frame(sock)
        sock.sendall(hx("00000005 00000010 00000001"))
        sock.close()
        thread.join(support.PROCESS_TIMEOUT_S)
        self.assertIn("after 4 of 16 bytes", str(thread.error))

    def test_unknown_code_is_a_protocol_error_naming_it(self):
        thread, sock = self.serve_agent(EchoAgent())
        support.recv_frame(sock)
        sock.sendall(hx("00000063 00000002 abcd"))
        thread.join(support.PROCESS_TIMEOUT_S)
        self.assertIsInstance(thread.error, Network.ProtocolError)
        self.assertIn("Unknown Message: 99", str(thread.error))
        self.assertTrue(support.at_eof(sock))  # the loader closed its socket

    def test_frame_over_the_limit_is_refused_without_waiting_for_it(self):
        thread, sock = self.serve_agent(EchoAgent())
        support.recv_frame(sock)
        sock.sendall(hx("00000005 04000001"))
        thread.join(support.PROCESS_TIMEOUT_S)
        self.assertIn("67108865", str(thread.error))

    def test_io_timeout_bounds_a_silent_core(self):
        thread, sock = self.serve_agent(EchoAgent(), ioTimeout=0.2)
        support.recv_frame(sock)
        thread.join(support.PROCESS_TIMEOUT_S)
        self.assertIn("sent nothing within the I/O timeout", str(thread.error))

    def test_environment_loader_answers_env_requests(self):
        sys.path.insert(0, str(support.PROGRAMS_DIR))
        from test_1_environment import test_1_environment
        env = test_1_environment()
        thread = Background(lambda: EnvironmentLoader.loadEnvironment(
            env, "127.0.0.1", self.listener.port, quiet=True))
        thread.start()
        sock = self.listener.accept()
        self.addCleanup(sock.close)
        self.assertEqual(support.recv_frame(sock), hx("00000003 00000000"))
        sock.sendall(hx("0000000b 00000000"))
        self.assertEqual(support.recv_frame(sock), hx("0000000b 00000014 00000010") + b"sample task spec")
        sock.sendall(hx("0000000d 0000000c 00000000 00000000 00000000"))  # step with an empty action
        self.assertEqual(support.recv_frame(sock), hx("0000000d 0000001c 00000000 3ff0000000000000 "
                                                      "00000001 00000000 00000000 00000000"))
        sock.sendall(hx("00000023 00000000"))
        thread.join(support.PROCESS_TIMEOUT_S)
        self.assertIsNone(thread.error)


class FramingTest(unittest.TestCase):
    """Network's receive buffer: a frame from whatever pieces the stream brings, what follows
    it kept for the next one, big frames read in chunks, hostile lengths bounded."""

    def setUp(self):
        mine, self.other = socket.socketpair()
        mine.settimeout(support.PROCESS_TIMEOUT_S)
        self.addCleanup(mine.close)
        self.addCleanup(self.other.close)
        self.network = Network.Network("core")
        self.network.sock = mine

    def send_later(self, *pieces):
        """Sends each piece from a thread (a big frame does not fit the socket's buffer)."""
        thread = threading.Thread(target=lambda: [self.other.sendall(p) for p in pieces])
        thread.start()
        self.addCleanup(thread.join)

    def test_two_frames_in_one_read_are_both_delivered_in_order(self):
        self.other.sendall(hx("0000000d 00000002 abcd  0000000e 00000000  00000013 00000001 ff"))
        self.assertEqual(self.network.recvFrame(), Network.kEnvStep)
        self.assertEqual(bytes(self.network.recvBuffer.data), hx("abcd"))
        self.assertEqual(self.network.recvFrame(), Network.kEnvCleanup)
        self.assertEqual(bytes(self.network.recvBuffer.data), b"")
        self.assertEqual(self.network.recvFrame(), Network.kEnvMessage)
        self.assertEqual(bytes(self.network.recvBuffer.data), hx("ff"))

    def test_a_frame_sent_a_byte_at_a_time_is_reassembled(self):
        frame = hx("0000000b 00000005 00000001 41")
        self.send_later(*(frame[i:i + 1] for i in range(len(frame))))
        self.assertEqual(self.network.recvFrame(), Network.kEnvInit)
        self.assertEqual(self.network.getString(), "A")

    def test_a_frame_bigger_than_the_buffer_arrives_whole_and_the_next_one_after_it(self):
        payload = bytes(range(256)) * 1024  # 256 KiB, four times the receive buffer
        self.send_later(struct.pack(">iI", 13, len(payload)) + payload + hx("00000023 00000000"))
        self.assertEqual(self.network.recvFrame(), Network.kEnvStep)
        self.assertEqual(bytes(self.network.recvBuffer.data), payload)
        self.assertEqual(self.network.recvFrame(), Network.kRLTerm)

    def test_frames_straddling_the_end_of_the_buffer_are_read_whole(self):
        small = hx("0000000d 00000004 01020304")
        count = Network.kRecvBufferSize // len(small) + 3  # the stream runs past the buffer's end
        self.send_later(small * count)
        for _ in range(count):
            self.assertEqual(self.network.recvFrame(), Network.kEnvStep)
            self.assertEqual(bytes(self.network.recvBuffer.data), hx("01020304"))

    def test_an_announced_length_allocates_only_the_bytes_that_arrive(self):
        self.other.sendall(struct.pack(">iI", 13, 64 << 20) + bytes(1000))  # 64 MiB is legal
        self.other.close()
        tracemalloc.start()
        try:
            with self.assertRaises(Network.ConnectionLost) as raised:
                self.network.recvFrame()
            peak = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
        self.assertLess(peak, 4 << 20)
        self.assertIn("closed the connection (EOF) after 1000 of 67108864 bytes while we waited "
                      "for the 67108864-byte payload of kEnvStep (13)", str(raised.exception))

    def test_what_a_wait_was_for_is_named_when_it_fails(self):
        self.other.close()
        with self.assertRaisesRegex(Network.ConnectionLost, "EOF\\) while we waited for its "
                                                            "answer to kEnvStep"):
            self.network.recvFrame(lambda: "its answer to kEnvStep")

    def test_a_silent_peer_is_connection_lost_after_the_timeout(self):
        self.network.sock.settimeout(0.2)
        with self.assertRaisesRegex(Network.ConnectionLost, "sent nothing within the I/O timeout "
                                                            "while we waited for the next request"):
            self.network.recvFrame()


class ExperimentTest(unittest.TestCase):
    def setUp(self):
        self.listener = support.Listener()
        self.addCleanup(self.listener.close)
        self.addCleanup(RLGlue.close)
        RLGlue.connect("127.0.0.1", self.listener.port, quiet=True)
        self.sock = self.listener.accept()
        self.addCleanup(self.sock.close)
        self.assertEqual(support.recv_frame(self.sock), hx("00000001 00000000"))

    def answer(self, reply):
        self.request = support.recv_frame(self.sock)
        self.sock.sendall(reply)

    def call(self, function, *args, reply):
        thread = Background(lambda: setattr(self, "result", function(*args)))
        thread.start()
        self.answer(reply)
        thread.join(support.PROCESS_TIMEOUT_S)
        if thread.error:
            raise thread.error
        return self.result

    def test_rl_step_decodes_terminal_reward_observation_action(self):
        roat = self.call(RLGlue.RL_step, reply=hx("00000016 00000028 00000001 bff0000000000000 "
                                                  "00000001 00000000 00000000 00000003 "
                                                  "00000000 00000000 00000000"))
        self.assertEqual(self.request, hx("00000016 00000000"))
        self.assertEqual((roat.terminal, roat.r, roat.o.intArray, roat.a.intArray), (1, -1.0, [3], []))
        self.assertIs(type(roat.terminal), int)

    def test_rl_episode_sends_an_unsigned_limit(self):
        self.assertEqual(self.call(RLGlue.RL_episode, 100, reply=hx("0000001b 00000004 00000000")), 0)
        self.assertEqual(self.request, hx("0000001b 00000004 00000064"))

    def test_none_message_is_sent_empty_and_reply_is_str(self):
        self.assertEqual(self.call(RLGlue.RL_agent_message, None, reply=hx("00000021 00000004 00000000")), "")
        self.assertEqual(self.request, hx("00000021 00000004 00000000"))

    def test_reply_with_another_code_is_not_synched(self):
        with self.assertRaisesRegex(Network.ProtocolError, "Not synched with server. glueState = 21 but should be 20"):
            self.call(RLGlue.RL_init, reply=hx("00000015 00000000"))

    def test_core_going_away_raises_connection_lost(self):
        thread = Background(RLGlue.RL_num_steps)
        thread.start()
        support.recv_frame(self.sock)
        self.sock.close()
        thread.join(support.PROCESS_TIMEOUT_S)
        self.assertIsInstance(thread.error, Network.ConnectionLost)
        self.assertIn("reply to kRLNumSteps (25)", str(thread.error))


class EnvironmentVariablesTest(unittest.TestCase):
    def run_agent(self, env):
        code = ("from rlglue.agent import AgentLoader\nfrom rlglue.agent.Agent import Agent\n"
                "AgentLoader.loadAgent(Agent(), connectTimeout=0.1, retryTimeout=0.05)\n")
        full = dict(os.environ, PYTHONPATH=str(support.PACKAGE_ROOT))
        for name in ("RLGLUE_HOST", "RLGLUE_PORT"):
            full.pop(name, None)
        full.update(env)
        return subprocess.run([sys.executable, "-c", code], env=full, capture_output=True,
                              text=True, timeout=support.PROCESS_TIMEOUT_S)

    def test_port_and_host_come_from_the_environment(self):
        listener = support.Listener()
        self.addCleanup(listener.close)
        result = [None]
        thread = threading.Thread(target=lambda: result.__setitem__(0, self.run_agent(
            {"RLGLUE_HOST": "127.0.0.1", "RLGLUE_PORT": str(listener.port)})))
        thread.start()
        sock = listener.accept()
        self.assertEqual(support.recv_frame(sock), hx("00000002 00000000"))
        sock.sendall(hx("00000023 00000000"))
        sock.close()
        thread.join(support.PROCESS_TIMEOUT_S)
        self.assertEqual(result[0].returncode, 0, result[0].stderr)
        self.assertEqual(result[0].stdout.splitlines(), [
            "RL-Glue Python Agent Codec Version: 2.02 (Build )",
            f"\tConnecting to 127.0.0.1 on port {listener.port}...", "\t Agent Codec Connected"])

    def test_default_port_is_4096_and_a_bad_port_is_named(self):
        self.assertIn("on port 4096", self.run_agent({}).stdout)
        result = self.run_agent({"RLGLUE_PORT": "abc"})
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("RLGLUE_PORT='abc' is not a port number", result.stderr)

    def test_no_core_gives_up_after_the_connect_timeout_naming_what_to_do(self):
        probe = support.Listener()
        port = probe.port
        probe.close()
        result = self.run_agent({"RLGLUE_PORT": str(port)})
        self.assertNotEqual(result.returncode, 0)
        self.assertIn(f"could not connect to the RL-Glue core at 127.0.0.1:{port}", result.stderr)
        self.assertIn("start `rlbridge core`", result.stderr)


if __name__ == "__main__":
    unittest.main()
