"""The experiment API (PROTOCOL.md §5): each RL_* call is one request to the core and one reply.

The connection is made on the first call (the reference made it only in RL_init and the two
message calls, and failed with AttributeError on any other call first), from RLGLUE_HOST /
RLGLUE_PORT, or from connect() called before. The experiment never sends kRLTerm unless asked
(RL_term); when the program ends the socket closes and the core shuts the session down.
"""

from rlglue import versions
from rlglue.network import Network
from rlglue.types import (Action, Observation, Observation_action,
                          Reward_observation_action_terminal, Reward_observation_terminal)

network = None


def connect(host=None, port=None, session=None, connectTimeout=None, ioTimeout=None,
            retryTimeout=Network.kRetryTimeout, trace=None, quiet=False):
    """Connects now, with options the reference did not have (see Network.connect); a later
    RL_* call then uses this connection."""
    global network
    if network is not None:
        return
    host, port = Network.hostAndPort(host, port)
    if not quiet:
        print(versions.banner("Experiment"))
        print(f"\tConnecting to {host} on port {port}...", flush=True)
    theNetwork = Network.Network("experiment")
    if trace is not None:
        theNetwork.trace = trace
    theNetwork.connect(host, port, retryTimeout, connectTimeout, ioTimeout)
    theNetwork.sendHandshake(Network.kExperimentConnection, session)
    network = theNetwork


def forceConnection():
    connect()


def close():
    """Closes the connection (the core then ends the session); the next call connects again."""
    global network
    if network is not None:
        network.close()
        network = None


def doCallWithNoParams(code):
    forceConnection()
    network.clearSendBuffer()
    network.sendFrame(code)


def _replyTo(code):
    return f"the core's reply to {Network.codeName(code)}"


# What each call waits for, formatted once here rather than at every call.
_REPLY_TO = {code: _replyTo(code) for code in Network.CODE_NAMES}


def doStandardRecv(code):
    got = network.recvFrame(_REPLY_TO.get(code) or (lambda: _replyTo(code)))
    if got != code:
        raise Network.ProtocolError(
            f"Not synched with server. glueState = {got} but should be {code}: "
            f"{network.peer} answered {Network.codeName(code)} with {Network.codeName(got)}")


def _call(code, fill=None):
    forceConnection()
    network.clearSendBuffer()
    if fill is not None:
        fill(network)
    network.sendFrame(code)
    doStandardRecv(code)
    return network


def _finish(value):
    network.expectEnd()
    return value


def RL_init():
    return _finish(_call(Network.kRLInit).getString())


def RL_start():
    net = _call(Network.kRLStart)
    observation = net.getObservation()
    return _finish(Observation_action(observation, net.getAction()))


def RL_step():
    net = _call(Network.kRLStep)
    result = Reward_observation_action_terminal()
    result.terminal = net.getInt()
    result.r = net.getDouble()
    result.o = net.getObservation()
    result.a = net.getAction()
    return _finish(result)


def RL_cleanup():
    _finish(_call(Network.kRLCleanup))


def RL_agent_message(message):
    return _finish(_call(Network.kRLAgentMessage, lambda n: n.putString(message)).getString())


def RL_env_message(message):
    return _finish(_call(Network.kRLEnvMessage, lambda n: n.putString(message)).getString())


def RL_return():
    return _finish(_call(Network.kRLReturn).getDouble())


def RL_num_steps():
    return _finish(_call(Network.kRLNumSteps).getInt())


def RL_num_episodes():
    return _finish(_call(Network.kRLNumEpisodes).getInt())


def RL_episode(num_steps):
    """Runs one episode of at most num_steps steps in the core (0 = no limit); returns 1 if it
    ended on a terminal, 0 if it was cut off."""
    return _finish(_call(Network.kRLEpisode, lambda n: n.putUnsignedInt(num_steps)).getInt())


# The core's experimental API (codes 36-40; the Java codec's RL_env_start etc.), not in the
# reference Python codec: the experiment drives agent and environment separately.

def RL_env_start():
    return _finish(_call(Network.kRLEnvStart).getObservation())


def RL_env_step(action):
    net = _call(Network.kRLEnvStep, lambda n: n.putAction(action))
    terminal = net.getInt()
    reward = net.getDouble()
    return _finish(Reward_observation_terminal(reward, net.getObservation(), terminal))


def RL_agent_start(observation):
    return _finish(_call(Network.kRLAgentStart, lambda n: n.putObservation(observation))
                   .getAction())


def RL_agent_step(reward, observation):
    def fill(net):
        net.putDouble(reward)
        net.putObservation(observation)
    return _finish(_call(Network.kRLAgentStep, fill).getAction())


def RL_agent_end(reward):
    _finish(_call(Network.kRLAgentEnd, lambda n: n.putDouble(reward)))


def RL_term():
    """Sends kRLTerm: the core answers, ends the session and closes every connection."""
    _finish(_call(Network.kRLTerm))


__all__ = ["Action", "Observation", "RL_init", "RL_start", "RL_step", "RL_cleanup",
           "RL_agent_message", "RL_env_message", "RL_return", "RL_num_steps", "RL_num_episodes",
           "RL_episode", "RL_env_start", "RL_env_step", "RL_agent_start", "RL_agent_step",
           "RL_agent_end", "RL_term", "connect", "close", "forceConnection", "doStandardRecv",
           "doCallWithNoParams"]
