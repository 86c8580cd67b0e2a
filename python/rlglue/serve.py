"""python -m rlglue.serve env|agent module:Class [--host H] [--port P] [--task-spec TEXT] [key=value ...]

Serves a course-style environment or agent class (rlglue.course: the Alberta courses'
env_init/env_start/env_step and agent_init/agent_start/agent_step/agent_end, or rlglue-andnp's
start/step/end) to the RL-Glue core at H:P (default RLGLUE_HOST / RLGLUE_PORT, else
127.0.0.1:4096) until the core ends the session. The class is made with no arguments; key=value
pairs (Python literals where they parse) become env_info / agent_info for the Alberta spelling and
constructor keywords for the rlglue-andnp one, which has no init method. An environment needs a
task spec: --task-spec, or a `task_spec` attribute on the class.
"""

import argparse
import ast
import importlib
import sys
import traceback

from rlglue.course import CourseAgent, CourseEnvironment
from rlglue.network.Network import ConnectionLost, ProtocolError


def load_class(text):
    module_name, sep, class_name = text.partition(":")
    if not sep or not module_name or not class_name:
        raise SystemExit(f"rlglue.serve: {text!r} is not module:Class (e.g. my_env:GridEnvironment)")
    if "" not in sys.path:
        sys.path.insert(0, "")  # the current folder, as AgentLoaderScript has it
    try:
        module = importlib.import_module(module_name)
    except ImportError as err:
        raise SystemExit(f"rlglue.serve: cannot import module {module_name!r} ({err}); run from "
                         f"its folder or put it on PYTHONPATH") from None
    try:
        return getattr(module, class_name)
    except AttributeError:
        raise SystemExit(f"rlglue.serve: module {module_name!r} has no {class_name!r}") from None


def parse_pairs(pairs):
    result = {}
    for item in pairs:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise SystemExit(f"rlglue.serve: {item!r} is not key=value")
        try:
            result[key] = ast.literal_eval(value)
        except (ValueError, SyntaxError):
            result[key] = value
    return result


def build(kind, cls, pairs, task_spec=None):
    """The RL-Glue component serving course-style class `cls`."""
    alberta = hasattr(cls, "env_start" if kind == "env" else "agent_start")
    instance = cls() if alberta else cls(**pairs)
    if kind == "env":
        return CourseEnvironment(instance, task_spec, pairs if alberta else None)
    return CourseAgent(instance, pairs if alberta else None)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m rlglue.serve",
                                     description="serve a course-style RL-Glue class over the "
                                                 "network")
    parser.add_argument("kind", choices=("env", "agent"))
    parser.add_argument("target", metavar="module:Class")
    parser.add_argument("pairs", nargs="*", metavar="key=value")
    parser.add_argument("--host")
    parser.add_argument("--port", type=int)
    parser.add_argument("--task-spec", help="the environment's Task Spec 3.0 text")
    parser.add_argument("--session", help="rlbridge core session name")
    parser.add_argument("--connect-timeout", type=float, default=60.0)
    args = parser.parse_args(argv)
    cls = load_class(args.target)
    try:
        component = build(args.kind, cls, parse_pairs(args.pairs), args.task_spec)
        if args.kind == "env":
            from rlglue.environment import EnvironmentLoader
            EnvironmentLoader.loadEnvironment(component, args.host, args.port,
                                              session=args.session,
                                              connectTimeout=args.connect_timeout, quiet=True)
        else:
            from rlglue.agent import AgentLoader
            AgentLoader.loadAgent(component, args.host, args.port, session=args.session,
                                  connectTimeout=args.connect_timeout, quiet=True)
    except (ConnectionLost, ProtocolError) as err:
        print(f"rlglue.serve {args.kind} {args.target}: {err}", file=sys.stderr)
        return 1
    except Exception as err:  # the served class's own error: its traceback, then who and what
        traceback.print_exc()
        print(f"rlglue.serve {args.kind} {args.target}: {type(err).__name__}: {err}; the session "
              f"ended (the core sends kRLTerm to its other peers)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
