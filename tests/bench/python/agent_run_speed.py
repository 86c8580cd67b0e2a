"""µs per step on Gymnasium's CartPole-v1: rlbridge.run (the native loop calling the Python env),
a Python loop calling rlbridge.Agent, and Gymnasium alone (action_space.sample()), for the random
agent and the neural actor-critic. Run: build/venv/bin/python tests/bench/python/agent_run_speed.py
(with RLBRIDGE_NATIVE_DIR=build/python/rlbridge PYTHONPATH=python for a build tree)."""

import tempfile
import time

import gymnasium
import numpy as np

import rlbridge

STEPS = 20000
STATS = [(0.0, 0.1), (0.0, 0.5), (0.0, 0.1), (0.0, 0.5)]


def through_run(agent, **parameters):
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        result = rlbridge.run(env="CartPole-v1", agent=agent, total_steps=STEPS, seed=0, out=out, **parameters)
        return (time.perf_counter() - start) / result.runs[0].total_steps * 1e6


def python_loop(agent_name, **parameters):
    env = gymnasium.make("CartPole-v1")
    agent = rlbridge.Agent(agent_name, env.observation_space, env.action_space, seed=0, **parameters)
    observation, _ = env.reset(seed=0)
    agent.episode_started(observation)
    start = time.perf_counter()
    for _ in range(STEPS):
        action = agent.get_action_when_learning(observation)
        next_observation, reward, terminated, truncated, _ = env.step(action)
        agent.learn(observation, action, reward, next_observation, terminated)
        observation = next_observation
        if terminated or truncated:
            agent.episode_ended()
            observation, _ = env.reset()
            agent.episode_started(observation)
    return (time.perf_counter() - start) / STEPS * 1e6


def gymnasium_alone():
    env = gymnasium.make("CartPole-v1")
    env.reset(seed=0)
    env.action_space.seed(0)
    start = time.perf_counter()
    for _ in range(STEPS):
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            env.reset()
    return (time.perf_counter() - start) / STEPS * 1e6


if __name__ == "__main__":
    print(f"gymnasium alone (sample)          {gymnasium_alone():6.1f} us/step")
    print(f"rlbridge.run, random              {through_run('random'):6.1f} us/step")
    print(f"Python loop + Agent, random       {python_loop('random'):6.1f} us/step")
    print(f"rlbridge.run, actor-critic        {through_run('actor-critic', observation_stats=STATS):6.1f} us/step")
    print(f"Python loop + Agent, actor-critic {python_loop('actor-critic', observation_stats=STATS):6.1f} us/step")
