"""Shared by the bridge's tests (test_gymnasium_bridge, test_course_bridge): programs started
against a port, the experiment's report, and rlglue-andnp loaded beside our rlglue package."""

import csv
import importlib
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import support

PROGRAMS_DIR = support.TESTS_DIR / "bridge_programs"
sys.path.insert(0, str(PROGRAMS_DIR))


def require_module(name):
    """RLBRIDGE_REQUIRE_GYMNASIUM=1 (CTest) makes a missing gymnasium / rlglue-andnp a failure."""
    if importlib.util.find_spec(name) is None:
        support.skip_or_fail(f"{name} is not importable by {sys.executable} (use build/venv, "
                             f"made by tools/setup/python-venv.sh)", "RLBRIDGE_REQUIRE_GYMNASIUM")


def start(args, env=None):
    return subprocess.Popen([str(a) for a in args], stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env or module_env())


def module_env():
    env = dict(os.environ)
    env.pop("RLGLUE_HOST", None)
    env.pop("RLGLUE_PORT", None)
    paths = [str(support.PACKAGE_ROOT), str(PROGRAMS_DIR), env.get("PYTHONPATH", "")]
    env["PYTHONPATH"] = os.pathsep.join(p for p in paths if p)
    return env


def stop(proc):
    """Kills `proc` if still running and returns its stderr (a test's cleanup)."""
    if proc.poll() is None:
        proc.kill()
    return proc.communicate()[1] or ""


def python_module(module, *args):
    """`python -m module args` under this interpreter, with python/ on its path."""
    return start([sys.executable, "-m", module, *args])


def rlbridge(*args):
    return start([support.rlbridge_binary(), *args])


LEARNING_BOUND_S = 600  # a learning run on a loaded machine; no result depends on it


def experiment(port, episodes, max_steps=500, long_bound=False):
    """Runs `rlbridge experiment` to the end; returns (status, stderr, [episode returns])."""
    with tempfile.TemporaryDirectory() as out:
        proc = rlbridge("experiment", "--port", port, "--episodes", episodes, "--max-steps",
                        max_steps, "--out", out, "--report",
                        "file=e.csv,every=episode,columns=episode;episode_length;episode_return")
        if long_bound:
            try:
                _, err = proc.communicate(timeout=LEARNING_BOUND_S)
            except subprocess.TimeoutExpired:
                proc.kill()
                _, err = proc.communicate()
            status = proc.returncode
        else:
            status, _, err = support.finish(proc)
        path = Path(out) / "e.csv"
        rows = []
        if path.is_file():
            with path.open() as report:
                rows = list(csv.DictReader(report))
    return status, err, [float(row["episode_return"]) for row in rows]


def load_rlglue_andnp():
    """rlglue-andnp's RlGlue class. Its import name is `rlglue` too, so it is imported with its
    site-packages folder first and our rlglue modules set aside, then everything is put back;
    its modules keep the names they bound."""
    require_module("gymnasium")  # the venv holds both
    ours = {name: mod for name, mod in sys.modules.items()
            if name == "rlglue" or name.startswith("rlglue.")}
    site = [p for p in sys.path if p.endswith("site-packages") and
            (Path(p) / "rlglue" / "rl_glue.py").is_file()]
    if not site:
        support.skip_or_fail("rlglue-andnp is not installed beside this Python",
                             "RLBRIDGE_REQUIRE_GYMNASIUM")
    saved_path = sys.path[:]
    for name in ours:
        del sys.modules[name]
    try:
        sys.path.insert(0, site[0])
        module = importlib.import_module("rlglue.rl_glue")
        return module.RlGlue
    finally:
        for name in [n for n in sys.modules if n == "rlglue" or n.startswith("rlglue.")]:
            del sys.modules[name]
        sys.modules.update(ours)
        sys.path[:] = saved_path
