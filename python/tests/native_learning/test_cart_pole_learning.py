"""The neural actor-critic learns Gymnasium's own CartPole-v1 through rlbridge.run: over several
seeds, the mean return of the last episodes lies above the random agent's, 95 % intervals apart."""

import math

import gymnasium
import numpy as np

import rlbridge

SEEDS = 4
EPISODES = 200
LAST = 50  # the episodes whose mean return is a seed's figure
# Two-sided 95 % Student-t quantiles t(0.975, df) (core/runs/student_t.cc computes the same).
T_975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365}
# The main job's parameters (actor-critic over the wire); step sizes of 0.03 and more collapse to
# ~9 steps an episode within 300 episodes (a sweep of 3 seeds, h-agent's report). The velocities
# have no bounds: their deviations are estimated from 1000 random steps, as --stats-steps does.
PARAMETERS = {"discount": 0.99, "a_step_size": 0.01, "v_step_size": 0.01, "r_scalator": 0.1,
              "observation_stats": 1000}


def interval(values):
    values = np.asarray(values, dtype=float)
    half = T_975[len(values) - 1] * values.std(ddof=1) / math.sqrt(len(values))
    return values.mean() - half, values.mean() + half


def last_means(agent, **parameters):
    result = rlbridge.run(env="CartPole-v1", agent=agent, episodes=EPISODES, seed=100, runs=SEEDS,
                          report="file=episodes.csv", out=None, **parameters)
    return [run.returns[-LAST:].mean() for run in result.runs]


def test_neural_actor_critic_beats_random_on_gymnasium_cart_pole(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    learned = last_means("actor-critic", **PARAMETERS)
    random = last_means("random", observation_stats=None)
    learned_low, _ = interval(learned)
    _, random_high = interval(random)
    print(f"actor-critic last-{LAST} means {np.round(learned, 1)}, random {np.round(random, 1)}")
    assert learned_low > random_high, (learned, random)
    assert gymnasium.make("CartPole-v1").spec.max_episode_steps == 500  # the env is Gymnasium's own
