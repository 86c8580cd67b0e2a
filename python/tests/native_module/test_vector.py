"""The native VectorEnv against Gymnasium's SyncVectorEnv of the same environments."""

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv

import rlbridge
from conftest import ENVIRONMENTS, SLOW, make


def native_and_sync(name, num_envs, max_episode_steps, **parameters):
    env_id = rlbridge.gymnasium_id(name)
    native = gymnasium.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point",
                                max_episode_steps=max_episode_steps, **parameters)
    sync = SyncVectorEnv([lambda: make(name, max_episode_steps=max_episode_steps, **parameters)
                          for _ in range(num_envs)])
    return native, sync


@pytest.mark.parametrize("name", ENVIRONMENTS)
@pytest.mark.parametrize("seed", [0, 12345])
def test_trajectories_equal_sync_vector_env_step_for_step(name, seed):
    steps = 30 if name in SLOW else 300
    native, sync = native_and_sync(name, num_envs=3, max_episode_steps=25)
    assert native.metadata["autoreset_mode"] == sync.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert native.single_observation_space == sync.single_observation_space
    assert native.single_action_space == sync.single_action_space
    observations, _ = native.reset(seed=seed)
    expected, _ = sync.reset(seed=seed)
    np.testing.assert_array_equal(observations, expected)
    native.action_space.seed(seed)
    episode_ends = 0
    for step in range(steps):
        actions = native.action_space.sample()
        got = native.step(actions)
        want = sync.step(actions)
        for what, a, b in zip(("observations", "rewards", "terminated", "truncated"), got[:4], want[:4]):
            np.testing.assert_array_equal(a, b, err_msg=f"{name}: {what} differ at step {step}")
        episode_ends += int(np.sum(got[2] | got[3]))
    assert episode_ends > 0  # the comparison went through autoresets


def test_autoreset_is_next_step_with_reward_zero_and_a_fresh_episode():
    envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=2, vectorization_mode="vector_entry_point",
                              max_episode_steps=2)
    envs.reset(seed=4)
    envs.step(np.array([0, 0]))
    _, _, terminated, truncated, _ = envs.step(np.array([0, 0]))
    assert truncated.all() and not terminated.any()
    observations, rewards, terminated, truncated, _ = envs.step(np.array([0, 0]))
    assert (rewards == 0).all() and not terminated.any() and not truncated.any()
    fresh = gymnasium.make("rlbridge/grid-v0")
    first, _ = fresh.reset(seed=4)
    fresh.step(0), fresh.step(0)
    assert observations[0] == fresh.reset()[0]  # the same stream goes on into the next episode


def test_each_sub_environment_has_its_own_seed():
    envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=4, vectorization_mode="vector_entry_point")
    a, _ = envs.reset(seed=[5, 6, 7, 8])
    a = a.copy()
    b, _ = envs.reset(seed=[5, 6, 7, 8])
    np.testing.assert_array_equal(a, b)
    singles = [gymnasium.make("rlbridge/grid-v0").reset(seed=s)[0] for s in (5, 6, 7, 8)]
    np.testing.assert_array_equal(a, singles)


def test_outputs_are_preallocated_arrays_reused_every_step():
    envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=3, vectorization_mode="vector_entry_point")
    first, _ = envs.reset(seed=0)
    out = envs.step(np.zeros(3, dtype=np.int64))
    again = envs.step(np.zeros(3, dtype=np.int64))
    for a, b in zip(out[:4], again[:4]):
        assert a is b
    assert first is out[0]
    copying = gymnasium.make_vec("rlbridge/grid-v0", num_envs=3, vectorization_mode="vector_entry_point", copy=True)
    copying.reset(seed=0)
    assert copying.step(np.zeros(3, dtype=np.int64))[0] is not copying.step(np.zeros(3, dtype=np.int64))[0]


class TestBadVectorInput:
    def envs(self):
        envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=2, vectorization_mode="vector_entry_point")
        envs.reset(seed=0)
        return envs

    def test_a_wrong_shape_is_a_value_error(self):
        with pytest.raises(ValueError, match="shape"):
            self.envs().step(np.array([0, 0, 0]))

    def test_a_wrong_dtype_is_a_type_error(self):
        with pytest.raises(TypeError, match="integer"):
            self.envs().step(np.array([0.5, 1.0]))

    def test_an_action_outside_the_space_steps_nothing(self):
        envs = self.envs()
        before = envs.step(np.array([0, 0]))[0].copy()
        with pytest.raises(ValueError, match="outside the action space"):
            envs.step(np.array([1, 9]))
        np.testing.assert_array_equal(envs._observations, before)

    def test_a_bad_num_envs_or_seed_list_is_an_error(self):
        with pytest.raises(ValueError, match="num_envs"):
            gymnasium.make_vec("rlbridge/grid-v0", num_envs=0, vectorization_mode="vector_entry_point")
        with pytest.raises(ValueError, match="seeds"):
            self.envs().reset(seed=[1, 2, 3])

    def test_step_before_reset_is_a_runtime_error(self):
        envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=2, vectorization_mode="vector_entry_point")
        with pytest.raises(RuntimeError, match="reset"):
            envs.step(np.array([0, 0]))


def test_threads_step_the_same_trajectories():
    runs = []
    for threads in (1, 3):
        envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=7, vectorization_mode="vector_entry_point",
                                  max_episode_steps=20, num_threads=threads, copy=True)
        assert envs.unwrapped._native.threads == threads
        envs.reset(seed=9)
        envs.action_space.seed(9)
        runs.append([envs.step(envs.action_space.sample())[:4] for _ in range(100)])
    for one, three in zip(*runs):
        for a, b in zip(one, three):
            np.testing.assert_array_equal(a, b)
