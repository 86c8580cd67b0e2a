"""python -m rlglue.gymnasium serve ENV_ID [--host H] [--port P] [--seed N] [key=value ...]

Serves Gymnasium environment ENV_ID (any registered id; `module:EnvId` imports the module that
registers a third-party one) to the RL-Glue core at H:P (default RLGLUE_HOST / RLGLUE_PORT, else
127.0.0.1:4096) until the core ends the session. key=value pairs go to gymnasium.make.
"""

import argparse
import sys

from rlglue.network.Network import ConnectionLost, ProtocolError


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m rlglue.gymnasium",
                                     description="Gymnasium environments on an RL-Glue network")
    commands = parser.add_subparsers(dest="command", required=True)
    serve = commands.add_parser("serve", help="serve a Gymnasium environment as an RL-Glue "
                                              "environment")
    serve.add_argument("env_id", help="a registered id (CartPole-v1, or module:EnvId)")
    serve.add_argument("kwargs", nargs="*", metavar="key=value", help="gymnasium.make arguments")
    serve.add_argument("--host", help="the core's host (default RLGLUE_HOST or 127.0.0.1)")
    serve.add_argument("--port", type=int, help="the core's port (default RLGLUE_PORT or 4096)")
    serve.add_argument("--seed", type=int, help="seed of the first reset")
    serve.add_argument("--stats-steps", type=int, default=0, metavar="N",
                       help="estimate each observation number's average and standard deviation "
                            "over N random steps and send them in the task spec's EXTRA (for "
                            "agents that normalise inputs, such as rlbridge's neural agents, "
                            "where a space has unbounded dimensions)")
    serve.add_argument("--session", help="rlbridge core session name")
    serve.add_argument("--connect-timeout", type=float, default=60.0,
                       help="seconds to wait for the core (default 60)")
    serve.add_argument("--io-timeout", type=float, default=None,
                       help="seconds the core may stay silent between requests (default: "
                            "forever, as an RL-Glue environment waits for its experiment)")
    args = parser.parse_args(argv)

    from rlglue.gymnasium.served import EnvironmentRaised, parse_value, serve as run
    from rlglue.gymnasium.spaces import UnsupportedSpace
    kwargs = {}
    for item in args.kwargs:
        key, sep, value = item.partition("=")
        if not sep or not key:
            parser.error(f"{item!r}: gymnasium.make arguments are key=value")
        kwargs[key] = parse_value(value)
    try:
        served = run(args.env_id, args.host, args.port, kwargs, seed=args.seed, stats_steps=args.stats_steps,
                     session=args.session, connectTimeout=args.connect_timeout,
                     ioTimeout=args.io_timeout, quiet=True)
    except (UnsupportedSpace, EnvironmentRaised, ConnectionLost, ProtocolError, ValueError) as err:
        print(f"rlglue.gymnasium serve {args.env_id}: {err}", file=sys.stderr)
        return 1
    if served.truncations:
        print(f"rlglue.gymnasium serve {args.env_id}: {served.truncations} truncated episode(s) "
              f"ended as terminal (RL-Glue has no truncation)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
