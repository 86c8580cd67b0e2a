"""The native VectorEnv's infos and render() as SyncVectorEnv gives them for the same environments,
and the C++ step timer the speed race reads (rlbridge._native.Environment.time_steps)."""

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import SyncVectorEnv

import rlbridge
from conftest import ENVIRONMENTS, SLOW, make
from rlbridge import _native


def native_and_sync(name, num_envs, max_episode_steps, **kwargs):
    native = gymnasium.make_vec(rlbridge.gymnasium_id(name), num_envs=num_envs,
                                vectorization_mode="vector_entry_point", max_episode_steps=max_episode_steps, **kwargs)
    sync = SyncVectorEnv([lambda: make(name, max_episode_steps=max_episode_steps, **kwargs) for _ in range(num_envs)])
    return native, sync


def assert_infos_equal(got, want, where):
    assert sorted(got) == sorted(want), f"{where}: info keys differ"
    for key in want:
        assert got[key].dtype == want[key].dtype, f"{where}: {key} dtype"
        np.testing.assert_array_equal(got[key], want[key], err_msg=f"{where}: {key}")


@pytest.mark.parametrize("name", ENVIRONMENTS)
def test_infos_equal_sync_vector_env_step_for_step(name):
    # Octopus's time_to_reach has no value until the target is reached: its key is left out, as
    # SyncVectorEnv leaves out a key no sub-environment's info has.
    steps = 20 if name in SLOW else 200
    native, sync = native_and_sync(name, num_envs=3, max_episode_steps=15)
    got, want = native.reset(seed=7)[1], sync.reset(seed=7)[1]
    assert_infos_equal(got, want, f"{name} reset")
    native.action_space.seed(7)
    for step in range(steps):
        actions = native.action_space.sample()
        assert_infos_equal(native.step(actions)[4], sync.step(actions)[4], f"{name} step {step}")


def test_an_environment_that_reports_nothing_gives_empty_infos():
    envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=2, vectorization_mode="vector_entry_point")
    assert envs.reset(seed=0)[1] == {}
    assert envs.step(np.array([0, 1]))[4] == {}


def test_infos_are_a_fresh_dict_over_arrays_the_next_step_overwrites():
    envs = gymnasium.make_vec("rlbridge/CartPole-v1", num_envs=2, vectorization_mode="vector_entry_point")
    envs.reset(seed=0)
    first = envs.step(np.array([0, 1]))[4]
    first["mine"] = 1
    second = envs.step(np.array([0, 1]))[4]
    assert "mine" not in second
    assert first["x"] is second["x"]  # copy=False: the native buffer itself, as for the observations


def test_copy_true_gives_fresh_info_arrays():
    envs = gymnasium.make_vec("rlbridge/CartPole-v1", num_envs=2, vectorization_mode="vector_entry_point", copy=True)
    envs.reset(seed=0)
    first = envs.step(np.array([0, 1]))[4]
    kept = first["x"].copy()
    envs.step(np.array([1, 0]))
    np.testing.assert_array_equal(first["x"], kept)


def test_render_returns_the_sub_environments_frames_as_sync_vector_env_does():
    native, sync = native_and_sync("CartPole-v1", num_envs=3, max_episode_steps=None, render_mode="rgb_array",
                                   render_width=64, render_height=48)
    assert native.render_mode == sync.render_mode == "rgb_array"
    assert "rgb_array" in native.metadata["render_modes"]
    native.reset(seed=3), sync.reset(seed=3)
    for actions in (np.array([0, 1, 1]), np.array([1, 1, 0])):
        native.step(actions), sync.step(actions)
    frames, expected = native.render(), sync.render()
    assert isinstance(frames, tuple) and len(frames) == 3
    for frame, want in zip(frames, expected):
        assert frame.shape == (48, 64, 3) and frame.dtype == np.uint8
        np.testing.assert_array_equal(frame, want)


def test_render_without_a_render_mode_warns_and_returns_none():
    envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=2, vectorization_mode="vector_entry_point")
    envs.reset(seed=0)
    with pytest.warns(UserWarning, match="without a render_mode"):
        assert envs.render() is None


def test_a_render_mode_other_than_rgb_array_is_refused_clearly():
    with pytest.raises(ValueError, match="render_mode 'human' is not one of"):
        gymnasium.make_vec("rlbridge/grid-v0", num_envs=2, vectorization_mode="vector_entry_point", render_mode="human")


class TestTimeSteps:
    def environment(self, name="CartPole-v1"):
        environment = _native.Environment(name)
        environment.seed(0)
        return environment

    def test_it_returns_seconds_per_step_across_episode_ends(self):
        # 2000 steps of CartPole cross several terminations and the 50-step limit; a float comes back.
        seconds = self.environment().time_steps(np.array([[0], [1], [1]], dtype=np.int64), 2000, 50)
        assert isinstance(seconds, float) and seconds > 0

    def test_a_bad_action_is_the_steps_value_error(self):
        with pytest.raises(ValueError, match="action element 0 = 2 is outside"):
            self.environment().time_steps(np.array([[0], [2]], dtype=np.int64), 10, 0)

    def test_a_wrong_dtype_or_size_is_refused(self):
        with pytest.raises(TypeError, match="int64"):
            self.environment().time_steps(np.array([[0.0]]), 10, 0)
        with pytest.raises(ValueError, match="actions has 0 elements; expected rows of 1"):
            self.environment().time_steps(np.zeros((0, 1), dtype=np.int64), 10, 0)
        with pytest.raises(ValueError, match="steps 0 is below 1"):
            self.environment().time_steps(np.array([[0]], dtype=np.int64), 0, 0)
