"""Course-style classes for the bridge's tests, as students write them."""

import random


class TabularQAgent:
    """An Alberta-course agent: epsilon-greedy Q-learning over int states and int actions."""

    def agent_init(self, agent_info={}):
        spec = agent_info["task_spec"]
        actions = spec.split("ACTIONS INTS (")[1].split(")")[0].split()
        self.actions = list(range(int(actions[-2]), int(actions[-1]) + 1))
        self.epsilon = agent_info.get("epsilon", 0.1)
        self.alpha = agent_info.get("alpha", 0.5)
        self.rng = random.Random(agent_info.get("seed", 1))
        self.q = {}

    def _choose(self, state):
        if self.rng.random() < self.epsilon:
            return self.rng.choice(self.actions)
        values = [self.q.get((state, a), 0.0) for a in self.actions]
        return self.actions[values.index(max(values))]

    def agent_start(self, state):
        self.state, self.action = state, self._choose(state)
        return self.action

    def agent_step(self, reward, state):
        best = max(self.q.get((state, a), 0.0) for a in self.actions)
        self._update(reward + best)
        return self.agent_start(state)

    def agent_end(self, reward):
        self._update(reward)

    def _update(self, target):
        key = (self.state, self.action)
        self.q[key] = self.q.get(key, 0.0) + self.alpha * (target - self.q.get(key, 0.0))

    def agent_message(self, message):
        return "TabularQAgent"


class Corridor:
    """An rlglue-andnp environment (start/step/end): walk right along 5 cells; -1 a step."""
    task_spec = ("VERSION RL-Glue-3.0 PROBLEMTYPE episodic DISCOUNTFACTOR 1 OBSERVATIONS INTS "
                 "(0 4) ACTIONS INTS (0 1) REWARDS (-1 0) EXTRA corridor")

    def __init__(self, length=5):
        self.length = length

    def start(self):
        self.cell = 0
        return self.cell

    def step(self, action):
        self.cell = max(0, min(self.length - 1, self.cell + (1 if action == 1 else -1)))
        done = self.cell == self.length - 1
        return self.cell, -1.0, done, False, {}


class RaisingCorridor(Corridor):
    def step(self, action):
        raise ZeroDivisionError("the student's bug")
