"""rlglue.gymnasium: Gymnasium spaces as task specs and back, Gymnasium environments served over
RL-Glue, RLGlueEnv over RL-Glue environment programs. Needs gymnasium (build/venv); the
through-core tests need RLBRIDGE_BINARY."""

import math
import re
import unittest
from unittest import mock

import bridge_support
import support

bridge_support.require_module("gymnasium")

import gymnasium  # noqa: E402
import numpy as np  # noqa: E402
from gymnasium import spaces  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402

from rlglue.gymnasium import RLGlueEnv  # noqa: E402
from rlglue.gymnasium.served import EnvironmentRaised, GymnasiumEnvironment  # noqa: E402
from rlglue.gymnasium.spaces import UnsupportedSpace, codec_for, spaces_from_task_spec  # noqa: E402
from rlglue.network import Network, wire  # noqa: E402
from rlglue.network.Network import ConnectionLost  # noqa: E402
from rlglue.types import Action  # noqa: E402


def action(ints=(), doubles=()):
    result = Action()
    result.intArray, result.doubleArray = list(ints), list(doubles)
    return result


class SpacesTest(unittest.TestCase):
    def test_cart_pole_task_spec_has_its_bounds_and_two_int_actions(self):
        spec = GymnasiumEnvironment(gymnasium.make("CartPole-v1")).env_init()
        observations, actions, _, _ = spaces_from_task_spec(spec)
        self.assertIn("ACTIONS INTS (0 1)", spec)
        self.assertIn("(NEGINF POSINF)", spec)
        self.assertEqual(actions, spaces.Discrete(2))
        self.assertEqual(observations.shape, (4,))
        self.assertAlmostEqual(observations.high[0], 4.8, places=5)
        self.assertEqual(observations.high[1], math.inf)

    def test_multi_discrete_and_int_box_round_trip_through_a_task_spec(self):
        for space in (spaces.MultiDiscrete([3, 4], start=[1, -2]), spaces.Discrete(5, start=-1),
                      spaces.MultiBinary(3)):
            codec = codec_for(space, "action")
            spec = (f"VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS "
                    f"{codec.section()} ACTIONS {codec.section()} REWARDS (0 1) EXTRA")
            back, _, _, _ = spaces_from_task_spec(spec)
            sample = space.sample()
            self.assertTrue(back.contains(np.asarray(sample) if back.shape else sample), space)

    def test_tuple_of_boxes_is_flattened_exactly_and_unflattened_back(self):
        space = spaces.Tuple((spaces.Box(0, 1, (2,)), spaces.Box(-3, 3, (1,))))
        codec = codec_for(space, "observation")
        value = (np.array([0.25, 0.5], dtype=np.float32), np.array([-2.0], dtype=np.float32))
        abstract = codec.to_rlglue(value, Action)
        self.assertEqual(abstract.doubleArray, [0.25, 0.5, -2.0])
        back = codec.from_rlglue(abstract)
        np.testing.assert_array_equal(back[1], value[1])

    def test_spaces_rl_glue_cannot_carry_are_refused_naming_the_space(self):
        for space in (spaces.Dict({"cell": spaces.Discrete(3)}), spaces.Text(4),
                      spaces.Graph(spaces.Box(0, 1, (1,)), None)):
            with self.assertRaisesRegex(UnsupportedSpace, type(space).__name__):
                codec_for(space, "observation")

    def test_a_task_spec_that_is_not_3_0_or_has_char_actions_is_refused(self):
        with self.assertRaisesRegex(UnsupportedSpace, "not an RL-Glue 3.0"):
            spaces_from_task_spec("VERSION RL-Glue-2.0 PROBLEMTYPE episodic")
        with self.assertRaisesRegex(UnsupportedSpace, "CHARCOUNT 2"):
            spaces_from_task_spec("VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 "
                                  "OBSERVATIONS INTS (0 1) ACTIONS INTS (0 1) CHARCOUNT 2 "
                                  "REWARDS (0 1) EXTRA")


class ServedEnvironmentTest(unittest.TestCase):
    def test_an_action_outside_the_space_is_a_value_error_naming_it(self):
        served = GymnasiumEnvironment(gymnasium.make("CartPole-v1"))
        served.env_start()
        with self.assertRaisesRegex(ValueError, r"Discrete\(2\).*outside"):
            served.env_step(action([7]))
        with self.assertRaisesRegex(ValueError, "exactly one int"):
            served.env_step(action(doubles=[0.5]))

    def test_a_truncated_episode_ends_as_terminal(self):
        served = GymnasiumEnvironment(gymnasium.make("CartPole-v1", max_episode_steps=3))
        served.env_start()
        flags = [served.env_step(action([i % 2])).terminal for i in range(3)]
        self.assertEqual(flags, [False, False, True])
        self.assertEqual(served.truncations, 1)

    def test_an_environment_that_raises_names_itself_and_the_call(self):
        import gym_programs  # noqa: F401  (registers RaisingCartPole-v0)
        served = GymnasiumEnvironment(gymnasium.make("RaisingCartPole-v0"))
        served.env_start()
        served.env_step(action([0]))
        served.env_step(action([1]))
        with self.assertRaisesRegex(EnvironmentRaised, "RaisingCartPole-v0: step.*FloatingPoint"):
            served.env_step(action([0]))

    def test_the_seed_command_makes_the_next_reset_repeat(self):
        served = GymnasiumEnvironment(gymnasium.make("CartPole-v1"))
        self.assertEqual(served.env_message("rlbridge/1 hello"), "rlbridge/1 ok seed")
        firsts = []
        for _ in range(2):
            self.assertEqual(served.env_message("rlbridge/1 seed 42"), "rlbridge/1 ok")
            firsts.append(served.env_start().doubleArray)
        self.assertEqual(firsts[0], firsts[1])
        self.assertEqual(served.env_message("not for us"), "")


class RLGlueEnvTest(unittest.TestCase):
    def program(self, env, *args):
        proc = bridge_support.rlbridge(*args, "--port", env.port) if args[0].startswith(
            "serve") else bridge_support.python_module(*args, "--port", str(env.port))
        self.addCleanup(bridge_support.stop, proc)
        return proc

    def test_over_a_served_half_cheetah_passes_check_env(self):
        env = RLGlueEnv("127.0.0.1", 0, connect=False)
        proc = self.program(env, "serve-env", "half-cheetah")
        env.connect()
        self.assertEqual(env.action_space.shape, (6,))
        check_env(env, skip_render_check=True)
        first, _ = env.reset(seed=5)
        again, _ = env.reset(seed=5)
        np.testing.assert_array_equal(first, again)
        env.close()
        self.assertEqual(support.finish(proc)[0], 0)

    def test_over_gymnasium_cart_pole_served_over_rl_glue_passes_check_env(self):
        env = RLGlueEnv("127.0.0.1", 0, connect=False)
        proc = self.program(env, "rlglue.gymnasium", "serve", "CartPole-v1")
        env.connect()
        check_env(env, skip_render_check=True)
        observation, _ = env.reset(seed=1)
        direct, _ = gymnasium.make("CartPole-v1").reset(seed=1)
        np.testing.assert_allclose(observation, direct)
        steps, terminated = 0, False
        while not terminated and steps < 600:
            _, reward, terminated, truncated, _ = env.step(0)
            self.assertFalse(truncated)
            steps += 1
        self.assertTrue(terminated)  # pushing left always topples the pole well before 600
        env.close()
        self.assertEqual(support.finish(proc)[0], 0)

    def test_an_action_outside_the_space_is_refused_before_sending(self):
        env = RLGlueEnv("127.0.0.1", 0, connect=False)
        self.program(env, "serve-env", "grid")
        env.connect()
        env.reset()
        with self.assertRaisesRegex(ValueError, "outside the action space"):
            env.step(99)
        env.close()

    def test_an_environment_that_raises_ends_the_episode_with_connection_lost(self):
        env = RLGlueEnv("127.0.0.1", 0, connect=False)
        proc = self.program(env, "rlglue.gymnasium", "serve", "gym_programs:RaisingCartPole-v0")
        env.connect()
        env.reset(seed=1)
        env.step(0)
        env.step(1)
        with self.assertRaisesRegex(ConnectionLost, "closed the connection"):
            env.step(0)
        status, _, err = support.finish(proc)
        self.assertEqual(status, 1)
        self.assertIn("step() raised FloatingPointError", err)
        env.close()

    def connected(self, program):
        env = RLGlueEnv("127.0.0.1", 0, connect=False)
        self.program(env, "serve-env", program)
        env.connect()
        self.addCleanup(env.close)
        env.reset(seed=1)
        return env

    def sent_bytes(self, env, action):
        """The payload the step would send for `action`, checked and encoded the fast way, or
        None when the fast way leaves it to the space's own check."""
        fast = env._fast_action(action)
        if fast is None:
            return None
        writer = wire.Writer()
        writer.put_abstract_type(fast)
        return bytes(writer.data)

    def codec_bytes(self, env, action):
        writer = wire.Writer()
        writer.put_abstract_type(env._actions.to_rlglue(action, Action))
        return bytes(writer.data)

    def test_discrete_and_box_actions_are_sent_as_the_codec_encodes_them(self):
        grid = self.connected("grid")
        for value in (0, 3, np.int64(2), np.int32(1), np.uint8(3)):
            with self.subTest(value=repr(value)):
                self.assertEqual(self.sent_bytes(grid, value), self.codec_bytes(grid, value))
        cheetah = self.connected("half-cheetah")
        for value in ([0.1] * 6, (-1.0, 1.0, -0.0, 0.0, 0.5, 1e-300),
                      np.linspace(-1, 1, 6, dtype=np.float32), cheetah.action_space.sample()):
            with self.subTest(value=value):
                self.assertEqual(self.sent_bytes(cheetah, value), self.codec_bytes(cheetah, value))

    def test_actions_the_fast_check_does_not_vouch_for_get_the_spaces_own_verdict(self):
        grid = self.connected("grid")
        self.assertIsNone(self.sent_bytes(grid, True))  # bool: Discrete.contains decides
        grid.step(True)
        cheetah = self.connected("half-cheetah")
        for bad in (4, -1, np.int64(4), np.uint64(1), 1.0, "1"):
            with self.subTest(bad=repr(bad)), self.assertRaisesRegex(
                    ValueError, rf"action {re.escape(repr(bad))} is outside the action space "
                                rf"Discrete\(4\) of the RL-Glue environment at 127.0.0.1"):
                grid.step(bad)
        for bad in ([2.0] * 6, [0.0] * 5, [[0.0] * 6], [0.0] * 5 + [math.nan]):
            with self.subTest(bad=bad), self.assertRaisesRegex(
                    ValueError, r"is outside the action space Box\(-1.0, 1.0, \(6,\), float64\)"):
                cheetah.step(bad)
        grid.step(np.int64(1))  # the refusals sent nothing: the programs are still in step
        cheetah.step([0.0] * 6)

    def test_a_step_formats_no_message_and_does_no_trace_work_when_tracing_is_off(self):
        env = self.connected("cart-pole-swing-up")
        calls = []
        with mock.patch.object(Network, "codeName", lambda code: calls.append(code) or ""), \
                mock.patch.object(Network.Network, "_log", lambda *args: calls.append(args)):
            for _ in range(50):
                if env.step(env.action_space.sample())[2]:
                    env.reset()
        self.assertEqual(calls, [])

    def test_no_program_within_the_accept_timeout_is_connection_lost_naming_the_port(self):
        env = RLGlueEnv("127.0.0.1", 0, accept_timeout=0.2, connect=False)
        with self.assertRaisesRegex(ConnectionLost, f"port {env.port} within 0.2 s"):
            env.reset()
        env.close()

    def test_a_stalled_program_is_connection_lost_after_the_io_timeout(self):
        import socket
        env = RLGlueEnv("127.0.0.1", 0, io_timeout=0.3, connect=False)
        stalled = socket.create_connection(("127.0.0.1", env.port))
        stalled.sendall(b"\x00\x00\x00\x03\x00\x00\x00\x00")  # an environment's handshake, then silence
        with self.assertRaisesRegex(ConnectionLost, "sent nothing within the I/O timeout"):
            env.connect()
        stalled.close()
        env.close()


class ServeCommandTest(unittest.TestCase):
    def test_an_unsupported_space_is_refused_at_start_with_an_exit_message(self):
        proc = bridge_support.python_module("rlglue.gymnasium", "serve", "Blackjack-v1",
                                            "--port", "1", "--connect-timeout", "0")
        status, _, err = support.finish(proc)
        self.assertEqual(status, 1)
        self.assertIn("Tuple", err)
        self.assertIn("cannot be carried by RL-Glue", err)

    def test_an_unknown_environment_id_is_an_exit_message(self):
        status, _, err = support.finish(bridge_support.python_module(
            "rlglue.gymnasium", "serve", "NoSuchEnv-v9", "--port", "1"))
        self.assertNotEqual(status, 0)
        self.assertIn("cannot make 'NoSuchEnv-v9'", err)


class CartPoleThroughCoreTest(unittest.TestCase):
    """The issue's mixed experiment: a Python Gymnasium environment, a C++ agent, a C++
    experiment, each its own process through `rlbridge core`."""

    def test_cart_pole_served_over_rl_glue_is_learned_by_the_native_actor_critic(self):
        core = support.CoreProcess()
        self.addCleanup(core.stop)
        env = bridge_support.python_module("rlglue.gymnasium", "serve", "CartPole-v1", "--port",
                                           str(core.port), "--seed", "1", "--stats-steps", "2000")
        agent = bridge_support.rlbridge("serve-agent", "actor-critic", "--problem-type",
                                        "double-int", "--port", core.port, "--seed", "1",
                                        "--a_step_size", "0.01", "--v_step_size", "0.01",
                                        "--discount", "0.99", "--r_scalator", "0.1")
        for proc in (env, agent):
            self.addCleanup(bridge_support.stop, proc)
        status, err, returns = bridge_support.experiment(core.port, 200, long_bound=True)
        self.assertEqual(status, 0, err + bridge_support.stop(env) + bridge_support.stop(agent))
        self.assertEqual(len(returns), 200)
        first, last = sum(returns[:30]) / 30, sum(returns[-30:]) / 30
        self.assertGreater(last, 2 * first, f"first 30 episodes {first:.1f}, last 30 {last:.1f}")


if __name__ == "__main__":
    unittest.main()
