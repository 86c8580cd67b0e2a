"""rlglue.course and rlglue.serve: course-style RL-Glue (Alberta's env_*/agent_*, rlglue-andnp's
start/step/end) on the network, both ways. Standard library only, apart from the tests that drive
rlglue-andnp's own RlGlue class (build/venv); the through-core ones need RLBRIDGE_BINARY."""

import unittest

import bridge_support
import support
from course_programs import Corridor, TabularQAgent

from rlglue.course import (CourseAgent, CourseEnvironment, RemoteAgent, RemoteEnvironment,
                           from_abstract, to_abstract)
from rlglue.network.Network import ConnectionLost
from rlglue.types import Action, Observation


class ValuesTest(unittest.TestCase):
    def test_one_int_one_double_and_sequences_map_to_the_arrays_and_back(self):
        for value, ints, doubles in ((3, [3], []), (0.5, [], [0.5]), ([1, 2], [1, 2], []),
                                     ([0.5, 1], [], [0.5, 1.0]), (([1], [2.5]), [1], [2.5])):
            abstract = to_abstract(value, Observation)
            self.assertEqual((abstract.intArray, abstract.doubleArray), (ints, doubles), value)
            self.assertEqual(from_abstract(abstract), value if value != [0.5, 1] else [0.5, 1.0])

    def test_a_value_rl_glue_cannot_carry_is_a_type_error_naming_it(self):
        with self.assertRaisesRegex(TypeError, "'north'.*is not a number"):
            to_abstract(["north"], Action, "MyAgent's action")


class CourseEnvironmentTest(unittest.TestCase):
    def test_an_andnp_environment_answers_like_an_rl_glue_one(self):
        served = CourseEnvironment(Corridor())
        self.assertIn("OBSERVATIONS INTS (0 4)", served.env_init())
        self.assertEqual(served.env_start().intArray, [0])
        result = served.env_step(to_abstract(1, Action))
        self.assertEqual((result.r, result.o.intArray, result.terminal), (-1.0, [1], False))

    def test_an_action_outside_the_task_spec_is_a_value_error(self):
        served = CourseEnvironment(Corridor())
        served.env_start()
        with self.assertRaisesRegex(ValueError, r"ints\[0\] = 2 is outside .*\[0, 1\]"):
            served.env_step(to_abstract(2, Action))

    def test_an_environment_without_a_task_spec_is_refused_saying_how_to_give_one(self):
        class NoSpec:
            def env_start(self): return 0
            def env_step(self, action): return 0.0, 0, True
        with self.assertRaisesRegex(ValueError, "--task-spec"):
            CourseEnvironment(NoSpec())

    def test_an_object_of_neither_spelling_is_a_type_error(self):
        with self.assertRaisesRegex(TypeError, "agent_start.*start"):
            CourseAgent(object())


class RemoteTest(unittest.TestCase):
    """Reverse adapters: RL-Glue programs inside course-style loops."""

    def test_a_course_q_agent_learns_a_served_rlbridge_grid_through_remote_environment(self):
        env = RemoteEnvironment("127.0.0.1", 0, accept_timeout=30)
        self.addCleanup(env.close)
        proc = bridge_support.rlbridge("serve-env", "grid", "--port", env.port, "--seed", "1")
        self.addCleanup(bridge_support.stop, proc)
        agent = TabularQAgent()
        env.env_init({})
        agent.agent_init({"task_spec": env.task_spec, "epsilon": 0.05, "seed": 1})
        returns = []
        for _ in range(60):  # the Alberta course's RLGlue.rl_episode, spelled out
            total, terminal, steps = 0.0, False, 0
            action = agent.agent_start(env.env_start())
            while not terminal and steps < 500:
                reward, state, terminal = env.env_step(action)
                total, steps = total + reward, steps + 1
                if terminal:
                    agent.agent_end(reward)
                else:
                    action = agent.agent_step(reward, state)
            returns.append(total)
        self.assertGreater(sum(returns[-10:]) / 10, sum(returns[:10]) / 10)
        env.env_cleanup()

    def test_rlglue_andnp_runs_episodes_of_a_native_agent_and_environment(self):
        RlGlue = bridge_support.load_rlglue_andnp()
        env = RemoteEnvironment("127.0.0.1", 0, accept_timeout=30)
        agent = RemoteAgent("127.0.0.1", 0, accept_timeout=30)
        self.addCleanup(env.close)
        self.addCleanup(agent.close)
        procs = [bridge_support.rlbridge("serve-env", "grid", "--port", env.port),
                 bridge_support.rlbridge("serve-agent", "q-learning", "--port", agent.port)]
        for proc in procs:
            self.addCleanup(bridge_support.stop, proc)
        env.env_init()
        agent.agent_init({"task_spec": env.task_spec})
        glue = RlGlue(agent, env)
        ended = [glue.runEpisode(max_steps=300) for _ in range(5)]
        self.assertEqual(glue.num_episodes, 5)
        self.assertTrue(any(ended), "no episode reached the goal in 300 steps")

    def test_a_dead_environment_program_is_connection_lost(self):
        env = RemoteEnvironment("127.0.0.1", 0, accept_timeout=30)
        self.addCleanup(env.close)
        proc = bridge_support.rlbridge("serve-env", "grid", "--port", env.port)
        env.env_init()
        env.env_start()
        proc.kill()
        bridge_support.stop(proc)
        with self.assertRaises(ConnectionLost):
            env.env_step(0)


class ServeThroughCoreTest(unittest.TestCase):
    """`python -m rlglue.serve` in a real RL-Glue experiment through `rlbridge core`."""

    def run_session(self, env_args, agent_args, episodes):
        core = support.CoreProcess()
        self.addCleanup(core.stop)
        procs = [bridge_support.python_module(*env_args, "--port", str(core.port))
                 if env_args[0] == "rlglue.serve" else
                 bridge_support.rlbridge(*env_args, "--port", core.port),
                 bridge_support.python_module(*agent_args, "--port", str(core.port))
                 if agent_args[0] == "rlglue.serve" else
                 bridge_support.rlbridge(*agent_args, "--port", core.port)]
        for proc in procs:
            self.addCleanup(bridge_support.stop, proc)
        status, err, returns = bridge_support.experiment(core.port, episodes, 300)
        self.assertEqual(status, 0, err + "".join(bridge_support.stop(p) for p in procs))
        return returns

    def test_a_served_course_agent_learns_a_served_rlbridge_environment(self):
        returns = self.run_session(("serve-env", "grid", "--seed", "2"),
                                   ("rlglue.serve", "agent", "course_programs:TabularQAgent",
                                    "epsilon=0.05", "seed=3"), 80)
        self.assertEqual(len(returns), 80)
        self.assertGreater(sum(returns[-10:]) / 10, sum(returns[:10]) / 10)

    def test_a_served_andnp_environment_is_played_by_a_native_agent(self):
        returns = self.run_session(("rlglue.serve", "env", "course_programs:Corridor", "length=6"),
                                   ("serve-agent", "q-learning", "--seed", "1"), 40)
        self.assertEqual(len(returns), 40)
        self.assertEqual(max(returns), -5.0)  # the shortest walk along 6 cells: 5 steps right

    def test_a_raising_course_environment_ends_the_session_with_an_exit_message(self):
        core = support.CoreProcess()
        self.addCleanup(core.stop)
        env = bridge_support.python_module("rlglue.serve", "env",
                                           "course_programs:RaisingCorridor", "--port",
                                           str(core.port))
        agent = bridge_support.rlbridge("serve-agent", "random", "--port", core.port)
        self.addCleanup(bridge_support.stop, agent)
        status, _, _ = bridge_support.experiment(core.port, 3)
        self.assertNotEqual(status, 0)
        code, _, err = support.finish(env)
        self.assertNotEqual(code, 0)
        self.assertIn("ZeroDivisionError: the student's bug", err)


if __name__ == "__main__":
    unittest.main()
