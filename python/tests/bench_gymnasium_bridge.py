"""The bridge's speed (README "Gymnasium and RL-Glue"), printed, never asserted:

1. one RLGlueEnv.step over `rlbridge serve-env cart-pole-swing-up` beside a bare loopback
   ping-pong of frames of the same sizes (kEnvStep with one int, a reply with the observation's
   doubles) against a minimal Python echo process, and the plain EnvironmentPeer.env_step (the
   codec without Gymnasium's conversions); then the same kEnvStep bytes written and read raw on
   the RLGlueEnv's own connection (no codec at all), the floor any client of that serve-env can
   reach: the ping-pong's echo does no physics and no decoding, serve-env does both;
2. steps/s of a whole RL-Glue experiment through `rlbridge core` (`serve-agent random`,
   `rlbridge experiment --total-steps N`) with Gymnasium's CartPole-v1 served by
   `python -m rlglue.gymnasium serve` beside `rlbridge serve-env cart-pole-swing-up`, the nearest
   native task, so the Python side's cost per step is the difference.

    RLBRIDGE_BINARY=build/tools/rlbridge build/venv/bin/python python/tests/bench_gymnasium_bridge.py [STEPS]
"""

import os
import socket
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from rlglue.gymnasium import RLGlueEnv  # noqa: E402
from rlglue.types import Action  # noqa: E402

RLBRIDGE = os.environ.get("RLBRIDGE_BINARY", "build/tools/rlbridge")
PYTHON_ROOT = str(Path(__file__).resolve().parents[1])
BENCH_ENV = "cart-pole-swing-up"


def frames(observation_doubles):
    request = struct.pack(">iI", 13, 12 + 4) + bytes(12 + 4)  # kEnvStep, one int action
    size = 12 + 12 + 8 * observation_doubles                    # terminal, reward, observation
    return request, struct.pack(">iI", 13, size) + bytes(size)


ECHO = """
import socket, sys
s = socket.create_connection(("127.0.0.1", int(sys.argv[1])))
s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
reply, need = bytes.fromhex(sys.argv[2]), int(sys.argv[3])
while True:
    got = 0
    while got < need:
        chunk = s.recv(need - got)
        if not chunk:
            sys.exit(0)
        got += len(chunk)
    s.sendall(reply)
"""


def ping_pong(steps, observation_doubles):
    """µs per round trip: send a kEnvStep-sized frame, read a reply-sized one."""
    REQUEST, REPLY = frames(observation_doubles)
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(1)
    echo = subprocess.Popen([sys.executable, "-c", ECHO, str(server.getsockname()[1]),
                             REPLY.hex(), str(len(REQUEST))])
    sock, _ = server.accept()
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    buf = bytearray(len(REPLY))
    view = memoryview(buf)

    def one():
        sock.sendall(REQUEST)
        got = 0
        while got < len(REPLY):
            got += sock.recv_into(view[got:])

    for _ in range(200):
        one()
    start = time.perf_counter()
    for _ in range(steps):
        one()
    elapsed = time.perf_counter() - start
    sock.close()
    echo.wait(timeout=10)
    server.close()
    return elapsed / steps * 1e6


def rlglue_env_steps(steps):
    """(µs per RLGlueEnv.step, µs per bare EnvironmentPeer.env_step, observation size) over
    serve-env BENCH_ENV."""
    env = RLGlueEnv("127.0.0.1", 0, connect=False)
    proc = subprocess.Popen([RLBRIDGE, "serve-env", BENCH_ENV, "--port", str(env.port)],
                            stderr=subprocess.DEVNULL)
    env.connect()
    env.action_space.seed(1)
    actions = [env.action_space.sample() for _ in range(256)]
    env.reset(seed=1)

    def run(step, count):
        start = time.perf_counter()
        for i in range(count):
            if step(actions[i & 255]):
                env.reset()
        return (time.perf_counter() - start) / count * 1e6

    def gym_step(action):
        _, _, terminated, truncated, _ = env.step(action)
        return terminated or truncated

    bare_actions = []
    for a in actions:
        bare = Action()
        bare.intArray = [int(a)]
        bare_actions.append(bare)

    def bare_step(action):
        return env.peer.env_step(bare_actions[0]).terminal

    # The raw row: the client of ping_pong (blocking socket, sendall, recv_into until the
    # reply's length), on this connection, with a one-int action.
    sock = env.peer.network.sock
    request = struct.pack(">iIIIIi", 13, 16, 1, 0, 0, 0)  # kEnvStep, counts (1, 0, 0), action 0
    buf = bytearray(1 << 16)
    view = memoryview(buf)

    def raw_step(action):
        sock.sendall(request)
        got = 0
        while got < 8 or got < 8 + struct.unpack_from(">I", buf, 4)[0]:
            chunk = sock.recv_into(view[got:])
            if not chunk:
                raise ConnectionError(f"serve-env {BENCH_ENV} closed the connection")
            got += chunk
        return struct.unpack_from(">i", buf, 8)[0]  # terminal

    run(gym_step, 200)
    gym_us = run(gym_step, steps)
    bare_us = run(bare_step, steps)
    timeout = sock.gettimeout()
    sock.settimeout(None)
    raw_us = run(raw_step, steps)
    sock.settimeout(timeout)
    size = env.observation_space.shape[0]
    env.close()
    proc.wait(timeout=10)
    return gym_us, bare_us, raw_us, size


def through_core(env_command, total_steps):
    """Steps/s of a random agent's experiment through the core with this environment."""
    core = subprocess.Popen([RLBRIDGE, "core", "--port", "0", "--sessions", "1"],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    port = None
    for line in core.stdout:
        if "port=" in line:
            port = line.strip().split("port=")[1]
            break
    env_proc = subprocess.Popen([*env_command, "--port", port], stderr=subprocess.DEVNULL,
                                env=dict(os.environ, PYTHONPATH=PYTHON_ROOT))
    agent = subprocess.Popen([RLBRIDGE, "serve-agent", "random", "--port", port],
                             stderr=subprocess.DEVNULL)
    with tempfile.TemporaryDirectory() as out:
        # Warm-up excluded: the clock starts at the first report row would need parsing, so
        # instead the same run with 1 step is subtracted (connection set-up, imports).
        start = time.perf_counter()
        subprocess.run([RLBRIDGE, "experiment", "--port", port, "--episodes", "1000000",
                        "--max-steps", "500", "--total-steps", str(total_steps), "--out", out,
                        "--report", "file=e.csv,every=episode,columns=episode"],
                       check=True, stderr=subprocess.DEVNULL, stdout=subprocess.DEVNULL)
        elapsed = time.perf_counter() - start
    for proc in (env_proc, agent, core):
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
    return elapsed


def main():
    steps = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
    gym_us, peer_us, raw_us, size = rlglue_env_steps(steps)
    bare_rt = ping_pong(steps, size)
    print(f"loopback ping-pong (Python echo, env_step-sized frames): {bare_rt:7.1f} us per round trip")
    print(f"RLGlueEnv.step over serve-env {BENCH_ENV}:       {gym_us:7.1f} us "
          f"= {gym_us / bare_rt:.2f} round trips")
    print(f"EnvironmentPeer.env_step (codec only, no Gymnasium):    {peer_us:7.1f} us "
          f"= {peer_us / bare_rt:.2f} round trips")
    print(f"raw kEnvStep bytes to the same serve-env (no codec):   {raw_us:7.1f} us "
          f"= {raw_us / bare_rt:.2f} round trips")
    python_env = [sys.executable, "-m", "rlglue.gymnasium", "serve", "CartPole-v1"]
    native_env = [RLBRIDGE, "serve-env", "cart-pole-swing-up"]
    for name, command in (("Gymnasium CartPole-v1 served (Python)", python_env),
                          ("rlbridge serve-env cart-pole-swing-up", native_env)):
        setup = through_core(command, 1)
        total = through_core(command, steps)
        per_step = (total - setup) / (steps - 1)
        print(f"through rlbridge core, {name:40s} {1 / per_step:8.0f} steps/s "
              f"({per_step * 1e6:6.1f} us a step; set-up {setup:.2f} s excluded)")
    print(f"machine load average: {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")


if __name__ == "__main__":
    main()
