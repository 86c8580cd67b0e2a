"""rlbridge.Agent in a Python loop, the spaces -> description table, and bad input raising."""

import gymnasium
import numpy as np
import pytest
from gymnasium import spaces

import rlbridge
from rlbridge.spaces import FlatSpace, description_from
from rlglue.gymnasium.spaces import codec_for

INF = np.inf
# CartPole-v1's velocities have no bounds; the neural agents normalise by these instead.
CART_POLE_STATS = [(0.0, 0.1), (0.0, 0.5), (0.0, 0.1), (0.0, 0.5)]

# space, element type, bounds (None: unknown)
TABLE = [
    (spaces.Discrete(3), "int", [(0, 2)]),
    (spaces.Discrete(4, start=-2), "int", [(-2, 1)]),
    (spaces.MultiDiscrete([2, 5], start=[1, 0]), "int", [(1, 2), (0, 4)]),
    (spaces.MultiBinary(2), "int", [(0, 1), (0, 1)]),
    (spaces.Box(-1.0, 2.0, (2,), np.float32), "double", [(-1.0, 2.0), (-1.0, 2.0)]),
    (spaces.Box(np.array([-INF, 0.0]), np.array([1.0, INF]), dtype=np.float64), "double", [(None, 1.0), (0.0, None)]),
    (spaces.Box(0.0, 1.0, (2, 2), np.float64), "double", [(0.0, 1.0)] * 4),  # rank 2: flattened, C order
    (spaces.Box(-3, 3, (2,), np.int64), "int", [(-3, 3), (-3, 3)]),
    (spaces.Box(np.iinfo(np.int64).min, np.iinfo(np.int64).max, (1,), np.int64), "int", [(-2**31, 2**31 - 1)]),
    (spaces.Dict({"a": spaces.Box(0.0, 1.0, (1,)), "b": spaces.Box(-1.0, 0.0, (2,))}), "double",
     [(0.0, 1.0), (-1.0, 0.0), (-1.0, 0.0)]),
]
UNSUPPORTED = [
    spaces.Text(5),
    spaces.Dict({"position": spaces.Discrete(3)}),
    spaces.Tuple((spaces.Discrete(2), spaces.Box(0.0, 1.0, (1,)))),
    spaces.Graph(node_space=spaces.Box(0.0, 1.0, (1,)), edge_space=None),
]


@pytest.mark.parametrize("space,element,bounds", TABLE, ids=lambda v: str(v)[:40])
def test_space_maps_to_its_dimensions(space, element, bounds):
    flat = FlatSpace(space, "observation")
    assert (flat.element, flat.bounds) == (element, bounds)
    codec_for(space, "observation")  # the RL-Glue bridge's rules accept the same spaces


@pytest.mark.parametrize("space", UNSUPPORTED, ids=lambda v: type(v).__name__)
def test_unsupported_space_raises_value_error_naming_it(space):
    with pytest.raises(ValueError, match=type(space).__name__):
        FlatSpace(space, "observation")
    with pytest.raises(ValueError):
        codec_for(space, "observation")


def test_problem_type_follows_the_spaces():
    box, discrete = spaces.Box(-1.0, 1.0, (2,)), spaces.Discrete(2)
    assert description_from(discrete, discrete)[0]["problem_type"] == "int-int"
    assert description_from(box, discrete)[0]["problem_type"] == "double-int"
    assert description_from(box, box)[0]["problem_type"] == "double-double"
    with pytest.raises(ValueError, match="no rlbridge problem type"):
        description_from(discrete, box)


def test_actor_critic_is_the_registration_of_the_problem_type():
    discrete, box = spaces.Discrete(3), spaces.Box(-1.0, 1.0, (2,))
    assert rlbridge.Agent("actor-critic", discrete, discrete, seed=0).problem_type == "int-int"
    neural = rlbridge.Agent("actor-critic", box, discrete, seed=0)
    assert "actor_network_size" in neural.parameters
    gaussian = rlbridge.Agent("actor-critic", box, box, seed=0)
    assert gaussian.get_action_when_learning(np.zeros(2)).shape == (2,)


def play(agent, env, episodes, seed):
    """The paper's loop by hand; returns each episode's return."""
    returns = []
    for episode in range(episodes):
        observation, _ = env.reset(seed=seed if episode == 0 else None)
        agent.episode_started(observation)
        total, done = 0.0, False
        while not done:
            action = agent.get_action_when_learning(observation)
            assert env.action_space.contains(action)
            next_observation, reward, terminated, truncated, _ = env.step(action)
            agent.learn(observation, action, reward, next_observation, terminated)
            observation, total, done = next_observation, total + reward, terminated or truncated
        agent.episode_ended()
        returns.append(total)
    return returns


def test_agent_in_a_python_loop_on_a_gymnasium_environment():
    env = gymnasium.make("CartPole-v1")
    agent = rlbridge.Agent("actor-critic", env.observation_space, env.action_space, seed=3, discount=0.99,
                           observation_stats=CART_POLE_STATS)
    returns = play(agent, env, 5, seed=3)
    assert len(returns) == 5 and all(r >= 1 for r in returns)
    action = agent.get_action_when_not_learning(env.reset(seed=1)[0])
    assert isinstance(action, int) and action in (0, 1)
    assert agent.parameters["discount"] == "0.99"
    agent.experiment_ended()


def test_same_seed_same_episodes():
    env = gymnasium.make("FrozenLake-v1", is_slippery=True)
    runs = [play(rlbridge.Agent("q-learning", env.observation_space, env.action_space, seed=7), env, 20, seed=7)
            for _ in range(2)]
    assert runs[0] == runs[1]


@pytest.fixture
def cart_pole_agent():
    env = gymnasium.make("CartPole-v1")
    return rlbridge.Agent("actor-critic", env.observation_space, env.action_space, seed=0,
                          observation_stats=CART_POLE_STATS)


@pytest.mark.parametrize("observation,error,match", [
    (np.zeros(3), ValueError, r"shape \(3,\)"),
    (np.zeros((2, 2)), ValueError, "shape"),
    (np.array(["a", "b", "c", "d"]), TypeError, "must be a number"),
    (np.array([0.0, np.nan, 0.0, 0.0]), ValueError, "element 1 is NaN"),
    (None, TypeError, "must be a number"),
])
def test_bad_observation_raises(cart_pole_agent, observation, error, match):
    with pytest.raises(error, match=match):
        cart_pole_agent.get_action_when_learning(observation)


def test_bad_action_or_reward_in_learn_raises(cart_pole_agent):
    zero = np.zeros(4)
    with pytest.raises(ValueError, match="outside"):
        cart_pole_agent.learn(zero, 2, 1.0, zero, False)
    with pytest.raises(TypeError, match="integer"):
        cart_pole_agent.learn(zero, 0.5, 1.0, zero, False)
    with pytest.raises(ValueError, match="NaN"):
        cart_pole_agent.learn(zero, 1, float("nan"), zero, False)
    with pytest.raises(TypeError, match="reward"):
        cart_pole_agent.learn(zero, 1, "1", zero, False)
    box = spaces.Box(-1.0, 1.0, (2,))
    gaussian = rlbridge.Agent("actor-critic", box, box, seed=0)
    with pytest.raises(ValueError, match="NaN"):
        gaussian.learn(np.zeros(2), np.array([0.0, np.nan]), 0.0, np.zeros(2), False)
    with pytest.raises(ValueError, match="outside"):
        gaussian.learn(np.zeros(2), np.array([0.0, 3.0]), 0.0, np.zeros(2), False)


def test_int_observation_outside_its_space_raises():
    env = gymnasium.make("FrozenLake-v1")
    agent = rlbridge.Agent("q-learning", env.observation_space, env.action_space, seed=0)
    with pytest.raises(ValueError, match="outside"):
        agent.get_action_when_learning(16)


def test_an_unbounded_box_without_stats_raises_naming_the_dimension():
    env = gymnasium.make("CartPole-v1")
    with pytest.raises(ValueError, match="dimension 1"):
        rlbridge.Agent("actor-critic", env.observation_space, env.action_space)
    with pytest.raises(ValueError, match="2 .average, standard deviation. pairs"):
        rlbridge.Agent("actor-critic", env.observation_space, env.action_space, observation_stats=[(0, 1)] * 2)


def test_unknown_agent_or_parameter_raises_with_the_cli_message():
    env = gymnasium.make("CartPole-v1")
    with pytest.raises(ValueError, match="no agent 'actor-critc'; did you mean 'actor-critic'"):
        rlbridge.Agent("actor-critc", env.observation_space, env.action_space)
    with pytest.raises(ValueError, match="a_step_sise"):
        rlbridge.Agent("actor-critic", env.observation_space, env.action_space, a_step_sise=0.1,
                       observation_stats=CART_POLE_STATS)
    with pytest.raises(ValueError, match="agent.discount"):
        rlbridge.Agent("actor-critic", env.observation_space, env.action_space, discount=2.0, env_discount=0.9,
                       observation_stats=CART_POLE_STATS)
    with pytest.raises(ValueError, match="int-int"):
        rlbridge.Agent("q-learning", env.observation_space, env.action_space)


def test_dict_observations_are_flattened_and_box_actions_come_back_in_shape():
    observation_space = spaces.Dict({"position": spaces.Box(-1.0, 1.0, (2,)), "speed": spaces.Box(-2.0, 2.0, (1,))})
    action_space = spaces.Box(-1.0, 1.0, (1, 2), np.float32)
    agent = rlbridge.Agent("actor-critic", observation_space, action_space, seed=0)
    observation = {"position": np.array([0.5, -0.5]), "speed": np.array([1.0])}
    agent.episode_started(observation)
    action = agent.get_action_when_learning(observation)
    assert action.shape == (1, 2) and action.dtype == np.float32
    agent.learn(observation, np.clip(action, -1, 1), 0.5, observation, True)
    with pytest.raises(ValueError, match="does not fit"):
        agent.get_action_when_learning({"position": np.zeros(2)})
