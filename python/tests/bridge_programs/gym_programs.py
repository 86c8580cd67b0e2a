"""Gymnasium environments for the bridge's tests, registered on import (gymnasium.make's
`module:EnvId` form imports this module first, as for any third-party id)."""

import gymnasium
from gymnasium.envs.classic_control import CartPoleEnv


class RaisingCartPole(CartPoleEnv):
    """CartPole whose third step raises, as a buggy environment would."""

    def reset(self, **kwargs):
        self.steps = 0
        return super().reset(**kwargs)

    def step(self, action):
        self.steps += 1
        if self.steps == 3:
            raise FloatingPointError("the environment's own bug")
        return super().step(action)


gymnasium.register("RaisingCartPole-v0", entry_point=RaisingCartPole)
