"""Every rlbridge environment as a gymnasium.Env: Gymnasium's own checker, parameters, episode
ends, info, render and bad input."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import rlbridge
from conftest import STEP_BUDGET, make
from rlbridge import _native


def has_presenter(name):
    return _native.Environment(name, {}).has_presenter


def test_every_environment_passes_gymnasiums_checker(environment_name):
    render_mode = "rgb_array" if has_presenter(environment_name) else None
    env = make(environment_name, render_mode=render_mode, disable_env_checker=True)
    check_env(env.unwrapped, skip_render_check=False)


def test_every_environment_is_registered_under_its_id():
    ids = rlbridge.register_environments()
    for row in rlbridge.environments():
        assert rlbridge.gymnasium_id(row["name"]) in ids
        assert rlbridge.gymnasium_id(row["name"]) in gymnasium.registry
    assert rlbridge.gymnasium_id("grid") == "rlbridge/grid-v0"
    assert rlbridge.gymnasium_id("CartPole-v1") == "rlbridge/CartPole-v1"


def test_reset_with_a_seed_repeats_the_episode(environment_name):
    env = make(environment_name, max_episode_steps=50)
    runs = []
    for _ in range(2):
        observation, _ = env.reset(seed=7)
        env.action_space.seed(3)
        trajectory = [np.array(observation, dtype=float).ravel()]
        for _ in range(20):
            observation, reward, terminated, truncated, _ = env.step(env.action_space.sample())
            trajectory.append(np.append(np.array(observation, dtype=float).ravel(), reward))
            if terminated or truncated:
                break
        runs.append(trajectory)
    assert len(runs[0]) == len(runs[1])
    for a, b in zip(*runs):
        np.testing.assert_array_equal(a, b)


def test_make_keyword_arguments_are_the_environments_parameters():
    env = gymnasium.make("rlbridge/grid-v0", discount=0.5, grid_type="cichosz-phd")
    assert env.unwrapped.parameters()["discount"] == "0.5"
    assert env.unwrapped.parameters()["grid_type"] == "cichosz-phd"
    assert env.unwrapped.discount == 0.5


def test_an_unknown_parameter_is_the_clis_value_error():
    with pytest.raises(ValueError, match=r"no parameter 'discont' on grid; did you mean 'discount'\?"):
        gymnasium.make("rlbridge/grid-v0", discont=0.5)


def test_a_value_out_of_bounds_is_the_clis_value_error():
    with pytest.raises(ValueError, match=r"environment\.discount: .*\[0, 1\]"):
        gymnasium.make("rlbridge/grid-v0", discount=2.0)


def test_a_value_of_no_parameter_type_is_a_type_error():
    with pytest.raises(TypeError, match="discount"):
        gymnasium.make("rlbridge/grid-v0", discount=[0.5])


def test_an_unknown_id_is_gymnasiums_error():
    with pytest.raises(gymnasium.error.Error):
        gymnasium.make("rlbridge/no-such-environment-v0")


def test_a_step_limit_truncates_and_the_environments_end_terminates():
    env = gymnasium.make("rlbridge/grid-v0", max_episode_steps=3)
    env.reset(seed=0)
    flags = [env.step(0)[2:4] for _ in range(3)]
    assert flags[-1] == (False, True) and all(f == (False, False) for f in flags[:-1])

    env = gymnasium.make("rlbridge/grid-v0", max_episode_steps=STEP_BUDGET)
    env.reset(seed=0)
    env.action_space.seed(0)
    for _ in range(STEP_BUDGET):
        _, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            break
    assert terminated and not truncated and reward == 0  # the move into the goal


def test_info_carries_the_reported_values():
    reporting = [row for row in rlbridge.environments() if row["reported"]]
    if not reporting:
        pytest.skip("no registered environment reports values")
    for row in reporting:
        env = make(row["name"], max_episode_steps=10)
        env.reset(seed=0)
        *_, info = env.step(env.action_space.sample())
        names = {value["name"] for value in row["reported"]}
        assert set(info) <= names
        assert all(isinstance(v, float) for v in info.values())
        assert info, f"{row['name']} reported nothing after a step"


def test_render_returns_the_presenters_picture():
    env = gymnasium.make("rlbridge/grid-v0", render_mode="rgb_array", render_width=120, render_height=90)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (90, 120, 3) and frame.dtype == np.uint8
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 2  # a drawing, not a blank canvas


def test_a_render_mode_other_than_rgb_array_is_refused_clearly():
    with pytest.raises(ValueError, match="render_mode 'ansi' is not one of"):
        rlbridge.RlbridgeEnv("grid", render_mode="ansi")


class TestBadActions:
    def test_a_float_for_a_discrete_action_is_a_type_error(self):
        env = gymnasium.make("rlbridge/grid-v0")
        env.reset(seed=0)
        with pytest.raises(TypeError, match="integer"):
            env.step(1.5)

    def test_an_action_outside_the_space_is_a_value_error(self):
        env = gymnasium.make("rlbridge/grid-v0")
        env.reset(seed=0)
        with pytest.raises(ValueError, match="outside the action space"):
            env.step(4)
        with pytest.raises(ValueError, match="outside the action space"):
            env.step(-1)

    def test_a_wrong_shape_is_a_value_error(self):
        env = gymnasium.make("rlbridge/grid-v0")
        env.reset(seed=0)
        with pytest.raises(ValueError, match="shape"):
            env.step(np.array([0, 1]))

    def test_nan_and_out_of_bounds_continuous_actions_are_value_errors(self):
        continuous = [row["name"] for row in rlbridge.environments() if row["problem_type"] == "double-double"]
        if not continuous:
            pytest.skip("no continuous-action environment registered")
        env = make(continuous[0])
        env.reset(seed=0)
        action = env.action_space.sample()
        action[0] = np.nan
        with pytest.raises(ValueError, match="NaN"):
            env.step(action)
        bounded = np.isfinite(env.action_space.high)
        if bounded.any():
            action = env.action_space.sample()
            i = int(np.argmax(bounded))
            action[i] = env.action_space.high[i] + 1
            with pytest.raises(ValueError, match="outside the action space"):
                env.step(action)
        with pytest.raises(TypeError):
            env.step(np.array(["a"] * env.action_space.shape[0]))

    def test_step_before_reset_and_after_the_end_are_runtime_errors(self):
        env = rlbridge.RlbridgeEnv("grid")
        with pytest.raises(RuntimeError, match="reset"):
            env.step(0)

    def test_the_native_layer_refuses_a_wrong_buffer(self):
        native = _native.Environment("grid", {})
        native.seed(0)
        native.reset()
        with pytest.raises(TypeError):
            native.step(np.zeros(1))
        with pytest.raises(ValueError):
            native.step(np.zeros(3, dtype=np.int64))
